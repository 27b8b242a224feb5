#include "renderer/reference/sample_shading.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/reference/reconstruct.h"

namespace easel {

double reconstructValue(const Volume& v, Kernel kernel, const glm::dvec3& p, int c) {
  switch (kernel) {
    case Kernel::Nearest: return sampleNearest(v, p, c);
    case Kernel::Trilinear: return sampleTrilinear(v, p, c);
    case Kernel::TricubicBSpline: return sampleBSpline64(v, p, c);
  }
  return 0.0;
}

glm::dvec3 gradientWorld(const Volume& v, Kernel kernel, const glm::dmat3& gradientToWorld,
                         const glm::dvec3& p) {
  glm::dvec3 g;
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 e(0.0);
    e[axis] = 1.0;
    g[axis] = 0.5 * (reconstructValue(v, kernel, p + e) - reconstructValue(v, kernel, p - e));
  }
  return gradientToWorld * g;
}

glm::dvec3 shadeHeadlight(const glm::dvec3& rgb, const glm::dvec3& gw, const glm::dvec3& rayDir,
                          const ShadingParams& sp) {
  const double len = glm::length(gw);
  if (!(std::isfinite(len) && len > 1e-8)) return rgb;
  const double ndotl = std::abs(glm::dot(gw / len, rayDir));  // headlight: L = H = -dir
  return glm::min(rgb * (sp.ambient + sp.diffuse * ndotl) +
                      glm::dvec3(sp.specular * std::pow(ndotl, sp.shininess)),
                  glm::dvec3(1.0));
}

}  // namespace easel
