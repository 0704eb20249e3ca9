#!/usr/bin/env bash
# Runs the Modbus benchmark: lockstep cycles per second over Modbus TCP on loopback and Modbus
# RTU on a pty, each beside a raw libmodbus master/slave ping-pong of the same requests on the
# same transport, and keeps its JSON. A measurement, not a test: exit 0 whatever the ratios,
# non-zero only when the run itself fails.
#
# Usage: bench/run_modbus.sh [BINARY [JSON_OUT]] [-- EXTRA_FLAGS...]
# Environment: REPETITIONS (default 7), STEPS (default 10000), PLACEMENTS (default "split same").
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
binary=$repo/build/bench/cadmus_bench_modbus
json=$repo/build/bench/modbus.json
if (($# > 0)) && [[ $1 != -- ]]; then binary=$1; shift; fi
if (($# > 0)) && [[ $1 != -- ]]; then json=$1; shift; fi
if (($# > 0)) && [[ $1 == -- ]]; then shift; fi
if [[ ! -x $binary ]]; then
  echo "run_modbus: no benchmark binary at $binary; build the target cadmus_bench_modbus first" >&2
  exit 2
fi
mkdir -p "$(dirname "$json")"
echo "modbus benchmark on $(nproc) CPUs, kernel $(uname -r), libmodbus $(pkg-config --modversion libmodbus), $(date -u +%Y-%m-%d)"
for placement in ${PLACEMENTS:-split same}; do
  out=${json%.json}_$placement.json
  echo
  echo "=== placement $placement (load average $(cut -d' ' -f1-3 /proc/loadavg))"
  timeout 1800 "$binary" --repetitions "${REPETITIONS:-7}" --steps "${STEPS:-10000}" \
    --placement "$placement" --json "$out" "$@"
  echo "JSON: $out"
done
exit 0
