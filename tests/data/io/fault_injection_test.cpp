// Fault injection for every loader: bytes flipped in the header and in the voxel data of each
// volume format, of one slice of a DICOM series, and of each mesh format. A flip must end in one
// of: an error that names the file, the same data, or data that differ only as far as the flip
// reaches (one voxel for raw binary voxels; never anything for a checksummed compressed stream).
// A crash, another exception, VTK printing instead of reporting, a loaded object that breaks its
// own invariants, or a silently distorted volume is a failure.
//
// Each case prints one row of the fault matrix (docs/robustness.md); with EASEL_FAULT_MATRIX set
// the rows are appended to that file as JSON lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "tests/data/dicom/synthetic_series.h"
#include "tests/data/io/io_test_util.h"
#include "tests/data/io/volume_samples.h"
#include "tests/data/io/vtk_test_writers.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

enum class Outcome { Refused, Identical, Changed, GeometryChanged, Failure };

struct Tally {
  std::string loader, region;
  int flips = 0;
  std::map<Outcome, int> counts;
  std::size_t mostValuesChanged = 0;
  int changedWithWarning = 0;         // changed voxels or grid, and the load said so
  std::vector<std::string> failures;  // first few, with the offset

  void add(Outcome o, std::size_t valuesChanged, const std::string& detail, bool warned = false) {
    ++flips;
    ++counts[o];
    if (warned && (o == Outcome::Changed || o == Outcome::GeometryChanged)) ++changedWithWarning;
    if (o == Outcome::Changed) mostValuesChanged = std::max(mostValuesChanged, valuesChanged);
    if (o == Outcome::Failure && failures.size() < 5) failures.push_back(detail);
  }
  int count(Outcome o) const {
    auto it = counts.find(o);
    return it == counts.end() ? 0 : it->second;
  }
};

void report(const Tally& t) {
  std::ostringstream row;
  row << "{\"loader\":\"" << t.loader << "\",\"region\":\"" << t.region
      << "\",\"flips\":" << t.flips << ",\"refused\":" << t.count(Outcome::Refused)
      << ",\"identical\":" << t.count(Outcome::Identical)
      << ",\"changed\":" << t.count(Outcome::Changed)
      << ",\"most_values_changed\":" << t.mostValuesChanged
      << ",\"geometry_changed\":" << t.count(Outcome::GeometryChanged)
      << ",\"changed_with_warning\":" << t.changedWithWarning
      << ",\"failures\":" << t.count(Outcome::Failure) << "}";
  std::cout << "fault-matrix " << row.str() << "\n";
  if (const char* out = std::getenv("EASEL_FAULT_MATRIX"); out && *out)
    std::ofstream(out, std::ios::app) << row.str() << "\n";
  for (const std::string& f : t.failures)
    ADD_FAILURE() << t.loader << " (" << t.region << "): " << f;
}

// Offsets to flip in [begin, end): every byte when there are at most `most`, else `most`
// evenly spread ones.
std::vector<std::size_t> offsets(std::size_t begin, std::size_t end, std::size_t most) {
  std::vector<std::size_t> out;
  if (end <= begin) return out;
  const std::size_t n = end - begin;
  if (n <= most) {
    for (std::size_t i = begin; i < end; ++i) out.push_back(i);
  } else {
    for (std::size_t i = 0; i < most; ++i) out.push_back(begin + i * n / most);
  }
  return out;
}

bool sameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Stored values that differ between two volumes of one grid.
std::size_t valuesChanged(const Volume& a, const Volume& b) {
  std::size_t n = 0;
  const auto& d = a.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        for (int c = 0; c < a.components(); ++c)
          if (!sameValue(a.value(i, j, k, c), b.value(i, j, k, c))) ++n;
  return n;
}

// A loaded volume must be what it says it is, whatever its file held.
std::string brokenInvariant(const Volume& v) {
  for (int d : v.dims())
    if (d <= 0) return "a non-positive dimension";
  if (v.byteSize() != v.voxelCount() * std::size_t(v.components()) * voxelTypeSize(v.type()))
    return "a voxel buffer of the wrong size";
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(v.voxelToWorld[c][r])) return "a non-finite voxel-to-world matrix";
  if (!(v.minSpacing() > 0.0)) return "a zero spacing";
  return "";
}

struct Attempt {
  Outcome outcome = Outcome::Failure;
  std::size_t valuesChanged = 0;
  bool warned = false;  // the load added a warning the reference did not have
  std::string detail;
};

// Runs `sort`, which loads a file and sorts what loaded into an outcome. Whatever it throws is
// sorted here: an easel::Error naming `named` is a refusal, anything else a failure; text
// printed to stderr meanwhile is a failure too.
Attempt attemptLoad(const std::function<Attempt()>& sort, const std::string& named) {
  Attempt a;
  ::testing::internal::CaptureStderr();
  try {
    a = sort();
  } catch (const Error& e) {
    const std::string msg = e.what();
    if (msg.find(named) == std::string::npos)
      a.detail = "error not naming " + named + ": " + msg;
    else
      a.outcome = Outcome::Refused;
  } catch (const std::exception& e) {
    a.detail = std::string("not an easel::Error: ") + e.what();
  }
  const std::string printed = ::testing::internal::GetCapturedStderr();
  if (!printed.empty()) {
    a.outcome = Outcome::Failure;
    a.detail = "printed instead of reporting: " + printed.substr(0, 200);
  }
  return a;
}

