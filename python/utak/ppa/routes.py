"""Routes for Utak's walks, made from SHAPE's skeletal routes on the world model's projection.

SHAPE's route along the skeleton (the middle of free space) is turned into the middles of the
squares it crosses (:func:`cell_steps`) and pulled straight only as far as each leg keeps
:data:`CLEAR` from believed-occupied squares (:func:`pull`): Utak knows where he is only to
within his square until something pins him, so a rope pulled taut round a corner would graze
it. Routes are kept in Utak's frame (:func:`frame_pts`) so that the projection's grid may grow
under them.

>>> import numpy as np
>>> from utak.ppa.projection import Projection
>>> occ = np.zeros((6, 10), bool); occ[2:4, 4:6] = True
>>> p = Projection(occ, np.ones((6, 10), np.float32), (0, 0), (1.5, 2.5), {})
>>> route = pull(p, cell_steps(p, np.array([[1.5, 2.5], [4.5, 0.5], [8.5, 2.5]]), (1.5, 2.5), (8.5, 2.5)))
>>> bool(route_free(p, route)), len(route) < 8
(True, True)
"""

from __future__ import annotations

import math

import numpy as np

from utak.ppa.projection import Projection

#: The clearance Utak's legs keep from believed-occupied squares where the space allows.
CLEAR = 0.45
#: Closer than this to a believed-occupied square, a walk first steps to his square's middle.
STANDOFF = 0.3


def frame(p: Projection, xy: tuple[float, float]) -> tuple[float, float]:
    """A grid point in Utak's frame."""
    return float(xy[0] + p.origin[0]), float(xy[1] + p.origin[1])


def grid_point(p: Projection, xy: tuple[float, float] | None) -> tuple[float, float]:
    """A frame point on the projection's grid."""
    assert xy is not None
    return float(xy[0] - p.origin[0]), float(xy[1] - p.origin[1])


def frame_pts(p: Projection, pts: np.ndarray) -> np.ndarray:
    """Grid points ``(n, 2)`` in Utak's frame."""
    return pts + np.asarray(p.origin, float)


def grid_pts(p: Projection, pts: np.ndarray) -> np.ndarray:
    """Frame points ``(n, 2)`` on the projection's grid."""
    return pts - np.asarray(p.origin, float)


def remaining(pts: np.ndarray, here: tuple[float, float]) -> np.ndarray:
    """The route from the leg nearest Utak on."""
    if len(pts) < 2:
        return pts
    a, b = pts[:-1], pts[1:]
    ab = b - a
    t = np.clip(((np.asarray(here) - a) * ab).sum(1) / np.maximum((ab * ab).sum(1), 1e-12), 0, 1)
    d = np.hypot(*(a + t[:, None] * ab - np.asarray(here)).T)
    k = int(np.argmin(d))
    return np.vstack([np.asarray(here)[None, :], pts[k + 1 :]])


def cell_steps(p: Projection, pts: np.ndarray, start: tuple[float, float], goal: tuple[float, float]) -> np.ndarray:
    """A skeletal route as the middles of the squares it crosses, each step to a square that
    shares an edge with the last (a diagonal step goes round by the free side square)."""
    seq: list[tuple[int, int]] = [p.square(start)]
    for a, b in zip(pts[:-1], pts[1:]):
        # an odd count of samples never lands on the corner a diagonal passes through
        n = 2 * max(int(math.hypot(*(b - a)) / 0.2), 1) + 1
        t = np.linspace(0, 1, n + 1)[1:]
        for x, y in zip(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])):
            c = (int(math.floor(x)), int(math.floor(y)))
            last = seq[-1]
            if c == last:
                continue
            if abs(c[0] - last[0]) + abs(c[1] - last[1]) == 2:
                side = (c[0], last[1]) if p.free((c[0], last[1])) else (last[0], c[1])
                seq.append(side)
            seq.append(c)
    out = [start] + [(i + 0.5, j + 0.5) for i, j in seq[1:-1]] + [goal]
    return np.asarray(out, float)


def pull(p: Projection, pts: np.ndarray, clear: float = CLEAR) -> np.ndarray:
    """Pull a route straight as far as each leg keeps ``clear`` from believed-occupied
    squares (a leg that cannot is kept as it was)."""
    out = [pts[0]]
    i, n = 0, len(pts)
    while i < n - 1:
        j = i + 1
        while j + 1 < n and leg_clear(p, pts[i], pts[j + 1], clear):
            j += 1
        out.append(pts[j])
        i = j
    return np.asarray(out, float)


def leg_clear(p: Projection, a: np.ndarray, b: np.ndarray, clear: float) -> bool:
    """Whether the segment ``a``-``b`` keeps ``clear`` from every believed-occupied square."""
    n = max(int(math.hypot(*(b - a)) / 0.2), 1)
    t = np.linspace(0, 1, n + 1)
    x = a[0] + t * (b[0] - a[0])
    y = a[1] + t * (b[1] - a[1])
    w, h = p.size
    i0, j0 = np.floor(x).astype(int), np.floor(y).astype(int)
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            i, j = i0 + di, j0 + dj
            inside = (i >= 0) & (j >= 0) & (i < w) & (j < h)
            occ = np.ones(t.size, bool)
            occ[inside] = p.occupied[j[inside], i[inside]]
            dx = np.maximum.reduce([i - x, np.zeros_like(x), x - (i + 1)])
            dy = np.maximum.reduce([j - y, np.zeros_like(y), y - (j + 1)])
            if (occ & (np.hypot(dx, dy) < clear)).any():
                return False
    return True


def clearance(p: Projection, xy: tuple[float, float]) -> float:
    """Distance from a grid point to the nearest believed-occupied square around it."""
    i, j = p.square(xy)
    best = 2.0
    for a in (-1, 0, 1):
        for b in (-1, 0, 1):
            s = (i + a, j + b)
            if p.free(s):
                continue
            dx = max(s[0] - xy[0], 0.0, xy[0] - (s[0] + 1))
            dy = max(s[1] - xy[1], 0.0, xy[1] - (s[1] + 1))
            best = min(best, math.hypot(dx, dy))
    return best


def route_free(p: Projection, pts: np.ndarray) -> bool:
    """Whether every square a route crosses is believed free."""
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(int(math.hypot(*(b - a)) / 0.2), 1)
        t = np.linspace(0, 1, n + 1)
        x = a[0] + t * (b[0] - a[0])
        y = a[1] + t * (b[1] - a[1])
        i, j = np.floor(x).astype(int), np.floor(y).astype(int)
        w, h = p.size
        if ((i < 0) | (j < 0) | (i >= w) | (j >= h)).any():
            return False
        if p.occupied[j, i].any():
            return False
    return True
