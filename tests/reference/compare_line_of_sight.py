#!/usr/bin/env python3
"""ctest reference.line_of_sight: the .308's range table 30 degrees uphill against line_of_sight.py.

Usage: compare_line_of_sight.py TRAJ SOURCE_DIR. Runs
`traj table scenarios/rifle_308_g1.json --set launch.look_angle=30 --every "500 yd" --to "1000 yd"`
(issue 23's check) and the independent scipy model, and compares each row's
horizontal distance, drop below the line of sight (perpendicular to it) and
its angle. Exit 77 (skipped) when scipy cannot be imported.

Tolerances. Both sides integrate the same point mass at tight tolerances
(traj: its defaults, dop853 at 1e-11; the reference: DOP853 at 1e-12, its
own zero by brentq to 1e-15 rad), so what remains is integration error and
the zero's residual (1e-6 m at 100 yd is 1e-5 in at 1000 yd). Measured:
x within 2e-10 yd, drop within 4e-8 in, drop_moa within 4e-9 MOA. The
tolerances below are far above that and far below any modelling
difference: a 0.1 % change in BC moves the 1000 yd drop by about 0.4 in.
The issue's own figures (about 35.0 MOA, 366.7 in, from a coarser
computation) are checked to their rounding.
"""
import csv
import io
import os
import subprocess
import sys

TOL = {"x": 1e-6, "drop": 1e-4, "drop_moa": 1e-5}  # yd, in, MOA
ISSUE_MOA, ISSUE_MOA_TOL = 35.0, 0.05     # MOA: "35.0 MOA"
ISSUE_DROP, ISSUE_DROP_TOL = 366.7, 0.25  # in: "366.7 in", rounded from a coarser computation


def main():
    traj, src = sys.argv[1], sys.argv[2]
    try:
        import scipy  # noqa: F401
    except ImportError:
        print("scipy is not importable (Debian: python3-scipy): skipped")
        return 77
    ref = subprocess.run([sys.executable, os.path.join(src, "tests", "reference", "line_of_sight.py"), "--table",
                          os.path.join(src, "data", "g1.csv"), "--look", "30", "--ranges", "500,1000"],
                         capture_output=True, text=True)
    if ref.returncode != 0:
        print(ref.stderr, end="")
        return 1
    got = subprocess.run([traj, "table", os.path.join(src, "scenarios", "rifle_308_g1.json"), "--set",
                          "launch.look_angle=30", "--every", "500 yd", "--to", "1000 yd"],
                         capture_output=True, text=True)
    if got.returncode != 0 or got.stderr:
        print(f"traj table: exit {got.returncode}: {got.stderr}", end="")
        return 1
    want = list(csv.DictReader(io.StringIO(ref.stdout)))
    rows = list(csv.DictReader(io.StringIO(got.stdout)))
    if len(rows) != len(want):
        print(f"{len(rows)} rows, expected {len(want)}")
        return 1
    bad = 0
    for r, w in zip(rows, want):
        pairs = {"x": (float(r["x"]), float(w["x_yd"])), "drop": (float(r["drop"]), float(w["drop_in"])),
                 "drop_moa": (float(r["drop_moa"]), float(w["drop_moa"]))}
        if float(r["range"]) != float(w["range_yd"]):
            print(f"range {r['range']} against {w['range_yd']}")
            bad += 1
        for k, (a, b) in pairs.items():
            ok = abs(a - b) <= TOL[k]
            print(f"{r['range']} yd {k}: traj {a:.10g}, reference {b:.10g}, diff {a - b:.2e} (tol {TOL[k]:g})"
                  + ("" if ok else "  FAIL"))
            bad += not ok
    last = rows[-1]
    for name, value, issue, tol in (("drop_moa", float(last["drop_moa"]), ISSUE_MOA, ISSUE_MOA_TOL),
                                    ("drop", float(last["drop"]), ISSUE_DROP, ISSUE_DROP_TOL)):
        ok = abs(value - issue) <= tol
        print(f"1000 yd {name} {value:.4f} against the issue's {issue} (tol {tol})" + ("" if ok else "  FAIL"))
        bad += not ok
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
