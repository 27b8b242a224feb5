// NIfTI-1/2 (.nii, .nii.gz) through vtkNIFTIImageReader. VTK puts the origin at 0 and, when
// qfac = -1 (or the sform flips with no qform), stores the slices in reverse order; Easel
// rebuilds the frame from the header fields itself (nifti_geometry) and undoes only that
// reversal, so the voxel order VTK chose and the world frame stay consistent.
#include <cmath>
#include <sstream>

#include <vtkImageData.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>

#include "data/error.h"
#include "data/io/file_checks.h"
#include "data/io/nifti_header_check.h"
#include "data/io/nifti_geometry.h"
#include "data/io/nifti_header_fields.h"
#include "data/io/volume_formats.h"
#include "data/io/vtk_image_convert.h"
#include "data/io/vtk_messages.h"

namespace easel::io {

namespace fs = std::filesystem;

namespace {

constexpr int kNiftiRgb24 = 128;
constexpr int kNiftiRgba32 = 2304;

}  // namespace

NiftiOrientationFields orientationOf(vtkNIFTIImageHeader* h) {
  NiftiOrientationFields f;
  f.qformCode = h->GetQFormCode();
  f.sformCode = h->GetSFormCode();
  f.quatern[0] = h->GetQuaternB();
  f.quatern[1] = h->GetQuaternC();
  f.quatern[2] = h->GetQuaternD();
  f.qoffset[0] = h->GetQOffsetX();
  f.qoffset[1] = h->GetQOffsetY();
  f.qoffset[2] = h->GetQOffsetZ();
  for (int i = 0; i < 4; ++i) f.pixdim[i] = h->GetPixDim(i);
  h->GetSRowX(f.srow[0]);
  h->GetSRowY(f.srow[1]);
  h->GetSRowZ(f.srow[2]);
  return f;
}

Volume readNifti(const fs::path& path) {
  const std::uintmax_t fileSize = requireReadableFile(path, "NIfTI file");
  const bool compressed = lowerExtension(path) == ".nii.gz";
  if (!compressed && fileSize < 348)
    throw InputError(path.string(), "is " + std::to_string(fileSize) +
                                        " bytes, shorter than a NIfTI-1 header (348 bytes): truncated");
  validateNiftiHeader(path, fileSize, compressed);

  VtkMessages messages;
  vtkNew<vtkNIFTIImageReader> reader;
  messages.watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  messages.throwIfErrors(path, "vtkNIFTIImageReader");
  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  if (!header || header->GetDim(0) <= 0)
    throw InputError(path.string(), "vtkNIFTIImageReader found no valid NIfTI header");

  const long long dim[4] = {header->GetDim(0), header->GetDim(1), header->GetDim(2), header->GetDim(3)};
  std::vector<std::string> warnings;
  if (dim[0] > 3 && header->GetDim(4) > 1)
    warnings.push_back(path.string() + ": 4-D NIfTI with " + std::to_string(header->GetDim(4)) +
                       " time points; only the first is loaded");
  // Dimensions above dim[0] are unused by definition; VTK treats them as 1.
  const std::array<long long, 3> dims = {dim[1], dim[0] >= 2 ? dim[2] : 1, dim[0] >= 3 ? dim[3] : 1};
  const int bytesPerValue = std::max(1, header->GetBitPix() / 8);
  const long long vectorDim = dim[0] >= 5 ? header->GetDim(5) : 1;
  checkDeclaredSize(path, dims, int(std::max<long long>(1, vectorDim)), bytesPerValue);
  if (!compressed) {
    const double needed = double(header->GetVoxOffset()) +
                          double(dims[0]) * dims[1] * dims[2] * double(std::max<long long>(1, vectorDim)) *
                              header->GetBitPix() / 8.0;
    if (double(fileSize) < needed) {
      std::ostringstream m;
      m << "truncated: the header declares " << dims[0] << "x" << dims[1] << "x" << dims[2] << " "
        << header->GetBitPix() << "-bit voxels from byte " << header->GetVoxOffset() << " (" << needed
        << " bytes), the file has " << fileSize;
      throw InputError(path.string(), m.str());
    }
  }
  const NiftiFrame frame = niftiIndexToRas(orientationOf(header), path);

  vtkImageData* image = updateImageReader(reader, messages, path, "vtkNIFTIImageReader");
  Volume v = voxelsFromVtkImage(image, path);
  if (v.dims()[0] != dims[0] || v.dims()[1] != dims[1] || v.dims()[2] != dims[2])
    throw InputError(path.string(), "vtkNIFTIImageReader produced a grid of a different size than the header declares");

  // VTK index (I,J,K) -> file index (i,j,k): identical except k = n-1-K when VTK reversed slices.
  glm::dmat4 vtkToFile(1.0);
  if (reader->GetQFac() < 0) {
    vtkToFile[2][2] = -1.0;
    vtkToFile[3][2] = double(dims[2] - 1);
  }
  v.voxelToWorld = rasToLps() * frame.indexToRas * vtkToFile;
  v.frameNote = frame.note;
  v.warnings.insert(v.warnings.end(), frame.warnings.begin(), frame.warnings.end());
  v.warnings.insert(v.warnings.end(), warnings.begin(), warnings.end());
  for (const std::string& w : messages.warnings()) {
    // VTK warns when the sform flips relative to the qform; the frame above handles that case.
    if (w.find("SFormMatrix is flipped") != std::string::npos) continue;
    v.warnings.push_back(path.string() + ": " + w);
  }

  // scl_slope = 0 means "no scaling" in the standard; RGB data is never scaled.
  const double slope = header->GetSclSlope();
  const double inter = header->GetSclInter();
  const int dt = header->GetDataType();
  if (slope != 0.0 && std::isfinite(slope) && dt != kNiftiRgb24 && dt != kNiftiRgba32) {
    v.rescaleSlope = slope;
    v.rescaleIntercept = std::isfinite(inter) ? inter : 0.0;
  }
  return v;
}

}  // namespace easel::io
