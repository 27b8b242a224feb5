// The real-CT evaluation of boundary-aware reconstruction: the CERR head and neck CT
// (shared data, 511x511x90, 1 x 1 x 3 mm), cropped around the nasal cavity, the ethmoid and
// maxillary sinuses and the skull base, where thin bony walls separate air cells. With
// scenes/tf/soft-tissue-shell.json:
//  (a) the soft-tissue feature's opacity in the air-bone transition band (masks derived from the
//      CT below), per mm^2 of air-bone contact, for four reconstructions;
//  (b) boundary-aware against post-classified trilinear well inside soft tissue;
//  (c) GPU goldens of an axial slab through the sinuses, standard and boundary-aware.
//
// Masks, on the crop's voxels (HU):
//  - bone = HU > 300, with no opening or closing: the walls that carry the false shell (ethmoid
//    septa, turbinates, the lamina papyracea) are one or two voxels thick and would be opened
//    away, while closing would fill the air cells between them; 300 HU is far above soft tissue
//    and its noise, so the raw threshold has no speckle to clean.
//  - air = HU < -400, the outside air included: the band below needs bone within 2 mm, which
//    skin keeps the outside air from nearly everywhere, and where it does come that close the
//    false shell is the same artefact. (Measured with scipy: the air connected to the crop's
//    sides is 1390 of its 194173 air voxels and touches 2278 of its 39133 band voxels, 6%.)
//  - band = voxels within 2 voxels in-plane (2 mm) and 1 slice (3 mm) of both an air and a bone
//    voxel (Chebyshev box): the shell trilinear interpolation paints lies between an air and a
//    bone voxel that are adjacent or one voxel apart. The box is dilated here by a separable
//    running maximum, a few lines, rather than converting the crop for VTK's imaging filters.
//  - contact area = the faces shared by an air and a bone voxel, each its area (3 mm^2 for the
//    faces across x or y, 1 mm^2 across z). Stair steps overstate an oblique surface, but the
//    area only scales the figures; the reduction is a ratio of two of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "data/io/load_volume.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/feature_opacity.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/classify/boundary_test_util.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tests/support/golden.h"
#include "tf/opacity_correction.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

constexpr char kStudy[] = "ct-dicom-headneck-cerr/dicom";
constexpr double kBoneHU = 300.0, kAirHU = -400.0;
constexpr int kBandXY = 2, kBandZ = 1;  // voxels (1 mm) and slices (3 mm)

// The crop (easel's index order: i right to left, j anterior to posterior, k inferior to
// superior; world z -132 .. -24 mm): the nasal cavity, the ethmoid and maxillary sinuses and
// the skull base.
constexpr std::array<int, 3> kCropOrigin = {176, 126, 45};
constexpr std::array<int, 3> kCropDims = {144, 160, 37};
// The rendered slab, inside the crop: 4 slices (12 mm) through the maxillary sinuses, the nasal
// cavity and the sphenoid sinus, its front 110 mm (the brain behind adds only soft tissue).
constexpr int kSlabFirst = 14, kSlabSlices = 4, kSlabRows = 110;

Volume crop(const Volume& v, std::array<int, 3> origin, std::array<int, 3> dims) {
  Volume out(dims, v.type(), v.components());
  const std::size_t voxel = voxelTypeSize(v.type()) * std::size_t(v.components());
  const std::size_t row = voxel * std::size_t(dims[0]);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j) {
      const std::size_t from = ((std::size_t(origin[2] + k) * std::size_t(v.dims()[1]) +
                                 std::size_t(origin[1] + j)) * std::size_t(v.dims()[0]) +
                                std::size_t(origin[0])) * voxel;
      const std::size_t to = (std::size_t(k) * std::size_t(dims[1]) + std::size_t(j)) * row;
      std::memcpy(out.data() + to, v.data() + from, row);
    }
  out.voxelToWorld =
      v.voxelToWorld * glm::translate(glm::dmat4(1.0), glm::dvec3(origin[0], origin[1], origin[2]));
  out.rescaleSlope = v.rescaleSlope;
  out.rescaleIntercept = v.rescaleIntercept;
  out.source = v.source + " (cropped)";
  out.invalidateStatistics();
  return out;
}

