"""The antenna scenario's reference result (scenarios/antenna/README.md,
"Expected results"): the whole pass over a pty pair in lockstep with the
reference controller, then the same through `cadmus grade`, one-axis mode and
a 10 ms sampling period.

Bounds, and why: the signal is 10 exp(-(e_az^2 + e_el^2) / 0.04^2) V (thesis
eq. 4.3), so a mean above 9.5 V needs the pointing error well inside 0.04 rad
for nearly the whole pass; the reference controller's figures at 5 ms are
9.97 V mean, 0.998 of the steps above 5 V (the first second, slewing from east
onto the rising satellite, is below). Torques are within the 30 N m limit by
construction of the plant's envelope; a figure above it would be a plant bug.
The score must also agree with the recording: the CSV keeps every second step,
so its mean differs from the score's (every step) by the signal's change over
a step, far below 0.01 V."""
import csv
import json
import math
import os
import re
import subprocess
import sys
import time

cadmus, scenarios, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
scenario = os.path.join(scenarios, "antenna", "antenna_lockstep_pty.yaml")
failures = []


def check(name, ok, detail):
    print(("ok   " if ok else "FAIL ") + name + ": " + detail)
    if not ok:
        failures.append(name)


def run(tag, *extra, scenario_file=scenario):
    score_file = os.path.join(work, tag + ".json")
    record = os.path.join(work, tag + ".csv")
    p = subprocess.run([cadmus, "run", scenario_file, "--score-json", score_file, "--record", record, *extra],
                       capture_output=True, text=True)
    check(tag + " exit", p.returncode == 0, f"status {p.returncode}; {p.stdout[-400:]} {p.stderr[-400:]}")
    with open(score_file) as f:
        return json.load(f), record, p.stdout


def variant(name, *replacements, cut_at=None):
    """A copy of the scenario in the work folder, its plant named by absolute
    path, with text replaced (and cut before `cut_at`); returns its path."""
    with open(scenario) as f:
        text = f.read()
    text = text.replace("plant: antenna.yaml", "plant: " + os.path.join(scenarios, "antenna", "antenna.yaml"))
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new)
    if cut_at:
        text = text[:text.index(cut_at)]
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def column(record, name):
    with open(record) as f:
        rows = list(csv.DictReader(f))
    return [float(r[name]) for r in rows]


# The whole pass at 5 ms with wind up to 30 m/s.
score, record, out = run("pass")
check("mean signal", score["mean_signal"] > 9.5, f"{score['mean_signal']:.4f} V > 9.5 V")
check("above 5 V", score["above_5V"] > 0.98, f"{score['above_5V']:.4f} > 0.98")
check("rms error el", score["rms_error_el"] < 0.005, f"{score['rms_error_el']:.2e} rad < 5e-3 rad")
check("rms error az", score["rms_error_az"] < 0.01, f"{score['rms_error_az']:.2e} rad < 1e-2 rad")
for axis in ("az", "el"):
    peak = score["peak_torque_" + axis]
    check("peak torque " + axis, 0.0 < peak <= 30.0 + 1e-9, f"{peak:.3f} N m in (0, 30]")
check("wind blew", score["mean_wind"] > 5.0, f"mean wind {score['mean_wind']:.2f} m/s")
signal = column(record, "signal")
csv_mean = sum(signal) / len(signal)
check("score = recording", abs(csv_mean - score["mean_signal"]) < 0.01,
      f"CSV mean {csv_mean:.5f} V vs score {score['mean_signal']:.5f} V")
check("score printed", "score:" in out and "mean_signal" in out, "the summary lists the score")
t = column(record, "time_s")
pass_length = column(record, "pass_length")[-1]
check("whole pass", abs(pass_length - 155.2) < 0.05 and pass_length <= t[-1] < pass_length + 0.005 + 1e-9,
      f"the run stops at {t[-1]} s, the first step after the set at {pass_length:.4f} s")

# cadmus grade: run 1 repeats the settings above, so its figures must be the
# same to the last digit (a lockstep run does not depend on timing); a
# different wind seed must give a different wind.
grade_dir = os.path.join(work, "grade")
p = subprocess.run([cadmus, "grade", scenario, "--vary", "wind_seed=1,7", "--out-dir", grade_dir,
                    "--title", "reference controller"], capture_output=True, text=True)
check("grade exit", p.returncode == 0, f"status {p.returncode}; {p.stdout[-300:]} {p.stderr[-300:]}")
with open(os.path.join(grade_dir, "scorecard.csv")) as f:
    card = list(csv.DictReader(f))
check("grade rows", len(card) == 2 and all(r["status"] == "finished" for r in card), str(card))
if len(card) == 2:
    same = all(float(card[0][k]) == score[k] for k in score)
    check("grade repeats the run", same, f"{card[0]} vs {score}")
    check("seed changes the wind", float(card[1]["mean_wind"]) != float(card[0]["mean_wind"]),
          f"{card[0]['mean_wind']} vs {card[1]['mean_wind']}")
    check("scorecard text", "# Scorecard: reference controller" in p.stdout, "heading printed")

# A student's controller in Python (tests/controllers/antenna_student.py: the
# standard library only, a plain PID) graded on the same pass: it must finish
# and hold the satellite, and the scorecard must rank the reference controller,
# with its feed-forward and friction compensation, above it.
student = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "controllers", "antenna_student.py")
student_dir = os.path.join(work, "grade_student")
# Given by a path relative to where grade is typed, as an instructor would.
p = subprocess.run([cadmus, "grade", scenario, "--out-dir", student_dir, "--title", "student",
                    "--", sys.executable, os.path.basename(student), "{device}"],
                   capture_output=True, text=True, cwd=os.path.dirname(student))
