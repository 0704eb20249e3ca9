#!/usr/bin/env bash
# Runs the recorder benchmark: a recording to a .cadlog (the binary log alone),
# then, as its peer, a recording to a .csv (the log and the live CSV from the
# same writer thread), each for DURATION seconds of 32 channels at 10 kHz, and
# prints both results (JSON, also kept in OUT_DIR) and the CPU shares side by side.
# A measurement, not a test: exit 0 whatever the figures, non-zero only when
# a run itself fails. The recordings are written to OUT_DIR and removed.
#
# Usage: bench/run_recorder.sh [DURATION_S [BINARY [OUT_DIR]]]
#   DURATION_S  default 600 (ten minutes each, so twenty in all)
#   BINARY      default build/bench/cadmus_bench_recorder
#   OUT_DIR     default build/bench/recorder
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
duration=${1:-600}
binary=${2:-$repo/build/bench/cadmus_bench_recorder}
out=${3:-$repo/build/bench/recorder}

if [[ ! -x $binary ]]; then
  echo "run_recorder: no benchmark binary at $binary; build it first:" >&2
  echo "  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build --target cadmus_bench_recorder" >&2
  exit 2
fi
mkdir -p "$out"

echo "run_recorder: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "run_recorder: $(uname -sr), $(date -u +%Y-%m-%dT%H:%M:%SZ), ${duration} s per recorder"
for recorder in log csv; do
  "$binary" --duration "$duration" --recorder "$recorder" --dir "$out" | tee "$out/$recorder.json"
done

/usr/bin/python3 - "$out/log.json" "$out/csv.json" <<'PY'
import json, sys
log, csv = (json.load(open(p)) for p in sys.argv[1:])
for r in (log, csv):
    print(f"{r['recorder']:>4}: {r['written']} of {r['pushed']} records written, {r['lost']} lost, "
          f"recorder thread {r['recorder_cpu_s']:.2f} s CPU in {r['wall_s']:.1f} s wall "
          f"= {100 * r['recorder_cpu_share']:.2f} %; {r['check']}")
if csv['recorder_cpu_s'] > 0:
    print(f"log / log+csv recorder CPU: {log['recorder_cpu_s'] / csv['recorder_cpu_s']:.3f}")
PY
