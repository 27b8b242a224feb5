#pragma once
// Reading volumes, meshes and images from files. Every failure is an easel::InputError naming
// the file and the problem; non-fatal findings go to Volume::warnings.
#include <filesystem>
#include <string>
#include <vector>

#include "data/image.h"
#include "data/mesh.h"
#include "data/volume.h"

namespace easel {

struct LoadOptions {
  std::string seriesUid;  // DICOM: pick this SeriesInstanceUID when a directory holds several
};

// Dispatches on the path: a directory is a DICOM series; otherwise by extension
// (.vti .vtk .mha .mhd .nrrd .nhdr .nii .nii.gz .dcm). Geometry ends up in LPS millimetres.
Volume loadVolume(const std::filesystem::path& path, const LoadOptions& options = {});
// The file extensions loadVolume reads, lower case, ".dcm" included (a file browser's filter).
std::vector<std::string> volumeFileExtensions();

// .stl .obj .ply .vtp .vtk, triangulated; coordinates taken as world LPS mm. .trx (a zip archive
// or a directory) through loadTrx (data/io/trx_file.h): streamlines, converted from RAS.
Mesh loadMesh(const std::filesystem::path& path);

// PNG (or anything OpenImageIO writes) from a float image, quantised with toUnorm8.
// Written to a temporary file and renamed, so an existing file is never left half-written.
void writeImage(const Image& image, const std::filesystem::path& path);
Image readImage(const std::filesystem::path& path);

}  // namespace easel
