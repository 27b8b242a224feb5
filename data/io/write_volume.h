#pragma once
// Writing volumes to files. Every failure is an easel::Error naming the target (and, where it
// matters, the other path involved) and what is wrong.
#include <filesystem>

#include "data/volume.h"

namespace easel {

// NIfTI-1 (.nii, or gzip-compressed .nii.gz), U8, I16, U16 or F32 volumes of 1 to 4 components
// per voxel (interleaved, NIfTI's dim[5]; one rescale for all of them, as NIfTI has one).
//
// Voxels: the stored values, verbatim and in the Volume's own order (x fastest; slice 0 first),
// with rescaleSlope/rescaleIntercept in scl_slope/scl_inter, so loadVolume() gives back the same
// stored values and the same physical values. F32 is written the same way (not pre-scaled).
// NIfTI-1 keeps scl_slope/scl_inter as float32: a slope or intercept that float32 cannot hold
// exactly comes back rounded to float32.
//
// Geometry: NIfTI is RAS, so voxelToWorld (LPS) is converted with rasToLps(). The sform
// (sform_code 2, aligned) holds the full affine, shear included. When the axes are orthogonal
// (a rotation, possibly improper, times the spacing) the same frame is also written as a qform
// (qform_code 1, with qfac = -1 for a left-handed frame), which tools that read only the qform
// need. The file's voxels are always in the Volume's order. Reading back: loadVolume() returns
// the same voxelToWorld and voxel order for a right-handed frame (det > 0: identity, oblique,
// two flipped axes); for a left-handed one (one or three flipped axes) it keeps VTK's reversed
// slice order with the matching matrix (data/io/nifti_file.cpp), so every voxel comes back at
// the same world position but as slice n-1-k. Header fields are float32: positions come back within
// about 1e-7 of their magnitude (1e-4 mm for coordinates within about a metre of the origin).
//
// Atomic: the file is written to a temporary name in the target's directory and renamed over
// the target, so an existing file is either replaced whole or left as it was.
//
// Refused with easel::Error: an unknown extension (the message lists the supported ones), an
// empty volume, more than 4 components or channels with different rescales, a dimension above NIfTI-1's 32767, a zero or
// non-finite rescale slope, a degenerate voxelToWorld, a missing or unwritable target
// directory, a target that is a directory, and a target that is the volume's own input file
// (Volume::source, compared after resolving links and relative paths).
void writeVolume(const Volume& v, const std::filesystem::path& path);

}  // namespace easel
