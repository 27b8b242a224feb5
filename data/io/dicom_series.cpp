#include "data/io/dicom_series.h"

#include <algorithm>
#include <cstdio>
#include <system_error>

#include "data/error.h"
#include "data/io/dicom_geometry.h"
#include "data/io/dicom_pixels.h"
#include "data/io/dicom_scan.h"
#include "data/io/dicom_slice_file.h"
#include "data/io/gdcm_messages.h"

namespace easel {
namespace fs = std::filesystem;
using dicom::SliceFile;
using dicom::SliceHeader;

namespace {

std::string leaf(const std::string& path) { return fs::path(path).filename().string(); }

// The directory a series path stands for: itself, or the folder of a slice file.
fs::path seriesDirectory(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path;
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

std::string listed(const std::vector<std::string>& items, std::size_t limit,
                   std::string (*show)(const std::string&)) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < limit; ++i) {
    out += (i ? ", " : "") + show(items[i]);
  }
  if (items.size() > limit) out += ", and " + std::to_string(items.size() - limit) + " more";
  return out;
}

std::string same(const std::string& s) { return s; }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Picks the series to load and says which others were left.
const dicom::ScannedSeries& chooseSeries(const dicom::DirectoryScan& scan, const fs::path& path,
                                         const fs::path& dir, const std::string& seriesUid,
                                         std::vector<std::string>& warnings) {
  const dicom::ScannedSeries* chosen = nullptr;
  std::string how;
  if (!seriesUid.empty()) {
    for (const auto& s : scan.series) {
      if (s.info.seriesUid == seriesUid) chosen = &s;
    }
    if (!chosen) {
      std::string found;
      for (const auto& s : scan.series)
        found += (found.empty() ? "" : "; ") + dicom::describeSeries(s.info);
      throw InputError(dir.string(), "no series with SeriesInstanceUID " + seriesUid +
                                         "; the directory holds: " + found);
    }
    how = "the requested series ";
  } else if (std::error_code ec; !fs::is_directory(path, ec)) {
    const std::string wanted = dicom::canonicalPath(path);
    for (const auto& s : scan.series) {
      for (const std::string& f : s.files) {
        if (dicom::canonicalPath(f) == wanted) chosen = &s;
      }
    }
    if (!chosen) {
      std::string why = "not a readable DICOM image";
      for (const std::string& m : scan.unreadable) {
        if (m.find(path.filename().string()) != std::string::npos) why += ": " + m;
      }
      throw InputError(path.string(), why);
    }
    how = "the series of " + path.filename().string() + ", ";
  } else {
    chosen = &scan.series.front();
    for (const auto& s : scan.series) {
      if (s.info.sliceCount > chosen->info.sliceCount) chosen = &s;
    }
    how = "the series with most slices, ";
  }
  if (scan.series.size() > 1) {
    std::string others;
    for (const auto& s : scan.series) {
      if (&s != chosen) others += (others.empty() ? "" : "; ") + dicom::describeSeries(s.info);
    }
    warnings.push_back("the directory holds " + std::to_string(scan.series.size()) +
                       " series; loaded " + how + dicom::describeSeries(chosen->info) +
                       "; not loaded: " + others);
  }
  return *chosen;
}

std::string noSeriesMessage(const dicom::DirectoryScan& scan) {
  std::string msg = "no DICOM image files found";
  if (scan.ignored.empty() && scan.unreadable.empty()) return msg + " (the directory is empty)";
  if (!scan.ignored.empty()) {
    msg += "; " + std::to_string(scan.ignored.size()) +
           " file(s) are not DICOM images: " + listed(scan.ignored, 5, leaf);
  }
  if (!scan.unreadable.empty()) msg += "; unreadable: " + listed(scan.unreadable, 3, same);
  return msg;
}

void reportSkippedFiles(const dicom::DirectoryScan& scan, std::vector<std::string>& warnings) {
  std::vector<std::string> plain;  // ignored files without a parser message of their own
  for (const std::string& f : scan.ignored) {
    const bool explained =
        std::any_of(scan.unreadable.begin(), scan.unreadable.end(),
                    [&](const std::string& m) { return m.find(f) != std::string::npos; });
    if (!explained) plain.push_back(f);
  }
  if (!plain.empty()) {
    warnings.push_back("ignored " + std::to_string(plain.size()) +
                       (plain.size() == 1 ? " file that is not a DICOM image: "
                                          : " files that are not DICOM images: ") +
                       listed(plain, 5, leaf));
  }
  for (const std::string& m : scan.unreadable)
    warnings.push_back("skipped an unreadable file (a slice may be missing): " + m);
}

}  // namespace

std::vector<DicomSeriesInfo> listDicomSeries(const fs::path& dir) {
  std::vector<DicomSeriesInfo> out;
  for (const auto& s : dicom::scanDicomDirectory(seriesDirectory(dir)).series)
    out.push_back(s.info);
  return out;
}

Volume loadDicomSeries(const fs::path& path, const std::string& seriesUid) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string(), "does not exist");
  const fs::path dir = seriesDirectory(path);
  const std::string where = dir.string();
  const dicom::DirectoryScan scan = dicom::scanDicomDirectory(dir);
  if (scan.series.empty()) {
    if (fs::is_directory(path, ec)) throw InputError(where, noSeriesMessage(scan));
    throw InputError(path.string(), "not a readable DICOM image" +
                                        (scan.unreadable.empty() ? std::string()
                                                                 : ": " + scan.unreadable.front()));
  }

  std::vector<std::string> warnings;
  const dicom::ScannedSeries& series = chooseSeries(scan, path, dir, seriesUid, warnings);
  Volume v = dicom::loadScannedSeries(scan, series, dir);
  warnings.insert(warnings.end(), v.warnings.begin(), v.warnings.end());
  v.warnings = std::move(warnings);
  return v;
}

