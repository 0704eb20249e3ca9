"""Cadmus, the hardware-in-the-loop simulator, from Python (docs/python.md).

    import cadmus
    with cadmus.open("scenarios/spindle/scenario_lockstep_udp.yaml", duration=3) as run:
        run.run_until("omega > 100")
        run.set("torque_command", 5.0)
        status = run.run()
    print(run.report.status, run.report.score_values)

Every cadmus problem is a cadmus.Error (a subclass per kind) carrying .file,
.line, .column and .message; long calls release the GIL, and Ctrl-C ends the
run cleanly (its recording closed) before KeyboardInterrupt goes on.
"""

from ._errors import *  # noqa: F401,F403  (the exception classes)
from ._errors import ERRORS as _ERRORS
from ._cadmus import (  # noqa: F401
    AppliedEvent,
    EventSource,
    LoggedEvent,
    Recording,
    RecordingReport,
    RunReport,
    RunStatus,
    ScoreValue,
    SensorRegister,
    Session,
    Timing,
    Variable,
    open,
    open_plant,
    open_text,
    read_recording,
)

__all__ = _ERRORS + [
    "AppliedEvent", "EventSource", "LoggedEvent", "Recording", "RecordingReport", "RunReport",
    "RunStatus", "ScoreValue", "SensorRegister", "Session", "Timing", "Variable",
    "open", "open_plant", "open_text", "read_recording",
]
