#!/usr/bin/env bash
# Cadmus and cyclictest at the same time, each pinned to its own CPU, same period and
# SCHED_FIFO priority, so that both see the same host at the same moments: the comparison
# bench/run_realtime.sh could not decide on a shared machine, where the two ran one after
# the other and met different stalls of the host (BENCHMARKS.md "Real time").
#
# Two parts, both optional:
#   RUNS runs of DURATION_S at each rate in RATES (the 3-axis CNC plant at 1 kHz and 10 kHz):
#     the p99.9 of each and their ratio per run; the target (Cadmus's p99.9 at most 1.2 x
#     cyclictest's) is met only if it holds in every run.
#   LONG_S of the 20 kHz loop (50 us, bench/realtime/cnc_realtime_20khz.yaml): Cadmus's
#     overruns and skipped periods beside cyclictest's wake-ups later than 50 us.
# A benchmark is a measurement: the exit status is 0 whatever it measured.
#
# Usage: bench/run_realtime_together.sh [CADMUS_BINARY [OUT_DIR]]
# Environment: RUNS (5), DURATION_S (60), RATES ("1khz 10khz"), LONG_S (600; 0: skip),
#   CADMUS_CPU (0), PEER_CPU (1). Needs root for SCHED_FIFO, cyclictest (rt-tests), 2 CPUs.
set -uo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cadmus=${1:-$repo/build/apps/cadmus/cadmus}
out=${2:-$repo/build/bench/realtime_together}
runs=${RUNS:-5} duration=${DURATION_S:-60} long=${LONG_S:-600}
rates=${RATES:-1khz 10khz}
cadmus_cpu=${CADMUS_CPU:-0} peer_cpu=${PEER_CPU:-1}
priority=80
scenarios=$repo/bench/realtime

for need in cyclictest taskset; do
  command -v "$need" >/dev/null || { echo "run_realtime_together: $need not found" >&2; exit 0; }
done
if (($(nproc) < 2)); then echo "run_realtime_together: needs 2 CPUs, this machine has $(nproc)" >&2; exit 0; fi
[[ -x $cadmus ]] || { echo "run_realtime_together: no cadmus binary at $cadmus" >&2; exit 0; }
mkdir -p "$out"
rm -f "$out"/*.json

echo "real time, side by side: $(nproc) CPUs, kernel $(uname -r), $(date -u '+%Y-%m-%d %H:%M UTC')," \
     "Cadmus on CPU $cadmus_cpu, cyclictest on CPU $peer_cpu, SCHED_FIFO $priority"
for rate in $rates 20khz; do  # compile (or find in the cache) before anything is timed
  "$cadmus" run "$scenarios/cnc_realtime_$rate.yaml" --check >"$out/check_$rate.log" 2>&1 ||
    { echo "run_realtime_together: cnc_realtime_$rate.yaml does not check:"; cat "$out/check_$rate.log"; exit 0; }
done

declare -A period_us=([1khz]=1000 [10khz]=100 [20khz]=50)
# One run: both programs started together, for `seconds`; both held to 30 s past it.
together() {  # name rate seconds
  local name=$1 rate=$2 seconds=$3 us=${period_us[$2]}
  local loops=$((seconds * 1000000 / us)) limit=$((seconds + 30))
  echo "  $name: $rate for $seconds s (load average $(cut -d' ' -f1-3 /proc/loadavg))"
  timeout -s INT "$limit" cyclictest -q -p "$priority" -i "$us" -l "$loops" -m -h 10000 -a "$peer_cpu" \
    --json="$out/${name}_cyclictest.json" >"$out/${name}_cyclictest.hist" 2>"$out/${name}_cyclictest.log" &
  local peer=$!
  timeout -s INT "$limit" taskset -c "$cadmus_cpu" "$cadmus" run "$scenarios/cnc_realtime_$rate.yaml" --quiet \
    --duration "$seconds" --timing-json "$out/${name}_cadmus.json" >"$out/${name}_cadmus.log" 2>&1
  local rc=$?
  wait "$peer"
  echo "    cadmus exit $rc, cyclictest exit $?"
}

for ((i = 1; i <= runs; ++i)); do
  for rate in $rates; do together "run${i}_$rate" "$rate" "$duration"; done
done
((long > 0)) && together long_20khz 20khz "$long"

/usr/bin/python3 - "$out" "$repo/bench" <<'EOF'
import glob
import json
import os
import sys

out = sys.argv[1]
TARGET = 1.2
PERIOD_US = {"1khz": 1000, "10khz": 100, "20khz": 50}


sys.path.insert(0, sys.argv[2])
from latency_figures import cadmus, cyclictest


rows, verdicts = [], {}
for c_path in sorted(glob.glob(os.path.join(out, "*_cadmus.json"))):
    name = os.path.basename(c_path)[: -len("_cadmus.json")]
    rate = name.split("_")[-1]
    k_path = os.path.join(out, name + "_cyclictest.json")
    if not os.path.exists(k_path):
        print(f"  {name}: no cyclictest JSON")
        continue
    c, k = cadmus(c_path), cyclictest(k_path, PERIOD_US[rate])
    rows.append((name, rate, c, k))
print(f"\nwake-up latency after each deadline, us, both programs at once; {out}")
print(f"  {'run':<12} {'program':<10} {'samples':>9} {'p50':>6} {'p99':>6} {'p99.9':>7} {'max':>8}  late    skipped")
for name, rate, c, k in rows:
    print(f"  {name:<12} {'cadmus':<10} {c['count']:>9} {c['p50']:>6.1f} {c['p99']:>6.1f} {c['p999']:>7.1f} {c['max']:>8.1f}"
          f"  {c['overruns']:>13} {c['skipped']:>7}  ({c['status']}; compute p99.9 {c['compute_p999']:.1f} us)")
    print(f"  {'':<12} {'cyclictest':<10} {k['count']:>9} {k['p50']:>6.1f} {k['p99']:>6.1f} {k['p999']:>7.1f} {k['max']:>8.1f}"
          f"  {k['late']:>13}       -  (late: woke a period or more after the deadline)")
print("ratios cadmus / cyclictest, p99.9 (target <= %.1f in every run)" % TARGET)
summary = {}
for name, rate, c, k in rows:
    r = c["p999"] / k["p999"]
    print(f"  {name:<12} p99.9 {r:5.2f}  late: Cadmus {c['overruns']} steps (skipping {c['skipped']} periods),"
          f" cyclictest {k['late']} wake-ups")
    verdicts.setdefault(rate, []).append(r <= TARGET)
    summary[name] = {"rate": rate, "cadmus": c, "cyclictest": k, "ratio_p999": r}
for rate, v in verdicts.items():
    if rate == "20khz":
        continue
    print(f"  {rate}: met in {sum(v)} of {len(v)} runs: target {'met' if all(v) else 'NOT met'}")
with open(os.path.join(out, "summary.json"), "w") as f:
    json.dump(summary, f, indent=1)
EOF
exit 0
