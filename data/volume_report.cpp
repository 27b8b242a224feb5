#include "data/volume_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <glm/geometric.hpp>

namespace easel {

std::string orientationCode(const Volume& v) {
  static const char* pos = "LPS";
  static const char* neg = "RAI";
  std::string code;
  for (int a = 0; a < 3; ++a) {
    const glm::dvec3 c = glm::normalize(glm::dvec3(v.voxelToWorld[a]));
    int best = 0;
    for (int w = 1; w < 3; ++w)
      if (std::abs(c[w]) > std::abs(c[best])) best = w;
    code += c[best] >= 0.0 ? pos[best] : neg[best];
  }
  return code;
}

std::string describeVolume(const Volume& v) {
  std::ostringstream out;
  char buf[256];
  const auto& d = v.dims();
  out << "source:       " << v.source << "\n";
  out << "dimensions:   " << d[0] << " x " << d[1] << " x " << d[2];
  if (v.components() > 1) out << " x " << v.components() << " components";
  out << "\n";
  out << "voxel type:   " << voxelTypeName(v.type()) << "\n";
  const glm::dvec3 s = v.spacing();
  std::snprintf(buf, sizeof buf, "spacing:      %.6g x %.6g x %.6g mm\n", s.x, s.y, s.z);
  out << buf;
  const glm::dvec3 o(v.voxelToWorld[3]);
  std::snprintf(buf, sizeof buf, "origin:       (%.6g, %.6g, %.6g) mm, centre of voxel 0, LPS\n",
                o.x, o.y, o.z);
  out << buf;
  out << "orientation:  " << orientationCode(v) << " (voxel axes i, j, k point to these patient "
      << "directions; world frame LPS)\n";
  if (v.frameNote != "LPS") out << "file frame:   " << v.frameNote << "\n";
  for (int a = 0; a < 3; ++a) {
    const glm::dvec3 c = glm::dvec3(v.voxelToWorld[a]) / s[a];
    std::snprintf(buf, sizeof buf, "  axis %c:     (%+.6f, %+.6f, %+.6f)\n", "ijk"[a], c.x, c.y,
                  c.z);
    out << buf;
  }
  const Bounds b = v.worldBounds();
  std::snprintf(buf, sizeof buf,
                "world bounds: x [%.2f, %.2f]  y [%.2f, %.2f]  z [%.2f, %.2f] mm\n", b.min.x,
                b.max.x, b.min.y, b.max.y, b.min.z, b.max.z);
  out << buf;
  const ValueRange sr = v.storedRange(), pr = v.valueRange();
  std::snprintf(buf, sizeof buf, "stored range: [%.6g, %.6g]\n", sr.min, sr.max);
  out << buf;
  std::snprintf(buf, sizeof buf, "rescale:      value = stored * %.6g %+.6g\n", v.rescaleSlope,
                v.rescaleIntercept);
  out << buf;
  std::snprintf(buf, sizeof buf, "value range:  [%.6g, %.6g]%s\n", pr.min, pr.max,
                v.rescaleIntercept <= -1000.0 ? " HU" : "");
  out << buf;
 for (int c = 0; c < v.components() && v.components() > 1; ++c) {
    const ValueRange r = v.channelRange(c);
    std::snprintf(buf, sizeof buf, "channel %d:    %s: value = stored * %.6g %+.6g, range [%.6g, %.6g]\n",
                  c, v.channelName(c).c_str(), v.slopeOf(c), v.interceptOf(c), r.min, r.max);
    out << buf;
  }
  if (v.nonFiniteCount() > 0)
    out << "non-finite:   " << v.nonFiniteCount() << " NaN/Inf voxels (rendered transparent)\n";
  for (const auto& w : v.warnings) out << "warning:      " << w << "\n";
  return out.str();
}

}  // namespace easel
