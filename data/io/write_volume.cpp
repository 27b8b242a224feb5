// writeVolume(): NIfTI-1 through vtkNIFTIImageWriter, written beside the target and renamed
// (data/file_replace.h).
//
// vtkNIFTIImageWriter takes the frame as matrices in VTK's index frame: sform and qform with
// unit columns (it multiplies them by the image spacing) and the image origin folded into the
// offset. It can only store qfac = -1 by reversing the slice order as it writes, so for a
// left-handed orthogonal frame the slices are handed to it reversed, with the matching matrix,
// and the file ends up in the Volume's own order with a proper qform rotation.
#include "data/io/write_volume.h"

#include <unistd.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <string>
#include <system_error>

#include "data/error.h"
#include "data/file_replace.h"
#include "data/io/file_checks.h"
#include "data/io/vtk_image_convert.h"
#include "data/io/vtk_messages.h"

namespace easel {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSupported = ".nii .nii.gz";
// NIfTI-1 stores dim[] as int16.
constexpr int kNifti1MaxDim = 32767;
// Axes closer to orthogonal than this (cosine of the angle between them) get a qform too.
constexpr double kOrthogonalCosine = 1e-6;

std::string inQuotes(const fs::path& p) { return "'" + p.string() + "'"; }

[[noreturn]] void refuse(const fs::path& path, const std::string& why) {
  throw Error("cannot write " + inQuotes(path) + ": " + why);
}

int vtkTypeOf(VoxelType t) {
  switch (t) {
    case VoxelType::U8:
      return VTK_UNSIGNED_CHAR;
    case VoxelType::I16:
      return VTK_SHORT;
    case VoxelType::U16:
      return VTK_UNSIGNED_SHORT;
    case VoxelType::F32:
      return VTK_FLOAT;
  }
  return VTK_VOID;
}

void requireWritableVolume(const Volume& v, const fs::path& path) {
  const auto& d = v.dims();
  if (v.voxelCount() == 0 || v.byteSize() == 0 || d[0] <= 0 || d[1] <= 0 || d[2] <= 0)
    refuse(path, "the volume is empty");
  if (v.components() > 4)
    refuse(path, "the volume has " + std::to_string(v.components()) +
                     " components per voxel; at most 4 can be written");
  // NIfTI has one scl_slope/scl_inter for all components.
  for (int c = 1; c < v.components(); ++c)
    if (v.slopeOf(c) != v.slopeOf(0) || v.interceptOf(c) != v.interceptOf(0))
      refuse(path, "channel " + v.channelName(c) +
                       " has its own rescale; NIfTI holds one for all components");
  for (int a = 0; a < 3; ++a)
    if (d[a] > kNifti1MaxDim)
      refuse(path, "dimension " + std::to_string(a) + " is " + std::to_string(d[a]) +
                       ", above NIfTI-1's limit of " + std::to_string(kNifti1MaxDim));
  // scl_slope = 0 means "no scaling" in NIfTI, so a zero slope would come back as 1.
  if (v.rescaleSlope == 0.0 || !std::isfinite(v.rescaleSlope) || !std::isfinite(v.rescaleIntercept))
    refuse(path, "rescale slope " + std::to_string(v.rescaleSlope) + " / intercept " +
                     std::to_string(v.rescaleIntercept) +
                     " cannot be stored (the slope must be finite and non-zero)");
  try {
    io::requireValidGeometry(v.voxelToWorld, "voxelToWorld");
  } catch (const InputError& e) {
    refuse(path, std::string("the volume's geometry is unusable: ") + e.what());
  }
}

bool samePath(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec) && !ec) return true;
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
  return !ea && !eb && ca == cb;
}

void refuseOwnSource(const Volume& v, const fs::path& path) {
  if (v.source.empty()) return;
  if (samePath(v.source, path))
    throw Error("refusing to write " + inQuotes(path) + ": it is the volume's own input file " +
                inQuotes(v.source) + "; write to another path");
}

void requireWritableDirectory(const fs::path& path) {
  fs::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) refuse(path, "the directory " + inQuotes(dir) + " does not exist");
  if (!fs::is_directory(st)) refuse(path, inQuotes(dir) + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    refuse(path,
           "the directory " + inQuotes(dir) + " is not writable (" + std::strerror(errno) + ")");
  if (fs::is_directory(fs::status(path, ec))) refuse(path, "the target is a directory");
}

vtkSmartPointer<vtkMatrix4x4> toVtk(const glm::dmat4& m) {
  auto out = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out->SetElement(r, c, m[c][r]);
  return out;
}

struct WriterFrame {
  glm::dvec3 spacing{1.0};
  glm::dmat4 unitColumns{1.0};  // VTK index * spacing -> RAS
  bool qform = false;
  bool reverseSlices = false;
};

