#include "tf/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "data/enum_names.h"
#include "data/error.h"
#include "tf/opacity_correction.h"

namespace easel {

const char* combineRuleName(CombineRule r) {
  return r == CombineRule::Additive ? "additive" : "max-opacity";
}

bool combineRuleFromName(const std::string& name, CombineRule* out) {
  const auto r =
      enumFromName(name, {CombineRule::MaxOpacity, CombineRule::Additive}, combineRuleName);
  if (r) *out = *r;
  return r.has_value();
}

void ColourMixer::add(const glm::dvec3& rgb, double alpha) {
  if (!(alpha > 0.0)) return;
  weighted_ += rgb * alpha;
  sum_ += alpha;
  max_ = std::max(max_, alpha);
}

glm::dvec4 ColourMixer::result() const {
  if (sum_ <= 0.0) return glm::dvec4(0.0);
  const double a = rule_ == CombineRule::Additive ? std::min(1.0, sum_) : max_;
  return glm::dvec4(weighted_ / sum_, a);
}

namespace {
Widget pointsWidget(const std::vector<ControlPoint>& points) {
  Widget w;
  w.shape = WidgetShape::Points;
  w.opacity = 1.0;
  for (const ControlPoint& p : points) {
    w.opacityPoints.push_back({p.value, p.rgba.a});
    w.colourPoints.push_back({p.value, glm::dvec3(p.rgba)});
  }
  return w;
}

bool drawn(const Widget& w) { return w.enabled && w.role == WidgetRole::Visual; }

// Tables clamp to their end entries, so the ends must lie strictly outside every widget's key
// range: a box [lo, hi] is 1 at lo itself, and a table starting there would make everything
// below lo opaque. A margin of 1e-3 of the range puts the end entries on the constant side.
glm::dvec2 padded(glm::dvec2 r) {
  const double margin = std::max(1e-3 * (r.y - r.x), 1e-9 * std::max(1.0, std::abs(r.x)));
  if (r.y <= r.x) return {r.x - 0.5, r.x + 0.5};
  return {r.x - margin, r.y + margin};
}

double distanceToRange(double x, glm::dvec2 r) {
  return x < r.x ? r.x - x : (x > r.y ? x - r.y : 0.0);
}
}  // namespace

TransferFunction::TransferFunction(std::vector<ControlPoint> points, std::string name)
    : name_(std::move(name)) {
  if (points.empty()) throw Error("transfer function '" + name_ + "' has no control points");
  widgets_.push_back(pointsWidget(points));
  widgets_.back().validate("transfer function '" + name_ + "'");
}

TransferFunction::TransferFunction(std::vector<Widget> widgets, CombineRule rule, std::string name)
    : widgets_(std::move(widgets)), rule_(rule), name_(std::move(name)) {
  // Stacking order decides the list order (and so the order of the GPU's widget array);
  // stable, so equal z keeps the file's order.
  std::stable_sort(widgets_.begin(), widgets_.end(),
                   [](const Widget& a, const Widget& b) { return a.z < b.z; });
  for (std::size_t i = 0; i < widgets_.size(); ++i) {
    const Widget& w = widgets_[i];
    w.validate("transfer function '" + name_ + "', widget " + std::to_string(i) +
               (w.label.empty() ? "" : " ('" + w.label + "')"));
    if (w.is2D()) {
      if (axes_ != WidgetAxes::Value && axes_ != w.axes)
        throw Error("transfer function '" + name_ + "' mixes 2D widgets over " +
                    axesName(axes_) + " and over " + axesName(w.axes) +
                    "; one function has one pair of axes");
      axes_ = w.axes;
    }
  }
}

glm::dvec4 TransferFunction::evaluate(double x, double y) const {
  ColourMixer mix(rule_);
  for (const Widget& w : widgets_)
    if (drawn(w)) mix.add(w.colourAt(x), w.opacityAt(x, y));
  glm::dvec4 c = mix.result();
  if (c.a > 0.0) return c;
  // Where nothing is opaque the colour is invisible, but tables interpolate it towards their
  // opaque neighbours: give it the colour of the nearest widget, as a hand-drawn table would.
  const Widget* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const Widget& w : widgets_) {
    if (!drawn(w)) continue;
    const double d = distanceToRange(x, w.keyRange());
    if (d < best) {
      best = d;
      nearest = &w;
    }
  }
  return nearest ? glm::dvec4(nearest->colourAt(x), 0.0) : glm::dvec4(0.0);
}

glm::dvec2 TransferFunction::valueDomain() const {
  glm::dvec2 r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Widget& w : widgets_) {
    if (!drawn(w)) continue;
    const glm::dvec2 k = w.keyRange();
    r = {std::min(r.x, k.x), std::max(r.y, k.y)};
  }
  if (!(r.x <= r.y)) return {0.0, 1.0};
  return padded(r);
}

glm::dvec2 TransferFunction::yDomain() const {
  glm::dvec2 r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Widget& w : widgets_) {
    if (!drawn(w) || !w.is2D()) continue;
    const glm::dvec2 k = w.yRange();
    r = {std::min(r.x, k.x), std::max(r.y, k.y)};
  }
  if (!(r.x <= r.y)) return {0.0, 1.0};
  r = padded(r);
  if (axes_ == WidgetAxes::ValueGradient) r.x = std::max(r.x, 0.0);  // magnitudes are >= 0
  return r;
}

