#!/usr/bin/env bash
# Builds the "sanitize" preset's libFuzzer targets (clang, ASan + UBSan; tests/fuzz) and runs each
# for FUZZ_SECONDS (default 60) from its committed seeds (tests/fuzz/seeds/<target>) plus a
# working corpus kept in build/sanitize/fuzz. Prints one JSON line per target (executions, time,
# coverage and features as libFuzzer's -print_final_stats reports them) and fails when a target
# finds a crash, a leak, undefined behaviour, an escaping exception or a violated property, or
# runs too few executions or reaches too little coverage to count (tests/fuzz/coverage-floors.txt:
# a target that no longer reaches its parser, or links something else, falls below its floor).
# Two targets run at once (one per core). A reproducer lands in build/sanitize/fuzz/crashes/<target>/;
# once fixed, copy it into tests/fuzz/seeds/<target>/ so fuzz_regress_<target> keeps it fixed.
#
#   scripts/fuzz.sh                       # every target, 60 s each
#   FUZZ_SECONDS=600 scripts/fuzz.sh scene volume_file
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seconds="${FUZZ_SECONDS:-60}"
min_execs="${FUZZ_MIN_EXECS:-1000}"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(scene transfer_function tf_import spatial_rule volume_headers volume_file mesh_file
           dicom_directory trx_file)
fi
jobs="${FUZZ_JOBS:-2}"
cmake --preset sanitize > /dev/null
cmake --build --preset sanitize --target easel_fuzz_all
work=build/sanitize/fuzz
mkdir -p "$work"
floor_of() { awk -v t="$1" '$1 == t {print $2}' tests/fuzz/coverage-floors.txt; }
# A third column lowers the execution minimum for targets whose every input is a folder of files.
min_execs_of() { awk -v t="$1" -v d="$min_execs" '$1 == t {print ($3 == "" ? d : $3)}' tests/fuzz/coverage-floors.txt; }

# Runs one target; prints its JSON line and leaves "ok" or the verdict in $work/$t.verdict.
run_target() {
  local t="$1"
  local corpus="$work/corpus/$t" crashes="$work/crashes/$t" log="$work/$t.log"
  mkdir -p "$corpus" "$crashes"
  local status=0
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "build/sanitize/tests/fuzz/easel_fuzz_$t" -max_total_time="$seconds" -print_final_stats=1 \
    -timeout=20 -rss_limit_mb=4096 -max_len=65536 -artifact_prefix="$crashes/" \
    "$corpus" "tests/fuzz/seeds/$t" > "$log" 2>&1 || status=$?
  local execs secs cov ft corpus_size floor verdict=ok
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log" | tail -1)
  secs=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  corpus_size=$(find "$corpus" -type f | wc -l)
  floor=$(floor_of "$t")
  if [ "$status" -ne 0 ]; then
    verdict="crash (exit $status; $log, reproducer in $crashes)"
  elif [ -z "$execs" ] || [ "$execs" -lt "$(min_execs_of "$t")" ]; then
    verdict="too few executions (${execs:-none} < $(min_execs_of "$t"); $log)"
  elif [ -z "$floor" ]; then
    verdict="no coverage floor for $t in tests/fuzz/coverage-floors.txt"
  elif [ -z "$cov" ] || [ "$cov" -lt "$floor" ]; then
    verdict="coverage ${cov:-none} below the floor of $floor ($log)"
  fi
  printf '{"fuzz": "%s", "seconds": %s, "executions": %s, "cov": %s, "ft": %s, "cov_floor": %s, "corpus": %s, "verdict": "%s"}\n' \
    "$t" "${secs:-0}" "${execs:-0}" "${cov:-0}" "${ft:-0}" "${floor:-0}" "$corpus_size" "$verdict"
  echo "$verdict" > "$work/$t.verdict"
}

running=0
for t in "${targets[@]}"; do
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait
failed=0
for t in "${targets[@]}"; do
  [ "$(cat "$work/$t.verdict")" = ok ] || failed=1
done
exit "$failed"
