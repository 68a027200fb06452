"""Shared test helpers: the catalogue of shapes, world builders, and shapely oracles.

The catalogue (STYLE.md, Tests): triangle, squares aligned and rotated, the L-shape, the 1x14
stick, a concave U, a 1x1 square, a shape touching the verge, a thin sliver. Other test files
may import from here (``from conftest import SHAPES, world_dict, ...``).

The oracles use shapely (GEOS) as an independent peer of the Rust core: the digital
representation of a polygon is every square whose interior, shrunk by ``TOL`` (the core's
geometric tolerance, ``geom::TOL = 1e-9``), keeps a positive area of the polygon.
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np
import shapely
from hypothesis import HealthCheck, settings
from shapely.geometry import Polygon, box

TOL = 1e-9
AREA_EPS = 1e-13

#: Case-count multiplier for the heavier variants (``UTAK_DEEP=4 pytest ...``).
DEEP = max(1, int(os.environ.get("UTAK_DEEP", "1") or "1"))

#: Hypothesis settings for the TABLETOP property tests: derandomized (a fixed seed), no
#: example database, no deadline (the first call builds caches).
PROPERTY = settings(
    derandomize=True,
    database=None,
    deadline=None,
    max_examples=60 * DEEP,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)


def _pts(v: list[tuple[float, float]]) -> list[tuple[float, float]]:
    return [(float(x), float(y)) for x, y in v]


#: The shape catalogue, each about its own origin (lower-left near (0, 0)).
SHAPES: dict[str, list[tuple[float, float]]] = {
    "triangle": _pts([(0, 0), (3, 0.5), (1, 2.5)]),
    "square": _pts([(0, 0), (2, 0), (2, 2), (0, 2)]),
    "rotated_square": [(math.cos(a) * 1.5, math.sin(a) * 1.5) for a in (0.3 + k * math.pi / 2 for k in range(4))],
    "unit_square": _pts([(0, 0), (1, 0), (1, 1), (0, 1)]),
    "L": _pts([(0, 0), (6, 0), (6, 2), (2, 2), (2, 7), (0, 7)]),
    "stick": _pts([(0, 0), (1, 0), (1, 14), (0, 14)]),
    "U": _pts([(0, 0), (4, 0), (4, 3), (3, 3), (3, 1), (1, 1), (1, 3), (0, 3)]),
    "sliver": _pts([(0, 0), (4, 0), (4, 0.05)]),
}


def place(shape: list[tuple[float, float]], theta: float = 0.0, at: tuple[float, float] = (0.0, 0.0)) -> list[tuple[float, float]]:
    """Rotate clockwise (compass sense) by ``theta`` about the origin, then translate."""
    s, c = math.sin(theta), math.cos(theta)
    return [(at[0] + x * c + y * s, at[1] - x * s + y * c) for x, y in shape]


def room(w: int, h: int) -> list[tuple[float, float]]:
    """The verge of a ``w x h`` room, half a square inside the TABLE's edge."""
    return [(0.5, 0.5), (w - 0.5, 0.5), (w - 0.5, h - 0.5), (0.5, h - 0.5)]


def world_dict(
    size: tuple[int, int],
    objects: list[dict[str, Any]],
    utak: tuple[float, float],
    verge: list[tuple[float, float]] | None = None,
    heading: float = 0.0,
    name: str = "test",
) -> dict[str, Any]:
    """A world in the ``utak-world/1`` format."""
    return {
        "format": "utak-world/1",
        "name": name,
        "size": [size[0], size[1]],
        "verge": [list(p) for p in (verge if verge is not None else room(*size))],
        "objects": objects,
        "utak": {"position": list(utak), "heading": heading},
    }


def obj(name: str, colour: str, polygon: list[tuple[float, float]], movable: bool = True) -> dict[str, Any]:
    return {"name": name, "colour": colour, "movable": movable, "polygon": [list(p) for p in polygon]}


#: A shape touching the verge: a fixed block running into the room's south verge row.
def touching_verge(w: int) -> dict[str, Any]:
    return obj("wall", "W", [(2.0, 0.2), (w - 2.0, 0.2), (w - 2.0, 2.0), (2.0, 2.0)], movable=False)


# --------------------------------------------------------------------------------------
# shapely oracles
# --------------------------------------------------------------------------------------


