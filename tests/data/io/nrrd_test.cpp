// NRRD: spaces (LPS, RAS, LAS) converted to LPS, space directions honoured, VTK's layout
// guesses (first axis <= 9 taken as components, LAS row flip) overridden, detached headers.
#include <gtest/gtest.h>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "data/io/nrrd_header.h"
#include "tests/data/io/io_test_util.h"

namespace easel::test {
namespace {

// Axis 0 -> +y * 0.5, axis 1 -> -x * 0.75, axis 2 -> z * 1.25 in the file's space.
const char* kDirections = "space directions: (0,0.5,0) (-0.75,0,0) (0,0,1.25)\n";
const glm::dmat4 kFileGeometry =
    affine(glm::dmat3(glm::dvec3(0, 0.5, 0), glm::dvec3(-0.75, 0, 0), glm::dvec3(0, 0, 1.25)), {10, -20, 30});

std::string header(const std::array<int, 3>& d, const std::string& space, const std::string& encoding,
                   const std::string& extra = "") {
  return "NRRD0004\n# written by easel_io_tests\ntype: short\ndimension: 3\nspace: " + space + "\nsizes: " +
         std::to_string(d[0]) + " " + std::to_string(d[1]) + " " + std::to_string(d[2]) + "\n" + kDirections +
         "kinds: domain domain domain\nendian: little\nencoding: " + encoding + "\nspace origin: (10,-20,30)\n" +
         extra + "\n";
}

std::string codedShorts(const std::array<int, 3>& d) { return asBytes(codedVoxels<std::int16_t>(d)); }

glm::dmat4 flipToLps(const glm::dvec3& flips, const glm::dmat4& m) {
  glm::dmat4 f(1.0);
  for (int a = 0; a < 3; ++a) f[a][a] = flips[a];
  return f * m;
}

struct Case {
  std::array<int, 3> dims;
  std::string space;
  glm::dvec3 flips;
  std::string encoding;
};

class IoNrrdSpaces : public ::testing::TestWithParam<Case> {};

TEST_P(IoNrrdSpaces, VoxelsLandWhereTheHeaderSays) {
  const Case& c = GetParam();
  TempDir dir;
  const auto path = dir / "v.nrrd";
  const std::string data = codedShorts(c.dims);
  writeBytes(path, header(c.dims, c.space, c.encoding) + (c.encoding == "gzip" ? gzipBytes(data) : data));
  const Volume v = loadVolume(path);
  EXPECT_EQ(v.type(), VoxelType::I16);
  EXPECT_EQ(v.components(), 1);
  EXPECT_EQ(v.dims(), c.dims);
  EXPECT_TRUE(voxelsAtFileWorld(v, c.dims, flipToLps(c.flips, kFileGeometry)));
  EXPECT_TRUE(matricesNear(v.voxelToWorld, flipToLps(c.flips, kFileGeometry), 1e-12));
}

// A first axis of 4 samples is what vtkNrrdReader 9.1 would take for vector components.
INSTANTIATE_TEST_SUITE_P(
    Io, IoNrrdSpaces,
    ::testing::Values(Case{{12, 5, 6}, "left-posterior-superior", {1, 1, 1}, "raw"},
                      Case{{4, 5, 6}, "left-posterior-superior", {1, 1, 1}, "raw"},
                      Case{{4, 5, 6}, "LPS", {1, 1, 1}, "gzip"},
                      Case{{12, 5, 6}, "right-anterior-superior", {-1, -1, 1}, "raw"},
                      Case{{4, 5, 6}, "RAS", {-1, -1, 1}, "gzip"},
                      Case{{12, 5, 6}, "left-anterior-superior", {1, -1, 1}, "raw"},
                      Case{{4, 5, 6}, "left-anterior-superior", {1, -1, 1}, "gzip"}));

TEST(IoNrrd, FrameNoteNamesTheConvertedSpace) {
  TempDir dir;
  const std::array<int, 3> d{12, 5, 6};
  writeBytes(dir / "r.nrrd", header(d, "right-anterior-superior", "raw") + codedShorts(d));
  EXPECT_EQ(loadVolume(dir / "r.nrrd").frameNote, "RAS (NRRD space), converted to LPS");
  writeBytes(dir / "l.nrrd", header(d, "left-posterior-superior", "raw") + codedShorts(d));
  EXPECT_EQ(loadVolume(dir / "l.nrrd").frameNote, "LPS");
}

TEST(IoNrrd, DetachedHeaderRawAndGzip) {
  TempDir dir;
  const std::array<int, 3> d{4, 5, 6};
  const std::string data = codedShorts(d);
  std::filesystem::create_directories(dir / "data");
  writeBytes(dir / "data/v.raw", data);
  std::string h = header(d, "left-posterior-superior", "raw", "data file: data/v.raw\n");
  h.pop_back();  // a detached header may end without the blank line
  writeBytes(dir / "v.nhdr", h);
  const Volume v = loadVolume(dir / "v.nhdr");
  EXPECT_TRUE(voxelsAtFileWorld(v, d, kFileGeometry));

  writeBytes(dir / "v.raw.gz", gzipBytes(data));
  writeBytes(dir / "g.nhdr", header(d, "right-anterior-superior", "gzip", "data file: v.raw.gz\n"));
  const Volume g = loadVolume(dir / "g.nhdr");
  EXPECT_TRUE(voxelsAtFileWorld(g, d, flipToLps({-1, -1, 1}, kFileGeometry)));
}

// vtkNrrdReader 9.1 never returns on a header whose last line has no newline (found by the
// fault-injection test: the blank line of a detached header flipped to a vertical tab).
TEST(IoNrrd, DetachedHeaderWhoseLastLineHasNoNewlineIsRefused) {
  TempDir dir;
  const std::array<int, 3> d{4, 5, 6};
  writeBytes(dir / "v.raw", codedShorts(d));
  std::string h = header(d, "LPS", "raw", "data file: v.raw\n");
  h.pop_back();
  for (const std::string& bad : {h.substr(0, h.size() - 1), h + "\x0b", h + "x"})
    expectLoadRefused(dir, "v.nhdr", bad, "ends without a newline");
  writeBytes(dir / "v.nhdr", h);
  EXPECT_NO_THROW(loadVolume(dir / "v.nhdr"));
}

// vtkNrrdReader 9.1 hangs on NUL bytes on the magic line as well (found by fuzz_volume_file).
TEST(IoNrrd, DamagedMagicLineIsRefused) {
  TempDir dir;
  const std::array<int, 3> d{4, 5, 6};
  const std::string h = header(d, "LPS", "raw");
  for (const std::string& magic : {std::string("NRRD0004\x01\0\0-", 13), std::string("NRRD00045"),
                                   std::string("NRRD000")})
    expectLoadRefused(dir, "v.nrrd", magic + h.substr(h.find('\n')) + codedShorts(d),
                      "the first line is not a NRRD magic");
}

TEST(IoNrrd, DetachedDataFileMissingIsNamed) {
  TempDir dir;
  const std::array<int, 3> d{4, 5, 6};
  writeBytes(dir / "v.nhdr", header(d, "LPS", "raw", "data file: nowhere.raw\n"));
  try {
    loadVolume(dir / "v.nhdr");
    FAIL() << "missing data file accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), (dir / "v.nhdr").string());
    EXPECT_NE(std::string(e.what()).find("nowhere.raw"), std::string::npos) << e.what();
  }
}

TEST(IoNrrd, LeadingVectorAxisBecomesComponents) {
  TempDir dir;
  const std::array<int, 3> d{12, 5, 6};
  std::vector<std::uint8_t> rgb(3 * 12 * 5 * 6);
  for (std::size_t n = 0; n < rgb.size(); ++n) rgb[n] = std::uint8_t(n % 3 == 0 ? (n / 3) % 256 : n % 3);
  const std::string h =
      "NRRD0005\ntype: uint8\ndimension: 4\nspace: left-posterior-superior\nsizes: 3 12 5 6\n"
      "space directions: none (1,0,0) (0,1,0) (0,0,1)\nkinds: RGB-color domain domain domain\n"
      "encoding: raw\nspace origin: (0,0,0)\n\n";
  writeBytes(dir / "rgb.nrrd", h + asBytes(rgb));
  const Volume v = loadVolume(dir / "rgb.nrrd");
  EXPECT_EQ(v.components(), 3);
  EXPECT_EQ(v.dims(), d);
  EXPECT_EQ(v.stored(5, 0, 0, 0), 5);
  EXPECT_EQ(v.stored(5, 0, 0, 1), 1);
  EXPECT_EQ(v.stored(5, 0, 0, 2), 2);
  EXPECT_EQ(v.stored(0, 1, 0, 0), 12);
}

TEST(IoNrrd, SpacingsWithoutSpaceAreAxisAlignedWithWarning) {
  TempDir dir;
  const std::array<int, 3> d{4, 5, 6};
  writeBytes(dir / "s.nrrd",
             "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 5 6\nspacings: 0.5 2 3\nendian: little\n"
             "encoding: raw\n\n" + asBytes(codedVoxels<float>(d)));
  const Volume v = loadVolume(dir / "s.nrrd");
  EXPECT_TRUE(voxelsAtFileWorld(v, d, affine(glm::dmat3(glm::dvec3(0.5, 0, 0), glm::dvec3(0, 2, 0), glm::dvec3(0, 0, 3)), {0, 0, 0})));
  ASSERT_FALSE(v.warnings.empty());
  EXPECT_NE(v.warnings.back().find("no 'space'"), std::string::npos) << v.warnings.back();
}

TEST(IoNrrd, BigEndianShorts) {
  TempDir dir;
  const std::array<int, 3> d{12, 2, 2};
  std::string data;
  for (int n = 0; n < 48; ++n) {
    const int v = n * 300 - 1000;
    data += char((v >> 8) & 0xff);
    data += char(v & 0xff);
  }
  std::string h = header(d, "LPS", "raw");
  h.replace(h.find("endian: little"), 14, "endian: big");
  writeBytes(dir / "be.nrrd", h + data);
  const Volume v = loadVolume(dir / "be.nrrd");
  EXPECT_EQ(v.stored(0, 0, 0), -1000);
  EXPECT_EQ(v.stored(1, 0, 0), -700);
  EXPECT_EQ(v.stored(11, 1, 1), 47 * 300 - 1000);
}

TEST(IoNrrd, RefusesWhatVtkWouldMisread) {
  TempDir dir;
  const std::array<int, 3> d{12, 5, 6};
  auto expectRefused = [&](const std::string& name, const std::string& text,
                           const std::string& part) { expectLoadRefused(dir, name, text, part); };
  expectRefused("ascii.nrrd", header(d, "LPS", "ascii") + "0 1 2 3\n", "ascii");
  expectRefused("time.nrrd", header(d, "left-posterior-superior-time", "raw") + codedShorts(d), "time");
  expectRefused("zero.nrrd",
                "NRRD0004\ntype: short\ndimension: 3\nsizes: 12 5 6\nspacings: 0 1 1\nencoding: raw\n\n" + codedShorts(d),
                "spacing 0 must be positive");
  expectRefused("neg.nrrd",
                "NRRD0004\ntype: short\ndimension: 3\nsizes: 12 5 6\nspacings: 1 -1 1\nencoding: raw\n\n" + codedShorts(d),
                "must be positive");
  std::string zeroDir = header(d, "LPS", "raw");
  zeroDir.replace(zeroDir.find("(-0.75,0,0)"), 11, "(0,0,0)");
  expectRefused("zerodir.nrrd", zeroDir + codedShorts(d), "zero");
  expectRefused("magic.nrrd", "NRRX0004\n" + codedShorts(d), "magic");
  expectRefused("nosizes.nrrd", "NRRD0004\ntype: short\ndimension: 3\nencoding: raw\n\n" + codedShorts(d), "'sizes'");
  expectRefused("absurd.nrrd",
                "NRRD0004\ntype: float\ndimension: 3\nsizes: 100000 100000 100000\nencoding: raw\n\n" + codedShorts(d),
                "16 GiB");
  expectRefused("unknown.nrrd", "NRRD0004\ntype: quaternion\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n", "unknown type");
}

TEST(IoNrrdHeader, ParsesWithoutVtk) {
  const std::string text =
      "NRRD0004\r\ntype: unsigned short\r\ndimension: 3\r\nspace: RAS\r\nsizes: 2 3 4\r\n"
      "space directions: (2,0,0) (0, 3, 0) (0,0,4)\r\nendian: little\r\nencoding: gz\r\n"
      "space origin: (1,2,3)\r\n\r\nDATA";
  const io::NrrdHeader h = io::parseNrrdHeader(text, "mem.nrrd");
  EXPECT_EQ(h.type, "uint16");
  EXPECT_EQ(h.encoding, "gzip");
  EXPECT_EQ(h.dims, (std::array<long long, 3>{2, 3, 4}));
  EXPECT_EQ(h.dataOffset, text.size() - 4);
  EXPECT_TRUE(matricesNear(h.voxelToWorld, affine(glm::dmat3(glm::dvec3(-2, 0, 0), glm::dvec3(0, -3, 0), glm::dvec3(0, 0, 4)), {-1, -2, 3}), 0));
}

// Found by tests/fuzz/fuzz_volume_headers.cpp and fuzz_volume_file.cpp: a dimension beyond int
// (undefined behaviour when converted), and a NUL inside the header, on which vtkNrrdReader 9.1
// never returns.
TEST(IoNrrdHeader, AbsurdDimensionAndANulByteAreRefused) {
  const std::string good = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: little\n"
                           "encoding: raw\n\n";
  auto refused = [](const std::string& text, const std::string& part) {
    try {
      io::parseNrrdHeader(text, "mem.nrrd");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  std::string huge = good;
  huge.replace(huge.find("dimension: 3"), 12, "dimension: 1e58");
  refused(huge, "dimension 1e58 is not supported");
  std::string nul = good;
  nul.insert(nul.find("endian"), std::string("sp\0e: x\n", 9));
  refused(nul, "holds a NUL byte");
}

}  // namespace
}  // namespace easel::test
