#pragma once
// A 1D transfer function: piecewise-linear colour and opacity over the physical value (HU for CT,
// after rescale), so a preset stays correct whatever the file's storage type or rescale.
//
// Opacity is defined per `opacityUnitDistance` mm of ray (VTK's convention): a sample's opacity
// is corrected for the actual step by alpha' = 1 - (1 - alpha)^(step / unitDistance).
// Outside the first and last control points the end values are held (clamp), except that a
// function whose end points have zero opacity is transparent there, as users expect of presets.
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "data/control_point.h"

namespace easel {

// A table sampled at n evenly spaced values from `lo` to `hi` inclusive; the renderers and the
// CPU reference both interpolate it linearly, so its discretisation is common to them.
struct TfLut {
  double lo = 0.0;
  double hi = 1.0;
  std::vector<glm::vec4> rgba;  // float, as uploaded to the GPU
  // Linear interpolation in the table; values outside [lo, hi] clamp to the ends.
  glm::dvec4 sample(double value) const;
  // Largest opacity the table can yield for any value in [a, b] (interpolation included).
  double maxOpacity(double a, double b) const;
  // The table with every entry's opacity corrected for a step of `stepInUnits` opacity unit
  // distances, in double precision (tf/opacity_correction.h).
  TfLut withCorrectedOpacity(double stepInUnits) const;
};

class TransferFunction {
 public:
  TransferFunction() = default;
  explicit TransferFunction(std::vector<ControlPoint> points, std::string name = {});

  const std::vector<ControlPoint>& points() const { return points_; }
  const std::string& name() const { return name_; }
  glm::dvec4 evaluate(double value) const;
  // Table over the function's own support [first, last control value], n entries.
  TfLut bake(int n = 1024) const;

  double opacityUnitDistance = 1.0;  // mm

 private:
  std::vector<ControlPoint> points_;
  std::string name_;
};

// Built-in presets by name (ct-bone, ct-soft-tissue, ct-lung, ct-vessels, ct-skin, mr-default,
// ramp). Throws easel::Error listing the valid names on an unknown one.
TransferFunction presetTransferFunction(const std::string& name);
std::vector<std::string> presetNames();

}  // namespace easel