def squares_of(polygon: Any, w: int, h: int) -> set[tuple[int, int]]:
    """The oracle's digital representation: squares whose TOL-shrunk interior keeps a
    positive area of the polygon (intersection by GEOS)."""
    p = polygon if isinstance(polygon, Polygon) else Polygon(np.asarray(polygon, dtype=float))
    x0, y0, x1, y1 = p.bounds
    i0, j0 = max(0, math.floor(x0) - 1), max(0, math.floor(y0) - 1)
    i1, j1 = min(w, math.ceil(x1) + 1), min(h, math.ceil(y1) + 1)
    ii, jj = np.meshgrid(np.arange(i0, i1), np.arange(j0, j1), indexing="ij")
    ii, jj = ii.ravel(), jj.ravel()
    boxes = shapely.box(ii + TOL, jj + TOL, ii + 1 - TOL, jj + 1 - TOL)
    inter = shapely.intersection(boxes, p)
    area = shapely.area(inter)
    keep = area > AREA_EPS
    # A sliver's tip poking well past TOL into a square covers almost no area there: count
    # a square also when a vertex of the intersection lies clearly inside it.
    for k in np.flatnonzero(~keep & ~shapely.is_empty(inter)):
        c = shapely.get_coordinates(inter[k])
        x0, y0 = ii[k] + TOL, jj[k] + TOL
        depth = np.minimum.reduce([c[:, 0] - x0, x0 + 1 - 2 * TOL - c[:, 0], c[:, 1] - y0, y0 + 1 - 2 * TOL - c[:, 1]])
        keep[k] = bool(depth.max() > 1e-12)
    return {(int(i), int(j)) for i, j in zip(ii[keep], jj[keep])}


def verge_squares(verge: Any, w: int, h: int) -> set[tuple[int, int]]:
    """Squares outside the verge polygon or crossed by its boundary."""
    v = Polygon(np.asarray(verge, dtype=float))
    ii, jj = np.meshgrid(np.arange(w), np.arange(h), indexing="ij")
    ii, jj = ii.ravel(), jj.ravel()
    boxes = shapely.box(ii + TOL, jj + TOL, ii + 1 - TOL, jj + 1 - TOL)
    full = (1 - 2 * TOL) ** 2
    inside = shapely.area(shapely.intersection(boxes, v))
    out = full - inside > 1e-12
    return {(int(i), int(j)) for i, j in zip(ii[out], jj[out])}


def occupancy(t: Any) -> dict[tuple[int, int], str]:
    """Every occupied square of a tabletop's current state, computed directly from the verge
    and every object's current polygon: ``(i, j) -> "verge" | object name``. Raises if two
    representations would share a square (a fixed object on the verge aside)."""
    w, h = t.size
    occ: dict[tuple[int, int], str] = {s: "verge" for s in verge_squares(t.core.verge(), w, h)}
    for name, o in t.objects.items():
        for s in squares_of(o.polygon, w, h):
            if occ.get(s) == "verge" and not o.movable:
                continue
            assert s not in occ, f"oracle: {name} shares square {s} with {occ[s]}"
            occ[s] = name
    return occ


def oracle_table(t: Any) -> np.ndarray:
    """The TABLE as ``t.table`` shows it (uint8 (H, W), colour codes, ``*`` on Utak's
    square), computed from :func:`occupancy`."""
    w, h = t.size
    tab = np.full((h, w), ord("."), dtype=np.uint8)
    for (i, j), who in occupancy(t).items():
        tab[j, i] = ord("B") if who == "verge" else ord(t.objects[who].colour)
    x, y = t.position
    i, j = math.floor(x), math.floor(y)
    if 0 <= i < w and 0 <= j < h:
        tab[j, i] = ord("*")
    return tab


def occupied_union(t: Any, skip: str | None = None, own: tuple[int, int] | None = None) -> Any:
    """The union of the closed occupied squares (the verge's and every object's but
    ``skip``'s), Utak's own square ``own`` left out; a ring of squares off the TABLE counts
    as verge."""
    w, h = t.size
    occ = occupancy(t)
    boxes = []
    for j in range(-1, h + 1):
        for i in range(-1, w + 1):
            if (i, j) == own:
                continue
            on_table = 0 <= i < w and 0 <= j < h
            who = occ.get((i, j)) if on_table else "verge"
            if who is None or who == skip:
                continue
            boxes.append(box(i, j, i + 1, j + 1))
    return shapely.union_all(boxes)


