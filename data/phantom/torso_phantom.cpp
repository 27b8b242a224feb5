#include "data/phantom/torso_phantom.h"

#include <algorithm>
#include <cmath>

#include "data/phantom/segment_distance.h"

namespace easel {

namespace {
double sq(double x) { return x * x; }

// Squared normalised radius of (x, y) in an axis-aligned ellipse: < 1 inside.
double ellipse(double x, double y, double cx, double cy, double ax, double ay) {
  return sq((x - cx) / ax) + sq((y - cy) / ay);
}

// Everything below is in units of the half extents (hx, hy, hz) or of hMin for round sections.
constexpr double kBodyX = 0.90, kBodyY = 0.62;      // skin
constexpr double kMuscleX = 0.82, kMuscleY = 0.55;  // inner edge of the fat layer
constexpr double kLungX = 0.40, kLungY = 0.02, kLungZ = 0.12;
constexpr double kLungSemiLeft = 0.30, kLungSemiRight = 0.32, kLungSemiY = 0.38, kLungSemiZ = 0.75;
constexpr double kHeartX = 0.10, kHeartY = -0.20, kHeartZ = -0.05;
constexpr double kHeartSemiX = 0.24, kHeartSemiY = 0.22, kHeartSemiZ = 0.24;
constexpr double kAortaX = 0.12, kAortaY = 0.16, kAortaR = 0.06;
constexpr double kSpineY = 0.34, kSpineSemiX = 0.12, kSpineSemiY = 0.10;
constexpr double kSpinousY = 0.47, kSpinousSemiX = 0.035, kSpinousSemiY = 0.06;
constexpr double kVertebraPeriod = 0.25, kVertebraBoneFraction = 0.75, kCorticalFrom = 0.75;
constexpr double kRibA = 0.76, kRibB = 0.51, kRibR = 0.025;
constexpr double kRibFirst = -0.5, kRibPeriod = 0.2;
constexpr int kRibCount = 7;
constexpr double kSternumGap = 0.22;
}  // namespace

TorsoPhantom::TorsoPhantom(const PhantomOptions& options)
    : PhantomTruth(options), h_(halfExtent()), hMin_(std::min(h_.x, h_.y)) {
  auto at = [&](double u, double v, double w) { return glm::dvec3(u * h_.x, v * h_.y, w * h_.z); };
  const glm::dvec3 carina = at(0.0, -0.02, 0.45);
  const glm::dvec3 left = at(0.26, 0.0, 0.25), right = at(-0.26, 0.0, 0.28);
  // The trachea starts above the box so that it is cut by the top slice like a real scan.
  airways_ = {
      {at(0.0, -0.02, 1.2), carina, 0.06 * hMin_},
      {carina, left, 0.040 * hMin_},
      {carina, right, 0.042 * hMin_},
      {left, at(0.45, -0.12, 0.05), 0.028 * hMin_},
      {left, at(0.40, 0.10, 0.50), 0.028 * hMin_},
      {right, at(-0.46, -0.12, 0.08), 0.028 * hMin_},
      {right, at(-0.42, 0.10, 0.52), 0.028 * hMin_},
  };
}

bool TorsoPhantom::inAirway(glm::dvec3 p) const {
  for (const Capsule& c : airways_)
    if (segmentDistanceSquared(p, c.a, c.b) <= c.radius * c.radius) return true;
  return false;
}

bool TorsoPhantom::inRib(glm::dvec3 p) const {
  if (p.y < 0.0 && std::abs(p.x) < kSternumGap * h_.x) return false;
  const double A = kRibA * h_.x, B = kRibB * h_.y;
  const double e = std::sqrt(sq(p.x / A) + sq(p.y / B));
  if (e == 0.0) return false;
  // First-order distance to the ellipse: (e - 1) / |grad e|; exact for a circle, and the
  // ground truth is this formula, not the exact ellipse distance.
  const double grad = std::sqrt(sq(p.x / (A * A)) + sq(p.y / (B * B))) / e;
  const double dr = (e - 1.0) / grad;
  const double period = kRibPeriod * h_.z;
  const int k = std::clamp(int(std::lround((p.z - kRibFirst * h_.z) / period)), 0, kRibCount - 1);
  const double dz = p.z - (kRibFirst * h_.z + k * period);
  return dr * dr + dz * dz <= sq(kRibR * hMin_);
}

TorsoPhantom::Part TorsoPhantom::classify(glm::dvec3 p) const {
  const double x = p.x, y = p.y, z = p.z;
  if (ellipse(x, y, 0, 0, kBodyX * h_.x, kBodyY * h_.y) > 1.0) return Part::Outside;

  const double period = kVertebraPeriod * h_.z;
  const bool vertebraLevel =
      std::abs(z - std::round(z / period) * period) <= 0.5 * kVertebraBoneFraction * period;
  if (vertebraLevel) {
    const double body = ellipse(x, y, 0, kSpineY * h_.y, kSpineSemiX * h_.x, kSpineSemiY * h_.y);
    if (body <= 1.0) return body > sq(kCorticalFrom) ? Part::Cortical : Part::Cancellous;
    if (ellipse(x, y, 0, kSpinousY * h_.y, kSpinousSemiX * h_.x, kSpinousSemiY * h_.y) <= 1.0)
      return Part::Cortical;
  }
  if (inRib(p)) return Part::Rib;
  if (inAirway(p)) return Part::Airway;

  if (ellipse(x, y, kAortaX * h_.x, kAortaY * h_.y, kAortaR * hMin_, kAortaR * hMin_) <= 1.0)
    return Part::Blood;
  if (ellipse(x, y, kHeartX * h_.x, kHeartY * h_.y, kHeartSemiX * h_.x, kHeartSemiY * h_.y) +
          sq((z - kHeartZ * h_.z) / (kHeartSemiZ * h_.z)) <=
      1.0)
    return Part::Blood;

  const double lungZ = sq((z - kLungZ * h_.z) / (kLungSemiZ * h_.z));
  if (ellipse(x, y, kLungX * h_.x, kLungY * h_.y, kLungSemiLeft * h_.x, kLungSemiY * h_.y) +
              lungZ <=
          1.0 ||
      ellipse(x, y, -kLungX * h_.x, kLungY * h_.y, kLungSemiRight * h_.x, kLungSemiY * h_.y) +
              lungZ <=
          1.0)
    return Part::Lung;

  if (ellipse(x, y, 0, 0, kMuscleX * h_.x, kMuscleY * h_.y) > 1.0) return Part::Fat;
  return Part::Soft;
}

Material TorsoPhantom::material(glm::dvec3 p) const {
  switch (classify(p)) {
    case Part::Outside:
    case Part::Airway: return Material::Air;
    case Part::Fat: return Material::Fat;
    case Part::Soft: return Material::SoftTissue;
    case Part::Lung: return Material::Lung;
    case Part::Blood: return Material::Blood;
    case Part::Cortical:
    case Part::Cancellous:
    case Part::Rib: return Material::Bone;
  }
  return Material::Air;
}

double TorsoPhantom::hu(glm::dvec3 p) const {
  switch (classify(p)) {
    case Part::Outside:
    case Part::Airway: return kAirHU;
    case Part::Fat: return kFatHU;
    case Part::Soft: return kSoftTissueHU;
    case Part::Lung: return kLungHU;
    case Part::Blood: return options().contrast ? kContrastBloodHU : kBloodHU;
    case Part::Cortical: return kCorticalBoneHU;
    case Part::Cancellous: return kCancellousBoneHU;
    case Part::Rib: return kRibHU;
  }
  return kAirHU;
}

glm::dvec3 TorsoPhantom::heartCentre() const {
  return {kHeartX * h_.x, kHeartY * h_.y, kHeartZ * h_.z};
}
glm::dvec3 TorsoPhantom::leftLungCentre() const {
  return {kLungX * h_.x, kLungY * h_.y, kLungZ * h_.z};
}
glm::dvec3 TorsoPhantom::rightLungCentre() const {
  return {-kLungX * h_.x, kLungY * h_.y, kLungZ * h_.z};
}
glm::dvec3 TorsoPhantom::vertebraCentre() const { return {0.0, kSpineY * h_.y, 0.0}; }
glm::dvec3 TorsoPhantom::tracheaPoint() const { return {0.0, -0.02 * h_.y, 0.7 * h_.z}; }

}  // namespace easel
