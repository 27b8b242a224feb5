#include "tests/data/io/volume_samples.h"

#include <cctype>
#include <stdexcept>

#include "tests/data/io/vtk_test_writers.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

std::string floatBytes() { return asBytes(codedVoxels<float>(kSampleDims)); }

std::string nrrdHeader(const std::string& encoding, const std::string& extra = "") {
  return "NRRD0004\ntype: float\ndimension: 3\nspace: LPS\nsizes: 12 10 8\n"
         "space directions: (1,0,0) (0,1,0) (0,0,1)\nendian: little\nencoding: " +
         encoding + "\nspace origin: (0,0,0)\n" + extra + "\n";
}

std::string mhaHeader(bool compressed, const std::string& dataFile = "LOCAL") {
  return std::string("ObjectType = Image\nNDims = 3\nBinaryData = True\nCompressedData = ") +
         (compressed ? "True" : "False") +
         "\nDimSize = 12 10 8\nElementType = MET_FLOAT\nElementDataFile = " + dataFile + "\n";
}

VtkImageSpec vtkSpec() {
  VtkImageSpec s;
  s.dims = kSampleDims;
  s.values = codedVoxels<float>(kSampleDims);
  return s;
}

// A header followed by its payload in one file.
SampleFiles oneFile(const fs::path& path, const std::string& header, const std::string& payload) {
  writeBytes(path, header + payload);
  return {path, path, path, header.size(), header.size() + payload.size()};
}

// A detached header naming a data file that holds only the payload.
SampleFiles detached(const fs::path& headerPath, const std::string& header,
                     const fs::path& dataPath, const std::string& payload) {
  writeBytes(dataPath, payload);
  writeBytes(headerPath, header);
  return {headerPath, headerPath, dataPath, 0, payload.size()};
}

// A file VTK wrote; the payload lies between the end of `before` and the start of `after`.
SampleFiles between(const fs::path& path, const std::string& before, const std::string& after) {
  const std::string bytes = readBytes(path);
  const std::size_t b = bytes.find(before);
  if (b == std::string::npos) throw std::runtime_error(path.string() + ": no '" + before + "'");
  const std::size_t begin = b + before.size();
  const std::size_t end = after.empty() ? bytes.size() : bytes.find(after, begin);
  if (end == std::string::npos) throw std::runtime_error(path.string() + ": no '" + after + "'");
  return {path, path, path, begin, end};
}

}  // namespace

std::string sampleNiftiBytes() {
  NiftiSpec s;
  s.dims = kSampleDims;
  s.sformCode = 1;
  s.srow[0][0] = s.srow[1][1] = s.srow[2][2] = 1.0f;
  s.voxels = floatBytes();
  return niftiBytes(s);
}

std::vector<VolumeSample> volumeSamples() {
  using P = VolumeSample::Payload;
  return {
      {"nii",
       [](const TempDir& d) {
         const std::string all = sampleNiftiBytes();
         const std::size_t voxels = floatBytes().size();
         return oneFile(d / "v.nii", all.substr(0, all.size() - voxels),
                        all.substr(all.size() - voxels));
       },
       P::Raw},
      // Header and voxels share one gzip stream: every byte of the file is compressed.
      {"nii.gz",
       [](const TempDir& d) { return oneFile(d / "v.nii.gz", "", gzipBytes(sampleNiftiBytes())); },
       P::Compressed},
      {"nrrd raw",
       [](const TempDir& d) { return oneFile(d / "v.nrrd", nrrdHeader("raw"), floatBytes()); },
       P::Raw},
      {"nrrd gzip",
       [](const TempDir& d) {
         return oneFile(d / "v.nrrd", nrrdHeader("gzip"), gzipBytes(floatBytes()));
       },
       P::Compressed},
      {"nhdr raw",
       [](const TempDir& d) {
         return detached(d / "v.nhdr", nrrdHeader("raw", "data file: v.raw\n"), d / "v.raw",
                         floatBytes());
       },
       P::Raw},
      {"nhdr gzip",
       [](const TempDir& d) {
         return detached(d / "v.nhdr", nrrdHeader("gzip", "data file: v.raw.gz\n"), d / "v.raw.gz",
                         gzipBytes(floatBytes()));
       },
       P::Compressed},
      {"mha raw",
       [](const TempDir& d) { return oneFile(d / "v.mha", mhaHeader(false), floatBytes()); },
       P::Raw},
      {"mha zlib",
       [](const TempDir& d) {
         return oneFile(d / "v.mha", mhaHeader(true), zlibBytes(floatBytes()));
       },
       P::Compressed},
      {"mhd raw",
       [](const TempDir& d) {
         return detached(d / "v.mhd", mhaHeader(false, "v.raw"), d / "v.raw", floatBytes());
       },
       P::Raw},
      {"vti ascii",
       [](const TempDir& d) {
         writeVti(d / "v.vti", vtkSpec(), XmlMode::Ascii);
         return between(d / "v.vti", "format=\"ascii\"", "</DataArray>");
       },
       P::Text},
      {"vti appended",
       [](const TempDir& d) {
         writeVti(d / "v.vti", vtkSpec(), XmlMode::Appended);
         return between(d / "v.vti", "<AppendedData encoding=\"raw\">\n   _",
                        "\n  </AppendedData>");
       },
       P::Raw},
      {"vti zlib",
       [](const TempDir& d) {
         writeVti(d / "v.vti", vtkSpec(), XmlMode::Compressed);
         return between(d / "v.vti", "<AppendedData encoding=\"raw\">\n   _",
                        "\n  </AppendedData>");
       },
       P::Compressed},
      {"vtk binary",
       [](const TempDir& d) {
         writeLegacyImage(d / "v.vtk", vtkSpec(), true);
         return between(d / "v.vtk", "LOOKUP_TABLE default\n", "");
       },
       P::Raw},
      {"vtk ascii",
       [](const TempDir& d) {
         writeLegacyImage(d / "v.vtk", vtkSpec(), false);
         return between(d / "v.vtk", "LOOKUP_TABLE default\n", "");
       },
       P::Text},
  };
}

std::string sampleTestName(const std::string& name) {
  std::string n = name;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

}  // namespace easel::test
