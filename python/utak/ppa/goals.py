"""A task's words resolved on the world model (IV.2): which believed object the task names,
where its place is, and whether the world model judges the task done.

Everything here reads a :class:`~utak.ppa.projection.Projection` (grid coordinates) and the
definitions of :mod:`utak.places`, the ones the task judges use on the truth. Where the world
model cannot resolve a word yet (the object not seen, no second room), the answer is None and
SPLAN explores.

>>> import numpy as np
>>> from utak.ppa.projection import Projection
>>> occ = np.zeros((20, 20), bool); occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
>>> p = Projection(occ, np.ones((20, 20), np.float32), (-5, -5), (5.5, 5.5), {})
>>> corner(p, "north-east")
(18, 18)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import numpy.typing as npt

from utak import places
from utak.ppa.projection import Projection

#: Least confidence in a square for ACT to step over it, or for a wall to count as seen.
CONFIDENT = 0.9
#: Least confidence in a believed-occupied square for it to hide an object from sight.
WALL_SEEN = 0.5
#: Least confidence in the squares between an object and its goal before it is moved: the
#: fovea's, as a doorway a square off in the belief would stop the object in it.
LOOK_CONFIDENT = 0.99
#: The margins, in squares, by which the world model must find an object in the next room, or
#: out of sight, before it says so: it may be a square out (more under noise), and a run must
#: never claim what the truth refuses.
SURE = 2
SIGHT_SURE = 1
#: Squares kept between "out of sight" and what the world model believes visible, so that a
#: wall a square off in the belief does not bring the object back into sight.
SIGHT_MARGIN = 2
#: The biggest believed object a word other than "the object" may name (squares).
MAX_OBJECT = 120


def start_room(p: Projection, labels: npt.NDArray[np.int32], anchor: tuple[float, float]) -> int:
    """The room holding grid point ``anchor`` (or the nearest labelled square)."""
    i, j = p.square(anchor)
    if p.inside((i, j)) and labels[j, i] >= 0:
        return int(labels[j, i])
    jj, ii = np.nonzero(labels >= 0)
    if ii.size == 0:
        return -1
    k = int(np.argmin((ii + 0.5 - anchor[0]) ** 2 + (jj + 0.5 - anchor[1]) ** 2))
    return int(labels[jj[k], ii[k]])


def corner(p: Projection, compass: str, anchor: tuple[float, float] | None = None, occupied: Any = None) -> tuple[int, int] | None:
    """The grid square of the named corner (or side) of the free space holding ``anchor``
    (default: where Utak believes he is)."""
    labels, _ = places.components(p.occupied if occupied is None else occupied)
    floor = start_room(p, labels, p.utak if anchor is None else anchor)
    return places.corner_square(labels, floor, places.sense_of(compass))


def wall_seen(p: Projection, c: tuple[int, int], compass: str) -> bool:
    """Whether the squares beyond a corner (or side) square are believed occupied with
    confidence: the corner is really there, not a hypothesised side of the floor."""
    sx, sy = places.sense_of(compass)
    beyond = [(c[0] + sx, c[1])] if sx else []
    beyond += [(c[0], c[1] + sy)] if sy else []
    return all(not p.inside(b) or (p.occupied[b[1], b[0]] and p.confidence[b[1], b[0]] >= CONFIDENT) for b in beyond)


def find_object(p: Projection, word: str, exclude: set[str], looked: set[str] = frozenset()) -> str | None:  # type: ignore[assignment]
    """The believed object a word names (``square``, ``rectangle``, ``L``, ``small``, ``any``):
    objects not against the floor's sides first, then the most confident, then the nearest.
    Only an object known with the fovea's confidence (:data:`LOOK_CONFIDENT`), or one Utak
    has gone to look at (``looked``), is named: seen coarsely, a brick may pass for a square."""
    cands = []
    for name, node in p.believed.items():
        if name in exclude or not node.squares or len(node.squares) > MAX_OBJECT and word != "any":
            continue
        if node.confidence < LOOK_CONFIDENT and name not in looked:
            continue
        if word in ("square", "rectangle", "L") and node.shape != word:
            continue
        sq = p.squares_of(name)
        a = np.asarray(sq)
        if word != "any" and min(np.ptp(a[:, 0]), np.ptp(a[:, 1])) + 1 < 2:
            continue  # one square thick: a wall or a bar, not a thing to push
        if any(not (0 < i < p.size[0] - 1 and 0 < j < p.size[1] - 1) for i, j in sq):
            continue
        c = centre(sq)
        d = math.hypot(c[0] - p.utak[0], c[1] - p.utak[1])
        cands.append((len(node.against) > 0, len(sq) if word == "small" else 0, -round(node.confidence, 1), d, name))
    return min(cands)[-1] if cands else None


def lookalikes(p: Projection, skip: set[str]) -> list[str]:
    """Believed objects, nearest first, that might turn out to be the object sought when seen
    closely: small enough, not against two sides of the floor, and not ``skip``."""
    out = []
    for name, node in p.believed.items():
        if name in skip or not node.squares or len(node.squares) > MAX_OBJECT or len(node.against) > 1:
            continue
        c = centre(p.squares_of(name))
        out.append((math.hypot(c[0] - p.utak[0], c[1] - p.utak[1]), name))
    return [n for _, n in sorted(out)]


def centre(squares: Any) -> tuple[float, float]:
    """Mean of square centres."""
    a = np.asarray(list(squares), float)
    return float(a[:, 0].mean() + 0.5), float(a[:, 1].mean() + 0.5)


def without(p: Projection, name: str) -> npt.NDArray[np.bool_]:
    """The belief with one object's squares free."""
    occ = p.occupied.copy()
    for i, j in p.squares_of(name):
        occ[j, i] = False
    return occ


