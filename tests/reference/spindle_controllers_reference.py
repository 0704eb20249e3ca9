#!/usr/bin/python3
"""The spindle scenarios' closed loops recomputed independently of Cadmus, and the
comparison table's numbers checked against them (scenarios/spindle/README.md).

The plant is the exact zero-order-hold solution of J w' = T - b w - T_d (Cadmus
integrates it with RK4, whose error per 1 ms step is about (b T / J)^5 / 120 = 1e-22
relative: the trajectories agree to rounding). The encoder is floor(theta 4096 / 2 pi)
differenced per step, the torque register round-to-nearest of T x 512/35 + 512, the
controllers the C programs' laws written again from their comments. Then the metrics of
compare_controllers.py are taken of both and compared, and the table's claims are
checked against bounds derived from the encoder's resolution.

usage: spindle_controllers_reference.py NAME=RECORDING.csv ...  (NAME: pid, pid_ccde,
       sliding_mode, hysteresis, fuzzy)
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "spindle"))
import compare_controllers as table  # noqa: E402

J, B, T = 0.07, 0.008, 0.001
RPM = 2 * math.pi / 60
TORQUE_COUNT = 35.0 / 512
TORQUE_MAX, TORQUE_MIN = 511 * TORQUE_COUNT, -35.0
COUNTS_PER_RAD = 4096 / (2 * math.pi)
SPEED_COUNT = 2 * math.pi / (4096 * T)
STEPS = 12000
RATED_SPEED = 1500 * RPM  # below it envelope A gives the full 35 N m


def reference(k):
    return min(100.0 * T * k, 1200 * RPM)


def load(k):
    return 10.0 if k >= 8000 and (k - 8000) % 50 < 25 else 0.0


def pi_law():
    state = {"i": 0.0}

    def law(k, y):
        e = reference(k) - y
        i_new = state["i"] + 20.0 * T * e
        u_new = 2.0 * e + i_new
        if not ((u_new > TORQUE_MAX and e > 0) or (u_new < TORQUE_MIN and e < 0)):
            state["i"] = i_new
        return min(max(2.0 * e + state["i"], TORQUE_MIN), TORQUE_MAX)
    return law


def sliding_mode_law():
    state = {"z": 0.0}
    phi, k_switch, lam = 3 * SPEED_COUNT, 20.0, 10.0

    def law(k, y):
        r = reference(k)
        slope = (reference(k + 1) - r) / T
        e = r - y
        z = state["z"] + e * T
        s = e + lam * z
        u = J * (slope + lam * e) + B * y + k_switch * min(max(s / phi, -1.0), 1.0)
        limited = min(max(u, TORQUE_MIN), TORQUE_MAX)
        if limited == u or (u > limited) != (e > 0):
            state["z"] = z
        return limited
    return law


def hysteresis_law():
    state = {"u": 0.0}

    def law(k, y):
        e = reference(k) - y
        if e > 2 * SPEED_COUNT:
            state["u"] = TORQUE_MAX
        elif e < -2 * SPEED_COUNT:
            state["u"] = TORQUE_MIN
        return state["u"]
    return law


def fuzzy_law():
    """The incremental fuzzy PI as scenarios/spindle/README.md states it: error and its
    change in counts, scaled by GE = 100 counts and GCE = 2 counts a period and clipped
    to [-1, 1]; five triangles of half-width 0.5 at -1, -0.5, 0, 0.5, 1 on each; rule
    output label = e label + ce label limited to +-2; product AND; weighted mean of the
    singletons; torque change GU = 5 N m per rad/s x GCE counts a period."""
    peaks = (-1.0, -0.5, 0.0, 0.5, 1.0)
    gce = 2.0
    gu = 5.0 * gce * SPEED_COUNT           # kp near zero = 5 N m per rad/s
    ge = gu / (100.0 * T * SPEED_COUNT)    # ki near zero = 100 N m per rad
    state = {"e": 0.0, "u": 0.0}

    def grades(x):
        x = min(max(x, -1.0), 1.0)
        return [max(0.0, 1.0 - abs(x - p) / 0.5) for p in peaks]

    def law(k, y):
        e = (reference(k) - y) / SPEED_COUNT
        ce = e - state["e"]
        state["e"] = e
        fired = [(ge_i * gc_j, 0.5 * min(max(i + j - 4, -2), 2))
                 for i, ge_i in enumerate(grades(e / ge))
                 for j, gc_j in enumerate(grades(ce / gce))]
        out = sum(w * v for w, v in fired) / sum(w for w, _ in fired)
        state["u"] = min(max(state["u"] + gu * out, TORQUE_MIN), TORQUE_MAX)
        return state["u"]
    return law


def simulate(law):
    a = math.exp(-B * T / J)
    t, w_out, torque_out = [0.0], [0.0], [0.0]
    w = theta = 0.0
    y = 0.0
    for k in range(STEPS):
        u = law(k, y)
        raw = min(max(math.floor(u / TORQUE_COUNT + 512 + 0.5), 0), 1023)
        torque = (raw - 512) * TORQUE_COUNT
        if abs(w) > RATED_SPEED:
            sys.exit(f"step {k}: {w / RPM:.0f} rpm, beyond the flat part of envelope A")
        w_inf = (torque - load(k)) / B  # the speed this net torque would settle at
        theta_new = theta + w_inf * T + (w - w_inf) * (1 - a) * J / B
        w = w_inf + (w - w_inf) * a
        y = (math.floor(theta_new * COUNTS_PER_RAD) - math.floor(theta * COUNTS_PER_RAD)) * SPEED_COUNT
        theta = theta_new
        t.append((k + 1) * T)
        w_out.append(w)
        torque_out.append(torque)
    return t, w_out, torque_out


LAWS = {"pid": pi_law, "pid_ccde": pi_law, "sliding_mode": sliding_mode_law,
        "hysteresis": hysteresis_law, "fuzzy": fuzzy_law}
# The ODE plant and this script agree to rounding unless a floor() of the encoder lands
# within rounding of a bin edge; 1e-6 rpm is far above rounding and far below one count.
# The difference equation for theta has a double pole at z = 1, so its rounding grows
# with k^2 and can move a bin edge: one count more or less in one period moves the PI's
# torque by kp x 1.534 rad/s = 3.07 N m for 1 ms, the speed by 3.07 x T / J = 0.42 rpm.
AGREEMENT_RPM = {"pid": 1e-6, "sliding_mode": 1e-6, "hysteresis": 1e-6, "fuzzy": 1e-6,
                 "pid_ccde": 0.5}
COUNT_RPM = SPEED_COUNT / RPM  # 14.6 rpm: the encoder's speed resolution
# The speed one 25 ms, 10 N m pulse takes off an uncontrolled spindle: 10 x 0.025 / J.
OPEN_LOOP_DROP_RPM = 10 * 0.025 / J / RPM


def check_claims(m, failures):
    def claim(ok, text):
        if not ok:
            failures.append(text)
    for name in ("pid", "pid_ccde", "sliding_mode", "fuzzy"):
        if name in m:
            claim(m[name]["steady_max_rpm"] < COUNT_RPM,
                  f"{name}: steady error {m[name]['steady_max_rpm']:.2f} rpm above one count")
            claim(m[name]["disturbance_max_rpm"] < OPEN_LOOP_DROP_RPM,
                  f"{name}: disturbance error no better than an open loop's drop")
    if "sliding_mode" in m:
        claim(m["sliding_mode"]["ramp_max_rpm"] < COUNT_RPM, "sliding mode leaves the ramp by a count")
        claim(m["sliding_mode"]["peak_torque_nm"] < 35.0, "sliding mode reached the torque limit")
    if "sliding_mode" in m and "pid" in m:
        claim(m["sliding_mode"]["disturbance_rms_rpm"] < m["pid"]["disturbance_rms_rpm"],
              "sliding mode does not reject the cutting load better than PI")
    if "hysteresis" in m:
        claim(m["hysteresis"]["peak_torque_nm"] >= 34.9, "the relay did not switch to full torque")
        claim(m["hysteresis"]["steady_max_rpm"] < 4 * COUNT_RPM,
              "hysteresis ripple beyond its band of 2 counts plus 2 counts of delay")


def check_score(name, csv_path, failures):
    """The run's own score (--score-json beside the recording) against the recording."""
    score_path = csv_path[:-len(".csv")] + ".score.json"
    if not os.path.exists(score_path):
        failures.append(f"{name}: no score file {score_path}")
        return
    with open(score_path) as f:
        score = json.load(f)
    t, w, torque = table.read(csv_path)
    rpm = [x / RPM for x in w]

    def window(start, end=math.inf):
        return [v for ti, v in zip(t, rpm) if start <= ti <= end + 1e-9]
    want = {"speed_min_steady": min(window(3, 8)), "speed_max_steady": max(window(3, 8)),
            "speed_min_cutting": min(window(8)), "speed_max_cutting": max(window(8)),
            "peak_torque": max(abs(x) for x in torque)}
    for key, value in want.items():
        # The CSV prints 17 significant digits: the same doubles.
        if key not in score or abs(score[key] - value) > 1e-9 * max(1.0, abs(value)):
            failures.append(f"{name}: score {key} is {score.get(key)}, the recording gives {value}")


def main(argv):
    failures, measured = [], {}
    for arg in argv:
        name, _, path = arg.partition("=")
        if name not in LAWS:
            sys.exit(f"unknown controller '{name}'; one of {', '.join(LAWS)}")
        got = table.metrics(*table.read(path))
        want = table.metrics(*simulate(LAWS[name]()))
        measured[name] = got
        check_score(name, path, failures)
        for key, value in want.items():
            if (got[key] is None) != (value is None):
                failures.append(f"{name}: {key} is {got[key]} in {path}, {value} recomputed")
            elif value is not None and abs(got[key] - value) > AGREEMENT_RPM[name]:
                failures.append(f"{name}: {key} is {got[key]:.9g} in {path}, {value:.9g} recomputed")
        print(f"{name}: " + ", ".join(f"{k} {v:.4g}" if v is not None else f"{k} never"
                                      for k, v in sorted(got.items())))
    check_claims(measured, failures)
    for f in failures:
        print("FAIL " + f)
    if failures:
        sys.exit(1)
    print("spindle controllers: the recordings agree with the independent loops")


if __name__ == "__main__":
    main(sys.argv[1:])
