#!/usr/bin/env bash
# Installs dependencies, builds the `ci` preset (warnings are errors) and runs every test:
# unit, gpu (llvmpipe), data (needs ../shared/data or EASEL_DATA_DIR) and bench-smoke.
# .ci/run calls exactly this.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci
# llvmpipe threads pinned for reproducible images and timings; 2 test processes on 2 cores.
export LP_NUM_THREADS=2
ctest --preset ci -j 2 "$@"
