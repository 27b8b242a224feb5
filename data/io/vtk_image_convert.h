#pragma once
// vtkImageData -> easel::Volume: voxel type mapping and geometry. Included only by data/io.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include <glm/mat4x4.hpp>

#include "data/volume.h"

class vtkAlgorithm;
class vtkImageData;

namespace easel::io {

class VtkMessages;

// Largest volume a reader may ask VTK to allocate (matches Volume's host limit).
inline constexpr double kMaxVolumeBytes = double(std::uint64_t{1} << 34);

// Throws InputError if `dims` x components x bytesPerValue is empty or above kMaxVolumeBytes.
// Called with header values before VTK allocates anything.
void checkDeclaredSize(const std::filesystem::path& path, const std::array<long long, 3>& dims,
                       int components, int bytesPerValue);

// After reader->UpdateInformation(): the same check on what the reader announced.
void checkAnnouncedImage(vtkAlgorithm* reader, const std::filesystem::path& path);

// Copies the point scalars into a Volume (u8, i16, u16, f32; other types converted with a
// warning where values change; 1-4 components). Geometry is left identity.
Volume voxelsFromVtkImage(vtkImageData* image, const std::filesystem::path& path);

// VTK's own geometry (origin, spacing, direction, extent start) as voxel index -> world.
// Throws InputError on zero, negative or non-finite spacing or a singular direction.
glm::dmat4 vtkImageVoxelToWorld(vtkImageData* image, const std::filesystem::path& path);

// Throws InputError unless the matrix maps voxels to a non-degenerate, finite frame.
void requireValidGeometry(const glm::dmat4& voxelToWorld, const std::filesystem::path& path);

// Runs an image reader in two steps: UpdateInformation (header only), the size check, then
// Update. VTK errors of either step become an InputError prefixed with `context`.
vtkImageData* updateImageReader(vtkAlgorithm* reader, VtkMessages& messages,
                                const std::filesystem::path& path, const std::string& context);

}  // namespace easel::io
