#include "data/phantom/air_pocket_phantom.h"

#include <algorithm>
#include <cstdint>

#include <glm/geometric.hpp>

#include "data/phantom/segment_distance.h"

namespace easel {

namespace {
double sq(double x) { return x * x; }

// Centres in units of the half extents (hx, hy, hz), radii in units of the smallest of them.
constexpr double kBodyX = 0.90, kBodyY = 0.62;      // skin
constexpr double kMuscleX = 0.82, kMuscleY = 0.55;  // inner edge of the fat layer
constexpr glm::dvec3 kBloodCentre{0.20, -0.05, 0.0};
constexpr glm::dvec3 kBloodSemi{0.42, 0.34, 0.60};
// Placed so that in a cubic box each pocket has about 0.05 or more (3 voxels at 128^3) of blood
// around it, towards the blood's surface and towards the other pockets.
struct UnitSphere {
  glm::dvec3 centre;
  double radius;
};
constexpr UnitSphere kBloodPockets[] = {
    {{0.20, -0.05, 0.22}, 0.12}, {{0.38, 0.05, -0.18}, 0.09}, {{0.02, -0.16, -0.24}, 0.07},
    {{0.02, -0.10, 0.38}, 0.06}, {{0.12, 0.07, -0.36}, 0.05}, {{0.46, -0.12, 0.08}, 0.04},
    {{0.00, 0.10, 0.12}, 0.035}};
// On the other side of the body, so far from the blood that at 128^3 no cube of 16 voxels (the
// largest NMD block) holds both. The airway is oblique so that voxel counts average over its
// cross-sections, and it ends inside the box so that its volume is analytic.
constexpr glm::dvec3 kAirwayA{-0.60, 0.02, -0.45}, kAirwayB{-0.56, 0.10, 0.45};
constexpr double kAirwayR = 0.06;
constexpr UnitSphere kTissuePockets[] = {{{-0.45, 0.30, -0.70}, 0.05}};
}  // namespace

const char* airKindName(AirKind k) {
  switch (k) {
    case AirKind::None: return "none";
    case AirKind::Outside: return "outside";
    case AirKind::PocketInBlood: return "pocket-in-blood";
    case AirKind::PocketInTissue: return "pocket-in-tissue";
  }
  return "?";
}

AirPocketPhantom::AirPocketPhantom(const PhantomOptions& options)
    : PhantomTruth(options), h_(halfExtent()) {
  const double hMin = std::min({h_.x, h_.y, h_.z});
  bloodCentre_ = kBloodCentre * h_;
  bloodSemi_ = kBloodSemi * h_;
  for (const UnitSphere& s : kBloodPockets)
    bloodPockets_.push_back({s.centre * h_, s.radius * hMin});
  airway_ = {kAirwayA * h_, kAirwayB * h_, kAirwayR * hMin};
  for (const UnitSphere& s : kTissuePockets)
    tissuePockets_.push_back({s.centre * h_, s.radius * hMin});
}

AirPocketPhantom::Part AirPocketPhantom::classify(glm::dvec3 p) const {
  if (sq(p.x / (kBodyX * h_.x)) + sq(p.y / (kBodyY * h_.y)) > 1.0) return Part::Outside;
  auto inSphere = [&](const Sphere& s) {
    const glm::dvec3 d = p - s.centre;
    return glm::dot(d, d) <= s.radius * s.radius;
  };
  const glm::dvec3 e = (p - bloodCentre_) / bloodSemi_;
  if (glm::dot(e, e) <= 1.0) {
    // The pockets lie inside the blood region, so only points in it need testing.
    for (const Sphere& s : bloodPockets_)
      if (inSphere(s)) return Part::BloodPocket;
    return Part::Blood;
  }
  if (segmentDistanceSquared(p, airway_.a, airway_.b) <= airway_.radius * airway_.radius)
    return Part::TissuePocket;
  for (const Sphere& s : tissuePockets_)
    if (inSphere(s)) return Part::TissuePocket;
  if (sq(p.x / (kMuscleX * h_.x)) + sq(p.y / (kMuscleY * h_.y)) > 1.0) return Part::Fat;
  return Part::Soft;
}

Material AirPocketPhantom::material(glm::dvec3 p) const {
  switch (classify(p)) {
    case Part::Outside:
    case Part::BloodPocket:
    case Part::TissuePocket: return Material::Air;
    case Part::Fat: return Material::Fat;
    case Part::Soft: return Material::SoftTissue;
    case Part::Blood: return Material::Blood;
  }
  return Material::Air;
}

double AirPocketPhantom::hu(glm::dvec3 p) const {
  switch (material(p)) {
    case Material::Fat: return kFatHU;
    case Material::SoftTissue: return kSoftTissueHU;
    case Material::Blood: return kBloodHU;
    default: return kAirHU;
  }
}

AirKind AirPocketPhantom::airKind(glm::dvec3 p) const {
  switch (classify(p)) {
    case Part::Outside: return AirKind::Outside;
    case Part::BloodPocket: return AirKind::PocketInBlood;
    case Part::TissuePocket: return AirKind::PocketInTissue;
    default: return AirKind::None;
  }
}

Volume AirPocketPhantom::sampleAirKinds() const {
  const auto& d = options().dims;
  Volume v(d, VoxelType::U8);
  v.voxelToWorld = voxelToWorld();
  v.source = "phantom:" + name() + " " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
             std::to_string(d[2]) + " air kinds";
  auto* out = v.as<std::uint8_t>();
  std::size_t n = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) out[n++] = std::uint8_t(airKind(voxelCentre(i, j, k)));
  v.invalidateStatistics();
  return v;
}

glm::dvec3 AirPocketPhantom::softTissuePoint() const { return glm::dvec3(-0.30, -0.30, 0.0) * h_; }
glm::dvec3 AirPocketPhantom::fatPoint() const { return glm::dvec3(0.0, -0.585, 0.0) * h_; }
glm::dvec3 AirPocketPhantom::outsidePoint() const { return glm::dvec3(0.95, 0.95, 0.0) * h_; }

}  // namespace easel
