"""The Python module over the real links: UDP and Protoc16 over a pty pair in
lockstep, with the project's reference controller and with a controller
written outside the project in plain Python; sensor faults from Python; a
controller that dies and links that cannot open as statuses and exceptions."""
import os
import pathlib
import socket
import sys

import numpy as np
import pytest

import cadmus

pytest_plugins = ["cadmus.pytest_plugin"]

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPINDLE = ROOT / "scenarios" / "spindle"
ANTENNA = ROOT / "scenarios" / "antenna"


def without_controller(path):
    """The scenario's text up to its `controller:` section (the last one in these files)."""
    text = path.read_text()
    return text[:text.index("\ncontroller:")] + "\n"


def test_udp_lockstep_with_the_reference_controller_and_a_sensor_fault(cadmus_session, tmp_path):
    s = cadmus_session(SPINDLE / "scenario_lockstep_udp.yaml", record=tmp_path / "udp.cadlog",
                       controller_output=str(tmp_path / "controller.log"))
    assert [r.variable for r in s.sensor_registers] == ["omega", "theta"]
    s.start()
    assert s.link_port > 0 and s.connect_to == f"UDP port {s.link_port}"
    assert s.step(2800) == cadmus.RunStatus.running
    settled = s["omega"]
    assert settled == pytest.approx(125.66, rel=0.01)
    s.fault("omega", "bias", 20.0)  # by the variable the register reads
    with pytest.raises(cadmus.ValidationError, match="is not bias, gain, frozen, noise or none"):
        s.fault(1, "drift", 1.0)
    assert s.run() == cadmus.RunStatus.finished
    report = s.finish()
    assert [e.text for e in report.events] == ["sensor register 1: bias 20"]
    assert report.link["steps_requested"] >= report.steps - 1 and report.link["malformed_datagrams"] == 0
    assert report.registers["refused_writes"] == 0
    assert report.controller_ending == "exited with 0"
    rec = cadmus.read_recording(tmp_path / "udp.cadlog")
    t, omega = rec.time, rec["omega"]
    assert np.mean(omega[(t > 4.0) & (t < 4.5)]) < settled - 10.0, "the controller follows the biased reading"
    assert [e.kind for e in rec.events] == ["sensor_fault"]


def test_pty_lockstep_with_a_controller_written_outside_the_project(cadmus_session, cadmus_controller, tmp_path):
    # The course's student controller: Python, termios and Protoc16 by hand.
    s = cadmus_session(yaml=without_controller(ANTENNA / "antenna_lockstep_pty.yaml"), folder=ANTENNA,
                       duration=8, record=tmp_path / "pass.cadlog")
    assert not s.starts_controller
    student = cadmus_controller(s, [sys.executable, ROOT / "tests" / "controllers" / "antenna_student.py",
                                    "{device}", "0.005"])
    assert s.controller_device.startswith("/dev/pts/")
    assert s.run() == cadmus.RunStatus.finished
    report = s.finish()
    assert report.steps == 1600 and report.link["garbage_bytes"] == 0
    assert student.wait(10) == 0, open(student.log_path).read()
    rec = cadmus.read_recording(tmp_path / "pass.cadlog")
    assert rec.complete and len(rec) == 801  # record every 2nd step
    assert np.max(rec["signal"][rec.time > 4]) > 5.0


def test_a_controller_that_dies_ends_the_run_with_a_status(cadmus_session, tmp_path):
    s = cadmus_session(SPINDLE / "scenario_lockstep_udp.yaml", record="",
                       controller=["sh", "-c", "exit 3"])
    status = s.run()
    assert status in (cadmus.RunStatus.failed, cadmus.RunStatus.stalled)
    report = s.finish()
    assert report.status == status and report.controller_ending == "exited with 3"
    assert report.steps == 0


def test_links_that_cannot_open_are_exceptions(cadmus_session):
    # A device that is not there is refused when the session opens; one that is there
    # but is no serial line, when the link opens.
    with pytest.raises(cadmus.ValidationError, match="serial device '/dev/no-such-adapter' does not exist"):
        cadmus_session(yaml=without_controller(SPINDLE / "scenario_lockstep_pty.yaml").replace(
            "device: pty", "device: /dev/no-such-adapter"), folder=SPINDLE, record="")
    bad_device = cadmus_session(yaml=without_controller(SPINDLE / "scenario_lockstep_pty.yaml").replace(
        "device: pty", "device: /dev/null"), folder=SPINDLE, record="")
    with pytest.raises(cadmus.LinkOpenError, match="/dev/null"):
        bad_device.start()
    taken = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    taken.bind(("127.0.0.1", 0))
    try:
        port = taken.getsockname()[1]
        busy = cadmus_session(yaml=without_controller(SPINDLE / "scenario_lockstep_udp.yaml").replace(
            "port: 0 ", f"port: {port} "), folder=SPINDLE, record="")
        with pytest.raises(cadmus.BindError, match=str(port)):
            busy.step()
    finally:
        taken.close()
    assert os.getpid() > 0  # still here
