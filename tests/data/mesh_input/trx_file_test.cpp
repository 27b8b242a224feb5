// loadTrx on TRX files written here, zip (stored, deflated) and directory forms: positions
// converted from RAS to LPS, one polyline per streamline, and every refusal an InputError that
// names the file and the entry.
#include "data/io/trx_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "tests/data/io/io_test_util.h"
#include "tests/data/mesh_input/trx_test_writer.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

void expectSample(const Mesh& m, const TrxSample& s, const fs::path& path) {
  EXPECT_EQ(m.source, path.string());
  EXPECT_TRUE(m.triangles.empty());
  EXPECT_TRUE(m.normals.empty());
  ASSERT_EQ(m.positions.size(), s.rasPositions.size());
  for (std::size_t i = 0; i < s.rasPositions.size(); ++i) {
    const glm::vec3& r = s.rasPositions[i];
    EXPECT_EQ(m.positions[i], glm::vec3(-r.x, -r.y, r.z)) << "vertex " << i;
  }
  ASSERT_EQ(m.polylines.size(), s.lineLengths.size());
  std::uint32_t next = 0;
  for (std::size_t l = 0; l < s.lineLengths.size(); ++l) {
    ASSERT_EQ(m.polylines[l].size(), s.lineLengths[l]) << "streamline " << l;
    for (std::uint32_t v : m.polylines[l]) EXPECT_EQ(v, next++);
  }
}

