#!/usr/bin/env bash
# The complete example of docs/scenario-format.md must be a scenario Cadmus accepts:
# it is cut out of the page, its plant named by absolute path, and checked.
set -euo pipefail
cadmus=$1 repo=$2 out=$3
mkdir -p "$out"
awk '/^## A complete example/ { on = 1 } on && /^```yaml/ { take = 1; next } take && /^```/ { exit } take' \
  "$repo/docs/scenario-format.md" |
  sed "s|^plant: spindle_ode.yaml|plant: $repo/scenarios/spindle/spindle_ode.yaml|; s|spindle_pid.conf|$repo/scenarios/spindle/spindle_pid.conf|" \
  > "$out/example.yaml"
grep -q "^plant: $repo" "$out/example.yaml" || { echo "FAIL: no example found in the page"; exit 1; }
"$cadmus" run "$out/example.yaml" --check
