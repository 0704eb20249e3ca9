#!/usr/bin/env bash
# Exported plants in another host: `cadmus export-fmu` writes plants as FMI 2.0
# and 3.0 FMUs, `unzip` unpacks them, and the independent plain-C host
# (tests/fmi/host/fmi_host.c) runs them against the same plant run natively by
# `cadmus run --offline`:
# - spindle_ode (pre_solve: time events every period) through Co-Simulation and
#   through Model Exchange integrated by the host's own RK4 at the plant's
#   period: the same recurrence as the plant's RK4, so every row equals the
#   native one to rounding;
# - oscillator (continuous states alone) through Model Exchange with the host's
#   RK4 (equal to rounding) and the host's Euler, held to Euler's global error
#   bound (below);
# - cnc_axis_x_backlash, whose derivatives call models: exported for
#   Co-Simulation only, said by export-fmu, and the host finds no Model Exchange.
# Usage: export_in_host.sh CADMUS FMI_HOST SOURCE_DIR WORK_DIR
set -euo pipefail
cadmus=$1 host=$2 src=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
export CADMUS_CACHE_DIR=$work/plant-cache

# check.py NATIVE HOST MODE NAME...: MODE "equal" (to rounding) or
# "euler K C MASS FORCE STEP" (the oscillator's parameters).
cat > "$work/check.py" <<'PY'
import csv
import math
import sys

native = list(csv.DictReader(open(sys.argv[1])))
host = list(csv.DictReader(open(sys.argv[2])))
mode = sys.argv[3]
assert len(native) == len(host), (len(native), len(host))
for a, b in zip(native, host):
    assert abs(float(a["time_s"]) - float(b["time"])) < 1e-9, (a["time_s"], b["time"])
if mode == "equal":
    names = sys.argv[4:]
    worst = 0.0
    for a, b in zip(native, host):
        for name in names:
            x, y = float(a[name]), float(b[name])
            worst = max(worst, abs(x - y) / max(1.0, abs(x)))
    # The same method at the same step: only the order of the floating-point
    # operations differs, a few units of 1e-16 a step over 1000 steps.
    assert worst < 1e-12, f"{sys.argv[2]}: largest relative difference {worst}"
    print(f"{sys.argv[2]}: {len(host)} rows equal to the native run (largest difference {worst:.1e})")
    sys.exit(0)
# Explicit Euler on y' = A y + b (y = (x, v)) against the native RK4 run, whose
# own error (order h^4, about 1e-13 here) is negligible beside Euler's. The
# global error bound of a one-step method of order 1 (Hairer, Norsett, Wanner,
# Solving ODEs I, Theorem II.3.4 with the local error h^2/2 max|y''|):
#   |e(t)| <= h M2 / (2 L) (exp(L t) - 1),
# L = ||A||_inf the Lipschitz constant in the max norm, M2 = max ||y''||_inf
# over the run, y'' = A (A y + b), taken from the native rows (1% margin for
# the maximum between samples, whose spacing is 1/3000 of the period).
k, c, mass, force, h = (float(v) for v in sys.argv[4:9])
A = [[0.0, 1.0], [-k / mass, -c / mass]]
b = [0.0, force / mass]
L = max(abs(A[0][0]) + abs(A[0][1]), abs(A[1][0]) + abs(A[1][1]))
def mul(M, y):
    return [M[0][0] * y[0] + M[0][1] * y[1], M[1][0] * y[0] + M[1][1] * y[1]]
M2 = 0.0
for a in native:
    y = [float(a["x"]), float(a["v"])]
    d = mul(A, y)
    d = [d[0] + b[0], d[1] + b[1]]
    M2 = max(M2, max(abs(v) for v in mul(A, d)))
M2 *= 1.01
worst = 0.0
for a, r in zip(native, host):
    t = float(a["time_s"])
    bound = h * M2 / (2 * L) * (math.exp(L * t) - 1) + 1e-9
    err = max(abs(float(a["x"]) - float(r["x"])), abs(float(a["v"]) - float(r["v"])))
    assert err <= bound, f"t = {t}: Euler's error {err} exceeds its bound {bound}"
    worst = max(worst, err)
# The host really integrated with its own Euler: its error is Euler's, O(h).
assert worst > 1e-2 * h * M2, f"{sys.argv[2]}: error {worst} is not an Euler run's"
print(f"{sys.argv[2]}: {len(host)} rows within Euler's bound (largest error {worst:.2e}, "
      f"bound at the end {h * M2 / (2 * L) * (math.exp(L * float(native[-1]['time_s'])) - 1):.2e})")
PY

spindle=$src/scenarios/spindle/spindle_ode.yaml
"$cadmus" run "$spindle" --offline --duration 1 --set torque_command=10 --set load_torque=1 \
  --record "$work/spindle_native.csv" > /dev/null
oscillator=$src/tests/fmi/plants/oscillator.yaml
"$cadmus" run "$oscillator" --offline --duration 1 --set force=2 --record "$work/oscillator_native.csv" > /dev/null
for v in 2 3; do
  "$cadmus" export-fmu "$spindle" -o "$work/spindle$v.fmu" --fmi "$v"
  unzip -q "$work/spindle$v.fmu" -d "$work/spindle$v"
  for interface in cs me; do
    "$host" "$work/spindle$v" "$v" "$interface" 0.001 1000 torque_command=10 load_torque=1 -- \
      theta omega speed_rpm motor_torque > "$work/spindle_${v}_$interface.csv"
    /usr/bin/python3 "$work/check.py" "$work/spindle_native.csv" "$work/spindle_${v}_$interface.csv" equal \
      theta omega speed_rpm motor_torque
  done
  python3 -c "import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); assert float(r[-1]['omega']) > 1.0" \
    "$work/spindle_${v}_me.csv"

  "$cadmus" export-fmu "$oscillator" -o "$work/oscillator$v.fmu" --fmi "$v"
  unzip -q "$work/oscillator$v.fmu" -d "$work/oscillator$v"
  "$host" "$work/oscillator$v" "$v" me 0.001 1000 force=2 -- x v position_mm > "$work/oscillator_${v}_rk4.csv"
  /usr/bin/python3 "$work/check.py" "$work/oscillator_native.csv" "$work/oscillator_${v}_rk4.csv" equal \
    x v position_mm
  "$host" "$work/oscillator$v" "$v" me-euler 0.001 1000 force=2 -- x v > "$work/oscillator_${v}_euler.csv"
  /usr/bin/python3 "$work/check.py" "$work/oscillator_native.csv" "$work/oscillator_${v}_euler.csv" \
    euler 4 0.5 1 2 0.001

  cnc=$src/scenarios/cnc/cnc_axis_x_backlash.yaml
  "$cadmus" export-fmu "$cnc" -o "$work/cnc$v.fmu" --fmi "$v" 2> "$work/cnc_export.err" > /dev/null
  grep -q "Co-Simulation only, no Model Exchange: model 'screw' is called by the derivatives" \
    "$work/cnc_export.err" || { cat "$work/cnc_export.err"; exit 1; }
  unzip -q "$work/cnc$v.fmu" -d "$work/cnc$v"
  if "$host" "$work/cnc$v" "$v" me 0.001 10 -- position 2> "$work/cnc_me.err" > /dev/null; then
    echo "the host ran Model Exchange on an FMU that does not offer it"; exit 1
  fi
  grep -q "the FMU does not offer: me" "$work/cnc_me.err" || { cat "$work/cnc_me.err"; exit 1; }
  echo "cnc$v: Co-Simulation only, as export-fmu said"
done
