"""The path-finders of thesis V.1 beside SHAPE, on the same screens and queries.

Section V.1 reviews three ways of finding a path before the skeleton: Shakey's visibility
graph [Nilsson, 1969], Thomson's AND/OR left/right recursion on the Cartesian shapes
[Thomson, 1977; figure V.1], and A* on the network of cells [Hart, Nilsson and Raphael,
1968; figure V.2]. Each is one function here, beside :func:`skeletal` (SHAPE itself), and
each answers a :class:`PathResult`: the routes it offers as point arrays, their lengths and
clearances, the time of the search, a cost in the method's own unit, and how many of the
routes are topologically distinct (:func:`distinct_classes`).

The Cartesian methods read the screen's own polygons (the objects, the verge, the window's
edge: what :func:`utak.shape.exact_path` sees), so all four answer the same question about
the same world; the grid methods read its cells.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from utak.shape import Screen, astar, exact_path, find_path
from utak.shape._check import point

#: Tolerance of the Cartesian tests, world units (as the Rust core's ``cartesian::EPS``).
EPS = 1e-9

Points = npt.NDArray[np.float64]
Pt = tuple[float, float]

__all__ = [
    "PathResult",
    "distinct_classes",
    "zero_width_passage",
    "grid_astar",
    "route_clearance",
    "skeletal",
    "thomson",
    "visibility_graph",
]


@dataclass(frozen=True)
class PathResult:
    """What one path-finder offers for one query.

    Attributes
    ----------
    method : str
        ``"visibility"``, ``"thomson"``, ``"astar"`` or ``"skeleton"``.
    routes : tuple of (n, 2) ndarray
        The routes offered, world coordinates, start to goal, shortest first.
    lengths, clearances : tuple of float
        Length of each route, and its least distance to an obstacle (:func:`route_clearance`).
    seconds : float
        Wall time of the search alone (the checks before it and this record's figures after
        it are not counted).
    cost : int
        The work done, in ``cost_unit``.
    cost_unit : str
        What ``cost`` counts: candidate lines of visibility, line-shape tests, cells
        expanded, or skeletal cells.
    distinct : int
        How many of ``routes`` are topologically distinct (:func:`distinct_classes`).
    """

    method: str
    routes: tuple[Points, ...]
    lengths: tuple[float, ...]
    clearances: tuple[float, ...]
    seconds: float
    cost: int
    cost_unit: str
    distinct: int

    @property
    def found(self) -> bool:
        """Whether any route was offered."""
        return bool(self.routes)

    @property
    def length(self) -> float:
        """The best (shortest) route's length; inf when none was found."""
        return self.lengths[0] if self.lengths else math.inf


# --------------------------------------------------------------------------------------
# the screen's Cartesian obstacles
# --------------------------------------------------------------------------------------


def _ccw(p: Points) -> Points:
    x, y = p[:, 0], p[:, 1]
    area = float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
    return p if area > 0 else p[::-1].copy()


def _window(screen: Screen) -> Points:
    w, h = screen.size
    return _ccw(screen.to_world(np.array([[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]])))


def _objects(screen: Screen) -> list[Points]:
    # The screen keeps what it was projected from (for pickling): the named polygons first.
    return [_ccw(np.asarray(p, dtype=np.float64)) for p in screen._args[0].values()]


def _verge(screen: Screen) -> Points | None:
    v = screen._args[6]
    return None if v is None else _ccw(np.asarray(v, dtype=np.float64))


def _rings(screen: Screen) -> list[tuple[Points, bool]]:
    """Every ring as the Rust core's ``Obstacles``: (ccw points, material outside)."""
    rings = [(_window(screen), True)]
    v = _verge(screen)
    if v is not None:
        rings.append((v, True))
    rings.extend((p, False) for p in _objects(screen))
    return rings


