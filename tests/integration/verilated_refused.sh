#!/usr/bin/env bash
# A scenario asking for a Verilated core this build cannot run must be refused by
# `cadmus run --check` with the message, file and place given.
set -uo pipefail
cadmus=$1 scenario=$2 expected=$3
export CADMUS_CACHE_DIR=$4
out=$(cd "$(dirname "$scenario")" && "$cadmus" run "$(basename "$scenario")" --check 2>&1) && {
  echo "FAIL: $scenario was accepted: $out"; exit 1; }
grep -qF -- "$(basename "$scenario"):$expected" <<<"$out" || {
  echo "FAIL: $scenario"; echo "  expected: $expected"; echo "  got: $out"; exit 1; }
echo "refused: $out"
