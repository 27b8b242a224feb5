#include "tf/transfer_function.h"

#include <algorithm>
#include <cmath>

#include "data/error.h"
#include "tf/opacity_correction.h"

namespace easel {

TransferFunction::TransferFunction(std::vector<ControlPoint> points, std::string name)
    : points_(std::move(points)), name_(std::move(name)) {
  if (points_.empty()) throw Error("transfer function '" + name_ + "' has no control points");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const ControlPoint& p = points_[i];
    if (!std::isfinite(p.value))
      throw Error("transfer function '" + name_ + "': control point " + std::to_string(i) +
                  " has a non-finite value");
    for (int c = 0; c < 4; ++c)
      if (!(p.rgba[c] >= 0.0 && p.rgba[c] <= 1.0))
        throw Error("transfer function '" + name_ + "': control point " + std::to_string(i) +
                    " has colour/opacity outside [0, 1]");
    if (i > 0 && p.value < points_[i - 1].value)
      throw Error("transfer function '" + name_ + "': control point values must not decrease (" +
                  std::to_string(points_[i - 1].value) + " then " + std::to_string(p.value) + ")");
  }
}

glm::dvec4 TransferFunction::evaluate(double v) const {
  if (points_.empty()) return glm::dvec4(0.0);
  if (v <= points_.front().value) return points_.front().rgba;
  if (v >= points_.back().value) return points_.back().rgba;
  auto it = std::upper_bound(points_.begin(), points_.end(), v,
                             [](double x, const ControlPoint& p) { return x < p.value; });
  const ControlPoint& b = *it;
  const ControlPoint& a = *(it - 1);
  const double span = b.value - a.value;
  if (span <= 0.0) return b.rgba;
  const double t = (v - a.value) / span;
  return a.rgba + (b.rgba - a.rgba) * t;
}

TfLut TransferFunction::bake(int n) const {
  if (n < 2) throw Error("transfer function table needs at least 2 entries");
  TfLut lut;
  lut.lo = points_.front().value;
  lut.hi = points_.back().value;
  if (lut.hi <= lut.lo) lut.hi = lut.lo + 1.0;
  lut.rgba.resize(n);
  for (int i = 0; i < n; ++i) {
    const double v = lut.lo + (lut.hi - lut.lo) * i / (n - 1);
    lut.rgba[i] = glm::vec4(evaluate(v));
  }
  return lut;
}

glm::dvec4 TfLut::sample(double value) const {
  const int n = int(rgba.size());
  double x = (value - lo) / (hi - lo) * (n - 1);
  x = std::clamp(x, 0.0, double(n - 1));
  const int i = std::min(int(x), n - 2);
  const double t = x - i;
  return glm::dvec4(rgba[i]) * (1.0 - t) + glm::dvec4(rgba[i + 1]) * t;
}

double TfLut::maxOpacity(double a, double b) const {
  const int n = int(rgba.size());
  auto index = [&](double v) { return std::clamp((v - lo) / (hi - lo) * (n - 1), 0.0, n - 1.0); };
  const int i0 = int(std::floor(index(std::min(a, b))));
  const int i1 = int(std::ceil(index(std::max(a, b))));
  double m = 0.0;
  for (int i = i0; i <= i1; ++i) m = std::max(m, double(rgba[i].a));
  return m;
}

TfLut TfLut::withCorrectedOpacity(double stepInUnits) const {
  TfLut out = *this;
  for (auto& e : out.rgba) e.a = float(correctedOpacity(double(e.a), stepInUnits));
  return out;
}

namespace {
ControlPoint cp(double v, double r, double g, double b, double a) { return {v, {r, g, b, a}}; }
}  // namespace

TransferFunction presetTransferFunction(const std::string& name) {
  // HU anchors from common CT windowing practice; opacities are per mm of ray.
  if (name == "ct-bone")
    return TransferFunction({cp(150, 0.9, 0.8, 0.6, 0.0), cp(300, 0.95, 0.9, 0.8, 0.15),
                             cp(1000, 1.0, 1.0, 0.95, 0.6), cp(3000, 1.0, 1.0, 1.0, 0.8)},
                            name);
  if (name == "ct-soft-tissue")
    return TransferFunction({cp(-200, 0.7, 0.4, 0.3, 0.0), cp(0, 0.8, 0.5, 0.4, 0.02),
                             cp(100, 0.9, 0.6, 0.5, 0.05), cp(300, 1.0, 0.9, 0.8, 0.3),
                             cp(1500, 1.0, 1.0, 1.0, 0.6)},
                            name);
  if (name == "ct-lung")
    return TransferFunction({cp(-1000, 0.3, 0.5, 0.9, 0.0), cp(-900, 0.4, 0.6, 1.0, 0.02),
                             cp(-600, 0.7, 0.8, 1.0, 0.05), cp(-400, 0.9, 0.6, 0.5, 0.0)},
                            name);
  if (name == "ct-vessels")
    return TransferFunction({cp(100, 0.8, 0.1, 0.1, 0.0), cp(200, 0.9, 0.2, 0.15, 0.2),
                             cp(500, 1.0, 0.6, 0.5, 0.5), cp(1200, 1.0, 1.0, 0.95, 0.8)},
                            name);
  if (name == "ct-skin")
    return TransferFunction({cp(-500, 0.9, 0.7, 0.6, 0.0), cp(-200, 0.95, 0.75, 0.65, 0.3),
                             cp(200, 1.0, 0.85, 0.75, 0.5)},
                            name);
  if (name == "mr-default")
    return TransferFunction({cp(0, 0.0, 0.0, 0.0, 0.0), cp(80, 0.6, 0.5, 0.4, 0.02),
                             cp(200, 1.0, 0.95, 0.9, 0.2), cp(255, 1.0, 1.0, 1.0, 0.4)},
                            name);
  if (name == "ramp")  // generic 8-bit data (bonsai, engine)
    return TransferFunction({cp(0, 0.0, 0.0, 0.0, 0.0), cp(40, 0.4, 0.6, 0.3, 0.0),
                             cp(120, 0.8, 0.7, 0.4, 0.1), cp(255, 1.0, 1.0, 1.0, 0.6)},
                            name);
  std::string names;
  for (const auto& n : presetNames()) names += (names.empty() ? "" : ", ") + n;
  throw Error("unknown transfer-function preset '" + name + "' (known: " + names + ")");
}

std::vector<std::string> presetNames() {
  return {"ct-bone", "ct-soft-tissue", "ct-lung", "ct-vessels", "ct-skin", "mr-default", "ramp"};
}

}  // namespace easel
