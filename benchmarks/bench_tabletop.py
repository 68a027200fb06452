"""TABLETOP actions per second through Python, and exact contacts against a shapely peer.

Run:  .venv/bin/python benchmarks/bench_tabletop.py  [--quick]

Prints, for each scene, the median time per action through the Python API, and for the
``exact`` mode the ratio against what a researcher would otherwise write: shapely overlap
tests marching along the motion and bisecting the first bracket (same shapes, same motion,
same answer to 1e-6). Figures go into BENCHMARKS.md.
"""

from __future__ import annotations

import argparse
import math
import time

import shapely
from shapely import affinity
from shapely.geometry import Polygon, box

import utak
from utak import _core

from timing import per_call



def actions(t: utak.Tabletop, repeat: int) -> dict[str, float]:
    out = {}
    free = t.copy()
    out["slide 5"] = per_call(lambda k: free.slide(5.0 if k % 2 else -5.0, 0.3), repeat)
    held = t.copy()
    if held.hold().response != "OK":
        return out
    out["pushto 2"] = per_call(lambda k: held.pushto(2.0 if k % 2 else -2.0, 1.2), repeat)
    out["turn 30 deg"] = per_call(lambda k: held.turnd(30.0 if k % 2 else -30.0), repeat)
    return out


def obstacles_of(t: utak.Tabletop, skip: str) -> list[Polygon]:
    w, h = t.size
    frame = box(-2, -2, w + 2, h + 2).difference(Polygon(t.core.verge()))
    return [frame] + [Polygon(o.polygon) for n, o in t.objects.items() if n != skip]


def shapely_first_contact(moved, obstacles, total: float, step: float) -> float | None:
    """First amount in [0, total] where moved(amount) overlaps an obstacle with positive
    area: march by ``step``, then bisect to 1e-9."""
    tree = shapely.STRtree(obstacles)

    def hits(a: float) -> bool:
        g = moved(a)
        return any(g.intersection(obstacles[i]).area > 1e-12 for i in tree.query(g))

    lo = 0.0
    a = step
    while lo < total:
        a = min(lo + step, total)
        if hits(a):
            hi = a
            while hi - lo > 1e-9:
                mid = 0.5 * (lo + hi)
                if hits(mid):
                    hi = mid
                else:
                    lo = mid
            return hi
        lo = a
    return None


def exact_vs_shapely(world, repeat: int) -> list[tuple[str, float, float, float]]:
    rows = []
    t = utak.Tabletop(world, mode="exact")
    if t.hold().response != "OK":
        return rows
    name = t.holding
    poly = Polygon(t.objects[name].polygon)
    obstacles = obstacles_of(t, name)
    ux, uy = math.sin(1.2), math.cos(1.2)
    d = 30.0
    ours = per_call(lambda k: t.copy().pushto(d, 1.2), repeat)
    r = t.copy().pushto(d, 1.2)
    moved = lambda a: affinity.translate(poly, a * ux, a * uy)  # noqa: E731
    t0 = time.perf_counter()
    c = shapely_first_contact(moved, obstacles, d, 0.05)
    peer = time.perf_counter() - t0
    agree = abs((c - t.epsilon if c is not None else d) - r.achieved)
    rows.append(("exact pushto 30", ours, peer, agree))
    x, y = t.position
    ours = per_call(lambda k: t.copy().turnd(90), repeat)
    r = t.copy().turnd(90)
    turned = lambda a: affinity.rotate(poly, -a, origin=(x, y), use_radians=True)  # noqa: E731
    t0 = time.perf_counter()
    c = shapely_first_contact(turned, obstacles, math.pi / 2, math.radians(0.5))
    peer = time.perf_counter() - t0
    rmax = max(math.hypot(px - x, py - y) for px, py in poly.exterior.coords)
    agree = abs((c - t.epsilon / rmax if c is not None else math.pi / 2) - r.achieved)
    rows.append(("exact turn 90 deg", ours, peer, agree))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    args = ap.parse_args()
    repeat = 2000 if args.quick else 20000
    scenes = [
        ("world 7 (L and doorway)", utak.World.predefined(7)),
        ("world 3 (square)", utak.World.predefined(3)),
        ("1024^2, 200 objects", utak.World.from_dict(_core.scene_cluttered(1024, 200, 1))),
    ]
    print(f"{'scene':28} {'mode':8} {'action':14} {'us/action':>10} {'actions/s':>12}")
    for label, world in scenes:
        for mode in ("digital", "exact"):
            for action, s in actions(utak.Tabletop(world, mode=mode), repeat).items():
                print(f"{label:28} {mode:8} {action:14} {s * 1e6:10.2f} {1 / s:12.0f}")
    print()
    print(f"{'scene':28} {'contact':18} {'ours us':>9} {'shapely us':>11} {'ratio':>8} {'|diff|':>9}")
    for label, world in scenes[:2]:
        for what, ours, peer, agree in exact_vs_shapely(world, max(200, repeat // 20)):
            print(f"{label:28} {what:18} {ours * 1e6:9.1f} {peer * 1e6:11.0f} {peer / ours:8.0f}x {agree:9.1e}")


if __name__ == "__main__":
    main()
