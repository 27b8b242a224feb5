// MetaImage: TransformMatrix honoured (vtkMetaImageReader 9.1 drops it), LOCAL and detached
// data, zlib-compressed data, 2-D images, refusals.
#include <gtest/gtest.h>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "data/io/metaimage_header.h"
#include "tests/data/io/io_test_util.h"

namespace easel::test {
namespace {

constexpr std::array<int, 3> kDims{4, 5, 6};
// Axis 0 along +y, axis 1 along -x (TransformMatrix lists axis by axis), spacing 0.5/0.75/1.25.
const glm::dmat4 kGeometry =
    affine(glm::dmat3(glm::dvec3(0, 0.5, 0), glm::dvec3(-0.75, 0, 0), glm::dvec3(0, 0, 1.25)), {10, -20, 30});

std::string header(const std::string& dataFile, bool compressed, const std::string& extra = "") {
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = " +
         std::string(compressed ? "True" : "False") +
         "\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 10 -20 30\nCenterOfRotation = 0 0 0\n"
         "AnatomicalOrientation = ALI\nElementSpacing = 0.5 0.75 1.25\nDimSize = 4 5 6\n" +
         extra + "ElementType = MET_SHORT\nElementDataFile = " + dataFile + "\n";
}

std::string coded() { return asBytes(codedVoxels<std::int16_t>(kDims)); }

TEST(IoMetaImage, LocalDataWithTransformMatrix) {
  TempDir dir;
  writeBytes(dir / "v.mha", header("LOCAL", false) + coded());
  const Volume v = loadVolume(dir / "v.mha");
  EXPECT_EQ(v.type(), VoxelType::I16);
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, kGeometry));
  EXPECT_TRUE(matricesNear(v.voxelToWorld, kGeometry, 1e-12));
  EXPECT_TRUE(v.warnings.empty()) << v.warnings.front();
}

TEST(IoMetaImage, CompressedLocalData) {
  TempDir dir;
  const std::string z = zlibBytes(coded());
  writeBytes(dir / "c.mha", header("LOCAL", true, "CompressedDataSize = " + std::to_string(z.size()) + "\n") + z);
  EXPECT_TRUE(voxelsAtFileWorld(loadVolume(dir / "c.mha"), kDims, kGeometry));
}

TEST(IoMetaImage, CompressedDataWithoutSizeAndBigEndian) {
  // vtkMetaImageReader 9.1 returns garbage for this one; Easel inflates it itself.
  TempDir dir;
  writeBytes(dir / "n.mha", header("LOCAL", true) + zlibBytes(coded()));
  EXPECT_TRUE(voxelsAtFileWorld(loadVolume(dir / "n.mha"), kDims, kGeometry));
  std::string swapped = coded();
  for (std::size_t i = 0; i + 1 < swapped.size(); i += 2) std::swap(swapped[i], swapped[i + 1]);
  std::string h = header("LOCAL", true);
  h.replace(h.find("BinaryDataByteOrderMSB = False"), 30, "BinaryDataByteOrderMSB = True");
  writeBytes(dir / "b.mha", h + zlibBytes(swapped));
  EXPECT_TRUE(voxelsAtFileWorld(loadVolume(dir / "b.mha"), kDims, kGeometry));
  writeBytes(dir / "z.raw", zlibBytes(coded()));
  writeBytes(dir / "z.mhd", header("z.raw", true));
  EXPECT_TRUE(voxelsAtFileWorld(loadVolume(dir / "z.mhd"), kDims, kGeometry));
}

TEST(IoMetaImage, DetachedData) {
  TempDir dir;
  writeBytes(dir / "v.raw", coded());
  writeBytes(dir / "v.mhd", header("v.raw", false));
  EXPECT_TRUE(voxelsAtFileWorld(loadVolume(dir / "v.mhd"), kDims, kGeometry));
}

