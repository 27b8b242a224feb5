#pragma once
// A dual-energy CT phantom (80 kV and 140 kV) with ground truth: the test scene for telling
// iodine contrast from bone, which overlap in either energy alone.
//
// Layout (the axial plane; every structure is a cylinder along z, so the phantom does not depend
// on z). m = the smaller in-plane half extent of the grid.
//   - air outside an elliptical body of semi-axes (0.92 hx, 0.80 hy);
//   - a fat ring 0.08 m thick under the body's surface, soft tissue inside it;
//   - inserts of radius 0.14 m (0.07 of the smaller in-plane extent): unenhanced blood at the
//     centre, and eight on a ring of radius 0.5 m, alternating iodine in blood (4, 8, 12,
//     16 mg/ml) and hydroxyapatite bone (100, 200, 300, 400 mg/ml), starting at +x and going
//     towards +y.
//
// Attenuation model, representative of published dual-energy phantoms (iodine and calcium
// inserts of the Gammex/Sun Nuclear multi-energy kind), not a calibration of any scanner:
//   HU at (80 kV, 140 kV): air (-1000, -1000), fat (-110, -85), soft tissue (50, 45),
//   blood (40, 38); iodine adds (25.0, 13.0) HU per mg/ml to blood; hydroxyapatite adds
//   (1.45, 0.95) HU per mg/ml to soft tissue.
// So iodine 4..16 mg/ml spans (140..440, 90..246) and bone 100..400 mg/ml (195..630,
// 140..425). Either energy alone mixes them: at 80 kV iodine 12 mg/ml and bone 200 mg/ml are both
// 340 HU; at 140 kV iodine 8 mg/ml is 142 HU and bone 100 mg/ml 140 HU. In the joint
// (80 kV, 140 kV) plane they separate: iodine's 80/140 ratio is 1.56..1.79 (its attenuation
// rises steeply at low energy, the K-edge at 33 keV), bone's 1.39..1.48, and iodine 12 and bone
// 200 are 41 HU apart at 140 kV.
//
// Partial volume: a voxel's value is the mean of huAt over a 4x4x4 lattice of sub-samples inside
// it (attenuation mixes linearly with the volume fractions), so edges are the mixtures a scanner
// sees; the material at the voxel centre is the truth label. psfSigma is not used.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "data/phantom/phantom.h"

namespace easel {

// One cylindrical insert.
struct DualEnergyInsert {
  glm::dvec2 centre;     // mm, in the axial (x, y) plane
  Material material;     // Blood, Iodine or Bone
  double concentration;  // mg/ml of iodine (Iodine) or hydroxyapatite (Bone); 0 for Blood
};

class DualEnergyPhantom : public PhantomTruth {
 public:
  static constexpr int kChannels = 2;
  static constexpr std::array<const char*, kChannels> kChannelNames{"80 kV", "140 kV"};
  static constexpr std::array<double, 4> kIodineMgPerMl{4.0, 8.0, 12.0, 16.0};
  static constexpr std::array<double, 4> kBoneMgPerMl{100.0, 200.0, 300.0, 400.0};
  // Noise sigma of each channel relative to noiseHU: at 140 kV more photons reach the detector
  // for the same dose, so its image is less noisy.
  static constexpr std::array<double, kChannels> kNoiseScale{1.0, 0.6};
  static constexpr int kSubSamples = 4;             // per axis, per voxel
  static constexpr std::uint8_t kMixedLabel = 255;  // sampleInteriorMaterials: a mixed voxel

  // Throws easel::Error like PhantomTruth. Any grid works; on tiny ones the inserts are thin.
  explicit DualEnergyPhantom(const PhantomOptions& options);

  std::string name() const override { return "dual-energy"; }
  Material material(glm::dvec3 p) const override;
  double hu(glm::dvec3 p) const override { return huAt(p, 0); }

  // Noise-free, unblurred HU at p in channel 0 (80 kV) or 1 (140 kV).
  double huAt(glm::dvec3 p, int channel) const;
  // mg/ml of iodine or hydroxyapatite at p; 0 outside the iodine and bone inserts.
  double concentrationAt(glm::dvec3 p) const;
  // The model above: HU of a material with this concentration in a channel. Throws easel::Error
  // for a material the phantom does not have, or a channel other than 0 and 1.
  static double modelHU(Material m, double concentration, int channel);

  const std::vector<DualEnergyInsert>& inserts() const { return inserts_; }
  double insertRadius() const { return insertRadius_; }  // mm
  glm::dvec2 bodySemiAxes() const { return body_; }      // mm
  double fatThickness() const { return fat_; }           // mm

  // Mean of huAt(., channel) over voxel (i, j, k)'s 4x4x4 sub-samples, evaluated one by one.
  double voxelMeanHU(int i, int j, int k, int channel) const;
  // Sub-sample positions of voxel (i, j, k): at (s + 0.5) / 4 - 0.5 voxels from its centre along
  // each axis, s = 0..3.
  glm::dvec3 subSample(int i, int j, int k, int sx, int sy, int sz) const;

  // I16, two interleaved components named "80 kV" and "140 kV" (rescale 1, 0): each voxel the
  // rounded sub-sample mean plus independent Gaussian noise of noiseHU * kNoiseScale[c] from the
  // seeded generator (same seed, same bytes). What makePhantom("dual-energy") returns. sample()
  // (inherited) is the 80 kV image point-sampled at voxel centres, without partial volume.
  Volume sampleDualEnergy() const;
  // U8: the material where all 64 sub-samples have the same material and concentration,
  // kMixedLabel where the voxel mixes two.
  Volume sampleInteriorMaterials() const;

 private:
  struct Composition {
    Material material;
    double concentration;
    bool operator==(const Composition&) const = default;
  };
  Composition compositionAt(glm::dvec3 p) const;
  // The composition of each of a voxel column's 16 in-plane sub-samples: the layout does not
  // depend on z, so these stand for all 64 sub-samples of every voxel of the column.
  std::array<Composition, kSubSamples * kSubSamples> columnSubSamples(int i, int j) const;

  glm::dvec2 body_;
  double fat_;
  double insertRadius_;
  std::vector<DualEnergyInsert> inserts_;
};

}  // namespace easel