// Loads `path` and sorts the volume against `reference`.
Attempt compareVolume(const fs::path& path, const Volume& reference) {
  Attempt a;
  const Volume v = loadVolume(path);
  a.warned = v.warnings.size() > reference.warnings.size();
  if (const std::string broken = brokenInvariant(v); !broken.empty()) {
    a.detail = "loaded with " + broken;
  } else if (v.dims() != reference.dims() || v.components() != reference.components() ||
             v.voxelToWorld != reference.voxelToWorld) {
    a.outcome = Outcome::GeometryChanged;
  } else {
    a.valuesChanged = valuesChanged(v, reference);
    a.outcome = a.valuesChanged == 0 ? Outcome::Identical : Outcome::Changed;
  }
  return a;
}

std::string flipped(std::string bytes, std::size_t at, unsigned char mask) {
  bytes[at] = static_cast<char>(static_cast<unsigned char>(bytes[at]) ^ mask);
  return bytes;
}

// Flips each offset with each mask in `file`, sorts each load through attemptLoad(sort, named),
// restores the file.
Tally flipAndLoad(const std::string& loader, const std::string& region, const fs::path& file,
                  const std::vector<std::size_t>& at, std::initializer_list<unsigned char> masks,
                  const std::string& named, const std::function<Attempt()>& sort) {
  Tally t{loader, region};
  const std::string original = readBytes(file);
  for (std::size_t offset : at) {
    for (unsigned char mask : masks) {
      writeBytes(file, flipped(original, offset, mask));
      // EASEL_FAULT_TRACE=1 names each flip before it loads: the way to find a hang.
      if (std::getenv("EASEL_FAULT_TRACE"))
        std::cout << loader << " " << region << " byte " << offset << " ^ " << int(mask)
                  << std::endl;
      const Attempt a = attemptLoad(sort, named);
      std::ostringstream what;
      what << "byte " << offset << " ^ 0x" << std::hex << int(mask) << std::dec << ": " << a.detail;
      if (a.outcome == Outcome::Changed) what << " (" << a.valuesChanged << " values changed)";
      t.add(a.outcome, a.valuesChanged, what.str(), a.warned);
    }
  }
  writeBytes(file, original);
  return t;
}

// flipAndLoad for a volume: each load compared with `reference`.
Tally flipAndLoadVolume(const std::string& loader, const std::string& region, const fs::path& file,
                        const fs::path& load, const std::vector<std::size_t>& at,
                        std::initializer_list<unsigned char> masks, const Volume& reference,
                        const std::string& named) {
  return flipAndLoad(loader, region, file, at, masks, named,
                     [&] { return compareVolume(load, reference); });
}

class FaultInjection : public ::testing::TestWithParam<VolumeSample> {};

