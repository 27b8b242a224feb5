#pragma once
// One reader per volume file family; loadVolume() dispatches to them after the common file
// checks. Each returns voxels and geometry in LPS and adds its findings to Volume::warnings.
#include <filesystem>

#include "data/volume.h"

namespace easel::io {

Volume readVtkXmlImage(const std::filesystem::path& path);     // .vti
Volume readVtkLegacyImage(const std::filesystem::path& path);  // .vtk structured points
Volume readMetaImage(const std::filesystem::path& path);       // .mha .mhd
Volume readNrrd(const std::filesystem::path& path);            // .nrrd .nhdr
Volume readNifti(const std::filesystem::path& path);           // .nii .nii.gz

}  // namespace easel::io