// A mask over a volume's voxels, x fastest.
struct Mask {
  std::array<int, 3> dims;
  std::vector<std::uint8_t> on;
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(dims[1]) + std::size_t(j)) * std::size_t(dims[0]) +
           std::size_t(i);
  }
  bool at(int i, int j, int k) const { return on[index(i, j, k)] != 0; }
  std::size_t count() const { return std::size_t(std::count(on.begin(), on.end(), 1)); }
};

template <class Pred>
Mask threshold(const Volume& v, Pred pred) {
  Mask m{v.dims(), std::vector<std::uint8_t>(v.voxelCount(), 0)};
  for (int k = 0; k < v.dims()[2]; ++k)
    for (int j = 0; j < v.dims()[1]; ++j)
      for (int i = 0; i < v.dims()[0]; ++i) m.on[m.index(i, j, k)] = pred(v.value(i, j, k));
  return m;
}

// Dilation by the box of half-widths r: a running maximum along each axis in turn.
Mask dilate(const Mask& in, std::array<int, 3> r) {
  Mask m = in;
  const std::array<std::size_t, 3> stride = {1, std::size_t(m.dims[0]),
                                             std::size_t(m.dims[0]) * std::size_t(m.dims[1])};
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<std::uint8_t> src = m.on;
    const int n = m.dims[axis];
    for (std::size_t v = 0; v < src.size(); ++v) {
      const int c = int((v / stride[axis]) % std::size_t(n));
      std::uint8_t any = 0;
      for (int d = std::max(0, c - r[axis]); d <= std::min(n - 1, c + r[axis]) && !any; ++d)
        any = src[v + (std::size_t(d) - std::size_t(c)) * stride[axis]];
      m.on[v] = any;
    }
  }
  return m;
}

Mask both(const Mask& a, const Mask& b) {
  Mask m = a;
  for (std::size_t v = 0; v < m.on.size(); ++v) m.on[v] = a.on[v] && b.on[v];
  return m;
}

// Faces shared by an air and a bone voxel, in mm^2.
double contactArea(const Mask& air, const Mask& bone, glm::dvec3 spacing) {
  const std::array<double, 3> face = {spacing.y * spacing.z, spacing.x * spacing.z,
                                      spacing.x * spacing.y};
  double area = 0.0;
  const auto& d = air.dims;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const std::array<int, 3> p = {i, j, k};
        for (int axis = 0; axis < 3; ++axis) {
          std::array<int, 3> q = p;
          if (++q[axis] >= d[axis]) continue;
          if ((air.at(i, j, k) && bone.at(q[0], q[1], q[2])) ||
              (bone.at(i, j, k) && air.at(q[0], q[1], q[2])))
            area += face[std::size_t(axis)];
        }
      }
  return area;
}

using test::jobFor;
using test::kMethods;

class BoundaryData : public test::GpuTest {
 protected:
  static void SetUpTestSuite() {
    const std::filesystem::path dir = test::dataRoot() / kStudy;
    if (!std::filesystem::exists(dir)) return;  // each test skips or fails, naming it
    const Volume full = loadVolume(dir);
    crop_ = std::make_unique<Volume>(crop(full, kCropOrigin, kCropDims));
    tf_ = loadTransferFunction(test::sourceRoot() / "scenes/tf/soft-tissue-shell.json");
  }
  static void TearDownTestSuite() { crop_.reset(); }

  static std::unique_ptr<Volume> crop_;
  static TransferFunction tf_;
};
std::unique_ptr<Volume> BoundaryData::crop_;
TransferFunction BoundaryData::tf_;

