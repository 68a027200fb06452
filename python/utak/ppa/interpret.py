"""Interpreting what is believed (IV.4.2.2-IV.4.2.3): the floor's containing rectangle from
its restrictions, verge and isolated objects, and which object is which from one impression
to the next (with the double-take of figure IV.5).

Decisions the thesis leaves open, written down here:

- The floor's rectangle has one restriction per side. ``INTERIOR``: the seen floorspace ends
  there against something occupied, so the side is there. ``EXTERIOR``: the floorspace runs
  into squares not yet seen, so the side is at or beyond it; it is then put 36 squares (the
  default room) from an interior opposite side, or kept where it was.
- Occupied squares outside the rectangle are verge; occupied squares inside it are isolated
  objects (an object against a side stays an object, as object3 of figure IV.2 does).
- An object keeps its name while its squares overlap the squares it had most; a region made
  of squares that were verge becomes an object by a double-take, and an object whose squares
  fall outside the grown rectangle becomes verge.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from utak._core import find_regions_core
from utak.ppa.tree import Border, Node, Rect, Segment, shape_word

DEFAULT_SIDE = 36
SIDES = ("north", "east", "south", "west")

Bools = npt.NDArray[np.bool_]


@dataclass
class Grids:
    """The model's squares over ``rect``: ``belief`` (unseen squares by hypothesis),
    ``confidence``, ``seen`` and ``evidence`` (graylevel, field side), indexed ``[j, i]``."""

    rect: Rect
    belief: Bools
    confidence: npt.NDArray[np.float32]
    seen: Bools
    evidence: npt.NDArray[np.uint8]

    @property
    def origin(self) -> tuple[int, int]:
        return self.rect[0], self.rect[1]


def floor_rectangle(g: Grids, previous: Rect) -> tuple[Rect, dict[str, tuple[int, str]]]:
    """The floor's containing rectangle and its restrictions ``side -> (value, type)``.

    >>> seen = np.ones((5, 5), bool)
    >>> belief = np.ones((5, 5), bool); belief[1:4, 1:4] = False
    >>> g = Grids((0, 0, 5, 5), belief, np.ones((5, 5), np.float32), seen, np.zeros((5, 5, 2), np.uint8))
    >>> floor_rectangle(g, (-18, -18, 18, 18))[0]
    (1, 1, 4, 4)
    """
    free = g.seen & ~g.belief
    if not free.any():
        return previous, {}
    ox, oy = g.origin
    cols = np.flatnonzero(free.any(axis=0))
    rows = np.flatnonzero(free.any(axis=1))
    c0, c1, r0, r1 = int(cols[0]), int(cols[-1]), int(rows[0]), int(rows[-1])
    unseen = ~g.seen

    def open_at(line: Bools, beyond: Bools | None) -> bool:
        return bool((line & (True if beyond is None else beyond)).any())

    h, w = free.shape
    west = open_at(free[:, c0], unseen[:, c0 - 1] if c0 > 0 else None)
    east = open_at(free[:, c1], unseen[:, c1 + 1] if c1 + 1 < w else None)
    south = open_at(free[r0, :], unseen[r0 - 1, :] if r0 > 0 else None)
    north = open_at(free[r1, :], unseen[r1 + 1, :] if r1 + 1 < h else None)
    i0, i1, j0, j1 = ox + c0, ox + c1 + 1, oy + r0, oy + r1 + 1

    def axis(lo: int, hi: int, lo_open: bool, hi_open: bool, plo: int, phi: int) -> tuple[int, int]:
        if lo_open and hi_open:
            return min(lo, plo), max(hi, phi)
        if lo_open:
            return min(lo, hi - DEFAULT_SIDE), hi
        if hi_open:
            return lo, max(hi, lo + DEFAULT_SIDE)
        return lo, hi

    a, c = axis(i0, i1, west, east, previous[0], previous[2])
    b, d = axis(j0, j1, south, north, previous[1], previous[3])
    kind = {True: "EXTERIOR", False: "INTERIOR"}
    restrictions = {"north": (j1, kind[north]), "east": (i1, kind[east]), "south": (j0, kind[south]), "west": (i0, kind[west])}
    return (a, b, c, d), restrictions


def side_moves(old: Rect, new: Rect) -> list[str]:
    """How the floor's sides moved, in the thesis's words.

    >>> side_moves((0, 0, 36, 36), (0, 0, 38, 40))
    ['the north verge moved out by 4 units', 'the east verge moved out by 2 units']
    """
    out = []
    for side, before, after, sign in (("north", old[3], new[3], 1), ("east", old[2], new[2], 1), ("south", old[1], new[1], -1), ("west", old[0], new[0], -1)):
        d = (after - before) * sign
        if d:
            out.append(f"the {side} verge moved {'out' if d > 0 else 'in'} by {abs(d)} unit{'s' if abs(d) != 1 else ''}")
    return out


def classes(g: Grids, inside: Bools | None = None) -> npt.NDArray[np.uint8]:
    """Region classes for the core's ``find_regions_core``: 0 free, 1 occupied, 2 unseen;
    with ``inside``, occupied squares outside it are left out (2)."""
    cls = np.full(g.belief.shape, 2, np.uint8)
    cls[g.seen & ~g.belief] = 0
    full = g.seen & g.belief
    cls[full if inside is None else full & inside] = 1
    return cls


def borders(region: tuple) -> list[Border]:  # type: ignore[type-arg]
    """Segment-circuits of one region from the core's answer."""
    out = []
    for turns, resegs, segs in region[5]:
        out.append(
            Border(
                tuple(Segment((x1, y1), (x2, y2), d, n, "EXTERIOR" if ext else "INTERIOR", tuple(tuple(e) for e in ev)) for x1, y1, x2, y2, d, n, ext, ev in segs),
                turns,
                resegs,
            )
        )
    return out


