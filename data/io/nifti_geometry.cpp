#include "data/io/nifti_geometry.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "data/error.h"
#include "data/io/vtk_image_convert.h"

namespace easel::io {

glm::dmat4 niftiQform(const NiftiOrientationFields& f) {
  double b = f.quatern[0], c = f.quatern[1], d = f.quatern[2];
  double a = 1.0 - (b * b + c * c + d * d);
  if (a < 1e-7) {
    // A 180-degree rotation: (b,c,d) is a unit vector up to rounding in the stored floats.
    const double n = std::sqrt(b * b + c * c + d * d);
    b /= n;
    c /= n;
    d /= n;
    a = 0.0;
  } else {
    a = std::sqrt(a);
  }
  glm::dmat3 r;  // column-major: r[col][row]
  r[0] = {a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)};
  r[1] = {2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)};
  r[2] = {2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b};
  const double qfac = f.pixdim[0] < 0 ? -1.0 : 1.0;
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(r[0] * f.pixdim[1], 0.0);
  m[1] = glm::dvec4(r[1] * f.pixdim[2], 0.0);
  m[2] = glm::dvec4(r[2] * (f.pixdim[3] * qfac), 0.0);
  m[3] = glm::dvec4(f.qoffset[0], f.qoffset[1], f.qoffset[2], 1.0);
  return m;
}

NiftiFrame niftiIndexToRas(const NiftiOrientationFields& f, const std::filesystem::path& path) {
  NiftiFrame out;
  auto requirePixdim = [&](const char* method) {
    for (int a = 1; a <= 3; ++a)
      if (!(f.pixdim[a] > 0.0) || !std::isfinite(f.pixdim[a]))
        throw InputError(path.string(), std::string("NIfTI pixdim[") + std::to_string(a) + "] = " +
                                            std::to_string(f.pixdim[a]) +
                                            ": voxel spacing must be positive (needed by the " + method + ")");
  };
  if (f.sformCode > 0) {
    glm::dmat4 m(1.0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m[c][r] = f.srow[r][c];
    out.indexToRas = m;
    out.note = "RAS (NIfTI sform), converted to LPS";
    if (f.qformCode > 0) {
      requirePixdim("qform");
      const glm::dmat4 q = niftiQform(f);
      double worst = 0.0;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, glm::length(glm::dvec3(q[c] - m[c])));
      if (worst > 1e-3)
        out.warnings.push_back(path.string() + ": NIfTI qform and sform disagree (by up to " +
                               std::to_string(worst) + " mm per voxel step); using the sform");
    }
  } else if (f.qformCode > 0) {
    requirePixdim("qform");
    out.indexToRas = niftiQform(f);
    out.note = "RAS (NIfTI qform), converted to LPS";
  } else {
    requirePixdim("pixdim scaling");
    glm::dmat4 m(1.0);
    for (int a = 0; a < 3; ++a) m[a][a] = f.pixdim[a + 1];
    out.indexToRas = m;
    out.note = "NIfTI without qform/sform: axis-aligned at 0, taken as RAS, converted to LPS";
    out.warnings.push_back(path.string() +
                           ": NIfTI has qform_code = sform_code = 0 (no orientation); assuming "
                           "axis-aligned RAS at the origin");
  }
  requireValidGeometry(out.indexToRas, path);
  return out;
}

}  // namespace easel::io
