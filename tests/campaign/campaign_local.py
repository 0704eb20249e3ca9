#!/usr/bin/env python3
"""The local backend (docs/campaigns.md) on the spindle score scenario: a
campaign of 24 runs whose table is checked against each run's own recording
(read here with the csv module, no Cadmus code), the same table from one
worker and from two, resuming (missing and damaged results redone, complete
ones kept), a deliberate interruption resumed to the same table, a timed-out
and a failing run reported with their logs, and bad campaigns refused before
any run.

usage: campaign_local.py CADMUS SOURCE_DIR WORK_DIR"""
import csv
import math
import os
import shutil
import signal
import subprocess
import sys
import time

cadmus, source, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scenario = os.path.join(source, "tests", "scenarios", "spindle_score.yaml")
failures = []


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + (": " + detail if detail else ""))
    if not ok:
        failures.append(name)


def write(name, body):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(f"scenario: {scenario}\n" + body)
    return path


def campaign(path, *extra, **kw):
    return subprocess.run([cadmus, "campaign", path, *extra], capture_output=True, text=True, **kw)


def table(results):
    with open(os.path.join(results, "runs.csv")) as f:
        return list(csv.DictReader(f))


def text(path):
    with open(path) as f:
        return f.read()


SWEEP = """seed: 2026
repeat: 4
grid:
  torque_command: [10, 20, 30]
  omega: [0, 5]
random:
  load_torque: {uniform: [0, 4]}
metrics:
  mean_omega: score
  peak: {max_abs: omega, from: 0.1}
  last: {final: omega}
  fast: {fraction_above: omega, threshold: 50}
pass:
  - peak < 100
record: csv
"""

# 24 runs, two at a time.
main = write("sweep.yaml", SWEEP + "results: sweep\n")
p = campaign(main, "--jobs", "2")
rows = table(os.path.join(work, "sweep"))
check("campaign exit", p.returncode == 1, f"status {p.returncode} (some runs fail the rule peak < 100)")
check("24 rows", len(rows) == 24, str(len(rows)))
check("all finished", all(r["status"] == "finished" for r in rows), str({r["status"] for r in rows}))
check("seeds differ", len({r["seed"] for r in rows}) == 24)
check("draws in range", all(0 <= float(r["load_torque"]) < 4 for r in rows))
check("grid order", [r["torque_command"] for r in rows[:8]] == ["10"] * 8 and
      [r["omega"] for r in rows[:8]] == ["0"] * 4 + ["5"] * 4, str([(r["torque_command"], r["omega"]) for r in rows[:8]]))

# Each metric again from the run's own recording.
worst = 0.0
for r in rows:
    with open(os.path.join(work, "sweep", r["recording"])) as f:
        rec = list(csv.DictReader(f))
    omega = [(float(x["time_s"]), float(x["omega"])) for x in rec]
    peak = max(abs(w) for t, w in omega if t >= 0.1 - 1e-9)
    fast = sum(1 for _, w in omega if w > 50) / len(omega)
    for name, mine in (("peak", peak), ("last", omega[-1][1]), ("fast", fast)):
        worst = max(worst, abs(float(r[name]) - mine) / max(1.0, abs(mine)))
    verdict = "pass" if float(r["peak"]) < 100 else "fail"
    if r["verdict"] != verdict:
        check("verdict of run " + r["run"], False, f"{r['verdict']} with peak {r['peak']}")
check("metrics = recording", worst < 1e-9, f"largest relative difference {worst:.2e}")
check("a rule fails somewhere", any(r["verdict"] == "fail" for r in rows) and any(r["verdict"] == "pass" for r in rows))
summary = text(os.path.join(work, "sweep", "summary.md"))
passed = sum(r["verdict"] == "pass" for r in rows)
check("summary counts", f"24 runs: 24 complete ({passed} passed, {24 - passed} failed a rule), 0 failed to run" in summary,
      summary.splitlines()[6] if len(summary.splitlines()) > 6 else summary)
check("summary per metric", "| peak | 24 |" in summary and "worst runs" in summary)
check("logs", all(os.path.exists(os.path.join(work, "sweep", r["log"])) and "run finished" in
                  text(os.path.join(work, "sweep", r["log"])) for r in rows))

# One worker gives the same table (paths are relative to the results folder).
one = write("sweep1.yaml", SWEEP + "results: sweep1\n")
campaign(one, "--jobs", "1", "--quiet")
check("same table with one worker", table(os.path.join(work, "sweep1")) == rows)