def boxes_free(occ: npt.NDArray[np.bool_], bw: int, bh: int) -> npt.NDArray[np.bool_]:
    """``ok[j, i]``: the ``bw`` x ``bh`` box with south-west square ``(i, j)`` is free."""
    h, w = occ.shape
    out = np.zeros((h, w), bool)
    if bw > w or bh > h or bw < 1 or bh < 1:
        return out
    s = np.zeros((h + 1, w + 1), np.int64)
    s[1:, 1:] = np.cumsum(np.cumsum(occ, 0), 1)
    n = s[bh:, bw:] - s[:-bh, bw:] - s[bh:, :-bw] + s[:-bh, :-bw]
    out[: h - bh + 1, : w - bw + 1] = n == 0
    return out


def box(i: int, j: int, bw: int, bh: int) -> list[tuple[float, float]]:
    """The polygon of a box of squares."""
    return [(i, j), (i + bw, j), (i + bw, j + bh), (i, j + bh)]


def object_boxes(p: Projection, name: str, spare: int = 2) -> list[tuple[int, int]]:
    """Box sizes an object fits in with ``spare`` squares to spare, either way round: its
    squares' extent, or for an object turned off the grid (a carried polygon) the sides of
    its tightest rectangle along one of its edges."""
    if name in p.polygons:
        ext = _tightest(np.asarray(p.polygons[name], float))
        w, h = (int(math.ceil(e - 1e-6)) + spare for e in ext)
    else:
        sq = np.asarray(p.squares_of(name))
        w = int(sq[:, 0].max() - sq[:, 0].min() + 1) + spare
        h = int(sq[:, 1].max() - sq[:, 1].min() + 1) + spare
    return [(w, h)] if w == h else [(w, h), (h, w)]


def _tightest(poly: npt.NDArray[np.float64]) -> tuple[float, float]:
    best = (math.inf, math.inf)
    for a, b in zip(poly, np.roll(poly, -1, axis=0)):
        d = b - a
        n = math.hypot(*d)
        if n < 1e-9:
            continue
        u = d / n
        along = poly @ u
        across = poly @ np.array([-u[1], u[0]])
        ext = (float(along.max() - along.min()), float(across.max() - across.min()))
        if ext[0] * ext[1] < best[0] * best[1]:
            best = ext
    return best


def region_for(p: Projection, name: str, place: Any, anchor: tuple[float, float], tries: int = 2) -> tuple[list[list[tuple[float, float]]], Any] | None:
    """Goal regions for object ``name`` at ``place`` (a :class:`utak.tasks.Place`), and a
    predicate ``done(squares)`` on its grid squares; None where the world model has no such
    place yet (no corner, no second room); no regions where none is free. ``anchor`` (grid) is where the object started: its room is the one to leave
    or whose corner is meant, and it is the point to get out of sight of.

    The regions are boxes of free squares, all of them at the place (in the room, out of
    sight) and in the free space the object stands in, that the object fits in either way
    round with a square to spare: the nearest to the object first (for a corner, the
    farthest into it), ``tries`` of them that do not overlap."""
    occ = without(p, name)
    comp, _ = places.components(occ)
    mine = {int(comp[j, i]) for i, j in p.squares_of(name)} - {-1}
    apart = ~np.isin(comp, list(mine))
    c0 = centre(p.squares_of(name))
    labels, count = places.rooms(occ)
    here = start_room(p, labels, anchor)
    if place.kind in ("corner", "side"):
        sense = places.sense_of(place.compass)
        c = places.corner_square(comp, start_room(p, comp, anchor), sense)
        if c is None:
            return None
        bad = occ | apart

        def done(s: list[tuple[int, int]]) -> bool:
            best = max(s, key=lambda q: sense[0] * q[0] + sense[1] * q[1])
            return places.near_place(best, c, sense, places.NEAR - 1)  # type: ignore[arg-type]

    elif place.kind in ("room", "door"):
        if count < 2:
            return None
        hereish = grow((labels == here) | ((labels < 0) & ~occ), SURE)
        bad = occ | apart | hereish

        def done(s: list[tuple[int, int]]) -> bool:
            return not any(bool(hereish[j, i]) for i, j in s)

    else:  # around the corner: out of sight of where the object started
        # only what has been seen to be there hides the object: a wall merely hypothesised
        # (the floor's side where nothing was seen) does not
        seen = places.visible(occ & (p.confidence >= WALL_SEEN), anchor)
        bad = occ | apart | grow(seen, SIGHT_MARGIN)

        near = grow(seen, SIGHT_SURE)

        def done(s: list[tuple[int, int]]) -> bool:
            return not any(bool(near[j, i]) for i, j in s)

    cands = []
    for bw, bh in object_boxes(p, name, 1 if place.kind in ("corner", "side") else 2):
        jj, ii = np.nonzero(boxes_free(bad, bw, bh))
        if place.kind in ("corner", "side"):
            score = -(sense[0] * (ii + bw - 1) + sense[1] * (jj + bh - 1)).astype(float)
        else:
            score = (ii + bw / 2 - c0[0]) ** 2 + (jj + bh / 2 - c0[1]) ** 2
        cands += [(float(score[k]), int(ii[k]), int(jj[k]), bw, bh) for k in range(ii.size)]
    cands.sort()
    out: list[tuple[int, int, int, int]] = []
    for _, i, j, bw, bh in cands:
        if all(i >= a + w or a >= i + bw or j >= b + h or b >= j + bh for a, b, w, h in out):
            out.append((i, j, bw, bh))
            if len(out) == tries:
                break
    return [box(*b) for b in out], done


