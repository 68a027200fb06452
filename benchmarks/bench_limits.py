"""The sizes docs/limits.md reports: the largest world, polygon, screen and skeleton image,
each measured in a fresh process for its peak memory (ru_maxrss) and wall time, beside the
estimate the memory limit (utak.limits) refuses by.

    .venv/bin/python benchmarks/bench_limits.py [--quick]

Each case runs in its own interpreter, so one peak does not hide another's.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys

from tqdm import tqdm

# Each case: (label, python code run after the prelude; it sets `units` (the cells, squares
# or vertices it worked on) and `estimate` (bytes the limit charges, or None)).
PRELUDE = """
import json, math, resource, sys, time
import numpy as np
import utak
import utak.render
def room(w, h):
    d = utak.World.predefined(0).to_dict()
    d["size"] = [w, h]
    d["verge"] = [[0.5, 0.5], [w - 0.5, 0.5], [w - 0.5, h - 0.5], [0.5, h - 0.5]]
    d["utak"] = {"position": [1.5, 1.5], "heading": 0.0}
    d["objects"] = [{"name": "box", "colour": "A", "movable": True,
                     "polygon": [[w / 2 - 3, h / 2 - 3], [w / 2 + 3, h / 2 - 3], [w / 2 + 3, h / 2 + 3], [w / 2 - 3, h / 2 + 3]]}]
    return d
def circle(n, r, cx, cy):
    a = 2 * np.pi * np.arange(n) / n
    return np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], axis=1).tolist()
def comb(n, x0, y0, width, height):
    teeth = n // 4
    xs = x0 + np.linspace(0, width, 2 * teeth + 1)
    pts = [[x0, y0]]
    for k in range(teeth):
        a, b = xs[2 * k], xs[2 * k + 1]
        pts += [[a, y0 + height], [b, y0 + height], [b, y0 + 1], [xs[2 * k + 2], y0 + 1]]
    return pts[:-1] + [[x0 + width, y0]]
def star(n, r0, r1, cx, cy):
    k = np.arange(n)
    r = np.where(k % 2 == 0, r1, r0)
    a = 2 * np.pi * k / n
    return np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], axis=1).tolist()
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t0 = time.perf_counter()
"""

EPILOGUE = """
wall = time.perf_counter() - t0
peak = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - base) * 1024
print(json.dumps({"wall": wall, "peak": peak, "units": units, "estimate": estimate}))
"""


def cases(quick: bool) -> list[tuple[str, str, str]]:
    out = []
    sides = [(1024, 1024), (4096, 4096), (16384, 4096)] if not quick else [(1024, 1024)]
    for w, h in sides:
        out.append((
            f"world {w} x {h}: load + Tabletop + 100 slides",
            "squares",
            f"t = utak.Tabletop(utak.World.from_dict(room({w}, {h})))\n"
            f"for k in range(100): t.slide(3.0, 'NE' if k % 2 else 'E')\n"
            f"units = {w} * {h}; estimate = units * 8",
        ))
    shapes = {
        "a circle of radius 900": "circle({n}, 900, 1024, 1024)",
        "a comb with teeth 1500 tall": "comb({n}, 200, 200, 1600, 1500)",
        "a star, spikes from radius 300 to 900": "star({n}, 300, 900, 1024, 1024)",
    }
    for n in ([10_000, 100_000, 1_000_000] if not quick else [10_000]):
        for label, make in shapes.items():
            if n == 1_000_000 and "star" not in label:
                continue
            out.append((
                f"polygon of {n} vertices ({label}) in a 2048 x 2048 world: load",
                "vertices",
                f"poly = {make.format(n=n)}\nd = room(2048, 2048)\nd['objects'] = [{{'name': 'p', 'colour': 'A', 'movable': False, 'polygon': poly}}]\n"
                f"t0 = time.perf_counter()\nutak.World.from_dict(d)\nunits = len(poly); estimate = None",
            ))
    for w in ([512, 1024, 2048] if not quick else [512]):
        out.append((
            f"screen {w} x {w} (world at resolution 1) + find_path k=3",
            "cells",
            f"scr = utak.shape.Screen.from_world(utak.World.from_dict(room({w}, {w})))\n"
            f"utak.shape.find_path(scr, (1.5, 1.5), ({w} - 2.5, {w} - 2.5), k=3)\n"
            f"units = {w} * {w}; estimate = units * 256",
        ))
    for n in ([1024, 2048, 4096] if not quick else [1024]):
        for kind, code in (
            ("random noise 30%", f"img = np.random.default_rng(0).random(({n}, {n})) > 0.3"),
            ("room (7% obstacles)", f"img = np.ones(({n}, {n}), bool); img[{n}//4:{n}//4+{n}//8, {n}//4:{n}//2] = False"),
        ):
            out.append((
                f"skeleton {n} x {n}, {kind}: graph + pathgraph",
                "cells",
                f"{code}\nt0 = time.perf_counter()\nsk = utak.skeleton(img); sk.graph; sk.pathgraph\n"
                f"units = {n} * {n}; estimate = units * 256",
            ))
    for scale in ([12, 32] if not quick else [12]):
        out.append((
            f"render of a 512 x 512 world at scale {scale}",
            "pixels",
            f"im = utak.render.render(utak.Tabletop(utak.World.from_dict(room(512, 512))), scale={scale})\n"
            f"units = im.width * im.height; estimate = None",
        ))
    return out


SINGULAR = {"squares": "square", "vertices": "vertex", "cells": "cell", "pixels": "pixel"}


def human(n: float) -> str:
    for unit in ("B", "KiB", "MiB", "GiB"):
        if n < 1024 or unit == "GiB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1024
    raise AssertionError


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="the smallest case of each kind only")
    args = ap.parse_args()
    rows = []
    for label, unit, code in tqdm(cases(args.quick), desc="limits", unit="case"):
        r = subprocess.run([sys.executable, "-c", PRELUDE + code + EPILOGUE], capture_output=True, text=True)
        if r.returncode != 0:
            rows.append(f"| {label} | failed: {r.stderr.strip().splitlines()[-1]} | | | |")
            continue
        m = json.loads(r.stdout.strip().splitlines()[-1])
        per = m["peak"] / m["units"]
        est = "" if m["estimate"] is None else human(m["estimate"])
        rows.append(f"| {label} | {m['wall']:.2f} s | {human(m['peak'])} ({per:.1f} B per {SINGULAR[unit]}) | {est} |")
    print("| case | wall | peak memory above the interpreter | charged by the limit |")
    print("|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
