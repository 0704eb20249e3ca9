"""The satellite-tracking antenna (thesis section 4.3) with its reference
controller over a pty in lockstep: a calm start, then from 15 s the wind's
strength raised to the thesis's 30 m/s; once acquired, the received signal
must stay above 5 V through the gust."""
import numpy as np

import cadmus

STEP_S = 0.005  # the scenario's sampling period


def test_signal_stays_above_5_volts_through_a_wind_gust(cadmus_session, scenarios, tmp_path):
    run = cadmus_session(scenarios / "antenna" / "antenna_lockstep_pty.yaml", duration=40,
                         sets={"wind_strength": 5}, record=tmp_path / "pass.cadlog",
                         controller_output=str(tmp_path / "controller.log"))
    assert run.variable("signal").unit == "V"
    assert run.run_until("signal > 5") == cadmus.RunStatus.running
    acquired_s = run.time_s
    run.step(round((15.0 - run.time_s) / STEP_S))
    run.set("wind_strength", 30)  # acts from the wind's next change
    assert run.run() == cadmus.RunStatus.finished
    report = run.finish()
    assert [e.text for e in report.events] == ["set wind_strength = 30"]

    rec = cadmus.read_recording(tmp_path / "pass.cadlog")
    t, signal, wind = rec.time, rec["signal"], rec["wind_speed"]
    assert np.max(wind[t < 15]) < 6.0
    assert np.max(wind[t >= 15]) > 10.0, "the gust came"
    tracking = t >= acquired_s + 5.0
    assert np.min(signal[tracking]) > 5.0
    assert report.score_values["above_5V"] > 0.95