def rect_mask(g: Grids, r: Rect) -> Bools:
    """Which squares of the grids lie in rectangle ``r``."""
    h, w = g.belief.shape
    ii = np.arange(w) + g.rect[0]
    jj = np.arange(h) + g.rect[1]
    return ((jj >= r[1]) & (jj < r[3]))[:, None] & ((ii >= r[0]) & (ii < r[2]))[None, :]


class Interpreter:
    """Keeps the objects' identities and the verge across impressions."""

    def __init__(self) -> None:
        self.believed: dict[str, Node] = {}
        self.count = 0
        self._ids: npt.NDArray[np.int64] | None = None
        self._ids_rect: Rect = (0, 0, 0, 0)
        self._verge: Bools | None = None
        self._names: list[str] = []

    def _aligned(self, a: npt.NDArray, src: Rect, dst: Rect, fill: object) -> npt.NDArray:  # type: ignore[type-arg]
        out = np.full((dst[3] - dst[1], dst[2] - dst[0]), fill, dtype=a.dtype)
        x0, y0 = max(src[0], dst[0]), max(src[1], dst[1])
        x1, y1 = min(src[2], dst[2]), min(src[3], dst[3])
        if x0 < x1 and y0 < y1:
            out[y0 - dst[1] : y1 - dst[1], x0 - dst[0] : x1 - dst[0]] = a[y0 - src[1] : y1 - src[1], x0 - src[0] : x1 - src[0]]
        return out

    def update(self, g: Grids, floor: Rect, stamp: int) -> list[str]:
        """Re-interpret the objects; returns the events in the thesis's words."""
        events: list[str] = []
        inside = rect_mask(g, floor)
        labels, regions = find_regions_core(classes(g, inside), g.evidence, g.origin)
        full_regions = [r for r in regions if r[1]]
        prev_ids = self._aligned(self._ids, self._ids_rect, g.rect, -1) if self._ids is not None else np.full(labels.shape, -1)
        prev_verge = self._aligned(self._verge, self._ids_rect, g.rect, False) if self._verge is not None else np.zeros(labels.shape, bool)
        verge_now = g.seen & g.belief & ~inside
        # overlaps between new regions and old objects
        n_old = len(self._names)
        pairs: dict[tuple[int, int], int] = {}
        if full_regions and n_old:
            m = (labels >= 0) & (prev_ids >= 0)
            codes = labels[m].astype(np.int64) * (n_old + 1) + prev_ids[m]
            if codes.size:
                u, c = np.unique(codes, return_counts=True)
                pairs = {(int(k // (n_old + 1)), int(k % (n_old + 1))): int(n) for k, n in zip(u, c)}
        full_ids = {r[0] for r in full_regions}
        taken_new: dict[int, str] = {}
        taken_old: set[int] = set()
        for (new, prev), _ in sorted(pairs.items(), key=lambda kv: (-kv[1], kv[0])):
            if new in full_ids and new not in taken_new and prev not in taken_old:
                taken_new[new] = self._names[prev]
                taken_old.add(prev)
        objects: dict[str, Node] = {}
        ids = np.full(labels.shape, -1, np.int64)
        names: list[str] = []
        for r in full_regions:
            rid = r[0]
            mask = labels == rid
            jj, ii = np.nonzero(mask)
            squares = frozenset(zip((ii + g.rect[0]).tolist(), (jj + g.rect[1]).tolist()))
            found = taken_new.get(rid)
            old = self.believed.get(found) if found else None
            if found is None:
                self.count += 1
                found = f"object{self.count}"
                if prev_verge[mask].mean() > 0.5:
                    events.append(f"double-take: what was taken for verge is an isolated object, {found}")
                else:
                    events.append(f"{found} added")
            name: str = found
            shape = shape_word(squares)
            if old is not None and old.squares != squares:
                what = "changed shape" if len(old.squares) != len(squares) or shape != old.shape else "moved"
                extra = f": no longer {old.shape}" if old.shape == "square" and shape != "square" else ""
                events.append(f"{name} {what}{extra}")
            against = tuple(s for s, hit in zip(SIDES, _against(r[3], floor)) if hit)
            node = Node(
                name,
                r[3],
                borders(r),
                squares,
                shape,
                float(g.confidence[mask].mean()),
                old.first_seen if old else stamp,
                against,
            )
            objects[name] = node
            ids[mask] = len(names)
            names.append(name)
        for k, gone in enumerate(self._names):
            if gone not in objects:
                was = prev_ids == k
                if was.any() and verge_now[was].mean() > 0.5:
                    events.append(f"double-take: {gone} is part of the verge")
                else:
                    events.append(f"{gone} is no longer seen as an object")
        self.believed = objects
        self._ids, self._ids_rect, self._names = ids, g.rect, names
        self._verge = verge_now
        return events


def _against(r: Rect, floor: Rect) -> tuple[bool, bool, bool, bool]:
    return (r[3] == floor[3], r[2] == floor[2], r[1] == floor[1], r[0] == floor[0])
