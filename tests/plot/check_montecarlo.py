#!/usr/bin/env python3
"""traj plot --montecarlo: the ellipses are montecarlo's statistics, drawn to scale.

usage: check_montecarlo.py TRAJ SOURCE_DIR WORK_DIR

For a rocket's landing points and a rifle's hits on a target plane: the 1-sigma
ellipse's semi-axes the SVG declares (data-major, data-minor) equal the
statistics' `dispersion` (or `target_dispersion`) major and minor as the
statistics print them (--precision 6), the k-sigma ellipses are k times those,
and each ellipse's path, measured in pixels against the axis ticks, has those
semi-axes and the statistics' centre. A --histogram's bars count the statistics'
values. Bad input is one line and its exit code.
"""
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

SVG_NS = "{http://www.w3.org/2000/svg}"
PRECISION = 6          # significant digits the statistics are printed with
GEOMETRY_TOL_PX = 0.05  # the path's vertices and ticks are written to 0.01 px
SCALE_TOL = 1e-4        # relative: two ticks 0.01 px off over a few hundred px

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(traj, args, **kw):
    return subprocess.run([traj, *args], capture_output=True, text=True, **kw)


def axis_scale(root, axis):
    """Pixels per data unit and the pixel of 0, from the tick labels of the axis ('x' or 'y')."""
    g = next(e for e in root.iter(SVG_NS + "g") if e.get("class") == f"axis {axis}-axis")
    ticks = [(float(t.text), float(t.get(axis))) for t in g.iter(SVG_NS + "text") if t.get("class") == "tick-label"]
    (v0, p0), (v1, p1) = ticks[0], ticks[-1]
    if axis == "y":  # the label sits 4 px below its tick
        p0, p1 = p0 - 4.0, p1 - 4.0
    per = (p1 - p0) / (v1 - v0)
    return per, p0 - v0 * per


def path_points(d):
    return [(float(a), float(b)) for a, b in re.findall(r"[ML](-?[\d.]+),(-?[\d.]+)", d)]


def check_picture(name, traj, samples, stats, key, mean_keys, zones):
    r = run(traj, ["plot", "--montecarlo", samples, *zones, "-o", samples + ".svg"])
    check(r.returncode == 0, f"{name}: plot exits 0 ({r.returncode} {r.stderr.strip()})")
    if r.returncode != 0:
        return
    root = ET.parse(samples + ".svg").getroot()
    d = stats[key]
    ellipses = {int(e.get("data-sigma")): e for e in root.iter(SVG_NS + "path") if e.get("class") == "ellipse"}
    check(sorted(ellipses) == [1, 2, 3], f"{name}: the 1-, 2- and 3-sigma ellipses")
    for axis in ("major", "minor"):
        drawn = float(ellipses[1].get("data-" + axis))
        check(float(f"{drawn:.{PRECISION}g}") == d[axis],
              f"{name}: the 1-sigma {axis} {drawn:.{PRECISION}g} equals the statistics' {d[axis]}")
    sx, x0 = axis_scale(root, "x")
    sy, y0 = axis_scale(root, "y")
    check(abs(abs(sx) - abs(sy)) < SCALE_TOL * abs(sx), f"{name}: one scale on both axes ({sx:.6g}, {sy:.6g} px/unit)")
    centre = next(e for e in root.iter(SVG_NS + "path") if e.get("class") == "centre")
    cx, cy = float(centre.get("data-x")), float(centre.get("data-y"))
    check(float(f"{cx:.{PRECISION}g}") == d[mean_keys[0]] and float(f"{cy:.{PRECISION}g}") == d[mean_keys[1]],
          f"{name}: the centre ({cx:.{PRECISION}g}, {cy:.{PRECISION}g}) is the statistics' mean")
    u0, v0 = x0 + cx * sx, y0 + cy * sy  # the centre, px
    for k, e in sorted(ellipses.items()):
        pts = path_points(e.get("d"))
        radii = [math.hypot(u - u0, v - v0) / abs(sx) for u, v in pts]
        tol = GEOMETRY_TOL_PX / abs(sx)
        major, minor = k * d["major"], k * d["minor"]
        check(abs(float(e.get("data-major")) - major) <= 1e-5 * major,
              f"{name}: the {k}-sigma ellipse's data-major is {k} x major")
        # The vertices sample the ellipse at 2 degree steps of its parameter, the major axis' ends included.
        check(abs(max(radii) - major) <= tol + 5e-7 * major,
              f"{name}: {k}-sigma drawn semi-major {max(radii):.6g} = {major:.6g} (tol {tol:.2g})")
        check(min(radii) >= minor - tol - 5e-7 * minor and min(radii) <= minor * (1 + 1e-3) + tol,
              f"{name}: {k}-sigma drawn semi-minor {min(radii):.6g} ~ {minor:.6g}")
    pts = [c for c in root.iter(SVG_NS + "g") if c.get("class") == "samples"][0]
    check(int(pts.get("data-count")) == d["count"], f"{name}: {pts.get('data-count')} points, the statistics' count")


