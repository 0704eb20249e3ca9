#!/usr/bin/env python3
"""Independent geometry of the antenna's satellite pass (thesis listing
B.5), for test_antenna_satellite (SatelliteAgainstNumpy).

usage: antenna_satellite.py OUT_FILE

The orbit is built here from rotation matrices (node, inclination, argument of
latitude; the Earth's turn), the antenna's local frame from cross products, and
the rise phase and set time by numpy scans refined by bisection: the same
physics as include/cadmus/model/antenna/satellite_tracker.hpp, none of its code.

Tolerances (written with each value). Each Cartesian coordinate of the
antenna-to-satellite vector is a short sum of products of numbers no larger
than the orbit radius R, each rounded once, and the sines and cosines are
correct to about an ulp: in either implementation a coordinate is off by at
most about 8 eps R (eps = 2^-52), so the two differ by at most 16 eps R. An
angle then differs by at most that distance over the lever it turns on: the
slant range for the elevation, the horizontal distance for the azimuth. A
root (rise phase, set time) differs by the elevation tolerance over the slope
of the elevation there, doubled for the two bisections' own last-bit stops.
"""
import os
import sys

import numpy as np

EARTH_RADIUS = 6371e3
ALTITUDE = 200e3
PERIOD = 1800.0
INCLINATION = np.radians(15.0)
NODE_LONGITUDE = np.pi + 0.01  # Earth-fixed, at t = 0 (docs/models/antenna.md)
SIDEREAL_DAY = 86164.091
RISE = np.radians(-1.0)
EPS = np.finfo(float).eps
R = EARTH_RADIUS + ALTITUDE


def rot_z(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_x(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


SITE = np.array([EARTH_RADIUS, 0.0, 0.0])  # latitude 0, longitude 0
UP = SITE / np.linalg.norm(SITE)
EAST = np.cross([0.0, 0.0, 1.0], UP)
EAST /= np.linalg.norm(EAST)
NORTH = np.cross(UP, EAST)


def relative(u, t):
    """Antenna-to-satellite vector in (east, north, up) for argument of latitude u."""
    in_plane = np.array([R * np.cos(u), R * np.sin(u), 0.0])
    earth_fixed = rot_z(NODE_LONGITUDE - 2 * np.pi * t / SIDEREAL_DAY) @ rot_x(INCLINATION) @ in_plane
    d = earth_fixed - SITE
    return np.array([d @ EAST, d @ NORTH, d @ UP])


def angles(u, t):
    e, n, z = relative(u, t)
    return np.arctan2(n, e), np.arctan2(z, np.hypot(e, n))


def bisect(f, lo, hi):
    flo = f(lo)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if (f(mid) < 0) == (flo < 0):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


MEAN_MOTION = 2 * np.pi / PERIOD


def rise_phase():
    """u0: at t = 0 the orbit crosses -1 degree upwards (u increasing)."""
    us = np.linspace(0.0, 2 * np.pi, 7201)
    margin = np.array([angles(u, 0.0)[1] - RISE for u in us])
    k = np.nonzero((margin[:-1] < 0) & (margin[1:] >= 0))[0]
    assert len(k) == 1, "one rise per orbit"
    return bisect(lambda u: angles(u, 0.0)[1] - RISE, us[k[0]], us[k[0] + 1])


def rise_phase_tolerance(u0):
    """How far two correct bisections for u0 may differ [rad]."""
    du = 1e-6
    slope = (angles(u0 + du, 0.0)[1] - angles(u0 - du, 0.0)[1]) / (2 * du)
    return 2 * (16 * EPS * R / np.linalg.norm(relative(u0, 0.0))) / abs(slope)


def main():
    out = sys.argv[1]
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    u0 = rise_phase()
    n = MEAN_MOTION

    def pass_margin(t):
        return angles(u0 + n * t, t)[1] - RISE

    ts = np.arange(0.0, 600.0, 0.5)
    pm = np.array([pass_margin(t) for t in ts])
    j = np.nonzero((pm[:-1] >= 0) & (pm[1:] < 0))[0]
    t_set = bisect(pass_margin, ts[j[0]], ts[j[0] + 1])
    top = ts[np.argmax(pm)]

    def tol_el(u, t):
        return 16 * EPS * R / np.linalg.norm(relative(u, t))

    u_tol = rise_phase_tolerance(u0)
    dt = 1e-3
    set_slope = (pass_margin(t_set + dt) - pass_margin(t_set - dt)) / (2 * dt)
    t_tol = 2 * tol_el(u0 + n * t_set, t_set) / abs(set_slope)

    with open(out, "w") as f:
        f.write("# rise_phase_rad tol  set_time_s tol  culmination_s_coarse\n")
        f.write(f"{u0!r} {u_tol!r} {t_set!r} {t_tol!r} {top!r}\n")
        f.write("# t_s azimuth_rad tol elevation_rad tol\n")
        for t in np.concatenate([np.linspace(0.0, t_set, 41), [200.0, 450.0]]):
            u = u0 + n * t
            e, nn, z = relative(u, t)
            az, el = angles(u, t)
            f.write(f"{t!r} {az!r} {16 * EPS * R / np.hypot(e, nn)!r} "
                    f"{el!r} {16 * EPS * R / np.linalg.norm([e, nn, z])!r}\n")
    print(f"rise phase {u0:.15f} rad, pass {t_set:.6f} s, culmination near {top} s")


if __name__ == "__main__":
    main()