TEST(IoMetaImage, TwoDimensionalImageIsOneSlice) {
  TempDir dir;
  const std::string h =
      "ObjectType = Image\nNDims = 2\nBinaryData = True\nCompressedData = False\nTransformMatrix = 0 1 1 0\n"
      "Offset = 1 2\nElementSpacing = 2 3\nDimSize = 4 5\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n";
  writeBytes(dir / "s.mha", h + asBytes(codedVoxels<float>({4, 5, 1})));
  const Volume v = loadVolume(dir / "s.mha");
  EXPECT_EQ(v.dims(), (std::array<int, 3>{4, 5, 1}));
  // The two axes swap x and y, which leaves a left-handed frame; z stays +z.
  EXPECT_TRUE(voxelsAtFileWorld(v, {4, 5, 1}, affine(glm::dmat3(glm::dvec3(0, 2, 0), glm::dvec3(3, 0, 0), glm::dvec3(0, 0, 1)), {1, 2, 0})));
}

TEST(IoMetaImage, MismatchedAnatomicalOrientationIsReported) {
  TempDir dir;
  std::string h = header("LOCAL", false);
  h.replace(h.find("ALI"), 3, "RAS");
  writeBytes(dir / "o.mha", h + coded());
  const Volume v = loadVolume(dir / "o.mha");
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_NE(v.warnings[0].find("AnatomicalOrientation RAS"), std::string::npos) << v.warnings[0];
}

TEST(IoMetaImage, Refusals) {
  TempDir dir;
  auto expectRefused = [&](const std::string& name, const std::string& text,
                           const std::string& part) { expectLoadRefused(dir, name, text, part); };
  std::string zero = header("LOCAL", false);
  zero.replace(zero.find("0.5 0.75 1.25"), 13, "0 0.75 1.25");
  expectRefused("zero.mha", zero + coded(), "spacing must be positive");
  std::string neg = header("LOCAL", false);
  neg.replace(neg.find("0.5 0.75 1.25"), 13, "0.5 -0.75 1.25");
  expectRefused("neg.mha", neg + coded(), "spacing must be positive");
  std::string absurd = header("LOCAL", false);
  absurd.replace(absurd.find("DimSize = 4 5 6"), 15, "DimSize = 90000 90000 90000");
  expectRefused("absurd.mha", absurd + coded(), "16 GiB");
  expectRefused("nodata.mhd", header("missing.raw", false), "missing.raw");
  expectRefused("garbage.mha", std::string("\x89PNG\r\n\x1a\n", 8) + coded(), "MetaImage header");
  std::string fourD = header("LOCAL", false);
  fourD.replace(fourD.find("NDims = 3"), 9, "NDims = 4");
  expectRefused("4d.mha", fourD + coded(), "NDims = 4");
}

TEST(IoMetaImageHeader, OrientationCodeOfIdentityIsRai) {
  EXPECT_EQ(io::itkOrientationCode(glm::dmat4(1.0)), "RAI");
  EXPECT_EQ(io::itkOrientationCode(kGeometry), "ALI");
}

}  // namespace
// Found by tests/fuzz/fuzz_volume_headers.cpp: a byte count beyond long long was converted
// without a check (undefined behaviour).
TEST(IoMetaImageHeader, AbsurdCompressedDataSizeIsRefused) {
  const std::string text = "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n"
                           "CompressedData = True\nCompressedDataSize = 1e300\nElementDataFile = LOCAL\n";
  try {
    io::parseMetaImageHeader(text, "mem.mha");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CompressedDataSize = 1e300 is not a byte count"),
              std::string::npos)
        << e.what();
  }
}

// MetaIO reads LOCAL, Local and local as "data in this file" and any other spelling as a file
// name; vtkMetaImageReader leaked on "LOCAl" (found by fuzz_volume_file).
TEST(IoMetaImage, LocalInAnotherSpellingIsRefused) {
  TempDir dir;
  for (const char* ok : {"LOCAL", "Local", "local"}) {
    writeBytes(dir / "v.mha", header(ok, false) + coded());
    EXPECT_NO_THROW(loadVolume(dir / "v.mha")) << ok;
  }
  expectLoadRefused(dir, "v.mha", header("LOCAl", false) + coded(),
                    "ElementDataFile = LOCAl: for data in this file write LOCAL");
  // A key MetaIO would copy into its 255-byte field name (found by fuzz_volume_file).
  expectLoadRefused(dir, "long.mha", std::string(300, 'K') + " = 1\n" + header("LOCAL", false) + coded(),
                    "is not a MetaImage key");
  expectLoadRefused(dir, "odd.mha", "Object<Type = Image\n" + header("LOCAL", false) + coded(),
                    "'Object<Type' is not a MetaImage key");
}

}  // namespace easel::test