// loadTrx(path) must throw an InputError for `path` whose message holds every part.
void expectTrxRefused(const fs::path& path, const std::vector<std::string>& parts) {
  try {
    loadTrx(path);
    ADD_FAILURE() << path << " accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path.string());
    for (const std::string& part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  }
}

// Writes `entries` as a stored zip, a deflated zip and a directory; each must be refused.
void expectAllFormsRefused(const TempDir& dir, const std::string& stem,
                           const std::vector<TrxFileEntry>& entries,
                           const std::vector<std::string>& parts) {
  writeTrxZip(dir / (stem + "-stored.trx"), entries, false);
  expectTrxRefused(dir / (stem + "-stored.trx"), parts);
  writeTrxZip(dir / (stem + "-deflated.trx"), entries, true);
  expectTrxRefused(dir / (stem + "-deflated.trx"), parts);
  fs::remove_all(dir / (stem + "-dir.trx"));
  writeTrxDirectory(dir / (stem + "-dir.trx"), entries);
  expectTrxRefused(dir / (stem + "-dir.trx"), parts);
}

struct Encoding {
  TrxPositions positions;
  TrxOffsets offsets;
  bool sentinel;
};

class TrxEncodings : public ::testing::TestWithParam<Encoding> {};

TEST_P(TrxEncodings, EveryFormReadsTheSameStreamlines) {
  TempDir dir;
  const TrxSample s = sampleTrx(GetParam().positions, GetParam().offsets, GetParam().sentinel);
  writeTrxZip(dir / "stored.trx", s.entries, false);
  writeTrxZip(dir / "deflated.trx", s.entries, true);
  writeTrxDirectory(dir / "folder.trx", s.entries);
  for (const char* name : {"stored.trx", "deflated.trx", "folder.trx"}) {
    SCOPED_TRACE(name);
    expectSample(loadTrx(dir / name), s, dir / name);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Trx, TrxEncodings,
    ::testing::Values(Encoding{TrxPositions::Float32, TrxOffsets::Uint32, true},
                      Encoding{TrxPositions::Float32, TrxOffsets::Uint32, false},
                      Encoding{TrxPositions::Float16, TrxOffsets::Uint64, true},
                      Encoding{TrxPositions::Float16, TrxOffsets::Uint32, false},
                      Encoding{TrxPositions::Float64, TrxOffsets::Uint64, false},
                      Encoding{TrxPositions::Float64, TrxOffsets::Uint32, true}));

TEST(TrxFile, LoadMeshDispatchesTrx) {
  TempDir dir;
  const TrxSample s = sampleTrx();
  writeTrxZip(dir / "Tracts.TRX", s.entries, true);
  expectSample(loadMesh(dir / "Tracts.TRX"), s, dir / "Tracts.TRX");
  writeTrxDirectory(dir / "tracts.trx", s.entries);
  expectSample(loadMesh(dir / "tracts.trx"), s, dir / "tracts.trx");
}

TEST(TrxFile, WithoutOptionalFolders) {
  TempDir dir;
  TrxSample s = sampleTrx();
  for (const char* n : {"dps/", "dps/weight.float32", "groups/", "groups/AF_L.uint32"})
    removeEntry(s.entries, n);
  writeTrxZip(dir / "bare.trx", s.entries, false);
  expectSample(loadTrx(dir / "bare.trx"), s, dir / "bare.trx");
}

TEST(TrxFile, EmptyStreamlinesKeepTheirPlace) {
  TempDir dir;
  TrxSample s = sampleTrx();
  entryNamed(s.entries, "header.json").bytes = trxHeader(9, 4);
  entryNamed(s.entries, "offsets.uint32").bytes =
      std::string(reinterpret_cast<const char*>(std::vector<std::uint32_t>{0, 4, 4, 6}.data()), 16);
  writeTrxZip(dir / "gap.trx", s.entries, false);
  const Mesh m = loadTrx(dir / "gap.trx");
  ASSERT_EQ(m.polylines.size(), 4u);
  EXPECT_EQ(m.polylines[1].size(), 0u);
  EXPECT_EQ(m.polylines[3].size(), 3u);
}

TEST(TrxFile, HeaderErrors) {
  TempDir dir;
  const TrxSample good = sampleTrx();
  auto withHeader = [&](const std::string& text) {
    std::vector<TrxFileEntry> e = good.entries;
    entryNamed(e, "header.json").bytes = text;
    return e;
  };
  std::vector<TrxFileEntry> e = good.entries;
  removeEntry(e, "header.json");
  expectAllFormsRefused(dir, "noheader", e, {"has no header.json"});
  expectAllFormsRefused(dir, "syntax", withHeader("{\"NB_VERTICES\": 9,"),
                        {"header.json:1", "invalid JSON"});
  expectAllFormsRefused(dir, "array", withHeader("[1, 2]"), {"header.json", "expected an object"});
  expectAllFormsRefused(
      dir, "nokey",
      withHeader("{\"DIMENSIONS\": [1, 1, 1], \"VOXEL_TO_RASMM\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],"
                 "[0,0,0,1]], \"NB_STREAMLINES\": 3}"),
      {"header.json", "missing key NB_VERTICES"});
  std::string text = trxHeader(9, 3);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return withHeader(t);
  };
  expectAllFormsRefused(dir, "string", replaced("\"NB_VERTICES\": 9", "\"NB_VERTICES\": \"9\""),
                        {"header.json:3", "/NB_VERTICES", "expected an integer"});
  expectAllFormsRefused(dir, "negative", replaced("\"NB_VERTICES\": 9", "\"NB_VERTICES\": -1"),
                        {"/NB_VERTICES", "must be in [0, 2147483648]"});
  expectAllFormsRefused(dir, "absurd",
                        replaced("\"NB_VERTICES\": 9", "\"NB_VERTICES\": 9000000000000"),
                        {"/NB_VERTICES", "must be in [0, 2147483648]"});
  expectAllFormsRefused(dir, "hugelines",
                        replaced("\"NB_STREAMLINES\": 3", "\"NB_STREAMLINES\": 4294967296"),
                        {"/NB_STREAMLINES", "must be in [0, 2147483648]"});
  expectAllFormsRefused(dir, "fraction",
                        replaced("\"NB_STREAMLINES\": 3", "\"NB_STREAMLINES\": 2.5"),
                        {"/NB_STREAMLINES", "expected an integer"});
  expectAllFormsRefused(dir, "dims", replaced("[20, 30, 40]", "[20, 30]"),
                        {"/DIMENSIONS", "expected an array of 3 integers"});
  expectAllFormsRefused(dir, "dimzero", replaced("[20, 30, 40]", "[20, 0, 40]"),
                        {"/DIMENSIONS/1", "must be in [1,"});
  expectAllFormsRefused(dir, "affine", replaced("[0, 0, 0, 1]]", "[0, 0, 1]]"),
                        {"/VOXEL_TO_RASMM/3", "expected 4 numbers, got 3"});
  expectAllFormsRefused(dir, "affinerows", replaced(", [0, 0, 0, 1]]", "]"),
                        {"/VOXEL_TO_RASMM", "expected 4 rows of 4 numbers"});
  expectAllFormsRefused(dir, "nolines", replaced("\"NB_STREAMLINES\": 3", "\"NB_STREAMLINES\": 0"),
                        {"has no streamlines"});
  expectAllFormsRefused(dir, "novertices", replaced("\"NB_VERTICES\": 9", "\"NB_VERTICES\": 0"),
                        {"has no vertices"});
  std::vector<TrxFileEntry> big = good.entries;
  entryNamed(big, "header.json").bytes = std::string(2 << 20, ' ');
  writeTrxZip(dir / "bigheader.trx", big, true);
  expectTrxRefused(dir / "bigheader.trx", {"header.json", "1 MiB"});
}

TEST(TrxFile, EntryErrors) {
  TempDir dir;
  const TrxSample good = sampleTrx();
  std::vector<TrxFileEntry> e = good.entries;
  removeEntry(e, "positions.3.float32");
  expectAllFormsRefused(dir, "nopos", e, {"has no positions entry"});
  e = good.entries;
  removeEntry(e, "offsets.uint32");
  expectAllFormsRefused(dir, "nooff", e, {"has no offsets entry"});

  for (const char* bad : {"positions.3.int16", "positions.3.float128", "positions.3."}) {
    e = good.entries;
    entryNamed(e, "positions.3.float32").name = bad;
    expectAllFormsRefused(dir, "posdtype", e, {bad, "unknown positions dtype"});
  }
  e = good.entries;
  entryNamed(e, "positions.3.float32").name = "positions.4.float32";
  expectAllFormsRefused(dir, "pos4", e, {"positions.4.float32", "3 components"});
  e = good.entries;
  entryNamed(e, "offsets.uint32").name = "offsets.int32";
  expectAllFormsRefused(dir, "offdtype", e, {"offsets.int32", "unknown offsets dtype"});
  e = good.entries;
  e.push_back({"positions.3.float64", std::string(9 * 3 * 8, '\0')});
  expectAllFormsRefused(dir, "twopos", e, {"two positions entries"});

  // Sizes against the header.
  e = good.entries;
  entryNamed(e, "positions.3.float32").bytes.resize(9 * 3 * 4 - 4);
  expectAllFormsRefused(dir, "shortpos", e,
                        {"positions.3.float32", "has 104 bytes", "NB_VERTICES 9", "needs 108"});
  e = good.entries;
  entryNamed(e, "positions.3.float32").bytes += std::string(12, '\0');
  expectAllFormsRefused(dir, "longpos", e, {"positions.3.float32", "has 120 bytes"});
  e = good.entries;
  entryNamed(e, "offsets.uint32").bytes.resize(8);
  expectAllFormsRefused(dir, "shortoff", e,
                        {"offsets.uint32", "has 8 bytes", "NB_STREAMLINES 3", "needs 12"});
  e = good.entries;
  entryNamed(e, "header.json").bytes = trxHeader(8, 3);
  expectAllFormsRefused(dir, "fewervertices", e, {"positions.3.float32", "NB_VERTICES 8"});
}

void setOffsets(std::vector<TrxFileEntry>& e, const std::vector<std::uint32_t>& offsets) {
  entryNamed(e, "offsets.uint32").bytes =
      std::string(reinterpret_cast<const char*>(offsets.data()), offsets.size() * 4);
}

TEST(TrxFile, OffsetErrors) {
  TempDir dir;
  const TrxSample good = sampleTrx();
  std::vector<TrxFileEntry> e = good.entries;
  setOffsets(e, {0, 6, 4});
  expectAllFormsRefused(dir, "decreasing", e,
                        {"offsets.uint32", "offsets decrease at streamline 2"});
  e = good.entries;
  setOffsets(e, {0, 4, 10});
  expectAllFormsRefused(dir, "beyond", e, {"offsets.uint32", "streamline 2 starts at vertex 10"});
  e = good.entries;
  setOffsets(e, {0, 4, 4000000000u});
  expectAllFormsRefused(dir, "huge", e, {"beyond NB_VERTICES 9"});
  e = good.entries;
  setOffsets(e, {1, 4, 6});
  expectAllFormsRefused(dir, "first", e, {"first streamline starts at vertex 1"});
  e = good.entries;
  setOffsets(e, {0, 4, 6, 8});
  expectAllFormsRefused(dir, "sentinel", e, {"end sentinel) is 8", "NB_VERTICES 9"});
  e = good.entries;
  removeEntry(e, "offsets.uint32");
  const std::vector<std::uint64_t> wide{0, 4, 6, std::uint64_t{1} << 40};
  e.push_back({"offsets.uint64", std::string(reinterpret_cast<const char*>(wide.data()), 32)});
  expectAllFormsRefused(dir, "sentinel64", e, {"offsets.uint64", "end sentinel) is 1099511627776"});
}

TEST(TrxFile, NonFinitePositions) {
  TempDir dir;
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()}) {
    TrxSample s = sampleTrx();
    std::string& bytes = entryNamed(s.entries, "positions.3.float32").bytes;
    std::memcpy(bytes.data() + (5 * 3 + 1) * 4, &bad, 4);
    expectAllFormsRefused(dir, "nan", s.entries,
                          {"positions.3.float32", "vertex 5", "not a finite"});
  }
  TrxSample s16 = sampleTrx(TrxPositions::Float16);
  std::string& half = entryNamed(s16.entries, "positions.3.float16").bytes;
  const std::uint16_t inf = 0x7c00;
  std::memcpy(half.data() + (2 * 3 + 2) * 2, &inf, 2);
  expectAllFormsRefused(dir, "half", s16.entries, {"positions.3.float16", "vertex 2"});
  TrxSample s64 = sampleTrx(TrxPositions::Float64);
  std::string& dbl = entryNamed(s64.entries, "positions.3.float64").bytes;
  const double big = 1e300;  // finite, but not in float32
  std::memcpy(dbl.data() + (8 * 3) * 8, &big, 8);
  expectAllFormsRefused(dir, "overflow", s64.entries, {"positions.3.float64", "vertex 8"});
}

