#!/usr/bin/env bash
# The spindle's PWM torque and encoder lines closed by the reference PI controller
# in lockstep, once on the C++ emulators and once on the FPGA cores Verilated from
# hw/rtl: the cores are bit-exact models of the C++ classes (hw/README.md), so the
# two recordings must be the same value for value, step for step.
set -uo pipefail
cadmus=$1 scenarios=$2 work=$3 python=$5
export CADMUS_CACHE_DIR=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
cd "$scenarios" || fail "no $scenarios"
for run in spindle_pwm_lines spindle_verilated; do
  out=$("$cadmus" run $run.yaml --record "$work/$run.csv" --quiet 2>&1) || fail "$run: $out"
  grep -qF "and as CSV to $work/$run.csv (2001 rows)" <<<"$out" || fail "$run: no 2001 rows in: $out"
done
# The loop must have moved: a run at rest would compare equal for any emulator.
"$python" - "$work/spindle_verilated.csv" <<'PY' || exit 1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
top = max(float(r["speed_rpm"]) for r in rows)
changes = len({r["torque_command"] for r in rows})
print(f"peak speed {top:.1f} rpm, {changes} distinct torque commands over {len(rows)} steps")
sys.exit(0 if top > 1100 and changes > 50 else 1)
PY
cmp "$work/spindle_pwm_lines.csv" "$work/spindle_verilated.csv" ||
  fail "the run on the Verilated cores differs from the run on the C++ emulators"
echo "same recording: $(($(wc -l < "$work/spindle_verilated.csv") - 1)) steps"
