#!/usr/bin/env python3
"""Renders traj plot pictures in headless Chromium and checks the pixels.

usage: check_render.py TRAJ SOURCE_DIR WORK_DIR

The pictures are stacked on one page and shot in one Chromium launch. For
each picture: it is not blank, every
series colour is drawn (curve and markers; a --montecarlo picture's ellipses), and every pixel of a series
colour lies inside the plot frame (<rect class="plot-area">) that the SVG
declares. Exits 77 (ctest SKIP) when Chromium is absent.
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zlib

SKIP = 77
SVG_NS = "{http://www.w3.org/2000/svg}"
COLOUR_TOLERANCE = 24     # max per-channel difference, 0-255, for "this is the series colour"
MIN_SERIES_PIXELS = 40    # a drawn curve covers at least this many pixels of its colour
MIN_INK_FRACTION = 0.01   # share of non-white pixels in a picture that is not blank
CHROMIUM_TIMEOUT_S = 60


def find_chromium():
    env = os.environ.get("TRAJ_CHROMIUM")
    if env:
        return env
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def read_png(path):
    """Returns (width, height, rows of RGB tuples) of an 8-bit RGB/RGBA PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, ihdr = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    width, height, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, colour type {ctype}, interlace {interlace})")
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(b"".join(idat))
    stride = width * bpp
    prev = bytearray(stride)
    pixels = []
    for y in range(height):
        start = y * (stride + 1)
        ftype = raw[start]
        line = bytearray(raw[start + 1:start + 1 + stride])
        if ftype == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 0xFF
        elif ftype == 2:
            line = bytearray((a + b) & 0xFF for a, b in zip(line, prev))
        elif ftype == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 0xFF
        elif ftype == 4:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                up_left = prev[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + paeth(left, prev[i], up_left)) & 0xFF
        elif ftype != 0:
            raise ValueError(f"{path}: bad filter {ftype} in row {y}")
        pixels.append([tuple(line[i:i + 3]) for i in range(0, stride, bpp)])
        prev = line
    return width, height, pixels


def svg_layout(path):
    root = ET.parse(path).getroot()
    width, height = int(root.get("width")), int(root.get("height"))
    frame = next(e for e in root.iter(SVG_NS + "rect") if e.get("class") == "plot-area")
    rect = tuple(float(frame.get(k)) for k in ("x", "y", "width", "height"))
    colours = [e.get("stroke") for e in root.iter(SVG_NS + "path") if e.get("class") in ("trajectory", "ellipse", "histogram")]
    return width, height, rect, colours


def hex_rgb(colour):
    return tuple(int(colour[i:i + 2], 16) for i in (1, 3, 5))


