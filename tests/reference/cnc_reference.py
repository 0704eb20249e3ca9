"""Independent reference for the CNC feed axes (thesis eqs.
6.1-6.18, Table 6.1; scenarios/cnc/README.md, docs/models/friction.md,
motors.md and disturbances.md), written from those equations, for the four
plant files of scenarios/cnc/:

    d = h_s theta / (2 pi) - x,   F_s = dead-zone law on d (play D, stiffness k)
    J theta'' = T_m - h_s/(2 pi eta) F_s - F_screw          (6.2)
    m x''     = F_s + F_d - F_table    (- m g on z: the headstock, 6.10)   (6.1)

and, without backlash (the rigid axis, eqs. 6.5-6.7), one body at the screw:
J_eq theta'' = T_m + h_s/(2 pi eta) F_d - F_eq, J_eq = J + h_s^2 m/(4 pi^2 eta),
T_f,eq = h_s F_f/(2 pi eta) + T_f.

Friction on each body (eq. 3.28 with Karnopp's band, docs/models/friction.md):
outside the band |v| <= eps it is (b |v|^(2/3) + F_c) sgn(v); inside it the
body is stuck (no motion at all) while its load is below F_c, else it breaks
away against F_c sgn(load). Once per sampling period, from the state at its
start, a body in its band with its load below F_c has its speed set to zero.
With eps = 0 (cnc_3axis_backlash.yaml, whose friction is sgn with sgn(0) = 0)
this is the Filippov solution: a body at rest stays at rest while its load
is within its dry friction, which is what a fixed-step solver's chatter
about zero speed tends to as the step shrinks.

Held over each sampling period, from the state at its start (as the plant
files' pre_solve decides them): T_m, the command limited by envelope B
(eq. 6.14: T_r + m_T |w| below w_r, P_r/|w| above, P_r = (T_r + m_T w_r) w_r)
where the plant has a motor model, else the command itself; F_d, the force on
the table: 0, -F_cut (the single-axis plants' disturbance), or eq. 6.18's
-F* sgn(v) when sgn(v) sgn(v*) = 1, else 0 (cnc_3axis.yaml).
"""
import collections
import math

import numpy as np

import karnopp_band
from piecewise_dop853 import RTOL, integrate_piecewise

LEAD, EFFICIENCY, VISCOUS, G = 0.010, 0.95, 0.0005, 9.80665
TRAVEL = LEAD / (2 * math.pi)
BACKLASH = 20e-6
RATED_SPEED = 209.44
# Table 6.1: mass, guideway dry friction, screw+rotor inertia, screw dry friction.
TABLE = {"x": (130.0, 200.0, 7.9941e-3, 1.1), "y": (331.97, 200.0, 16.4838e-3, 1.5),
         "z": (260.0, 200.0, 19.7446e-3, 2.1)}
# Table 6.1: stall torque T_r, torque slope m_T.
MOTOR = {"x": (12.0, -0.00955), "y": (22.0, -0.01910), "z": (30.0, -0.04297)}
ATOL = 1e-14  # m and rad: far below every error compared
# The step cap: 1/200 of the fastest contact mode's period (x: 283 rad/s at
# k = 1e7 N/m, 890 rad/s at 1e8 N/m), so that no flank touched and left
# again inside one step goes unseen.
MAX_STEP = 1e-4

Body = collections.namedtuple("Body", "name speed inertia level viscous band")


