"""The path-finders of thesis V.1 beside SHAPE: one table, as V.3.3 argues the comparison.

Same screens and the same queries for every method: the predefined worlds 0-8 and seeded
cluttered scenes (``utak._core.scene_cluttered(64, 30, seed)``, rectangles and L-shapes),
each projected at ``--resolution`` cells per TABLE square; on each, ``--queries`` seeded
random start/goal pairs in free space (clearance >= 0.5) that the exact shortest path joins
and that the straight line does not (a path to find: the exact path bends at least once; an
empty room, world 0, has none, and gives up after ``MAX_DRAWS`` draws).
A query whose exact path runs through a passage of no width (an object flush with the verge:
``utak.compare.pathfinders.zero_width_passage``) is drawn again, and counted: the exact oracle
passes there, no body can. Each method answers each query ``--rounds`` times; the time is the
median of its searches (the record's ``seconds``: the search alone, as ``timing.per_call``
takes the median over rounds), the table shows the median over queries. SHAPE's planner is
built once per screen before its queries (its own column). Run:

    .venv/bin/python benchmarks/bench_v1.py [--queries 10] [--resolution 2] [--rounds 3]

Prints one markdown table (docs/compare.md, "Path-finders of V.1 beside SHAPE").
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from collections.abc import Callable

# As bench_shape.py: numpy's idle BLAS threads would take the second core from the planner.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import utak  # noqa: E402
from utak.compare import pathfinders as pf  # noqa: E402
from utak.shape import Screen, exact_path  # noqa: E402

Query = tuple[tuple[float, float], tuple[float, float]]
Method = Callable[[Screen, tuple[float, float], tuple[float, float]], pf.PathResult]

THOMSON_DEPTH = 5
MAX_DRAWS = 500

#: (name, code, what it needs from the representation, the call)
METHODS: list[tuple[str, str, str, Method]] = [
    (
        "Shakey: visibility graph",
        "Rust",
        "Cartesian polygons: every extreme (convex) vertex, a visibility test for every pair",
        pf.visibility_graph,
    ),
    (
        f"Thomson: AND/OR left/right, depth {THOMSON_DEPTH}",
        "Python",
        "Cartesian polygons: line-shape intersections, the extreme points seen from a point",
        lambda scr, s, g: pf.thomson(scr, s, g, depth=THOMSON_DEPTH),
    ),
    (
        "A* on the 8-connected network (h Euclidean)",
        "Rust",
        "the screen's cells, free or not",
        pf.grid_astar,
    ),
    (
        "SHAPE k=1",
        "Rust",
        "the screen's cells with object names; the skeleton and pathgraph built once; polygons to tighten",
        lambda scr, s, g: pf.skeletal(scr, s, g, k=1),
    ),
    (
        "SHAPE k=4",
        "Rust",
        "as SHAPE k=1",
        lambda scr, s, g: pf.skeletal(scr, s, g, k=4),
    ),
    (
        "SHAPE k=1, untightened (along the skeleton)",
        "Rust",
        "the screen's cells and the skeleton only",
        lambda scr, s, g: pf.skeletal(scr, s, g, k=1, tighten="none"),
    ),
]


def screens(resolution: float, clutter: list[int]) -> list[tuple[str, Screen]]:
    out = [(f"world {n}", Screen.from_world(utak.World.predefined(n), resolution=resolution)) for n in range(9)]
    for seed in clutter:
        w = utak.World.from_dict(utak._core.scene_cluttered(64, 30, seed))
        out.append((f"cluttered {seed}", Screen.from_world(w, resolution=resolution)))
    return out


def queries(scr: Screen, n: int, seed: int) -> tuple[list[Query], int, int]:
    """``n`` seeded queries; how many drawn were dropped as a straight line, and for a
    passage of no width."""
    rng = np.random.default_rng(seed)
    hi = np.array(scr.size) / scr.resolution
    out: list[Query] = []
    straight = slits = 0
    for _ in range(MAX_DRAWS):
        if len(out) == n:
            break
        p = rng.uniform(0, hi, (2, 2))
        if not (scr.clearance(p) >= 0.5).all():
            continue
        s, g = (float(p[0, 0]), float(p[0, 1])), (float(p[1, 0]), float(p[1, 1]))
        e = exact_path(scr, s, g)
        if e is None:
            continue
        if len(e[0]) == 2:
            straight += 1
            continue
        if pf.zero_width_passage(scr, e[0]):
            slits += 1
            continue
        out.append((s, g))
    return out, straight, slits


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--queries", type=int, default=10, help="queries per screen")
    p.add_argument("--resolution", type=float, default=2.0, help="cells per TABLE square")
    p.add_argument("--rounds", type=int, default=3, help="searches per query and method (the median is kept)")
    p.add_argument("--clutter", type=int, nargs="*", default=[1, 2, 3], help="seeds of the cluttered scenes")
    args = p.parse_args()

    rows: dict[str, dict[str, list[float]]] = {m[0]: {k: [] for k in ("ratio", "clear", "time", "cost", "distinct", "found")} for m in METHODS}
    builds: list[float] = []
    nq = dropped = lines = 0
    all_screens = screens(args.resolution, args.clutter)
    for idx, (_, scr) in enumerate(all_screens):
        qs, straight, slits = queries(scr, args.queries, 1000 + idx)
        dropped += slits
        lines += straight
        t0 = time.perf_counter()
        scr.holes  # SHAPE's planner: skeleton, cuts, pathgraph
        builds.append(time.perf_counter() - t0)
        for s, g in qs:
            e = exact_path(scr, s, g)
            assert e is not None
            nq += 1
            for name, _, _, fn in METHODS:
                runs = [fn(scr, s, g) for _ in range(args.rounds)]
                r, row = runs[0], rows[name]
                row["found"].append(r.found)
                row["time"].append(statistics.median(x.seconds for x in runs))
                row["cost"].append(r.cost)
                row["distinct"].append(r.distinct)
                if r.found:
                    row["ratio"].append(r.length / e[1])
                    row["clear"].append(r.clearances[0])

    print(
        f"{len(all_screens)} screens (worlds 0-8; cluttered 64 x 64, 30 objects, seeds {' '.join(map(str, args.clutter))}) "
        f"at {args.resolution:g} cells per square; {nq} queries ({args.queries} per screen, clearance >= 0.5, "
        f"the straight line obstructed; drawn again: {lines} straight lines, {dropped} with an exact path "
        f"through a passage of no width); "
        f"{args.rounds} rounds per query. SHAPE's planner build per screen: median "
        f"{statistics.median(builds) * 1e3:.1f} ms, max {max(builds) * 1e3:.1f} ms.\n"
    )
    print(
        "| method | code | solved | length / exact: median | worst | within 1% | clearance: median | "
        "time per query: median | cost per query: median | distinct routes offered: mean | max | needs from the representation |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, code, needs, fn in METHODS:
        row = rows[name]
        ratio = np.array(row["ratio"])
        unit = fn(*probe(all_screens)).cost_unit
        print(
            f"| {name} | {code} | {int(sum(row['found']))}/{nq} | {np.median(ratio):.4f} | {ratio.max():.4f} | "
            f"{np.mean(ratio <= 1.01) * 100:.0f}% | {np.median(row['clear']):.2f} | {np.median(row['time']) * 1e3:.3f} ms | "
            f"{np.median(row['cost']):.0f} {unit} | {np.mean(row['distinct']):.2f} | {max(row['distinct']):.0f} | {needs} |",
            flush=True,
        )
    return 0


def probe(all_screens: list[tuple[str, Screen]]) -> tuple[Screen, tuple[float, float], tuple[float, float]]:
    """A query on the empty world 0, to read each method's cost unit."""
    return all_screens[0][1], (5.0, 5.0), (10.0, 10.0)


if __name__ == "__main__":
    sys.exit(main())
