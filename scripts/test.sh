#!/usr/bin/env bash
# Installs dependencies, builds the `ci` preset (warnings are errors) and runs every test:
# unit, gpu (llvmpipe), data (needs ../shared/data or EASEL_DATA_DIR) and bench-smoke. Then the
# sanitizer stage (scripts/sanitize-test.sh): the unit suite again under ASan + UBSan, and a
# bounded run of every fuzz target. .ci/run calls exactly this.
#
#   scripts/test.sh                      # everything, as CI runs it
#   EASEL_SANITIZE_STAGE=0 scripts/test.sh -L unit   # a quick local run: ci preset only
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
start=$(date +%s)
cmake --preset ci
cmake --build --preset ci
built=$(date +%s)
# llvmpipe threads pinned for reproducible images and timings; 2 test processes on 2 cores.
export LP_NUM_THREADS=2
ctest --preset ci -j 2 "$@"
echo "ci stage: build $((built - start)) s, tests $(( $(date +%s) - built )) s"
if [ "${EASEL_SANITIZE_STAGE:-1}" != 0 ]; then
  bash scripts/sanitize-test.sh
fi
