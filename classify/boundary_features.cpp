#include "classify/boundary_features.h"

#include <algorithm>
#include <limits>

#include "data/error.h"
#include "tf/labels.h"

namespace easel {

namespace {

bool drawn(const Widget& w) { return w.enabled && w.role == WidgetRole::Visual && w.opacity > 0.0; }

}  // namespace

BoundaryFeatures BoundaryFeatures::of(const TransferFunction& tf, int tableSize,
                                      const std::string& where) {
  const std::string prefix = where + ": boundary-aware reconstruction: ";
  if (tableSize < 2) throw Error(prefix + "tables need at least 2 entries");
  BoundaryFeatures f;
  f.rule = tf.combineRule();
  f.n = tableSize;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < tf.widgets().size(); ++i) {
    const Widget& w = tf.widgets()[i];
    if (!w.enabled) continue;
    const std::string name = "widget " + std::to_string(i) + " (" + shapeName(w.shape) + ")";
    if (w.label.empty()) {
      if (drawn(w))
        throw Error(prefix + name +
                    " has no label, so no classifier to reconstruct it from: label it (e.g. "
                    "\"soft-tissue\") or use standard reconstruction");
      continue;
    }
    if (w.is2D())
      throw Error(prefix + name + " is a 2D widget over " + axesName(w.axes) +
                  ": boundary-aware reconstruction classifies grid values by 1D widgets here");
    const std::string label = canonicalLabel(w.label);
    if (drawn(w) && std::find(f.labels.begin(), f.labels.end(), label) == f.labels.end())
      f.labels.push_back(label);
    const glm::dvec2 r = w.keyRange();
    lo = std::min(lo, r.x);
    hi = std::max(hi, r.y);
  }
  if (f.labels.empty())
    throw Error(prefix +
                "the function draws no labelled widget: there is no feature to "
                "reconstruct");
  if (f.count() > kMaxBoundaryFeatures)
    throw Error(prefix + std::to_string(f.count()) + " labels have drawn widgets; at most " +
                std::to_string(kMaxBoundaryFeatures) + " features are reconstructed per frame");
  std::sort(f.labels.begin(), f.labels.end());
  if (!(hi > lo)) hi = lo + 1.0;  // one point widget: any non-empty span represents it
  f.lo = lo, f.hi = hi;

  f.visual.resize(f.labels.size());
  for (std::size_t k = 0; k < f.labels.size(); ++k) {
    std::vector<Widget> own;
    for (const Widget& w : tf.widgets())
      if (drawn(w) && canonicalLabel(w.label) == f.labels[k]) own.push_back(w);
    const TransferFunction alone(std::move(own), tf.combineRule());
    f.visual[k].lo = lo, f.visual[k].hi = hi;
    f.visual[k].rgba.resize(std::size_t(f.n));
    for (int i = 0; i < f.n; ++i) {
      const double x = lo + (hi - lo) * double(i) / double(f.n - 1);
      f.visual[k].rgba[std::size_t(i)] = glm::vec4(alone.evaluate(x));
    }
  }
  return f;
}

}  // namespace easel