TEST_F(BoundaryData, RemovesMostOfTheFalseShellBetweenAirAndBone) {
  EASEL_REQUIRE_DATA(dir, kStudy);
  const Volume& v = *crop_;
  const Mask bone = threshold(v, [](double hu) { return hu > kBoneHU; });
  const Mask air = threshold(v, [](double hu) { return hu < kAirHU; });
  const Mask band = both(dilate(air, {kBandXY, kBandXY, kBandZ}),
                         dilate(bone, {kBandXY, kBandXY, kBandZ}));
  const glm::dvec3 spacing = v.spacing();
  const double area = contactArea(air, bone, spacing);
  // Eight points per band voxel, a quarter voxel from its centre along each axis: at the centre
  // itself trilinear interpolation returns the voxel's value and would hide the shell between.
  std::vector<glm::dvec3> points;
  for (int k = 0; k < v.dims()[2]; ++k)
    for (int j = 0; j < v.dims()[1]; ++j)
      for (int i = 0; i < v.dims()[0]; ++i)
        if (band.at(i, j, k))
          for (int n = 0; n < 8; ++n) {
            const glm::dvec3 p = glm::dvec3(i, j, k) + glm::dvec3(n & 1 ? 0.25 : -0.25,
                                                                  n & 2 ? 0.25 : -0.25,
                                                                  n & 4 ? 0.25 : -0.25);
            points.push_back(glm::dvec3(v.voxelToWorld * glm::dvec4(p, 1.0)));
          }
  const double cell = spacing.x * spacing.y * spacing.z / 8.0;
  std::printf("masks: %zu bone, %zu air, %zu band voxels; air-bone contact %.0f mm^2\n",
              bone.count(), air.count(), band.count(), area);
  ASSERT_GT(band.count(), 10000u) << "the crop misses the sinuses";
  double shell[4];
  for (int m = 0; m < 4; ++m) {
    const RenderJob job = jobFor(v, tf_, kMethods[m]);
    shell[m] = integratedOpacity(job, "soft-tissue", points, cell, area, 2);
    std::printf("  %-15s false soft-tissue opacity %.4f per mm^2\n", kMethods[m].name, shell[m]);
  }
  const double reduction = 1.0 - shell[3] / shell[0];
  std::printf("  boundary-aware removes %.1f%% of post-trilinear's\n", 100.0 * reduction);
  ::testing::Test::RecordProperty("reduction", std::to_string(reduction));
  // The wider footprint (4^3, 2.4x the fetches near boundaries) for the speed/accuracy table.
  RenderJob wide = jobFor(v, tf_, kMethods[3]);
  wide.settings.boundaryAware.footprint = 4;
  const double shell4 = integratedOpacity(wide, "soft-tissue", points, cell, area, 2);
  std::printf("  boundary-aware, 4^3 footprint: %.4f per mm^2, removes %.1f%%\n", shell4,
              100.0 * (1.0 - shell4 / shell[0]));
  // Measured: 50.2% (post-trilinear 1.268, pre-classified 1.196, post-tricubic 1.338,
  // boundary-aware 0.631 per mm^2; with the 4^3 footprint 0.581, 54.2%). Less than the phantom's 90%, presumably because the band
  // also holds real soft tissue (the mucosa lining the sinus walls and the turbinates), which
  // boundary-aware keeps where it is thick enough to have support. The bound leaves a margin
  // for changes to the reconstruction's settings.
  EXPECT_GE(reduction, 0.45);
  EXPECT_LT(shell[3], shell[1]);
  EXPECT_LT(shell[3], shell[2]);
}

