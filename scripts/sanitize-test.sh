#!/usr/bin/env bash
# The sanitizer stage of the test command (scripts/test.sh runs it after the ci preset): builds
# the "sanitize" preset (clang 14, ASan + UBSan, libFuzzer coverage) for the unit-labelled tests
# and the fuzz targets only, runs the whole unit suite under the sanitizers (the fuzz_regress_*
# replays included), then a bounded fuzz run of every target (scripts/fuzz.sh; FUZZ_SECONDS,
# default 10 here) that checks the executions and coverage libFuzzer reports.
#
#   scripts/sanitize-test.sh             # as CI runs it
#   FUZZ_SECONDS=0 scripts/sanitize-test.sh   # the sanitized unit suite only
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
start=$(date +%s)
cmake --preset sanitize > /dev/null
cmake --build --preset sanitize --target easel_unit_tests
built=$(date +%s)
export LP_NUM_THREADS=2
ctest --preset sanitize -j 2 "$@"
tested=$(date +%s)
seconds="${FUZZ_SECONDS:-10}"
if [ "$seconds" -gt 0 ]; then
  FUZZ_SECONDS="$seconds" bash scripts/fuzz.sh
fi
echo "sanitize stage: build $((built - start)) s, unit suite $((tested - built)) s, fuzzing $(( $(date +%s) - tested )) s"