def bad(name, traj, args, code, message):
    r = run(traj, args)
    lines = r.stderr.strip().split("\n")
    check(r.returncode == code and len(lines) == 1 and message in lines[0] and r.stdout == "",
          f"{name}: exit {r.returncode} (want {code}), one line: {r.stderr.strip()!r}")


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    traj, src, work = sys.argv[1:]
    os.makedirs(work, exist_ok=True)
    rocket = os.path.join(work, "landing.jsonl")
    r = run(traj, ["montecarlo", os.path.join(src, "scenarios/model_rocket_parachute.json"), "--samples", "400",
                   "--seed", "3", "-j2", "--precision", str(PRECISION), "--vary-uniform", "wind.speed=2,8",
                   "--vary-normal", "wind.from=180,15", "--vary-normal", "rocket.thrust_scale=1,0.05",
                   "--samples-out", rocket])
    check(r.returncode == 0, f"rocket montecarlo exits 0 ({r.stderr.strip()})")
    check_picture("rocket", traj, rocket, json.loads(r.stdout), "dispersion", ("mean_x", "mean_z"),
                  ["--hit", "ground.circle=500 m", "--hit", "ground.polygon=0,-150;700,-150;700,150;0,150"])
    stats = json.loads(r.stdout)
    r = run(traj, ["plot", "--montecarlo", rocket, "--histogram", "apex", "-o", rocket + ".hist.svg"])
    check(r.returncode == 0, f"histogram: plot exits 0 ({r.stderr.strip()})")
    if r.returncode == 0:
        root = ET.parse(rocket + ".hist.svg").getroot()
        h = next(e for e in root.iter(SVG_NS + "path") if e.get("class") == "histogram")
        check(int(h.get("data-count")) == stats["apex"]["count"],
              f"histogram: {h.get('data-count')} values, the statistics' apex count {stats['apex']['count']}")
        sy, y0 = axis_scale(root, "y")
        heights = [round((y0 - float(v)) / -sy) for v in re.findall(r"V(-?[\d.]+)H", h.get("d"))]
        check(sum(heights) == stats["apex"]["count"], f"histogram: the bars' heights sum to {sum(heights)}")
    rifle = os.path.join(work, "plate.jsonl")
    r = run(traj, ["montecarlo", os.path.join(src, "scenarios/rifle_308_g1.json"), "--samples", "400", "--seed", "1",
                   "-j2", "--precision", str(PRECISION), "--set", "target.distance=800 yd", "--set",
                   "launch.zero=800 yd", "--set", "wind=[0,0,0]", "--vary-normal", "launch.speed=2650,15",
                   "--vary-normal", "wind.2=0 mph,1 mph", "--samples-out", rifle])
    check(r.returncode == 0, f"rifle montecarlo exits 0 ({r.stderr.strip()})")
    check_picture("rifle", traj, rifle, json.loads(r.stdout), "target_dispersion", ("mean_windage", "mean_drop"),
                  ["--hit", "target.circle=5 in"])

    scenario = os.path.join(src, "scenarios/model_rocket.json")
    bad("not a samples file", traj, ["plot", "--montecarlo", scenario], 2, "sample: required in a sample record")
    bad("missing file", traj, ["plot", "--montecarlo", os.path.join(work, "none.jsonl")], 3, "none.jsonl")
    bad("a zone of the other plane", traj, ["plot", "--montecarlo", rifle, "--hit", "ground.circle=5"], 2,
        "--hit ground.circle=5: a zone on the ground")
    bad("--hit without --montecarlo", traj, ["plot", scenario, "--hit", "ground.circle=5"], 2, "--hit")
    bad("unknown figure", traj, ["plot", "--montecarlo", rocket, "--histogram", "bogus"], 2,
        "--histogram bogus: unknown figure")
    stopped = os.path.join(work, "stopped.jsonl")
    r = run(traj, ["montecarlo", os.path.join(src, "scenarios/model_rocket_parachute.json"), "--samples", "20",
                   "--set", "solver.max_time=2", "--vary-normal", "rocket.thrust_scale=1,0.05",
                   "--samples-out", stopped])
    bad("no impacts", traj, ["plot", "--montecarlo", stopped], 2, "none of its 20 sample records landed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
