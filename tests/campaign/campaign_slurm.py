#!/usr/bin/env python3
"""The Slurm backend (docs/campaigns.md) on a real single-node cluster that
this test starts in a temporary folder and stops afterwards (slurm_cluster.py):
a campaign of 30 runs as one job array gives the same runs.csv as the local
backend; runs removed are resubmitted and only they; a job cancelled halfway
(the deliberate interruption) resumes to the same table as an uninterrupted
local campaign; an unreachable scheduler is refused before anything is
written. Exit status 77 (skipped) only when a daemon cannot start, with the
daemon and its reason printed.

usage: campaign_slurm.py CADMUS SOURCE_DIR WORK_DIR"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from slurm_cluster import Cluster, ClusterUnavailable, free_port  # noqa: E402

cadmus, source, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scenario = os.path.join(source, "tests", "scenarios", "spindle_score.yaml")
failures = []


def check(name, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + name + (": " + detail if detail else ""))
    sys.stdout.flush()
    if not ok:
        failures.append(name)


def write(name, body):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(f"scenario: {scenario}\n" + body)
    return path


def table(results):
    with open(os.path.join(work, results, "runs.csv")) as f:
        return list(csv.DictReader(f))


SWEEP = """seed: 17
repeat: 5
grid:
  torque_command: [10, 20, 30]
  omega: [0, 5]
random:
  load_torque: {normal: [2, 0.5]}
metrics:
  mean_omega: score
  peak: {max_abs: omega, from: 0.1}
pass: ["peak < 100"]
"""

cluster = Cluster()
# Nothing listens on these ports: sbatch would fail, so the campaign must stop first.
with open(cluster.path("unreachable.conf"), "w") as f:
    f.write(cluster.config(free_port(), free_port(), timeout=2))


def campaign(path, *extra, env=None, timeout=600):
    return subprocess.run([cadmus, "campaign", path, *extra], capture_output=True, text=True,
                          env=env or cluster.env, timeout=timeout)


try:
    try:
        cluster.start()
    except ClusterUnavailable as e:
        print(f"SKIP: the test's Slurm cluster cannot start: {e}")
        sys.exit(77)

    no_ctl = dict(cluster.env, SLURM_CONF=cluster.path("unreachable.conf"))
    lost = write("lost.yaml", SWEEP + "results: lost\n")
    p = campaign(lost, "--backend", "slurm", "--wait", env=no_ctl, timeout=120)
    check("unreachable scheduler refused", p.returncode == 1 and "the Slurm scheduler cannot be reached" in p.stderr,
          p.stderr.strip()[-300:])
    check("nothing written for it", not os.path.exists(os.path.join(work, "lost")))

    # The same campaign on both backends.
    local = write("local.yaml", SWEEP + "results: local\n")
    campaign(local, "--jobs", "2", "--quiet")
    on_slurm = write("slurm.yaml", SWEEP + "results: slurm\n")
    p = campaign(on_slurm, "--backend", "slurm", "--wait", "--chunk", "4", "--poll", "0.5")
    check("slurm campaign", "submitted job array" in p.stdout and "(30 runs, 4 a task)" in p.stdout,
          p.stdout[-500:] + p.stderr[-300:])
    rows = table("slurm")
    check("30 rows, all finished", len(rows) == 30 and all(r["status"] == "finished" for r in rows),
          str([r["status"] for r in rows]))
    check("same table as local", rows == table("local"))
    with open(os.path.join(work, "slurm", "slurm", "batch-1.sh")) as f:
        check("one job array of 8 tasks", "#SBATCH --array=0-7" in f.read())
    outs = [n for n in os.listdir(os.path.join(work, "slurm", "slurm")) if n.endswith(".out")]
    check("each task's output kept", len(outs) == 8, str(sorted(outs)))
    check("queue empty after --wait", cluster.queue_empty())

    # Resume: only the runs without a result are submitted again.
    for i in (2, 9, 30):
        os.remove(os.path.join(work, "slurm", "runs", f"run-{i}.result"))
    p = campaign(on_slurm, "--backend", "slurm", "--wait", "--chunk", "4", "--poll", "0.5")
    check("resubmits three", "(3 runs, 4 a task)" in p.stdout, p.stdout[-300:])
    check("same table after resume", table("slurm") == table("local"))
    p = campaign(on_slurm, "--backend", "slurm", "--wait")
    check("nothing left to submit", "every run is complete; nothing submitted" in p.stdout, p.stdout[-200:])

    # A deliberate interruption: the job array cancelled while its runs go on,
    # then the campaign run again until done.
    slow = SWEEP.replace("record", "") + "clock: \"scaled:1\"\nrepeat: 1\n"
    slow = slow.replace("repeat: 5\n", "", 1)
    ref = write("slow_ref.yaml", slow + "results: slow_ref\n")
    campaign(ref, "--jobs", "2", "--quiet")
    cut = write("slow.yaml", slow + "results: slow\n")
    p = campaign(cut, "--backend", "slurm", "--chunk", "1")
    check("submitted without waiting", p.returncode == 0 and "queued" in p.stdout, p.stdout[-300:])
    job = open(os.path.join(work, "slow", "slurm", "job")).read().split()[0]
    first = os.path.join(work, "slow", "runs", "run-1.result")
    for _ in range(300):  # until the first run is done, at most 30 s
        if os.path.exists(first):
            break
        time.sleep(0.1)
    subprocess.run(["scancel", job], env=cluster.env, capture_output=True)
    for _ in range(300):
        if cluster.queue_empty():
            break
        time.sleep(0.1)
    status = []
    for i in range(1, 7):
        path = os.path.join(work, "slow", "runs", f"run-{i}.result")
        status.append(json.load(open(path))["status"] if os.path.exists(path) else None)
    check("cancelled halfway", status[0] == "finished" and any(s != "finished" for s in status), str(status))
    p = campaign(cut, "--backend", "slurm", "--wait", "--chunk", "2", "--poll", "0.5")
    redo = re.search(r"submitted job array \d+ \((\d+) runs", p.stdout)
    check("only the rest resubmitted", redo is not None and int(redo.group(1)) == sum(s != "finished" for s in status),
          f"{status}; {p.stdout[:200]}")
    check("resumed after cancel", table("slow") == table("slow_ref"), p.stdout[-400:] + p.stderr[-200:])
finally:
    cluster.stop()

print("campaign slurm:", "ok" if not failures else "FAILED " + ", ".join(failures))
sys.exit(1 if failures else 0)
