#!/usr/bin/env python3
"""An independent reader of the binary log, written from docs/recording.md
alone (struct and zlib.crc32, no Cadmus code), checked on the known recording.

A damaged chunk is skipped: the reader resynchronises at the next intact chunk
and names the gap, as docs/recording.md says (record_read_damaged.py tests it).

usage: record_read_log.py LOG        prints the header, the record count and the gaps
       record_read_log.py LOG --check-known
           also checks every record against record_known_values and that the
           log is complete (end marker with the right counts, nothing after it)
"""
import struct
import sys
import zlib

import record_known_values as known


def read_str(body, at):
    (n,) = struct.unpack_from("<I", body, at)
    return body[at + 4:at + 4 + n].decode("utf-8"), at + 4 + n


def read_header(data):
    assert data[:8] == b"CADMUSLG", "bad magic"
    version, flags, length = struct.unpack_from("<HHI", data, 8)
    assert version == 1, f"version {version}"
    (crc,) = struct.unpack_from("<I", data, 16 + length)
    assert zlib.crc32(data[:16 + length]) == crc, "header checksum"
    body = data[16:16 + length]
    step_s, seed, start_ns, every = struct.unpack_from("<dQqQ", body, 0)
    at = 32
    plant, at = read_str(body, at)
    scenario, at = read_str(body, at)
    (ncol,) = struct.unpack_from("<I", body, at)
    at += 4
    columns = []
    for _ in range(ncol):
        name, at = read_str(body, at)
        unit, at = read_str(body, at)
        kind, type_ = body[at], body[at + 1]
        at += 2
        columns.append((name, unit, kind, type_))
    (nvar,) = struct.unpack_from("<I", body, at)
    at += 4
    for _ in range(nvar):
        _, at = read_str(body, at)
        _, at = read_str(body, at)
        at += 2 + 8 + 8 + 8
    (nev,) = struct.unpack_from("<I", body, at)
    at += 4
    events = []
    for _ in range(nev):
        text, at = read_str(body, at)
        events.append(text)
    assert at == length, "header body length"
    header = dict(step_s=step_s, seed=seed, start_ns=start_ns, every=every, plant=plant,
                  scenario=scenario, columns=columns, events=events)
    return header, 16 + length + 4


CHUNK_MAGIC = 0x4B4E4843


def chunk_problem(data, at, ncol, seq):
    """None when an intact chunk with sequence number `seq` starts at `at` (any
    later number when `seq` is None), else what is wrong with it; docs/recording.md
    "How a reader validates", step 2."""
    if at + 20 > len(data):
        return "header cut short"
    magic, s, ctype, _, count, plen = struct.unpack_from("<IIHHII", data, at)
    if magic != CHUNK_MAGIC:
        return "bad magic"
    if ctype not in (1, 2, 3):
        return "unknown type"
    want = {1: count * (ncol + 1) * 8, 2: count * 48, 3: 40}[ctype]
    if plen != want:
        return "length disagrees with count"
    if at + 24 + plen > len(data):
        return "runs past the end"
    (crc,) = struct.unpack_from("<I", data, at + 20 + plen)
    if zlib.crc32(data[at:at + 20 + plen]) != crc:
        return "checksum mismatch"
    if seq is not None and s != seq:
        return "sequence number"
    return None


def next_intact(data, at, ncol, last_seq):
    """The offset of the next intact chunk after `at` whose sequence number is
    later than `last_seq`, or None (step 3)."""
    find = at + 1
    while True:
        find = data.find(b"CHNK", find)
        if find < 0:
            return None
        if chunk_problem(data, find, ncol, None) is None:
            (s,) = struct.unpack_from("<I", data, find + 4)
            if s > last_seq:
                return find
        find += 1


def read_chunks(data, at, ncol):
    """Records, events, the end marker, the gaps as (offset, bytes, problem) and the
    bytes ignored at the end (a cut-short tail, or anything after the end marker)."""
    records, events, end, gaps, seq = [], [], None, [], 0
    while at < len(data) and end is None:
        problem = chunk_problem(data, at, ncol, seq)
        if problem is not None:
            found = next_intact(data, at, ncol, seq - 1)
            if found is None:
                if problem in ("header cut short", "runs past the end"):
                    break  # the tail a killed run leaves: ignored, not damage
                gaps.append((at, len(data) - at, problem))
                at = len(data)
                break
            gaps.append((at, found - at, problem))
            at = found
            (seq,) = struct.unpack_from("<I", data, at + 4)
        _, _, ctype, _, count, plen = struct.unpack_from("<IIHHII", data, at)
        payload = data[at + 20:at + 20 + plen]
        if ctype == 1:
            values = struct.unpack(f"<{count * (ncol + 1)}d", payload)
            records += [values[i:i + ncol + 1] for i in range(0, len(values), ncol + 1)]
        elif ctype == 2:
            events += [struct.unpack_from("<qddIIiiB", payload, 48 * i) for i in range(count)]
        elif ctype == 3:
            end = struct.unpack("<QQQQq", payload)
        at += 24 + plen
        seq += 1
    return records, events, end, gaps, len(data) - at


def main():
    data = open(sys.argv[1], "rb").read()
    header, at = read_header(data)
    records, events, end, gaps, ignored = read_chunks(data, at, len(header["columns"]))
    print(f"{sys.argv[1]}: plant {header['plant']!r}, {len(header['columns'])} columns, "
          f"{len(records)} records, {len(events)} events, end marker {end is not None}, "
          f"{len(gaps)} gaps, {ignored} bytes ignored")
    for offset, length, problem in gaps:
        print(f"  gap at offset {offset}: {length} bytes skipped ({problem})")
    if "--check-known" in sys.argv:
        assert [c[0] for c in header["columns"]] == known.NAMES[1:], header["columns"]
        assert [c[1] for c in header["columns"]] == known.UNITS[1:], header["columns"]
        assert header["seed"] == 20100901 and header["step_s"] == 1e-3 and header["every"] == 1
        assert len(records) == known.RECORDS and ignored == 0 and not gaps, gaps
        assert end is not None and end == (known.RECORDS, 0, len(known.EVENTS), 0, end[4]), end
        assert [(e[0], e[7]) for e in events] == [(10, 0), (10, 1), (2500, 4), (4998, 5)], events
        for k, r in enumerate(records):
            want = known.record(k)
            assert all(known.bits_of(a) == known.bits_of(b) for a, b in zip(r, want)), f"record {k}"
        print("every record matches record_known_values")


if __name__ == "__main__":
    main()
