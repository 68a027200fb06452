"""Seeded random worlds for the tests and benchmarks of the robot controller.

:func:`rooms` builds a :class:`~utak.world.World` from a seed: a walled room (the verge as in
the predefined worlds, so the outer ring of squares is verge), optionally divided in two by a
one-square-thick wall with a doorway (objects ``wall-a`` and ``wall-b``, colour ``W``, fixed),
and a few clutter objects (``obj1``, ``obj2``, ...): axis-aligned rectangles, right triangles,
other convex polygons with integer or half-integer vertices, rotated rectangles, and concave
L, T and U shapes. :func:`rooms_batch` gives a run of consecutive seeds.

Guarantees, on the digital TABLE that :class:`~utak.tabletop.Tabletop` builds from the world:

* every object's squares keep at least one free square (8-neighbourhood) from every other
  object's, the wall's and the verge's, so the free space stays connected (4-connected);
* the doorway's squares and two squares on each side of it are free, and no object touches them;
* Utak starts on a free square whose 8 neighbours are all free, at a drawn point of that square
  (each coordinate ``i + u`` with ``u`` in ``[0.2, 0.8)``), heading 0.

The world depends only on the seed and the arguments (no global random state). Each default is
drawn from its own stream whether or not the argument is given, so passing the value a seed
would have drawn gives the same world: ``rooms(s, size=rooms(s).size)`` is ``rooms(s)``.
Compare worlds by :meth:`World.to_dict <utak.world.World.to_dict>` (their polygons are numpy
arrays).

Examples
--------
>>> w = rooms(17)
>>> w.name
'rooms seed=17'
>>> w.to_dict() == rooms(17).to_dict()
True
>>> rooms(3, size=(20, 30), door=False, clutter=0).objects
[]
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from utak import _core
from utak.world import FORMAT, World

__all__ = ["COLOURS", "SIZE_RANGE", "rooms", "rooms_batch"]

#: Each side of the room accepted by :func:`rooms` (inclusive).
SIZE_RANGE = (16, 256)
#: Each side of the room drawn when ``size`` is not given (inclusive).
DRAWN_SIZE = (40, 56)
#: Number of clutter objects drawn when ``clutter`` is not given (inclusive).
DRAWN_CLUTTER = (2, 8)
#: Most clutter objects :func:`rooms` accepts.
MAX_CLUTTER = 256
#: Doorway width drawn (inclusive), and the least wall on each side of it.
DOOR_WIDTH = (3, 8)
DOOR_FROM_VERGE = 3
#: Free squares kept on each side of the doorway.
DOOR_MARGIN = 2
#: Clutter colours in order of the objects (B is the verge's, W the wall's).
COLOURS = "ACDEFGHIJKLMNOPQRSTUVXYZ"
#: Placement tries per object, and tries before a fresh shape is drawn.
TRIES = 120
TRIES_PER_SHAPE = 20
#: Objects in a row that find no room before the rest are given up (the room is full).
GIVE_UP = 3

_Poly = np.ndarray  # (n, 2) float64
_Rng = np.random.Generator

_EMPTY = ord(".")
_UTAK = ord("*")


# -- public API -----------------------------------------------------------------------------
def rooms(
    seed: int,
    *,
    size: tuple[int, int] | None = None,
    door: bool | None = None,
    clutter: int | None = None,
    movable: str | None = None,
) -> World:
    """A seeded random room, perhaps divided by a wall with a doorway, with clutter.

    Parameters
    ----------
    seed : int
        Non-negative; the same seed and arguments always give the same world.
    size : (int, int), optional
        ``(W, H)``, each side 16 to 256. Default: each drawn in 40 to 56.
    door : bool, optional
        Whether a wall one square thick, vertical or horizontal, at 35-65 % of the room
        divides it, with a doorway 3 to 8 squares wide at least 3 squares from the verge.
        Default: drawn with probability 1/2.
    clutter : int, optional
        How many clutter objects to try to place (0 to 256). Default: drawn in 2 to 8. An
        object that finds no room in 120 tries is left out, and after three such in a row
        the rest are too, so a crowded room has fewer objects (names stay consecutive).
    movable : {None, "all", "none"}
        Which clutter objects are movable: None, every other one (``obj1``, ``obj3``, ...);
        ``"all"``; ``"none"``. The walls are fixed.

    Returns
    -------
    World
        Named ``"rooms seed=<seed>"``, with a description giving the size, the door and the
        number of objects.

    Raises
    ------
    ValueError
        Naming the argument at fault.

    Examples
    --------
    >>> w = rooms(5, size=(48, 40), door=True, clutter=4, movable="all")
    >>> w.size, [o.name for o in w.objects][:2]
    ((48, 40), ['wall-a', 'wall-b'])
    >>> all(o.movable for o in w.objects[2:])
    True
    >>> from utak import Tabletop
    >>> t = Tabletop(w)
    >>> i, j = t.utak.square
    >>> bool((t.table[j - 1 : j + 2, i - 1 : i + 2] == ord(".")).sum() == 8)
    True
    """
    if not _is_int(seed) or seed < 0:
        raise ValueError(f"rooms: seed {seed!r} must be a non-negative integer")
    if size is not None:
        if not (isinstance(size, (tuple, list)) and len(size) == 2 and all(_is_int(v) for v in size)):
            raise ValueError(f"rooms: size {size!r} must be (W, H), two integers")
        lo, hi = SIZE_RANGE
        if not all(lo <= int(v) <= hi for v in size):
            raise ValueError(f"rooms: size {tuple(size)!r}: each side must be in {lo}..={hi}")
    if door is not None and not isinstance(door, (bool, np.bool_)):
        raise ValueError(f"rooms: door {door!r} must be True, False or None")
    if clutter is not None and not (_is_int(clutter) and 0 <= clutter <= MAX_CLUTTER):
        raise ValueError(f"rooms: clutter {clutter!r} must be an integer in 0..={MAX_CLUTTER}")
    if movable not in (None, "all", "none"):
        raise ValueError(f"rooms: movable {movable!r} must be None, 'all' or 'none'")

    ss = np.random.SeedSequence(int(seed))
    r_size, r_door, r_clutter, r_objects, r_start = (np.random.default_rng(c) for c in ss.spawn(5))

    # Every default is drawn whether or not it is given, so giving it changes nothing else.
    dw, dh = (int(v) for v in r_size.integers(DRAWN_SIZE[0], DRAWN_SIZE[1] + 1, size=2))
    d_door = bool(r_door.random() < 0.5)
    vertical = bool(r_door.random() < 0.5)
    u_wall, u_width, u_pos = (float(v) for v in r_door.random(3))
    d_clutter = int(r_clutter.integers(DRAWN_CLUTTER[0], DRAWN_CLUTTER[1] + 1))

    w, h = (int(size[0]), int(size[1])) if size is not None else (dw, dh)
    has_door = bool(door) if door is not None else d_door
    n_clutter = int(clutter) if clutter is not None else d_clutter

    verge = [(0.5, 0.5), (w - 0.5, 0.5), (w - 0.5, h - 0.5), (0.5, h - 0.5)]
    walls: list[tuple[str, str, bool, list[tuple[float, float]]]] = []
    keep_out: list[tuple[int, int, int, int]] = []  # (i0, i1, j0, j1) inclusive square ranges
    door_text = "no wall"
    if has_door:
        across, along = (w, h) if vertical else (h, w)
        lo_c = math.ceil(0.35 * across - 0.5)
        hi_c = math.floor(0.65 * across - 0.5)
        c = lo_c + min(int(u_wall * (hi_c - lo_c + 1)), hi_c - lo_c)
        width = DOOR_WIDTH[0] + min(int(u_width * (DOOR_WIDTH[1] - DOOR_WIDTH[0] + 1)), DOOR_WIDTH[1] - DOOR_WIDTH[0])
        # Verge squares are 0 and along-1; at least DOOR_FROM_VERGE wall squares each side.
        d_lo, d_hi = 1 + DOOR_FROM_VERGE, along - 1 - DOOR_FROM_VERGE - width
        d0 = d_lo + min(int(u_pos * (d_hi - d_lo + 1)), d_hi - d_lo)
        d1 = d0 + width
        end = along - 0.5
        a = [(c, 0.5), (c + 1, 0.5), (c + 1, d0), (c, d0)]
        b = [(c, d1), (c + 1, d1), (c + 1, end), (c, end)]
        m = DOOR_MARGIN
        if vertical:
            walls = [("wall-a", "W", False, _f(a)), ("wall-b", "W", False, _f(b))]
            keep_out.append((c - m, c + m, d0, d1 - 1))
            door_text = f"a vertical wall at x={c}..{c + 1} with a {width}-wide doorway at y={d0}..{d1}"
        else:
            walls = [("wall-a", "W", False, _f([(y, x) for x, y in a])), ("wall-b", "W", False, _f([(y, x) for x, y in b]))]
            keep_out.append((d0, d1 - 1, c - m, c + m))
            door_text = f"a horizontal wall at y={c}..{c + 1} with a {width}-wide doorway at x={d0}..{d1}"

    base = _core.Tabletop((w, h), verge, walls, (1.5, 1.5), 0.0)
    occupied = base.table != _EMPTY
    occupied &= base.table != _UTAK
    forbidden = _dilate(occupied)
    for i0, i1, j0, j1 in keep_out:
        forbidden[max(j0 - 1, 0) : j1 + 2, max(i0 - 1, 0) : i1 + 2] = True

    placed: list[tuple[str, str, bool, list[tuple[float, float]]]] = []
    kinds: list[str] = []
    squares_of: list[tuple[np.ndarray, np.ndarray]] = []
    misses = 0
    for _ in range(n_clutter):
        k = len(placed) + 1
        if movable == "all":
            mv = True
        elif movable == "none":
            mv = False
        else:
            mv = k % 2 == 1
        got = _place(r_objects, w, h, verge, forbidden)
        if got is None:
            misses += 1
            if misses >= GIVE_UP:
                break
            continue
        misses = 0
        kind, poly, (ii, jj) = got
        placed.append((f"obj{k}", COLOURS[(k - 1) % len(COLOURS)], mv, poly))
        kinds.append(kind)
        squares_of.append((ii, jj))
        occupied[jj, ii] = True
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                forbidden[jj + dj, ii + di] = True

    # Utak: uniformly among free squares whose 8 neighbours are free. Should clutter leave none
    # (only in a tiny crowded room), the last objects are taken out again.
    while True:
        spots = np.flatnonzero(~_dilate(occupied))
        if spots.size or not placed:
            break
        ii, jj = squares_of.pop()
        placed.pop()
        kinds.pop()
        occupied[jj, ii] = False
    if not spots.size:  # pragma: no cover - an empty room of side >= 16 always has spots
        raise RuntimeError(f"rooms: no free start in a {w} x {h} room")
    s = int(spots[int(r_start.integers(spots.size))])
    j, i = divmod(s, w)
    u, v = (float(x) for x in r_start.uniform(0.2, 0.8, size=2))
    position = [round(i + u, 6), round(j + v, 6)]

    n_mov = sum(1 for o in placed if o[2])
    shapes = ", ".join(_count(kinds.count(k), k) for k in _SHAPE_NAMES if kinds.count(k))
    description = (
        f"Random rooms: {w} x {h}; {door_text}; {len(placed)} objects ({n_mov} movable)"
        + (f": {shapes}" if shapes else "")
        + "."
    )
    d: dict[str, Any] = {
        "format": FORMAT,
        "name": f"rooms seed={int(seed)}",
        "size": [w, h],
        "description": description,
        "verge": [list(p) for p in verge],
        "objects": [
            {"name": n, "colour": col, "movable": mv, "polygon": [list(p) for p in poly]}
            for n, col, mv, poly in walls + placed
        ],
        "utak": {"position": position, "heading": 0.0},
    }
    return World.from_dict(d)


def rooms_batch(
    n: int,
    seed: int = 0,
    *,
    size: tuple[int, int] | None = None,
    door: bool | None = None,
    clutter: int | None = None,
    movable: str | None = None,
) -> list[World]:
    """``n`` worlds ``rooms(seed + k, ...)`` for ``k`` in ``range(n)``.

    Parameters
    ----------
    n : int
        How many worlds (non-negative).
    seed : int
        The first seed.
    size, door, clutter, movable
        As for :func:`rooms`, the same for every world.

    Returns
    -------
    list of World

    Examples
    --------
    >>> ws = rooms_batch(3, seed=10, door=True)
    >>> [w.name for w in ws]
    ['rooms seed=10', 'rooms seed=11', 'rooms seed=12']
    >>> ws[1].to_dict() == rooms(11, door=True).to_dict()
    True
    """
    if not _is_int(n) or n < 0:
        raise ValueError(f"rooms_batch: n {n!r} must be a non-negative integer")
    if not _is_int(seed) or seed < 0:
        raise ValueError(f"rooms_batch: seed {seed!r} must be a non-negative integer")
    return [rooms(int(seed) + k, size=size, door=door, clutter=clutter, movable=movable) for k in range(int(n))]


# -- shapes -----------------------------------------------------------------------------------
# Each returns a polygon in local coordinates and the grid its translation snaps to
# (1: integer, 0.5: half-integer, 0: any point, the vertices then rounded to 1e-3).
def _rect(r: _Rng) -> tuple[_Poly, float]:
    a, b = (int(x) for x in r.integers(1, 7, size=2))
    return np.array([(0, 0), (a, 0), (a, b), (0, b)], float), 0.5 if r.random() < 0.25 else 1.0


def _right_triangle(r: _Rng) -> tuple[_Poly, float]:
    a, b = (float(x) for x in r.integers(4, 13, size=2) / 2.0)  # legs 2 to 6 by halves
    return _dihedral(r, np.array([(0, 0), (a, 0), (0, b)], float)), 0.5


def _convex(r: _Rng) -> tuple[_Poly, float]:
    """A rectangle with some corners cut (pentagon to octagon), or the hull of lattice points."""
    if r.random() < 0.5:
        a, b = (int(x) for x in r.integers(3, 7, size=2))
        while True:
            cuts = [(float(r.integers(1, 4)) / 2, float(r.integers(1, 4)) / 2) if r.random() < 0.7 else (0.0, 0.0) for _ in range(4)]
            if any(c != (0.0, 0.0) for c in cuts):
                break
        # Corners anticlockwise from (0, 0); cut k removes (dx, dy) along the two edges there.
        (c0x, c0y), (c1x, c1y), (c2x, c2y), (c3x, c3y) = cuts
        pts = [
            (0, c0y), (c0x, 0),
            (a - c1x, 0), (a, c1y),
            (a, b - c2y), (a - c2x, b),
            (c3x, b), (0, b - c3y),
        ]  # fmt: skip
        # Cuts never overlap: each is at most 1.5 and each side at least 3.
        return _dihedral(r, np.array(_dedupe(pts), float)), 0.5
    while True:
        a, b = (int(x) for x in r.integers(3, 7, size=2))
        lattice = r.integers(0, 2 * np.array([a, b]) + 1, size=(int(r.integers(5, 9)), 2)) / 2.0
        hull = _hull([(float(x), float(y)) for x, y in lattice])
        if len(hull) >= 3 and _area(hull) >= 2.0 and not _is_axis_rect(hull):
            return np.array(hull, float), 0.5


def _rotated_rect(r: _Rng) -> tuple[_Poly, float]:
    a = float(r.uniform(1.5, 6.0))
    b = float(r.uniform(1.0, min(a, 4.0)))
    th = math.radians(float(r.uniform(10.0, 80.0)))
    c, s = math.cos(th), math.sin(th)
    corners = np.array([(-a / 2, -b / 2), (a / 2, -b / 2), (a / 2, b / 2), (-a / 2, b / 2)])
    return corners @ np.array([[c, s], [-s, c]]), 0.0


def _l_shape(r: _Rng) -> tuple[_Poly, float]:
    a, b = (int(x) for x in r.integers(3, 7, size=2))
    t = int(r.integers(1, 3))
    return _dihedral(r, np.array([(0, 0), (a, 0), (a, t), (t, t), (t, b), (0, b)], float)), 1.0


def _t_shape(r: _Rng) -> tuple[_Poly, float]:
    a = int(r.integers(3, 7))  # bar length
    t = int(r.integers(1, 3))  # bar thickness
    s = int(r.integers(1, a - 1))  # stem width 1..a-2
    x0 = int(r.integers(1, a - s))  # stem offset 1..a-s-1: the bar overhangs on both sides
    ln = int(r.integers(1, 7 - t))  # stem length
    pts = [(0, 0), (a, 0), (a, t), (x0 + s, t), (x0 + s, t + ln), (x0, t + ln), (x0, t), (0, t)]
    return _dihedral(r, np.array(_dedupe(pts), float)), 1.0


def _u_shape(r: _Rng) -> tuple[_Poly, float]:
    a = int(r.integers(3, 7))  # width
    t = int(r.integers(1, (a - 1) // 2 + 1))  # arm thickness: cavity a - 2t >= 1
    b = int(r.integers(2, 7))  # height
    tb = int(r.integers(1, b))  # base thickness: cavity depth b - tb >= 1
    pts = [(0, 0), (a, 0), (a, b), (a - t, b), (a - t, tb), (t, tb), (t, b), (0, b)]
    return _dihedral(r, np.array(pts, float)), 1.0


_SHAPES: list[tuple[str, float, Callable[[_Rng], tuple[_Poly, float]]]] = [
    ("rectangle", 0.28, _rect),
    ("right triangle", 0.12, _right_triangle),
    ("convex polygon", 0.12, _convex),
    ("rotated rectangle", 0.12, _rotated_rect),
    ("L", 0.14, _l_shape),
    ("T", 0.11, _t_shape),
    ("U", 0.11, _u_shape),
]
_SHAPE_NAMES = [n for n, _, _ in _SHAPES]
_WEIGHTS = np.array([p for _, p, _ in _SHAPES]) / sum(p for _, p, _ in _SHAPES)
#: The concave kinds (the rest are convex).
CONCAVE = ("L", "T", "U")


def _place(
    r: _Rng, w: int, h: int, verge: list[tuple[float, float]], forbidden: np.ndarray
) -> tuple[str, list[tuple[float, float]], tuple[np.ndarray, np.ndarray]] | None:
    """Rejection-sample one object whose squares avoid ``forbidden``; None after TRIES."""
    kind, local, grid = "", np.zeros((0, 2)), 1.0
    for attempt in range(TRIES):
        if attempt % TRIES_PER_SHAPE == 0:
            k = int(r.choice(len(_SHAPES), p=_WEIGHTS))
            kind = _SHAPES[k][0]
            local, grid = _SHAPES[k][2](r)
            local = local - local.min(axis=0)
        ext = local.max(axis=0)
        # Keep the bounding box inside [2, W-2] x [2, H-2]: clear of the verge and its ring.
        # (A rotated rectangle keeps 0.01 more, so rounding its vertices cannot leave the box.)
        pad = 0.0 if grid else 0.01
        span = np.array([w - 4.0, h - 4.0]) - ext - 2 * pad
        if (span < 0).any():
            continue
        off = 2.0 + pad + r.random(2) * span
        if grid:
            off = 2.0 + np.floor((off - 2.0) / grid) * grid
        poly = local + off
        if not grid:
            poly = np.round(poly, 3)
        pts = [(float(x), float(y)) for x, y in poly]
        sq = _squares(w, h, verge, pts)
        if sq is None:
            continue
        ii, jj = sq
        if ii.size == 0 or forbidden[jj, ii].any():
            continue
        return kind, pts, (ii, jj)
    return None


def _squares(w: int, h: int, verge: list[tuple[float, float]], pts: list[tuple[float, float]]) -> tuple[np.ndarray, np.ndarray] | None:
    """The digital squares of a polygon, as the core computes them, or None if it refuses it."""
    try:
        t = _core.Tabletop((w, h), verge, [("o", "A", False, pts)], (1.5, 1.5), 0.0)
    except ValueError:
        return None
    sq = np.array(t.object_squares(0), dtype=np.intp).reshape(-1, 2)
    return sq[:, 0], sq[:, 1]


# -- helpers ----------------------------------------------------------------------------------
def _dihedral(r: _Rng, p: _Poly) -> _Poly:
    """One of the 8 symmetries of the square, drawn."""
    k = int(r.integers(8))
    q = p.copy()
    for _ in range(k % 4):
        q = np.stack([-q[:, 1], q[:, 0]], axis=1)
    if k >= 4:
        q[:, 0] = -q[:, 0]
    return q


def _dilate(a: np.ndarray) -> np.ndarray:
    """8-neighbourhood dilation of a boolean (H, W) array."""
    p = np.pad(a, 1)
    out = np.zeros_like(a)
    hh, ww = a.shape
    for dj in (0, 1, 2):
        for di in (0, 1, 2):
            out |= p[dj : dj + hh, di : di + ww]
    return out


def _dedupe(pts: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for p in pts:
        if not out or out[-1] != p:
            out.append(p)
    while len(out) > 1 and out[0] == out[-1]:
        out.pop()
    return out


def _hull(pts: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Convex hull, anticlockwise, without collinear vertices (Andrew's monotone chain)."""
    ps = sorted(set(pts))
    if len(ps) < 3:
        return ps

    def cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple[float, float]] = []
    for p in ps:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list[tuple[float, float]] = []
    for p in reversed(ps):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _area(p: list[tuple[float, float]]) -> float:
    return 0.5 * abs(sum(p[k][0] * p[k - 1][1] - p[k - 1][0] * p[k][1] for k in range(len(p))))


def _is_axis_rect(p: list[tuple[float, float]]) -> bool:
    xs, ys = {x for x, _ in p}, {y for _, y in p}
    return len(p) == 4 and len(xs) == 2 and len(ys) == 2


def _count(n: int, kind: str) -> str:
    if kind in CONCAVE:
        kind += "-shape"
    return f"{n} {kind}" + ("s" if n != 1 else "")


def _f(pts: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
    return [(float(x), float(y)) for x, y in pts]


def _is_int(v: Any) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, (bool, np.bool_))
