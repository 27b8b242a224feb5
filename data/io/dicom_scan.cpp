#include "data/io/dicom_scan.h"

#include <vtkDICOMDictionary.h>
#include <vtkDICOMDirectory.h>
#include <vtkDICOMItem.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMParser.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <system_error>

#include "data/error.h"
#include "data/io/dicom_errors.h"
#include "data/io/gdcm_messages.h"

namespace easel::dicom {
namespace fs = std::filesystem;

namespace {

// The attributes that relate series of one study to each other are not in vtkDICOMDirectory's
// series records: they come from the series' first file (its header only, the parser stops at
// the pixel data). A file that cannot be parsed leaves them unknown; loading the series reports
// the file.
void readRelations(const std::string& file, DicomSeriesInfo& info) {
  auto meta = vtkSmartPointer<vtkDICOMMetaData>::New();
  auto parser = vtkSmartPointer<vtkDICOMParser>::New();
  const auto errors = ErrorCollector::attach(parser);
  parser->SetMetaData(meta);
  parser->SetFileName(file.c_str());
  parser->Update();
  if (parser->GetErrorCode() != 0 || !errors->messages.empty()) return;
  if (info.studyUid.empty()) info.studyUid = meta->Get(DC::StudyInstanceUID).AsString();
  info.frameOfReferenceUid = meta->Get(DC::FrameOfReferenceUID).AsString();
  const vtkDICOMValue& kvp = meta->Get(DC::KVP);
  if (kvp.IsValid() && kvp.GetNumberOfValues() > 0) {
    const double v = kvp.GetDouble(0);
    if (std::isfinite(v) && v > 0.0) info.kvp = v;
  }
}

}  // namespace

std::string canonicalPath(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal().string() : c.string();
}

std::string describeSeries(const DicomSeriesInfo& info) {
  std::string s = info.seriesUid.empty() ? "(empty SeriesInstanceUID)" : info.seriesUid;
  if (!info.description.empty()) s += " \"" + info.description + "\"";
  s += " (" + std::to_string(info.sliceCount) + (info.sliceCount == 1 ? " slice)" : " slices)");
  return s;
}

DirectoryScan scanDicomDirectory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(dir.string(), fs::exists(dir, ec) ? "not a directory" : "does not exist");
  }
  io::GdcmMessages gdcm;
  auto scanner = vtkSmartPointer<vtkDICOMDirectory>::New();
  const auto errors = ErrorCollector::attach(scanner);
  scanner->SetDirectoryName(dir.string().c_str());
  scanner->SetScanDepth(1);
  scanner->Update();

  DirectoryScan out;
  out.unreadable = errors->messages;
  out.libraryMessages = gdcm.take();
  std::set<std::string> inSeries;
  for (int study = 0; study < scanner->GetNumberOfStudies(); ++study) {
    const vtkDICOMItem& studyRecord = scanner->GetStudyRecord(study);
    const vtkDICOMItem& patient = scanner->GetPatientRecordForStudy(study);
    const std::ptrdiff_t firstOfStudy = static_cast<std::ptrdiff_t>(out.series.size());
    for (int s = scanner->GetFirstSeriesForStudy(study); s <= scanner->GetLastSeriesForStudy(study);
         ++s) {
      const vtkDICOMItem& record = scanner->GetSeriesRecord(s);
      // vtkDICOMDirectory puts a second file with an already seen SOPInstanceUID into a series
      // record of its own, with the same UID: merge it back, the geometry check drops it.
      const std::string uid = record.Get(DC::SeriesInstanceUID).AsString();
      const auto twin =
          std::find_if(out.series.begin() + firstOfStudy, out.series.end(),
                       [&](const ScannedSeries& x) { return x.info.seriesUid == uid; });
      if (twin != out.series.end()) {
        vtkStringArray* files = scanner->GetFileNamesForSeries(s);
        for (vtkIdType i = 0; files && i < files->GetNumberOfValues(); ++i) {
          twin->files.push_back(files->GetValue(i));
          inSeries.insert(canonicalPath(fs::path(twin->files.back())));
        }
        twin->info.sliceCount = static_cast<int>(twin->files.size());
        continue;
      }
      ScannedSeries series;
      series.info.seriesUid = uid;
      series.info.description = record.Get(DC::SeriesDescription).AsUTF8String();
      series.info.modality = record.Get(DC::Modality).AsString();
      series.info.patientName = patient.Get(DC::PatientName).AsUTF8String();
      series.info.studyDescription = studyRecord.Get(DC::StudyDescription).AsUTF8String();
      series.info.studyUid = studyRecord.Get(DC::StudyInstanceUID).AsString();
      vtkStringArray* files = scanner->GetFileNamesForSeries(s);
      for (vtkIdType i = 0; files && i < files->GetNumberOfValues(); ++i) {
        series.files.push_back(files->GetValue(i));
        inSeries.insert(canonicalPath(fs::path(series.files.back())));
      }
      series.info.sliceCount = static_cast<int>(series.files.size());
      if (!series.files.empty()) readRelations(series.files.front(), series.info);
      out.series.push_back(std::move(series));
    }
  }

  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    const std::string leaf = e.path().filename().string();
    if (leaf == "DICOMDIR" || leaf.starts_with(".")) continue;
    if (!inSeries.contains(canonicalPath(e.path()))) out.ignored.push_back(e.path().string());
  }
  std::sort(out.ignored.begin(), out.ignored.end());
  return out;
}

}  // namespace easel::dicom
