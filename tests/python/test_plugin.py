"""The pytest plugin seen from a test suite of its own (pytester): the realtime
marker skipped on request, a session left open by a test finished by the
fixture (its recording then complete), the recorded-run fixture, and a
controller process ended at teardown."""
import pathlib

import cadmus

pytest_plugins = ["pytester"]

SPINDLE = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "spindle"


def test_the_realtime_marker_is_skipped_on_request(pytester):
    pytester.makepyfile("""
        import pytest

        @pytest.mark.realtime
        def test_needs_time():
            pass

        def test_plain():
            pass
    """)
    assert pytester.runpytest("-p", "cadmus.pytest_plugin").parseoutcomes() == {"passed": 2}
    assert pytester.runpytest("-p", "cadmus.pytest_plugin", "--no-realtime").parseoutcomes() == \
        {"passed": 1, "skipped": 1}
    markers = pytester.runpytest("-p", "cadmus.pytest_plugin", "--markers").stdout.str()
    assert "realtime: the test needs real time" in markers


def test_fixtures_finish_what_a_test_left_open(pytester, tmp_path):
    record = tmp_path / "left_open.cadlog"
    pytester.makepyfile(f"""
        import cadmus

        SCENARIO = "plant: spindle_ode.yaml\\nclock: {{mode: offline}}\\nduration: 1\\n"

        def test_leaves_it_running(cadmus_session):
            s = cadmus_session(yaml=SCENARIO, folder={str(SPINDLE)!r}, record={str(record)!r})
            s.step(10)   # no finish(): the fixture's job

        def test_recorded_run(cadmus_run):
            done = cadmus_run(yaml=SCENARIO, folder={str(SPINDLE)!r}, sets={{"torque_command": 3}})
            assert done.report.status == cadmus.RunStatus.finished
            assert len(done.recording) == 1001 and done.recording.complete
            assert done.recording["torque_command"][-1] == 3.0

        def test_controller_ended_at_teardown(cadmus_session, cadmus_controller):
            s = cadmus_session(yaml=SCENARIO, folder={str(SPINDLE)!r})
            p = cadmus_controller(s, ["sleep", "60"])
            assert p.poll() is None
            open({str(tmp_path / "pid")!r}, "w").write(str(p.pid))
    """)
    assert pytester.runpytest("-p", "cadmus.pytest_plugin").parseoutcomes() == {"passed": 3}
    rec = cadmus.read_recording(record)
    assert rec.complete and len(rec) == 11, "finished at teardown: ended where the test left it"
    pid = int((tmp_path / "pid").read_text())
    assert not pathlib.Path(f"/proc/{pid}").exists() or \
        pathlib.Path(f"/proc/{pid}/stat").read_text().split()[2] == "Z"
