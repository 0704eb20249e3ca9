"""The end-of-run score of tests/scenarios/spindle_score.yaml against the
analytic solution omega(t) = (T/b)(1 - exp(-b t / J)) evaluated at the step
ends t_k = k h, k = 1..N (the score covers every step's end, not t = 0).

RK4 at h = 1 ms on this linear ODE has a relative error near (b h / J)^4 / 120,
about 1e-18: the figures must agree to rounding (1e-9 relative here leaves room
for the accumulated sums only). Fractions must agree exactly: no step sits
near a threshold (checked below)."""
import json
import math
import subprocess
import sys

cadmus, scenario, out = sys.argv[1:4]
subprocess.run([cadmus, "run", scenario, "--score-json", out], check=True, stdout=subprocess.DEVNULL)
with open(out) as f:
    score = json.load(f)

T, b, J, h, duration = 30.0, 0.008, 0.07, 0.001, 0.3
n = round(duration / h)
t = [k * h for k in range(1, n + 1)]
w = [T / b * (1.0 - math.exp(-b * tk / J)) for tk in t]


def window(lo=0.0, hi=math.inf):
    return [v for tk, v in zip(t, w) if lo - 1e-9 <= tk <= hi + 1e-9]


for level in (100.0, 50.0):
    assert min(abs(v - level) for v in w) > 1e-3, "a step sits on a threshold"

expected = {
    "mean_omega": sum(w) / len(w),
    "rms_omega_window": math.sqrt(sum(v * v for v in window(0.1, 0.2)) / len(window(0.1, 0.2))),
    "max_omega": max(w),
    "min_omega_late": min(window(0.25)),
    "peak_torque": 0.0,
    "above_100": sum(v > 100 for v in w) / len(w),
    "below_50": sum(v < 50 for v in window(0.05)) / len(window(0.05)),
}
failures = 0
for name, value in expected.items():
    got = score[name]
    ok = abs(got - value) <= 1e-9 * max(1.0, abs(value))
    print(f"{'ok  ' if ok else 'FAIL'} {name}: cadmus {got!r}, analytic {value!r}")
    failures += not ok
if set(score) != set(expected):
    print("FAIL: score names", sorted(score), "expected", sorted(expected))
    failures += 1
sys.exit(1 if failures else 0)
