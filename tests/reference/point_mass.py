#!/usr/bin/env python3
"""Independent point-mass reference for traj's standard-drag-function flights.

Integrates a point mass under gravity and the standard retardation
    a = -rho |v_rel| v_rel * C_D,std(M) * pi / (8 BC),  BC in kg/m^2,
(BC in lb/in^2 times 0.45359237 / 0.0254^2), v_rel = v - wind,
M = |v_rel| / c, with c = sqrt(1.4 * 287.05287 * T) for a constant
atmosphere (dry air; the ratio of specific heats and the gas constant of
the 1976 US Standard Atmosphere), and writes the state at each exact
multiple of --every downrange.

It shares no code with traj and solves the problem another way: x
(downrange) is the independent variable (d/dx = d/dt / v_x), and the
integration restarts at every row, so each row is an end point of the
integrator, not an event located on a dense output as in traj. The
C_D,std(M) table (the project's data/g7.csv) is interpolated by scipy's
PchipInterpolator, which is the same monotone cubic as traj's (the
Fritsch-Butland weighted harmonic mean of the secants at interior rows,
zero at a local extremum) except for the end slopes: scipy uses a
three-point formula where traj uses the end secant, so the two differ in
the first and last table interval only (for G7: Mach 0-0.05 and 4.5-5).
The Mach range the flight used is printed on stderr and the script fails
when it reaches those intervals, so a comparison never depends on them.
scipy's DOP853 at rtol = atol = 1e-12.

Input: a scenario JSON in SI with bare numbers, reading only
launch.speed (m/s), launch.angle (deg), launch.height (m, default 0),
gravity (m/s^2, default 9.8), drag.bc (lb/in^2), atmosphere.density
(kg/m^3), atmosphere.temperature (degC, default 15) and wind.velocity
([x, y, z] m/s, default 0); any other key must not change the flight.
Output (stdout): CSV x,t,y,z,speed,mach in m, s, m/s.
"""
import argparse
import csv
import json
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator

LB_PER_IN2 = 0.45359237 / 0.0254 ** 2  # kg/m^2 per lb/in^2
GAMMA, R_AIR = 1.4, 287.05287            # dry air, J/(kg K)


def read_table(path):
    mach, cd = [], []
    with open(path) as f:
        for row in csv.reader(line for line in f if not line.lstrip().startswith("#")):
            if not row or row[0].strip() == "mach":
                continue
            mach.append(float(row[0]))
            cd.append(float(row[1]))
    return mach, cd


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario")
    p.add_argument("--table", required=True, help="mach,cd CSV of the standard drag function")
    p.add_argument("--every", type=float, required=True, help="row spacing downrange, m")
    p.add_argument("--to", type=float, required=True, help="last row downrange, m")
    a = p.parse_args()

    with open(a.scenario) as f:
        s = json.load(f)
    mach, cd = read_table(a.table)
    cd_std = PchipInterpolator(np.array(mach), np.array(cd), extrapolate=False)

    launch = s["launch"]
    v0 = float(launch["speed"])
    th = math.radians(float(launch["angle"]))
    y0 = float(launch.get("height", 0.0))
    g = float(s.get("gravity", 9.8))
    bc = float(s["drag"]["bc"]) * LB_PER_IN2
    atm = s.get("atmosphere", {})
    rho = float(atm["density"])
    c = math.sqrt(GAMMA * R_AIR * (float(atm.get("temperature", 15.0)) + 273.15))
    w = np.array(s.get("wind", {}).get("velocity", [0.0, 0.0, 0.0]), dtype=float)
    seen = [math.inf, -math.inf]  # the Mach range the right-hand side was evaluated at

    def rhs(_x, u):
        # u = t, y, z, vx, vy, vz; d/dx = (d/dt) / vx
        v = u[3:6]
        rel = v - w
        sp = float(np.linalg.norm(rel))
        m = sp / c
        seen[0], seen[1] = min(seen[0], m), max(seen[1], m)
        k = rho * sp * float(cd_std(min(max(m, mach[0]), mach[-1]))) * math.pi / (8.0 * bc)
        acc = -k * rel
        acc[1] -= g
        return np.concatenate(([1.0], v[1:3], acc)) / v[0]

    n = int(math.floor(a.to / a.every + 1e-9))
    u = np.array([0.0, y0, 0.0, v0 * math.cos(th), v0 * math.sin(th), 0.0])
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["x", "t", "y", "z", "speed", "mach"])
    x = 0.0
    for k in range(1, n + 1):
        xk = k * a.every
        sol = solve_ivp(rhs, (x, xk), u, method="DOP853", rtol=1e-12, atol=1e-12)
        if not sol.success:
            sys.exit(f"point_mass.py: {sol.message}")
        x, u = xk, sol.y[:, -1]
        t, y, z, vx, vy, vz = u
        rel = np.array([vx, vy, vz]) - w
        out.writerow([f"{v:.17g}" for v in (x, t, y, z, math.sqrt(vx * vx + vy * vy + vz * vz),
                                            np.linalg.norm(rel) / c)])
    print(f"point_mass.py: Mach {seen[0]:.4f} to {seen[1]:.4f}", file=sys.stderr)
    if seen[0] < mach[1] or seen[1] > mach[-2]:
        sys.exit(f"point_mass.py: the flight reaches the first or last table interval "
                 f"(Mach < {mach[1]} or > {mach[-2]}), where PCHIP's end slopes differ from traj's")


if __name__ == "__main__":
    main()
