"""Independent reference for the three CNC feed axes (SPEC section 6, thesis
eqs. 6.1-6.3 and 6.13, Table 6.1), written from those equations:

    d = h_s theta / (2 pi) - x,   F_s = dead-zone law on d (play D, stiffness k)
    J theta'' = T_m - h_s/(2 pi eta) F_s - (b |theta'|^(2/3) + T_f) sgn(theta')
    m x''     = F_s - F_cut - F_f sgn(x')          (- m g on z: the headstock)

sgn is set-valued at zero speed (Filippov): a body at rest whose load is
within its dry friction stays at rest, which is what a fixed-step solver's
chatter about zero speed tends to as the step shrinks. Backlash 20 um and
stiffness 1e7 N/m as in scenarios/cnc/cnc_3axis_backlash.yaml (the source
gives none). F_cut = 0. States per axis: screw angle, screw speed, table
position, table speed.
"""
import collections
import math

import numpy as np

from piecewise_dop853 import RTOL, integrate_piecewise

LEAD, EFFICIENCY, VISCOUS, G = 0.010, 0.95, 0.0005, 9.80665
TRAVEL = LEAD / (2 * math.pi)
BACKLASH, STIFFNESS = 20e-6, 1e7
AXES = "xyz"
# Table 6.1: mass, guideway dry friction, screw+rotor inertia, screw dry friction.
TABLE = {"x": (130.0, 200.0, 7.9941e-3, 1.1), "y": (331.97, 200.0, 16.4838e-3, 1.5),
         "z": (260.0, 200.0, 19.7446e-3, 2.1)}
ATOL = 1e-14  # m and rad: far below every error compared
# 0.1 ms, 1/200 of the fastest contact mode's period (x: 283 rad/s), so that
# no flank touched and left again inside one step goes unseen.
MAX_STEP = 1e-4

STATES = [f"{s}_{a}" for a in AXES for s in ("theta", "omega", "pos", "vel")]


def mesh_force(piece, d):
    if piece == "+":
        return STIFFNESS * (d - BACKLASH / 2)
    if piece == "-":
        return STIFFNESS * (d + BACKLASH / 2)
    return 0.0


def loads(axis, mode, torque, s):
    mass = TABLE[axis][0]
    force = mesh_force(mode["mesh"], TRAVEL * s[0] - s[2])
    weight = mass * G if axis == "z" else 0.0
    return torque - TRAVEL / EFFICIENCY * force, force - weight


def friction_levels(axis, w):
    _, ff, _, tf = TABLE[axis]
    return VISCOUS * abs(w) ** (2.0 / 3.0) + tf, ff


def axis_rates(axis, mode, torque, s):
    _, _, inertia, _ = TABLE[axis]
    mass = TABLE[axis][0]
    ls, lt = loads(axis, mode, torque, s)
    fs, ft = friction_levels(axis, s[1])
    out = []
    for regime, speed, load, level, inertia_or_mass in ((mode["screw"], s[1], ls, fs, inertia),
                                                        (mode["table"], s[3], lt, ft, mass)):
        if regime == "stuck":
            out += [0.0, 0.0]
        else:
            sign = 1.0 if regime == "+" else -1.0
            out += [speed, (load - sign * level) / inertia_or_mass]
    return out


def regime_at_rest(load, level):
    return "stuck" if abs(load) < level else ("+" if load > 0 else "-")


def mode_from_state(axis, torque, s):
    d = TRAVEL * s[0] - s[2]
    m = {"mesh": "+" if d > BACKLASH / 2 else ("-" if d < -BACKLASH / 2 else "gap")}
    ls, lt = loads(axis, dict(m, screw="+", table="+"), torque, s)
    fs, ft = friction_levels(axis, 0.0)
    m["screw"] = ("+" if s[1] > 0 else "-") if s[1] != 0 else regime_at_rest(ls, fs)
    m["table"] = ("+" if s[3] > 0 else "-") if s[3] != 0 else regime_at_rest(lt, ft)
    return m


def axis_guards(axis, mode, torque, base):
    out = []

    def sub(y):
        return y[base:base + 4]

    def set_piece(key, value):
        return lambda y: (dict(mode, **{key: value}), y)

    d = lambda t, y: TRAVEL * y[base] - y[base + 2]
    if mode["mesh"] == "gap":
        out.append((lambda t, y: d(t, y) - BACKLASH / 2, 1, set_piece("mesh", "+")))
        out.append((lambda t, y: d(t, y) + BACKLASH / 2, -1, set_piece("mesh", "-")))
    elif mode["mesh"] == "+":
        out.append((lambda t, y: d(t, y) - BACKLASH / 2, -1, set_piece("mesh", "gap")))
    else:
        out.append((lambda t, y: d(t, y) + BACKLASH / 2, 1, set_piece("mesh", "gap")))
    for key, k in (("screw", 0), ("table", 1)):
        i = base + 1 + 2 * k
        load = (lambda k: lambda y: loads(axis, mode, torque, sub(y))[k])(k)
        level = friction_levels(axis, 0.0)[k]

        def at_rest(y, key=key, i=i, load=load, level=level):
            y = np.array(y)
            y[i] = 0.0  # the speed's zero, exactly
            return dict(mode, **{key: regime_at_rest(load(y), level)}), y

        def slide(y, key=key, load=load):
            return dict(mode, **{key: "+" if load(y) > 0 else "-"}), y

        regime = mode[key]
        if regime == "+":
            out.append(((lambda i: lambda t, y: y[i])(i), -1, at_rest))
        elif regime == "-":
            out.append(((lambda i: lambda t, y: y[i])(i), 1, at_rest))
        else:
            out.append(((lambda load, level: lambda t, y: load(y) - level)(load, level), 1, slide))
            out.append(((lambda load, level: lambda t, y: load(y) + level)(load, level), -1, slide))
    return out


def simulate(schedule, duration, period=1e-3, initial=None, rtol=RTOL, max_step=MAX_STEP):
    """schedule: [(t, {"torque_x": ..})], applied from the first period
    starting at or after t; initial: {state name: value}, the rest zero.
    Rows (t, 12 states) at every sampling instant, and the switch count."""
    inputs = {f"torque_{a}": 0.0 for a in AXES}
    y = np.array([(initial or {}).get(n, 0.0) for n in STATES])
    rows = [(0.0, *y)]
    switches = collections.Counter()
    pending = sorted(schedule, key=lambda e: e[0])
    for k in range(round(duration / period)):
        t0, t1 = k * period, (k + 1) * period
        while pending and pending[0][0] <= t0 + 1e-12:
            inputs.update(pending.pop(0)[1])
        torque = {a: inputs[f"torque_{a}"] for a in AXES}
        modes = {a: mode_from_state(a, torque[a], y[4 * i:4 * i + 4]) for i, a in enumerate(AXES)}
        y, _, n = integrate_piecewise(
            lambda t, yy, ms: sum((axis_rates(a, ms[a], torque[a], yy[4 * i:4 * i + 4])
                                   for i, a in enumerate(AXES)), []),
            lambda ms: sum((lift(ms, a, axis_guards(a, ms[a], torque[a], 4 * i))
                            for i, a in enumerate(AXES)), []),
            t0, t1, y, modes, ATOL, max_step, rtol)
        switches += n
        rows.append((t1, *y))
    return rows, switches


def lift(modes, axis, guards):
    def wrap(transition):
        def f(y):
            m, y = transition(y)
            return dict(modes, **{axis: m}), y
        return f
    return [(g, d, wrap(tr)) for g, d, tr in guards]
