#!/usr/bin/env python3
"""record_read_log.py on damaged copies of the known log: each damage is
skipped as docs/recording.md "How a reader validates" says, the reader
resynchronises at the next intact chunk, and every record it keeps is the
known record of its step.

With CADMUS given, `cadmus export` of each damaged copy must keep the same
records: the two readers resynchronise alike.

usage: record_read_damaged.py KNOWN_LOG WORK_DIR [CADMUS]
"""
import csv
import os
import struct
import subprocess
import sys

import record_known_values as known
import record_read_log as reader


def chunk_offsets(data, start):
    offsets, at = [], start
    while at < len(data):
        offsets.append(at)
        (plen,) = struct.unpack_from("<I", data, at + 16)
        at += 24 + plen
    return offsets


def read(data):
    header, at = reader.read_header(bytes(data))
    return reader.read_chunks(bytes(data), at, len(header["columns"]))


def check_kept(records):
    """Every record kept is the known one of its step, in order; returns the steps."""
    steps = [round(r[0] / 1e-3) for r in records]
    assert steps == sorted(set(steps)), "records out of order or repeated"
    for step, r in zip(steps, records):
        want = known.record(step)
        assert all(known.bits_of(a) == known.bits_of(b) for a, b in zip(r, want)), f"step {step}"
    return steps


def exported_times(cadmus, data, work, name):
    """time_s of every row `cadmus export` writes for the log `data` (as printed: the
    steps they stand for are compared, not the bits)."""
    log = os.path.join(work, name.replace(" ", "_") + ".cadlog")
    out = log[:-len(".cadlog")] + ".csv"
    open(log, "wb").write(bytes(data))
    subprocess.run([cadmus, "export", log, "--format", "csv", "--out", out],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out, newline="") as f:
        return [float(row[0]) for row in list(csv.reader(f))[1:]]


def main():
    clean = bytearray(open(sys.argv[1], "rb").read())
    work = sys.argv[2]
    os.makedirs(work, exist_ok=True)
    cadmus = sys.argv[3] if len(sys.argv) > 3 else None
    _, start = reader.read_header(bytes(clean))
    chunks = chunk_offsets(clean, start)
    failures = 0

    def case(name, data, gaps_wanted, end_wanted, lost_wanted):
        nonlocal failures
        records, _, end, gaps, ignored = read(data)
        steps = check_kept(records)
        missing = sorted(set(range(known.RECORDS)) - set(steps))
        ok = (len(gaps) == gaps_wanted and (end is not None) == end_wanted and
              len(missing) == lost_wanted and
              (not missing or missing == list(range(missing[0], missing[-1] + 1))))
        if cadmus:
            same = ([round(t / 1e-3) for t in exported_times(cadmus, data, work, name)] ==
                    [round(r[0] / 1e-3) for r in records])
            ok = ok and same
            name += ", same records as cadmus export" if same else ", NOT the records of cadmus export"
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {len(records)} records, {len(gaps)} gaps "
              f"{[(g[0], g[1], g[2]) for g in gaps]}, end marker {end is not None}, "
              f"{len(missing)} steps lost, {ignored} bytes ignored")
        failures += not ok
        return records, gaps

    # A flipped payload bit in a records chunk: that chunk alone is lost.
    target = next(c for c in chunks[39:] if struct.unpack_from("<H", clean, c + 8)[0] == 1)
    per_chunk = struct.unpack_from("<I", clean, target + 12)[0]
    damaged = bytearray(clean)
    damaged[target + 100] ^= 0x40
    case("flipped bit", damaged, 1, True, per_chunk)

    # Bytes that look like a chunk's start, inserted between two chunks: skipped, nothing lost.
    inserted = bytearray(clean)
    inserted[chunks[20]:chunks[20]] = b"CHNK" + bytes(40)
    case("inserted bytes", inserted, 1, True, 0)

    # A count and length that agree but send the chunk past the end of the file, with
    # intact chunks after it: damage, not a cut-short tail.
    long_length = bytearray(clean)
    plen = struct.unpack_from("<I", clean, target + 16)[0]
    struct.pack_into("<II", long_length, target + 12, per_chunk * 1000, plen * 1000)
    case("length past the end", long_length, 1, True, per_chunk)

    # The file cut inside a chunk: the tail a killed run leaves, ignored and no gap.
    cut = clean[:chunks[len(chunks) // 2] + 30]
    records, _ = case("cut short", cut, 0, False, known.RECORDS - len(read(cut)[0]))
    assert records and read(cut)[4] == 30, "the records before the cut, the 30 bytes after"

    # The clean log has no gap at all.
    case("clean", clean, 0, True, 0)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
