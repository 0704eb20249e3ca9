"""The Python module on the spindle plant, offline: stepping, conditions, sets
and the monitor's other changes, the report, the recording read back, and
every kind of bad input as an exception with the command line's own text."""
import os
import pathlib
import subprocess
import threading

import numpy as np
import pytest

import cadmus

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPINDLE = ROOT / "scenarios" / "spindle"
CLI = os.environ.get("CADMUS_EXE", "cadmus")
OFFLINE = "plant: spindle_ode.yaml\nclock: {mode: offline}\nduration: 1\n"
LOAD = "disturbances:\n  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 0.5}\n"


def offline(extra="", **options):
    return cadmus.open_text(OFFLINE + extra, SPINDLE, **options)


def test_steps_exactly_the_asked_periods_and_runs_to_the_end():
    s = offline("inputs: {torque_command: 10}\n")
    assert s.step(5) == cadmus.RunStatus.running
    assert s.steps == 5 and s.time_s == pytest.approx(0.005)
    assert s.step(994) == cadmus.RunStatus.running
    assert s.step(10) == cadmus.RunStatus.finished
    assert s.steps == 1000
    report = s.finish()
    assert report.status == cadmus.RunStatus.finished and report.status.name == "finished"
    assert report.steps == 1000 and report.simulated_s == pytest.approx(1.0)
    assert report.clock == "offline" and report.compute.count == 1000
    assert s.report is not None and s.report.steps == 1000


def test_run_until_stops_at_the_first_step_where_it_holds():
    s = offline("inputs: {torque_command: 20}\n")
    assert s.run_until("omega > 100") == cadmus.RunStatus.running
    omega = s["omega"]
    assert omega > 100
    s.step()
    assert s.get("omega") > omega
    with pytest.raises(cadmus.ValidationError, match="speed"):
        s.run_until("speed > 3")


def test_variables_and_their_units_kinds_and_ranges():
    s = offline()
    names = [v.name for v in s.variables]
    assert "omega" in names and "torque_command" in names
    tc = s.variable("torque_command")
    assert (tc.unit, tc.kind, tc.min, tc.max) == ("N m", "input", -35.0, 35.0)
    assert s.variable("omega").kind == "state"
    assert s.columns[0] == "time_s" and "omega" in s.columns


def test_sets_and_overrides_as_keyword_arguments(tmp_path):
    s = offline(sets={"torque_command": 12.5}, duration=0.2, seed=7, record=tmp_path / "r.csv")
    assert s["torque_command"] == 12.5
    s.run()
    report = s.finish()
    assert report.steps == 200 and report.seed == 7
    formats = sorted(r.format for r in report.recordings)
    assert formats == ["cadlog", "csv"]
    assert (tmp_path / "r.csv").is_file() and (tmp_path / "r.csv.cadlog").is_file()


def test_a_set_during_the_run_is_an_event_in_the_report_and_the_recording(tmp_path):
    s = offline(record=tmp_path / "run.cadlog")
    s.set("torque_command", 10.0)  # before the start: the initial value, no event
    s.step(100)
    s["torque_command"] = -10.0
    s.offset("torque_command", 2.5)
    s.run()
    report = s.finish()
    assert [(e.step, e.source, e.text) for e in report.events] == [
        (100, cadmus.EventSource.api, "set torque_command = -10"),
        (100, cadmus.EventSource.api, "offset torque_command by 2.5")]
    rec = cadmus.read_recording(tmp_path / "run.cadlog")
    assert rec.complete and rec.records_lost == 0
    assert [e.text for e in rec.events] == ["set torque_command = -10", "offset torque_command by 2.5"]
    assert rec.events[0].kind == "set_variable" and rec.events[1].time_s == pytest.approx(0.1)
    assert len(rec) == 1001 and rec.names[0] == "time_s" and rec.units[0] == "s"
    assert np.allclose(rec.time, np.arange(1001) * 0.001)
    command = rec["torque_command"]
    assert np.all(command[1:101] == 10.0) and np.all(command[102:] == -7.5)
    assert rec["omega"][-1] == pytest.approx(s["omega"])
    assert rec.unit("omega") == "rad/s"
    with pytest.raises(KeyError, match="no column 'omeg'"):
        rec["omeg"]


def test_scale_removes_a_disturbance_and_a_fault_needs_a_sensor_register():
    plain, scaled = offline(LOAD), offline(LOAD)
    scaled.scale("load_torque", 0.0)
    plain.step(550)
    scaled.step(550)
    assert plain["load_torque"] == 10.0 and scaled["load_torque"] == 0.0
    with pytest.raises(cadmus.ValidationError, match="omega is a state, not a disturbance"):
        scaled.scale("omega", 2.0)
    assert scaled.sensor_registers == []
    with pytest.raises(cadmus.ValidationError, match="not a sensor register of this scenario"):
        scaled.fault(1, "bias", 1.0)
    with pytest.raises(cadmus.ValidationError, match="no such sensor register"):
        scaled.fault("omega", "bias", 1.0)
    with pytest.raises(TypeError, match="not float"):
        scaled.fault(1.5, "bias", 1.0)


