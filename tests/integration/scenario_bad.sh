#!/usr/bin/env bash
# Each malformed scenario under tests/scenarios/bad/ must be refused before the
# run starts with the message and place its first line expects.
set -uo pipefail
cadmus=$1 folder=$2
export CADMUS_CACHE_DIR=$3
failures=0
for f in "$folder"/*.yaml; do
  expected=$(head -1 "$f" | sed 's/^# expect: //')
  out=$(cd "$folder" && "$cadmus" run "$(basename "$f")" --check 2>&1) && {
    echo "FAIL: $f was accepted"; failures=$((failures + 1)); continue; }
  grep -qF -- "$(basename "$f"):$expected" <<<"$out" || {
    echo "FAIL: $f"; echo "  expected: $expected"; echo "  got: $out"; failures=$((failures + 1)); }
done
# A scenario that is not there is named as such, not taken for a plant.
out=$(cd "$folder" && "$cadmus" run no_such_scenario.yaml --check 2>&1) && {
  echo "FAIL: a missing scenario was accepted"; failures=$((failures + 1)); }
grep -qF "no_such_scenario.yaml: no such file" <<<"$out" || {
  echo "FAIL: missing scenario"; echo "  got: $out"; failures=$((failures + 1)); }
# The command that makes a missing file runs in the scenario's folder, and the
# hint says so when typed from another one, so that it is right from there too.
out=$(cd "$folder/.." && "$cadmus" run "$(basename "$folder")/cnc_missing_forces.yaml" --check 2>&1)
grep -qF "make it with: (cd $(basename "$folder") && cadmus cutting-forces" <<<"$out" &&
  grep -qF " && cadmus cutting-forces --load heavy --name absent --out-dir forces)" <<<"$out" || {
  echo "FAIL: the made_by hint from another folder"; echo "  got: $out"; failures=$((failures + 1)); }
# A problem of the plant file is named at the plant file's line.
out=$(cd "$folder/.." && "$cadmus" run plant_name_too_long.yaml --check 2>&1) && {
  echo "FAIL: a plant name too long for a file name was accepted"; failures=$((failures + 1)); }
grep -qF "40_plant_name_too_long.yaml:2:7: plant name is 129 characters long" <<<"$out" || {
  echo "FAIL: plant name too long"; echo "  got: $out"; failures=$((failures + 1)); }
((failures == 0)) && echo "bad scenarios: ok"
exit $((failures > 0))
