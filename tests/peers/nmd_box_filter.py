#!/usr/bin/python3
"""Peer for Easel's neighbourhood meta-data benchmark: the same normalised block averages from
SciPy's box filter (scipy.ndimage.uniform_filter), the way one would compute them in Python.

Reads a material's per-voxel probabilities (raw float32, x fastest, NaN for non-finite voxels),
averages them over blocks of B^3 voxels centred every `stride` voxels (block j along an axis
covers voxels [j*stride - h, j*stride - h + B) clipped to the volume, h = (B - stride) // 2, the
average taken over the finite voxels inside, 0 where there are none), times it, and writes the
block averages as raw float64 (x fastest) plus a JSON result.

    /usr/bin/python3 tests/peers/nmd_box_filter.py --raw p.f32 --dims NX NY NZ --block B \
        --stride S --out-raw blocks.f64 --out-json result.json [--frames N]

uniform_filter works at full resolution (one average per voxel) and is then sampled at the
block windows; zero padding ("constant" mode) with a padded finite-voxel count gives the clipped
normalisation exactly.
"""
import argparse
import json
import statistics
import sys
import time

import numpy as np
from scipy import ndimage


def block_averages(p, block, stride):
    nz, ny, nx = p.shape
    finite = np.isfinite(p)
    values = np.where(finite, p, 0.0).astype(np.float64)
    count = finite.astype(np.float64)
    # Pad the far ends so that the last blocks' windows exist in the filtered arrays.
    pad = [(0, block)] * 3
    values = np.pad(values, pad)
    count = np.pad(count, pad)
    sums = ndimage.uniform_filter(values, size=block, mode="constant", cval=0.0)
    counts = ndimage.uniform_filter(count, size=block, mode="constant", cval=0.0)
    h = (block - stride) // 2
    idx = []
    for n in (nz, ny, nx):
        blocks = max(1, (n + stride - 1) // stride)
        # uniform_filter's window for output i (size even or odd) starts at i - block // 2.
        idx.append(np.arange(blocks) * stride - h + block // 2)
    s = sums[np.ix_(idx[0], idx[1], idx[2])]
    c = counts[np.ix_(idx[0], idx[1], idx[2])]
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.where(c > 0.5 / block**3, s / np.where(c > 0, c, 1.0), 0.0)
    return np.clip(out, 0.0, 1.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--raw", required=True)
    ap.add_argument("--dims", nargs=3, type=int, required=True)
    ap.add_argument("--block", type=int, required=True)
    ap.add_argument("--stride", type=int, required=True)
    ap.add_argument("--out-raw", required=True)
    ap.add_argument("--out-json", required=True)
    ap.add_argument("--frames", type=int, default=3)
    a = ap.parse_args()
    nx, ny, nz = a.dims
    p = np.fromfile(a.raw, dtype="<f4")
    if p.size != nx * ny * nz:
        sys.exit(f"{a.raw}: {p.size} values, expected {nx}x{ny}x{nz} = {nx * ny * nz}")
    p = p.reshape(nz, ny, nx)
    times = []
    out = None
    for _ in range(max(1, a.frames)):
        t0 = time.perf_counter()
        out = block_averages(p, a.block, a.stride)
        times.append(1000.0 * (time.perf_counter() - t0))
    out.astype("<f8").tofile(a.out_raw)
    with open(a.out_json, "w") as f:
        json.dump({"peer": "scipy.ndimage.uniform_filter", "scipy": __import__("scipy").__version__,
                   "median_ms": statistics.median(times), "frames": len(times),
                   "blocks": list(out.shape[::-1])}, f)


if __name__ == "__main__":
    main()
