#!/usr/bin/python3
"""Peer for Easel's vesselness benchmark: scikit-image's Sato tubeness filter on the same volume
and scales, timed.

Reads the volume as raw float32 (x fastest, the physical values Easel filters), runs
skimage.filters.sato(image, sigmas, black_ridges=False, mode='nearest') `--frames` times and
writes a JSON result with the filter's time alone (loading excluded), the process's peak
resident memory and a few statistics of the response. skimage's sato is Sato's measure
sqrt(|l2 l3|) where the two cross-sectional eigenvalues are negative, not ITK's variant that
Easel computes, so only the cost is compared.

    /usr/bin/python3 tests/peers/skimage_sato.py --raw volume.f32 --dims NX NY NZ \
        --sigmas 1.0 1.41 2.0 --out-json result.json [--frames 1]

Exit status: 0 on success, 2 for a bad command line or raw file, 3 when skimage is missing.
"""
import argparse
import json
import resource
import statistics
import sys
import time

import numpy as np

try:
    import skimage
    from skimage.filters import sato
except ImportError as e:
    print(f"skimage is not importable ({e}); install python3-skimage", file=sys.stderr)
    sys.exit(3)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--raw", required=True)
    ap.add_argument("--dims", nargs=3, type=int, required=True)
    ap.add_argument("--sigmas", nargs="+", type=float, required=True, help="in voxels")
    ap.add_argument("--out-json", required=True)
    ap.add_argument("--frames", type=int, default=1)
    a = ap.parse_args()
    nx, ny, nz = a.dims
    if any(not (s > 0.0) for s in a.sigmas):
        ap.error(f"--sigmas must be positive, got {a.sigmas}")
    try:
        image = np.fromfile(a.raw, dtype="<f4")
    except OSError as e:
        print(f"{a.raw}: {e}", file=sys.stderr)
        sys.exit(2)
    if image.size != nx * ny * nz:
        print(f"{a.raw}: {image.size} values, expected {nx}x{ny}x{nz} = {nx * ny * nz}",
              file=sys.stderr)
        sys.exit(2)
    image = image.reshape(nz, ny, nx)
    times = []
    out = None
    for _ in range(max(1, a.frames)):
        t0 = time.perf_counter()
        out = sato(image, sigmas=a.sigmas, black_ridges=False, mode="nearest")
        times.append(1000.0 * (time.perf_counter() - t0))
    with open(a.out_json, "w") as f:
        json.dump({"peer": "skimage.filters.sato", "skimage": skimage.__version__,
                   "numpy": np.__version__, "sigmas_voxels": a.sigmas,
                   "dtype": str(out.dtype), "frame_ms": times,
                   "median_ms": statistics.median(times),
                   # ru_maxrss is in KiB on Linux.
                   "max_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
                   "response_max": float(out.max()), "response_mean": float(out.mean())}, f)


if __name__ == "__main__":
    main()
