#!/usr/bin/env python3
"""Independent reference for a range table along an inclined line of sight.

The .308 Winchester of scenarios/rifle_308_g1.json (168 gr, G1 BC 0.462
lb/in^2, 2650 ft/s, sight 1.5 in above the bore, zeroed at 100 yd, dry air
at 59 degF and 29.92 inHg, g = 32.2 ft/s^2), fired with the line of sight
`--look` degrees above the horizontal. Prints, for each slant range R of
--ranges (yd), where the bullet crosses the plane perpendicular to the line
of sight at R: the horizontal distance (yd), the drop below the line of
sight measured perpendicular to it (in) and the drop seen from the sight,
atan(drop / R) (MOA).

It shares no code with traj and solves the problem its own way:
- the standard retardation a = -rho |v| v C_D,G1(M) pi / (8 BC) with
  C_D,G1 from data/g1.csv through scipy's PchipInterpolator (traj's monotone
  cubic but for the end intervals, Mach 0-0.05 and 4.5-5, which the flight
  does not reach), rho = p / (R T), c = sqrt(1.4 R T), R = 287.05287 J/(kg K);
- the zero: the bore angle above a level line of sight whose flight crosses
  the line 100 yd downrange, by scipy's brentq, each candidate integrated
  to x = 100 yd with x as the independent variable;
- the inclined shot: the elevation is look + that bore angle (the rifle and
  sight tilt together), integrated in time by scipy's DOP853 at
  rtol = atol = 1e-12 with a terminal event at each range R, the distance
  along the line of sight from the sight, (r - o) . u = R.
"""
import argparse
import csv
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator
from scipy.optimize import brentq

FT, IN, YD = 0.3048, 0.0254, 0.9144
GR = 0.45359237 / 7000.0
LB_PER_IN2 = 0.45359237 / IN ** 2
IN_HG = 3386.389
R_AIR, GAMMA = 287.05287, 1.4


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--table", required=True, help="data/g1.csv")
    p.add_argument("--look", type=float, required=True, help="look angle, deg")
    p.add_argument("--ranges", required=True, help="comma-separated slant ranges, yd")
    a = p.parse_args()

    mach, cd = [], []
    with open(a.table) as f:
        for row in csv.reader(line for line in f if not line.lstrip().startswith("#")):
            if row and row[0].strip() != "mach":
                mach.append(float(row[0]))
                cd.append(float(row[1]))
    cd_g1 = PchipInterpolator(np.array(mach), np.array(cd), extrapolate=False)

    T = (59.0 - 32.0) * 5.0 / 9.0 + 273.15
    rho = 29.92 * IN_HG / (R_AIR * T)
    c = math.sqrt(GAMMA * R_AIR * T)
    g = 32.2 * FT
    bc = 0.462 * LB_PER_IN2
    v0 = 2650.0 * FT
    h = 1.5 * IN

    def accel(v):
        sp = float(np.linalg.norm(v))
        k = rho * sp * float(cd_g1(sp / c)) * math.pi / (8.0 * bc)
        acc = -k * v
        acc[1] -= g
        return acc

    def rhs_t(_t, u):  # u = x, y, vx, vy
        return np.concatenate((u[2:4], accel(u[2:4])))

    def rhs_x(_x, u):  # u = t, y, vx, vy; d/dx = (d/dt) / vx
        return np.concatenate(([1.0], [u[3]], accel(u[2:4]))) / u[2]

    def zero_miss(rel):  # the bullet's height above the level line of sight at 100 yd
        u0 = [0.0, 0.0, v0 * math.cos(rel), v0 * math.sin(rel)]
        sol = solve_ivp(rhs_x, (0.0, 100 * YD), u0, method="DOP853", rtol=1e-12, atol=1e-12)
        return sol.y[1, -1] - h

    rel = brentq(zero_miss, 0.0, 0.01, xtol=1e-15)
    look = math.radians(a.look)
    along = np.array([math.cos(look), math.sin(look)])
    up = np.array([-math.sin(look), math.cos(look)])
    origin = h * up
    el = look + rel
    u0 = np.array([0.0, 0.0, v0 * math.cos(el), v0 * math.sin(el)])
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["range_yd", "x_yd", "drop_in", "drop_moa"])
    for R in (float(r) * YD for r in a.ranges.split(",")):
        ev = lambda _t, u, R=R: (u[0:2] - origin) @ along - R  # noqa: E731
        ev.terminal, ev.direction = True, 1.0
        sol = solve_ivp(rhs_t, (0.0, 10.0), u0, method="DOP853", rtol=1e-12, atol=1e-12, events=ev)
        if not sol.t_events[0].size:
            sys.exit(f"line_of_sight.py: the flight does not reach {R / YD} yd")
        pos = sol.y_events[0][0][0:2]
        drop = -(pos - origin) @ up
        out.writerow([f"{R / YD:.17g}", f"{pos[0] / YD:.17g}", f"{drop / IN:.17g}",
                      f"{math.degrees(math.atan2(drop, R)) * 60.0:.17g}"])


if __name__ == "__main__":
    main()
