"""pytest fixtures and a marker for hardware-in-the-loop tests (docs/python.md).

Load it with `pytest -p cadmus.pytest_plugin`, or in a conftest.py:

    pytest_plugins = ["cadmus.pytest_plugin"]

Fixtures (each a factory; what it opened or started is closed at the test's end):

    cadmus_session(path, **options)         -> cadmus.Session on a scenario (or
                                               cadmus_session(yaml=..., folder=...))
    cadmus_controller(session, command, ...) -> subprocess.Popen: a controller program
                                               started against the session's link
    cadmus_run(path, **options)             -> RecordedRun(report, recording): a scenario
                                               run to its end, recorded under tmp_path

Marker: @pytest.mark.realtime for a test that needs real time (a realtime or
scaled clock, a board); `pytest --no-realtime` or CADMUS_NO_REALTIME=1 skips them.
"""

import os
import signal
import subprocess
from collections import namedtuple

import pytest

import cadmus

RecordedRun = namedtuple("RecordedRun", ["report", "recording", "session"])


def pytest_addoption(parser):
    group = parser.getgroup("cadmus")
    group.addoption("--no-realtime", action="store_true", default=False,
                    help="skip tests marked realtime (they need a quiet machine or a board)")


def pytest_configure(config):
    config.addinivalue_line("markers", "realtime: the test needs real time (a realtime clock or a board); "
                                       "skipped with --no-realtime or CADMUS_NO_REALTIME=1")


def pytest_collection_modifyitems(config, items):
    if not (config.getoption("--no-realtime") or os.environ.get("CADMUS_NO_REALTIME") == "1"):
        return
    skip = pytest.mark.skip(reason="needs real time (--no-realtime or CADMUS_NO_REALTIME=1)")
    for item in items:
        if "realtime" in item.keywords:
            item.add_marker(skip)


@pytest.fixture
def cadmus_session():
    """cadmus_session(path, **options) or cadmus_session(yaml=text, folder=dir, **options):
    an opened cadmus.Session, finished when the test ends (its recording closed)."""
    opened = []

    def open_session(path=None, *, yaml=None, folder=".", plant=False, **options):
        if yaml is not None:
            session = cadmus.open_text(yaml, str(folder), **options)
        elif plant:
            session = cadmus.open_plant(str(path), **options)
        else:
            session = cadmus.open(str(path), **options)
        opened.append(session)
        return session

    yield open_session
    for session in opened:
        session.finish()


def _fill(argument, session):
    return (argument.replace("{device}", session.controller_device)
            .replace("{port}", str(session.link_port)))


@pytest.fixture
def cadmus_controller(tmp_path):
    """cadmus_controller(session, ["./firmware", "--serial", "{device}"], cwd=None):
    starts the session (its link open), then the program, {device} and {port}
    replaced by the pty or serial device and the UDP port; the program's output
    goes to tmp_path/controller-N.log. At the test's end it gets SIGTERM, then
    SIGKILL after 5 s."""
    started = []

    def start(session, command, cwd=None, env=None):
        session.start()
        log = open(tmp_path / f"controller-{len(started)}.log", "wb")
        process = subprocess.Popen([_fill(str(a), session) for a in command], cwd=cwd, env=env,
                                   stdout=log, stderr=subprocess.STDOUT)
        process.log_path = log.name
        started.append((process, log))
        return process

    yield start
    for process, log in started:
        if process.poll() is None:
            process.send_signal(signal.SIGTERM)
            try:
                process.wait(5)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        log.close()


@pytest.fixture
def cadmus_run(tmp_path):
    """cadmus_run(path, **options): the scenario run to its end, recorded to
    tmp_path/run.cadlog unless `record` is given; returns RecordedRun(report,
    recording, session), the recording read back as numpy arrays."""

    def run(path=None, *, yaml=None, folder=".", **options):
        options.setdefault("record", str(tmp_path / "run.cadlog"))
        if yaml is not None:
            session = cadmus.open_text(yaml, str(folder), **options)
        else:
            session = cadmus.open(str(path), **options)
        with session:
            session.run()
        report = session.report
        return RecordedRun(report, cadmus.read_recording(options["record"]), session)

    return run
