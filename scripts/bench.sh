#!/usr/bin/env bash
# Full benchmarks (release build): Easel's raycaster against VTK 9.1 on bonsai and a CTA crop,
# 512x512, step 0.5 voxel, shading off and on; then the transfer-function accuracy/cost figures
# (table sizes, analytic evaluation, pre-integration); the BSP build times; the fused renderer
# against brute force, image-level intermixing and VTK's vtkMultiVolume for 2, 3 and 4 volumes;
# the neighbourhood meta-data of spatial conditions against SciPy, and the frame cost of rules;
# boundary-aware reconstruction against trilinear for 1, 2 and 4 features (cost and error);
# Sato vesselness (3 and 5 scales) against scikit-image's sato; two-channel frames (dual-energy
# phantom, stroke T2/FLAIR) against one channel, packed against separate textures; the hybrid
# A-buffer's methods (static-64, ppAO, ppDP, ppAO+ppDP) along a 100-frame orbit of the tracts,
# molecule and decreasing scenes at 256x256, against VTK's dual depth peeling.
# JSON lines go to build/bench/*.jsonl (boundary: one document, build/bench/boundary.json).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target easel_bench_raycast easel_bench_tf easel_bench_bsp \
  easel_bench_fusion easel_bench_nmd easel_bench_boundary easel_bench_vesselness \
  easel_bench_vessel_shift easel_bench_channels easel_bench_registration easel_bench_roi \
  easel_bench_distance easel_bench_abuffer
mkdir -p build/bench
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"
build/release/tests/bench/easel_bench_raycast --size 512 --frames "${FRAMES:-5}" \
  --work-dir build/bench "$@" | tee build/bench/raycast.jsonl
build/release/tests/bench/easel_bench_tf --size 256 --frames "${FRAMES:-5}" | tee build/bench/tf.jsonl
build/release/tests/bench/easel_bench_bsp | tee build/bench/bsp.jsonl
build/release/tests/bench/easel_bench_fusion --size 512 --frames "${FRAMES:-5}" \
  --work-dir build/bench/fusion | tee build/bench/fusion.jsonl
build/release/tests/bench/easel_bench_nmd --size 512 --frames "${FRAMES:-5}" \
  --work-dir build/bench/nmd | tee build/bench/nmd.jsonl
build/release/tests/bench/easel_bench_boundary --size 256 --frames "${FRAMES:-5}" \
  | tee build/bench/boundary.json
build/release/tests/bench/easel_bench_vesselness --frames "${FRAMES:-5}" \
  --work-dir build/bench/vesselness | tee build/bench/vesselness.jsonl
build/release/tests/bench/easel_bench_vessel_shift --frames "${FRAMES:-5}" | tee build/bench/vessel_shift.jsonl
build/release/tests/bench/easel_bench_channels --size 256 --frames "${FRAMES:-5}" \
  | tee build/bench/channels.json
build/release/tests/bench/easel_bench_registration | tee build/bench/registration.jsonl
build/release/tests/bench/easel_bench_roi --size 256 --frames "${FRAMES:-5}" \
  | tee build/bench/roi.jsonl
build/release/tests/bench/easel_bench_distance | tee build/bench/distance.jsonl
build/release/tests/bench/easel_bench_abuffer --size 256 --frames 100 \
  --work-dir build/bench/abuffer | tee build/bench/abuffer.jsonl
