// Real studies from the shared data folder (label data): orientation conventions that only
// agree when both readers honour them, known sizes, and HU values stated in SOURCE.txt.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "data/io/load_volume.h"
#include "tests/support/data_root.h"

namespace easel::test {
namespace {

struct MaskStats {
  double insideMean = 0.0;
  double shellMean = 0.0;
  std::size_t inside = 0;
  std::size_t shell = 0;
};

// Mean physical value of `image` sampled (nearest voxel) at the world position of every second
// mask voxel along each axis, over the mask, and over a 2-10 mm shell just outside the mask's
// world bounding box.
MaskStats maskStats(const Volume& image, const Volume& mask) {
  const glm::dmat4& toWorld = mask.voxelToWorld;
  const glm::dmat4 toImage = glm::inverse(image.voxelToWorld) * toWorld;
  const auto& d = mask.dims();
  constexpr int kStride = 2;
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (int k = 0; k < d[2]; k += kStride)
    for (int j = 0; j < d[1]; j += kStride)
      for (int i = 0; i < d[0]; i += kStride)
        if (mask.stored(i, j, k) > 0) {
          const glm::dvec3 p(toWorld * glm::dvec4(i, j, k, 1.0));
          lo = glm::min(lo, p);
          hi = glm::max(hi, p);
        }
  MaskStats s;
  const auto& id = image.dims();
  for (int k = 0; k < d[2]; k += kStride)
    for (int j = 0; j < d[1]; j += kStride)
      for (int i = 0; i < d[0]; i += kStride) {
        const glm::dvec3 q(toImage * glm::dvec4(i, j, k, 1.0));
        const int a = int(std::lround(q.x)), b = int(std::lround(q.y)), c = int(std::lround(q.z));
        if (a < 0 || b < 0 || c < 0 || a >= id[0] || b >= id[1] || c >= id[2]) continue;
        const double v = image.value(a, b, c);
        if (mask.stored(i, j, k) > 0) {
          s.insideMean += v;
          ++s.inside;
          continue;
        }
        const glm::dvec3 p(toWorld * glm::dvec4(i, j, k, 1.0));
        const glm::dvec3 out = glm::max(lo - p, p - hi);  // > 0 along axes where p is outside
        const double dist = std::max({out.x, out.y, out.z});
        if (dist > 2.0 && dist < 10.0) {
          s.shellMean += v;
          ++s.shell;
        }
      }
  s.insideMean /= double(std::max<std::size_t>(s.inside, 1));
  s.shellMean /= double(std::max<std::size_t>(s.shell, 1));
  return s;
}

void expectBoundsAgree(const Volume& a, const Volume& b, double tol) {
  const Bounds ba = a.worldBounds(), bb = b.worldBounds();
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(ba.min[c], bb.min[c], tol) << "axis " << c << ": " << a.source << " vs " << b.source;
    EXPECT_NEAR(ba.max[c], bb.max[c], tol) << "axis " << c << ": " << a.source << " vs " << b.source;
  }
}

TEST(IoRealData, BrainMaskNrrdOverlaysMrNifti) {
  EASEL_REQUIRE_DATA(dir, "mr-brain-masks-seg3d");
  const Volume mr = loadVolume(dir / "MR.nii.gz");
  const Volume brain = loadVolume(dir / "Brain.nrrd");
  const Volume skull = loadVolume(dir / "Skull.nrrd");
  EXPECT_EQ(mr.dims(), (std::array<int, 3>{160, 232, 160}));
  EXPECT_EQ(brain.dims(), mr.dims());
  EXPECT_EQ(mr.type(), VoxelType::U8);
  EXPECT_NEAR(mr.rescaleSlope, 2.0078, 1e-3);  // SOURCE.txt: scl_slope 2.0078
  EXPECT_EQ(mr.frameNote, "RAS (NIfTI sform), converted to LPS");
  EXPECT_EQ(brain.frameNote, "LPS");
  const double voxel = std::max(mr.spacing().x, std::max(mr.spacing().y, mr.spacing().z));
  expectBoundsAgree(mr, brain, voxel);
  expectBoundsAgree(mr, skull, voxel);

  // The NRRD stores i and j reversed relative to the NIfTI: the first voxel of each file sits
  // at opposite corners in x and y, and both readers must still land on the same world grid.
  const glm::dvec3 mrFirst(mr.voxelToWorld[3]), brainFirst(brain.voxelToWorld[3]);
  EXPECT_NEAR(std::abs(mrFirst.x - brainFirst.x), 159.0 * mr.spacing().x, voxel);

  // SOURCE.txt (checked by hand): NRRD voxel (i,j,k) is NIfTI voxel (159-i, 231-j, k).
  const glm::dmat4 brainToMr = glm::inverse(mr.voxelToWorld) * brain.voxelToWorld;
  for (const glm::dvec3 ijk : {glm::dvec3(0, 0, 0), glm::dvec3(159, 231, 159), glm::dvec3(40, 200, 7)}) {
    const glm::dvec3 got(brainToMr * glm::dvec4(ijk, 1.0));
    const glm::dvec3 want(159 - ijk.x, 231 - ijk.y, ijk.z);
    EXPECT_LT(glm::length(got - want), 0.05) << "Brain.nrrd voxel (" << ijk.x << "," << ijk.y << "," << ijk.z
                                             << ") maps to MR voxel (" << got.x << "," << got.y << "," << got.z << ")";
  }

  const MaskStats s = maskStats(mr, brain);
  EXPECT_GT(s.inside, 100000u);
  EXPECT_GT(s.shell, 10000u);
  EXPECT_GT(s.insideMean, 2.0 * s.shellMean) << "MR mean " << s.insideMean << " inside the brain mask, "
                                              << s.shellMean << " just outside its bounding box";
}

TEST(IoRealData, BonsaiAndEngineSizes) {
  EASEL_REQUIRE_DATA(bonsai, "vr-bonsai-opensci/bonsai.nii.gz");
  EASEL_REQUIRE_DATA(engine, "vr-engine-opensci/engine.nii.gz");
  const Volume b = loadVolume(bonsai);
  EXPECT_EQ(b.dims(), (std::array<int, 3>{256, 256, 256}));
  EXPECT_EQ(b.type(), VoxelType::U8);
  EXPECT_NEAR(b.spacing().x, 1.0, 1e-6);
  EXPECT_GT(b.storedRange().max, 100.0);
  const Volume e = loadVolume(engine);
  EXPECT_EQ(e.dims(), (std::array<int, 3>{256, 256, 128}));
  EXPECT_EQ(e.type(), VoxelType::U8);
}

TEST(IoRealData, CtaAortaMeanHu) {
  EASEL_REQUIRE_DATA(dir, "cta-aorta-chest-totalseg/aorta_crop");
  const Volume ct = loadVolume(dir / "ct_cropped.nii.gz");
  const Volume aorta = loadVolume(dir / "aorta.nii.gz");
  EXPECT_EQ(ct.type(), VoxelType::I16);
  EXPECT_EQ(ct.dims(), (std::array<int, 3>{120, 126, 164}));
  EXPECT_EQ(aorta.dims(), ct.dims());
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(aorta.voxelToWorld[c][r], ct.voxelToWorld[c][r], 1e-4);
  double sum = 0.0;
  std::size_t n = 0;
  const auto& d = ct.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (aorta.stored(i, j, k) > 0) {
          sum += ct.value(i, j, k);
          ++n;
        }
  ASSERT_GT(n, 1000u);
  EXPECT_NEAR(sum / double(n), 353.0, 5.0);  // SOURCE.txt: mean HU inside the aorta mask = 353
  EXPECT_LT(ct.valueRange().min, -500.0);    // air/lung in HU, i.e. the rescale is applied
}

}  // namespace
}  // namespace easel::test
