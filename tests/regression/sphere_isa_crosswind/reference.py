#!/usr/bin/env python3
"""Independent reference for tests/regression/sphere_isa_crosswind (pure Python, no traj code).

Physics, from the published definitions:
  Cd(Re): Morrison (2013) eq. 8.83 for a smooth sphere, Re = |v_rel| D rho / mu
  air: US 1976 standard atmosphere troposphere at geometric altitude 1000 m + y:
       H = r0 h / (r0 + h), T = 288.15 - 0.0065 H, p = 101325 (T / 288.15)^(g0 / (R L)),
       rho = p / (R T), mu = 1.458e-6 T^1.5 / (T + 110.4), speed of sound c = sqrt(1.4 R T)
  F = -1/2 rho |v_rel| A Cd v_rel, v_rel = v - wind;  dv/dt = F / m - g y^, g = 9.8
Integrated with classical RK4 at a fixed step of 1e-5 s; the impact on y = 0 is
found by bisection on the length of the last RK4 step. Writes the columns of
`traj run`: t,x,y,z,vx,vy,vz,speed,re,cd,mach (Mach = |v_rel| / c).

Usage: python3 reference.py > reference.csv
"""
import math

M, D = 0.43, 0.22
A = math.pi * D * D / 4
G = 9.8
SITE = 1000.0
WIND = (-2.0, 0.0, 5.0)
SPEED, ANGLE, AZ, HEIGHT = 45.0, math.radians(40.0), math.radians(5.0), 2.0
H = 1e-5
INTERVAL = 0.1
STEPS_PER_ROW = 10000


def air(y):
    r0, g0, R, L = 6356766.0, 9.80665, 287.05287, 0.0065
    h = SITE + y
    Hg = r0 * h / (r0 + h)
    T = 288.15 - L * Hg
    p = 101325.0 * (T / 288.15) ** (g0 / (R * L))
    return p / (R * T), 1.458e-6 * T ** 1.5 / (T + 110.4), math.sqrt(1.4 * R * T)


def cd(re):
    a, b, c = re / 5.0, re / 2.63e5, re / 1e6
    return 24 / re + 2.6 * a / (1 + a ** 1.52) + 0.411 * b ** -7.94 / (1 + b ** -8) + 0.25 * c / (1 + c)


def aero(s):
    rho, mu, _ = air(s[1])
    u = (s[3] - WIND[0], s[4] - WIND[1], s[5] - WIND[2])
    sp = math.sqrt(u[0] ** 2 + u[1] ** 2 + u[2] ** 2)
    re = sp * D * rho / mu
    c = cd(re)
    return rho, u, sp, re, c


def f(s):
    rho, u, sp, re, c = aero(s)
    q = 0.5 * rho * sp * A * c / M
    return (s[3], s[4], s[5], -q * u[0], -q * u[1] - G, -q * u[2])


def rk4(s, h):
    k1 = f(s)
    k2 = f([s[i] + 0.5 * h * k1[i] for i in range(6)])
    k3 = f([s[i] + 0.5 * h * k2[i] for i in range(6)])
    k4 = f([s[i] + h * k3[i] for i in range(6)])
    return [s[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(6)]


def row(t, s):
    _, u, sr, re, c = aero(s)
    sp = math.sqrt(s[3] ** 2 + s[4] ** 2 + s[5] ** 2)
    return ",".join(repr(v) for v in [t] + list(s) + [sp, re, c, sr / air(s[1])[2]])


def main():
    v = (SPEED * math.cos(ANGLE) * math.cos(AZ), SPEED * math.sin(ANGLE), SPEED * math.cos(ANGLE) * math.sin(AZ))
    s = [0.0, HEIGHT, 0.0, v[0], v[1], v[2]]
    print("t,x,y,z,vx,vy,vz,speed,re,cd,mach")
    print(row(0.0, s))
    n = 0
    while True:
        nxt = rk4(s, H)
        if nxt[1] <= 0.0 and nxt[4] < 0.0:
            lo, hi = 0.0, H
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                (lo, hi) = (mid, hi) if rk4(s, mid)[1] > 0.0 else (lo, mid)
            hit = rk4(s, hi)
            hit[1] = 0.0
            print(row(n * H + hi, hit))
            return
        s = nxt
        n += 1
        if n % STEPS_PER_ROW == 0:
            print(row(n * H, s))


main()
