#pragma once
// One transfer-function widget: a shape over the data value (1D) or over two attributes (2D),
// carrying a colour, a peak opacity and an optional semantic label. The shape is a function into
// [0, 1]; the widget's opacity is `opacity * shape`, and, when the widget is labelled, the shape
// is also its material's likelihood (tf/classifiers.h), which is why shapes peak at exactly 1.
//
// All values are physical (HU for CT, after rescale), so widgets stay anchored whatever the
// file's storage type or rescale.
#include <array>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace easel {

enum class WidgetShape {
  // 1D, over the value x:
  Trapezoid,  // p = {x0, x1, x2, x3}: 0 below x0, rising to 1 at x1, 1 to x2, falling to 0 at x3
  Gaussian,   // p = {centre, sigma}: exp(-(x-c)^2 / 2 sigma^2), cut to 0 beyond 4 sigma
  Ramp,       // p = {lo, hi}: 0 below lo, rising to 1 at hi, 1 above
  Box,        // p = {lo, hi}: 1 on [lo, hi], 0 elsewhere
  Points,     // piecewise-linear opacity and colour points (imported and legacy functions)
  // 2D, over (x, y) = (value, gradient magnitude) or (channel a, channel b):
  Ellipse,    // p = {cx, cy, rx, ry}: 1 - d^2 inside the ellipse (d = normalised radius)
  Rectangle,  // p = {x0, x1, y0, y1}: 1 inside
  Triangle,   // p = {x, halfWidth, y0, y1}: Kniss's arch, apex at (x, 0) widening to halfWidth
              // at y1, cut below y0; 1 on its axis falling linearly to 0 at its sides
};

// What a 2D widget's second axis is. 1D widgets use Value and ignore y.
enum class WidgetAxes { Value, ValueGradient, TwoChannels };

// A visual widget adds colour and opacity (and, labelled, its material's classifier); a
// classifier widget only defines the likelihood of its label and is never drawn.
enum class WidgetRole { Visual, Classifier };

struct OpacityPoint {
  double value;
  double opacity;  // [0, 1]
  friend bool operator==(const OpacityPoint&, const OpacityPoint&) = default;
};
struct ColourPoint {
  double value;
  glm::dvec3 rgb;  // [0, 1]
  friend bool operator==(const ColourPoint&, const ColourPoint&) = default;
};

struct Widget {
  WidgetShape shape = WidgetShape::Trapezoid;
  WidgetAxes axes = WidgetAxes::Value;
  std::array<double, 4> p{};
  std::vector<OpacityPoint> opacityPoints;  // Points only; non-decreasing values
  std::vector<ColourPoint> colourPoints;    // Points only; empty: `colour`
  glm::dvec3 colour{1.0};
  double opacity = 1.0;  // peak opacity per opacity unit distance (Points: scales its points)
  std::string label;     // semantic label (tf/labels.h), "" for none
  bool enabled = true;
  int z = 0;             // stacking order: higher is on top in the editor and later in the list
  WidgetRole role = WidgetRole::Visual;

  bool is2D() const;
  // The shape in [0, 1] at (x, y); 1D shapes ignore y. Points: its opacity normalised to peak 1.
  double shapeAt(double x, double y = 0.0) const;
  // Opacity contributed at (x, y) (0 for classifier widgets and disabled ones).
  double opacityAt(double x, double y = 0.0) const;
  // A points widget's own opacity at x: its points interpolated linearly, the ends held, before
  // `opacity` scales it and whether it is drawn. 0 for other shapes.
  double pointsOpacity(double x) const;
  glm::dvec3 colourAt(double x) const;
  // The x interval outside which the shape is constant along x (0 or held), so a table over the
  // union of these intervals, clamped at its ends, represents the widget exactly there.
  glm::dvec2 keyRange() const;
  // The y interval of a 2D shape outside which it is 0; {0, 0} for 1D shapes.
  glm::dvec2 yRange() const;
  // An upper bound of shapeAt over x in [x0, x1] (any y), exact for 1D shapes.
  double maxShape(double x0, double x1) const;
  // An upper bound of opacityAt over x in [x0, x1] (any y); 0 for widgets that are not drawn.
  double maxOpacity(double x0, double x1) const;

  // Throws easel::Error naming `where` ("bone.json:12 (/widgets/2)") and the fault: a NaN or
  // infinite parameter, inverted control values, a zero width, opacity or colour outside [0, 1],
  // a 1D shape with 2D axes or the reverse.
  void validate(const std::string& where) const;

  friend bool operator==(const Widget&, const Widget&) = default;
};

const char* shapeName(WidgetShape s);          // "trapezoid", "gaussian", ...
bool shapeFromName(const std::string& name, WidgetShape* out);
std::vector<std::string> shapeNames();
const char* axesName(WidgetAxes a);            // "value", "value-gradient", "two-channels"
bool axesFromName(const std::string& name, WidgetAxes* out);
bool isShape2D(WidgetShape s);
// How many of p[] the shape uses (Points: 0).
int shapeParameterCount(WidgetShape s);

// Gaussian widgets are cut at this many sigmas so empty space beyond them can be skipped; the
// jump there is exp(-8) = 3.4e-4 of the peak, under a tenth of one 8-bit level.
inline constexpr double kGaussianCutSigmas = 4.0;

}  // namespace easel
