#!/usr/bin/python3
"""Position-error table of the CNC sample part (scenarios/cnc/README.md).

Runs scenario_part_{light,medium,heavy}.yaml with backlash off (--set backlash=0) and on
(the plant's 20 um), six lockstep runs over a pty with cadmus_cnc_axis_controller,
reads each run's CSV back and prints, per axis, the RMS and largest |error| of the
table (cart) and of the motor (at the nut), in micrometres, over the whole run.

  scenarios/cnc/error_table.py --cadmus build/apps/cadmus/cadmus [--out-dir DIR] [--json FILE]

The cutting-force files are made first with `cadmus cutting-forces` when missing.
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
LOADS = ("light", "medium", "heavy")
AXES = ("x", "y", "z")


def make_forces(cadmus, forces_dir):
    for load in LOADS:
        if not all((forces_dir / f"{load}_F{a}.dat").is_file() for a in AXES):
            subprocess.run([cadmus, "cutting-forces", "--load", load, "--out-dir", str(forces_dir)],
                           check=True, stdout=subprocess.DEVNULL)


def run(cadmus, scenario, backlash_on, csv):
    command = [cadmus, "run", str(scenario), "--record", str(csv)]
    if not backlash_on:
        command += ["--set", "backlash=0"]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0 or "run finished" not in done.stdout:
        sys.exit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}")


def errors_um(csv):
    data = np.genfromtxt(csv, delimiter=",", names=True, usecols=range(19))
    out = {}
    for a in AXES:
        for kind, column in (("table", f"error_{a}"), ("motor", f"motor_error_{a}")):
            e = data[column] * 1e6
            out[f"{kind}_{a}"] = {"rms": float(np.sqrt(np.mean(e * e))),
                                  "max": float(np.max(np.abs(e)))}
    out["rows"] = int(data.shape[0])
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cadmus", required=True)
    parser.add_argument("--out-dir", default=".", help="where the run CSVs go")
    parser.add_argument("--json", help="also write the figures as JSON")
    args = parser.parse_args()
    cadmus = os.path.abspath(args.cadmus)
    out_dir = pathlib.Path(args.out_dir).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    make_forces(cadmus, HERE / "forces")

    results = {}
    for backlash_on in (False, True):
        for load in LOADS:
            name = f"{load}_backlash_{'on' if backlash_on else 'off'}"
            csv = out_dir / f"cnc_part_{name}.csv"
            run(cadmus, HERE / f"scenario_part_{load}.yaml", backlash_on, csv)
            results[name] = errors_um(csv)

    print("| backlash | load | " + " | ".join(f"table {a} RMS / max" for a in AXES) + " | "
          + " | ".join(f"motor {a} RMS / max" for a in AXES) + " |")
    print("|---|---|" + "---:|" * 6)
    for name, r in results.items():
        load, _, state = name.split("_")
        cells = [f"{r[f'{k}_{a}']['rms']:.1f} / {r[f'{k}_{a}']['max']:.1f}"
                 for k in ("table", "motor") for a in AXES]
        print(f"| {state} | {load} | " + " | ".join(cells) + " |")
    print("(micrometres, over the whole 13.5 s run)")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
