#!/usr/bin/python3
"""Reference discretisations from scipy.signal.cont2discrete (Debian's
python3-scipy), written for test_discretise_vs_scipy to compare against.

Each case is one line:  name|method|T|num s|den s|num z|den z
with coefficients highest power first, space separated, repr precision.
The cases live here only: the C++ test reads G(s) from this file too.
"""
import sys

import numpy as np
from scipy.signal import cont2discrete

# (name, numerator in s, denominator in s, sampling time): orders 1 to 4,
# with and without direct feedthrough, an integrator, a non-minimum-phase zero.
CASES = [
    ("lag1", [1.0], [1.0, 1.0], 0.1),
    ("lead1_feedthrough", [2.0, 3.0], [1.0, 4.0], 0.05),
    ("spindle_position", [1.0], [0.07, 0.008, 0.0], 1e-3),
    ("underdamped2", [25.0], [1.0, 4.0, 25.0], 0.02),
    ("notch2_feedthrough", [1.0, 0.5, 9.0], [1.0, 2.0, 16.0], 0.01),
    ("nonminimum2", [-1.0, 1.0], [1.0, 1.0, 1.0], 0.5),
    ("third3", [1.0, 2.0], [1.0, 3.0, 5.0, 1.0], 0.1),
    ("third3_feedthrough", [0.5, 0.0, 1.0, 1.0], [1.0, 6.0, 11.0, 6.0], 0.05),
    ("fourth4", [24.0], [1.0, 10.0, 35.0, 50.0, 24.0], 0.1),
    ("fourth4_feedthrough", [1.0, 0.0, 2.0, 0.0, 1.0], [1.0, 2.0, 3.0, 2.0, 1.0], 0.2),
]


def fmt(values):
    return " ".join(repr(float(v)) for v in np.atleast_1d(values))


def main(out_path):
    lines = []
    for name, num, den, dt in CASES:
        for method, scipy_name in (("zoh", "zoh"), ("tustin", "bilinear")):
            numd, dend, _ = cont2discrete((num, den), dt, method=scipy_name)
            lines.append("|".join([name, method, repr(dt), fmt(num), fmt(den),
                                   fmt(np.ravel(numd)), fmt(dend)]))
    with open(out_path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {len(lines)} reference discretisations to {out_path}")


if __name__ == "__main__":
    main(sys.argv[1])
