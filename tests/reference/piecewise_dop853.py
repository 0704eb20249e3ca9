"""Shared by the plant references (antenna_reference.py, cnc_reference.py):
scipy's DOP853 over a piecewise-smooth ODE, and the error statistics the
comparisons print.

A plant with friction, backlash and limits is smooth between switching
instants (a shaft leaves its zero-speed band, a gear flank makes contact, a
torque limit starts to act). Integrating across such an instant would make
the reference only as good as its step control at a corner. Instead each
smooth piece is integrated with its own right-hand side (the smooth
extension of the current mode) and ended by a terminal event at the switch;
the state there goes to the transition, which names the next mode.
"""
import collections
import csv
import math

import numpy as np
from scipy.integrate import solve_ivp

RTOL = 1e-10
MAX_SWITCHES_PER_CALL = 10000


def integrate_piecewise(rhs, guards, t0, t1, y0, mode, atol, max_step, rtol=RTOL):
    """Integrates y' = rhs(t, y, mode) from t0 to t1 with DOP853.

    Events are found from sign changes at the ends of each accepted step, so
    a guard that crosses zero and back within one step (a flank touched and
    left again) goes unseen: max_step keeps the steps well inside the
    fastest motion of the plant.

    guards(mode) lists (g, direction, transition): a zero of g(t, y) crossed
    in `direction` ends the piece, and transition(y) returns (mode, y) to go
    on with. Modes are (nested) dicts. Returns (y(t1), mode, switches), the
    switches a Counter of "key: old -> new"."""
    t, y = t0, np.asarray(y0, dtype=float)
    switches = collections.Counter()
    while t < t1:
        listed = guards(mode)
        events = []
        for g, direction, _ in listed:
            # Biased by the smallest step off zero, so that a guard sitting
            # exactly on its zero (an elevation resting at 0 while stuck) is
            # not taken for a crossing in every piece.
            event = (lambda g, b: lambda tt, yy: g(tt, yy) - b)(g, direction * 1e-300)
            event.terminal = True
            event.direction = direction
            events.append(event)
        sol = solve_ivp(lambda tt, yy: rhs(tt, yy, mode), (t, t1), y, method="DOP853", max_step=max_step,
                        rtol=rtol, atol=atol, events=events or None)
        if not sol.success:
            raise RuntimeError(f"DOP853 failed at t = {t}: {sol.message}")
        if sol.status == 1:
            j = next(i for i, te in enumerate(sol.t_events) if len(te))
            t = float(sol.t_events[j][0])
            new_mode, y = listed[j][2](np.array(sol.y_events[j][0]))
            switches.update(changes(mode, new_mode))
            mode = new_mode
            if sum(switches.values()) > MAX_SWITCHES_PER_CALL:
                raise RuntimeError(f"more than {MAX_SWITCHES_PER_CALL} switches near t = {t}")
        else:
            t, y = t1, sol.y[:, -1]
    return y, mode, switches


def changes(old, new, prefix=""):
    """The keys whose values differ between two nested mode dicts."""
    out = []
    for key, value in new.items():
        if isinstance(value, dict):
            out += changes(old[key], value, f"{prefix}{key} ")
        elif old[key] != value:
            out.append(f"{prefix}{key}: {old[key]} -> {value}")
    return out


def read_columns(path, names):
    """The named columns of a CSV file, as float arrays."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    missing = [n for n in names if n not in rows[0]]
    if missing:
        raise SystemExit(f"{path}: no column {', '.join(missing)}")
    return {n: np.array([float(r[n]) for r in rows]) for n in names}


def write_columns(path, names, rows):
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for row in rows:
            f.write(",".join(repr(float(v)) for v in row) + "\n")


def stats(a, b):
    """(RMS, maximum) of the difference a - b."""
    d = np.asarray(a) - np.asarray(b)
    return math.sqrt(float(np.mean(d * d))), float(np.max(np.abs(d)))
