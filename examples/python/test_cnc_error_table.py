"""The 3-axis CNC milling centre (thesis chapter 6): the sample part under the
heavy cutting load, with the per-axis controller over a pty in lockstep, with
backlash and without; the table's position errors (RMS and largest, in um)
must stay under a bound, and backlash must not make them smaller."""
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import cadmus

AXES = ("x", "y", "z")
BOUND_UM = {"rms": 40.0, "max": 80.0}  # the README's heavy-load table is 27-34 um RMS, 59-68 um at most


@pytest.fixture(scope="module")
def part(tmp_path_factory):
    """The scenario's files copied out with their cutting forces made there."""
    folder = tmp_path_factory.mktemp("cnc")
    source = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "cnc"
    for name in ("cnc_3axis.yaml", "scenario_part_heavy.yaml", "sample_part.ngc"):
        shutil.copy(source / name, folder)
    cli = os.environ.get("CADMUS_EXE", "cadmus")
    subprocess.run([cli, "cutting-forces", "--load", "heavy", "--out-dir", str(folder / "forces")],
                   check=True, stdout=subprocess.DEVNULL)
    return folder


def error_table(rec):
    table = {}
    for axis in AXES:
        e = rec["error_" + axis] * 1e6
        table[axis] = {"rms": float(np.sqrt(np.mean(e * e))), "max": float(np.max(np.abs(e)))}
    return table


def test_table_errors_stay_under_the_bound(cadmus_run, part, tmp_path):
    rows = {}
    for backlash in ("on", "off"):
        sets = {} if backlash == "on" else {"backlash": 0}
        done = cadmus_run(part / "scenario_part_heavy.yaml", sets=sets,
                          record=str(tmp_path / f"backlash_{backlash}.cadlog"),
                          controller_output=str(tmp_path / f"controller_{backlash}.log"))
        assert done.report.status == cadmus.RunStatus.finished, done.report.reason
        assert done.recording.complete and done.recording.unit("error_x") == "m"
        assert len(done.recording) == done.report.steps + 1
        rows[backlash] = error_table(done.recording)
    for axis in AXES:
        for stat, bound in BOUND_UM.items():
            assert rows["on"][axis][stat] < bound, (axis, stat, rows)
        assert rows["off"][axis]["rms"] <= rows["on"][axis]["rms"], (axis, rows)
