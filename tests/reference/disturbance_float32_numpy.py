#!/usr/bin/env python3
"""Writes a raw little-endian float32 file of awkward values with numpy, and
the same values' bit patterns as hex text, for the C++ reader's test
(test_disturbance_recorded: Float32FileFromNumpy).

usage: disturbance_float32_numpy.py OUT_PREFIX
writes OUT_PREFIX.dat (the samples) and OUT_PREFIX.txt (one 0xXXXXXXXX a line).
NaN and infinity are left out: the reader refuses them by design.
"""
import os
import sys

import numpy as np


def awkward_values():
    f32 = np.finfo(np.float32)
    fixed = [
        0.0, -0.0, 1.0, -1.0,
        f32.tiny, -f32.tiny,                           # smallest normal
        f32.smallest_subnormal, -f32.smallest_subnormal,
        np.nextafter(f32.tiny, 0, dtype=np.float32),  # largest subnormal
        3 * f32.smallest_subnormal,
        f32.max, -f32.max, np.nextafter(f32.max, 0, dtype=np.float32),
        1 + f32.eps, 1 - f32.epsneg,
        0.1, 1.0 / 3.0, np.pi, 1e-30, -3e38, 16777217.0,  # 2^24 + 1 rounds to even
        1000.0, 2500.0, 4000.0,
    ]
    rng = np.random.default_rng(20100901)
    spread = rng.standard_normal(400) * 10.0 ** rng.integers(-40, 38, 400)
    raw = rng.integers(0, 2 ** 32, 2000, dtype=np.uint64).astype(np.uint32).view(np.float32)
    values = np.concatenate([np.array(fixed, dtype=np.float32),
                             spread.astype(np.float32), raw])
    return values[np.isfinite(values)]


def main():
    prefix = sys.argv[1]
    os.makedirs(os.path.dirname(prefix) or ".", exist_ok=True)
    values = awkward_values().astype("<f4")
    values.tofile(prefix + ".dat")
    with open(prefix + ".txt", "w") as text:
        for bits in values.view("<u4"):
            text.write(f"0x{int(bits):08x}\n")
    subnormal = np.count_nonzero((values != 0) & (np.abs(values) < np.finfo(np.float32).tiny))
    print(f"wrote {values.size} float32 samples ({subnormal} subnormal) to {prefix}.dat/.txt")


if __name__ == "__main__":
    main()