class Plant:
    """One plant file's equations: which axes, the contact, the bands, the
    motor model and the force on the table."""

    def __init__(self, axes, stiffness, screw_band, table_band, envelope, cut, rigid=False,
                 settled=False):
        self.axes, self.stiffness, self.envelope, self.cut = axes, stiffness, envelope, cut
        self.rigid, self.settled = rigid, settled
        self.bodies = {a: self._bodies(a, screw_band, table_band) for a in axes}
        self.size = 2 if rigid else 4
        names = ("theta", "omega") if rigid else ("theta", "omega", "pos", "vel")
        if len(axes) == 1:
            names = ("theta", "omega") if rigid else ("theta", "omega", "position", "speed")
            self.states = list(names)
            self.inputs = {axes: ("torque_command", "cutting_force", None)}
        else:
            self.states = [f"{s}_{a}" for a in axes for s in names]
            self.inputs = {a: (f"torque_{a}", f"fcut_{a}" if cut == "feed" else None,
                               f"vref_{a}" if cut == "feed" else None) for a in axes}
        # The contact mode's frequency grows as sqrt(k).
        self.max_step = MAX_STEP * math.sqrt(1e7 / stiffness) if stiffness else MAX_STEP

    def _bodies(self, axis, screw_band, table_band):
        mass, ff, inertia, tf = TABLE[axis]
        if self.rigid:
            inertia_eq = inertia + TRAVEL ** 2 * mass / EFFICIENCY
            level_eq = TRAVEL * ff / EFFICIENCY + tf
            return [Body("screw", 1, inertia_eq, level_eq, VISCOUS, screw_band)]
        return [Body("screw", 1, inertia, tf, VISCOUS, screw_band),
                Body("table", 3, mass, ff, 0.0, table_band)]


PLANTS = {
    "cnc_3axis_backlash": Plant("xyz", 1e7, 0.0, 0.0, envelope=False, cut="none"),
    "cnc_3axis": Plant("xyz", 1e8, 1e-3, 1e-5, envelope=True, cut="feed", settled=True),
    "cnc_axis_x_backlash": Plant("x", 1e8, 1e-3, 1e-5, envelope=True, cut="raw"),
    "cnc_axis_x_rigid": Plant("x", None, 1e-3, None, envelope=True, cut="raw", rigid=True),
}


def envelope_b(axis, command, w):
    """Eq. 6.14 with the saturation of eq. 3.23 (sign of the command)."""
    stall, slope = MOTOR[axis]
    rated_power = (stall + slope * RATED_SPEED) * RATED_SPEED
    limit = stall + slope * abs(w) if abs(w) < RATED_SPEED else rated_power / abs(w)
    return math.copysign(limit, command) if abs(command) >= limit else command


def sgn(v):
    return int(v > 0) - int(v < 0)


def held_values(plant, axis, inputs, s):
    """T_m and F_d (the force on the table) for one period."""
    torque_name, force_name, vref_name = plant.inputs[axis]
    command = inputs.get(torque_name, 0.0)
    torque = envelope_b(axis, command, s[1]) if plant.envelope else command
    if plant.cut == "raw":
        cut = -inputs.get(force_name, 0.0)
    elif plant.cut == "feed":
        speed = s[1] * TRAVEL if plant.rigid else s[3]
        on = sgn(speed) * sgn(inputs.get(vref_name, 0.0)) == 1
        cut = -inputs.get(force_name, 0.0) * sgn(speed) if on else 0.0
    else:
        cut = 0.0
    return torque, cut


def mesh_force(plant, piece, d):
    if piece == "+":
        return plant.stiffness * (d - BACKLASH / 2)
    if piece == "-":
        return plant.stiffness * (d + BACKLASH / 2)
    return 0.0


def mesh_piece(d):
    return "+" if d > BACKLASH / 2 else ("-" if d < -BACKLASH / 2 else "gap")


def loads(plant, axis, mode, held, s):
    """The load on each body: every force on it but its friction."""
    torque, cut = held
    if plant.rigid:
        return [torque + TRAVEL / EFFICIENCY * cut]
    force = mesh_force(plant, mode["mesh"], TRAVEL * s[0] - s[2])
    weight = TABLE[axis][0] * G if axis == "z" else 0.0
    return [torque - TRAVEL / EFFICIENCY * force, force + cut - weight]


def axis_rates(plant, axis, mode, held, s):
    out = []
    for body, load in zip(plant.bodies[axis], loads(plant, axis, mode, held, s)):
        w = s[body.speed]
        out += karnopp_band.rates(mode[body.name], w, load, body.level,
                                  body.viscous * abs(w) ** (2.0 / 3.0) + body.level, body.inertia)
    return out


def mode_from_state(plant, axis, held, s):
    m = {} if plant.rigid else {"mesh": mesh_piece(TRAVEL * s[0] - s[2])}
    for body, load in zip(plant.bodies[axis], loads(plant, axis, m, held, s)):
        m[body.name] = karnopp_band.regime_from_state(s[body.speed], load, body.band, body.level)
    return m


