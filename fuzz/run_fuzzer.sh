#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed number of executions from its seed
# corpus (read-only, in the tree), keeping what it finds in a folder of the
# build; prints libFuzzer's last status line (executions, coverage).
# Usage: fuzz/run_fuzzer.sh FUZZER SEED_CORPUS FOUND_FOLDER RUNS [LIBFUZZER_FLAGS...]
set -euo pipefail
fuzzer=$1 seeds=$2 found=$3 runs=$4
shift 4
mkdir -p "$found"
log=$found.log
# A fixed seed: the same executions on every run, so a failure repeats.
# New inputs go to the first folder (the build's), never to the tree's.
if ! "$fuzzer" -runs="$runs" -seed=1 -max_len=4096 -print_final_stats=1 -artifact_prefix="$found-" "$@" \
    "$found" "$seeds" > "$log" 2>&1; then
  tail -60 "$log"
  echo "run_fuzzer: $(basename "$fuzzer") failed; the input is beside the log above ($found)" >&2
  exit 1
fi
grep -E '^#[0-9]+[[:space:]]+DONE' "$log" || tail -3 "$log"
