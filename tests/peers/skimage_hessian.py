#!/usr/bin/python3
"""Peer for Easel's Hessian eigenvalue data test: scikit-image's Hessian eigenvalues of a NIfTI
volume, the way one would compute them in Python.

Loads the file with VTK's vtkNIFTIImageReader (the reader Easel's loader uses, so voxel (i, j, k)
here is voxel (i, j, k) in Easel: same order, x fastest), applies the header's rescale, and for
each sigma (in voxels) computes skimage.feature.hessian_matrix(image, sigma, mode='nearest',
order='rc') and hessian_matrix_eigvals. skimage 0.19 smooths with a Gaussian and then takes
np.gradient twice (finite differences, no sigma^2 normalisation), so its values differ from
Easel's Gaussian-derivative, scale-normalised ones by more than a constant: compare them by
correlation. Writes, per sigma, three raw float32 volumes (x fastest) with the eigenvalues in
ascending order, eig<s>_<n>.f32 for n = 1, 2, 3, plus a JSON header.

With --gaussian-derivatives it also writes the eigenvalues of the Hessian from Gaussian
derivative filters (scipy.ndimage.gaussian_filter with order (2,0,0), (1,1,0), ..., the same
mode and the 4-sigma truncation; gd<s>_<n>.f32), the method Easel implements, and records how
well skimage's eigenvalues correlate with those over the interior (4 sigma from every face):
the ceiling of any Gaussian-derivative Hessian against skimage's finite differences.

    /usr/bin/python3 tests/peers/skimage_hessian.py --nifti ct.nii.gz --sigmas 1.0 1.41 2.0 \
        --out-dir DIR [--gaussian-derivatives]

Exit status: 0 on success, 2 for a bad command line or file, 3 when skimage is missing.
"""
import argparse
import itertools
import json
import math
import os
import sys
import time

import numpy as np

try:
    import skimage
    from skimage.feature import hessian_matrix, hessian_matrix_eigvals
except ImportError as e:  # the C++ test tells this apart from a failure (python3-skimage)
    print(f"skimage is not importable ({e}); install python3-skimage", file=sys.stderr)
    sys.exit(3)

from scipy import ndimage
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkNIFTIImageReader


def load(path):
    if not os.path.isfile(path):
        print(f"{path}: no such file", file=sys.stderr)
        sys.exit(2)
    reader = vtkNIFTIImageReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or scalars.GetNumberOfComponents() != 1 or nx * ny * nz == 0:
        print(f"{path}: vtkNIFTIImageReader gave no scalar voxels", file=sys.stderr)
        sys.exit(2)
    values = vtk_to_numpy(scalars).astype(np.float64).reshape(nz, ny, nx)
    slope, inter = reader.GetRescaleSlope(), reader.GetRescaleIntercept()
    if slope != 0.0 and np.isfinite(slope):
        values = values * slope + (inter if np.isfinite(inter) else 0.0)
    return values, list(image.GetSpacing())


def gaussian_derivative_hessian(image, s):
    elems = []
    for a, b in itertools.combinations_with_replacement(range(3), 2):
        order = [0, 0, 0]
        order[a] += 1
        order[b] += 1
        elems.append(ndimage.gaussian_filter(image, s, order=order, mode="nearest", truncate=4.0))
    return elems


def interior_correlation(a, b, margin):
    inner = (slice(margin, -margin),) * 3 if margin > 0 else (slice(None),) * 3
    return float(np.corrcoef(a[inner].ravel(), b[inner].ravel())[0, 1])


def write_ascending(eig, prefix, s, out_dir):
    files = []
    for n in range(3):
        name = f"{prefix}{s:g}_{n + 1}.f32"
        eig[2 - n].astype("<f4").tofile(os.path.join(out_dir, name))
        files.append(name)
    return files


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nifti", required=True)
    ap.add_argument("--sigmas", nargs="+", type=float, required=True, help="in voxels")
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--gaussian-derivatives", action="store_true")
    a = ap.parse_args()
    if any(not (s > 0.0) for s in a.sigmas):
        ap.error(f"--sigmas must be positive, got {a.sigmas}")
    image, spacing = load(a.nifti)
    os.makedirs(a.out_dir, exist_ok=True)
    scales = []
    for s in a.sigmas:
        t0 = time.perf_counter()
        h = hessian_matrix(image, sigma=s, mode="nearest", order="rc")
        eig = hessian_matrix_eigvals(h)  # decreasing along the first axis
        seconds = time.perf_counter() - t0
        scale = {"sigma_voxels": s, "files": write_ascending(eig, "eig", s, a.out_dir),
                 "seconds": seconds}
        if a.gaussian_derivatives:
            gd = hessian_matrix_eigvals(gaussian_derivative_hessian(image, s))
            scale["gaussian_derivative_files"] = write_ascending(gd, "gd", s, a.out_dir)
            margin = math.ceil(4 * s)
            scale["skimage_vs_gaussian_derivative_r"] = [
                interior_correlation(eig[2 - n], gd[2 - n], margin) for n in range(3)]
        scales.append(scale)
    nz, ny, nx = image.shape
    with open(os.path.join(a.out_dir, "skimage_hessian.json"), "w") as f:
        json.dump({"peer": "skimage.feature.hessian_matrix + hessian_matrix_eigvals",
                   "skimage": skimage.__version__, "dims": [nx, ny, nz],
                   "vtk_spacing": spacing, "order": "x fastest, eigenvalues ascending",
                   "scales": scales}, f, indent=1)


if __name__ == "__main__":
    main()