Volume dicom::loadScannedSeries(const dicom::DirectoryScan& scan,
                                const dicom::ScannedSeries& series, const fs::path& dir) {
  const std::string where = dir.string();
  io::GdcmMessages gdcm;
  std::vector<std::string> warnings;
  reportSkippedFiles(scan, warnings);
  for (const std::string& said : scan.libraryMessages) warnings.push_back(where + ": " + said);

  std::vector<SliceFile> files;
  std::vector<SliceHeader> headers;
  for (const std::string& f : series.files) {
    files.push_back(dicom::readSliceHeader(f));
    headers.push_back(files.back().header);
  }
  dicom::checkPixelFormat(files, where);
  dicom::SliceStack stack;
  try {
    stack = dicom::arrangeSlices(headers, where);
  } catch (const InputError& e) {
    // A file the scanner could not parse is the likely cause of a gap: say so.
    if (scan.unreadable.empty() && scan.ignored.empty()) throw;
    std::string msg = std::string(e.what()).substr(where.size() + 2);
    if (!scan.ignored.empty()) {
      msg += "; files in the directory that are not readable DICOM images: " +
             listed(scan.ignored, 5, leaf);
    }
    if (!scan.unreadable.empty()) msg += "; parser errors: " + listed(scan.unreadable, 3, same);
    throw InputError(where, msg);
  }
  warnings.insert(warnings.end(), stack.warnings.begin(), stack.warnings.end());

  const SliceFile& first = files[stack.order.front()];
  bool uniformRescale = true;
  double slopeMin = first.slope, slopeMax = first.slope;
  double interceptMin = first.intercept, interceptMax = first.intercept;
  for (int idx : stack.order) {
    const SliceFile& f = files[idx];
    uniformRescale = uniformRescale && f.slope == first.slope && f.intercept == first.intercept;
    slopeMin = std::min(slopeMin, f.slope);
    slopeMax = std::max(slopeMax, f.slope);
    interceptMin = std::min(interceptMin, f.intercept);
    interceptMax = std::max(interceptMax, f.intercept);
  }
  const bool rescaleOnCopy = !uniformRescale && first.components == 1;
  const VoxelType type = rescaleOnCopy ? VoxelType::F32 : dicom::voxelTypeFor(first.kind);

  const int nx = first.header.columns, ny = first.header.rows;
  const int nz = static_cast<int>(stack.order.size());
  // The Volume checks host memory before allocating; its refusal is given the series' name.
  Volume v = [&] {
    try {
      return Volume({nx, ny, nz}, type, first.components);
    } catch (const LimitError& e) {
      throw LimitError(where + ": " + e.what());
    }
  }();
  v.voxelToWorld = stack.voxelToWorld;
  v.source = where;
  if (rescaleOnCopy) {
    warnings.push_back("RescaleSlope/Intercept differ between slices (slope " + num(slopeMin) +
                       ".." + num(slopeMax) + ", intercept " + num(interceptMin) + ".." +
                       num(interceptMax) + "): voxels converted to float32 physical values");
  } else {
    v.rescaleSlope = first.slope;
    v.rescaleIntercept = first.intercept;
  }
  if (type == VoxelType::F32 && !rescaleOnCopy && dicom::isInteger(first.kind)) {
    warnings.push_back(std::to_string(first.bitsAllocated) +
                       "-bit integer pixel data stored as float32 (exact up to 2^24)");
  }
  if (first.photometric == "MONOCHROME1") {
    warnings.push_back(
        "PhotometricInterpretation MONOCHROME1: higher stored values are meant "
        "to display darker");
  } else if (first.photometric == "PALETTE COLOR") {
    warnings.push_back("PALETTE COLOR image: palette indices loaded, the palette is not applied");
  }

  // Some exporters write BitsStored per slice, just large enough for that slice (CERR: 12 on
  // most, 13 on a few). The series' BitsStored is the smallest: the one a reader that takes a
  // single value for the series would use to mask, so values above it are worth reporting.
  int bitsStoredMin = first.bitsStored, bitsStoredMax = first.bitsStored;
  for (int idx : stack.order) {
    bitsStoredMin = std::min(bitsStoredMin, files[idx].bitsStored);
    bitsStoredMax = std::max(bitsStoredMax, files[idx].bitsStored);
  }
  dicom::OutOfRange outside;
  for (int k = 0; k < nz; ++k) {
    outside.merge(dicom::readSlicePixels(files[stack.order[k]], v, k, bitsStoredMin, rescaleOnCopy,
                                         warnings));
  }
  for (const std::string& said : gdcm.take()) warnings.push_back(where + ": " + said);
  if (outside.count > 0) {
    warnings.push_back(
        std::to_string(outside.count) + " voxel" + (outside.count == 1 ? " has" : "s have") +
        " stored values outside BitsStored = " + std::to_string(bitsStoredMin) + " (found " +
        num(outside.min) + ".." + num(outside.max) + "); kept as stored, not masked" +
        (bitsStoredMax != bitsStoredMin
             ? "; BitsStored varies between slices (" + std::to_string(bitsStoredMin) + ".." +
                   std::to_string(bitsStoredMax) + ")"
             : std::string()));
  }
  v.warnings = std::move(warnings);
  return v;
}

}  // namespace easel