def _convex_vertices(rings: list[tuple[Points, bool]]) -> int:
    """Vertices where the material's wedge is convex: Shakey's "extreme points"."""
    n = 0
    for p, outside in rings:
        a, b = p - np.roll(p, 1, axis=0), np.roll(p, -1, axis=0) - p
        left = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0] > 0.0
        n += int(np.count_nonzero(left != outside))
    return n


def _hull(p: Points) -> list[int]:
    """Indices of the convex hull's vertices (collinear ones left out), ascending."""
    order = sorted(range(len(p)), key=lambda k: (p[k, 0], p[k, 1]))

    def half(idx: list[int]) -> list[int]:
        out: list[int] = []
        for k in idx:
            while len(out) >= 2:
                o, a = p[out[-2]], p[out[-1]]
                if (a[0] - o[0]) * (p[k, 1] - o[1]) - (a[1] - o[1]) * (p[k, 0] - o[0]) > 0:
                    break
                out.pop()
            out.append(k)
        return out[:-1]

    return sorted(set(half(order) + half(order[::-1])))


def _pockets(ring: Points) -> list[Points]:
    """The pieces of a ccw polygon's convex hull outside it (a notched verge's notches)."""
    hull = _hull(ring)
    n, out = len(ring), []
    for a, b in zip(hull, hull[1:] + [hull[0] + n]):
        if b - a > 1:
            piece = ring[[k % n for k in range(a, b + 1)]]
            x, y = piece[:, 0], piece[:, 1]
            if abs(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y)) > EPS:
                out.append(_ccw(piece))
    return out


def _edges(rings: Sequence[Points]) -> tuple[Points, Points]:
    c = np.vstack(rings)
    d = np.vstack([np.roll(r, -1, axis=0) for r in rings])
    return c, d


def _point_segment(p: Points, a: Points, b: Points) -> Points:
    """Distances from points p to segments ab (broadcast)."""
    ab = b - a
    l2 = np.maximum((ab * ab).sum(-1), 1e-300)
    t = np.clip(((p - a) * ab).sum(-1) / l2, 0.0, 1.0)
    q = a + ab * t[..., None]
    return np.linalg.norm(p - q, axis=-1)


