#include "data/io/dicom_slice_file.h"

#include <vtkDICOMDictionary.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMValue.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkType.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "data/error.h"
#include "data/io/dicom_meta_check.h"

namespace easel::dicom {
namespace {

std::string leaf(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string errorText(const ErrorCollector& c) {
  return c.messages.empty() ? std::string("unknown error") : c.joined();
}

std::optional<double> number(const vtkDICOMValue& v, std::size_t i = 0) {
  if (!v.IsValid() || v.GetNumberOfValues() <= i) return std::nullopt;
  return v.GetDouble(i);
}

std::optional<glm::dvec3> triple(const vtkDICOMValue& v, std::size_t first) {
  if (!v.IsValid() || v.GetNumberOfValues() < first + 3) return std::nullopt;
  return glm::dvec3(v.GetDouble(first), v.GetDouble(first + 1), v.GetDouble(first + 2));
}

std::optional<PixelKind> pixelKind(int vtkType) {
  switch (vtkType) {
    case VTK_UNSIGNED_CHAR:
      return PixelKind::U8;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      return PixelKind::I8;
    case VTK_UNSIGNED_SHORT:
      return PixelKind::U16;
    case VTK_SHORT:
      return PixelKind::I16;
    case VTK_UNSIGNED_INT:
      return PixelKind::U32;
    case VTK_INT:
      return PixelKind::I32;
    case VTK_FLOAT:
      return PixelKind::F32;
    case VTK_DOUBLE:
      return PixelKind::F64;
    default:
      return std::nullopt;
  }
}

}  // namespace

SliceFile readSliceHeader(const std::string& path) {
  validateDicomMetaInformation(path);
  SliceFile f;
  f.reader = vtkSmartPointer<vtkDICOMReader>::New();
  f.errors = ErrorCollector::attach(f.reader);
  // The executive reports the reader's failure once more, on itself, with less detail: silence
  // it (the reader's own message is the one reported).
  f.pipelineErrors = ErrorCollector::attach(f.reader->GetExecutive());
  f.reader->SetFileName(path.c_str());
  // Stored values: the rescale goes to Volume::rescaleSlope/Intercept instead.
  f.reader->AutoRescaleOff();
  // Row 0 in memory = first row in the file = the row ImagePositionPatient refers to.
  f.reader->SetMemoryRowOrderToFileNative();
  f.reader->UpdateInformation();
  if (f.reader->GetErrorCode() != vtkErrorCode::NoError || !f.errors->messages.empty()) {
    throw InputError(path, "unreadable DICOM file: " + errorText(*f.errors));
  }
  vtkDICOMMetaData* m = f.reader->GetMetaData();
  SliceHeader& h = f.header;
  h.path = path;
  h.sopInstanceUid = m->Get(DC::SOPInstanceUID).AsString();
  h.position = triple(m->Get(DC::ImagePositionPatient), 0);
  h.rowDir = triple(m->Get(DC::ImageOrientationPatient), 0);
  h.colDir = triple(m->Get(DC::ImageOrientationPatient), 3);
  h.rowSpacing = number(m->Get(DC::PixelSpacing), 0);
  h.colSpacing = number(m->Get(DC::PixelSpacing), 1);
  h.sliceThickness = number(m->Get(DC::SliceThickness));
  h.spacingBetweenSlices = number(m->Get(DC::SpacingBetweenSlices));
  h.rows = m->Get(DC::Rows).AsInt();
  h.columns = m->Get(DC::Columns).AsInt();

  const int frames = m->Get(DC::NumberOfFrames).AsInt();
  if (frames > 1) {
    throw InputError(path, "multi-frame DICOM (" + std::to_string(frames) +
                               " frames in one file) is not supported");
  }
  const auto kind = pixelKind(f.reader->GetDataScalarType());
  if (!kind) {
    throw InputError(path, "unsupported DICOM pixel data type (VTK type " +
                               std::to_string(f.reader->GetDataScalarType()) + ")");
  }
  f.kind = *kind;
  f.components = std::max(1, f.reader->GetNumberOfScalarComponents());
  f.bitsAllocated = m->Get(DC::BitsAllocated).AsInt();
  f.bitsStored = m->Get(DC::BitsStored).AsInt();
  f.isSigned = m->Get(DC::PixelRepresentation).AsInt() == 1;
  f.photometric = m->Get(DC::PhotometricInterpretation).AsString();
  const auto slope = number(m->Get(DC::RescaleSlope));
  f.slope = slope && *slope != 0.0 ? *slope : 1.0;
  f.intercept = number(m->Get(DC::RescaleIntercept)).value_or(0.0);
  return f;
}

void checkPixelFormat(const std::vector<SliceFile>& files, const std::string& where) {
  const SliceFile& a = files.front();
  for (const SliceFile& b : files) {
    if (b.kind != a.kind || b.components != a.components || b.bitsAllocated != a.bitsAllocated ||
        b.isSigned != a.isSigned) {
      throw InputError(where, "slices differ in pixel format: " + leaf(a.header.path) + " has " +
                                  std::to_string(a.bitsAllocated) + "-bit " +
                                  (a.isSigned ? "signed" : "unsigned") + " x" +
                                  std::to_string(a.components) + " but " + leaf(b.header.path) +
                                  " has " + std::to_string(b.bitsAllocated) + "-bit " +
                                  (b.isSigned ? "signed" : "unsigned") + " x" +
                                  std::to_string(b.components));
    }
  }
}

OutOfRange readSlicePixels(SliceFile& f, Volume& v, int k, int bitsStored, bool applyRescale,
                           std::vector<std::string>& warnings) {
  f.reader->Update();
  if (f.reader->GetErrorCode() != vtkErrorCode::NoError || !f.errors->messages.empty()) {
    throw InputError(f.header.path, "cannot read the pixel data: " + errorText(*f.errors));
  }
  vtkImageData* img = f.reader->GetOutput();
  const int* d = img->GetDimensions();
  const int nx = v.dims()[0], ny = v.dims()[1];
  if (d[0] != nx || d[1] != ny || d[2] != 1 ||
      img->GetNumberOfScalarComponents() != v.components() ||
      pixelKind(img->GetScalarType()) != f.kind) {
    throw InputError(f.header.path, "decoded image is " + std::to_string(d[0]) + "x" +
                                        std::to_string(d[1]) + "x" + std::to_string(d[2]) + " x" +
                                        std::to_string(img->GetNumberOfScalarComponents()) +
                                        ", expected " + std::to_string(nx) + "x" +
                                        std::to_string(ny) + "x1 x" +
                                        std::to_string(v.components()) + " as in its header");
  }
  SliceSource src;
  src.data = img->GetScalarPointer();
  src.kind = f.kind;
  src.values = std::size_t(nx) * ny * v.components();
  src.bitsStored = bitsStored > 0 && bitsStored < f.bitsAllocated ? bitsStored : 0;
  src.isSigned = f.isSigned;
  src.applyRescale = applyRescale;
  src.slope = f.slope;
  src.intercept = f.intercept;
  const OutOfRange out = copySlice(src, v, std::size_t(k) * src.values);
  for (const std::string& w : f.errors->warnings)
    warnings.push_back(leaf(f.header.path) + ": " + w);
  f.reader = nullptr;  // frees the decoded slice
  return out;
}

}  // namespace easel::dicom