WriterFrame writerFrame(const Volume& v) {
  // File index (the Volume's own) -> RAS; rasToLps() is its own inverse.
  const glm::dmat4 fileToRas = rasToLps() * v.voxelToWorld;
  WriterFrame f;
  f.spacing = v.spacing();
  glm::dmat3 axes;
  for (int a = 0; a < 3; ++a) axes[a] = glm::dvec3(fileToRas[a]) / f.spacing[a];
  f.qform = std::abs(glm::dot(axes[0], axes[1])) < kOrthogonalCosine &&
            std::abs(glm::dot(axes[0], axes[2])) < kOrthogonalCosine &&
            std::abs(glm::dot(axes[1], axes[2])) < kOrthogonalCosine;
  f.reverseSlices = f.qform && glm::determinant(axes) < 0.0;
  glm::dmat4 vtkToRas = fileToRas;
  if (f.reverseSlices) {
    // VTK slice K is file slice n-1-K.
    glm::dmat4 flip(1.0);
    flip[2][2] = -1.0;
    flip[3][2] = double(v.dims()[2] - 1);
    vtkToRas = fileToRas * flip;
  }
  f.unitColumns = vtkToRas;
  for (int a = 0; a < 3; ++a) f.unitColumns[a] /= f.spacing[a];
  return f;
}

vtkSmartPointer<vtkImageData> vtkImageOf(const Volume& v, bool reverseSlices) {
  const auto& d = v.dims();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(d[0], d[1], d[2]);
  image->SetOrigin(0.0, 0.0, 0.0);
  auto array =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkTypeOf(v.type())));
  array->SetNumberOfComponents(v.components());
  array->SetName("scalars");
  const vtkIdType count = vtkIdType(v.voxelCount()) * v.components();
  if (!reverseSlices) {
    // The writer only reads the voxels; save = 1 keeps VTK from freeing the Volume's buffer.
    array->SetVoidArray(const_cast<std::byte*>(v.data()), count, 1);
  } else {
    array->SetNumberOfTuples(vtkIdType(v.voxelCount()));
    auto* out = static_cast<std::byte*>(array->GetVoidPointer(0));
    const std::size_t slice = std::size_t(d[0]) * std::size_t(d[1]) *
                              std::size_t(v.components()) * voxelTypeSize(v.type());
    for (int k = 0; k < d[2]; ++k)
      std::memcpy(out + std::size_t(k) * slice, v.data() + std::size_t(d[2] - 1 - k) * slice,
                  slice);
  }
  image->GetPointData()->SetScalars(array);
  return image;
}

void writeNifti(const Volume& v, const fs::path& path, const fs::path& temp) {
  const WriterFrame frame = writerFrame(v);
  vtkSmartPointer<vtkImageData> image = vtkImageOf(v, frame.reverseSlices);
  image->SetSpacing(frame.spacing.x, frame.spacing.y, frame.spacing.z);

  io::VtkMessages messages;
  vtkNew<vtkNIFTIImageWriter> writer;
  messages.watch(writer);
  writer->SetInputData(image);
  writer->SetFileName(temp.c_str());
  writer->SetNIFTIVersion(1);
  writer->SetDescription("Easel");
  writer->SetRescaleSlope(v.rescaleSlope);
  writer->SetRescaleIntercept(v.rescaleIntercept);
  writer->SetQFac(frame.reverseSlices ? -1.0 : 1.0);
  auto matrix = toVtk(frame.unitColumns);
  writer->SetSFormMatrix(matrix);
  if (frame.qform) writer->SetQFormMatrix(matrix);
  writer->Write();
  if (messages.hasErrors() || writer->GetErrorCode() != 0) {
    std::string why = messages.hasErrors() ? messages.errors().front()
                                           : "vtkNIFTIImageWriter error code " +
                                                 std::to_string(writer->GetErrorCode());
    refuse(path, "vtkNIFTIImageWriter failed: " + why);
  }
  std::error_code ec;
  if (!fs::is_regular_file(temp, ec))
    refuse(path, "vtkNIFTIImageWriter did not create the temporary file " + inQuotes(temp));
}

}  // namespace

void writeVolume(const Volume& v, const fs::path& path) {
  const std::string ext = io::lowerExtension(path);
  if (ext != ".nii" && ext != ".nii.gz")
    refuse(path, "unknown volume file extension '" + ext + "'; supported: " + kSupported);
  requireWritableVolume(v, path);
  refuseOwnSource(v, path);
  requireWritableDirectory(path);
  // Ending in the target's extension, which is how vtkNIFTIImageWriter decides whether to
  // compress.
  fs::path written;
  const std::error_code ec = replaceFile(path, ext, [&](const fs::path& temp) {
    written = temp;
    writeNifti(v, path, temp);
  });
  if (ec)
    refuse(path, "moving the temporary file " + inQuotes(written) +
                     " into place failed: " + ec.message());
}

}  // namespace easel
