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

  f.overGradient = tf.axes() == WidgetAxes::ValueGradient;
  f.overChannels = tf.axes() == WidgetAxes::TwoChannels;
  if (f.twoD()) {
    // As RenderJob::classificationTable2D.
    f.ny = table2DRows(tf.axes(), f.n);
    const glm::dvec2 y = tf.yDomain();
    f.ylo = y.x, f.yhi = y.y > y.x ? y.y : y.x + 1.0;
  }
  for (std::size_t k = 0; k < f.labels.size(); ++k) {
    std::vector<Widget> own;
    for (const Widget& w : tf.widgets())
      if (drawn(w) && canonicalLabel(w.label) == f.labels[k]) own.push_back(w);
    const TransferFunction alone(std::move(own), tf.combineRule());
    auto x = [&](int i) { return lo + (hi - lo) * double(i) / double(f.n - 1); };
    if (f.twoD()) {
      TfLut2D t;
      t.xlo = lo, t.xhi = hi, t.ylo = f.ylo, t.yhi = f.yhi, t.nx = f.n, t.ny = f.ny;
      t.rgba.resize(std::size_t(f.n) * std::size_t(f.ny));
      for (int j = 0; j < f.ny; ++j)
        for (int i = 0; i < f.n; ++i)
          t.rgba[std::size_t(j) * std::size_t(f.n) + std::size_t(i)] = glm::vec4(
              alone.evaluate(x(i), f.ylo + (f.yhi - f.ylo) * double(j) / double(f.ny - 1)));
      f.visual2D.push_back(std::move(t));
    } else {
      TfLut t;
      t.lo = lo, t.hi = hi;
      t.rgba.resize(std::size_t(f.n));
      for (int i = 0; i < f.n; ++i) t.rgba[std::size_t(i)] = glm::vec4(alone.evaluate(x(i)));
      f.visual.push_back(std::move(t));
    }
  }
  return f;
}

glm::dvec4 BoundaryFeatures::visualAt(int feature, double z, double y) const {
  if (twoD()) return visual2D[std::size_t(feature)].sample(z, y);
  return visual[std::size_t(feature)].sample(z);
}

}  // namespace easel
