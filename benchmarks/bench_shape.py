"""SHAPE benchmark: skeletal path-finding against grid A* on the same screens, in one process.

One world (a 1024-unit room with 30 random convex obstacles, seeded) is projected at 1024^2
and 4096^2 cells. For each screen: the planner is built once (the thesis's SKEL-3 skeleton
without step points, pruned at bay 4; the exact distance transform for clearances, holes,
pathgraph), then the same 100 random queries are answered by skeletal path-finding (k=1 and
k=3, exact tightening) and by grid A* (8-connected, octile heuristic), and each length is
divided by the exact shortest path (visibility graph). Routes describe themselves on first
use (figure V.12's objects on either side): the "described" row asks for every route's
description too. Run:

    .venv/bin/python benchmarks/bench_shape.py [--queries 100] [--only 1024]

Prints one markdown table (the "## SHAPE" section of BENCHMARKS.md).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

# numpy's BLAS threads, which nothing timed here uses, spin idle after any BLAS call and took
# the second core from the planner's build, which works on two threads (holes and cuts, the
# skeleton's buffers mapped ahead): the 4096^2 build moved between 0.49 and 0.85 s from run
# to run, and held at 0.47-0.51 s with one BLAS thread. Set before numpy is imported.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "python"))
from test_shape_scenes import clutter  # noqa: E402

from utak.shape import Screen, astar, exact_path, find_path  # noqa: E402

SIZE = 1024.0


def queries(scr: Screen, n: int, seed: int) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        p = rng.uniform(4, SIZE - 4, (64, 2))
        ok = p[scr.clearance(p) >= 3.0]
        for a, b in zip(ok[0::2], ok[1::2]):
            if len(out) < n:
                out.append(((float(a[0]), float(a[1])), (float(b[0]), float(b[1]))))
    return out


def run(resolution: float, skeleton: str, n: int, polys: dict) -> dict:
    scr = Screen.from_polygons(polys, (0, 0, SIZE, SIZE), resolution=resolution, skeleton=skeleton)
    qs = queries(scr, n, 7)
    t = time.perf_counter()
    scr.holes  # builds the planner: distance transform, skeleton, cuts, pathgraph
    build = time.perf_counter() - t
    res: dict = {"cells": scr.size[0], "skeleton": skeleton, "build": build, "sk1": [], "sk3": [], "sk3d": [], "thesis": [], "astar": [], "exact": []}
    for s, g in qs:
        e = exact_path(scr, s, g)
        assert e is not None
        res["exact"].append(e[1])
        t = time.perf_counter()
        r1 = find_path(scr, s, g, k=1)
        t1 = time.perf_counter()
        r3 = find_path(scr, s, g, k=3)
        t3 = time.perf_counter()
        a = astar(scr, s, g)
        ta = time.perf_counter()
        rt = find_path(scr, s, g, k=1, tighten="thesis")
        td = time.perf_counter()
        rd = find_path(scr, s, g, k=3)
        described = [r.steps for r in rd]
        res["sk3d"].append((time.perf_counter() - td, rd[0].length))
        assert all(described)
        res["thesis"].append((td - ta, rt[0].length))
        res["sk1"].append((t1 - t, r1[0].length))
        res["sk3"].append((t3 - t1, r3[0].length))
        # A*'s cell path from centre to centre, plus the start and goal offsets.
        res["astar"].append((ta - t3, a.length))
    return res


def summary(res: dict) -> list[str]:
    ex = np.array(res["exact"])
    rows = []
    n = len(ex)
    a_t = np.array([t for t, _ in res["astar"]])
    for key, label in (("sk1", "skeleton k=1"), ("sk3", "skeleton k=3"), ("sk3d", "skeleton k=3, described"), ("thesis", "skeleton k=1, thesis's rope")):
        t = np.array([q for q, _ in res[key]])
        ratio = np.array([l for _, l in res[key]]) / ex
        one = (res["build"] + t[0]) / a_t[0]
        many = (res["build"] + t.sum()) / a_t.sum()
        rows.append(
            f"| {res['cells']}² | {label} ({res['skeleton']}) | {res['build'] * 1e3:.0f} ms | {np.median(t) * 1e3:.2f} ms | "
            f"{(res['build'] + t[0]) * 1e3:.0f} ms | {(res['build'] + t.sum()):.2f} s | "
            f"{1 / one:.2f}x | {1 / many:.1f}x | {np.median(a_t) / np.median(t):.0f}x | "
            f"{np.median(ratio):.4f} | {ratio.max():.4f} | {np.mean(ratio <= 1.01) * 100:.0f}% |"
        )
    ar = np.array([l for _, l in res["astar"]]) / ex
    rows.append(
        f"| {res['cells']}² | grid A* (octile) | — | {np.median(a_t) * 1e3:.2f} ms | {a_t[0] * 1e3:.0f} ms | {a_t.sum():.2f} s | 1x | 1x | 1x | "
        f"{np.median(ar):.4f} | {ar.max():.4f} | {np.mean(ar <= 1.01) * 100:.0f}% |"
    )
    del n
    return rows


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--queries", type=int, default=100)
    p.add_argument("--only", type=int, choices=(1024, 4096), help="run one screen size only")
    args = p.parse_args()
    polys = clutter(1, n=30, size=SIZE)
    print(f"One world: {len(polys)} convex obstacles in a {SIZE:.0f} x {SIZE:.0f} room; {args.queries} random queries (clearance >= 3).")
    print("Speed-up columns: skeleton's time / A*'s time inverted (one query: build + 1 query vs 1 A*;")
    print("100 queries: build + all queries vs all A*; per query: median query vs median A*).\n")
    print("| screen | method | build | median query | 1 query (incl. build) | all queries (incl. build) | speed-up, 1 query | speed-up, all | speed-up per query | median length / exact | worst | within 1% |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    runs = [(1.0, "skel3"), (4.0, "skel3")]
    if args.only:
        runs = [r for r in runs if r[0] * SIZE == args.only]
    for resolution, skeleton in runs:
        for row in summary(run(resolution, skeleton, args.queries, polys)):
            print(row, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
