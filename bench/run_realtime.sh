#!/usr/bin/env bash
# Wake-up latency of a real-time run against cyclictest at the same period and priority: the
# 3-axis CNC plant at 1 kHz and 10 kHz (bench/realtime/*.yaml, SCHED_FIFO 80, no link), each
# run for DURATION_S beside cyclictest -p 80 for as many periods. Prints one table. A benchmark
# is a measurement, not a test: the exit code is 0 whatever it measured, and the whole
# comparison is bounded in time: 4 x DURATION_S + WARMUP_S plus a few seconds (about 4.5
# minutes at the defaults), and at worst 4 x (DURATION_S + 30 s) + WARMUP_S + 30 s, each
# program being stopped (SIGINT) 30 s after its due end.
#
# Usage: bench/run_realtime.sh [CADMUS_BINARY [OUT_DIR]]
#   CADMUS_BINARY  default build/apps/cadmus/cadmus
#   OUT_DIR        default build/bench/realtime (timing JSON, cyclictest JSON, logs)
# Environment:
#   DURATION_S  seconds per run (default 60)
#   PM_QOS      hold (default): both programs run with the CPU latency request at 0 us, as
#               cyclictest sets by default; Cadmus does not ask for it itself, so this script
#               holds /dev/cpu_dma_latency open at 0 during its runs. system: neither touches
#               it (cyclictest --default-system), the machine's power management as it is.
#   FIRST       cadmus (default) or cyclictest: which program runs first (order A B B A).
#   WARMUP_S    seconds of untimed 1 kHz wake-ups before the first measured run (default 10).
# Needs root (or CAP_SYS_NICE) for SCHED_FIFO, and cyclictest from Debian's rt-tests.
set -uo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cadmus=${1:-$repo/build/apps/cadmus/cadmus}
out=${2:-$repo/build/bench/realtime}
duration=${DURATION_S:-60}
pm_qos=${PM_QOS:-hold}
first=${FIRST:-cadmus}
warmup=${WARMUP_S:-10}
priority=80  # the scenarios' clock.priority; cyclictest gets the same
scenarios=$repo/bench/realtime

if [[ ! -x $cadmus ]]; then
  echo "run_realtime: no cadmus binary at $cadmus; build it first (cmake --build build --target cadmus)" >&2
  exit 0
fi
if ! [[ $duration =~ ^[0-9]+$ ]] || ((duration < 1 || duration > 600)); then
  echo "run_realtime: DURATION_S must be whole seconds, 1 to 600; got '$duration'" >&2
  exit 0
fi
if ! [[ $warmup =~ ^[0-9]+$ ]] || ((warmup > 600)); then
  echo "run_realtime: WARMUP_S must be whole seconds, 0 to 600; got '$warmup'" >&2
  exit 0
fi
mkdir -p "$out"
have_cyclictest=1
if ! command -v cyclictest >/dev/null; then
  have_cyclictest=0
  echo "run_realtime: cyclictest not found (Debian package rt-tests); measuring Cadmus alone" >&2
fi

# The 10 kHz plant is a copy of the 1 kHz one with another name and step: say so if the
# equations have drifted apart.
strip() { grep -v -e '^#' -e '^name:' -e '^  step:' "$1"; }
if ! diff -q <(strip "$repo/scenarios/cnc/cnc_3axis_backlash.yaml") \
             <(strip "$scenarios/cnc_3axis_backlash_10khz.yaml") >/dev/null; then
  echo "run_realtime: warning: bench/realtime/cnc_3axis_backlash_10khz.yaml no longer matches" \
       "scenarios/cnc/cnc_3axis_backlash.yaml apart from its name and step" >&2
fi

fifo="granted"
chrt -f "$priority" true 2>/dev/null || fifo="REFUSED (not root, no CAP_SYS_NICE or rtprio limit)"
echo "real-time benchmark: $(nproc) CPUs, kernel $(uname -r), $(date -u +%Y-%m-%d)," \
     "cpuidle $(cat /sys/devices/system/cpu/cpuidle/current_governor 2>/dev/null || echo unknown)," \
     "SCHED_FIFO $priority $fifo, PM_QOS=$pm_qos, FIRST=$first, $duration s per run"

# Compile (or find in the cache) both plants before anything is timed.
for rate in 1khz 10khz; do
  "$cadmus" run "$scenarios/cnc_realtime_$rate.yaml" --check >"$out/check_$rate.log" 2>&1 ||
    { echo "run_realtime: $scenarios/cnc_realtime_$rate.yaml does not check:"; cat "$out/check_$rate.log"; exit 0; }
done

# Runs "$@" with the CPU latency request held at 0 us when PM_QOS=hold (the request lasts as
# long as the file stays open).
with_pm_qos() {
  if [[ $pm_qos == hold && -w /dev/cpu_dma_latency ]]; then
    local qos
    exec {qos}>/dev/cpu_dma_latency
    printf 0 >&"$qos"
    "$@"
    local rc=$?
    exec {qos}>&-
    return $rc
  fi
  "$@"
}

