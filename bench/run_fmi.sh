#!/usr/bin/env bash
# Runs the FMI benchmark, keeps its JSON and prints the medians and the
# ratios: an imported Model Exchange FMU's step over the native plant's, and
# a Co-Simulation FMU's step through Cadmus over its bare doStep loop. A
# measurement, not a test: exit 0 whatever the ratios are.
#
# Usage: bench/run_fmi.sh [BINARY [JSON_OUT]]
# Environment: REPETITIONS (default 10), MIN_TIME_S per repetition (default 0.25).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
binary=${1:-$repo/build/bench/cadmus_bench_fmi}
json=${2:-$repo/build/bench/fmi.json}
if [[ ! -x $binary ]]; then
  echo "run_fmi: no benchmark binary at $binary; build it first (cmake --build build --target cadmus_bench_fmi)" >&2
  exit 2
fi
mkdir -p "$(dirname "$json")"
"$binary" \
  --benchmark_repetitions="${REPETITIONS:-10}" \
  --benchmark_min_time="${MIN_TIME_S:-0.25}" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true \
  --benchmark_out="$json" --benchmark_out_format=json >/dev/null

/usr/bin/python3 - "$json" <<'PY'
import json
import sys

TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
with open(sys.argv[1]) as f:
    runs = json.load(f)["benchmarks"]
median, cv = {}, {}
for r in runs:
    if r.get("run_type") != "aggregate":
        continue
    if r["aggregate_name"] == "median":
        median[r["run_name"]] = r["cpu_time"] * TO_NS[r.get("time_unit", "ns")]
    if r["aggregate_name"] == "cv":
        cv[r["run_name"]] = r["cpu_time"]
print(f"median CPU time per step, {sys.argv[1]}")
for name, t in median.items():
    print(f"  {name:<28} {t:8.1f} ns  (cv {100 * cv.get(name, 0):.1f} %)")
native = median.get("BM_Oscillator_Native")
for v in ("Fmi2", "Fmi3"):
    fmu = median.get(f"BM_Oscillator_FmuMe_{v}")
    if native and fmu:
        r = fmu / native
        print(f"  ME FMU ({v}) / native plant   {r:.2f}  (target <= 1.3: {'met' if r <= 1.3 else 'NOT met'})")
plant, bare = median.get("BM_FirstOrder_FmuCs_Plant"), median.get("BM_FirstOrder_FmuCs_Bare")
if plant and bare:
    print(f"  CS step through Cadmus - bare doStep loop: {plant - bare:.1f} ns per call ({plant / bare:.2f}x)")
PY