def hold_if_stuck(plant, axis, held, s):
    """Pre-solve, once per period: stuck bodies get exactly zero speed."""
    m = mode_from_state(plant, axis, held, s)
    s = np.array(s)
    for body in plant.bodies[axis]:
        if m[body.name] == "stuck":
            s[body.speed] = 0.0
    return s


def axis_guards(plant, axis, mode, held, base):
    """(g, direction, transition) for one axis whose states start at `base`."""
    out = []

    def with_(key, value):
        return lambda y: (dict(mode, **{key: value}), y)

    if not plant.rigid:
        d = lambda t, y: TRAVEL * y[base] - y[base + 2]
        if mode["mesh"] == "gap":
            out.append((lambda t, y: d(t, y) - BACKLASH / 2, 1, with_("mesh", "+")))
            out.append((lambda t, y: d(t, y) + BACKLASH / 2, -1, with_("mesh", "-")))
        elif mode["mesh"] == "+":
            out.append((lambda t, y: d(t, y) - BACKLASH / 2, -1, with_("mesh", "gap")))
        else:
            out.append((lambda t, y: d(t, y) + BACKLASH / 2, 1, with_("mesh", "gap")))
    for k, body in enumerate(plant.bodies[axis]):
        load = (lambda k: lambda y: loads(plant, axis, mode, held,
                                          y[base:base + plant.size])[k])(k)
        out += karnopp_band.regime_guards(mode, body.name, base + body.speed, load, body.band,
                                          body.level)
    return out


def settled_start(plant, y):
    """cnc_3axis.yaml starts the headstock resting on its nut: the play closed
    from below, the contact compressed by the weight (whatever z position
    the run gave)."""
    if plant.settled and "z" in plant.axes:
        base = plant.size * plant.axes.index("z")
        mass = TABLE["z"][0]
        y[base + 2] = TRAVEL * y[base] - (BACKLASH / 2 + mass * G / plant.stiffness)
    return y


def simulate(plant_name, schedule, duration, period=1e-3, initial=None, rtol=RTOL,
             max_step=None):
    """schedule: [(t, {input or disturbance name: value})], each applied from
    the first period starting at or after t; initial: {state name: value},
    the rest zero. Rows (t, states) at every sampling instant, and the
    switch count."""
    plant = PLANTS[plant_name]
    max_step = max_step or plant.max_step
    inputs = {}
    y = np.array([(initial or {}).get(n, 0.0) for n in plant.states])
    # The first row is the state as given: cnc_3axis.yaml settles the
    # headstock in its first step's pre_solve, after the start is recorded.
    rows = [(0.0, *y)]
    y = settled_start(plant, y)
    switches = collections.Counter()
    pending = sorted(schedule, key=lambda e: e[0])
    n = plant.size
    for k in range(round(duration / period)):
        t0, t1 = k * period, (k + 1) * period
        while pending and pending[0][0] <= t0 + 1e-12:
            inputs.update(pending.pop(0)[1])
        held = {a: held_values(plant, a, inputs, y[n * i:n * i + n])
                for i, a in enumerate(plant.axes)}
        for i, a in enumerate(plant.axes):
            y[n * i:n * i + n] = hold_if_stuck(plant, a, held[a], y[n * i:n * i + n])
        modes = {a: mode_from_state(plant, a, held[a], y[n * i:n * i + n])
                 for i, a in enumerate(plant.axes)}
        y, _, count = integrate_piecewise(
            lambda t, yy, ms: sum((axis_rates(plant, a, ms[a], held[a], yy[n * i:n * i + n])
                                   for i, a in enumerate(plant.axes)), []),
            lambda ms: sum((lift(ms, a, axis_guards(plant, a, ms[a], held[a], n * i))
                            for i, a in enumerate(plant.axes)), []),
            t0, t1, y, modes, ATOL, max_step, rtol)
        switches += count
        rows.append((t1, *y))
    return rows, switches


def lift(modes, axis, guards):
    def wrap(transition):
        def f(y):
            m, y = transition(y)
            return dict(modes, **{axis: m}), y
        return f
    return [(g, d, wrap(tr)) for g, d, tr in guards]
