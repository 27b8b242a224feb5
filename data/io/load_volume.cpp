// loadVolume(): the common checks, then one reader per file family (volume_formats.h) or the
// DICOM series loader for directories and .dcm files.
#include "data/io/load_volume.h"

#include <system_error>

#include "data/error.h"
#include "data/io/dicom_series.h"
#include "data/io/file_checks.h"
#include "data/io/volume_formats.h"

namespace easel {

namespace fs = std::filesystem;

namespace {

struct Format {
  const char* extension;
  const char* name;
  Volume (*read)(const fs::path&);
};

constexpr Format kFormats[] = {
    {".vti", "VTK XML image (.vti)", io::readVtkXmlImage},
    {".vtk", "legacy VTK structured points (.vtk)", io::readVtkLegacyImage},
    {".mha", "MetaImage (.mha)", io::readMetaImage},
    {".mhd", "MetaImage (.mhd)", io::readMetaImage},
    {".nrrd", "NRRD (.nrrd)", io::readNrrd},
    {".nhdr", "NRRD detached header (.nhdr)", io::readNrrd},
    {".nii", "NIfTI (.nii)", io::readNifti},
    {".nii.gz", "NIfTI (.nii.gz)", io::readNifti},
};

const Format* findFormat(const std::string& ext) {
  for (const Format& f : kFormats)
    if (ext == f.extension) return &f;
  return nullptr;
}

std::string supportedList() {
  std::string s;
  for (const Format& f : kFormats) s += std::string(f.extension) + " ";
  return s + ".dcm, or a DICOM directory";
}

void requireListableDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot list the directory: " + ec.message());
}

void reportNonFinite(Volume& v, const fs::path& path) {
  if (const std::size_t bad = v.nonFiniteCount(); bad > 0)
    v.warnings.push_back(path.string() + ": " + std::to_string(bad) + " of " +
                         std::to_string(v.voxelCount() * std::size_t(v.components())) +
                         " voxel values are NaN or infinite (kept; renderers treat them as transparent)");
}

}  // namespace

std::vector<std::string> volumeFileExtensions() {
  std::vector<std::string> e;
  for (const Format& f : kFormats) e.push_back(f.extension);
  e.push_back(".dcm");
  return e;
}

Volume loadVolume(const fs::path& path, const LoadOptions& options) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path.string(), "file or directory not found");
  const std::string ext = io::lowerExtension(path);
  const Format* format = findFormat(ext);

  Volume v;
  if (fs::is_directory(st)) {
    if (format) throw InputError(path.string(), std::string("is a directory, expected a ") + format->name + " file");
    requireListableDirectory(path);
    v = loadDicomSeries(path, options.seriesUid);
  } else if (ext == ".dcm") {
    io::requireReadableFile(path, "DICOM file");
    v = loadDicomSeries(path, options.seriesUid);
  } else if (!format) {
    throw InputError(path.string(), "unknown volume file extension '" + ext + "'; supported: " + supportedList());
  } else {
    v = format->read(path);
  }
  if (v.source.empty()) v.source = path.string();
  reportNonFinite(v, path);
  return v;
}

}  // namespace easel
