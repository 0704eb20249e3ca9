#!/usr/bin/python3
"""The antenna plant's reference angles, as a run records them, against the
independent numpy geometry of antenna_satellite.py (thesis listing
B.5): the satellite azimuth psi_ref and elevation theta_ref of a whole pass,
every 0.5 s, from the plant file as it is (wind at zero strength).

Tolerance per sample (antenna_satellite.py's): 16 eps R over the lever the
angle turns on, plus the angle's change over the rise phase's tolerance
(the two bisections may stop a few ulp apart). Time is taken from the
record's time_s column, which is the plant's t.

Usage: antenna_pass_check.py CADMUS_EXE SOURCE_DIR OUT_DIR
"""
import csv
import math
import os
import subprocess
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import antenna_satellite as sat  # noqa: E402

PASS_S = 155.0  # the pass sets at 155.198 s (docs/models/antenna.md)


def record_pass(exe, source_dir, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    record = os.path.join(out_dir, "pass.csv")
    scenario = os.path.join(out_dir, "pass_scenario.yaml")
    with open(scenario, "w") as f:
        f.write(f"plant: {os.path.join(source_dir, 'scenarios/antenna/antenna.yaml')}\n"
                "description: one satellite pass, reference angles only\n"
                "clock: offline\n"
                f"duration: {PASS_S}\n"
                "parameters: {wind_strength: 0.0}\n"
                f"record: {{file: {record}, every: 500, variables: [psi_ref, theta_ref]}}\n")
    done = subprocess.run([exe, "run", scenario, "--offline", "--quiet"], capture_output=True,
                          text=True)
    if done.returncode != 0:
        raise SystemExit(f"cadmus run {scenario} failed ({done.returncode}):\n"
                         f"{done.stdout}{done.stderr}")
    with open(record) as f:
        return [(float(r["time_s"]), float(r["psi_ref"]), float(r["theta_ref"]))
                for r in csv.DictReader(f)]


def main():
    exe, source_dir, out_dir = sys.argv[1:4]
    rows = record_pass(exe, source_dir, out_dir)
    u0 = sat.rise_phase()
    u_tol = sat.rise_phase_tolerance(u0)
    worst_az = worst_el = 0.0
    failed = 0
    for t, psi_ref, theta_ref in rows:
        u = u0 + sat.MEAN_MOTION * t
        e, n, z = sat.relative(u, t)
        az, el = sat.angles(u, t)
        du = 1e-6
        (az_p, el_p), (az_m, el_m) = sat.angles(u + du, t), sat.angles(u - du, t)
        daz_du = math.remainder(az_p - az_m, 2 * math.pi) / (2 * du)
        del_du = (el_p - el_m) / (2 * du)
        tol_az = 16 * sat.EPS * sat.R / math.hypot(e, n) + abs(daz_du) * u_tol
        tol_el = 16 * sat.EPS * sat.R / math.sqrt(e * e + n * n + z * z) + abs(del_du) * u_tol
        d_az = math.remainder(psi_ref - az, 2 * math.pi)
        d_el = theta_ref - el
        worst_az, worst_el = max(worst_az, abs(d_az) / tol_az), max(worst_el, abs(d_el) / tol_el)
        if abs(d_az) > tol_az or abs(d_el) > tol_el:
            failed += 1
            print(f"t = {t} s: azimuth {psi_ref!r} vs {az!r} (tol {tol_az:.1e}), "
                  f"elevation {theta_ref!r} vs {el!r} (tol {tol_el:.1e})")
    print(f"{len(rows)} samples over {rows[-1][0]} s; largest difference / tolerance: "
          f"azimuth {worst_az:.3f}, elevation {worst_el:.3f}")
    return 1 if failed or len(rows) < 300 else 0


if __name__ == "__main__":
    sys.exit(main())