# Resume: complete runs kept, a missing and a damaged result redone.
runs = os.path.join(work, "sweep", "runs")
os.remove(os.path.join(runs, "run-3.result"))
with open(os.path.join(runs, "run-17.result"), "w") as f:
    f.write("{not json")
before = os.path.getmtime(os.path.join(runs, "run-1.result"))
p = campaign(main, "--jobs", "2")
check("resume redoes two", "24 runs, 2 to do (22 already complete)" in p.stdout, p.stdout.splitlines()[0])
check("resume keeps the rest", os.path.getmtime(os.path.join(runs, "run-1.result")) == before)
check("resumed table", table(os.path.join(work, "sweep")) == rows)

# A deliberate interruption (SIGINT to the campaign and its workers, as Ctrl-C
# sends), then resumed: the table ends the same as the uninterrupted one's.
slow = SWEEP.replace("record: csv\n", "record: csv\nclock: \"scaled:2\"\n")
ref = write("slow_ref.yaml", slow.replace("repeat: 4", "repeat: 1") + "results: slow_ref\n")
campaign(ref, "--jobs", "2", "--quiet")
cut = write("slow.yaml", slow.replace("repeat: 4", "repeat: 1") + "results: slow\n")
proc = subprocess.Popen([cadmus, "campaign", cut, "--jobs", "2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                        text=True, start_new_session=True)
seen = ""
for _ in range(200):  # until the first result is in, at most 20 s
    if os.path.exists(os.path.join(work, "slow", "runs", "run-1.result")):
        break
    time.sleep(0.1)
os.killpg(proc.pid, signal.SIGINT)
out = proc.communicate(timeout=120)[0]
check("interrupted status", proc.returncode == 130, f"status {proc.returncode}: {out[-300:]}")
cut_rows = table(os.path.join(work, "slow"))
check("nothing passed that did not run", all(r["verdict"] == "-" for r in cut_rows if r["status"] != "finished")
      and any(r["status"] != "finished" for r in cut_rows), str([r["status"] for r in cut_rows]))
p = campaign(cut, "--jobs", "2", "--quiet")
check("resumed after interruption", table(os.path.join(work, "slow")) == table(os.path.join(work, "slow_ref")),
      p.stdout[-300:])

# A run past its timeout and a run that cannot start: reported with their
# logs, never counted as passed.
late = write("late.yaml", "clock: \"scaled:1\"\nduration: 30\ntimeout: 0.5\nseed: 1\nrepeat: 2\nresults: late\n")
p = campaign(late, "--jobs", "2")
late_rows = table(os.path.join(work, "late"))
check("timeout exit", p.returncode == 1, str(p.returncode))
check("timed out", [r["status"] for r in late_rows] == ["timeout", "timeout"] and
      all(r["verdict"] == "-" for r in late_rows), str(late_rows))
late_summary = text(os.path.join(work, "late", "summary.md"))
check("timeout in summary", "## Runs that failed" in late_summary and "runs/run-1.log" in late_summary
      and "no end after 0.5 s" in late_summary, late_summary[-400:])
check("timeout in its log", "cadmus campaign: timeout: no end after 0.5 s" in
      text(os.path.join(work, "late", late_rows[0]["log"])))
broken = write("broken.yaml", "controller: [./no_such_controller, \"{device}\"]\nresults: broken\n")
p = campaign(broken)
# A controller that cannot be found is refused when the campaign is checked, before any run.
check("missing controller refused", p.returncode == 1 and
      "cannot start controller './no_such_controller'" in p.stdout + p.stderr and
      not os.path.exists(os.path.join(work, "broken", "runs.csv")), p.stdout + p.stderr)

# Bad campaigns: refused at their line before any run, no results written.
for name, body, expect in [
    ("typo.yaml", "grid:\n  torque_comand: [1, 2]\nresults: typo\n", "typo.yaml:3:3: grid parameter 'torque_comand'"),
    ("empty.yaml", "grid: {}\nresults: empty\n", "empty.yaml:2:7: grid is empty"),
    ("metric.yaml", "metrics:\n  peak: {max_abs: omega}\npass: [\"peek < 1\"]\nresults: metric\n",
     "metric.yaml:4:8: pass rule 'peek < 1': no metric 'peek'"),
]:
    path = write(name, body)
    p = campaign(path)
    check("refused " + name, p.returncode == 1 and expect in p.stderr, p.stderr.strip())
    check("nothing run for " + name, not os.path.exists(os.path.join(work, body.split("results: ")[1].strip())))

print("campaign local:", "ok" if not failures else "FAILED " + ", ".join(failures))
sys.exit(1 if failures else 0)