def point_contact(p: tuple[float, float], u: tuple[float, float], d: float, occupied: Any) -> float | None:
    """First distance along the segment from ``p`` (direction ``u``, length ``d``) at which
    it meets the closed region ``occupied``, by GEOS segment intersection; None if none."""
    line = shapely.LineString([p, (p[0] + u[0] * d, p[1] + u[1] * d)])
    hit = line.intersection(occupied)
    if hit.is_empty:
        return None
    coords = shapely.get_coordinates(hit)
    return float(min(line.project(shapely.Point(c)) for c in coords))


def direction(theta: float) -> tuple[float, float]:
    s, c = math.sin(theta), math.cos(theta)
    snap = lambda v: 0.0 if abs(v) < 1e-15 else (math.copysign(1.0, v) if abs(abs(v) - 1) < 1e-15 else v)  # noqa: E731
    return (snap(s), snap(c))


def random_star(rng: np.random.Generator, size: float, n: int | None = None) -> list[tuple[float, float]]:
    """A star-shaped (often concave) random polygon about the origin."""
    n = int(rng.integers(5, 11)) if n is None else n
    step = 2 * math.pi / n
    out = []
    for k in range(n):
        a = (k + rng.uniform(0.1, 0.9)) * step
        r = rng.uniform(0.35, 1.0) * size
        out.append((r * math.cos(a), r * math.sin(a)))
    return out


def random_world(rng: np.random.Generator, w: int, h: int, count: int, movable_p: float = 0.8) -> dict[str, Any]:
    """A random world with up to ``count`` non-overlapping random objects (catalogue shapes
    and random stars, random rotations and float positions: general position) and Utak on a
    free square, next to a movable object when one has a free neighbour."""
    vsq = verge_squares(room(w, h), w, h)
    taken: set[tuple[int, int]] = set()
    objects: list[dict[str, Any]] = []
    letters = "ACDEFGHIJKLMNOPQRSTUVWXYZ"
    names = list(SHAPES)
    for _ in range(count * 8):
        if len(objects) >= count:
            break
        if rng.random() < 0.4:
            shape = random_star(rng, rng.uniform(0.6, 2.5))
        else:
            base = SHAPES[names[int(rng.integers(len(names)))]]
            k = rng.uniform(0.25, 0.7) if base is SHAPES["stick"] or base is SHAPES["L"] else rng.uniform(0.4, 1.2)
            cx = sum(p[0] for p in base) / len(base)
            cy = sum(p[1] for p in base) / len(base)
            shape = [((x - cx) * k, (y - cy) * k) for x, y in base]
        poly = place(shape, rng.uniform(0, 2 * math.pi), (rng.uniform(2, w - 2), rng.uniform(2, h - 2)))
        if any(x < 0.6 or y < 0.6 or x > w - 0.6 or y > h - 0.6 for x, y in poly):
            continue
        if not Polygon(poly).is_valid:
            continue
        movable = bool(rng.random() < movable_p)
        sq = squares_of(poly, w, h)
        if not sq or sq & taken or (movable and sq & vsq) or sq <= vsq:
            continue
        taken |= sq
        objects.append(obj(f"o{len(objects)}", letters[len(objects) % len(letters)], poly, movable))
    occ = taken | vsq
    movable_sq = set()
    for o in objects:
        if o["movable"]:
            movable_sq |= squares_of(o["polygon"], w, h)
    free = [(i, j) for i in range(w) for j in range(h) if (i, j) not in occ]
    near = [s for s in free if any((s[0] + di, s[1] + dj) in movable_sq for di in (-1, 0, 1) for dj in (-1, 0, 1))]
    pool = near if near else free
    i, j = pool[int(rng.integers(len(pool)))]
    utak = (i + rng.uniform(0.05, 0.95), j + rng.uniform(0.05, 0.95))
    return world_dict((w, h), objects, utak)


def congruence_error(base: np.ndarray, cur: np.ndarray) -> float:
    """Largest difference in edge length or turning angle between two polygons with the same
    vertex order (0 for congruent ones)."""
    e0 = np.roll(base, -1, axis=0) - base
    e1 = np.roll(cur, -1, axis=0) - cur
    dl = np.abs(np.hypot(*e0.T) - np.hypot(*e1.T)).max()

    def turning(e: np.ndarray) -> np.ndarray:
        f = np.roll(e, -1, axis=0)
        return np.arctan2(e[:, 0] * f[:, 1] - e[:, 1] * f[:, 0], (e * f).sum(axis=1))

    da = np.abs(turning(e0) - turning(e1)).max()
    return float(max(dl, da))
