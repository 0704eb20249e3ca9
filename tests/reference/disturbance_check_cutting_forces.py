#!/usr/bin/env python3
"""Independent check of the cutting-force files `cadmus cutting-forces` wrote.

Recomputes thesis eqs. 6.15-6.17 (thesis chapter 6) with numpy from the generator
script's settings, scales all three axes by one factor so that the peak
resultant over the record is F_max, and asserts that each file holds those
values to float32 rounding and that the files' own peak resultant is F_max.

usage: disturbance_check_cutting_forces.py DIR LOAD DURATION_S STEP_S
"""
import os
import sys

import numpy as np

PEAK_FORCE_N = {"light": 1000.0, "medium": 2500.0, "heavy": 4000.0}
C1, C2, C3 = 0.5, 0.4, 0.1          # eq. 6.15 weights; eq. 6.16: they sum to 1
EDGES = 4                           # N_c
SPINDLE_RPM = 150.0
PHASE_RAD = np.deg2rad(10.0)        # phi
Z_FRACTION = 0.1                    # z amplitude F_max / 10

# float32 keeps 24 significant bits: rounding a double moves it by at most
# 2^-24 of its magnitude. The C++ and numpy doubles (sin of the same argument,
# a few operations) differ by ~1e-15 relative, far below that; 1e-12 covers it.
FLOAT32_ROUNDING = 2.0 ** -24
DOUBLE_SLACK = 1e-12


def form(f_max, angle, eccentricity):
    """Eq. 6.15 with the eccentricity term already evaluated."""
    return f_max * (C1 + C2 * (np.sin(EDGES * angle) + 1) / 2 + C3 * (eccentricity + 1) / 2)


def expected(load, duration_s, step_s):
    assert abs(C1 + C2 + C3 - 1.0) < 1e-12 and all(0 <= c <= 1 for c in (C1, C2, C3))
    f_max = PEAK_FORCE_N[load]
    n = int(round(duration_s / step_s))
    t = np.arange(n, dtype=np.float64) * step_s
    angle = SPINDLE_RPM / 60.0 * 2.0 * np.pi * t            # w t
    fx = form(f_max, angle, np.sin(angle + PHASE_RAD))
    fy = form(f_max, angle, np.cos(angle + PHASE_RAD))       # quadrature with x
    fz = form(f_max * Z_FRACTION, angle, np.sin(angle + PHASE_RAD + np.pi / 2))
    scale = f_max / np.max(np.sqrt(fx ** 2 + fy ** 2 + fz ** 2))
    return f_max, scale * fx, scale * fy, scale * fz


def read(path, n):
    size = os.path.getsize(path)
    assert size == 4 * n, f"{path}: {size} bytes, expected {4 * n} ({n} float32 samples)"
    return np.fromfile(path, dtype="<f4").astype(np.float64)


def main():
    folder, load = sys.argv[1], sys.argv[2]
    duration_s, step_s = float(sys.argv[3]), float(sys.argv[4])
    f_max, *reference = expected(load, duration_s, step_s)
    files = [read(os.path.join(folder, f"{load}_{axis}.dat"), reference[0].size)
             for axis in ("Fx", "Fy", "Fz")]
    for axis, got, want in zip(("Fx", "Fy", "Fz"), files, reference):
        bound = (FLOAT32_ROUNDING + DOUBLE_SLACK) * np.abs(want)
        error = np.abs(got - want)
        worst = int(np.argmax(error / bound))
        assert np.all(error <= bound), (
            f"{axis}: sample {worst} is {got[worst]!r}, equations give {want[worst]!r}")
        print(f"{axis}: {got.size} samples agree to float32 rounding "
              f"(max |error| {error.max():.3e} N), range [{got.min():.3f}, {got.max():.3f}] N")
    peak = np.max(np.sqrt(files[0] ** 2 + files[1] ** 2 + files[2] ** 2))
    # Each component rounds by at most 2^-24 relative, so the resultant does too.
    assert abs(peak - f_max) <= (FLOAT32_ROUNDING + DOUBLE_SLACK) * f_max, (
        f"peak resultant {peak!r} N, expected {f_max} N")
    print(f"{load}: peak resultant {peak:.6f} N = F_max {f_max} N to float32 rounding")


if __name__ == "__main__":
    main()