def test_a_refused_value_says_why_as_the_command_line_does(tmp_path):
    s = offline()
    with pytest.raises(cadmus.ValidationError) as refused:
        s.set("torque_command", 50.0)
    assert str(refused.value) == "set torque_command: 50 is outside the range [-35, 35] N m"
    assert s["torque_command"] == 0.0, "nothing applied, not even clamped"
    assert isinstance(refused.value, ValueError) and isinstance(refused.value, cadmus.Error)
    assert refused.value.code == "validation" and refused.value.file is None
    with pytest.raises(cadmus.ValidationError, match="an output cannot be set"):
        s.set("speed_rpm", 1.0)
    with pytest.raises(cadmus.ValidationError, match="did you mean 'omega'"):
        s.get("omegaa")
    with pytest.raises(TypeError):
        s.set("torque_command", "fast")
    with pytest.raises(TypeError, match="unexpected keyword argument 'duraton'"):
        offline(duraton=3)
    # The same override from Python and from `cadmus run --set`: the same words.
    with pytest.raises(cadmus.ValidationError) as python_side:
        offline(sets={"torque_command": 99})
    scenario = tmp_path / "scenario.yaml"
    scenario.write_text(OFFLINE.replace("spindle_ode.yaml", str(SPINDLE / "spindle_ode.yaml")))
    cli = subprocess.run([CLI, "run", str(scenario), "--set", "torque_command=99"], capture_output=True, text=True)
    assert cli.returncode != 0
    assert python_side.value.cli_text() in cli.stderr


def test_problems_in_a_file_carry_file_line_and_column_and_the_cli_text(tmp_path):
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(f"plant: {SPINDLE / 'spindle_ode.yaml'}\nclock: {{mode: offline}}\nduration: 1\n"
                        "stop_when: [omeg > 3]\ninputs: {torque_comand: 3}\n")
    with pytest.raises(cadmus.ValidationError) as caught:
        cadmus.open(scenario)
    e = caught.value
    assert (e.file, e.line, e.column) == (str(scenario), 4, 13)
    assert [(d.line, d.column) for d in e.diagnostics] == [(4, 13), (5, 10)]
    assert "did you mean 'torque_command'" in e.diagnostics[1].message
    cli = subprocess.run([CLI, "run", str(scenario)], capture_output=True, text=True)
    assert cli.returncode != 0
    assert cli.stderr.strip() == e.cli_text() == str(e)


def test_each_kind_of_problem_is_its_own_exception_class(tmp_path):
    with pytest.raises(cadmus.FileNotFound, match="no such file") as missing:
        cadmus.open(tmp_path / "none.yaml")
    assert isinstance(missing.value, FileNotFoundError)
    broken = tmp_path / "broken.yaml"
    broken.write_text("plant: spindle_ode.yaml\nrecord: {file: [unclosed\n")
    with pytest.raises(cadmus.ParseError) as parse:
        cadmus.open(broken)
    assert parse.value.file == str(broken) and parse.value.line >= 2
    with pytest.raises(cadmus.CompileError) as compile_error:
        cadmus.open_plant(ROOT / "tests" / "plantdef" / "compile_error" / "misspelt.yaml", duration=1)
    assert "misspelt.yaml:17:21:" in compile_error.value.message  # the compiler's words, at the YAML's line
    s = offline()
    s.run()
    s.finish()
    with pytest.raises(cadmus.StateError, match="the run has ended"):
        s.set("torque_command", 1.0)


def test_a_plant_that_blows_up_fails_the_run_and_the_interpreter_lives_on():
    s = cadmus.open_plant(ROOT / "tests" / "plantdef" / "compile_error" / "nan_at_one_second.yaml", duration=3)
    assert s.run() == cadmus.RunStatus.failed
    report = s.finish()
    assert report.status == cadmus.RunStatus.failed and "y" in report.reason
    assert report.simulated_s == pytest.approx(1.0, abs=0.02)


def test_long_calls_release_the_gil_and_pause_and_stop_work_from_another_thread():
    s = cadmus.open_text("plant: spindle_ode.yaml\nclock: {mode: realtime}\nduration: 30\n", SPINDLE)
    seen = {"ticks": 0, "refused": None}

    def watcher():
        while s.progress["steps"] < 200:  # Python runs here while run() steps
            seen["ticks"] += 1
            threading.Event().wait(0.002)
        try:
            s.get("omega")  # the stepping thread owns the plant now
        except cadmus.StateError as e:
            seen["refused"] = str(e)
        s.pause()

    t = threading.Thread(target=watcher)
    t.start()
    assert s.run() == cadmus.RunStatus.running  # paused
    t.join()
    assert s.steps >= 200 and seen["ticks"] > 5
    assert "stepping in another thread" in seen["refused"]
    stopper = threading.Timer(0.1, s.stop)
    stopper.start()
    assert s.run() == cadmus.RunStatus.stopped
    assert s.finish().reason == "stopped through the API"
