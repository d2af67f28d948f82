#!/usr/bin/env bash
# Runs every libFuzzer target of a `fuzz` build for SECONDS each, one after the other (the
# machine has two cores for everyone), and prints the executions per target.
# usage: scripts/run-fuzz.sh BUILD_DIR [SECONDS]
# Inputs found to crash, leak, hang (> 10 s) or exceed 2 GiB land in BUILD_DIR/fuzz-work/findings/;
# the exit status is non-zero if any target stopped on one.
set -euo pipefail
build="$(cd "$1" && pwd)"
seconds="${2:-60}"
src="$(cd "$(dirname "$0")/.." && pwd)"
robots="$src/tests/data/robots"
work="$build/fuzz-work"

# Seeds are copied afresh each run (never committed twice: the shared robots are BSD-licensed
# files of another project); the corpus folder keeps what the fuzzer learned across runs.
seed() {
  local target="$1"
  shift
  rm -rf "$work/seeds/$target"
  mkdir -p "$work/seeds/$target" "$work/corpus/$target" "$work/findings/$target"
  local f
  for f in "$@"; do
    [ -f "$f" ] && cp "$f" "$work/seeds/$target/$(basename "$(dirname "$f")")_$(basename "$f")"
  done
  return 0
}
shopt -s nullglob
seed urdf "$robots"/*.urdf "$src"/examples/*/*.urdf "$src"/tests/multibody/urdf/*.urdf \
  "$src"/tests/fuzz/regressions/urdf/*
seed problem_file "$src"/examples/*/*.yaml "$src"/tests/fuzz/corpus/problem_file/* \
  "$src"/tests/fuzz/regressions/problem_file/*

status=0
summary=()
for target in urdf problem_file; do
  log="$work/fuzz_$target.log"
  echo "fuzzing $target for $seconds s (log: $log)"
  result=ok
  (cd "$work" && "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -dict="$src/tests/fuzz/$target.dict" \
    -artifact_prefix="$work/findings/$target/" "$work/corpus/$target" "$work/seeds/$target") \
    >"$log" 2>&1 || result="FINDING (see $log)"
  [ "$result" = ok ] || status=1
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  corpus="$(find "$work/corpus/$target" -type f | wc -l)"
  summary+=("$(printf '%-13s %12s executions %8s exec/s %6s corpus files  %s' "$target" \
    "${execs:-?}" "${rate:-?}" "$corpus" "$result")")
done
printf '%s\n' "${summary[@]}"
exit "$status"
