#!/usr/bin/env python3
"""ctest reference.g7_point_mass: traj table against point_mass.py, row by row.

Usage: compare_table.py TRAJ SOURCE_DIR. Flies tests/reference/g7_si.json
(G7, BC 0.305 lb/in^2, 826.008 m/s = 2710 ft/s at 0.5 deg from 20 m,
constant air 1.225 kg/m^3 at 15 degC, a 4 m/s crosswind and a 2 m/s
headwind, both integrators at rtol = atol = 1e-12) with
`traj table --every 100 --to 1000` and with the independent scipy
reference, and compares t, y, z, speed and mach at each row. Exit 77
(skipped) when scipy cannot be imported.

Tolerances. Both sides integrate the same equations at 1e-12, so what
remains is integration error (~1e-12 relative per unit time, over 1.7 s)
and traj's event location (1e-13 s, i.e. 1e-10 m at 800 m/s; the x of a
row is exact, the error moves into t, y and z). Measured: t within 3.3e-11 s,
y within 4.2e-10 m, z within 1.3e-10 m, speed within 4.6e-8 m/s, mach
within 1.4e-10. The tolerances below are a factor 20-80 above that, so
they do not flicker with the compiler or the libm, and far below any
modelling difference: a 0.1 % change in BC moves y at 1000 m by 7 mm and
the speed by 0.35 m/s; interpolating C_D linearly instead of by the
monotone cubic moves y by 0.4 mm and the speed by 0.02 m/s.
"""
import csv
import io
import os
import subprocess
import sys

TOL = {
    "t": 1e-9,      # s
    "y": 1e-8,      # m
    "z": 1e-8,      # m
    "speed": 1e-6,  # m/s
    "mach": 1e-8,   # dimensionless
}
X_TOL = 1e-9        # m: both tables are at the exact multiples of 100 m


def table(text):
    return list(csv.DictReader(io.StringIO(text)))


def main():
    traj, src = sys.argv[1], sys.argv[2]
    try:
        import scipy  # noqa: F401
    except ImportError:
        print("scipy is not importable (Debian: python3-scipy): skipped")
        return 77
    here = os.path.join(src, "tests", "reference")
    scenario = os.path.join(here, "g7_si.json")
    ref = subprocess.run([sys.executable, os.path.join(here, "point_mass.py"), scenario, "--table",
                          os.path.join(src, "data", "g7.csv"), "--every", "100", "--to", "1000"],
                         capture_output=True, text=True)
    if ref.returncode != 0:
        print(ref.stderr, end="")
        return 1
    print(ref.stderr, end="")
    got = subprocess.run([traj, "table", scenario, "--every", "100", "--to", "1000"], capture_output=True, text=True)
    if got.returncode != 0:
        print(f"traj table: exit {got.returncode}: {got.stderr}", end="")
        return 1
    r, g = table(ref.stdout), table(got.stdout)
    if len(r) != 10 or len(g) != 10:
        print(f"expected 10 rows each, got {len(r)} (reference) and {len(g)} (traj)")
        return 1
    worst = {k: 0.0 for k in TOL}
    ok = True
    for a, b in zip(r, g):
        if abs(float(a["x"]) - float(b["x"])) > X_TOL:
            print(f"x: reference {a['x']}, traj {b['x']}")
            ok = False
        for k, tol in TOL.items():
            d = abs(float(a[k]) - float(b[k]))
            worst[k] = max(worst[k], d)
            if not d <= tol:
                print(f"x = {b['x']}: {k}: reference {a[k]}, traj {b[k]}, |difference| {d:.3g} > {tol:g}")
                ok = False
    print("max |traj - reference|: " + ", ".join(f"{k} {v:.3g}" for k, v in worst.items()))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
