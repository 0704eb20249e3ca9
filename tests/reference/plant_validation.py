#!/usr/bin/python3
"""Validates a Cadmus plant against an independent DOP853 solution of the
same equations (docs/validation.md): runs the plant file offline with
open-loop inputs at its own solver step h and at h/2, h/4, h/8 (the
scenario's `solver: {step, substeps}`: more substeps in the same sampling
period, so that every once-per-period decision falls at the same instants),
integrates the equations with scipy (rtol 1e-10) for each of those runs
(the antenna's zero-speed bands are sized by the solver step), and checks:

- smooth runs (no switching instant: no contact change, no zero crossing of
  a speed, no limit): RK4's global error is C h^4, so halving h divides it
  by 16 (accepted 16/1.25 .. 16 x 1.25), and the h run's error is what the
  two Cadmus runs alone predict by Richardson, |y_h - y_h/2| 16/15, to 25 %
  (the bands, the one thing that changes with h, play no part there);
- event runs (backlash contact and separation, stick and slip, the torque
  limit, the elevation stop): a step across a jump of the right-hand side
  is first order, so the error must fall at least as h^(1/2) over the three
  halvings (RATIO_EVENTS); it is printed beside h |Delta a|, one such
  step's error.

Usage: plant_validation.py antenna|cnc|cnc_3axis|cnc_axis_x_backlash|cnc_axis_x_rigid
       CADMUS_EXE SOURCE_DIR OUT_DIR
(cnc is cnc_3axis_backlash.yaml)
Prints markdown tables; exit 1 if a bound fails.
"""
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import antenna_reference  # noqa: E402
import cnc_reference  # noqa: E402
from piecewise_dop853 import read_columns, stats, write_columns  # noqa: E402

SMOOTH_RATIO = (16 / 1.25, 16 * 1.25)
RICHARDSON_SMOOTH = 16 / 15 * 1.25
P_EVENTS = 0.5
RATIO_EVENTS = 8 ** P_EVENTS
# The reference is the rtol 1e-10 solution; its own error is taken as twice
# its difference from an rtol 1e-12 solution of the same run with half the
# largest step (with the same largest step the two can take the same steps).
REF_RTOL, CHECK_RTOL = 1e-10, 1e-12


def antenna_jumps():
    """|Delta a| = 2 T_c / J per speed: its friction changing sign, or sticking."""
    out = {}
    for axis, motor, antenna in (("az", "omega_psi_m", "omega_psi"),
                                 ("el", "omega_theta_m", "omega_theta")):
        a = antenna_reference.Axis(axis, 0.0, 1.0)
        out[motor], out[antenna] = 2 * a.tc1 / a.j1, 2 * a.tc2 / a.j2
    return out


def cnc_jumps(plant_name):
    """|Delta a| = 2 T_f / J for a screw, 2 F_f / m for a table (T_f,eq / J_eq
    on the rigid axis): a body's friction changing sign, or the body sticking."""
    plant = cnc_reference.PLANTS[plant_name]
    out = {}
    for i, axis in enumerate(plant.axes):
        for body in plant.bodies[axis]:
            out[plant.states[plant.size * i + body.speed]] = 2 * body.level / body.inertia
    return out


