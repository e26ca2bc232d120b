#!/usr/bin/env bash
# Fuzzes each harness of tests/fuzz (built by tests/sanitizers/run_sanitized.sh in build-asan)
# for SECONDS, two at a time (the machine's two cores). Usage: run_fuzz.sh ROOT SECONDS
# A finding (crash, sanitizer report, leak, timeout) fails the run; its input is written to
# build-asan/fuzz-artifacts/. New inputs the fuzzer finds go to a scratch corpus, not the repo.
set -euo pipefail
root="$1"
seconds="$2"
san="${SKY_ASAN_DIR:-$root/build-asan}"
export ASAN_OPTIONS="detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
mkdir -p "$san/fuzz-artifacts"
t0=$SECONDS
fuzz() {
  local name="$1"
  shift
  local scratch="$san/fuzz-scratch/$name"
  mkdir -p "$scratch"
  "$san/tests/fuzz/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -close_fd_mask=1 -print_final_stats=1 -artifact_prefix="$san/fuzz-artifacts/$name-" \
    "$scratch" "$root/tests/fuzz/corpus/$name" "$@" > "$san/fuzz-$name.log" 2>&1
  local rc=$?
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$san/fuzz-$name.log" | sed "s/^/fuzz_$name /"
  return $rc
}
status=0
fuzz scene "$root/demo/scenes" &
p1=$!
fuzz atmosphere "$root/luts/atmospheres" "$root/tests/reference/data" &
p2=$!
wait $p1 || status=1
wait $p2 || status=1
fuzz flags || status=1
if [ $status -ne 0 ]; then
  echo "fuzzing found something: see $san/fuzz-*.log and $san/fuzz-artifacts/" >&2
  tail -n 40 "$san"/fuzz-*.log >&2
  exit 1
fi
echo "fuzz step: $((SECONDS - t0)) s, no finding"
