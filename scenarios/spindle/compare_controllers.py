#!/usr/bin/python3
"""The spindle controllers' comparison table (scenarios/spindle/README.md).

Reads the recordings (CSV, columns by header name) of the spindle scenarios and
prints one Markdown row per controller. The speed reference is the controllers'
ramp r(t) = min(100 t, 1200 rpm), recomputed here from time_s.

usage: compare_controllers.py [--json FILE] NAME=RECORDING.csv ...
"""
import csv
import json
import math
import sys

RPM = 2 * math.pi / 60
RAMP_SLOPE = 100.0                  # rad/s^2
RAMP_FINAL = 1200 * RPM             # rad/s
RAMP_END = RAMP_FINAL / RAMP_SLOPE  # 1.2566 s
DISTURBANCE_START = 8.0             # s
COUNT_SPEED = 2 * math.pi / (4096 * 0.001)  # one encoder count per 1 ms period [rad/s]
SETTLE_BAND = COUNT_SPEED / RPM     # 14.6 rpm: the encoder's speed resolution
# settling_s: from the end of the ramp until |error| stays within SETTLE_BAND.
# Windows (start, end) in s; the steady window leaves the settling out.
WINDOWS = {"ramp": (0.0, RAMP_END), "steady": (3.0, DISTURBANCE_START),
           "disturbance": (DISTURBANCE_START, 12.0)}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    for column in ("time_s", "omega", "motor_torque"):
        if column not in rows[0]:
            sys.exit(f"{path}: no column '{column}'")
    t = [float(r["time_s"]) for r in rows]
    w = [float(r["omega"]) for r in rows]
    torque = [float(r["motor_torque"]) for r in rows]
    return t, w, torque


def reference(t):
    return min(RAMP_SLOPE * t, RAMP_FINAL)


def metrics(t, w, torque):
    error = [(reference(ti) - wi) / RPM for ti, wi in zip(t, w)]  # rpm
    out = {}
    for name, (start, end) in WINDOWS.items():
        e = [ei for ti, ei in zip(t, error) if start <= ti < end + 1e-9]
        out[f"{name}_rms_rpm"] = math.sqrt(sum(x * x for x in e) / len(e))
        out[f"{name}_max_rpm"] = max(abs(x) for x in e)
    # Settling: from the end of the ramp until |e| stays inside one count's speed
    # up to the disturbance.
    last_out = RAMP_END
    for ti, ei in zip(t, error):
        if RAMP_END <= ti < DISTURBANCE_START and abs(ei) > SETTLE_BAND:
            last_out = ti
    # Still leaving the band in the last 0.1 s before the load: it never settles.
    out["settling_s"] = None if last_out >= DISTURBANCE_START - 0.1 else last_out - RAMP_END
    out["peak_torque_nm"] = max(abs(x) for x in torque)
    out["final_rpm"] = w[-1] / RPM
    return out


def settling(m):
    return "never" if m["settling_s"] is None else f"{m['settling_s']:.3f}"


def main(argv):
    json_path = None
    if len(argv) >= 2 and argv[0] == "--json":
        json_path, argv = argv[1], argv[2:]
    if not argv:
        sys.exit(__doc__)
    table = {}
    for arg in argv:
        name, _, path = arg.partition("=")
        table[name] = metrics(*read(path))
    print("| controller | ramp RMS / max [rpm] | steady 3-8 s RMS / max [rpm] | settling [s] "
          "| disturbance 8-12 s RMS / max [rpm] | peak torque [N m] |")
    print("|---|---|---|---|---|---|")
    for name, m in table.items():
        print(f"| {name} | {m['ramp_rms_rpm']:.1f} / {m['ramp_max_rpm']:.1f} "
              f"| {m['steady_rms_rpm']:.1f} / {m['steady_max_rpm']:.1f} | {settling(m)} "
              f"| {m['disturbance_rms_rpm']:.1f} / {m['disturbance_max_rpm']:.1f} "
              f"| {m['peak_torque_nm']:.1f} |")
    if json_path:
        with open(json_path, "w") as f:
            json.dump(table, f, indent=1, sort_keys=True)


if __name__ == "__main__":
    main(sys.argv[1:])
