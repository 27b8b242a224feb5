#include "data/deemphasis.h"

#include <algorithm>
#include <cmath>

#include "data/enum_names.h"

namespace easel {

const char* deEmphasisName(DeEmphasis m) {
  switch (m) {
    case DeEmphasis::Opacity:
      return "opacity";
    case DeEmphasis::Saturation:
      return "saturation";
    case DeEmphasis::Both:
      return "both";
  }
  return "opacity";
}

bool deEmphasisFromName(const std::string& name, DeEmphasis* out) {
  const auto m = enumFromName(name, {DeEmphasis::Opacity, DeEmphasis::Saturation, DeEmphasis::Both},
                              deEmphasisName);
  if (m) *out = *m;
  return m.has_value();
}

double DistanceDeEmphasis::factor(double d) const {
  if (!(d > 0.0)) return 1.0;
  if (!(margin > 0.0)) return floor;
  return floor + (1.0 - floor) * std::max(0.0, 1.0 - d / margin);
}

void DistanceDeEmphasis::apply(double d, glm::dvec3& rgb, double& alpha) const {
  const double w = factor(d);
  if (mode != DeEmphasis::Saturation) alpha *= w;
  if (mode != DeEmphasis::Opacity) rgb = desaturate(rgb, w);
}

std::string DistanceDeEmphasis::problem() const {
  if (!std::isfinite(margin) || margin < 0.0 || margin > 1000.0)
    return "margin_mm must be in [0, 1000] mm, got " + std::to_string(margin);
  if (!std::isfinite(floor) || floor < 0.0 || floor > 1.0)
    return "floor must be in [0, 1], got " + std::to_string(floor);
  return "";
}

}  // namespace easel
