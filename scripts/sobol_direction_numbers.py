#!/usr/bin/env python3
"""Write data/sobol_joe_kuo.txt: the first 64 dimensions of the Sobol' direction numbers
of S. Joe and F. Y. Kuo, "Constructing Sobol sequences with better two-dimensional
projections", SIAM J. Sci. Comput. 30 (2008) 2635-2654, the set "new-joe-kuo-6.21201"
(https://web.maths.unsw.edu.au/~fkuo/sobol/).

No network: the numbers are read from the copy that SciPy ships (Debian's python3-scipy,
scipy/stats/_sobol_direction_numbers.npz: `poly`, each dimension's primitive polynomial as
an integer whose bits are its coefficients, and `vinit`, its initial direction numbers
m_1..m_s). Only the data is used, none of SciPy's code. The output is in Joe and Kuo's own
layout, one dimension a line: d s a m_1 ... m_s (s the degree, a the inner coefficients).

Usage: /usr/bin/python3 scripts/sobol_direction_numbers.py [NPZ] > data/sobol_joe_kuo.txt
"""
import sys

import numpy as np

DIMENSIONS = 64  # traj's limit on the varied inputs of --sampler sobol
NPZ = sys.argv[1] if len(sys.argv) > 1 else "/usr/lib/python3/dist-packages/scipy/stats/_sobol_direction_numbers.npz"

data = np.load(NPZ)
poly, vinit = data["poly"], data["vinit"]
print("# Sobol' direction numbers: S. Joe and F. Y. Kuo (2008), the set new-joe-kuo-6.21201,")
print(f"# its first {DIMENSIONS} dimensions (dimension 1, all m_k = 1, is implicit as in Joe and Kuo's file).")
print("# Written by scripts/sobol_direction_numbers.py from SciPy's copy of the set")
print("# (scipy/stats/_sobol_direction_numbers.npz, Debian python3-scipy 1.10.1).")
print("# Columns: d s a m_1 ... m_s (dimension, degree of the primitive polynomial, its inner")
print("# coefficients as bits, the initial direction numbers).")
for d in range(2, DIMENSIONS + 1):
    p = int(poly[d - 1])
    s = p.bit_length() - 1
    a = (p >> 1) & ((1 << (s - 1)) - 1)
    m = [int(v) for v in vinit[d - 1][:s]]
    assert all(v % 2 == 1 and v < (1 << (k + 1)) for k, v in enumerate(m)), d
    assert all(int(v) == 0 for v in vinit[d - 1][s:]), d
    print(d, s, a, *m)
