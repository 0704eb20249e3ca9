"""Shared by the plant references (antenna_reference.py, cnc_reference.py):
one body's dry friction with Karnopp's zero-speed band (thesis eq. 3.28,
docs/models/friction.md), as the regimes of a piecewise-smooth ODE.

Outside the band |v| <= eps the body slides ("slide+", "slide-") against
its sliding friction; inside it, it is stuck ("stuck": no motion at all)
while its load is below the level F_c, else it breaks away against
F_c sgn(load) ("break+", "break-"). With eps = 0 a body at rest stays at
rest while its load is within F_c (the Filippov solution of sgn friction).
"""
import math

import numpy as np


def regime_from_state(w, load, eps, level):
    if abs(w) <= eps:
        return "stuck" if abs(load) < level else ("break+" if load > 0 else "break-")
    return "slide+" if w > 0 else "slide-"


def rates(regime, w, load, level, sliding, inertia):
    """(position', speed') of the body; `sliding` is the magnitude of its
    sliding friction at speed w."""
    if regime == "stuck":
        return [0.0, 0.0]
    if regime.startswith("break"):
        return [w, (load - (level if regime == "break+" else -level)) / inertia]
    return [w, (load - (sliding if regime == "slide+" else -sliding)) / inertia]


def regime_guards(mode, key, i, load, eps, level):
    """(g, direction, transition) for the switches of the regime mode[key]
    of a body whose speed is y[i]; load(y) is its load."""

    def enter_band(y):
        # The body reaches the band's edge: it stays there, stuck or breaking
        # away, until the period ends (the speed sits exactly on the edge).
        y = np.array(y)
        y[i] = math.copysign(eps, y[i])
        lo = load(y)
        new = "stuck" if abs(lo) < level else ("break+" if lo > 0 else "break-")
        return dict(mode, **{key: new}), y

    def leave_band(side):
        # By the edge it crossed (with eps = 0 the speed there is 0 itself).
        return lambda y: (dict(mode, **{key: side}), y)

    def break_away(y):
        return dict(mode, **{key: "break+" if load(y) > 0 else "break-"}), y

    def stick(y):
        return dict(mode, **{key: "stuck"}), y

    regime = mode[key]
    if regime == "slide+":
        return [(lambda t, y: y[i] - eps, -1, enter_band)]
    if regime == "slide-":
        return [(lambda t, y: y[i] + eps, 1, enter_band)]
    if regime == "stuck":
        return [(lambda t, y: load(y) - level, 1, break_away),
                (lambda t, y: load(y) + level, -1, break_away)]
    leave = [(lambda t, y: y[i] - eps, 1, leave_band("slide+")),
             (lambda t, y: y[i] + eps, -1, leave_band("slide-"))]
    if regime == "break+":
        return leave + [(lambda t, y: load(y) - level, -1, stick)]
    return leave + [(lambda t, y: load(y) + level, 1, stick)]
