"""The values tests/integration/record_tool.cpp records, computed here
independently (integer arithmetic and IEEE double operations only), for the
export checkers: record_check_csv.py, record_check_dat.py, record_check_mat.py.

Record k (k = 0 .. RECORDS-1) is [time_s = k * 1e-3, then COLUMNS in order].
"""
import math
import struct

RECORDS = 5000
MASK = (1 << 64) - 1
FLOAT32_MAX = 3.4028234663852886e38  # (2 - 2**-23) * 2**127

# (recorded name, unit, MATLAB name the MAT export must use)
COLUMNS = [
    ("ramp", "m", "ramp"),
    ("bits", "1", "bits"),
    ("tiny", "N", "tiny"),
    ("big", "N m", "big"),
    ("taps[0]", "rad", "taps_0"),
    ("taps[1]", "rad", "taps_1"),
    ("taps[2]", "rad", "taps_2"),
    ("end", "", "end_"),             # a keyword; no unit
    ("2nd-order", "1/s", "x2nd_order"),
    ("time_s", "s", "time_s_2"),     # taken by the export's own time column
]
NAMES = ["time_s"] + [c[0] for c in COLUMNS]
MATLAB_NAMES = ["time_s"] + [c[2] for c in COLUMNS]
UNITS = ["s"] + [c[1] for c in COLUMNS]


def splitmix64(x):
    z = (x + 0x9E3779B97F4A7C15) & MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


def from_bits(b):
    return struct.unpack("<d", struct.pack("<Q", b))[0]


def bits_of(v):
    return struct.unpack("<Q", struct.pack("<d", v))[0]


def _bits(k):
    v = from_bits(splitmix64(k))
    return v if math.isfinite(v) else -float(k)


def _tiny(k):
    s = splitmix64(k + 1000003)
    return from_bits((s & ((1 << 52) - 1)) | (s & (1 << 63)))


BIG = [FLOAT32_MAX, FLOAT32_MAX + 2.0 ** 103, FLOAT32_MAX + 2.0 ** 102, -1e300, 1e-50,
       1 + 2.0 ** -24, 1 + 3 * 2.0 ** -24, 16777217.0, -0.0, 0.1]


def record(k):
    kd = float(k)
    return [kd * 1e-3, kd * 0.25, _bits(k), _tiny(k), BIG[k % 10],
            (3 * kd + 0) / 7.0, (3 * kd + 1) / 7.0, (3 * kd + 2) / 7.0,
            -kd if k % 2 else kd, kd * -1e-7, kd * 0.5]


# (applied before step, text as run::describe writes it), in the order applied.
EVENTS = [
    (10, "load step on"),
    (10, "set taps[2] = 0.5"),
    (2500, "sensor register 3: bias 0.25"),
    (4998, "paused"),
]


def event_column(every):
    """The CSV's event cell of each exported row: the row of record k ends
    step k - 1, so an event applied before step s shows on the first exported
    row with k >= s + 1; events after the last row appear nowhere."""
    cells, pending = [], list(EVENTS)
    for k in rows(every):
        here = [text for step, text in pending if step + 1 <= k]
        pending = [e for e in pending if e[0] + 1 > k]
        cells.append("; ".join(here))
    return cells


def rows(every):
    """The record indices an export with --every EVERY keeps."""
    return range(0, RECORDS, every)


def positions(variables):
    """Record positions of an export of VARIABLES ("all", or a comma list
    as given to --variables, where an array's base name means its elements)."""
    if variables == "all":
        return list(range(len(NAMES)))
    chosen = [0]
    for name in variables.split(","):
        chosen += [i for i, n in enumerate(NAMES) if i > 0 and (n == name or n.startswith(name + "["))]
    return chosen
