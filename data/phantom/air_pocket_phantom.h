#pragma once
// The test scene for the spatial condition "air near blood" (tf/spatial_rules.h): air
// that is inside the body and surrounded by blood must be told apart from the air outside and
// from air elsewhere in tissue, although all three have the same HU.
//
// An elliptic body along z (soft tissue in a thin fat layer) in air. Inside it a contrast-filled
// ellipsoid of blood (a stomach or bowel loop full of oral contrast) holds seven spherical air
// pockets of different sizes; apart from it, in soft tissue, an oblique "airway" capsule running
// along z and one small sphere are air that is internal but not near blood. Anatomy scales with
// the box (half extents hx, hy, hz) like the torso phantom; radii scale with the smallest half
// extent, so a pocket that lies inside the blood region of a cubic box lies inside it for every
// box. Edges are hard (no PSF); the geometry is fixed and the seed only drives the noise.
#include <cstdint>
#include <vector>

#include "data/phantom/phantom.h"

namespace easel {

// Which air a point is, for ground truth of spatial conditions.
enum class AirKind : std::uint8_t { None, Outside, PocketInBlood, PocketInTissue };
const char* airKindName(AirKind k);  // "none", "outside", "pocket-in-blood", "pocket-in-tissue"

class AirPocketPhantom : public PhantomTruth {
 public:
  static constexpr double kAirHU = -1000.0;
  static constexpr double kFatHU = -100.0;
  static constexpr double kSoftTissueHU = 40.0;
  static constexpr double kBloodHU = 300.0;  // contrast-enhanced

  struct Sphere {
    glm::dvec3 centre;  // mm
    double radius;      // mm
  };
  struct Capsule {
    glm::dvec3 a, b;  // ends of the axis, mm
    double radius;    // mm
  };

  explicit AirPocketPhantom(const PhantomOptions& options);

  std::string name() const override { return "air-pockets"; }
  Material material(glm::dvec3 p) const override;
  double hu(glm::dvec3 p) const override;
  AirKind airKind(glm::dvec3 p) const;

  // U8 volume of AirKind values at the voxel centres (the grid of sample()).
  Volume sampleAirKinds() const;

  // Geometry, for tests: the blood ellipsoid (axis-aligned), the pockets inside it, and the air
  // in soft tissue (the airway capsule and the spheres).
  glm::dvec3 bloodCentre() const { return bloodCentre_; }
  glm::dvec3 bloodSemiAxes() const { return bloodSemi_; }
  const std::vector<Sphere>& bloodPockets() const { return bloodPockets_; }
  const Capsule& airway() const { return airway_; }
  const std::vector<Sphere>& tissuePockets() const { return tissuePockets_; }
  // Named points in each material (mm).
  glm::dvec3 softTissuePoint() const;
  glm::dvec3 fatPoint() const;
  glm::dvec3 outsidePoint() const;

 private:
  enum class Part { Outside, Fat, Soft, Blood, BloodPocket, TissuePocket };
  Part classify(glm::dvec3 p) const;

  glm::dvec3 h_;
  glm::dvec3 bloodCentre_, bloodSemi_;
  std::vector<Sphere> bloodPockets_;
  Capsule airway_;
  std::vector<Sphere> tissuePockets_;
};

}  // namespace easel
