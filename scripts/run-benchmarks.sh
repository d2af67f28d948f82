#!/usr/bin/env bash
# Runs every benchmark binary of a build tree; medians of 5 repetitions, so noisy machines still
# give comparable numbers. Results are also kept as JSON next to the binaries.
set -euo pipefail
build=${1:-build/release}
shopt -s nullglob
bins=("$build"/bench/*)
[ ${#bins[@]} -eq 0 ] && { echo "no benchmarks built in $build/bench"; exit 0; }
for b in "${bins[@]}"; do
  [ -x "$b" ] && [ -f "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
       --benchmark_out="$b.json" --benchmark_out_format=json
done
