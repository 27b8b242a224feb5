#pragma once
// Shared by the exporters in tf/import/: a transfer function as the piecewise-linear opacity and
// colour points that other programs' formats hold, and the simplification that keeps sampled
// and resampled point lists short. Internal to easel_tf (header-only, no new sources).
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <string>
#include <utility>
#include <vector>

#include "data/error.h"
#include "tf/transfer_function.h"

namespace easel::tfimport {

// Samples of a function that is not one Points widget: the positions of tf.bake(kExportSamples)'s
// entries (n evenly spaced values over valueDomain(), ends included), evaluated in double.
inline constexpr int kExportSamples = 256;

struct PointsForm {
  std::vector<OpacityPoint> opacity;
  std::vector<ColourPoint> colour;
  bool exact = false;  // the function's own control points, not samples of it
};

inline std::string describeTf(const TransferFunction& tf) {
  return tf.name().empty() ? std::string("transfer function")
                           : "transfer function '" + tf.name() + "'";
}

// `format` names the target in the refusal of 2D functions ("a ParaView colour map").
inline PointsForm pointsForm(const TransferFunction& tf, const std::string& format) {
  if (tf.is2D())
    throw Error(describeTf(tf) + " is 2D (over " + axesName(tf.axes()) + "): " + format +
                " is a function of the value alone, so a 2D function cannot be exported to it");
  PointsForm f;
  const std::vector<Widget>& ws = tf.widgets();
  if (ws.size() == 1 && ws[0].shape == WidgetShape::Points && ws[0].enabled &&
      ws[0].role == WidgetRole::Visual) {
    // One Points widget (every import is one): its points as they are, its peak opacity applied.
    const Widget& w = ws[0];
    f.exact = true;
    for (const OpacityPoint& q : w.opacityPoints)
      f.opacity.push_back({q.value, std::clamp(q.opacity * w.opacity, 0.0, 1.0)});
    if (!w.colourPoints.empty()) {
      f.colour = w.colourPoints;
    } else {  // a constant colour over the opacity points' range
      f.colour.push_back({w.opacityPoints.front().value, w.colour});
      if (w.opacityPoints.back().value > w.opacityPoints.front().value)
        f.colour.push_back({w.opacityPoints.back().value, w.colour});
    }
    return f;
  }
  const glm::dvec2 d = tf.valueDomain();
  const int n = kExportSamples;
  for (int i = 0; i < n; ++i) {
    const double v = d.x + (d.y - d.x) * i / (n - 1);  // as TransferFunction::bake places them
    const glm::dvec4 c = tf.evaluate(v);
    f.opacity.push_back({v, std::clamp(c.a, 0.0, 1.0)});
    f.colour.push_back({v, glm::clamp(glm::dvec3(c), glm::dvec3(0.0), glm::dvec3(1.0))});
  }
  return f;
}

// Douglas-Peucker on a piecewise-linear function of the value: drops the points whose every
// channel lies within `tolerance` of the line through the points kept around them, so the
// function changes by at most `tolerance` at the dropped points. The ends are always kept. Points
// between two kept points at the same value (inside a step) never matter and are dropped.
template <class P, class Get>
std::vector<P> simplifyPoints(const std::vector<P>& pts, double tolerance, Get get) {
  if (pts.size() <= 2) return pts;
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, pts.size() - 1}};
  while (!spans.empty()) {
    const auto [i, j] = spans.back();
    spans.pop_back();
    if (j <= i + 1) continue;
    const double span = pts[j].value - pts[i].value;
    if (!(span > 0.0)) continue;
    const glm::dvec3 a = get(pts[i]), b = get(pts[j]);
    double worst = -1.0;
    std::size_t at = i;
    for (std::size_t m = i + 1; m < j; ++m) {
      const double t = (pts[m].value - pts[i].value) / span;
      const glm::dvec3 e = glm::abs(get(pts[m]) - (a + (b - a) * t));
      const double dev = std::max(e.x, std::max(e.y, e.z));
      if (dev > worst) {
        worst = dev;
        at = m;
      }
    }
    if (worst > tolerance) {
      keep[at] = 1;
      spans.push_back({i, at});
      spans.push_back({at, j});
    }
  }
  std::vector<P> out;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (keep[k]) out.push_back(pts[k]);
  return out;
}

inline std::vector<OpacityPoint> simplified(const std::vector<OpacityPoint>& pts, double tol) {
  return simplifyPoints(pts, tol, [](const OpacityPoint& q) { return glm::dvec3(q.opacity); });
}
inline std::vector<ColourPoint> simplified(const std::vector<ColourPoint>& pts, double tol) {
  return simplifyPoints(pts, tol, [](const ColourPoint& q) { return q.rgb; });
}

}  // namespace easel::tfimport
