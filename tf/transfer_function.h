#pragma once
// A transfer function: an ordered list of widgets (tf/widget.h) and the rule that combines them
// where they overlap. Values are physical (HU for CT, after rescale).
//
// Combination (CombineRule):
//  - MaxOpacity (default): alpha = max_i alpha_i, colour = sum alpha_i c_i / sum alpha_i. The
//    result never exceeds the most opaque widget, so overlapping widgets do not create opaque
//    seams where a user only meant two materials to meet, and it does not depend on order.
//  - Additive: alpha = min(1, sum alpha_i), same opacity-weighted colour; overlaps get denser,
//    as when several tissue classes genuinely accumulate.
//
// Opacity is defined per `opacityUnitDistance` mm of ray (VTK's convention): a sample's opacity
// is corrected for the actual step by alpha' = 1 - (1 - alpha)^(step / unitDistance).
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "data/control_point.h"
#include "tf/spatial_conditions.h"
#include "tf/widget.h"

namespace easel {

enum class CombineRule { MaxOpacity, Additive };
const char* combineRuleName(CombineRule r);  // "max-opacity", "additive"
bool combineRuleFromName(const std::string& name, CombineRule* out);

// Where `value` falls in a table of n >= 2 entries spaced evenly from lo to hi: between entries
// i and i + 1, a fraction f of the way, clamped to the table's ends. Every CPU table read
// (TfLut, TfLut2D, tf/condition_tables.h) locates its entries here, as the shaders do in
// shaders/tf/table_coordinate.glsl.
struct TableCoordinate {
  int i;
  double f;
};
TableCoordinate tableCoordinate(double value, double lo, double hi, int n);

// A table sampled at n evenly spaced values from `lo` to `hi` inclusive; the renderers and the
// CPU reference both interpolate it linearly, so its discretisation is common to them.
struct TfLut {
  double lo = 0.0;
  double hi = 1.0;
  std::vector<glm::vec4> rgba;  // float, as uploaded to the GPU; colour not premultiplied
  // Linear interpolation in the table; values outside [lo, hi] clamp to the ends.
  glm::dvec4 sample(double value) const;
  // Largest opacity the table can yield for any value in [a, b] (interpolation included).
  double maxOpacity(double a, double b) const;
  // The table with every entry's opacity corrected for a step of `stepInUnits` opacity unit
  // distances, in double precision (tf/opacity_correction.h).
  TfLut withCorrectedOpacity(double stepInUnits) const;
};

// A 2D table over (x, y), nx * ny entries, row-major in x; bilinear, clamped like TfLut.
struct TfLut2D {
  double xlo = 0.0, xhi = 1.0, ylo = 0.0, yhi = 1.0;
  int nx = 0, ny = 0;
  std::vector<glm::vec4> rgba;
  glm::dvec4 sample(double x, double y) const;
  double maxOpacity(double x0, double x1) const;  // over x in [x0, x1], any y
  TfLut2D withCorrectedOpacity(double stepInUnits) const;
};

// Rows (y entries) of a 2D table with n columns over these axes: gradient magnitude needs fewer
// entries than value (a quarter); a second channel spans values like the first (a half, since
// the table is n times that).
int table2DRows(WidgetAxes axes, int n);

class TransferFunction {
 public:
  TransferFunction() = default;
  // A single Points widget through these control points (legacy piecewise-linear functions).
  explicit TransferFunction(std::vector<ControlPoint> points, std::string name = {});
  // Validates every widget (easel::Error naming the widget) and that all 2D widgets share axes.
  TransferFunction(std::vector<Widget> widgets, CombineRule rule, std::string name = {});

  const std::vector<Widget>& widgets() const { return widgets_; }
  CombineRule combineRule() const { return rule_; }
  const std::string& name() const { return name_; }
  void setName(std::string n) { name_ = std::move(n); }

  // Value for 1D functions; 2D functions have axes ValueGradient or TwoChannels.
  WidgetAxes axes() const { return axes_; }
  bool is2D() const { return axes_ != WidgetAxes::Value; }

  // Colour (not premultiplied) and opacity per unit distance at (x, y), evaluated exactly.
  glm::dvec4 evaluate(double x, double y = 0.0) const;
  // Union of the enabled visual widgets' key ranges: outside it the function is constant in x.
  glm::dvec2 valueDomain() const;
  // Union of the 2D widgets' y ranges ({0, 1} when there are none).
  glm::dvec2 yDomain() const;
  // An upper bound of the opacity over x in [x0, x1] (any y), for empty-space skipping.
  double maxOpacity(double x0, double x1) const;

  // Table over valueDomain(), n entries. Throws for 2D functions (use bake2D).
  TfLut bake(int n = 1024) const;
  TfLut2D bake2D(int nx, int ny) const;

  // Sorted, distinct labels of the enabled labelled widgets (visual or classifier).
  std::vector<std::string> labels() const;

  double opacityUnitDistance = 1.0;  // mm
  // Rules that condition labelled widgets on nearby materials (empty: none). Their labels are
  // checked against the widgets' when a file is read; RenderJob::checkSupported checks again.
  SpatialConditions conditions;

  friend bool operator==(const TransferFunction&, const TransferFunction&) = default;

 private:
  std::vector<Widget> widgets_;
  CombineRule rule_ = CombineRule::MaxOpacity;
  WidgetAxes axes_ = WidgetAxes::Value;
  std::string name_;
};

// Combines (colour, opacity) contributions by `rule`; the one place both rules are written.
class ColourMixer {
 public:
  explicit ColourMixer(CombineRule rule) : rule_(rule) {}
  void add(const glm::dvec3& rgb, double alpha);
  glm::dvec4 result() const;

 private:
  CombineRule rule_;
  glm::dvec3 weighted_{0.0};
  double sum_ = 0.0;
  double max_ = 0.0;
};

}  // namespace easel
