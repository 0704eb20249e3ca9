#!/usr/bin/python3
"""Checks a recorded run of scenarios/cnc/scenario_part_heavy.yaml (backlash on) against
references that do not come from Cadmus:

1. The references x_ref, y_ref, z_ref against this file's own reading of
   sample_part.ngc: the path (lines, and arcs from their centre and sweep) and the
   trapezoidal feed profile, from the closed forms of docs/models/trajectory.md.
   The row at time t carries the path at t. Tolerance 1e-9 m: both sides evaluate
   the same closed forms in double precision (a few 1e-15 m apart); the CSV
   prints 17 digits.
2. The result: RMS and max |error| per axis of the table and the motor against the
   reference figures in cnc_reference_heavy.json (the README's table), within 3 %
   (RMS) and 5 % (max). The run is deterministic in lockstep: the same build gives
   the same figures exactly; the margin allows another compiler's rounding (libm's
   pow, FMA contraction) to move stick/slip decisions by a step.

  cnc_check_run.py RUN.csv sample_part.ngc cnc_reference_heavy.json
"""
import json
import math
import re
import sys

import numpy as np

ACCELERATION = 0.5  # m/s^2, the scenario's default
RAPID = 0.1         # m/s


def read_moves(path):
    """(kind, start, end, centre, speed) per move, in metres and m/s."""
    pos = np.zeros(3)
    mode, feed, moves = None, None, []
    for raw in open(path):
        line = re.sub(r"\(.*?\)", "", raw.split(";")[0]).upper()
        words = dict((m[0], float(m[1])) for m in re.findall(r"([A-Z])\s*([-+]?[0-9.]+)", line))
        for g in re.findall(r"G\s*([0-9]+)", line):
            if int(g) <= 3:
                mode = int(g)
        if "F" in words:
            feed = words["F"] / 60000.0
        if not any(k in words for k in "XYZIJ"):
            continue
        end = pos.copy()
        for i, k in enumerate("XYZ"):
            if k in words:
                end[i] = words[k] / 1000.0
        centre = pos[:2] + np.array([words.get("I", 0.0), words.get("J", 0.0)]) / 1000.0
        if mode >= 2 or np.any(end != pos):
            moves.append((mode, pos.copy(), end, centre, RAPID if mode == 0 else feed))
        pos = end
    return moves


def geometry(move):
    """Length and point(s) of one move."""
    mode, start, end, centre, _ = move
    if mode <= 1:
        length = float(np.linalg.norm(end - start))
        return length, lambda s: start + (end - start) * (s / length)
    r = math.hypot(*(start[:2] - centre))
    a0 = math.atan2(start[1] - centre[1], start[0] - centre[0])
    a1 = math.atan2(end[1] - centre[1], end[0] - centre[0])
    ccw = (a1 - a0) % (2 * math.pi) or 2 * math.pi
    sweep = ccw if mode == 3 else -(((a0 - a1) % (2 * math.pi)) or 2 * math.pi)
    return r * abs(sweep), lambda s: np.array(
        [centre[0] + r * math.cos(a0 + sweep * s / (r * abs(sweep))),
         centre[1] + r * math.sin(a0 + sweep * s / (r * abs(sweep))), start[2]])


def trapezoid(length, speed):
    peak = min(speed, math.sqrt(length * ACCELERATION))
    ramp = peak / ACCELERATION
    cruise = max(0.0, (length - peak * ramp) / peak)
    total = 2 * ramp + cruise

    def distance(t):
        if t < ramp:
            return 0.5 * ACCELERATION * t * t
        if t <= ramp + cruise:
            return 0.5 * peak * ramp + peak * (t - ramp)
        return length - 0.5 * ACCELERATION * (total - t) ** 2
    return total, distance


def reference_path(moves, times):
    plans, start = [], 0.0
    for m in moves:
        length, point = geometry(m)
        total, distance = trapezoid(length, m[4])
        plans.append((start, total, length, point, distance))
        start += total
    out = np.zeros((len(times), 3))
    for i, t in enumerate(times):
        current = None
        for p in plans:
            if t >= p[0]:
                current = p
        if current is None:
            continue
        t0, total, length, point, distance = current
        out[i] = point(min(length, distance(min(t - t0, total))))
    return out


def main():
    csv, ngc, reference = sys.argv[1:4]
    d = np.genfromtxt(csv, delimiter=",", names=True)
    failures = []

    path = reference_path(read_moves(ngc), d["time_s"])
    for i, a in enumerate("xyz"):
        worst = float(np.max(np.abs(d[f"{a}_ref"] - path[:, i])))
        print(f"{a}_ref against the independent path: max difference {worst:.3g} m")
        if worst > 1e-9:
            failures.append(f"{a}_ref differs from the path by {worst} m")

    expected = json.load(open(reference))
    for key, want in expected.items():
        e = d[("error_" if key.startswith("table") else "motor_error_") + key[-1]] * 1e6
        got = {"rms": float(np.sqrt(np.mean(e * e))), "max": float(np.max(np.abs(e)))}
        for stat, tolerance in (("rms", 0.03), ("max", 0.05)):
            ok = abs(got[stat] - want[stat]) <= tolerance * want[stat]
            print(f"{key} {stat}: {got[stat]:.3f} um (reference {want[stat]:.3f})"
                  f"{'' if ok else '  <-- outside ' + str(int(tolerance * 100)) + ' %'}")
            if not ok:
                failures.append(f"{key} {stat} {got[stat]} against {want[stat]}")

    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
