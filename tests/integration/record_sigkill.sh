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
# The live CSV is written from the same records after the log's chunk holds
# them: whatever the kill left of it is the start of the log's export.
csv_bytes=$(stat -c %s "$work/kill/run.csv")
((csv_bytes > 0)) || { echo "FAIL: the live CSV is empty"; exit 1; }
cmp -n "$csv_bytes" "$work/kill/run.csv" "$work/kill/back.csv" ||
  { echo "FAIL: the live CSV is not the start of the log's export"; exit 1; }
echo "sigkill: $rows rows readable after kill -9 ($out); the live CSV's $csv_bytes bytes are their start"

# SIGTERM instead: the run ends cleanly (exit 130) and its log is complete.
"$cadmus" run "$scenario" --record "$work/kill/term.csv" > "$work/kill/term.txt" 2>&1 &
pid=$!
for _ in $(seq 1 200); do
  [[ -f $work/kill/term.csv.cadlog && $(stat -c %s "$work/kill/term.csv.cadlog") -gt 20000 ]] && break
  sleep 0.05
done
kill -TERM "$pid"
wait "$pid"
status=$?
((status == 130)) || { echo "FAIL: SIGTERM gave exit $status: $(cat "$work/kill/term.txt")"; exit 1; }
grep -q "run interrupted" "$work/kill/term.txt" || { echo "FAIL: $(cat "$work/kill/term.txt")"; exit 1; }
out=$("$cadmus" export "$work/kill/term.csv.cadlog" --format csv --out "$work/kill/term_back.csv" 2>&1) ||
  { echo "FAIL: $out"; exit 1; }
if grep -q "warning" <<<"$out"; then echo "FAIL: a SIGTERM'd log is not complete: $out"; exit 1; fi
csv_rows=$(($(wc -l < "$work/kill/term.csv") - 1))
log_rows=$(($(wc -l < "$work/kill/term_back.csv") - 1))
((csv_rows == log_rows)) || { echo "FAIL: CSV has $csv_rows rows, the log $log_rows"; exit 1; }
cmp "$work/kill/term.csv" "$work/kill/term_back.csv" ||
  { echo "FAIL: the live CSV and the export of its log differ"; exit 1; }
echo "sigterm: clean end, $log_rows rows in both the CSV and the log, byte for byte the same"
