#include "fusion/render/image_intermix.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include <glm/geometric.hpp>

#include "data/error.h"

namespace easel {

Image ImageIntermixer::render(const FusedJob& job, double* milliseconds) {
  job.checkSupported();
  if (!job.meshes.empty())
    throw Error("image-level intermixing draws volumes only; the scene has meshes");
  const int n = int(job.volumes.size());
  while (int(raycasters_.size()) < n) raycasters_.push_back(std::make_unique<GpuRaycaster>());
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  auto distance = [&](int i) {
    return glm::length(job.volumes[std::size_t(i)].volume->worldBounds().centre() -
                       job.camera.eye);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return distance(a) < distance(b); });
  const int w = job.settings.width, h = job.settings.height;
  std::vector<glm::dvec4> acc(std::size_t(w) * h, glm::dvec4(0.0));  // premultiplied
  double ms = 0.0;
  for (int i : order) {
    RenderJob vj = job.volumeJob(i);
    vj.settings.background = glm::dvec4(0.0);  // the image is premultiplied colour + alpha
    // The weight scales the opacity as the fused rule does (there: after the step correction).
    for (glm::vec4& e : vj.lut.rgba) e.a *= float(job.volumes[std::size_t(i)].weight);
    RaycastStats st;
    const Image img = raycasters_[std::size_t(i)]->render(vj, &st);
    ms += st.dispatchMilliseconds;
    for (std::size_t p = 0; p < acc.size(); ++p) {
      const glm::dvec4 c(img.rgba[p]);
      acc[p] += (1.0 - acc[p].a) * c;
    }
  }
  Image out(w, h);
  out.depth.assign(acc.size(), std::numeric_limits<float>::infinity());
  const glm::dvec4 bg = job.settings.background;
  for (std::size_t p = 0; p < acc.size(); ++p) {
    const double a = acc[p].a;
    out.rgba[p] = glm::vec4(glm::dvec3(acc[p]) + (1.0 - a) * glm::dvec3(bg), a + (1.0 - a) * bg.a);
  }
  if (milliseconds) *milliseconds = ms;
  return out;
}

}  // namespace easel
