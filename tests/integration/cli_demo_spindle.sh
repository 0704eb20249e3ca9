#!/usr/bin/env bash
# The demo that `make run` shows: it prints its table, reaches the speed the
# envelope predicts, and refuses a bad option with a message and exit 1.
set -euo pipefail
cadmus=$1
out=$("$cadmus" demo spindle)
grep -q '^ *20.00 ' <<<"$out" || { echo "no 20 s row:"; echo "$out"; exit 1; }
# Final RK4 speed in rpm, column 2 of the 20 s row; the steady state is 7916 rpm
# and the time constant J w / (2 b w) at that speed is about 5.5 s.
speed=$(awk '$1 == "20.00" {print $2}' <<<"$out")
awk -v s="$speed" 'BEGIN { exit !(s > 7800 && s < 7916.3) }' || { echo "speed $speed"; exit 1; }
if err=$("$cadmus" demo spindle --duration -1 2>&1); then
  echo "accepted a negative duration"; exit 1
fi
grep -q "duration must be positive and finite" <<<"$err" || { echo "message: $err"; exit 1; }
echo "cli demo spindle: ok"
