#!/usr/bin/env bash
# Runs the example of docs/api.md and checks what it prints against the
# spindle's physics: under 20 N m from rest, omega passes 100 rad/s, the set
# after the run_until is one API event, and a set after the end is refused.
set -uo pipefail
example=$1 folder=$2
out=$("$example" "$folder" 2>&1) || { echo "FAIL: the example exited with $?: $out"; exit 1; }
echo "$out"
fail() { echo "FAIL: $1"; exit 1; }
grep -Eq '^omega passed 100 rad/s at t = 0\.[0-9]{3} s$' <<<"$out" || fail "no run_until line"
grep -Eq '^run finished after 2000 steps, omega = [0-9.]+ rad/s, 2001 records$' <<<"$out" || fail "no end line"
[[ $(grep -c '^event at step' <<<"$out") -eq 1 ]] || fail "expected exactly one event"
grep -Eq '^event at step [0-9]+: set torque_command = 5$' <<<"$out" || fail "the API set is not reported"
grep -q '^refused: set torque_command: the run has ended$' <<<"$out" || fail "a set after the end was not refused"
echo "api example: ok"
