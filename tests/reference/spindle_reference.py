#!/usr/bin/python3
"""Independent reference for the spindle drive (thesis chapter 5): scipy's
DOP853 (rtol 1e-10) integrates J w' = T_m - T_d - b w, theta' = w over each
1 ms sample with the motor torque held, as the sampled plant holds it; T_m is
the envelope-A limit of the command (35 N m to 1500 rpm, constant power to
8000 rpm) taken at the sample's start.

Writes time_s,theta,omega at every sample instant.
Usage: spindle_reference.py OUT.csv [DURATION_S] [COMMAND_NM]
"""
import math
import sys

from scipy.integrate import solve_ivp

J, B, H = 0.07, 0.008, 1e-3
RPM = math.pi / 30.0
T_R, W_R, W_P = 35.0, 1500 * RPM, 8000 * RPM


def envelope(command, w):
    w = abs(w)
    limit = T_R if w <= W_R else (T_R * W_R / w if w <= W_P else 0.0)
    return math.copysign(limit, command) if abs(command) >= limit else command


def main():
    out = sys.argv[1]
    duration = float(sys.argv[2]) if len(sys.argv) > 2 else 20.0
    command = float(sys.argv[3]) if len(sys.argv) > 3 else 30.0
    steps = round(duration / H)
    theta, omega = 0.0, 0.0
    rows = [(0.0, theta, omega)]
    for k in range(steps):
        torque = envelope(command, omega)
        sol = solve_ivp(lambda t, x: [x[1], (torque - B * x[1]) / J], (k * H, (k + 1) * H),
                        [theta, omega], method="DOP853", rtol=1e-10, atol=1e-12)
        theta, omega = sol.y[0, -1], sol.y[1, -1]
        rows.append(((k + 1) * H, theta, omega))
    with open(out, "w") as f:
        f.write("time_s,theta,omega\n")
        for t, th, w in rows:
            f.write(f"{t!r},{th!r},{w!r}\n")


if __name__ == "__main__":
    main()