def antenna_plant():
    groups = [("azimuth motor angle", "psi_m", "rad"), ("azimuth motor speed", "omega_psi_m", "rad/s"),
              ("azimuth", "psi", "rad"), ("azimuth rate", "omega_psi", "rad/s"),
              ("elevation motor angle", "theta_m", "rad"),
              ("elevation motor speed", "omega_theta_m", "rad/s"),
              ("elevation", "theta", "rad"), ("elevation rate", "omega_theta", "rad/s")]
    smooth = {
        # No backlash, both axes already turning with relaxed springs and
        # torques above friction: every shaft keeps sliding one way, the
        # motors stay in the constant-torque part of the envelope.
        "name": "smooth", "kind": "smooth", "duration": 0.2,
        "parameters": {"wind_strength": 0.0, "backlash": 0.0},
        "initial": {"omega_psi_m": 60.0, "omega_psi": 2.0, "theta": 0.5, "theta_m": 15.0,
                    "omega_theta_m": 60.0, "omega_theta": 2.0},
        "schedule": [(0.0, {"torque_az": 1.5, "torque_el": 1.0})],
    }
    events = {
        # Azimuth: 1 N m winds the spring until the antenna breaks away and
        # sticks again (stick-slip), zero lets both shafts stick, 25 N m runs
        # the motor past 1200 rpm where the limit falls as w_c/|w| and cuts
        # the command, -25 N m brakes through the play onto the other flank,
        # 0.5 N m is below the antenna's break-away. Elevation: -3 N m drives
        # it into the lower stop (theta < 0, 2500 N m/rad), 0 lets the stop
        # throw it back, 2 N m lifts it. Both cross the 70 urad play at
        # every reversal.
        "name": "events", "kind": "events", "duration": 0.3,
        "parameters": {"wind_strength": 0.0}, "initial": {},
        "schedule": [(0.0, {"torque_az": 1.0, "torque_el": -3.0}),
                     (0.05, {"torque_az": 0.0}),
                     (0.08, {"torque_el": 0.0}),
                     (0.10, {"torque_az": 25.0}),
                     (0.12, {"torque_az": -25.0, "torque_el": 2.0}),
                     (0.15, {"torque_az": 0.5}),
                     (0.20, {"torque_el": -1.0}),
                     (0.25, {"torque_az": -2.0, "torque_el": 0.0})],
    }

    def reference(run, h, rtol, step_fraction):
        return antenna_reference.simulate(run["schedule"], run["duration"], 1e-3, h,
                                          run["initial"],
                                          run["parameters"].get("backlash", 70e-6), rtol,
                                          antenna_reference.MAX_STEP * step_fraction)

    return {"plant": "scenarios/antenna/antenna.yaml", "substeps": 10, "h": 1e-4,
            "period": 1e-3, "states": antenna_reference.STATES, "groups": groups,
            "runs": [smooth, events], "reference": reference, "reference_uses_h": True,
            "jumps": antenna_jumps()}


def cnc_plant():
    groups = [(f"{a} {what}", f"{s}_{a}", unit) for a in "xyz"
              for what, s, unit in (("screw angle", "theta", "rad"),
                                    ("screw speed", "omega", "rad/s"),
                                    ("table position", "pos", "m"),
                                    ("table speed", "vel", "m/s"))]
    travel = cnc_reference.TRAVEL
    half_gap = cnc_reference.BACKLASH / 2
    # Each table starts moving with its screw, the nut pressed on the front
    # flank by about the force the steady acceleration needs (x 239 N,
    # y 296 N, z 2817 N with the headstock's weight), so that the contact
    # never opens and no speed reaches zero.
    initial = {}
    for axis, preload, speed in (("x", 2.4e-5, 20.0), ("y", 3.0e-5, 20.0), ("z", 2.8e-4, 20.0)):
        initial.update({f"theta_{axis}": (half_gap + preload) / travel, f"omega_{axis}": speed,
                        f"vel_{axis}": speed * travel})
    smooth = {"name": "smooth", "kind": "smooth", "duration": 0.5, "parameters": {},
              "initial": initial,
              "schedule": [(0.0, {"torque_x": 3.0, "torque_y": 5.0, "torque_z": 10.0})]}
    events = {
        # x: 3 N m drives screw and table through the play into contact,
        # -10 N m for 10 ms makes the screw leave the nut's flank and cross the
        # play to the other, 3 N m takes it back, -6 N m reverses the axis (the
        # table stops, sticks until the spring pulls past its 200 N, runs
        # back), 0 lets it coast to rest. y: the same with its own numbers.
        # z: 10 N m lifts the headstock (which first drops through the play
        # onto the screw), 3 N m is less than the 4.27 N m its weight needs
        # (it sinks, turning the screw back), 6 N m lies within the holding
        # band 4.27 -+ 2.44 N m, so the axis comes to rest and sticks.
        "name": "events", "kind": "events", "duration": 0.7, "parameters": {}, "initial": {},
        "schedule": [(0.0, {"torque_x": 3.0, "torque_y": 5.0, "torque_z": 10.0}),
                     (0.15, {"torque_x": -10.0, "torque_y": -20.0}),
                     (0.16, {"torque_x": 3.0, "torque_y": 5.0}),
                     (0.25, {"torque_z": 3.0}),
                     (0.30, {"torque_x": -6.0, "torque_y": -8.0}),
                     (0.45, {"torque_z": 6.0}),
                     (0.50, {"torque_x": 0.0, "torque_y": 0.0})],
    }

    def reference(run, h, rtol, step_fraction):
        return cnc_reference.simulate("cnc_3axis_backlash", run["schedule"], run["duration"],
                                      1e-3, run["initial"], rtol,
                                      cnc_reference.PLANTS["cnc_3axis_backlash"].max_step *
                                      step_fraction)

    return {"plant": "scenarios/cnc/cnc_3axis_backlash.yaml", "substeps": 1, "h": 1e-3,
            "period": 1e-3, "states": cnc_reference.PLANTS["cnc_3axis_backlash"].states,
            "groups": groups, "runs": [smooth, events], "reference": reference,
            "reference_uses_h": False, "jumps": cnc_jumps("cnc_3axis_backlash")}


