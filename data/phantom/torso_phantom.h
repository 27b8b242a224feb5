#pragma once
// A schematic chest CT. Anatomy scales with the box (half extents hx, hy, hz), so any dims and
// spacing show the whole torso: an elliptic body (soft tissue inside a fat layer) along z, two
// lungs with a trachea and bronchi (air), a heart and descending aorta (blood, optionally with
// contrast), a segmented spine (cortical shell, cancellous core, discs) and ribs, in air.
// LPS: the heart lies anterior (-y) and to the patient's left (+x), the spine posterior (+y).
// The geometry is fixed; the seed only drives the noise.
#include <vector>

#include "data/phantom/phantom.h"

namespace easel {

class TorsoPhantom : public PhantomTruth {
 public:
  static constexpr double kAirHU = -1000.0;
  static constexpr double kFatHU = -100.0;
  static constexpr double kSoftTissueHU = 40.0;
  static constexpr double kLungHU = -850.0;
  static constexpr double kBloodHU = 45.0;
  static constexpr double kContrastBloodHU = 300.0;
  static constexpr double kCancellousBoneHU = 700.0;
  static constexpr double kCorticalBoneHU = 1200.0;
  static constexpr double kRibHU = 1000.0;

  explicit TorsoPhantom(const PhantomOptions& options);

  std::string name() const override { return "torso"; }
  Material material(glm::dvec3 p) const override;
  double hu(glm::dvec3 p) const override;

  // Named points inside each structure (mm), for tests and demos.
  glm::dvec3 heartCentre() const;
  glm::dvec3 leftLungCentre() const;  // patient's left: +x
  glm::dvec3 rightLungCentre() const;
  glm::dvec3 vertebraCentre() const;  // centre of a vertebral body (not a disc)
  glm::dvec3 tracheaPoint() const;    // on the trachea's axis, above the carina

 private:
  struct Capsule {
    glm::dvec3 a, b;
    double radius;
  };
  enum class Part { Outside, Fat, Soft, Lung, Blood, Airway, Cortical, Cancellous, Rib };
  Part classify(glm::dvec3 p) const;
  bool inAirway(glm::dvec3 p) const;
  bool inRib(glm::dvec3 p) const;

  glm::dvec3 h_;
  double hMin_;  // min(hx, hy): scale of round cross-sections (airways, aorta, ribs)
  std::vector<Capsule> airways_;
};

}  // namespace easel
