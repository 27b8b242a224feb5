#include "data/phantom/dual_energy_phantom.h"

#include <algorithm>
#include <cmath>

#include "data/error.h"
#include "data/phantom/random.h"

namespace easel {

namespace {
constexpr std::uint64_t kDualNoiseStream = 0x64756E6F697365ull;  // "dunoise"

// Layout, in units of m (the smaller in-plane half extent) unless said otherwise.
constexpr double kBodySemiX = 0.92, kBodySemiY = 0.80;  // of hx and hy
constexpr double kFatThickness = 0.08;
constexpr double kInsertRadius = 0.14;
constexpr double kRingRadius = 0.5;

// HU at (80 kV, 140 kV); see the header.
constexpr double kAirHU[2] = {-1000.0, -1000.0};
constexpr double kFatHU[2] = {-110.0, -85.0};
constexpr double kSoftTissueHU[2] = {50.0, 45.0};
constexpr double kBloodHU[2] = {40.0, 38.0};
constexpr double kIodineHUPerMg[2] = {25.0, 13.0};
constexpr double kHydroxyapatiteHUPerMg[2] = {1.45, 0.95};

void checkChannel(int channel) {
  if (channel != 0 && channel != 1)
    throw Error("the dual-energy phantom has channels 0 (80 kV) and 1 (140 kV), got channel " +
                std::to_string(channel));
}

bool insideEllipse(glm::dvec2 p, glm::dvec2 semiAxes) {
  const glm::dvec2 q = p / semiAxes;
  return q.x * q.x + q.y * q.y < 1.0;
}

std::string describe(const PhantomOptions& o) {
  std::string s = "phantom:dual-energy " + std::to_string(o.dims[0]) + "x" +
                  std::to_string(o.dims[1]) + "x" + std::to_string(o.dims[2]) +
                  " seed=" + std::to_string(o.seed);
  if (o.noiseHU > 0.0) s += " noise=" + std::to_string(o.noiseHU) + "HU";
  return s;
}
}  // namespace

DualEnergyPhantom::DualEnergyPhantom(const PhantomOptions& options) : PhantomTruth(options) {
  const glm::dvec3 h = halfExtent();
  const double m = std::min(h.x, h.y);
  body_ = {kBodySemiX * h.x, kBodySemiY * h.y};
  fat_ = kFatThickness * m;
  insertRadius_ = kInsertRadius * m;
  inserts_.push_back({{0.0, 0.0}, Material::Blood, 0.0});
  for (int n = 0; n < 8; ++n) {
    const double a = 2.0 * M_PI * n / 8.0;
    const glm::dvec2 c = kRingRadius * m * glm::dvec2(std::cos(a), std::sin(a));
    if (n % 2 == 0)
      inserts_.push_back({c, Material::Iodine, kIodineMgPerMl[std::size_t(n / 2)]});
    else
      inserts_.push_back({c, Material::Bone, kBoneMgPerMl[std::size_t(n / 2)]});
  }
}

DualEnergyPhantom::Composition DualEnergyPhantom::compositionAt(glm::dvec3 p) const {
  const glm::dvec2 xy(p.x, p.y);
  if (!insideEllipse(xy, body_)) return {Material::Air, 0.0};
  if (!insideEllipse(xy, body_ - glm::dvec2(fat_))) return {Material::Fat, 0.0};
  for (const DualEnergyInsert& insert : inserts_) {
    const glm::dvec2 d = xy - insert.centre;
    if (d.x * d.x + d.y * d.y < insertRadius_ * insertRadius_)
      return {insert.material, insert.concentration};
  }
  return {Material::SoftTissue, 0.0};
}

double DualEnergyPhantom::modelHU(Material m, double concentration, int channel) {
  checkChannel(channel);
  const auto c = std::size_t(channel);
  switch (m) {
    case Material::Air:
      return kAirHU[c];
    case Material::Fat:
      return kFatHU[c];
    case Material::SoftTissue:
      return kSoftTissueHU[c];
    case Material::Blood:
      return kBloodHU[c];
    case Material::Iodine:
      return kBloodHU[c] + kIodineHUPerMg[c] * concentration;
    case Material::Bone:
      return kSoftTissueHU[c] + kHydroxyapatiteHUPerMg[c] * concentration;
    default:
      break;
  }
  throw Error(std::string("the dual-energy phantom has no ") + materialName(m) +
              "; its materials are air, fat, soft tissue, blood, iodine and bone");
}

Material DualEnergyPhantom::material(glm::dvec3 p) const { return compositionAt(p).material; }

double DualEnergyPhantom::huAt(glm::dvec3 p, int channel) const {
  const Composition c = compositionAt(p);
  return modelHU(c.material, c.concentration, channel);
}

double DualEnergyPhantom::concentrationAt(glm::dvec3 p) const {
  return compositionAt(p).concentration;
}

glm::dvec3 DualEnergyPhantom::subSample(int i, int j, int k, int sx, int sy, int sz) const {
  const glm::dvec3 offset = (glm::dvec3(sx, sy, sz) + 0.5) / double(kSubSamples) - 0.5;
  return voxelCentre(i, j, k) + offset * options().spacing;
}

double DualEnergyPhantom::voxelMeanHU(int i, int j, int k, int channel) const {
  checkChannel(channel);
  double sum = 0.0;
  for (int sz = 0; sz < kSubSamples; ++sz)
    for (int sy = 0; sy < kSubSamples; ++sy)
      for (int sx = 0; sx < kSubSamples; ++sx) sum += huAt(subSample(i, j, k, sx, sy, sz), channel);
  return sum / (kSubSamples * kSubSamples * kSubSamples);
}

std::array<DualEnergyPhantom::Composition,
           DualEnergyPhantom::kSubSamples * DualEnergyPhantom::kSubSamples>
DualEnergyPhantom::columnSubSamples(int i, int j) const {
  std::array<Composition, kSubSamples * kSubSamples> out;
  for (int sy = 0; sy < kSubSamples; ++sy)
    for (int sx = 0; sx < kSubSamples; ++sx)
      out[std::size_t(sy * kSubSamples + sx)] = compositionAt(subSample(i, j, 0, sx, sy, 0));
  return out;
}

Volume DualEnergyPhantom::sampleDualEnergy() const {
  const auto& d = options().dims;
  const std::size_t plane = std::size_t(d[0]) * std::size_t(d[1]);
  // Sub-sample means of one slice; every slice is the same.
  std::vector<double> mean(plane * kChannels);
  for (int j = 0; j < d[1]; ++j)
    for (int i = 0; i < d[0]; ++i) {
      const auto subs = columnSubSamples(i, j);
      for (int c = 0; c < kChannels; ++c) {
        double sum = 0.0;
        for (const Composition& s : subs) sum += modelHU(s.material, s.concentration, c);
        mean[(std::size_t(j) * std::size_t(d[0]) + std::size_t(i)) * kChannels + std::size_t(c)] =
            sum / double(subs.size());
      }
    }

  Volume v(d, VoxelType::I16, kChannels);
  v.voxelToWorld = voxelToWorld();
  v.source = describe(options()) + " (80 kV, 140 kV)";
  for (int c = 0; c < kChannels; ++c)
    v.channels.push_back({kChannelNames[std::size_t(c)], 1.0, 0.0});
  PhantomRandom rng(options().seed, kDualNoiseStream);
  auto* out = v.as<std::int16_t>();
  const std::size_t n = voxelCount();
  for (std::size_t voxel = 0; voxel < n; ++voxel)
    for (int c = 0; c < kChannels; ++c) {
      double x = mean[(voxel % plane) * kChannels + std::size_t(c)];
      const double sigma = options().noiseHU * kNoiseScale[std::size_t(c)];
      if (sigma > 0.0) x += sigma * rng.normal();
      out[voxel * kChannels + std::size_t(c)] =
          std::int16_t(std::clamp(std::round(x), -32768.0, 32767.0));
    }
  v.invalidateStatistics();
  return v;
}

Volume DualEnergyPhantom::sampleInteriorMaterials() const {
  const auto& d = options().dims;
  const std::size_t plane = std::size_t(d[0]) * std::size_t(d[1]);
  std::vector<std::uint8_t> slice(plane);
  for (int j = 0; j < d[1]; ++j)
    for (int i = 0; i < d[0]; ++i) {
      const auto subs = columnSubSamples(i, j);
      const bool pure =
          std::all_of(subs.begin(), subs.end(), [&](const Composition& s) { return s == subs[0]; });
      slice[std::size_t(j) * std::size_t(d[0]) + std::size_t(i)] =
          pure ? std::uint8_t(subs[0].material) : kMixedLabel;
    }
  Volume v(d, VoxelType::U8);
  v.voxelToWorld = voxelToWorld();
  v.source = describe(options()) + " interior materials";
  auto* out = v.as<std::uint8_t>();
  for (std::size_t voxel = 0; voxel < voxelCount(); ++voxel) out[voxel] = slice[voxel % plane];
  v.invalidateStatistics();
  return v;
}

}  // namespace easel
