#!/usr/bin/env bash
# Runs the link benchmark: lockstep steps per second over UDP loopback and over a pty, each
# beside a raw ping-pong of the same bytes on the same transport, and keeps its JSON. A
# benchmark is a measurement, not a test: the exit code is 0 whatever the ratios are, and
# non-zero only when the run itself fails (a run whose cycles went wrong is no measurement).
#
# Usage: bench/run_links.sh [BINARY [JSON_OUT]] [-- EXTRA_FLAGS...]
#   BINARY    default build/bench/cadmus_bench_links
#   JSON_OUT  default build/bench/links.json; each placement writes JSON_OUT less .json
#             plus _PLACEMENT.json (links_split.json, links_same.json)
# Environment: REPETITIONS (default 11), STEPS timed cycles per repetition (default 10000),
#   PLACEMENTS (default "split same"): split puts the simulator's side on CPU 0 and the
#   controller's on CPU 1, so every message wakes the other CPU; same puts both on CPU 0, so
#   a message is a switch between threads and the software's own cost shows; free pins nothing.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
binary=$repo/build/bench/cadmus_bench_links
json=$repo/build/bench/links.json
if (($# > 0)) && [[ $1 != -- ]]; then binary=$1; shift; fi
if (($# > 0)) && [[ $1 != -- ]]; then json=$1; shift; fi
if (($# > 0)) && [[ $1 == -- ]]; then shift; fi

if [[ ! -x $binary ]]; then
  echo "run_links: no benchmark binary at $binary; build it first:" >&2
  echo "  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build --target cadmus_bench_links" >&2
  exit 2
fi
mkdir -p "$(dirname "$json")"

echo "links benchmark on $(nproc) CPUs, kernel $(uname -r), $(date -u +%Y-%m-%d)"
# Bounded: every wait inside is at most 2 s; a placement takes about a minute here.
for placement in ${PLACEMENTS:-split same}; do
  out=${json%.json}_$placement.json
  echo
  echo "=== placement $placement (load average $(cut -d' ' -f1-3 /proc/loadavg))"
  timeout 600 "$binary" \
    --repetitions "${REPETITIONS:-11}" \
    --steps "${STEPS:-10000}" \
    --placement "$placement" \
    --json "$out" \
    "$@"
  echo "JSON: $out"
done
exit 0
