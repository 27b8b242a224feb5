#include "data/io/vtk_image_convert.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkType.h>

#include "data/error.h"
#include "data/host_memory.h"
#include "data/io/vtk_messages.h"

namespace easel::io {

namespace fs = std::filesystem;

void checkDeclaredSize(const fs::path& path, const std::array<long long, 3>& dims, int components,
                       int bytesPerValue) {
  std::ostringstream d;
  d << dims[0] << "x" << dims[1] << "x" << dims[2];
  for (long long n : dims)
    if (n <= 0) throw InputError(path.string(), "declares " + d.str() + " voxels: every dimension must be positive");
  if (components < 1) throw InputError(path.string(), "declares no scalar components");
  const double bytes = double(dims[0]) * double(dims[1]) * double(dims[2]) * components * bytesPerValue;
  if (bytes > kMaxVolumeBytes) {
    std::ostringstream m;
    m << "declares " << d.str() << " voxels x " << components << " component(s) x " << bytesPerValue
      << " bytes = " << bytes / double(1 << 30) << " GiB, above the 16 GiB limit (corrupt header?)";
    throw InputError(path.string(), m.str());
  }
  // The reader's buffer and Easel's copy of it are alive together while a file loads.
  requireHostMemory(path.string() + ": reading " + d.str() + " voxels (the reader's buffer and Easel's copy)",
                    2.0 * bytes);
}

void checkAnnouncedImage(vtkAlgorithm* reader, const fs::path& path) {
  vtkInformation* info = reader->GetOutputInformation(0);
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    throw InputError(path.string(), "the reader found no image extent in the header");
  int ext[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ext);
  int components = 1;
  int bytes = 8;
  if (vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
          info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS)) {
    if (scalars->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
      components = scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS());
    if (scalars->Has(vtkDataObject::FIELD_ARRAY_TYPE())) {
      const int size = vtkDataArray::GetDataTypeSize(scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()));
      if (size > 0) bytes = size;
    }
  }
  checkDeclaredSize(path,
                    {(long long)ext[1] - ext[0] + 1, (long long)ext[3] - ext[2] + 1,
                     (long long)ext[5] - ext[4] + 1},
                    components, bytes);
}

namespace {

// Copies `n` values of type In to Out, counting values that do not survive the conversion.
template <class Out, class In>
std::size_t convertValues(const In* in, Out* out, std::size_t n, double& worstError) {
  std::size_t changed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = static_cast<Out>(in[i]);
    const double back = double(out[i]);
    const double orig = double(in[i]);
    if (back != orig && !(std::isnan(back) && std::isnan(orig))) {
      ++changed;
      const double err = std::abs(back - orig);
      if (!(err <= worstError)) worstError = err;  // inf/NaN errors propagate
    }
  }
  return changed;
}

VoxelType targetType(int vtkType) {
  switch (vtkType) {
    case VTK_UNSIGNED_CHAR: return VoxelType::U8;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_SHORT: return VoxelType::I16;
    case VTK_UNSIGNED_SHORT: return VoxelType::U16;
    default: return VoxelType::F32;
  }
}

template <class In>
void copyInto(const In* in, Volume& v, std::size_t n, const char* fromName, const fs::path& path) {
  double worst = 0.0;
  std::size_t changed = 0;
  switch (v.type()) {
    case VoxelType::U8: changed = convertValues(in, v.as<std::uint8_t>(), n, worst); break;
    case VoxelType::I16: changed = convertValues(in, v.as<std::int16_t>(), n, worst); break;
    case VoxelType::U16: changed = convertValues(in, v.as<std::uint16_t>(), n, worst); break;
    case VoxelType::F32: changed = convertValues(in, v.as<float>(), n, worst); break;
  }
  if (changed > 0) {
    std::ostringstream w;
    w << path.string() << ": converting " << fromName << " voxels to " << voxelTypeName(v.type())
      << " changed " << changed << " of " << n << " values (largest change " << worst << ")";
    v.warnings.push_back(w.str());
  }
}

}  // namespace

