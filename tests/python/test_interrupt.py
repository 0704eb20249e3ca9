"""Ctrl-C during a long call: a real SIGINT sent to a child python running a
realtime run (and one running a lockstep run over a pty with the reference
controller) ends the run cleanly, raises KeyboardInterrupt there, and leaves
the recording complete, read back here by a process of its own."""
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import cadmus

ROOT = pathlib.Path(__file__).resolve().parents[2]

CHILD = r"""
import json, sys, threading
import cadmus
path, record = sys.argv[1], sys.argv[2]
session = cadmus.open(path, record=record, duration=600, controller_output=record + ".controller.log")
ticks = [0]
def count():  # runs only if run() has let go of the GIL
    while True:
        ticks[0] += 1
        threading.Event().wait(0.01)
threading.Thread(target=count, daemon=True).start()
session.start()
print("started", flush=True)
try:
    session.run()
    outcome = "returned"
except KeyboardInterrupt:
    outcome = "KeyboardInterrupt"
r = session.report
print(json.dumps({"outcome": outcome, "status": r.status.name, "reason": r.reason, "steps": r.steps,
                  "ticks": ticks[0], "recordings": [[x.path, x.written, x.lost] for x in r.recordings]}), flush=True)
"""


def interrupted_run(scenario, record, tmp_path):
    env = dict(os.environ)
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(scenario), str(record)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=env)
    assert child.stdout.readline().strip() == "started"
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:  # some records on disk: the run is under way
        if record.exists() and record.stat().st_size > 4096:
            break
        time.sleep(0.05)
    time.sleep(0.2)
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=60)
    assert child.returncode == 0, err
    return json.loads(out.strip().splitlines()[-1])


def test_sigint_ends_a_realtime_run_cleanly_with_the_recording_intact(tmp_path):
    scenario = tmp_path / "realtime.yaml"
    scenario.write_text(f"plant: {ROOT / 'scenarios' / 'spindle' / 'spindle_ode.yaml'}\n"
                        "clock: {mode: realtime}\ninputs: {torque_command: 5}\nduration: 600\n")
    record = tmp_path / "run.cadlog"
    result = interrupted_run(scenario, record, tmp_path)
    assert result["outcome"] == "KeyboardInterrupt"
    assert result["status"] == "interrupted", result
    assert 0 < result["steps"] < 600000
    assert result["ticks"] > 3, "the other Python thread ran during run()"
    rec = cadmus.read_recording(record)
    assert rec.complete and rec.records_lost == 0
    assert len(rec) == result["steps"] + 1 == result["recordings"][0][1]


def test_sigint_ends_a_lockstep_run_over_a_pty(tmp_path):
    record = tmp_path / "pty.cadlog"
    result = interrupted_run(ROOT / "scenarios" / "spindle" / "scenario_lockstep_pty.yaml", record, tmp_path)
    assert result["outcome"] == "KeyboardInterrupt"
    assert result["status"] == "interrupted", result
    rec = cadmus.read_recording(record)
    assert rec.complete and len(rec) == result["steps"] + 1
