#pragma once
// Front-to-back compositing of one ray as the image model has it (renderer/render_job.h):
// premultiplied colour, depth where the opacity first reaches 0.5, early termination. The CPU
// reference and the truth render (renderer/reference/truth_render.h) composite through it, so
// that they differ only in what they sample.
#include <cmath>
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <limits>

#include "renderer/reference/ray_box.h"

namespace easel {

// The samples t = k * dt inside a span: k from ceil(t0 / dt) to floor(t1 / dt).
struct SampleLattice {
  std::int64_t first, last;
};
inline SampleLattice sampleLattice(const RaySpan& span, double dt) {
  return {std::int64_t(std::ceil(span.t0 / dt)), std::int64_t(std::floor(span.t1 / dt))};
}

class RayCompositor {
 public:
  explicit RayCompositor(double earlyTermination) : earlyTermination_(earlyTermination) {}
  // Composites colour `rgb` with opacity `a` (already for the step) at ray parameter t; returns
  // the opacity it adds to the pixel, (1 - A) * a.
  double add(const glm::dvec3& rgb, double a, double t) {
    const double added = (1.0 - alpha_) * a;
    colour_ += added * rgb;
    alpha_ += added;
    if (alpha_ >= 0.5 && !std::isfinite(depth_)) depth_ = t;
    return added;
  }
  bool done() const { return alpha_ >= earlyTermination_; }
  glm::dvec4 rgba() const { return glm::dvec4(colour_, alpha_); }
  double depth() const { return depth_; }

 private:
  double earlyTermination_;
  glm::dvec3 colour_{0.0};
  double alpha_ = 0.0;
  double depth_ = std::numeric_limits<double>::infinity();
};

}  // namespace easel
