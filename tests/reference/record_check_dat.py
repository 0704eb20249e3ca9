#!/usr/bin/env python3
"""Reads the raw float32 export of the known recording with numpy.fromfile('<f4')
and checks each file against numpy's own float64 -> float32 conversion of the
known values (IEEE round to nearest even; overflow to infinity).

usage: record_check_dat.py PREFIX EVERY
"""
import os
import sys

import numpy as np

import record_known_values as known


def main():
    prefix, every = sys.argv[1], int(sys.argv[2])
    ks = list(known.rows(every))
    table = np.array([known.record(k) for k in ks], dtype=np.float64)
    with np.errstate(over="ignore"):
        expected = table.astype(np.float32)
    for i, name in enumerate(known.MATLAB_NAMES):
        path = f"{prefix}_{name}.dat"
        assert os.path.getsize(path) == 4 * len(ks), f"{path}: {os.path.getsize(path)} bytes"
        got = np.fromfile(path, dtype="<f4")
        same = got.view("<u4") == expected[:, i].view("<u4")
        assert same.all(), f"{path}: sample {int(np.argmin(same))} is {got[np.argmin(same)]!r}"
    assert np.isinf(np.fromfile(f"{prefix}_big.dat", dtype="<f4")).any(), "no overflow case"
    print(f"{prefix}_*.dat: {len(known.MATLAB_NAMES)} files of {len(ks)} float32 samples match numpy")


if __name__ == "__main__":
    main()