TEST_P(FaultInjection, FlippedBytesAreRefusedOrChangeOnlyWhatTheyHit) {
  TempDir dir;
  const VolumeSample& sample = GetParam();
  const SampleFiles files = sample.write(dir);
  const Volume reference = loadVolume(files.load);
  const std::string named = files.load.filename().string();

  // Header: every byte of a short header, both a low bit (a digit becomes another) and all bits.
  std::vector<std::size_t> headerAt;
  if (files.header != files.payload) {
    headerAt = offsets(0, fs::file_size(files.header), 400);
  } else {
    headerAt = offsets(0, files.payloadBegin, 400);
    for (std::size_t o : offsets(files.payloadEnd, fs::file_size(files.payload), 100))
      headerAt.push_back(o);
  }
  if (!headerAt.empty()) {
    const Tally h = flipAndLoadVolume(sample.name, "header", files.header, files.load, headerAt,
                                      {0x01, 0xFF}, reference, named);
    report(h);
    // Whatever a header flip does, it must not leave a broken or unreported volume; the
    // distinction between a wrong header that still describes a valid grid and a right one
    // cannot be made from the file alone (NIfTI and NRRD carry no header checksum).
    EXPECT_GT(h.count(Outcome::Refused), 0) << sample.name << ": no header flip was noticed";
  }

  const std::vector<std::size_t> payloadAt = offsets(files.payloadBegin, files.payloadEnd, 48);
  const Tally p = flipAndLoadVolume(sample.name, "voxel data", files.payload, files.load, payloadAt,
                                    {0x01, 0x10}, reference, named);
  report(p);
  EXPECT_EQ(p.count(Outcome::GeometryChanged), 0)
      << sample.name << ": a voxel-data flip changed the grid";
  switch (sample.payload) {
    case VolumeSample::Payload::Compressed:
      // The stream's checksum (gzip CRC-32, zlib Adler-32) must catch every flip that reaches
      // the data; changed voxels would be a silently wrong study.
      EXPECT_EQ(p.count(Outcome::Changed), 0)
          << sample.name << ": compressed data changed unnoticed";
      break;
    case VolumeSample::Payload::Raw:
      // One flipped byte is one voxel: the file says so, and nothing else may move.
    case VolumeSample::Payload::Text:
      // A digit may become another digit (one value); a broken or split number must be refused,
      // not shift every value after it.
      EXPECT_LE(p.mostValuesChanged, 1u) << sample.name;
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(Io, FaultInjection, ::testing::ValuesIn(volumeSamples()),
                         [](const ::testing::TestParamInfo<VolumeSample>& p) {
                           return sampleTestName(p.param.name);
                         });

// Offset of the pixel data element's value in a DICOM file written by vtk-dicom (explicit VR
// little endian: tag, "OW", 2 reserved bytes, 4-byte length).
std::size_t pixelDataOffset(const std::string& bytes) {
  const std::string tag("\xE0\x7F\x10\x00", 4);
  const std::size_t at = bytes.rfind(tag);
  return at == std::string::npos ? std::string::npos : at + 12;
}

TEST(FaultInjectionDicom, FlipsInOneSliceAreRefusedOrChangeOnlyThatSlice) {
  const fs::path dir = freshTempDir("fault-dicom");
  SyntheticSeries s;
  const std::vector<fs::path> files = writeSynthetic(dir, s);
  const Volume reference = loadVolume(dir);
  const fs::path slice = files[3];
  const std::string bytes = readBytes(slice);
  const std::size_t pixels = pixelDataOffset(bytes);
  ASSERT_NE(pixels, std::string::npos) << slice;

  const Tally h =
      flipAndLoadVolume("DICOM series", "header of one slice", slice, dir, offsets(0, pixels, 300),
                        {0x01, 0xFF}, reference, dir.filename().string());
  report(h);
  EXPECT_GT(h.count(Outcome::Refused), 0);
  // A slice whose header now says something else (its rescale) changes only with a warning.
  EXPECT_EQ(h.changedWithWarning, h.count(Outcome::Changed) + h.count(Outcome::GeometryChanged));
  const Tally p = flipAndLoadVolume("DICOM series", "pixel data of one slice", slice, dir,
                                    offsets(pixels, bytes.size(), 48), {0x01, 0x10}, reference,
                                    dir.filename().string());
  report(p);
  EXPECT_EQ(p.count(Outcome::GeometryChanged), 0);
  EXPECT_LE(p.mostValuesChanged, 1u);
  fs::remove_all(dir);
}

// Meshes have no voxels to compare; a loaded mesh must index only vertices it has, with finite
// positions and one normal per vertex or none.
std::string brokenMesh(const Mesh& m) {
  for (const glm::vec3& p : m.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "a non-finite vertex";
  for (const auto& t : m.triangles)
    for (std::uint32_t i : t)
      if (i >= m.positions.size()) return "a triangle past the vertices";
  for (const auto& l : m.polylines)
    for (std::uint32_t i : l)
      if (i >= m.positions.size()) return "a polyline past the vertices";
  if (!m.normals.empty() && m.normals.size() != m.positions.size())
    return "normals not one per vertex";
  return "";
}

struct MeshSample {
  const char* file;
  MeshFormat format;
};

class FaultInjectionMesh : public ::testing::TestWithParam<MeshSample> {};

TEST_P(FaultInjectionMesh, FlippedBytesAreRefusedOrLoadAValidMesh) {
  TempDir dir;
  const fs::path path = dir / GetParam().file;
  writeOctahedron(path, GetParam().format);
  const Mesh reference = loadMesh(path);
  const Tally t = flipAndLoad(
      std::string("mesh ") + GetParam().file, "whole file", path,
      offsets(0, fs::file_size(path), 400), {0x01, 0xFF}, path.string(), [&] {
        Attempt a;
        const Mesh m = loadMesh(path);
        a.detail = brokenMesh(m);
        if (a.detail.empty())
          a.outcome = m.positions == reference.positions && m.triangles == reference.triangles &&
                              m.polylines == reference.polylines && m.normals == reference.normals
                          ? Outcome::Identical
                          : Outcome::Changed;
        return a;
      });
  // A changed mesh is what the file now says (a moved vertex); only its validity can be checked.
  report(t);
}

INSTANTIATE_TEST_SUITE_P(Io, FaultInjectionMesh,
                         ::testing::Values(MeshSample{"a.stl", MeshFormat::StlAscii},
                                           MeshSample{"b.stl", MeshFormat::StlBinary},
                                           MeshSample{"m.obj", MeshFormat::Obj},
                                           MeshSample{"m.ply", MeshFormat::Ply},
                                           MeshSample{"m.vtp", MeshFormat::Vtp},
                                           MeshSample{"m.vtk", MeshFormat::LegacyVtk}),
                         [](const ::testing::TestParamInfo<MeshSample>& p) {
                           return sampleTestName(p.param.file);
                         });

}  // namespace
}  // namespace easel::test
