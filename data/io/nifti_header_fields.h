#pragma once
// The orientation fields of a NIfTI header as VTK's reader parsed them: what readNifti derives
// the geometry from, and what the writer's tests check a written header against.
#include "data/io/nifti_geometry.h"

class vtkNIFTIImageHeader;

namespace easel::io {

NiftiOrientationFields orientationOf(vtkNIFTIImageHeader* header);

}  // namespace easel::io