def _cross(u: Points, v: Points) -> Points:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _inside(pts: Points, poly: Points, nxt: Points | None = None) -> npt.NDArray[np.bool_]:
    """Points in the polygon's interior, farther than EPS from its boundary (``nxt``: the
    polygon's vertices rolled by one, when the caller keeps them)."""
    c, d = poly, (np.roll(poly, -1, axis=0) if nxt is None else nxt)
    x, y = pts[:, 0:1], pts[:, 1:2]
    straddle = (c[:, 1] > y) != (d[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xint = c[:, 0] + (y - c[:, 1]) * (d[:, 0] - c[:, 0]) / (d[:, 1] - c[:, 1])
    odd = (straddle & (x < xint)).sum(axis=1) % 2 == 1
    dist = _point_segment(pts[:, None, :], c[None], d[None]).min(axis=1)
    return odd & (dist > EPS)


def route_clearance(screen: Screen, route: Any) -> float:
    """Least distance from a polyline to the screen's Cartesian obstacles.

    Parameters
    ----------
    screen : Screen
        Its polygons, verge and window edge are the obstacles.
    route : (n, 2) array_like
        World points.

    Returns
    -------
    float
        0 where the route touches or enters an obstacle.

    Examples
    --------
    >>> from utak.shape import Screen
    >>> scr = Screen.from_polygons({"a": [(4, 4), (6, 4), (6, 6), (4, 6)]}, bounds=(0, 0, 10, 10))
    >>> route_clearance(scr, [(1, 2), (9, 2)])
    1.0
    """
    p = np.asarray(route, dtype=np.float64)
    if (screen.clearance(p) <= 0.0).any():
        return 0.0
    c, d = _edges([r for r, _ in _rings(screen)])
    if len(p) == 1:
        return float(_point_segment(p[:, None, :], c[None], d[None]).min())
    a, b = p[:-1, None, :], p[1:, None, :]
    cc, dd = c[None], d[None]
    dist = np.minimum.reduce(
        [_point_segment(a, cc, dd), _point_segment(b, cc, dd), _point_segment(cc, a, b), _point_segment(dd, a, b)]
    )
    o1, o2 = _cross(dd - cc, a - cc), _cross(dd - cc, b - cc)
    o3, o4 = _cross(b - a, cc - a), _cross(b - a, dd - a)
    proper = (o1 * o2 < 0) & (o3 * o4 < 0)
    return float(np.where(proper, 0.0, dist).min())


def zero_width_passage(screen: Screen, route: Any) -> bool:
    """Whether a route runs along an edge with material on both sides: between an object and
    the verge or the window's edge it is flush with, or between two objects sharing an edge.

    Parameters
    ----------
    screen : Screen
        Its Cartesian polygons.
    route : (n, 2) array_like
        World points.

    Returns
    -------
    bool

    Notes
    -----
    Each polygon alone is only touched there, so a test ring by ring lets the route through;
    no body can pass. :func:`thomson` treats such a segment as obstructed by the object.

    Examples
    --------
    >>> from utak.shape import Screen
    >>> scr = Screen.from_polygons({"wall": [(4, 0), (6, 0), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    >>> zero_width_passage(scr, [(3, 1), (4, 0), (6, 0), (7, 1)]), zero_width_passage(scr, [(3, 9), (4, 8), (6, 8), (7, 9)])
    (True, False)
    """
    p = np.asarray(route, dtype=np.float64)
    shapes = _Shapes(screen)
    return any(shapes.slit(p[k], p[k + 1]) is not None for k in range(len(p) - 1))


# --------------------------------------------------------------------------------------
# topologically distinct routes
# --------------------------------------------------------------------------------------


def _interior_point(poly: Points) -> Pt:
    """A point strictly inside a simple polygon: the middle of the widest run of a scanline
    between two vertex heights."""
    ys = np.unique(poly[:, 1])
    mids = (ys[:-1] + ys[1:]) / 2
    y = float(mids[np.argmin(np.abs(mids - (ys[0] + ys[-1]) / 2))])
    c, d = poly, np.roll(poly, -1, axis=0)
    s = (c[:, 1] > y) != (d[:, 1] > y)
    xs = np.sort(c[s, 0] + (y - c[s, 1]) * (d[s, 0] - c[s, 0]) / (d[s, 1] - c[s, 1]))
    k = int(np.argmax(xs[1::2] - xs[0::2]))
    return (float((xs[2 * k] + xs[2 * k + 1]) / 2), y)


def _windings(loop: Points, xs: Points) -> tuple[int, ...]:
    u = loop[None, :-1] - xs[:, None]
    v = loop[None, 1:] - xs[:, None]
    ang = np.arctan2(_cross(u, v), (u * v).sum(-1)).sum(axis=1)
    return tuple(int(w) for w in np.rint(ang / (2 * np.pi)))


def distinct_classes(screen: Screen, routes: Sequence[Any]) -> int:
    """How many of ``routes`` (all with the same ends) are topologically distinct.

    Parameters
    ----------
    screen : Screen
        Its objects are the holes a route may pass on either side.
    routes : sequence of (n, 2) array_like
        Routes from one start to one goal.

    Returns
    -------
    int
        The number of classes of the relation "the loop made of one route and the other
        reversed winds round no object".

    Notes
    -----
    Two routes that are homotopic wind the same way round every obstacle, so routes in
    different classes here are certainly distinct (V.1: "neither can be continuously deformed
    into the other"). The converse fails only for routes that wind round obstacles and back in
    a different order, which no method here offers among its few best routes; SHAPE's own
    homotopy words (:attr:`utak.shape.Route.word`) are finer still. An object joined to the
    verge cannot be wound round, so it adds no classes.

    Examples
    --------
    >>> from utak.shape import Screen
    >>> scr = Screen.from_polygons({"a": [(4, 4), (6, 4), (6, 6), (4, 6)]}, bounds=(0, 0, 10, 10))
    >>> north = [(1, 5), (4, 6), (6, 6), (9, 5)]
    >>> south = [(1, 5), (4, 4), (6, 4), (9, 5)]
    >>> distinct_classes(scr, [north, south, north])
    2
    """
    if not routes:
        return 0
    objs = _objects(screen)
    if not objs:
        return 1
    xs = np.array([_interior_point(p) for p in objs])
    ref = np.asarray(routes[0], dtype=np.float64)[::-1]
    return len({_windings(np.vstack([np.asarray(r, dtype=np.float64), ref]), xs) for r in routes})


def _length(p: Points) -> float:
    return float(np.hypot(*np.diff(p, axis=0).T).sum())


def _check_ends(screen: Screen, start: Any, goal: Any) -> tuple[Pt, Pt]:
    if not isinstance(screen, Screen):
        raise ValueError(f"screen: expected a utak.shape.Screen, got {type(screen).__name__}")
    s, g = point(start, "start"), point(goal, "goal")
    for p, what in ((s, "start"), (g, "goal")):
        if screen.clearance(np.array([p]))[0] <= 0.0:
            raise ValueError(f"{what}: {p} is inside an obstacle, on its boundary or outside the window")
    return s, g


def _result(screen: Screen, method: str, routes: list[Points], lengths: list[float], seconds: float, cost: int, unit: str) -> PathResult:
    return PathResult(
        method=method,
        routes=tuple(routes),
        lengths=tuple(lengths),
        clearances=tuple(route_clearance(screen, r) for r in routes),
        seconds=seconds,
        cost=cost,
        cost_unit=unit,
        distinct=distinct_classes(screen, routes),
    )


# --------------------------------------------------------------------------------------
# Shakey: the visibility graph
# --------------------------------------------------------------------------------------


def visibility_graph(screen: Screen, start: tuple[float, float], goal: tuple[float, float]) -> PathResult:
    """Shakey's path-finder (V.1, [Nilsson, 1969]): the shortest path over the lines of
    visibility between extreme points.

    Parameters
    ----------
    screen : Screen
        Its Cartesian polygons (objects, verge, window edge) are the obstacles.
    start, goal : (float, float)
        World points in free space.

    Returns
    -------
    PathResult
        One route (the exact shortest path), or none when the goal cannot be reached.
        ``cost`` counts the candidate lines of Shakey's graph, ``n (n - 1) / 2`` for the
        ``n`` nodes S, D and the extreme (convex) vertices: the lines his construction tests
        against every obstacle before the search.

    Notes
    -----
    The search is :func:`utak.shape.exact_path` (Rust; Dijkstra over the same nodes, testing
    a line of visibility only when it would shorten a path, so it tests fewer lines than
    ``cost`` says). The path is optimal; where it bends it touches the corner it bends round
    (clearance 0), and it says nothing about which objects it passes. Each ring is tested
    alone, so it also passes along an edge flush with another ring (an object ending on the
    verge: :func:`zero_width_passage`), where no body fits.

    References
    ----------
    Rowat (1979), V.1 "Introduction to path-finding algorithms"; Nilsson (1969).

    Examples
    --------
    >>> from utak.shape import Screen
    >>> scr = Screen.from_polygons({"ob1": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    >>> r = visibility_graph(scr, (1.5, 5), (8.5, 5))
    >>> round(r.length, 3), r.cost, r.distinct
    (9.81, 15, 1)
    """
    s, g = _check_ends(screen, start, goal)
    t0 = time.perf_counter()
    e = exact_path(screen, s, g)
    seconds = time.perf_counter() - t0
    n = 2 + _convex_vertices(_rings(screen))
    routes, lengths = ([e[0]], [float(e[1])]) if e is not None else ([], [])
    return _result(screen, "visibility", routes, lengths, seconds, n * (n - 1) // 2, "candidate lines of visibility")


# --------------------------------------------------------------------------------------
# Thomson: the AND/OR left/right recursion of figure V.1
# --------------------------------------------------------------------------------------


class _Shapes:
    """The shapes Thomson's method steers round, and the convex region a route stays in."""

    def __init__(self, screen: Screen) -> None:
        shapes = _objects(screen)
        container = [_window(screen)]
        v = _verge(screen)
        if v is not None:
            shapes.extend(_pockets(v))
            container.append(v[_hull(v)])
        self.shapes = shapes
        self.nxt = [np.roll(p, -1, axis=0) for p in shapes]
        self.boxes = np.array([[p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max()] for p in shapes]).reshape(-1, 4)
        self.container = container
        self.cedges = [np.roll(h, -1, axis=0) - h for h in container]
        self.tests = 0

    def contains(self, p: Pt) -> bool:
        """Whether p lies in every convex container (closed)."""
        q = np.array(p)
        for h, e in zip(self.container, self.cedges):
            if (_cross(e, q - h) < -EPS * np.hypot(*e.T)).any():
                return False
        return True

    def first_hit(self, a: Pt, b: Pt) -> int | None:
        """The shape whose interior the closed segment ab enters first, if any."""
        self.tests += len(self.shapes)
        pa, pb = np.array(a), np.array(b)
        lo, hi = np.minimum(pa, pb), np.maximum(pa, pb)
        bx = self.boxes
        near = np.flatnonzero((bx[:, 0] < hi[0] - EPS) & (bx[:, 2] > lo[0] + EPS) & (bx[:, 1] < hi[1] - EPS) & (bx[:, 3] > lo[1] + EPS))
        best, first = None, math.inf
        for k in near:
            t = _entry(pa, pb, self.shapes[k], self.nxt[k])
            if t is not None and t < first:
                best, first = int(k), t
        return best if best is not None else self.slit(pa, pb)

    def material(self, q: Points) -> npt.NDArray[np.bool_]:
        """Points inside some shape or outside the container (no tolerance)."""
        out = np.zeros(len(q), dtype=bool)
        for h, e in zip(self.container, self.cedges):
            out |= (_cross(e[None], q[:, None] - h[None]) < 0).any(axis=1)
        for c, d in zip(self.shapes, self.nxt):
            x, y = q[:, 0:1], q[:, 1:2]
            with np.errstate(divide="ignore", invalid="ignore"):
                xint = c[:, 0] + (y - c[:, 1]) * (d[:, 0] - c[:, 0]) / (d[:, 1] - c[:, 1])
            out |= (((c[:, 1] > y) != (d[:, 1] > y)) & (x < xint)).sum(axis=1) % 2 == 1
        return out

    def slit(self, a: Points, b: Points) -> int | None:
        """The shape along whose edge ab runs with material on its other side too (an object
        flush with the verge or with another object: a passage of no width), if any."""
        ab = b - a
        n = math.hypot(*ab)
        if n <= EPS:
            return None
        u = ab / n
        lo, hi = np.minimum(a, b) - EPS, np.maximum(a, b) + EPS
        bx = self.boxes
        near = np.flatnonzero((bx[:, 0] <= hi[0]) & (bx[:, 2] >= lo[0]) & (bx[:, 1] <= hi[1]) & (bx[:, 3] >= lo[1]))
        for k in near:
            c, d = self.shapes[k], self.nxt[k]
            along = (np.abs(_cross(u, c - a)) <= EPS) & (np.abs(_cross(u, d - a)) <= EPS)
            for i in np.flatnonzero(along):
                t0, t1 = sorted(((c[i] - a) @ u, (d[i] - a) @ u))
                t0, t1 = max(t0, 0.0), min(t1, n)
                if t1 - t0 <= 1e-7:
                    continue
                m = a + u * ((t0 + t1) / 2)
                side = np.array([-u[1], u[0]]) * 1e-7
                if self.material(np.array([m + side, m - side])).all():
                    return int(k)
        return None


def _entry(a: Points, b: Points, poly: Points, nxt: Points) -> float | None:
    """Where (as a fraction of ab) the closed segment ab first enters the polygon's interior;
    None when it only touches or misses it (``nxt``: the vertices rolled by one)."""
    ab = b - a
    c, d = poly, nxt
    cd = d - c
    l2 = float(ab @ ab)
    if l2 == 0.0:
        return 0.0 if _inside(a[None], poly, nxt)[0] else None
    denom = _cross(ab, cd)
    tiny = 1e-12 * np.maximum(np.hypot(*cd.T) * math.sqrt(l2), 1e-300)
    ts = [np.array([0.0, 1.0])]
    ok = np.abs(denom) > tiny
    with np.errstate(divide="ignore", invalid="ignore"):
        t = _cross(c - a, cd) / denom
        u = _cross(c - a, ab) / denom
    hit = ok & (t >= -1e-12) & (t <= 1 + 1e-12) & (u >= -1e-12) & (u <= 1 + 1e-12)
    ts.append(np.clip(t[hit], 0.0, 1.0))
    on = _point_segment(c, a, b) <= EPS
    ts.append(np.clip(((c[on] - a) @ ab) / l2, 0.0, 1.0))
    tt = np.unique(np.concatenate(ts))
    gaps = np.flatnonzero(np.diff(tt) > 1e-12)
    if not len(gaps):
        return None
    mids = a + ab * ((tt[gaps] + tt[gaps + 1]) / 2)[:, None]
    inside = _inside(mids, poly, nxt)
    return float(tt[gaps[np.argmax(inside)]]) if inside.any() else None


def _extremes(p: Pt, q: Pt, poly: Points) -> tuple[Pt, Pt]:
    """The leftmost and rightmost vertices of ``poly`` as seen from ``p`` looking at ``q``
    (a tie goes to the nearer vertex)."""
    u = np.subtract(q, p)
    w = poly - np.array(p)
    dist = np.hypot(*w.T)
    ang = np.arctan2(_cross(u, w), w @ u)
    ang[dist <= EPS] = np.nan
    top, bot = np.nanmax(ang), np.nanmin(ang)
    left = np.flatnonzero(ang >= top - 1e-12)
    right = np.flatnonzero(ang <= bot + 1e-12)
    lv, rv = poly[left[np.argmin(dist[left])]], poly[right[np.argmin(dist[right])]]
    return (float(lv[0]), float(lv[1])), (float(rv[0]), float(rv[1]))


Alternatives = list[tuple[float, tuple[Pt, ...]]]


def _join(parts: list[Alternatives], keep: int) -> Alternatives:
    """AND: every way of following the segments in turn, the ``keep`` shortest (no point
    visited twice)."""
    out: Alternatives = [(0.0, ())]
    for alts in parts:
        nxt: Alternatives = []
        for l0, p0 in out:
            for l1, p1 in alts:
                pts = p0 + (p1[1:] if p0 else p1)
                if len(set(pts)) == len(pts):
                    nxt.append((l0 + l1, pts))
        nxt.sort()
        out = nxt[:keep]
    return out


def _recurse(p: Pt, q: Pt, depth: int, ctx: _Shapes, keep: int, memo: dict[tuple[Pt, Pt, int], Alternatives]) -> Alternatives:
    key = (p, q, depth)
    if key in memo:
        return memo[key]
    hit = ctx.first_hit(p, q)
    out: Alternatives = []
    if hit is None:
        out = [(math.dist(p, q), (p, q))]
    elif depth > 0:
        shape = ctx.shapes[hit]
        l1, r1 = _extremes(p, q, shape)
        r2, l2 = _extremes(q, p, shape)
        for x, y in ((l1, l2), (r1, r2)):
            chain = [p]
            for v in (x, y, q):
                if v != chain[-1]:
                    chain.append(v)
            if len(chain) < 3 or not all(ctx.contains(v) for v in chain[1:-1]):
                continue
            parts = [_recurse(a, b, depth - 1, ctx, keep, memo) for a, b in zip(chain, chain[1:])]
            if all(parts):
                out.extend(_join(parts, keep))
        best: dict[tuple[Pt, ...], float] = {}
        for n, pts in out:
            best[pts] = min(n, best.get(pts, math.inf))
        out = sorted((n, pts) for pts, n in best.items())[:keep]
    memo[key] = out
    return out


def thomson(screen: Screen, start: tuple[float, float], goal: tuple[float, float], depth: int = 5, keep: int = 8) -> PathResult:
    """Thomson's AND/OR approach to path-finding (V.1, figure V.1; [Thomson, 1977]).

    Parameters
    ----------
    screen : Screen
        Its Cartesian polygons are the shapes (see Notes for the verge).
    start, goal : (float, float)
        World points S and D in free space.
    depth : int, optional
        How many times a segment may be re-planned round an obstructing shape (the order of
        approximation; 0 offers only the straight line SD).
    keep : int, optional
        How many of the shortest alternatives each segment keeps for the levels above it
        (and how many routes are offered at most).

    Returns
    -------
    PathResult
        The routes found, shortest first; none when every alternative is still obstructed
        at the depth bound. ``cost`` counts line-shape intersection tests (a segment tested
        against every shape counts one per shape).

    Notes
    -----
    The zero'th approximation is the straight line SD. When SD enters a shape, the one nearest
    to S, B, gives four points: L1 and R1, the leftmost and rightmost points of B as seen
    from S, and L2 and R2, the rightmost and leftmost as seen from D. The two candidates are
    ``S L1 L2 D`` (pass B on the left) and ``S R1 R2 D`` (on the right); each of their
    segments is re-planned by the same procedure (an AND over the segments, an OR over the
    sides) until no segment is obstructed or the depth bound is reached. Every alternative
    that survives is offered; "each path can be evaluated in terms of total length ... and
    the best one chosen": here by length. A segment is obstructed when it enters a shape's
    interior: touching a corner or running along an edge is not. The routes are polylines
    through extreme points, not tightened.

    The thesis's shapes are bounded. A notched verge (world 6) enters as its notches, the
    pieces of its convex hull outside it; a subgoal outside the hull or the window (the
    extreme point of an object that runs into the verge) is no subgoal, so that side of the
    object is not passed.

    References
    ----------
    Rowat (1979), V.1 and figure V.1 "AND/OR approach to path-finding"; Thomson (1977).

    Examples
    --------
    >>> from utak.shape import Screen
    >>> scr = Screen.from_polygons({"ob1": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    >>> r = thomson(scr, (1.5, 5), (8.5, 5))
    >>> r.distinct, [round(x, 3) for x in r.lengths]
    (2, [9.81, 9.81])
    >>> r.routes[0].tolist()
    [[1.5, 5.0], [4.0, 2.0], [6.0, 2.0], [8.5, 5.0]]
    """
    s, g = _check_ends(screen, start, goal)
    if isinstance(depth, bool) or not isinstance(depth, (int, np.integer)) or not 0 <= int(depth) <= 12:
        raise ValueError(f"depth: {depth!r} must be an integer from 0 to 12")
    if isinstance(keep, bool) or not isinstance(keep, (int, np.integer)) or not 1 <= int(keep) <= 64:
        raise ValueError(f"keep: {keep!r} must be an integer from 1 to 64")
    t0 = time.perf_counter()
    ctx = _Shapes(screen)
    alts = _recurse(s, g, int(depth), ctx, int(keep), {})
    seconds = time.perf_counter() - t0
    routes = [np.array(pts, dtype=np.float64) for _, pts in alts]
    return _result(screen, "thomson", routes, [n for n, _ in alts], seconds, ctx.tests, "line-shape tests")


# --------------------------------------------------------------------------------------
# A* on the network of cells, and SHAPE
# --------------------------------------------------------------------------------------


def _simplify(p: Points) -> Points:
    """Drop the points where a polyline runs straight on."""
    if len(p) < 3:
        return p
    d = np.diff(p, axis=0)
    turn = np.abs(_cross(d[:-1], d[1:])) > 1e-12
    return p[np.concatenate([[True], turn, [True]])]


def grid_astar(screen: Screen, start: tuple[float, float], goal: tuple[float, float], heuristic: str = "euclidean") -> PathResult:
    """A* on the screen's 8-connected network of free cells (V.1, figure V.2).

    Parameters
    ----------
    screen : Screen
        The network: an edge of length 1 or sqrt(2) cells between adjacent free cells.
    start, goal : (float, float)
        World points; their cells are the network's S and D.
    heuristic : {"euclidean", "octile"}, optional
        ``h``: the thesis's Euclidean distance (default), or the tighter octile distance.

    Returns
    -------
    PathResult
        One route: the start, the centres of the cells on the network's shortest path, the
        goal. Its length is that polyline's (the network's length plus the two ends' offsets
        in their cells). ``cost`` counts the cells expanded (the bucket of figure V.2).

    Notes
    -----
    :func:`utak.shape.astar` (Rust). "No distinction between topologically distinct paths":
    one route is offered.

    References
    ----------
    Rowat (1979), V.1 and figure V.2 "the bucket phenomenon"; Hart, Nilsson and Raphael (1968).

    Examples
    --------
    >>> from utak.shape import Screen
    >>> scr = Screen.from_polygons({}, bounds=(0, 0, 8, 8))
    >>> r = grid_astar(scr, (0.5, 0.5), (7.5, 0.5))
    >>> r.length, r.cost, r.distinct
    (7.0, 8, 1)
    """
    s, g = _check_ends(screen, start, goal)
    t0 = time.perf_counter()
    a = astar(screen, s, g, heuristic=heuristic)
    seconds = time.perf_counter() - t0
    routes: list[Points] = []
    if a.cells is not None:
        centres = screen.to_world(a.cells.astype(np.float64) + 0.5)
        routes.append(_simplify(np.vstack([[s], centres, [g]])))
    return _result(screen, "astar", routes, [_length(r) for r in routes], seconds, int(a.expanded), "cells expanded")


def skeletal(screen: Screen, start: tuple[float, float], goal: tuple[float, float], k: int = 4, tighten: str = "exact") -> PathResult:
    """SHAPE's skeletal path-finding (V.3): up to ``k`` topologically distinct routes.

    Parameters
    ----------
    screen : Screen
        The screen; its planner (skeleton, pathgraph) is built before the clock starts, once
        per screen, as a planner answering many queries keeps it.
    start, goal : (float, float)
        World points in free space.
    k : int, optional
        Routes asked for (see :func:`utak.shape.find_path`).
    tighten : {"exact", "thesis", "none"}, optional
        Rope-tightening (``"none"``: the route laid along the skeleton, which keeps the
        greatest clearance).

    Returns
    -------
    PathResult
        ``cost`` is the number of skeletal cells: the graph the query searches (V.3.3: the
        nodes expanded are bounded by it).

    References
    ----------
    Rowat (1979), V.3, V.3.3 "Comparison of skeletal and A* path finding".

    Examples
    --------
    >>> from utak.shape import Screen
    >>> scr = Screen.from_polygons({"ob1": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    >>> r = skeletal(scr, (1.5, 5), (8.5, 5), k=2)
    >>> r.distinct, round(r.length, 3)
    (2, 9.81)
    """
    s, g = _check_ends(screen, start, goal)
    screen.holes  # builds the planner
    t0 = time.perf_counter()
    rs = find_path(screen, s, g, k=k, tighten=tighten)
    seconds = time.perf_counter() - t0
    routes = [np.asarray(r.points, dtype=np.float64) for r in rs]
    return _result(screen, "skeleton", routes, [float(r.length) for r in rs], seconds, int(np.count_nonzero(screen.skeleton)), "skeletal cells")
