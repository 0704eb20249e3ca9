#!/usr/bin/env bash
# An exported plant in another host: `cadmus export-fmu` writes the spindle
# plant as FMI 2.0 and 3.0 FMUs, `unzip` unpacks them, the independent plain-C
# host (tests/fmi/host/fmi_host.c) runs each through Co-Simulation and Model
# Exchange, and every row must equal the same plant run natively by
# `cadmus run --offline` to rounding.
# Usage: export_in_host.sh CADMUS FMI_HOST SOURCE_DIR WORK_DIR
set -euo pipefail
cadmus=$1 host=$2 src=$3 work=$4
plant=$src/scenarios/spindle/spindle_ode.yaml
rm -rf "$work"
mkdir -p "$work"
export CADMUS_CACHE_DIR=$work/plant-cache
"$cadmus" run "$plant" --offline --duration 1 --set torque_command=10 --set load_torque=1 \
  --record "$work/native.csv" > /dev/null
for v in 2 3; do
  "$cadmus" export-fmu "$plant" -o "$work/spindle$v.fmu" --fmi "$v"
  unzip -q "$work/spindle$v.fmu" -d "$work/spindle$v"
  for interface in cs me; do
    "$host" "$work/spindle$v" "$v" "$interface" 0.001 1000 torque_command=10 load_torque=1 -- \
      theta omega speed_rpm motor_torque > "$work/host_${v}_$interface.csv"
    /usr/bin/python3 - "$work/native.csv" "$work/host_${v}_$interface.csv" <<'PY'
import csv
import sys

native = list(csv.DictReader(open(sys.argv[1])))
host = list(csv.DictReader(open(sys.argv[2])))
assert len(native) == len(host) == 1001, (len(native), len(host))
worst = 0.0
for a, b in zip(native, host):
    assert abs(float(a["time_s"]) - float(b["time"])) < 1e-9, (a["time_s"], b["time"])
    for name in ("theta", "omega", "speed_rpm", "motor_torque"):
        x, y = float(a[name]), float(b[name])
        worst = max(worst, abs(x - y) / max(1.0, abs(x)))
assert worst < 1e-12, f"{sys.argv[2]}: largest relative difference {worst}"
assert float(host[-1]["omega"]) > 1.0, "the plant moved"
print(f"{sys.argv[2]}: {len(host)} rows equal to the native run (largest difference {worst:.1e})")
PY
  done
done
