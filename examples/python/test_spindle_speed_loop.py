"""The spindle's speed loop (thesis chapter 5) with the board's firmware as the
controller: the reference PI controller over a pty in lockstep, a 5 N m load
step at 3 s once the ramp to 1200 rpm is done; the speed error must stay under
1 % from 0.5 s after the step."""
import numpy as np

import cadmus

REFERENCE = 125.66  # rad/s, 1200 rpm: spindle_pid.conf's axis0.reference.final


def test_speed_error_stays_under_one_percent_after_a_load_step(cadmus_session, scenarios, tmp_path):
    text = (scenarios / "spindle" / "scenario_lockstep_pty.yaml").read_text()
    # The scenario's pulsed load replaced by a step: duty 1 of a period longer than the run.
    text = text.replace("{source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}",
                        "{source: pulse, amplitude: 5, period: 1000, duty: 1, start: 3}")
    run = cadmus_session(yaml=text, folder=scenarios / "spindle", duration=5,
                         record=tmp_path / "spindle.cadlog",
                         controller_output=str(tmp_path / "controller.log"))
    run.run_until("load_torque > 0")
    assert abs(run.time_s - 3.0) < 0.01
    assert run.get("load_torque") == 5.0
    assert run.run() == cadmus.RunStatus.finished
    report = run.finish()
    assert report.status == cadmus.RunStatus.finished, report.reason
    assert report.controller_ending == "exited with 0"

    rec = cadmus.read_recording(tmp_path / "spindle.cadlog")
    assert rec.complete and rec.unit("omega") == "rad/s"
    t, omega = rec.time, rec["omega"]
    error = np.abs(omega - REFERENCE) / REFERENCE
    assert np.max(error[t >= 3.5]) < 0.01
    # The step is felt: the speed dips before the integrator catches up.
    assert np.min(omega[(t >= 3.0) & (t < 3.5)]) < REFERENCE - 0.05
