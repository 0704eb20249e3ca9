#!/usr/bin/env bash
# Runs the stepper benchmark, keeps its JSON and prints the medians and the
# cost ratios to RK4. A benchmark is a measurement, not a test: the exit code
# is 0 whatever the ratios are, and non-zero only when the run itself fails.
#
# Usage: bench/run_steppers.sh [BINARY [JSON_OUT]] [-- EXTRA_BENCHMARK_FLAGS...]
#   BINARY    default build/bench/cadmus_bench
#   JSON_OUT  default build/bench/steppers.json
# Environment: REPETITIONS (default 10), MIN_TIME_S per repetition (default 0.25).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
binary=$repo/build/bench/cadmus_bench
json=$repo/build/bench/steppers.json
if (($# > 0)) && [[ $1 != -- ]]; then binary=$1; shift; fi
if (($# > 0)) && [[ $1 != -- ]]; then json=$1; shift; fi
if (($# > 0)) && [[ $1 == -- ]]; then shift; fi

if [[ ! -x $binary ]]; then
  echo "run_steppers: no benchmark binary at $binary; build it first:" >&2
  echo "  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build --target cadmus_bench" >&2
  exit 2
fi
mkdir -p "$(dirname "$json")"

# Random interleaving spreads a slow spell on the shared machine over all
# benchmarks; the median of many short repetitions is what gets compared.
"$binary" \
  --benchmark_repetitions="${REPETITIONS:-10}" \
  --benchmark_min_time="${MIN_TIME_S:-0.25}" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true \
  --benchmark_out="$json" --benchmark_out_format=json \
  "$@"

/usr/bin/python3 - "$json" <<'EOF'
import json
import sys

ORDER = ["BM_Rk4_Cadmus", "BM_Rk4_Odeint", "BM_Abm4_Cadmus", "BM_Heun_Cadmus", "BM_Euler_Cadmus",
         "BM_Plant_GeneratedCnc"]
TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def aggregates(path):
    """{(run name, aggregate name): cpu time in ns, or the bare value for cv}."""
    with open(path) as f:
        runs = json.load(f)["benchmarks"]
    out = {}
    for r in runs:
        if r.get("run_type") != "aggregate":
            continue
        value = r["cpu_time"]
        if r.get("aggregate_unit", "time") == "time":
            value *= TO_NS[r.get("time_unit", "ns")]
        out[(r["run_name"], r["aggregate_name"])] = value
    return out


def main(path):
    agg = aggregates(path)
    median = {name: agg[(name, "median")] for name in ORDER if (name, "median") in agg}
    print()
    print(f"median CPU time per step, {path}")
    for name in ORDER:
        if name in median:
            cv = agg.get((name, "cv"))
            spread = f"  (cv {100 * cv:.1f} %)" if cv is not None else ""
            print(f"  {name:<22} {median[name]:9.1f} ns{spread}")
    rk4 = median.get("BM_Rk4_Cadmus")
    if rk4 is None:
        print("  no BM_Rk4_Cadmus median: ratios skipped")
        return
    print("ratios of medians")
    if "BM_Rk4_Odeint" in median:
        r = rk4 / median["BM_Rk4_Odeint"]
        verdict = "met" if r <= 1.05 else "NOT met"
        print(f"  Cadmus RK4 / Odeint RK4  {r:.3f}  (target <= 1.05: {verdict})")
    for name, label in [("BM_Abm4_Cadmus", "ABM4"), ("BM_Heun_Cadmus", "Heun"),
                        ("BM_Euler_Cadmus", "Euler")]:
        if name in median:
            print(f"  {label + ' / RK4':<24} {median[name] / rk4:.3f}")
    if "BM_Plant_GeneratedCnc" in median:
        r = median["BM_Plant_GeneratedCnc"] / rk4
        verdict = "met" if r <= 1.1 else "NOT met"
        print(f"  generated plant step / hand-written RK4 step  {r:.3f}  (target <= 1.1: {verdict})")


main(sys.argv[1])
EOF
exit 0
