#!/usr/bin/env python3
"""An independent reader of the binary log, written from docs/recording.md
alone (struct and zlib.crc32, no Cadmus code), checked on the known recording.

usage: record_read_log.py LOG        prints the header and the record count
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


def read_chunks(data, at, ncol):
    records, events, end, seq = [], [], None, 0
    while at + 24 <= len(data) and end is None:
        magic, s, ctype, _, count, plen = struct.unpack_from("<IIHHII", data, at)
        if magic != 0x4B4E4843 or s != seq or at + 24 + plen > len(data):
            break
        (crc,) = struct.unpack_from("<I", data, at + 20 + plen)
        if zlib.crc32(data[at:at + 20 + plen]) != crc:
            break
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
    return records, events, end, len(data) - at


def main():
    data = open(sys.argv[1], "rb").read()
    header, at = read_header(data)
    records, events, end, ignored = read_chunks(data, at, len(header["columns"]))
    print(f"{sys.argv[1]}: plant {header['plant']!r}, {len(header['columns'])} columns, "
          f"{len(records)} records, {len(events)} events, end marker {end is not None}, "
          f"{ignored} bytes ignored")
    if "--check-known" in sys.argv:
        assert [c[0] for c in header["columns"]] == known.NAMES[1:], header["columns"]
        assert [c[1] for c in header["columns"]] == known.UNITS[1:], header["columns"]
        assert header["seed"] == 20100901 and header["step_s"] == 1e-3 and header["every"] == 1
        assert len(records) == known.RECORDS and ignored == 0
        assert end is not None and end == (known.RECORDS, 0, len(known.EVENTS), 0, end[4]), end
        assert [(e[0], e[7]) for e in events] == [(10, 0), (10, 1), (2500, 4), (4998, 5)], events
        for k, r in enumerate(records):
            want = known.record(k)
            assert all(known.bits_of(a) == known.bits_of(b) for a, b in zip(r, want)), f"record {k}"
        print("every record matches record_known_values")


if __name__ == "__main__":
    main()
