#pragma once
// How the data-prioritisation stage de-emphasises a sample by a factor c in [0, 1] (1: keep):
// spatial conditions (tf/spatial_conditions.h) with their rule's factor, and regions of
// interest (docs/atlas-roi.md) with a factor that falls with the distance to the regions.
//  - Opacity:    alpha' = alpha * c' (c' = c, or mix(minOpacity, 1, c) for conditions);
//  - Saturation: rgb' = mix(luminance(rgb), rgb, c) (context stays, grey);
//  - Both.
// Plain data and arithmetic, so scenes (easel_data) can carry the settings.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <string>

namespace easel {

enum class DeEmphasis { Opacity, Saturation, Both };
const char* deEmphasisName(DeEmphasis m);  // "opacity", "saturation", "both"
bool deEmphasisFromName(const std::string& name, DeEmphasis* out);

// Luminance weights (Rec. 709) that saturation de-emphasis greys towards.
inline constexpr glm::dvec3 kLuminance{0.2126, 0.7152, 0.0722};
// The move of a colour towards its grey by c (linear in the colour, so premultiplied sums take
// it too).
inline glm::dvec3 desaturate(const glm::dvec3& rgb, double c) {
  const double grey = glm::dot(rgb, kLuminance);
  return glm::dvec3(grey) + (rgb - glm::dvec3(grey)) * c;
}

// Distance-based de-emphasis outside regions of interest: a sample at signed distance d (mm)
// from the chosen regions keeps
//   w(d) = 1                                             d <= 0 (inside)
//        = floor + (1 - floor) * max(0, 1 - d / margin)  d > 0
// of its opacity and/or saturation, so context fades over `margin` mm and stays visible at
// `floor`. A margin of 0 is a step: everything outside gets `floor`. It acts after spatial
// conditions: their factors multiply.
struct DistanceDeEmphasis {
  double margin = 20.0;  // mm, in [0, 1000]
  double floor = 0.15;   // in [0, 1]
  DeEmphasis mode = DeEmphasis::Opacity;

  double factor(double signedDistance) const;
  void apply(double signedDistance, glm::dvec3& rgb, double& alpha) const;
  std::string problem() const;  // what is wrong, "" if nothing
  bool operator==(const DistanceDeEmphasis&) const = default;
};

}  // namespace easel
