#!/usr/bin/env bash
# Runs every fuzz target of a libFuzzer build for RUNS executions each (one
# after another, one process each), keeping what they find beside the build,
# and prints a table of executions, coverage (libFuzzer's cov: edges and ft:
# features), corpus size and time, for docs/reliability.md.
# Usage: fuzz/run_long.sh SANITIZE_BUILD [RUNS [TARGET...]]
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$1 runs=${2:-10000000}
shift $(($# > 1 ? 2 : 1))
targets=("$@")
# The readers that take a path get each input through a scratch file: in memory
# (/dev/shm) unless TMPDIR says otherwise, several times faster than on a disk.
if [[ -z ${TMPDIR:-} && -d /dev/shm && -w /dev/shm ]]; then export TMPDIR=/dev/shm; fi
if ((${#targets[@]} == 0)); then
  targets=(protoc16 udp_frame log_reader http_request command_json plant_file scenario_file gcode
    fmi_model_description fmu_archive)
fi
printf '| target | executions | cov | ft | corpus | seconds | exec/s |\n|---|---:|---:|---:|---:|---:|---:|\n'
for t in "${targets[@]}"; do
  bin=$build/fuzz/fuzz_$t
  [[ -x $bin ]] || { echo "run_long: no $bin; build with 'make sanitize-build' first" >&2; exit 2; }
  found=$build/fuzz/long/$t
  mkdir -p "$found"
  start=$(date +%s)
  "$bin" -runs="$runs" -max_len=4096 -print_final_stats=1 -artifact_prefix="$found-" "$found" "$repo/fuzz/corpus/$t" \
    > "$found.log" 2>&1 || { tail -40 "$found.log"; echo "run_long: $t failed (see $found.log)" >&2; exit 1; }
  secs=$(( $(date +%s) - start ))
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$found.log" | tail -1)
  execs=$(sed -E 's/^#([0-9]+).*/\1/' <<<"$done_line")
  cov=$(grep -oE 'cov: [0-9]+' <<<"$done_line" | cut -d' ' -f2)
  ft=$(grep -oE 'ft: [0-9]+' <<<"$done_line" | cut -d' ' -f2)
  corp=$(grep -oE 'corp: [0-9]+' <<<"$done_line" | cut -d' ' -f2)
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$t" "$execs" "$cov" "$ft" "$corp" "$secs" \
    "$(( secs > 0 ? execs / secs : execs ))"
done
