"""Independent reference for the antenna's two geared axes (thesis section 4.3,
docs/models/antenna.md "One geared axis" and "Elevation end stops"), written
from those equations:

    delta = theta_m - N theta,  tau = dead-zone law (play D, stiffness k at the motor)
    J1 theta_m'' = T_m - tau - F_1,     J2 theta'' = N tau + T_stop - F_2
    T_m = the command limited to 30 N m, the limit falling as 30 w_c/|w| above w_c
    F   = T_c sgn(w) + b w outside the band |w| <= eps = 1.5 h T_c / J (h the
          solver's step: the band is sized by the step of the run compared);
          inside it the shaft is stuck (no motion at all) while its load is
          below T_c, else it breaks away against T_c sgn(load)
          (karnopp_band.py)
    once per sampling period, from the state at its start: a shaft in its band
    with its load below T_c has its speed set to zero (listing B.3 decides
    this from the state at the start of the step).

The wind is run at zero strength (no torque): this checks the mechanics.
States per axis: motor angle, motor speed, antenna angle, antenna speed.
"""
import collections
import math

import numpy as np

import karnopp_band
from piecewise_dop853 import RTOL, integrate_piecewise

N = 0.150 / 0.005
K = 10.0                      # N m/rad at the motor
STOP_K = 2500.0               # N m/rad
LIMIT, CORNER = 30.0, 1200 * math.pi / 30
ATOL = 1e-13                  # rad and rad/s: far below every error compared
# 50 us, 1/250 of the contact mode's period (485 rad/s) and 1/500 of the
# elevation stop's (192 rad/s); with it the rtol 1e-10 and 1e-12 solutions agree
# to 1e-9 where without it a grazed flank could be missed by one of them.
MAX_STEP = 5e-5

# listing B.3's constants: (total inertia, b2, T_c1, T_c2).
TABLE = {"az": (0.00017, 0.0026, 0.1, 36.0), "el": (0.00015, 0.003, 0.1, 18.0)}


STATES = ["psi_m", "omega_psi_m", "psi", "omega_psi", "theta_m", "omega_theta_m", "theta",
          "omega_theta"]


class Axis:
    def __init__(self, name, backlash, band_step):
        total, b2, tc1, tc2 = TABLE[name]
        self.j1 = total / 2
        self.j2 = self.j1 * N * N
        self.b1, self.b2 = b2 * (N - 1) / N, b2
        self.tc1, self.tc2 = tc1, tc2
        self.eps1 = 1.5 * band_step * tc1 / self.j1
        self.eps2 = 1.5 * band_step * tc2 / self.j2
        self.half_gap = backlash / 2
        self.has_stop = name == "el"


# A mode per axis: envelope piece, saturation, mesh piece, stop piece, and
# each shaft's friction regime (slide+, slide-, stuck, break+, break-).
def limit_of(env, w):
    return LIMIT if env == "flat" else LIMIT * CORNER / abs(w)


def motor_torque(m, cmd, w):
    return math.copysign(limit_of(m["env"], w), cmd) if m["sat"] else cmd


def mesh_torque(m, ax, delta):
    if m["mesh"] == "+":
        return K * (delta - ax.half_gap)
    if m["mesh"] == "-":
        return K * (delta + ax.half_gap)
    return 0.0


def stop_torque(m, theta):
    if m["stop"] == "low":
        return -STOP_K * theta
    if m["stop"] == "high":
        return STOP_K * (math.pi - theta)
    return 0.0


def loads(m, ax, cmd, s):
    tau = mesh_torque(m, ax, s[0] - N * s[2])
    external = stop_torque(m, s[2]) if ax.has_stop else 0.0
    return motor_torque(m, cmd, s[1]) - tau, N * tau + external


def axis_rates(m, ax, cmd, s):
    lm, la = loads(m, ax, cmd, s)
    return (karnopp_band.rates(m["motor"], s[1], lm, ax.tc1, ax.tc1 + ax.b1 * abs(s[1]), ax.j1) +
            karnopp_band.rates(m["antenna"], s[3], la, ax.tc2, ax.tc2 + ax.b2 * abs(s[3]), ax.j2))


def mode_from_state(ax, cmd, s):
    m = {"env": "flat" if abs(s[1]) <= CORNER else "hyper"}
    m["sat"] = abs(cmd) >= limit_of(m["env"], s[1])
    delta = s[0] - N * s[2]
    m["mesh"] = "+" if delta > ax.half_gap else ("-" if delta < -ax.half_gap else "gap")
    m["stop"] = "low" if s[2] < 0 else ("high" if s[2] > math.pi else "in")
    lm, la = loads(m, ax, cmd, s)
    m["motor"] = karnopp_band.regime_from_state(s[1], lm, ax.eps1, ax.tc1)
    m["antenna"] = karnopp_band.regime_from_state(s[3], la, ax.eps2, ax.tc2)
    return m


def hold_if_stuck(ax, cmd, s):
    """Pre-solve, once per period: stuck shafts get exactly zero speed."""
    m = mode_from_state(ax, cmd, s)
    s = list(s)
    if m["motor"] == "stuck":
        s[1] = 0.0
    if m["antenna"] == "stuck":
        s[3] = 0.0
    return s


