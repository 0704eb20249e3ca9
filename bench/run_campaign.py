#!/usr/bin/env python3
"""Campaign throughput (runs per minute) and per-run overhead: the same N runs
of a short offline scenario (tests/scenarios/spindle_score.yaml, 0.3 s
simulated, 300 steps, a grid of torques and a random load) run

  1. one after another with `cadmus run` (the peer: what a shell loop does),
  2. by `cadmus campaign` on the local backend with 1 worker,
  3. by `cadmus campaign` on the local backend with one worker per core,
  4. by `cadmus campaign --backend slurm --wait` on a one-node Slurm cluster
     started here as the campaign test starts it (skipped, with the reason,
     when it cannot start).

Every backend's runs.csv is compared with the first campaign's, so a fast
backend that gets other figures would show. A measurement, not a test: exit 0
whatever the figures. Prints one Markdown row per case.

usage: bench/run_campaign.py [RUNS [CADMUS [WORK_DIR]]]"""
import csv
import os
import shutil
import subprocess
import sys
import time

repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(repo, "tests", "campaign"))
from slurm_cluster import Cluster, ClusterUnavailable  # noqa: E402

runs = int(sys.argv[1]) if len(sys.argv) > 1 else 200
cadmus = sys.argv[2] if len(sys.argv) > 2 else os.path.join(repo, "build", "apps", "cadmus", "cadmus")
work = sys.argv[3] if len(sys.argv) > 3 else os.path.join(repo, "build", "bench", "campaign")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.environ.setdefault("CADMUS_CACHE_DIR", os.path.join(work, "cache"))
scenario = os.path.join(repo, "tests", "scenarios", "spindle_score.yaml")
torques = [5, 10, 15, 20, 25, 30, 35, 1, 2, 3]
repeat = max(1, runs // len(torques))
runs = repeat * len(torques)


def campaign_file(name):
    path = os.path.join(work, name + ".yaml")
    with open(path, "w") as f:
        f.write(f"scenario: {scenario}\nseed: 1\nrepeat: {repeat}\n"
                f"grid:\n  torque_command: {torques}\nrandom:\n  load_torque: {{uniform: [0, 4]}}\n"
                f"metrics:\n  mean_omega: score\n  peak: {{max_abs: omega, from: 0.1}}\nresults: {name}\n")
    return path


def table(name):
    with open(os.path.join(work, name, "runs.csv")) as f:
        return list(csv.DictReader(f))


def timed(args, env=None):
    start = time.monotonic()
    p = subprocess.run(args, capture_output=True, text=True, env=env)
    wall = time.monotonic() - start
    if p.returncode not in (0, 1):
        sys.exit(f"run_campaign: {' '.join(args[:3])} failed ({p.returncode}): {p.stderr[-400:]}")
    return wall


rows = []


def row(case, wall, note=""):
    rows.append((case, wall, runs / wall * 60.0, wall / runs * 1000.0, note))


# Warm the plant cache so that no case pays for the compile.
subprocess.run([cadmus, "campaign", campaign_file("warm"), "--check"], capture_output=True)

# 1. The peer: the same values, one `cadmus run` each, one after another.
plans = table_plan = None
first = campaign_file("plan")
subprocess.run([cadmus, "campaign", first, "--jobs", "2", "--quiet"], capture_output=True)
plan = table("plan")
os.makedirs(os.path.join(work, "sequential"))
start = time.monotonic()
for r in plan:
    rec = os.path.join(work, "sequential", f"run-{r['run']}.cadlog")
    subprocess.run([cadmus, "run", scenario, "--quiet", "--set", f"torque_command={r['torque_command']}",
                    "--set", f"load_torque={r['load_torque']}", "--record", rec],
                   capture_output=True, check=True)
row("`cadmus run`, one after another", time.monotonic() - start, "the peer")

reference = None
for case, jobs in (("local backend, 1 worker", 1), (f"local backend, {os.cpu_count()} workers", os.cpu_count())):
    name = f"local{jobs}"
    wall = timed([cadmus, "campaign", campaign_file(name), "--jobs", str(jobs), "--quiet"])
    same = table(name) == plan
    row(case, wall, "same table" if same else "TABLE DIFFERS")

cluster = Cluster()
try:
    cluster.start()
    for chunk in (10, 50):
        name = f"slurm{chunk}"
        wall = timed([cadmus, "campaign", campaign_file(name), "--backend", "slurm", "--wait", "--chunk", str(chunk),
                      "--poll", "0.5", "--quiet"], env=cluster.env)
        same = table(name) == plan
        row(f"Slurm backend, {chunk} runs a task ({-(-runs // chunk)} tasks)", wall,
            ("same table" if same else "TABLE DIFFERS") + "; squeue every 0.5 s")
except ClusterUnavailable as e:
    print(f"run_campaign: Slurm cases skipped: {e}")
finally:
    cluster.stop()

peer = rows[0][3]
print(f"run_campaign: {runs} runs of {os.path.relpath(scenario, repo)}, {os.cpu_count()} CPUs, "
      f"{time.strftime('%Y-%m-%d', time.gmtime())}")
print("| case | wall [s] | runs per minute | wall per run [ms] | against the peer | note |")
print("|---|---:|---:|---:|---:|---|")
for case, wall, rpm, per, note in rows:
    print(f"| {case} | {wall:.1f} | {rpm:.0f} | {per:.1f} | {per - peer:+.1f} ms | {note} |")