Volume voxelsFromVtkImage(vtkImageData* image, const fs::path& path) {
  if (!image || image->GetNumberOfPoints() <= 0)
    throw InputError(path.string(), "the reader produced no voxels");
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars && image->GetPointData()->GetNumberOfArrays() > 0)
    scalars = image->GetPointData()->GetArray(0);
  if (!scalars) throw InputError(path.string(), "the image has no point scalars");
  const int components = scalars->GetNumberOfComponents();
  if (components < 1 || components > 4)
    throw InputError(path.string(), "has " + std::to_string(components) +
                                        " components per voxel; Easel supports 1 to 4");
  int dims[3];
  image->GetDimensions(dims);
  const std::size_t voxels = std::size_t(dims[0]) * dims[1] * dims[2];
  if (std::size_t(scalars->GetNumberOfTuples()) != voxels)
    throw InputError(path.string(), "the reader produced " + std::to_string(scalars->GetNumberOfTuples()) +
                                        " voxels for an image of " + std::to_string(voxels));

  const int vtkType = scalars->GetDataType();
  Volume v;
  try {
    v = Volume({dims[0], dims[1], dims[2]}, targetType(vtkType), components);
  } catch (const Error& e) {
    throw InputError(path.string(), e.what());
  }
  const std::size_t n = voxels * std::size_t(components);
  const void* raw = scalars->GetVoidPointer(0);
  const char* name = scalars->GetDataTypeAsString();
  switch (vtkType) {
    case VTK_UNSIGNED_CHAR: std::memcpy(v.data(), raw, n); break;
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT: std::memcpy(v.data(), raw, n * 2); break;
    case VTK_FLOAT: std::memcpy(v.data(), raw, n * 4); break;
    case VTK_CHAR: copyInto(static_cast<const char*>(raw), v, n, name, path); break;
    case VTK_SIGNED_CHAR: copyInto(static_cast<const signed char*>(raw), v, n, name, path); break;
    case VTK_INT: copyInto(static_cast<const int*>(raw), v, n, name, path); break;
    case VTK_UNSIGNED_INT: copyInto(static_cast<const unsigned*>(raw), v, n, name, path); break;
    case VTK_LONG: copyInto(static_cast<const long*>(raw), v, n, name, path); break;
    case VTK_UNSIGNED_LONG: copyInto(static_cast<const unsigned long*>(raw), v, n, name, path); break;
    case VTK_LONG_LONG: copyInto(static_cast<const long long*>(raw), v, n, name, path); break;
    case VTK_UNSIGNED_LONG_LONG:
      copyInto(static_cast<const unsigned long long*>(raw), v, n, name, path);
      break;
    case VTK_ID_TYPE: copyInto(static_cast<const vtkIdType*>(raw), v, n, name, path); break;
    case VTK_DOUBLE: copyInto(static_cast<const double*>(raw), v, n, name, path); break;
    default:
      throw InputError(path.string(), std::string("voxel type ") + name + " is not supported");
  }
  v.invalidateStatistics();
  return v;
}

glm::dmat4 vtkImageVoxelToWorld(vtkImageData* image, const fs::path& path) {
  double origin[3], spacing[3];
  int ext[6];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  image->GetExtent(ext);
  for (int a = 0; a < 3; ++a)
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
      throw InputError(path.string(), "voxel spacing must be positive and finite, got " +
                                          std::to_string(spacing[a]) + " along axis " + std::to_string(a));
  glm::dmat3 direction(1.0);
  if (vtkMatrix3x3* d = image->GetDirectionMatrix())
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) direction[c][r] = d->GetElement(r, c);
  glm::dmat4 m(1.0);
  glm::dvec3 o(origin[0], origin[1], origin[2]);
  for (int a = 0; a < 3; ++a) {
    m[a] = glm::dvec4(direction[a] * spacing[a], 0.0);
    o += glm::dvec3(m[a]) * double(ext[2 * a]);  // voxel 0 is extent start, not index 0
  }
  m[3] = glm::dvec4(o, 1.0);
  requireValidGeometry(m, path);
  return m;
}

void requireValidGeometry(const glm::dmat4& m, const fs::path& path) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r]))
        throw InputError(path.string(), "voxel-to-world matrix has a non-finite entry");
  for (int a = 0; a < 3; ++a)
    if (!(glm::length(glm::dvec3(m[a])) > 0.0))
      throw InputError(path.string(), "voxel spacing along axis " + std::to_string(a) + " is zero");
  const glm::dmat3 l(m);
  const double scale = glm::length(l[0]) * glm::length(l[1]) * glm::length(l[2]);
  if (std::abs(glm::determinant(l)) < 1e-9 * scale)
    throw InputError(path.string(), "voxel axes are degenerate (direction matrix is singular)");
}

vtkImageData* updateImageReader(vtkAlgorithm* reader, VtkMessages& messages, const fs::path& path,
                                const std::string& context) {
  messages.watch(reader);
  reader->UpdateInformation();
  messages.throwIfErrors(path, context);
  checkAnnouncedImage(reader, path);
  reader->Update();
  messages.throwIfErrors(path, context);
  vtkImageData* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!image || image->GetNumberOfPoints() <= 0)
    throw InputError(path.string(), context + " produced no voxels");
  return image;
}

}  // namespace easel::io
