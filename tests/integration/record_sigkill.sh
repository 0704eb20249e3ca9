#!/usr/bin/env bash
# A run killed by SIGKILL keeps its recording readable up to the last flushed
# chunk: `cadmus run` a realtime scenario, kill -9 it after about 1.5 s of
# simulated time, then read the log back with `cadmus export`.
set -uo pipefail
cadmus=$1 scenario=$2 work=$3
export CADMUS_CACHE_DIR=$work/cache
rm -rf "$work/kill" && mkdir -p "$work/kill"
log=$work/kill/run.csv.cadlog
"$cadmus" run "$scenario" --record "$work/kill/run.csv" > "$work/kill/out.txt" 2>&1 &
pid=$!
# Wait (bounded) until the log has grown past its header and a few chunks.
for _ in $(seq 1 200); do
  [[ -f $log && $(stat -c %s "$log") -gt 20000 ]] && break
  sleep 0.05
done
kill -9 "$pid"
wait "$pid" 2>/dev/null
[[ -f $log ]] || { echo "FAIL: no log was written"; exit 1; }
out=$("$cadmus" export "$log" --format csv --out "$work/kill/back.csv" 2>&1) || { echo "FAIL: $out"; exit 1; }
rows=$(($(wc -l < "$work/kill/back.csv") - 1))
((rows > 100)) || { echo "FAIL: only $rows rows read back: $out"; exit 1; }
# Every row read back is whole and its time is its row number times 1 ms.
awk -F, 'NR == 1 { cols = NF } NR > 1 { d = $1 - (NR - 2) * 0.001; if (d > 1e-9 || d < -1e-9 || NF != cols) { print "FAIL: row " NR ": " $0; exit 1 } }' \
  "$work/kill/back.csv" || exit 1
echo "sigkill: $rows rows readable after kill -9 ($out)"
