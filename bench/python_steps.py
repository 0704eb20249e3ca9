#!/usr/bin/python3
"""Steps per second of the spindle plant (scenarios/spindle/spindle_ode.yaml,
offline, no recording) stepped through the Python module, one step a call
and 1000 a call, against the same through the C++ API (cadmus_bench_session_steps),
in one run: REPETITIONS rounds, the four cases in a fresh random order each
round, the median of each reported, per second of wall time and per second
of the stepping thread's CPU time (which other work on a loaded machine
disturbs less) (BENCHMARKS.md "Python").

usage: python_steps.py CPP_BENCH SPINDLE_FOLDER [JSON_OUT]
env: REPETITIONS (default 7), STEPS (default 200000 per case and round)"""
import json
import os
import random
import statistics
import subprocess
import sys
import time

import cadmus

cpp_bench, folder = sys.argv[1], sys.argv[2]
out = sys.argv[3] if len(sys.argv) > 3 else None
repetitions = int(os.environ.get("REPETITIONS", "7"))
steps = int(os.environ.get("STEPS", "200000"))
SCENARIO = "plant: spindle_ode.yaml\nclock: {mode: offline}\nduration: 1e6\ninputs: {torque_command: 1}\n"


def python_case(batch):
    s = cadmus.open_text(SCENARIO, folder)
    s.step(1)  # the start outside the timing, as in the C++ program
    step = s.step
    c0, t0 = time.thread_time(), time.perf_counter()
    for _ in range(steps // batch):
        step(batch)
    wall, cpu = time.perf_counter() - t0, time.thread_time() - c0
    s.finish()
    return steps / wall, steps / cpu


def cpp_case(batch):
    done = subprocess.run([cpp_bench, folder, str(steps), str(batch)], capture_output=True, text=True, check=True)
    wall, cpu = done.stdout.split()
    return float(wall), float(cpu)


cases = {
    "python, 1 step a call": lambda: python_case(1),
    "python, 1000 steps a call": lambda: python_case(1000),
    "C++ API, 1 step a call": lambda: cpp_case(1),
    "C++ API, 1000 steps a call": lambda: cpp_case(1000),
}
rates = {name: {"wall": [], "cpu": []} for name in cases}
python_case(1000)  # the plant compiled and cached before anything is timed
for _ in range(repetitions):
    order = list(cases)
    random.shuffle(order)
    for name in order:
        wall, cpu = cases[name]()
        rates[name]["wall"].append(wall)
        rates[name]["cpu"].append(cpu)

medians = {name: {k: statistics.median(v) for k, v in r.items()} for name, r in rates.items()}
print(f"{repetitions} rounds of {steps} steps per case; median steps per second (min .. max):")
for clock in ("cpu", "wall"):
    print(f" per second of {'the stepping thread' + chr(39) + 's CPU time' if clock == 'cpu' else 'wall time'}:")
    for name, r in rates.items():
        v = r[clock]
        print(f"  {name:28s} {medians[name][clock]:14,.0f}   ({min(v):,.0f} .. {max(v):,.0f})")
    for batch in ("1 step", "1000 steps"):
        ratio = medians[f"python, {batch} a call"][clock] / medians[f"C++ API, {batch} a call"][clock]
        print(f"  python / C++, {batch} a call: {ratio:.3f}")
if out:
    with open(out, "w") as f:
        json.dump({"steps": steps, "repetitions": repetitions, "rates": rates, "medians": medians}, f, indent=1)
