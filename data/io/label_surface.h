#pragma once
// Surfaces of labelled regions (segmentation masks, atlas labels) in the volume's world frame,
// so that a mask can be drawn as translucent geometry over the image it was made from.
#include <vector>

#include "data/mesh.h"
#include "data/volume.h"

namespace easel {

struct LabelSurfaceOptions {
  int smoothingIterations = 0;     // vtkWindowedSincPolyDataFilter iterations, 0..1000; 0: off
  double smoothingPassBand = 0.1;  // its pass band, (0, 2]; smaller smooths more
  double decimation = 0.0;         // fraction of triangles vtkQuadricDecimation removes,
                                   // [0, 0.99]; 0: off
};

// The boundary of the voxels holding each of `labelValues` (vtkDiscreteFlyingEdges3D: vertices
// halfway between voxel centres; every label its own closed surface, with no points shared
// between labels). The label volume (1 channel) must hold whole physical values (stored *
// slope + intercept) in int range; regions touching the grid's faces are closed there.
// Output: world (LPS mm) positions through voxelToWorld, triangles wound counter-clockwise
// seen from outside (whatever the handedness of voxelToWorld), area-weighted vertex normals,
// no polylines. Throws InputError (named by labels.source) for a non-integer volume, an empty
// or absent label list, labels not in the volume, or an empty surface; easel::Error for bad
// options.
Mesh labelSurface(const Volume& labels, std::vector<int> labelValues,
                  const LabelSurfaceOptions& options = {});

}  // namespace easel
