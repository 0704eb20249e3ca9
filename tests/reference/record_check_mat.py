#!/usr/bin/env python3
"""Reads the MAT export of the known recording with scipy.io.loadmat and checks
every variable bit-exact, the MATLAB names, and the cadmus_info struct.

usage: record_check_mat.py MAT EVERY
"""
import sys

import numpy as np
import scipy.io

import record_known_values as known


def main():
    path, every = sys.argv[1], int(sys.argv[2])
    ks = list(known.rows(every))
    table = np.array([known.record(k) for k in ks], dtype=np.float64)
    mat = scipy.io.loadmat(path)
    names = sorted(n for n in mat if not n.startswith("__"))
    assert names == sorted(known.MATLAB_NAMES + ["cadmus_info"]), f"variables {names}"
    for i, name in enumerate(known.MATLAB_NAMES):
        v = mat[name]
        assert v.dtype == np.float64 and v.shape == (len(ks), 1), f"{name}: {v.dtype} {v.shape}"
        same = v[:, 0].view(np.uint64) == table[:, i].view(np.uint64)
        assert same.all(), f"{name}: row {int(np.argmin(same))}"
    info = scipy.io.loadmat(path, simplify_cells=True)["cadmus_info"]
    assert info["plant"] == "export check", info["plant"]
    assert info["scenario"] == "tests/integration/record.cmake", info["scenario"]
    seed = mat["cadmus_info"]["seed"][0, 0]
    assert seed.dtype == np.uint64 and int(seed[0, 0]) == 20100901, seed
    assert info["step_s"] == 1e-3 and info["record_every"] == 1 and info["export_every"] == every
    assert info["start_utc"].endswith("Z") and len(info["start_utc"]) == 20, info["start_utc"]
    # scipy returns an empty MATLAB text as an empty array, not as "".
    units = {k: v if isinstance(v, str) else "".join(v) for k, v in info["units"].items()}
    assert units == dict(zip(known.MATLAB_NAMES, known.UNITS)), units
    assert list(info["event_step"]) == [float(s) for s, _ in known.EVENTS], info["event_step"]
    assert list(info["event_time_s"]) == [s * 1e-3 for s, _ in known.EVENTS], info["event_time_s"]
    assert list(info["event_text"]) == [t for _, t in known.EVENTS], info["event_text"]
    print(f"{path}: {len(known.MATLAB_NAMES)} variables of {len(ks)} rows read back by scipy.io.loadmat")


if __name__ == "__main__":
    main()
