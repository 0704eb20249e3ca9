#!/usr/bin/env python3
"""Reads a CSV export of the known recording with Python's csv module and
checks every field against record_known_values.

usage: record_check_csv.py CSV DELIMITER DECIMAL EVERY VARIABLES
  DELIMITER: one character, "tab" or "semicolon"; DECIMAL: "." or ","; VARIABLES: "all" or a comma list.
The last column, "event", holds the texts of the events each row shows.
Values other than time must read back bit-exact (the export writes the shortest
text that round-trips). time_s is written with 15 significant digits: the text
is within half a unit of the 15th digit, 5e-15 relative, and reading it back
adds at most half an ulp, 2**-53 relative; the check allows exactly that sum.
"""
import csv
import sys

import record_known_values as known


def main():
    path, delimiter, decimal, every, variables = sys.argv[1:6]
    delimiter = {"tab": "\t", "semicolon": ";"}.get(delimiter, delimiter)
    every = int(every)
    cols = known.positions(variables)
    with open(path, newline="") as f:
        table = list(csv.reader(f, delimiter=delimiter, strict=True))
    header, body = table[0], table[1:]
    assert header == [known.NAMES[i] for i in cols] + ["event"], f"header {header}"
    expected_rows = list(known.rows(every))
    assert len(body) == len(expected_rows), f"{len(body)} rows, expected {len(expected_rows)}"
    time_tolerance = 5e-15 + 2.0 ** -53
    events = known.event_column(every)
    for row, k, event in zip(body, expected_rows, events):
        values = known.record(k)
        assert len(row) == len(cols) + 1, f"record {k}: {len(row)} fields"
        assert row[-1] == event, f"record {k}: event {row[-1]!r}, expected {event!r}"
        for text, i in zip(row[:-1], cols):
            if decimal == ",":
                assert "." not in text, f"record {k}: '{text}' has a '.' with decimal ','"
                text = text.replace(",", ".")
            got = float(text)
            if i == 0:
                assert abs(got - values[0]) <= time_tolerance * abs(values[0]), f"time {text} at {k}"
            else:
                assert known.bits_of(got) == known.bits_of(values[i]), \
                    f"record {k} column {known.NAMES[i]}: {text} != {values[i]!r}"
    shown = sum(1 for e in events if e)
    print(f"{path}: {len(body)} rows x {len(cols)} columns and {shown} event cells read back by the csv module "
          f"(delimiter {delimiter!r}, decimal {decimal!r})")


if __name__ == "__main__":
    main()
