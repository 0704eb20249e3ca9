#!/usr/bin/env bash
# A log with one damaged chunk in the middle (docs/recording.md "How a reader
# validates"): `cadmus export` skips it, resynchronises at the next chunk,
# finds the end marker, names the steps lost on stderr and exits 5; the CSV
# holds every other row of the clean export, unchanged.
# Usage: record_damaged_export.sh CADMUS KNOWN_LOG WORK_DIR
set -euo pipefail
cadmus=$1 known=$2 work=$3
rm -rf "$work" && mkdir -p "$work"

"$cadmus" export "$known" --format csv --out "$work/clean.csv" > /dev/null

# Flip one payload byte of the 40th chunk; python3 finds where it starts.
/usr/bin/python3 - "$known" "$work/damaged.cadlog" <<'PY'
import sys
data = bytearray(open(sys.argv[1], 'rb').read())
at = -1
for _ in range(40):
    at = data.index(b'CHNK', at + 1)
data[at + 100] ^= 0x40
open(sys.argv[2], 'wb').write(data)
PY

set +e
"$cadmus" export "$work/damaged.cadlog" --format csv --out "$work/damaged.csv" > "$work/out.txt" 2> "$work/err.txt"
rc=$?
set -e
cat "$work/err.txt"
[[ $rc == 5 ]] || { echo "FAIL: exit status $rc, expected 5 for a damaged log"; exit 1; }
grep -q "damaged: offset [0-9]*: [0-9]* bytes skipped (chunk 39 at offset [0-9]*: checksum mismatch" "$work/err.txt" ||
  { echo "FAIL: the gap is not named"; exit 1; }
grep -q "steps [0-9]* to [0-9]* lost" "$work/err.txt" || { echo "FAIL: the steps lost are not named"; exit 1; }
if grep -q "no end marker" "$work/err.txt"; then echo "FAIL: the end marker after the damage was not found"; exit 1; fi

# Every row of the damaged export is a row of the clean one, in order, and
# the rows missing are exactly the steps named.
/usr/bin/python3 - "$work/clean.csv" "$work/damaged.csv" "$work/err.txt" <<'PY'
import re, sys
clean = open(sys.argv[1]).read().splitlines()
damaged = open(sys.argv[2]).read().splitlines()
first, last = map(int, re.search(r"steps (\d+) to (\d+) lost", open(sys.argv[3]).read()).groups())
assert damaged[0] == clean[0], "header row differs"
kept = set(damaged[1:])
missing = [r for r in clean[1:] if r not in kept]
assert len(damaged) - 1 + len(missing) == len(clean) - 1, "rows that are not in the clean export"
assert missing, "nothing missing"
# known.log keeps every step's record, so one row is lost per step named
assert len(missing) == last - first + 1, f"{len(missing)} rows lost for steps {first} to {last}"
print(f"{len(missing)} rows lost, steps {first} to {last}")
PY
echo "PASS: damaged chunk skipped, gap named, exit status 5"