def render(chromium, html, png, width, height):
    profile = tempfile.mkdtemp(prefix="traj-chromium-")
    try:
        cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--disable-extensions", "--disable-dev-shm-usage", "--hide-scrollbars",
               "--force-device-scale-factor=1", f"--user-data-dir={profile}",
               f"--screenshot={png}", f"--window-size={width},{height}", "file://" + os.path.abspath(html)]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=CHROMIUM_TIMEOUT_S)
        if r.returncode != 0 or not os.path.exists(png):
            raise RuntimeError(f"chromium failed (rc {r.returncode}): {r.stderr.strip()[-2000:]}")
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def check_picture(svg, pixels, top):
    """Checks the picture drawn from `svg` at rows top.. of the screenshot."""
    width, height, (fx, fy, fw, fh), colours = svg_layout(svg)
    failures = []
    if len(pixels) < top + height or len(pixels[0]) < width:
        return [f"screenshot too small for the {width}x{height} picture"]
    window = [row[:width] for row in pixels[top:top + height]]
    ink = sum(1 for row in window for p in row if p != (255, 255, 255))
    if ink < MIN_INK_FRACTION * width * height:
        failures.append(f"blank picture: {ink} non-white pixels")
    targets = [hex_rgb(c) for c in colours]
    found = [0] * len(targets)
    outside = [0] * len(targets)
    first_outside = [None] * len(targets)
    for y, row in enumerate(window):
        inside_y = fy <= y + 0.5 <= fy + fh
        for x, p in enumerate(row):
            if p == (255, 255, 255):
                continue
            for k, c in enumerate(targets):
                if max(abs(p[0] - c[0]), abs(p[1] - c[1]), abs(p[2] - c[2])) <= COLOUR_TOLERANCE:
                    found[k] += 1
                    if not (inside_y and fx <= x + 0.5 <= fx + fw):
                        outside[k] += 1
                        first_outside[k] = first_outside[k] or (x, y)
    if not colours:
        failures.append("no <path class=\"trajectory\"> (or \"ellipse\") in the SVG")
    for k, c in enumerate(colours):
        if found[k] < MIN_SERIES_PIXELS:
            failures.append(f"series {k + 1} ({c}): only {found[k]} pixels of its colour")
        if outside[k]:
            failures.append(f"series {k + 1} ({c}): {outside[k]} pixels outside the plot frame "
                            f"{fx},{fy} {fw}x{fh}, first at {first_outside[k]}")
    print(f"{os.path.basename(svg)}: {len(colours)} series, pixels of each series' colour {found}, "
          f"{ink} non-white pixels")
    return failures


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    traj, src, work = sys.argv[1:]
    chromium = find_chromium()
    if not chromium:
        print("SKIP: chromium not found (apt-get install chromium; scripts/test.sh installs it)")
        return SKIP
    os.makedirs(work, exist_ok=True)
    cases = {
        "side": ["plot", os.path.join(src, "scenarios/fig6-10_cannon.json")],
        "vy_t": ["plot", os.path.join(src, "scenarios/fig6-11_terminal.json"), "--x", "t", "--y", "vy"],
        "top": ["plot", "--view", "top", "--set", "launch.speed=40", "--set", "launch.angle=30",
                "--set", "launch.azimuth=10", "--set", "name=drift <&> \"10 deg\"", "--width", "640",
                "--height", "480"],
    }
    failures, pictures = [], []
    # plot --montecarlo: a rocket's landing ellipse over the pad, with a field drawn.
    samples = os.path.join(work, "landing.jsonl")
    r = subprocess.run([traj, "montecarlo", os.path.join(src, "scenarios/model_rocket_parachute.json"), "--samples",
                        "300", "--seed", "1", "--vary-uniform", "wind.speed=2,8", "--vary-normal", "wind.from=180,15",
                        "--samples-out", samples], capture_output=True, text=True)
    if r.returncode != 0:
        failures.append(f"montecarlo: traj exited {r.returncode}: {r.stderr.strip()}")
    else:
        cases["landing"] = ["plot", "--montecarlo", samples, "--hit", "ground.circle=500 m"]
        cases["histogram"] = ["plot", "--montecarlo", samples, "--histogram", "apex"]
    for name, args in cases.items():
        svg = os.path.join(work, f"render_{name}.svg")
        r = subprocess.run([traj, *args, "-o", svg], capture_output=True, text=True)
        if r.returncode != 0:
            failures.append(f"{name}: traj exited {r.returncode}: {r.stderr.strip()}")
            continue
        pictures.append((name, svg) + svg_layout(svg)[:2])
    if pictures:
        # One page stacking every picture: one Chromium launch (~3 s) for all.
        html = os.path.join(work, "render.html")
        png = os.path.join(work, "render.png")
        top, tops, body = 0, [], []
        for name, svg, w, h in pictures:
            tops.append(top)
            body.append(f'<img src="{os.path.basename(svg)}" width="{w}" height="{h}" '
                        f'style="position:absolute;left:0;top:{top}px">')
            top += h
        with open(html, "w", encoding="utf-8") as f:
            f.write("<!DOCTYPE html><html><body style=\"margin:0;background:#fff\">" + "".join(body)
                    + "</body></html>")
        t0 = time.monotonic()
        render(chromium, html, png, max(p[2] for p in pictures), top)
        print(f"chromium: {time.monotonic() - t0:.1f} s")
        _, _, pixels = read_png(png)
        for (name, svg, _, _), t in zip(pictures, tops):
            failures += [f"{name}: {f}" for f in check_picture(svg, pixels, t)]
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
