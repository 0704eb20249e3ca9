#!/usr/bin/env bash
# cadmus check / build / run on plant files as a user writes them: a good one
# builds once and then comes from the cache; a compile error is reported at
# its YAML line and column, by build and by check, and leaves no cache entry; a missing compiler is
# named; a warning is shown at its YAML line; a state that becomes NaN stops
# the run with its name; no plant the project ships draws a warning.
set -uo pipefail
cadmus=$1 plants=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export CADMUS_CACHE_DIR=$work/cache
export LC_ALL=C  # the compiler quotes names in ASCII then
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect_in() { grep -qF -- "$1" <<<"$2" || fail "expected '$1' in: $2"; }

good=$plants/good/every_feature.yaml
out=$("$cadmus" check --no-compile "$good" 2>&1) || fail "check of a good file: $out"
expect_in "every_feature.yaml: ok (not compiled)" "$out"
out=$("$cadmus" build "$good" 2>&1) || fail "build: $out"
expect_in "built plant 'every_feature'" "$out"
out=$("$cadmus" build "$good" 2>&1) || fail "second build: $out"
expect_in "cached plant 'every_feature'" "$out"
out=$("$cadmus" run "$good" --offline --duration 1 --set force=3 --set 'taps[2]=7' \
  --set stiffness=50 --quiet --record "$work/every.csv" 2>&1) || fail "run: $out"
expect_in "500 steps of 0.002 s" "$out"
header=$(head -1 "$work/every.csv")
expect_in "time_s,x,v,force,push,stiffness,taps[0],taps[1],taps[2],samples" "$header"
[[ $(wc -l <"$work/every.csv") -eq 502 ]] || fail "expected 501 rows and a header"
last=$(tail -1 "$work/every.csv")
expect_in ",50,1,2,7,500," "$last"

out=$("$cadmus" run "$good" --offline --duration 1 --set mass=3 2>&1) && fail "set a constant"
expect_in "a constant cannot be set; declare it as a parameter" "$out"
out=$("$cadmus" run "$good" --offline --duration 1 --set nothing=3 2>&1) && fail "set unknown"
expect_in "has no variable 'nothing'" "$out"

bad=$plants/compile_error/misspelt.yaml
out=$("$cadmus" build "$bad" 2>&1) && fail "a misspelt equation compiled"
expect_in "$bad:17:21: error: 'velocity' was not declared in this scope" "$out"
# check compiles the equations too: the same message at the same line, without
# the generated code's context or the build's own heading.
out=$("$cadmus" check "$bad" 2>&1) && fail "check passed a misspelt equation"
expect_in "$bad:17:21: error: 'velocity' was not declared in this scope" "$out"
expect_in "$bad: its equations do not compile" "$out"
grep -qE "compiling plant|In (member )?function|Plant_" <<<"$out" && fail "check showed more than the messages: $out"
out=$("$cadmus" check "$good" 2>&1) || fail "check of a good file: $out"
expect_in "every_feature.yaml: ok (checked and compiled)" "$out"
ls "$CADMUS_CACHE_DIR" | grep -q misspelt && fail "a failed build left a cache entry"
ls "$CADMUS_CACHE_DIR" | grep -q '^tmp-' && fail "a failed build left a work folder"

# A bracket left open in a model's init: the compiler reports it at the generated
# code around the init, which #line maps to the init's YAML line too.
init=$plants/compile_error/init_unbalanced.yaml
out=$("$cadmus" build "$init" 2>&1) && fail "an init with an open bracket compiled"
first=$(grep -m1 -E "^[^ ]+:[0-9]+:[0-9]+: (error|warning|note):" <<<"$out")
[[ $first == "$init:11:"* ]] || fail "the first message is not at the init's YAML line: $out"
grep -q "plant\.cpp" <<<"$out" && fail "a message points at the generated file: $out"

# A warning is reported at its YAML line, without the generated code's context,
# and again when the plant comes from the cache; the build still succeeds.
warned=$plants/warnings/unused_variable.yaml
for build in built cached; do
  out=$("$cadmus" build "$warned" 2>&1) || fail "a plant with a warning did not build: $out"
  expect_in "$build plant 'unused_variable'" "$out"
  expect_in "$warned:13:16: warning: unused variable 'spare' [-Wunused-variable]" "$out"
  grep -qE "In (member )?function|Plant_|plant\.cpp" <<<"$out" && fail "generated code's context shown: $out"
done

out=$(CXX=/nonexistent/g++ "$cadmus" build "$bad" 2>&1) && fail "built without a compiler"
expect_in "C++ compiler '/nonexistent/g++' not found" "$out"

nan=$plants/compile_error/nan_at_one_second.yaml
out=$("$cadmus" run "$nan" --offline --duration 5 --quiet --record "$work/nan.csv" 2>&1) &&
  fail "a NaN run succeeded"
expect_in "state 'y' became inf at t = 1.01 s (step 101); last finite values: y = " "$out"
[[ $(wc -l <"$work/nan.csv") -eq 102 ]] || fail "the recording must keep the header and the 101 finite samples"

# Arrays at the length limit build at the size of short ones and run with a recording
# and the monitor (whose rings once took 65536 records of 131074 values: bad_alloc).
big=$plants/good/array_at_limit.yaml
out=$("$cadmus" run "$big" --offline --duration 0.01 --quiet --monitor --record "$work/big.csv" 2>&1) ||
  fail "a plant with arrays at the limit: $out"
expect_in "recorded 11 steps" "$out"
[[ $(wc -l <"$work/big.csv") -eq 12 ]] || fail "expected 11 rows and a header in big.csv"
[[ $(head -1 "$work/big.csv" | tr ',' '\n' | wc -l) -eq $((2 + 2 * 65536 + 1)) ]] ||
  fail "expected time_s, x, two arrays of 65536 and event as columns"
[[ $(tail -1 "$work/big.csv" | awk -F, '{print $(NF-1)}') == 10 ]] || fail "counts[65535] is not the step index"
out=$("$cadmus" check "$plants/bad/37_array_length_above_limit.yaml" 2>&1) && fail "an array of 10^8 passed check"
expect_in "above the limit of 65536 elements" "$out"

# Every plant the project ships builds and runs.
for plant in "$plants"/../../scenarios/*/*.yaml; do
  [[ $(basename "$plant") == scenario* ]] && continue
  out=$("$cadmus" run "$plant" --offline --duration 0.1 --quiet 2>&1) || fail "$plant: $out"
  grep -q "warning:" <<<"$out" && fail "$plant builds with warnings: $out"
done

((failures == 0)) && echo "plantdef cli: ok"
exit $((failures > 0))
