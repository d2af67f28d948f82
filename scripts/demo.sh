#!/usr/bin/env bash
# `make demo`: what the tool can show today, written under OUT.
set -euo pipefail
pemo=$1
out=${2:-out}
mkdir -p "$out"
"$pemo" --version
echo "demo output in $out/"
