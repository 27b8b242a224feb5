#!/usr/bin/python3
"""Peer for Easel's distance-transform benchmark: VTK 9.1 vtkImageEuclideanDistance (Saito).

Reads a raw uint8 mask (x fastest; 1 = region), computes the squared Euclidean distance to the
region with the voxel spacing (ConsiderAnisotropy), times --frames runs, and writes the
distances (float32, mm, x fastest) and a JSON result.

    /usr/bin/python3 tests/peers/vtk_distance.py --raw mask.u8 --dims NX NY NZ \
        --spacing SX SY SZ --out-raw d.f32 --out-json r.json [--frames 3]

Exit status 2 for a bad command line or a raw file of the wrong size.
"""
import argparse
import json
import resource
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkImagingGeneral import vtkImageEuclideanDistance


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--raw", required=True)
    p.add_argument("--dims", type=int, nargs=3, required=True)
    p.add_argument("--spacing", type=float, nargs=3, required=True)
    p.add_argument("--out-raw", required=True)
    p.add_argument("--out-json", required=True)
    p.add_argument("--frames", type=int, default=3)
    a = p.parse_args()
    nx, ny, nz = a.dims
    mask = np.fromfile(a.raw, dtype=np.uint8)
    if mask.size != nx * ny * nz:
        print(f"{a.raw}: {mask.size} bytes, expected {nx * ny * nz}", file=sys.stderr)
        return 2
    # vtkImageEuclideanDistance's features are the zero voxels (Initialize sets the others to
    # the maximum distance): the region becomes 0, everything else 1.
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*a.spacing)
    image.GetPointData().SetScalars(numpy_to_vtk((mask == 0).astype(np.float64), deep=True))
    times = []
    out = None
    for _ in range(max(1, a.frames)):
        f = vtkImageEuclideanDistance()
        f.SetInputData(image)
        f.SetConsiderAnisotropy(True)
        f.SetInitialize(True)
        f.SetAlgorithmToSaitoCached()
        t0 = time.perf_counter()
        f.Update()
        times.append(1000.0 * (time.perf_counter() - t0))
        out = vtk_to_numpy(f.GetOutput().GetPointData().GetScalars())
    np.sqrt(out).astype(np.float32).tofile(a.out_raw)
    with open(a.out_json, "w") as j:
        json.dump({"median_ms": float(np.median(times)),
                   "max_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
                   "algorithm": "SaitoCached"}, j)
    return 0


if __name__ == "__main__":
    sys.exit(main())