TEST(TrxFile, TruncatedArchives) {
  TempDir dir;
  const TrxSample s = sampleTrx();
  for (bool deflate : {false, true}) {
    const fs::path whole = dir / (deflate ? "whole-deflated.trx" : "whole-stored.trx");
    writeTrxZip(whole, s.entries, deflate);
    const std::string bytes = readBytes(whole);
    for (std::size_t cut :
         {std::size_t(1), std::size_t(4), std::size_t(30), std::size_t(100), bytes.size() / 3,
          bytes.size() / 2, bytes.size() - 100, bytes.size() - 22, bytes.size() - 1}) {
      SCOPED_TRACE(cut);
      const fs::path p =
          dir / ("cut-" + std::to_string(deflate) + "-" + std::to_string(cut) + ".trx");
      writeBytes(p, bytes.substr(0, cut));
      expectTrxRefused(p, {"zip"});
    }
  }
  writeBytes(dir / "empty.trx", "");
  expectTrxRefused(dir / "empty.trx", {"empty"});
  writeBytes(dir / "text.trx", "{\"NB_VERTICES\": 9}\n");
  expectTrxRefused(dir / "text.trx", {"not a readable zip archive"});
  expectTrxRefused(dir / "missing.trx", {"not found"});
}

// Offsets of the local and central headers of `name` in a zip written by writeTrxZip.
std::size_t headerOffset(const std::string& zip, const std::string& signature,
                         const std::string& name) {
  for (std::size_t at = zip.find(signature); at != std::string::npos;
       at = zip.find(signature, at + 1)) {
    const std::size_t nameAt = at + (signature[2] == '\3' ? 30 : 46);
    if (zip.compare(nameAt, name.size(), name) == 0) return at;
  }
  return std::string::npos;
}