double TransferFunction::maxOpacity(double x0, double x1) const {
  double m = 0.0, sum = 0.0;
  for (const Widget& w : widgets_) {
    if (!drawn(w)) continue;
    const double a = w.maxOpacity(x0, x1);
    m = std::max(m, a);
    sum += a;
  }
  return rule_ == CombineRule::Additive ? std::min(1.0, sum) : m;
}

TfLut TransferFunction::bake(int n) const {
  if (n < 2) throw Error("transfer function table needs at least 2 entries");
  if (is2D())
    throw Error("transfer function '" + name_ + "' is 2D (over " + axesName(axes_) +
                "); it bakes to a 2D table");
  TfLut lut;
  const glm::dvec2 d = valueDomain();
  lut.lo = d.x;
  lut.hi = d.y;
  lut.rgba.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const double v = lut.lo + (lut.hi - lut.lo) * i / (n - 1);
    lut.rgba[std::size_t(i)] = glm::vec4(evaluate(v));
  }
  return lut;
}

TfLut2D TransferFunction::bake2D(int nx, int ny) const {
  if (nx < 2 || ny < 2) throw Error("a 2D transfer function table needs at least 2x2 entries");
  if (std::int64_t(nx) * ny > (std::int64_t(1) << 24))
    throw Error("a 2D transfer function table of " + std::to_string(nx) + "x" +
                std::to_string(ny) + " entries is over the limit of 2^24");
  TfLut2D t;
  const glm::dvec2 dx = valueDomain(), dy = yDomain();
  t.xlo = dx.x;
  t.xhi = dx.y;
  t.ylo = dy.x;
  t.yhi = dy.y;
  t.nx = nx;
  t.ny = ny;
  t.rgba.resize(std::size_t(nx) * std::size_t(ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = t.xlo + (t.xhi - t.xlo) * i / (nx - 1);
      const double y = t.ylo + (t.yhi - t.ylo) * j / (ny - 1);
      t.rgba[std::size_t(j) * std::size_t(nx) + std::size_t(i)] = glm::vec4(evaluate(x, y));
    }
  return t;
}

std::vector<std::string> TransferFunction::labels() const {
  std::vector<std::string> l;
  for (const Widget& w : widgets_)
    if (w.enabled && !w.label.empty()) l.push_back(w.label);
  std::sort(l.begin(), l.end());
  l.erase(std::unique(l.begin(), l.end()), l.end());
  return l;
}

int table2DRows(WidgetAxes axes, int n) {
  return std::max(2, axes == WidgetAxes::TwoChannels ? n / 2 : n / 4);
}

TableCoordinate tableCoordinate(double value, double lo, double hi, int n) {
  const double x = std::clamp((value - lo) / (hi - lo) * (n - 1), 0.0, double(n - 1));
  const int i = std::min(int(x), n - 2);
  return {i, x - i};
}

glm::dvec4 TfLut::sample(double value) const {
  const auto [i, t] = tableCoordinate(value, lo, hi, int(rgba.size()));
  return glm::dvec4(rgba[std::size_t(i)]) * (1.0 - t) + glm::dvec4(rgba[std::size_t(i + 1)]) * t;
}

double TfLut::maxOpacity(double a, double b) const {
  const int n = int(rgba.size());
  auto index = [&](double v) { return std::clamp((v - lo) / (hi - lo) * (n - 1), 0.0, n - 1.0); };
  const int i0 = int(std::floor(index(std::min(a, b))));
  const int i1 = int(std::ceil(index(std::max(a, b))));
  double m = 0.0;
  for (int i = i0; i <= i1; ++i) m = std::max(m, double(rgba[std::size_t(i)].a));
  return m;
}

TfLut TfLut::withCorrectedOpacity(double stepInUnits) const {
  TfLut out = *this;
  for (auto& e : out.rgba) e.a = float(correctedOpacity(double(e.a), stepInUnits));
  return out;
}

glm::dvec4 TfLut2D::sample(double x, double y) const {
  const auto [i, tx] = tableCoordinate(x, xlo, xhi, nx);
  const auto [j, ty] = tableCoordinate(y, ylo, yhi, ny);
  auto at = [&](int a, int b) {
    return glm::dvec4(rgba[std::size_t(b) * std::size_t(nx) + std::size_t(a)]);
  };
  return (at(i, j) * (1 - tx) + at(i + 1, j) * tx) * (1 - ty) +
         (at(i, j + 1) * (1 - tx) + at(i + 1, j + 1) * tx) * ty;
}

double TfLut2D::maxOpacity(double x0, double x1) const {
  auto index = [&](double v) {
    return std::clamp((v - xlo) / (xhi - xlo) * (nx - 1), 0.0, nx - 1.0);
  };
  const int i0 = int(std::floor(index(std::min(x0, x1))));
  const int i1 = int(std::ceil(index(std::max(x0, x1))));
  double m = 0.0;
  for (int j = 0; j < ny; ++j)
    for (int i = i0; i <= i1; ++i)
      m = std::max(m, double(rgba[std::size_t(j) * std::size_t(nx) + std::size_t(i)].a));
  return m;
}

TfLut2D TfLut2D::withCorrectedOpacity(double stepInUnits) const {
  TfLut2D out = *this;
  for (auto& e : out.rgba) e.a = float(correctedOpacity(double(e.a), stepInUnits));
  return out;
}

}  // namespace easel
