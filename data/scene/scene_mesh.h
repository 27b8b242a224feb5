#pragma once
// A scene's mesh entry as the triangles the renderers draw, in world coordinates: a surface
// file as it is, streamlines (TRX, .vtk lines) as tubes, a label volume as the surface of the
// chosen labels; then the entry's transform.
#include "data/mesh.h"
#include "data/scene/scene.h"

namespace easel {

// Throws InputError / easel::Error naming the entry and the file: unreadable files, labels not
// in the volume, streamlines that make no tube, a file with neither triangles nor lines.
Mesh loadSceneMesh(const MeshEntry& entry);

}  // namespace easel