// Where the data of the entry whose local header is at `at` begins.
std::size_t dataOffset(const std::string& zip, std::size_t at) {
  auto u16 = [&](std::size_t o) {
    return std::size_t(std::uint8_t(zip[o])) | std::size_t(std::uint8_t(zip[o + 1])) << 8;
  };
  return at + 30 + u16(at + 26) + u16(at + 28);
}

TEST(TrxFile, CorruptArchives) {
  TempDir dir;
  const TrxSample s = sampleTrx();
  const std::string central("PK\1\2", 4), local("PK\3\4", 4);
  {  // Flipped bytes inside deflated positions: inflate error or CRC mismatch.
    writeTrxZip(dir / "d.trx", s.entries, true);
    std::string bytes = readBytes(dir / "d.trx");
    const std::size_t at = headerOffset(bytes, local, "positions.3.float32");
    ASSERT_NE(at, std::string::npos);
    for (std::size_t k = 0; k < 6; ++k) bytes[dataOffset(bytes, at) + 4 + k] ^= char(0x5a);
    writeBytes(dir / "flipped.trx", bytes);
    expectTrxRefused(dir / "flipped.trx", {"zip entry 'positions.3.float32'"});
  }
  {  // Flipped bytes inside stored positions: the CRC tells.
    writeTrxZip(dir / "s.trx", s.entries, false);
    std::string bytes = readBytes(dir / "s.trx");
    const std::size_t at = headerOffset(bytes, local, "positions.3.float32");
    ASSERT_NE(at, std::string::npos);
    bytes[dataOffset(bytes, at) + 5] ^= char(0x01);
    writeBytes(dir / "crc.trx", bytes);
    expectTrxRefused(dir / "crc.trx", {"zip entry 'positions.3.float32'", "CRC"});
  }
  {  // An unsupported compression method in the central directory.
    std::string bytes = readBytes(dir / "s.trx");
    const std::size_t at = headerOffset(bytes, central, "positions.3.float32");
    ASSERT_NE(at, std::string::npos);
    bytes[at + 10] = 12;  // bzip2
    writeBytes(dir / "method.trx", bytes);
    expectTrxRefused(dir / "method.trx", {"'positions.3.float32'", "compression method 12"});
  }
  {  // The encryption flag.
    std::string bytes = readBytes(dir / "s.trx");
    const std::size_t at = headerOffset(bytes, central, "offsets.uint32");
    ASSERT_NE(at, std::string::npos);
    bytes[at + 8] |= 1;
    writeBytes(dir / "encrypted.trx", bytes);
    expectTrxRefused(dir / "encrypted.trx", {"'offsets.uint32' is encrypted"});
  }
  {  // A local header that does not match the central directory.
    std::string bytes = readBytes(dir / "s.trx");
    const std::size_t at = headerOffset(bytes, local, "header.json");
    ASSERT_NE(at, std::string::npos);
    bytes[at] = 'X';
    writeBytes(dir / "local.trx", bytes);
    expectTrxRefused(dir / "local.trx", {"'header.json' cannot be opened"});
  }
  {  // A central directory declaring more than the compressed bytes can hold.
    TrxSample big = sampleTrx(TrxPositions::Float32, TrxOffsets::Uint32, /*sentinel=*/false);
    entryNamed(big.entries, "header.json").bytes = trxHeader(1000000, 3);
    for (bool deflate : {false, true}) {
      writeTrxZip(dir / "big.trx", big.entries, deflate);
      std::string bytes = readBytes(dir / "big.trx");
      const std::size_t at = headerOffset(bytes, central, "positions.3.float32");
      ASSERT_NE(at, std::string::npos);
      const std::uint32_t declared = 12000000;
      std::memcpy(&bytes[at + 24], &declared, 4);
      writeBytes(dir / "bomb.trx", bytes);
      expectTrxRefused(dir / "bomb.trx", {"'positions.3.float32'",
                                          deflate ? "beyond deflate's 1032:1" : "is stored"});
    }
  }
  {  // Two entries of one name.
    std::vector<TrxFileEntry> e = s.entries;
    e.push_back(e[0]);
    writeTrxZip(dir / "dup.trx", e, false);
    expectTrxRefused(dir / "dup.trx", {"two entries named 'header.json'"});
  }
}

TEST(TrxFile, DirectoryErrors) {
  TempDir dir;
  const TrxSample s = sampleTrx();
  writeTrxDirectory(dir / "t.trx", s.entries);
  fs::remove(dir / "t.trx" / "offsets.uint32");
  fs::create_directories(dir / "t.trx" / "offsets.uint32");  // a folder is not the entry
  expectTrxRefused(dir / "t.trx", {"has no offsets entry"});
}

}  // namespace
}  // namespace easel::test
