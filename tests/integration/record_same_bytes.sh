#!/usr/bin/env bash
# One recording path, through the real command line: a scenario with events of
# each kind recorded to .csv gives a live CSV that is, byte for byte, what
# `cadmus export --format csv` makes of the run's log; the same run recorded to
# .mat and .dat is exported when it ends, and scipy and numpy read back the
# values the CSV holds.
set -uo pipefail
cadmus=$1 scenario=$2 work=$3 python=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

out=$("$cadmus" run "$scenario" --record "$work/run.csv" 2>&1) || fail "run: $out"
grep -qF "and as CSV to $work/run.csv (1001 rows)" <<<"$out" || fail "no CSV summary in: $out"
out=$("$cadmus" export "$work/run.csv.cadlog" --format csv --out "$work/exported.csv" 2>&1) ||
  fail "export: $out"
cmp "$work/run.csv" "$work/exported.csv" || fail "the live CSV and the export of its log differ"
# The events are in the event column (else the comparison proves little).
for text in '"{at: 0.2, fault: {register: 1, kind: noise, value: 0.5}}"' 'scale: {load_torque: 2.0}' \
            'offset: {omega: 1.0}' 'kind: frozen'; do
  grep -qF "$text" "$work/run.csv" || fail "no event '$text' in the CSV"
done

out=$("$cadmus" run "$scenario" --record "$work/run.mat" 2>&1) || fail "run to .mat: $out"
grep -qF "exported to $work/run.mat" <<<"$out" || fail "no MAT export in: $out"
out=$("$cadmus" run "$scenario" --record "$work/run.dat" 2>&1) || fail "run to .dat: $out"
[[ -f $work/run_omega.dat ]] || fail "no run_omega.dat: $out"
"$python" - "$work" <<'PY' || exit 1
import csv, sys
import numpy as np
import scipy.io
work = sys.argv[1]
rows = list(csv.DictReader(open(f"{work}/run.csv", newline="")))
omega = np.array([float(r["omega"]) for r in rows])
m = scipy.io.loadmat(f"{work}/run.mat")
assert np.array_equal(m["omega"][:, 0], omega), "MAT omega differs from the CSV's"
dat = np.fromfile(f"{work}/run_omega.dat", dtype="<f4")
assert np.array_equal(dat, omega.astype(np.float32)), "float32 omega differs from the CSV's"
print(f"{len(rows)} rows: CSV = export byte for byte; MAT and .dat hold the same omega")
PY
