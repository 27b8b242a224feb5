#pragma once
// 3D Slicer volume property files (.vp, written by vtkMRMLVolumePropertyStorageNode): text
// lines holding interpolation, shading and lighting, then the scalar opacity, gradient opacity
// and colour transfer functions as counted number lists. Read into one Points widget.
#include <string>

#include "tf/transfer_function.h"

namespace easel {

// Error naming the file and line on malformed, truncated or non-finite contents.
TransferFunction parseSlicerVolumeProperty(const std::string& text, const std::string& sourceName);
// A .vp text of `tf` that Slicer and parseSlicerVolumeProperty read back; widget functions are
// sampled at their table's entries.
std::string slicerVolumePropertyText(const TransferFunction& tf);

}  // namespace easel
