#include "data/phantom/phantom.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "data/error.h"
#include "data/phantom/air_pocket_phantom.h"
#include "data/phantom/dual_energy_phantom.h"
#include "data/phantom/partial_volume_phantom.h"
#include "data/phantom/random.h"
#include "data/phantom/sinus_phantom.h"
#include "data/phantom/torso_phantom.h"
#include "data/phantom/vessel_phantom.h"

namespace easel {

namespace {
constexpr std::uint64_t kNoiseStream = 0x6E6F697365ull;  // "noise"

void validate(const PhantomOptions& o) {
  for (int a = 0; a < 3; ++a) {
    if (o.dims[a] <= 0)
      throw Error("phantom dims must be positive, got " + std::to_string(o.dims[0]) + "x" +
                  std::to_string(o.dims[1]) + "x" + std::to_string(o.dims[2]));
    if (!(o.spacing[a] > 0.0) || !std::isfinite(o.spacing[a]))
      throw Error("phantom spacing must be positive and finite, got " +
                  std::to_string(o.spacing[a]) + " mm along axis " + std::to_string(a));
  }
  if (!(o.noiseHU >= 0.0) || !std::isfinite(o.noiseHU))
    throw Error("phantom noise must be a finite standard deviation >= 0 HU, got " +
                std::to_string(o.noiseHU));
  if (!(o.psfSigma >= 0.0) || !std::isfinite(o.psfSigma))
    throw Error("phantom PSF sigma must be finite and >= 0 mm, got " + std::to_string(o.psfSigma));
}

std::string describe(const std::string& name, const PhantomOptions& o) {
  std::string s = "phantom:" + name + " " + std::to_string(o.dims[0]) + "x" +
                  std::to_string(o.dims[1]) + "x" + std::to_string(o.dims[2]) +
                  " seed=" + std::to_string(o.seed);
  if (o.noiseHU > 0.0) s += " noise=" + std::to_string(o.noiseHU) + "HU";
  return s;
}
}  // namespace

const char* materialName(Material m) {
  switch (m) {
    case Material::Air: return "air";
    case Material::Fat: return "fat";
    case Material::SoftTissue: return "soft tissue";
    case Material::Blood: return "blood";
    case Material::Bone: return "bone";
    case Material::Lung: return "lung";
    case Material::Vessel: return "vessel";
    case Material::Iodine: return "iodine";
  }
  return "?";
}

PhantomTruth::PhantomTruth(const PhantomOptions& options) : options_(options) {
  validate(options_);
}

glm::dvec3 PhantomTruth::halfExtent() const {
  return 0.5 * glm::dvec3(options_.dims[0], options_.dims[1], options_.dims[2]) * options_.spacing;
}

glm::dmat4 PhantomTruth::voxelToWorld() const {
  glm::dmat4 m(1.0);
  for (int a = 0; a < 3; ++a) {
    m[a][a] = options_.spacing[a];
    m[3][a] = -0.5 * (options_.dims[a] - 1) * options_.spacing[a];
  }
  return m;
}

glm::dvec3 PhantomTruth::voxelCentre(int i, int j, int k) const {
  const glm::dvec3 idx(i, j, k);
  const glm::dvec3 n(options_.dims[0], options_.dims[1], options_.dims[2]);
  return (idx - 0.5 * (n - 1.0)) * options_.spacing;
}

std::size_t PhantomTruth::voxelCount() const {
  const auto& d = options_.dims;
  return std::size_t(d[0]) * std::size_t(d[1]) * std::size_t(d[2]);
}

std::vector<double> PhantomTruth::huAtVoxelCentres() const {
  const auto& d = options_.dims;
  std::vector<double> out(voxelCount());
  std::size_t n = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) out[n++] = hu(voxelCentre(i, j, k));
  return out;
}

std::vector<Material> PhantomTruth::materialsAtVoxelCentres() const {
  const auto& d = options_.dims;
  std::vector<Material> out(voxelCount());
  std::size_t n = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) out[n++] = material(voxelCentre(i, j, k));
  return out;
}

Volume PhantomTruth::sample() const {
  Volume v(options_.dims, VoxelType::I16);
  v.voxelToWorld = voxelToWorld();
  v.source = describe(name(), options_);
  const std::vector<double> values = huAtVoxelCentres();
  PhantomRandom rng(options_.seed, kNoiseStream);
  auto* out = v.as<std::int16_t>();
  for (std::size_t n = 0; n < values.size(); ++n) {
    double x = values[n];
    if (options_.noiseHU > 0.0) x += options_.noiseHU * rng.normal();
    out[n] = std::int16_t(std::clamp(std::round(x), -32768.0, 32767.0));
  }
  v.invalidateStatistics();
  return v;
}

Volume PhantomTruth::sampleMaterials() const {
  Volume v(options_.dims, VoxelType::U8);
  v.voxelToWorld = voxelToWorld();
  v.source = describe(name(), options_) + " materials";
  const std::vector<Material> labels = materialsAtVoxelCentres();
  auto* out = v.as<std::uint8_t>();
  for (std::size_t n = 0; n < labels.size(); ++n) out[n] = std::uint8_t(labels[n]);
  v.invalidateStatistics();
  return v;
}

std::vector<std::string> phantomNames() {
  return {"torso", "vessels", "partial-volume", "air-pockets", "sinus", "dual-energy"};
}

std::unique_ptr<PhantomTruth> makePhantomTruth(const std::string& name,
                                               const PhantomOptions& options) {
  if (name == "torso") return std::make_unique<TorsoPhantom>(options);
  if (name == "vessels") return std::make_unique<VesselPhantom>(options);
  if (name == "partial-volume") return std::make_unique<PartialVolumePhantom>(options);
  if (name == "air-pockets") return std::make_unique<AirPocketPhantom>(options);
  if (name == "sinus") return std::make_unique<SinusPhantom>(options);
  if (name == "dual-energy") return std::make_unique<DualEnergyPhantom>(options);
  std::string names;
  for (const auto& n : phantomNames()) names += (names.empty() ? "" : ", ") + n;
  throw Error("unknown phantom '" + name + "' (known: " + names + ")");
}

Volume makePhantom(const std::string& name, const PhantomOptions& options) {
  const auto truth = makePhantomTruth(name, options);
  // The dual-energy phantom's volume is its pair of channels, not its 80 kV image alone.
  if (const auto* dual = dynamic_cast<const DualEnergyPhantom*>(truth.get()))
    return dual->sampleDualEnergy();
  return truth->sample();
}

Volume makeTorsoPhantom(const PhantomOptions& options) { return TorsoPhantom(options).sample(); }
Volume makeVesselPhantom(const PhantomOptions& options) { return VesselPhantom(options).sample(); }
Volume makePartialVolumePhantom(const PhantomOptions& options) {
  return PartialVolumePhantom(options).sample();
}
Volume makeAirPocketPhantom(const PhantomOptions& options) {
  return AirPocketPhantom(options).sample();
}
Volume makeSinusPhantom(const PhantomOptions& options) { return SinusPhantom(options).sample(); }
Volume makeDualEnergyPhantom(const PhantomOptions& options) {
  return DualEnergyPhantom(options).sampleDualEnergy();
}

}  // namespace easel