def axis_guards(m, ax, cmd, base):
    """(g, direction, new mode as a function of the state) for one axis whose
    states start at index `base` of the full state vector."""
    out = []

    def sub(y):
        return y[base:base + 4]

    def with_(key, value):
        return lambda y: (dict(m, **{key: value}), y)

    # Envelope: the corner speed, and the command meeting the falling limit.
    # Guards are signed (w - w_c, not |w| - w_c): a step that takes |w| down
    # and up again shows no sign change of |w| - w_c at its ends.
    w = base + 1
    if m["env"] == "flat":
        out.append((lambda t, y: y[w] - CORNER, 1, with_("env", "hyper")))
        out.append((lambda t, y: y[w] + CORNER, -1, with_("env", "hyper")))
    else:
        out.append((lambda t, y: abs(y[w]) - CORNER, -1, with_("env", "flat")))
    out.append((lambda t, y: abs(cmd) - limit_of(m["env"], y[base + 1]),
                -1 if m["sat"] else 1, with_("sat", not m["sat"])))
    # Mesh flanks.
    delta = lambda t, y: y[base] - N * y[base + 2]
    if m["mesh"] == "gap":
        out.append((lambda t, y: delta(t, y) - ax.half_gap, 1, with_("mesh", "+")))
        out.append((lambda t, y: delta(t, y) + ax.half_gap, -1, with_("mesh", "-")))
    elif m["mesh"] == "+":
        out.append((lambda t, y: delta(t, y) - ax.half_gap, -1, with_("mesh", "gap")))
    else:
        out.append((lambda t, y: delta(t, y) + ax.half_gap, 1, with_("mesh", "gap")))
    # Elevation end stops.
    if ax.has_stop:
        if m["stop"] == "in":
            out.append((lambda t, y: y[base + 2], -1, with_("stop", "low")))
            out.append((lambda t, y: y[base + 2] - math.pi, 1, with_("stop", "high")))
        elif m["stop"] == "low":
            out.append((lambda t, y: y[base + 2], 1, with_("stop", "in")))
        else:
            out.append((lambda t, y: y[base + 2] - math.pi, -1, with_("stop", "in")))
    # Friction regimes of the two shafts.
    for key, speed_index, load_index, eps, tc in (("motor", 1, 0, ax.eps1, ax.tc1),
                                                  ("antenna", 3, 1, ax.eps2, ax.tc2)):
        load = (lambda k: lambda y: loads(m, ax, cmd, sub(y))[k])(load_index)
        out.extend(karnopp_band.regime_guards(m, key, base + speed_index, load, eps, tc))
    return out


def simulate(schedule, duration, period, band_step, initial=None, backlash=70e-6, rtol=RTOL,
             max_step=MAX_STEP):
    """schedule: [(t, {"torque_az": .., "torque_el": ..})], applied from the
    first period starting at or after t; band_step: the solver step h of
    the run compared, which sizes the zero-speed bands; initial: {state
    name: value}, the rest zero. Returns rows (t, 8 states) at every sampling instant and the
    number of switches."""
    axes = {"az": Axis("az", backlash, band_step), "el": Axis("el", backlash, band_step)}
    inputs = {"torque_az": 0.0, "torque_el": 0.0}
    y = np.array([(initial or {}).get(n, 0.0) for n in STATES])
    rows = [(0.0, *y)]
    switches = collections.Counter()
    pending = sorted(schedule, key=lambda e: e[0])
    steps = round(duration / period)
    for k in range(steps):
        t0, t1 = k * period, (k + 1) * period
        while pending and pending[0][0] <= t0 + 1e-12:
            inputs.update(pending.pop(0)[1])
        cmds = {"az": inputs["torque_az"], "el": inputs["torque_el"]}
        y[0:4] = hold_if_stuck(axes["az"], cmds["az"], y[0:4])
        y[4:8] = hold_if_stuck(axes["el"], cmds["el"], y[4:8])
        modes = {a: mode_from_state(axes[a], cmds[a], y[b:b + 4]) for a, b in (("az", 0), ("el", 4))}
        y, modes, n = integrate_piecewise(
            lambda t, yy, ms: axis_rates(ms["az"], axes["az"], cmds["az"], yy[0:4]) +
            axis_rates(ms["el"], axes["el"], cmds["el"], yy[4:8]),
            lambda ms: with_axis(ms, "az", axis_guards(ms["az"], axes["az"], cmds["az"], 0)) +
            with_axis(ms, "el", axis_guards(ms["el"], axes["el"], cmds["el"], 4)),
            t0, t1, y, modes, ATOL, max_step, rtol)
        switches += n
        rows.append((t1, *y))
    return rows, switches


def with_axis(modes, axis, guards):
    """Lifts one axis's transitions to the two-axis mode."""
    def lift(transition):
        def f(y):
            m, y = transition(y)
            return dict(modes, **{axis: m}), y
        return f
    return [(g, d, lift(tr)) for g, d, tr in guards]


