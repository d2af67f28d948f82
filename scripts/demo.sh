#!/usr/bin/env bash
# `make demo`: the paper's three studies with both backends (pemo paper); the report with its
# table, claim verdicts and figures is written to OUT/paper/report.md.
set -euo pipefail
pemo=$1
out=${2:-out}
status=0
"$pemo" paper --out "$out/paper" || status=$?
if [ -f "$out/paper/report.md" ]; then
  echo "report: $out/paper/report.md"
fi
# Non-zero when a solve failed or a claim of the paper was not reproduced (see the report).
exit $status
