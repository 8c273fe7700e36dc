#!/usr/bin/env python3
"""Independent reference for tests/regression/spin_crosswind (pure Python, no traj code).

Physics, written from the model definitions in docs/physics.md "Spin (Magnus lift)" and docs/scenario-format.md "Spin":
  omega(t) = omega0 exp(-t / tau) about the unit axis a
  v_rel = v - wind;  S = r |omega| / |v_rel|
  Nathan: C_L = 1.120 S / (0.583 + 2.333 S);  C_D = 0.3008 + 0.0292 rpm / 1000
  F = 1/2 rho |v_rel|^2 A C_L (omega x v_rel) / (|omega| |v_rel|) - 1/2 rho |v_rel| A C_D v_rel
  dv/dt = F / m - g y^
  Mach = |v_rel| / c, c = sqrt(1.4 R T) = 340.294 m/s of dry air at the default 288.15 K (R = 287.05287 J/(kg K))
Integrated with classical RK4 at a fixed step of 1e-5 s (the error, ~h^4, is far
below the test tolerances); the impact on y = 0 is found by bisection on the
length of the last RK4 step. Writes reference.csv with the columns of `traj run`.

Usage: python3 reference.py > reference.csv
"""
import math

M, D = 0.145, 0.074
R, A = D / 2, math.pi * D * D / 4
G, RHO, MU = 9.81, 1.2, 1.8e-5
C_SOUND = math.sqrt(1.4 * 287.05287 * 288.15)
OMEGA0, TAU = 220.0, 5.0
_ax = (0.2, 0.3, 1.0)
_n = math.sqrt(sum(c * c for c in _ax))
AXIS = tuple(c / _n for c in _ax)
WIND = (-3.0, 0.0, 4.0)
SPEED, ANGLE, HEIGHT = 40.0, math.radians(30.0), 1.0
H = 1e-5          # s, RK4 step
INTERVAL = 0.1    # s, output rows
STEPS_PER_ROW = 10000


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def aero(t, v):
    """Force (N) and the diagnostics (re, cd, spin, cl)."""
    w = OMEGA0 * math.exp(-t / TAU)
    vr = tuple(v[i] - WIND[i] for i in range(3))
    sp = norm(vr)
    s = R * abs(w) / sp
    cl = 1.120 * s / (0.583 + 2.333 * s)
    cd = 0.3008 + 0.0292 * (abs(w) * 60.0 / (2.0 * math.pi)) / 1000.0
    q = 0.5 * RHO * sp * sp
    wv = cross(tuple(w * a for a in AXIS), vr)
    k = q * A * cl / (abs(w) * sp)
    lift = tuple(k * c for c in wv)
    drag = tuple(-0.5 * RHO * sp * A * cd * c for c in vr)
    f = tuple(lift[i] + drag[i] for i in range(3))
    cl_eff = math.copysign(norm(lift) / (q * A), w)
    return f, (sp * D * RHO / MU, cd, w, cl_eff)


def rhs(t, x):
    f, _ = aero(t, x[3:])
    return (x[3], x[4], x[5], f[0] / M, f[1] / M - G, f[2] / M)


def rk4(t, x, h):
    k1 = rhs(t, x)
    k2 = rhs(t + h / 2, tuple(x[i] + h / 2 * k1[i] for i in range(6)))
    k3 = rhs(t + h / 2, tuple(x[i] + h / 2 * k2[i] for i in range(6)))
    k4 = rhs(t + h, tuple(x[i] + h * k3[i] for i in range(6)))
    return tuple(x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(6))


def row(t, x):
    _, (re, cd, w, cl) = aero(t, x[3:])
    mach = norm(tuple(x[3 + i] - WIND[i] for i in range(3))) / C_SOUND
    vals = (t,) + tuple(x) + (norm(x[3:]), re, cd, mach, w, cl)
    return ",".join(repr(float(v)) for v in vals)


def main():
    x = (0.0, HEIGHT, 0.0, SPEED * math.cos(ANGLE), SPEED * math.sin(ANGLE), 0.0)
    print("t,x,y,z,vx,vy,vz,speed,re,cd,mach,spin,cl")
    print(row(0.0, x))
    n = 0
    while True:
        t = n * H
        nxt = rk4(t, x, H)
        if nxt[1] < 0.0:
            lo, hi = 0.0, H
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if rk4(t, x, mid)[1] > 0.0:
                    lo = mid
                else:
                    hi = mid
                if hi - lo < 1e-16:
                    break
            h = 0.5 * (lo + hi)
            print(row(t + h, rk4(t, x, h)))
            return
        x = nxt
        n += 1
        if n % STEPS_PER_ROW == 0:
            print(row((n // STEPS_PER_ROW) * INTERVAL, x))


if __name__ == "__main__":
    main()
