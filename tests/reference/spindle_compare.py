#!/usr/bin/python3
"""Compares the spindle plant's two forms (RK4 ODE, ZOH difference equations)
with the scipy DOP853 reference, sample by sample, and checks each difference
against a bound derived from the method (see docs/validation.md).

Usage: spindle_compare.py REFERENCE.csv ODE.csv CCDE.csv
Prints a markdown table of RMS and maximum differences; exit 1 if a bound fails.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from piecewise_dop853 import stats  # noqa: E402

H, J, B, RTOL = 1e-3, 0.07, 0.008, 1e-10
EPS = 2.0 ** -52


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return ([float(r["time_s"]) for r in rows], [float(r["theta"]) for r in rows],
            [float(r["omega"]) for r in rows])


def main():
    t_ref, th_ref, w_ref = columns(sys.argv[1])
    forms = {"RK4 ODE": columns(sys.argv[2]), "ZOH CCDE": columns(sys.argv[3])}
    n = len(t_ref) - 1
    duration = t_ref[-1]
    w_max, th_max = max(abs(w) for w in w_ref), max(abs(t) for t in th_ref)
    a = math.exp(-B / J * H)  # the speed pole

    # The reference's own error: rtol per sample, forgotten with the plant's
    # time constant J/b, so at most rtol w_max (1 + T b/J); theta integrates it.
    ref_w = RTOL * w_max * (1 + duration * B / J)
    ref_th = ref_w * duration
    # RK4's truncation on this linear, input-held plant is (h b/J)^5/120 per
    # step relative, about 1e-22: rounding (a few eps per step) dominates.
    rk4_w = ref_w + 8 * EPS * w_max * math.sqrt(n)
    rk4_th = ref_th + 8 * EPS * th_max * math.sqrt(n)
    # The CCDE's coefficients are rounded once: the speed pole's rounding
    # gains 1/(1 - a); the position's double pole near z = 1 moves by up to
    # (ulp(2) + ulp(1))/2/(1 - a), a drift that grows with k theta.
    ccde_w = ref_w + EPS * w_max / (1 - a)
    ccde_th = ref_th + th_max * n * (1.5 * EPS) / (1 - a)
    bounds = {"RK4 ODE": (rk4_w, rk4_th), "ZOH CCDE": (ccde_w, ccde_th)}

    failed = False
    print("| form | RMS speed diff [rad/s] | max speed diff [rad/s] | bound | "
          "RMS angle diff [rad] | max angle diff [rad] | bound |")
    print("|---|---|---|---|---|---|---|")
    for name, (t, th, w) in forms.items():
        if len(t) != len(t_ref) or any(abs(x - y) > 1e-9 for x, y in zip(t, t_ref)):
            print(f"{name}: sample times differ from the reference")
            return 1
        rms_w, max_w = stats(w, w_ref)
        rms_th, max_th = stats(th, th_ref)
        bw, bth = bounds[name]
        print(f"| {name} vs scipy DOP853 | {rms_w:.3e} | {max_w:.3e} | {bw:.1e} | "
              f"{rms_th:.3e} | {max_th:.3e} | {bth:.1e} |")
        failed |= max_w > bw or max_th > bth
    rms_w, max_w = stats(forms["RK4 ODE"][2], forms["ZOH CCDE"][2])
    rms_th, max_th = stats(forms["RK4 ODE"][1], forms["ZOH CCDE"][1])
    bw, bth = rk4_w + ccde_w, rk4_th + ccde_th
    print(f"| RK4 ODE vs ZOH CCDE | {rms_w:.3e} | {max_w:.3e} | {bw:.1e} | "
          f"{rms_th:.3e} | {max_th:.3e} | {bth:.1e} |")
    failed |= max_w > bw or max_th > bth
    print(f"\n{n} samples over {duration} s; final speed {w_ref[-1]:.6f} rad/s, "
          f"angle {th_ref[-1]:.6f} rad")
    if failed:
        print("FAILED: a difference exceeds its bound")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