def cnc_groups(plant_name):
    plant = cnc_reference.PLANTS[plant_name]
    what = [("screw angle", "rad"), ("screw speed", "rad/s"), ("table position", "m"),
            ("table speed", "m/s")][:plant.size]
    prefix = "" if len(plant.axes) == 1 else "{} "
    return [((prefix + label).format(plant.axes[i // plant.size]), name, unit)
            for i, (name, (label, unit)) in
            enumerate(zip(plant.states, what * len(plant.axes)))]


def moving_start(plant_name, speeds, torques, forces, ring):
    """Each axis turning at the given screw speed, the nut pressed on the
    front flank by the force its steady acceleration needs under the torque
    (below the envelope's limit or at it) and the force against the table,
    plus `ring` newtons that set the contact ringing about that force; the
    contact never opens and no speed reaches zero."""
    plant = cnc_reference.PLANTS[plant_name]
    travel, eta = cnc_reference.TRAVEL, cnc_reference.EFFICIENCY
    initial = {}
    for i, axis in enumerate(plant.axes):
        mass, ff, inertia, tf = cnc_reference.TABLE[axis]
        names = plant.states[plant.size * i:plant.size * (i + 1)]
        w = speeds[axis]
        torque = cnc_reference.envelope_b(axis, torques[axis], w)
        weight = mass * cnc_reference.G if axis == "z" else 0.0
        resisting = ff + forces[axis] + weight
        accel = (torque - tf - cnc_reference.VISCOUS * w ** (2 / 3) - travel / eta * resisting) / \
            (inertia / travel + travel * mass / eta)
        push = mass * accel + resisting + ring
        initial.update({names[0]: (cnc_reference.BACKLASH / 2 + push / plant.stiffness) / travel,
                        names[1]: w, names[3]: w * travel})
    return initial


def resting_start(plant_name, preloads):
    """Every axis at rest, its nut on the front flank at the given force."""
    plant = cnc_reference.PLANTS[plant_name]
    return {plant.states[plant.size * i]: (cnc_reference.BACKLASH / 2 +
                                           preloads[a] / plant.stiffness) / cnc_reference.TRAVEL
            for i, a in enumerate(plant.axes)}


def cnc_single_plant(plant_name, substeps, runs):
    def reference(run, h, rtol, step_fraction):
        return cnc_reference.simulate(plant_name, run["schedule"], run["duration"], 1e-3,
                                      run["initial"], rtol,
                                      cnc_reference.PLANTS[plant_name].max_step * step_fraction)

    plant = cnc_reference.PLANTS[plant_name]
    disturbances = [n for a in plant.axes for n in plant.inputs[a][1:] if n]
    return {"plant": f"scenarios/cnc/{plant_name}.yaml", "substeps": substeps,
            "h": 1e-3 / substeps, "period": 1e-3, "states": plant.states,
            "groups": cnc_groups(plant_name), "runs": runs, "reference": reference,
            "reference_uses_h": False, "jumps": cnc_jumps(plant_name),
            "disturbances": disturbances}


def cnc_rigid_plant():
    smooth = {
        # The envelope's limit 12 - 0.00955 w cuts the 12 N m command all the
        # way, past the rated speed (209 rad/s, then P_r / w); 300 N of
        # cutting force; the speed stays far above the band.
        "name": "smooth", "kind": "smooth", "duration": 0.2, "parameters": {},
        "initial": {"omega": 20.0},
        "schedule": [(0.0, {"torque_command": 12.0, "cutting_force": 300.0})]}
    events = {
        # 3 N m breaks the axis away (T_f,eq = 1.435 N m); 12 N m is cut by
        # the envelope; -12 N m reverses it through the band without
        # sticking; 0 lets it coast to rest and stick; 1.2 N m is below the
        # break-away, until a cutting force of -200 N (pushing +x) adds
        # 0.34 N m and the axis creeps away; +400 N stops it and it sticks.
        "name": "events", "kind": "events", "duration": 0.6, "parameters": {}, "initial": {},
        "schedule": [(0.0, {"torque_command": 3.0, "cutting_force": 0.0}),
                     (0.10, {"torque_command": 12.0}),
                     (0.15, {"torque_command": -12.0}),
                     (0.22, {"torque_command": 0.0}),
                     (0.40, {"torque_command": 1.2}),
                     (0.45, {"cutting_force": -200.0}),
                     (0.55, {"cutting_force": 400.0})]}
    return cnc_single_plant("cnc_axis_x_rigid", 1, [smooth, events])


def cnc_axis_backlash_plant():
    smooth = {
        "name": "smooth", "kind": "smooth", "duration": 0.3, "parameters": {},
        # The contact rings about its 526 N at +-200 N.
        "initial": moving_start("cnc_axis_x_backlash", {"x": 20.0}, {"x": 3.0}, {"x": 300.0},
                                200.0),
        "schedule": [(0.0, {"torque_command": 3.0, "cutting_force": 300.0})]}
    events = {
        # From rest with the nut on its front flank at 150 N (below the
        # table's 200 N: both bodies stuck). 3 N m breaks the screw away; the
        # nut pushes the table until it breaks away too; 12 N m is cut by the
        # envelope; 300 N of cutting force presses the table onto the nut;
        # -3 N m brakes the axis to a stop and reverses it (the table's speed
        # through zero), the nut crossing the play to the back flank.
        # (A long run with the contact rattling across the undamped play is
        # not fit for this check: it is chaotic, the errors grow with time at
        # every h.)
        "name": "events", "kind": "events", "duration": 0.25, "parameters": {},
        "initial": resting_start("cnc_axis_x_backlash", {"x": 150.0}),
        "schedule": [(0.0, {"torque_command": 0.2, "cutting_force": 0.0}),
                     (0.01, {"torque_command": 3.0}),
                     (0.06, {"torque_command": 12.0}),
                     (0.09, {"torque_command": 3.0, "cutting_force": 300.0}),
                     (0.13, {"torque_command": -3.0})]}
    return cnc_single_plant("cnc_axis_x_backlash", 4, [smooth, events])


def cnc_3axis_plant():
    forces = {"x": 300.0, "y": 200.0, "z": 100.0}
    feed = {f"fcut_{a}": f for a, f in forces.items()}
    feed.update({f"vref_{a}": 0.01 for a in "xyz"})
    smooth = {
        # Every axis feeding the way its reference does, so eq. 6.18's force
        # acts against it all run; x's 12 N m is cut by the envelope. x's and
        # y's contacts ring at +-150 N about the force they need; z starts
        # settled on its nut (the plant's own start), pressed by its weight
        # alone, so its contact rings at a fraction of the weight.
        "name": "smooth", "kind": "smooth", "duration": 0.3, "parameters": {},
        "initial": moving_start("cnc_3axis", {"x": 20.0, "y": 20.0, "z": 20.0},
                                {"x": 12.0, "y": 5.0, "z": 10.0}, forces, 150.0),
        "schedule": [(0.0, dict(feed, torque_x=12.0, torque_y=5.0, torque_z=10.0))]}
    events = {
        # From rest, x and y with their nuts on the front flank at 150 N (the
        # tables stuck below their 200 N), z settled on its nut (the plant's
        # start) and held by its screw's friction under 4 N m (within its
        # band 4.27 -+ 2.1 N m). The commands break the screws away and the
        # nuts push the tables until they break away too; then each motor
        # is driven at its stall torque, cut by the envelope; then the
        # cutting forces of eq. 6.18 act against the feed (the references
        # moving the same way), pressing each table onto its nut; then the
        # commands brake the axes: x's table stops, sticks and runs back (its
        # nut crossing the play, the force off while it moves against its
        # reference), y's and z's slow down; at 0.20 s z's reference turns,
        # which switches z's force off. (A long run with the contacts
        # rattling across the undamped play is chaotic: the errors grow with
        # time at every h.)
        "name": "events", "kind": "events", "duration": 0.3, "parameters": {},
        "initial": resting_start("cnc_3axis", {"x": 150.0, "y": 150.0, "z": 0.0}),
        "schedule": [(0.0, {"torque_x": 0.2, "torque_y": 0.3, "torque_z": 4.0,
                            "fcut_x": 0.0, "fcut_y": 0.0, "fcut_z": 0.0,
                            "vref_x": 0.01, "vref_y": 0.01, "vref_z": 0.01}),
                     (0.01, {"torque_x": 3.0, "torque_y": 5.0, "torque_z": 10.0}),
                     (0.06, {"torque_x": 12.0, "torque_y": 22.0, "torque_z": 30.0}),
                     (0.09, dict(feed, torque_x=3.0, torque_y=5.0, torque_z=10.0)),
                     (0.13, {"torque_x": -3.0, "torque_y": -12.0, "torque_z": 1.0}),
                     (0.20, {"vref_z": -0.01})]}
    return cnc_single_plant("cnc_3axis", 4, [smooth, events])


def mapping(values):
    return "{" + ", ".join(f"{k}: {v!r}" for k, v in values.items()) + "}"


def write_disturbances(run, names, period, path):
    """One row per sampling period: step k reads row k (a csv source), the
    values in force at the period's start, as the reference applies them."""
    values = dict.fromkeys(names, 0.0)
    pending = sorted(run["schedule"], key=lambda e: e[0])
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for k in range(round(run["duration"] / period)):
            while pending and pending[0][0] <= k * period + 1e-12:
                values.update({n: v for n, v in pending.pop(0)[1].items() if n in values})
            f.write(",".join(repr(values[n]) for n in names) + "\n")


def write_scenario(run, plant_path, out_dir, tag, solver, disturbances=(), period=1e-3):
    lines = [f"plant: {plant_path}",
             f"description: {run['name']} open-loop run for the validation against DOP853",
             "clock: offline",
             f"solver: {mapping(solver)}",
             f"duration: {run['duration']}",
             f"record: {{file: {os.path.join(out_dir, tag + '.csv')}}}"]
    if run["parameters"]:
        lines.append("parameters: " + mapping(run["parameters"]))
    if run["initial"]:
        lines.append("initial: " + mapping(run["initial"]))
    if disturbances:
        table = os.path.join(out_dir, tag + "_disturbances.csv")
        write_disturbances(run, disturbances, period, table)
        lines.append("disturbances:")
        lines += [f"  {n}: {{source: csv, file: {table}, column: {n}}}" for n in disturbances]
    lines.append("events:")
    for t, values in run["schedule"]:
        inputs = {n: v for n, v in values.items() if n not in disturbances}
        if inputs:
            lines.append(f"  - {{at: {t!r}, set: {mapping(inputs)}, note: \"inputs\"}}")
    path = os.path.join(out_dir, tag + "_scenario.yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def run_cadmus(exe, scenario):
    done = subprocess.run([exe, "run", scenario, "--offline", "--quiet"], capture_output=True,
                          text=True)
    if done.returncode != 0:
        raise SystemExit(f"cadmus run {scenario} failed ({done.returncode}):\n"
                         f"{done.stdout}{done.stderr}")


def validate(which, plant, run, exe, source_dir, out_dir):
    factors = (1, 2) if run["kind"] == "smooth" else (1, 2, 4, 8)
    names = ["time_s"] + plant["states"]
    plant_path = os.path.join(os.path.abspath(source_dir), plant["plant"])
    cadmus, refs = {}, {}
    for factor in factors:
        tag = f"{which}_{run['name']}_h{factor}"
        solver = {"step": plant["period"], "substeps": plant["substeps"] * factor}
        run_cadmus(exe, write_scenario(run, plant_path, out_dir, tag, solver,
                                       plant.get("disturbances", ()), plant["period"]))
        cadmus[factor] = read_columns(os.path.join(out_dir, tag + ".csv"), names)
        h = plant["h"] / factor
        if factor == 1 or plant["reference_uses_h"]:
            rows, switches = plant["reference"](run, h, REF_RTOL, 1.0)
            write_columns(os.path.join(out_dir, tag + "_reference.csv"), names, rows)
            refs[factor] = ({n: np.array([r[i] for r in rows]) for i, n in enumerate(names)},
                            switches)
        else:
            refs[factor] = refs[1]
        if factor == 1:
            tighter, _ = plant["reference"](run, h, CHECK_RTOL, 0.5)
            ref_error = {n: 2 * float(np.max(np.abs(np.array([r[i] for r in tighter]) -
                                                    refs[1][0][n])))
                         for i, n in enumerate(names)}
        values, ref = cadmus[factor], refs[factor][0]
        if len(values["time_s"]) != len(ref["time_s"]) or \
                np.max(np.abs(values["time_s"] - ref["time_s"])) > 1e-9:
            raise SystemExit(f"{which} {run['name']} h/{factor}: sample times differ")
    return report(which, plant, run, cadmus, refs, ref_error)


def report(which, plant, run, cadmus, refs, ref_error):
    h = plant["h"]
    ref, switches = refs[1]
    last = max(cadmus)
    smooth = run["kind"] == "smooth"
    print(f"### {which}, {run['name']} run: {len(ref['time_s']) - 1} samples of "
          f"{plant['period']} s, RK4 h = {h:g} s; the reference integrated "
          f"{sum(switches.values()) + len(ref['time_s']) - 1} smooth pieces\n")
    if switches:
        print("Switching instants the reference located: " +
              "; ".join(f"{k} {n}" for k, n in sorted(switches.items())) + ".\n")
    head = "| quantity | RMS error at h | max error at h |"
    head += " bound | reference's error | max error at h/2 | ratio | accepted |" if smooth else \
        " h \\|Delta a\\| | reference's error | max error at h/2, h/4, h/8 | ratio h : h/8 | accepted |"
    print(head)
    print("|---" * (head.count("|") - head.count("\\|") - 1) + "|")
    failed = []
    for label, name, unit in plant["groups"]:
        rms_h, max_h = stats(cadmus[1][name], ref[name])
        errors = {f: stats(cadmus[f][name], refs[f][0][name])[1] for f in cadmus}
        floor = ref_error[name]
        ratio = max_h / errors[last] if errors[last] > 0 else math.inf
        if smooth:
            _, step_diff = stats(cadmus[1][name], cadmus[last][name])
            bound = RICHARDSON_SMOOTH * step_diff + floor
            third = f"{bound:.2e}"
            low, high = SMOOTH_RATIO
            accepted = f"{low:.1f}..{high:.0f}"
            if max_h > bound:
                failed.append(f"{which} {run['name']}, {label}: error {max_h:.3e} above its "
                              f"bound {bound:.3e}")
        else:
            jump = plant["jumps"].get(name)
            third = f"{h * jump:.2g}" if jump else ""
            low, high = RATIO_EVENTS, math.inf
            accepted = f">= {low:.2f}"
        # A ratio means something only where both errors stand above the
        # reference's own.
        resolvable = errors[last] > 10 * floor
        finer = ", ".join(f"{errors[f]:.2e}" for f in sorted(cadmus) if f > 1)
        print(f"| {label} [{unit}] | {rms_h:.3e} | {max_h:.3e} | {third} | {floor:.1e} | "
              f"{finer} | {ratio:.1f} | {accepted}"
              f"{'' if resolvable else ' (below the reference)'} |")
        if resolvable and not low <= ratio <= high:
            failed.append(f"{which} {run['name']}, {label}: dividing h by {last} divided the "
                          f"error by {ratio:.2f}, outside {accepted}")
    print()
    return failed


def main():
    which, exe, source_dir, out_dir = sys.argv[1:5]
    plant = {"antenna": antenna_plant, "cnc": cnc_plant, "cnc_3axis": cnc_3axis_plant,
             "cnc_axis_x_backlash": cnc_axis_backlash_plant,
             "cnc_axis_x_rigid": cnc_rigid_plant}[which]()
    os.makedirs(out_dir, exist_ok=True)
    failed = []
    for run in plant["runs"]:
        failed += validate(which, plant, run, exe, source_dir, out_dir)
    for f in failed:
        print("FAILED:", f)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