// Well inside soft tissue (the voxel and its 2-voxel neighbourhood, the wide kernel's whole
// footprint, on the soft widget's plateau) boundary-aware is post-classified trilinear.
TEST_F(BoundaryData, InsideSoftTissueItMatchesPostClassification) {
  EASEL_REQUIRE_DATA(dir, kStudy);
  const Volume& v = *crop_;
  const Mask plateau = threshold(v, [](double hu) { return hu >= -50.0 && hu <= 100.0; });
  // Eroding = not dilating the complement.
  Mask outside = plateau;
  for (auto& b : outside.on) b = !b;
  const Mask grown = dilate(outside, {2, 2, 2});
  std::vector<glm::dvec3> points;
  std::size_t interior = 0;
  for (int k = 0; k < v.dims()[2]; ++k)
    for (int j = 0; j < v.dims()[1]; ++j)
      for (int i = 0; i < v.dims()[0]; ++i)
        if (!grown.at(i, j, k) && (interior++ % 7) == 0)
          for (const glm::dvec3 o : {glm::dvec3(0.25, 0.5, 0.75), glm::dvec3(0.7, 0.3, 0.1)})
            points.push_back(glm::dvec3(i, j, k) + o);
  ASSERT_GT(points.size(), 1000u);
  const RenderJob standard = jobFor(v, tf_, kMethods[0]);
  const RenderJob aware = jobFor(v, tf_, kMethods[3]);
  const auto a = referenceSamples(standard, points), b = referenceSamples(aware, points);
  const double step = standard.stepInUnits();
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double aa = correctedOpacity(a[i].a, step), ab = correctedOpacity(b[i].a, step);
    worst = std::max(worst, std::abs(aa - ab));
    if (aa > 0.0 || ab > 0.0)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[i][c] - b[i][c]));
  }
  std::printf("interior: %zu samples in %zu soft-tissue voxels, largest difference %.2e\n",
              points.size(), interior, worst);
  EXPECT_LE(worst, 1.0 / 255.0);
}

// An axial slab through the ethmoid cells and the nasal cavity, seen from above: standard
// reconstruction draws the thin bony walls between air cells as soft tissue (partial volume of
// air and bone); boundary-aware does not.
TEST_F(BoundaryData, Goldens) {
  EASEL_REQUIRE_DATA(dir, kStudy);
  const Volume slab = crop(*crop_, {0, 0, kSlabFirst}, {kCropDims[0], kSlabRows, kSlabSlices});
  GpuRaycaster gpu;
  for (const test::Method& m : {kMethods[0], kMethods[3]}) {
    RenderJob job = jobFor(slab, tf_, m);
    job.settings.width = 256;
    job.settings.height = 196;  // the slab's aspect, 144 x 110 mm
    job.settings.background = {0.1, 0.1, 0.15, 1.0};
    const Bounds b = slab.worldBounds();
    job.camera.orthographic = true;
    job.camera.target = b.centre();
    // Not a whole number of steps (0.5 mm) from the slab's faces: a sample exactly on a face is
    // inside for one renderer's rounding and outside for the other's.
    job.camera.eye = b.centre() + glm::dvec3(0.0, 0.0, 200.3);
    job.camera.up = {0.0, -1.0, 0.0};  // anterior up
    job.camera.orthoHeight = b.extent().y;
    const Image image = gpu.render(job);
    const std::string name = std::string("headneck-sinus-") +
                             (m.reconstruction == Reconstruction::Standard ? "standard"
                                                                           : "boundary-aware");
    // Held to the CPU reference as the other goldens are, so a golden cannot enshrine a GPU bug.
    const ImageError err = compareImages(image, renderReference(job, nullptr, 2));
    std::printf("[%s] rmse %.2e max %.2e over-1/255 %.4f\n", name.c_str(), err.rmse,
                err.maxError, err.fractionOver1of255);
    EXPECT_LT(err.rmse, 1e-3) << name;
    EXPECT_LT(err.maxError, 4.0 / 255.0) << name;
    EXPECT_LT(err.fractionOver1of255, 0.002) << name;
    EXPECT_TRUE(test::matchesGolden(image, name));
  }
}

}  // namespace
}  // namespace easel
