#pragma once
// Settings of the vessel stages, as a scene file gives them: Sato vesselness
// (classify/vesselness.h) and the local transfer-function shifts tuned from it
// (classify/vessel_shift.h, docs/vessels.md). Plain data with their checks, so that the scene
// layer can read, validate and write them without linking the filters.
#include <optional>
#include <string>
#include <vector>

namespace easel {

enum class VesselnessMeasure { SatoItk, SatoGamma };
enum class VesselPolarity { Bright, Dark };
const char* vesselnessMeasureName(VesselnessMeasure m);  // "sato-itk", "sato-gamma"
std::optional<VesselnessMeasure> vesselnessMeasureFromName(const std::string& name);
const char* vesselPolarityName(VesselPolarity p);  // "bright", "dark"
std::optional<VesselPolarity> vesselPolarityFromName(const std::string& name);

struct VesselnessOptions {
  VesselnessMeasure measure = VesselnessMeasure::SatoItk;
  VesselPolarity polarity = VesselPolarity::Bright;
  double sigma1 = 1.0;  // mm
  int scales = 3;
  double alpha1 = 0.5, alpha2 = 2.0;  // SatoItk
  double gamma = 1.0, alpha = 0.25;   // SatoGamma
  int threads = 0;                    // 0: one per hardware thread

  std::vector<double> sigmas() const;  // sigma1 * sqrt(2)^(i-1), i = 1..scales, mm, ascending
  // What is wrong ("" if nothing): non-finite or non-positive sigma1 (or above 100 mm), scales
  // outside [1, 16], non-positive or non-finite alphas or gamma, negative threads.
  std::string problem() const;
  // Throws easel::Error naming `where` and the problem.
  void validate(const std::string& where) const;
  bool operator==(const VesselnessOptions&) const = default;
};

// How the shift field is found (classify/vessel_shift.h). Shifts are added to the data value
// before the vessel widget reads it: a distal vessel at 150 HU under a widget drawn for 400 HU
// needs +250.
struct VesselTuning {
  double shiftMin = -200.0, shiftMax = 400.0;  // HU: the candidate shifts
  double step = 10.0;                          // HU: the final resolution of the search
  double coarseStep = 40.0;                    // HU: the first pass (0 or = step: exhaustive)
  double maxDiameter = 10.0;                   // mm: the largest vessel; search sigma = half
  int downsample = 2;                          // the search runs on blocks of this many voxels
  double extend = 3.0;                         // mm: the weighted-average extension (sigma)
  double smooth = 1.5;                         // mm: the Gaussian smoothing of the field
  VesselnessOptions weight;                    // raw-data vesselness: where shifts apply
  double weightQuantile = 0.99;                // its value here (over voxels > 0) weighs 1

  std::string problem() const;
  void validate(const std::string& where) const;
  bool operator==(const VesselTuning&) const = default;
};

// Local shifts of one labelled vessel widget on one volume (VolumeEntry::vesselShift).
struct VesselShiftSettings {
  bool enabled = false;
  std::string widget;          // the label of the vessel widget in the volume's function
  double strength = 1.0;       // k in [0, 1]: the widget reads value + k * shift (0: plain TF)
  bool colourByShift = false;  // colour the vessel widget by the local shift instead
  double colourRange = 300.0;  // HU of shift at the colour map's ends
  std::string field;           // a field written by `easel tune-vessels`; empty: tuned on load
  bool cache = true;           // tuned fields are cached on disk (classify/vessel_shift_cache.h)
  VesselTuning tuning;

  std::string problem() const;
  void validate(const std::string& where) const;
  bool operator==(const VesselShiftSettings&) const = default;
};

}  // namespace easel
