#pragma once
// Procedural CT-like phantoms with analytic ground truth.
//
// A phantom is an analytic function of the world point (LPS, mm): material(p) and hu(p), noise
// free. Its volume is that function sampled at the voxel centres of a grid centred at the origin
// (identity directions, the given spacing), rounded to int16 HU (rescale 1, intercept 0), plus
// optional Gaussian noise. Tests of later stages (vesselness, partial-volume classification,
// renderers) can therefore compare against the exact function instead of another program's output.
//
// Randomness uses std::mt19937_64 (whose output the standard fixes) with distributions written
// here, because the std distributions differ between standard libraries.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "data/phantom/phantom_options.h"
#include "data/volume.h"

namespace easel {

class PhantomTruth {
 public:
  // Throws easel::Error on non-positive dims, spacing, or negative noise / PSF sigma.
  explicit PhantomTruth(const PhantomOptions& options);
  virtual ~PhantomTruth() = default;
  PhantomTruth(const PhantomTruth&) = delete;
  PhantomTruth& operator=(const PhantomTruth&) = delete;

  virtual std::string name() const = 0;
  virtual Material material(glm::dvec3 p) const = 0;
  virtual double hu(glm::dvec3 p) const = 0;

  const PhantomOptions& options() const { return options_; }
  glm::dvec3 halfExtent() const;  // half the voxel box: dims * spacing / 2
  glm::dmat4 voxelToWorld() const;
  glm::dvec3 voxelCentre(int i, int j, int k) const;
  std::size_t voxelCount() const;

  // I16 HU volume: round(hu(centre) + noise), clamped to int16.
  Volume sample() const;
  // U8 volume of Material values at the voxel centres (a label mask).
  Volume sampleMaterials() const;

 protected:
  // hu() and material() at every voxel centre, x fastest. Subclasses may override these with a
  // faster traversal, but must return exactly what hu()/material() return there.
  virtual std::vector<double> huAtVoxelCentres() const;
  virtual std::vector<Material> materialsAtVoxelCentres() const;

 private:
  PhantomOptions options_;
};

// "torso", "vessels", "partial-volume", "air-pockets", "sinus", "dual-energy".
std::vector<std::string> phantomNames();
// Throws easel::Error listing phantomNames() on an unknown name.
std::unique_ptr<PhantomTruth> makePhantomTruth(const std::string& name,
                                               const PhantomOptions& options);
// The phantom's volume: sample(), except "dual-energy", whose volume has two channels (80 kV,
// 140 kV; DualEnergyPhantom::sampleDualEnergy).
Volume makePhantom(const std::string& name, const PhantomOptions& options);

Volume makeTorsoPhantom(const PhantomOptions& options);
Volume makeVesselPhantom(const PhantomOptions& options);
Volume makePartialVolumePhantom(const PhantomOptions& options);
Volume makeAirPocketPhantom(const PhantomOptions& options);
Volume makeSinusPhantom(const PhantomOptions& options);
Volume makeDualEnergyPhantom(const PhantomOptions& options);

}  // namespace easel