check("student exit", p.returncode == 0, f"status {p.returncode}; {p.stdout[-300:]}")
with open(os.path.join(student_dir, "scorecard.csv")) as f:
    s_card = list(csv.DictReader(f))
if s_card:
    s_signal = float(s_card[0]["mean_signal"])
    check("student holds the satellite", s_card[0]["status"] == "finished" and s_signal > 9.0,
          f"{s_card[0]['status']}, mean signal {s_signal:.3f} V")
    check("reference ranks above", score["mean_signal"] > s_signal,
          f"reference {score['mean_signal']:.3f} V > student {s_signal:.3f} V")

# A controller that cannot be found is refused before any run, named.
p = subprocess.run([cadmus, "grade", scenario, "--out-dir", os.path.join(work, "grade_missing"),
                    "--", "./no_such_controller", "{device}"], capture_output=True, text=True)
check("grade: missing controller", p.returncode == 1 and "run 1/1" not in p.stdout
      and "the controller given for this run: cannot start controller './no_such_controller'" in p.stderr,
      p.stdout.splitlines()[0] if p.stdout else p.stderr)

# A mistyped --vary is refused before any run, named.
p = subprocess.run([cadmus, "grade", scenario, "--vary", "wind_sed=1,2", "--out-dir", os.path.join(work, "grade_typo")],
                   capture_output=True, text=True)
check("grade: mistyped vary", p.returncode == 1 and "--vary wind_sed: " in p.stderr
      and "has no variable 'wind_sed'; did you mean 'wind_seed'?" in p.stderr and "campaign.yaml" not in p.stderr
      and not os.path.exists(os.path.join(work, "grade_typo", "run-1.log")), p.stderr.strip())

# One-axis mode: the elevation follows the satellite exactly from the first
# step on (the record at t = 0 is the initial state, before any step).
score1, record1, _ = run("azimuth_only", "--set", "axis_mode=1")
check("one axis: elevation exact", max(abs(v) for v in column(record1, "error_el")[1:]) == 0.0,
      "error_el is 0 on every record after t = 0")
check("one axis: signal", score1["mean_signal"] > 9.5, f"{score1['mean_signal']:.4f} V")

# A 10 ms sampling period (solver: {step: 0.01} keeps the 0.1 ms internal step).
slow = variant("antenna_10ms.yaml", ("solver: {step: 0.005}", "solver: {step: 0.01}"),
               ('--period, "0.005"', '--period, "0.01"'))
score10, record10, out10 = run("period_10ms", scenario_file=slow)
check("10 ms steps", "15520 steps of 0.01 s" in out10, "15520 steps of 0.01 s in the summary")
check("10 ms signal", score10["mean_signal"] > 9.0, f"{score10['mean_signal']:.4f} V > 9 V")

# The orbit is a set of parameters: a steeper, slower orbit gives another pass,
# run to its own set; one that never rises is refused before the run, named.
score_o, record_o, _ = run("other_orbit", "--set", "inclination=1.4", "--set", "orbit_period=3000")
other_length = column(record_o, "pass_length")[-1]
check("other orbit", other_length > 200 and column(record_o, "time_s")[-1] >= other_length,
      f"pass of {other_length:.2f} s run to its end")
check("other orbit signal", score_o["mean_signal"] > 9.5, f"{score_o['mean_signal']:.4f} V")
p = subprocess.run([cadmus, "run", scenario, "--check", "--set", "altitude=100e3", "--set", "inclination=0.5",
                    "--set", "node_longitude=1.5707963"], capture_output=True, text=True)
check("orbit that never rises", p.returncode == 1 and "the orbit never rises" in p.stderr,
      f"status {p.returncode}: {p.stderr.strip()}")

# The same pass over UDP on loopback (one datagram per period carries both
# torques and the five reads): the same figures to the last digit.
udp = variant("antenna_udp.yaml", ("link: {transport: serial, device: pty, baud: 115200}", "link: {transport: udp, port: 0}"),
              ('--serial, "{device}"', '--udp, "127.0.0.1:{port}"'))
score_udp, _, out_udp = run("udp", scenario_file=udp)
check("udp link", "link udp" in out_udp, "the run went over UDP")
check("udp: same pass", score_udp == score, f"{score_udp} vs {score}")

# A controller started by hand, as a board is: without `controller:` the run
# waits for the first commands past the stall timeout (5 s) and prints the
# device to connect to; the result is the same pass to the last digit.
external = variant("antenna_external.yaml", cut_at="controller:\n  command")
ext_score = os.path.join(work, "external.json")
sim = subprocess.Popen([cadmus, "run", external, "--score-json", ext_score], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
header = ""
while "waiting for" not in header and len(header) < 4000:
    line = sim.stdout.readline()
    if not line:
        break
    header += line
device = re.search(r"waiting for the controller's first commands on (/dev/\S+)", header)
check("external: device printed", device is not None, header.strip())
if device:
    time.sleep(6.0)
    ctl = subprocess.run(["cadmus_antenna_controller", "--serial", device.group(1), "--period", "0.005"],
                         capture_output=True, text=True, timeout=600)
    rest = sim.communicate(timeout=600)[0]
    check("external: finished", sim.returncode == 0 and "run finished" in rest, rest[-300:])
    with open(ext_score) as f:
        check("external: same pass", json.load(f) == score, "score equal to the controller-started run's")
else:
    sim.kill()

print("antenna pass:", "ok" if not failures else "FAILED " + ", ".join(failures))
sys.exit(1 if failures else 0)