def grow(mask: npt.NDArray[np.bool_], r: int) -> npt.NDArray[np.bool_]:
    """``mask`` widened by ``r`` squares each way (chessboard)."""
    out = mask.copy()
    h, w = mask.shape
    for di in range(-r, r + 1):
        for dj in range(-r, r + 1):
            src = mask[max(-dj, 0) : h - max(dj, 0), max(-di, 0) : w - max(di, 0)]
            out[max(dj, 0) : h - max(-dj, 0), max(di, 0) : w - max(-di, 0)] |= src
    return out


def hidden_by_belief(p: Projection, name: str, anchor: tuple[float, float]) -> bool:
    """Whether everything believed occupied, seen or not, hides the object from ``anchor``."""
    v = places.visible(without(p, name), anchor)
    return not any(bool(v[j, i]) for i, j in p.squares_of(name))


def unsure_between(p: Projection, squares: list[tuple[int, int]], region: list[tuple[float, float]], walls: bool = False) -> list[tuple[int, int]]:
    """Squares of the hull of an object and its goal region (widened by one) that the world
    model believes free without confidence (with ``walls``, believed occupied too), nearest
    Utak first: what to look at before moving the object there, or before judging it out of
    sight."""
    pts = np.vstack([np.asarray(squares, float) + 0.5, np.asarray(region, float)])
    lo = np.floor(pts.min(0)).astype(int) - 1
    hi = np.ceil(pts.max(0)).astype(int) + 1
    w, h = p.size
    i0, j0 = max(lo[0], 0), max(lo[1], 0)
    i1, j1 = min(hi[0], w), min(hi[1], h)
    sub = (p.confidence[j0:j1, i0:i1] < LOOK_CONFIDENT) & (walls | ~p.occupied[j0:j1, i0:i1])
    jj, ii = np.nonzero(sub)
    ii, jj = ii + i0, jj + j0
    order = np.argsort(np.hypot(ii + 0.5 - p.utak[0], jj + 0.5 - p.utak[1]), kind="stable")
    return [(int(ii[k]), int(jj[k])) for k in order]


def frontier(p: Projection, seen_below: float = 0.5, least: float = 3.0) -> list[tuple[float, float]]:
    """Believed-free squares little known (confidence below ``seen_below``) at least ``least``
    from Utak, nearest first: where to look next."""
    free = ~p.occupied & (p.confidence < seen_below)
    free[0, :] = free[-1, :] = free[:, 0] = free[:, -1] = False
    jj, ii = np.nonzero(free)
    d = np.hypot(ii + 0.5 - p.utak[0], jj + 0.5 - p.utak[1])
    keep = d >= least
    order = np.argsort(d[keep], kind="stable")
    return [(float(ii[keep][k] + 0.5), float(jj[keep][k] + 0.5)) for k in order]


def nearest_free(p: Projection, xy: tuple[float, float], reach: float = 4.0) -> tuple[float, float] | None:
    """The centre of the believed-free square nearest ``xy``, within ``reach``."""
    jj, ii = np.nonzero(~p.occupied)
    if ii.size == 0:
        return None
    d = np.hypot(ii + 0.5 - xy[0], jj + 0.5 - xy[1])
    k = int(np.argmin(d))
    if d[k] > reach:
        return None
    return float(ii[k] + 0.5), float(jj[k] + 0.5)