load() { cut -d' ' -f1-3 /proc/loadavg; }  # other users of the shared machine show here
limit=$((duration + 30))  # skipped periods stretch a run's wall time by a second or two
run_cadmus() {  # rate
  echo "  cadmus run cnc_realtime_$1.yaml ($duration s; load average $(load))"
  with_pm_qos timeout -s INT "$limit" "$cadmus" run "$scenarios/cnc_realtime_$1.yaml" --quiet \
    --duration "$duration" --timing-json "$out/cadmus_$1.json" >"$out/cadmus_$1.log" 2>&1
  echo "    exit $? ($(grep -c -i refused "$out/cadmus_$1.log") refusal warnings; log $out/cadmus_$1.log)"
}
run_cyclictest() {  # rate interval_us
  local loops=$((duration * 1000000 / $2)) system=()
  [[ $pm_qos == system ]] && system=(--default-system)
  echo "  cyclictest -q -p $priority -i $2 -l $loops -m -h 10000 ${system[*]} (load average $(load))"
  timeout -s INT "$limit" cyclictest -q -p "$priority" -i "$2" -l "$loops" -m -h 10000 "${system[@]}" \
    --json="$out/cyclictest_$1.json" >"$out/cyclictest_$1.hist" 2>"$out/cyclictest_$1.log"
  echo "    exit $?"
}

# In four trial runs without a warm-up the program measured first had the worse p99.9 at
# 1 kHz, whichever it was; untimed wake-ups first keep the first measured minute from also
# being the first of the pattern (with them, one of two trial runs still showed it).
if ((warmup > 0)); then
  echo "  warm-up: $warmup s of 1 kHz wake-ups, not measured"
  if ((have_cyclictest)); then
    timeout -s INT $((warmup + 30)) cyclictest -q -p "$priority" -i 1000 -l $((warmup * 1000)) -m >/dev/null 2>&1
  else
    with_pm_qos timeout -s INT $((warmup + 30)) "$cadmus" run "$scenarios/cnc_realtime_1khz.yaml" --quiet \
      --duration "$warmup" >/dev/null 2>&1
  fi
fi

# A B B A: the program that goes first at 1 kHz goes last at 10 kHz, so a slow spell of the
# shared machine early or late in the five minutes does not always fall on the same program.
rm -f "$out"/cadmus_*.json "$out"/cyclictest_*.json
run_peer() { ((have_cyclictest)) && run_cyclictest "$@"; }
if [[ $first == cyclictest ]]; then
  run_peer 1khz 1000; run_cadmus 1khz; run_cadmus 10khz; run_peer 10khz 100
else
  run_cadmus 1khz; run_peer 1khz 1000; run_peer 10khz 100; run_cadmus 10khz
fi

/usr/bin/python3 - "$out" "$pm_qos" "$repo/bench" <<'EOF'
import json
import os
import sys

out, pm_qos = sys.argv[1], sys.argv[2]
TARGET = 1.2  # Cadmus's p99.9 at most 1.2 x cyclictest's
PERIOD_US = {"1khz": 1000, "10khz": 100}


sys.path.insert(0, sys.argv[3])
import latency_figures


def cadmus(rate):
    path = os.path.join(out, f"cadmus_{rate}.json")
    return latency_figures.cadmus(path) if os.path.exists(path) else None


def cyclictest(rate):
    path = os.path.join(out, f"cyclictest_{rate}.json")
    return latency_figures.cyclictest(path, PERIOD_US[rate]) if os.path.exists(path) else None


print()
print(f"wake-up latency after each deadline, us (PM_QOS={pm_qos}); {out}")
print(f"  {'rate':<6} {'program':<11} {'samples':>8} {'p50':>7} {'p99':>7} {'p99.9':>7} {'max':>8}"
      f"  overruns  skipped")
summary = {}
for rate in ["1khz", "10khz"]:
    c, k = cadmus(rate), cyclictest(rate)
    summary[rate] = {"cadmus": c, "cyclictest": k}
    if c:
        print(f"  {rate:<6} {'cadmus':<11} {c['count']:>8} {c['p50']:>7.1f} {c['p99']:>7.1f}"
              f" {c['p999']:>7.1f} {c['max']:>8.1f}  {c['overruns']:>8}  {c['skipped']:>7}"
              f"   ({c['status']}; compute p99.9 {c['compute_p999']:.1f} us)")
    else:
        print(f"  {rate:<6} {'cadmus':<11} no timing JSON (see the log)")
    if k:
        print(f"  {rate:<6} {'cyclictest':<11} {k['count']:>8} {k['p50']:>7.1f} {k['p99']:>7.1f}"
              f" {k['p999']:>7.1f} {k['max']:>8.1f}  {k['late']:>8}        -   (late: woke a period"
              f" or more after the deadline)")
print("ratios cadmus / cyclictest")
for rate, s in summary.items():
    c, k = s["cadmus"], s["cyclictest"]
    if not (c and k):
        print(f"  {rate}: not measured")
        continue
    r = c["p999"] / k["p999"]
    s["ratio_p999"] = r
    verdict = "met" if r <= TARGET else "NOT met"
    print(f"  {rate:<6} p50 {c['p50'] / k['p50']:.2f}  p99 {c['p99'] / k['p99']:.2f}"
          f"  p99.9 {r:.2f}  max {c['max'] / k['max']:.2f}  (target p99.9 <= {TARGET}: {verdict})")
with open(os.path.join(out, "summary.json"), "w") as f:
    json.dump(summary, f, indent=1)
EOF
exit 0
