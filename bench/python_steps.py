#!/usr/bin/python3
"""Steps per second of the spindle plant (scenarios/spindle/spindle_ode.yaml,
offline, no recording) stepped through the Python module, one step a call
and 1000 a call, against the same through the C++ API (cadmus_bench_session_steps),
in one run: REPETITIONS rounds, the four cases in a fresh random order each
round, the median of each reported (BENCHMARKS.md "Python").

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
    t0 = time.perf_counter()
    for _ in range(steps // batch):
        step(batch)
    wall = time.perf_counter() - t0
    s.finish()
    return steps / wall


def cpp_case(batch):
    done = subprocess.run([cpp_bench, folder, str(steps), str(batch)], capture_output=True, text=True, check=True)
    return float(done.stdout)


cases = {
    "python, 1 step a call": lambda: python_case(1),
    "python, 1000 steps a call": lambda: python_case(1000),
    "C++ API, 1 step a call": lambda: cpp_case(1),
    "C++ API, 1000 steps a call": lambda: cpp_case(1000),
}
rates = {name: [] for name in cases}
python_case(1000)  # the plant compiled and cached before anything is timed
for _ in range(repetitions):
    order = list(cases)
    random.shuffle(order)
    for name in order:
        rates[name].append(cases[name]())

medians = {name: statistics.median(r) for name, r in rates.items()}
print(f"{repetitions} rounds of {steps} steps per case; median steps per second (min .. max):")
for name, r in rates.items():
    print(f"  {name:28s} {medians[name]:14,.0f}   ({min(r):,.0f} .. {max(r):,.0f})")
print(f"  python / C++, 1 step a call:     {medians['python, 1 step a call'] / medians['C++ API, 1 step a call']:.3f}")
print(f"  python / C++, 1000 steps a call: "
      f"{medians['python, 1000 steps a call'] / medians['C++ API, 1000 steps a call']:.3f}")
if out:
    with open(out, "w") as f:
        json.dump({"steps": steps, "repetitions": repetitions, "rates": rates, "medians": medians}, f, indent=1)
