"""Seeded random worlds for each task family of SPEC §8, with the task to set in them.

:func:`task_scene` builds, from a family name (:data:`utak.tasks.FAMILIES`) and a seed, a
world and a task sentence: a room from :func:`utak.scenes.rooms` (40-56 squares, fixed
clutter, a dividing wall with a doorway for the next-room families), the object the task names
(no clutter object of its shape) placed at least :data:`AWAY` squares from Utak (so that only the coarse periphery of his retina
glimpses it at first) with two free squares round it, and Utak where ``rooms`` put him. The
doorway is at least as wide as the object needs (:data:`DOOR_FOR`). "Push the brick around the
corner" gets a corridor that turns (as world 6), turned by one of the eight symmetries.

The same family and seed always give the same world and sentence.

>>> w, task = task_scene("push-corner", 4)
>>> task.startswith("Push the square into the")
True
>>> [o.name for o in w.objects if o.movable]
['square']
>>> task_scene("push-around-corner", 1)[1]
'Push the brick around the corner'
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from utak import _core
from utak.scenes import _dihedral, rooms
from utak.tasks import FAMILIES
from utak.world import FORMAT, World

#: Least distance from Utak's start to the object's centre.
AWAY = 12.0
#: Least doorway width for each object pushed through one.
DOOR_FOR = {"square": 6, "brick": 4, "L": 4}
_CORNERS = ("north-east", "north-west", "south-east", "south-west")
_SHAPES = {
    "square": [[0, 0], [4, 0], [4, 4], [0, 4]],
    "brick": [[0, 0], [6, 0], [6, 2], [0, 2]],
    "L": [[0, 0], [6, 0], [6, 2], [2, 2], [2, 7], [0, 7]],
}
_OBJECT = {
    "go-object": "square", "go-round-return": "square", "go-round-corner": "square", "push-corner": "square",
    "push-room": "square", "push-door": "brick", "push-around-corner": "brick", "push-l-room": "L",
}  # fmt: skip
_DOOR = {"go-room", "push-room", "push-door", "push-l-room"}


def task_scene(family: str, seed: int) -> tuple[World, str]:
    """A world for ``family`` and the task sentence to set in it (see the module docs)."""
    if family not in FAMILIES:
        raise ValueError(f"family {family!r}: expected one of {', '.join(FAMILIES)}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed {seed!r}: must be a non-negative integer")
    r = np.random.default_rng(np.random.SeedSequence([int(seed), list(FAMILIES).index(family)]))
    if family == "push-around-corner":
        return _corridor(r, int(seed)), FAMILIES[family]
    shape = _OBJECT.get(family)
    for attempt in range(200):
        sub = int(r.integers(2**31))
        w = rooms(sub, door=family in _DOOR, clutter=int(r.integers(1, 5)), movable="none")
        if family in _DOOR and shape is not None and _door_width(w) < DOOR_FOR[shape]:
            continue
        if shape is not None:
            if _lookalike(w, shape):
                continue
            placed = _with_object(w, shape, r)
            if placed is None:
                continue
            w = placed
        return w, _sentence(family, r)
    raise RuntimeError(f"task_scene: no world for {family!r} seed {seed} in 200 tries")  # pragma: no cover


def _sentence(family: str, r: np.random.Generator) -> str:
    corner = _CORNERS[int(r.integers(4))]
    hand = ["", " keeping it on your right", " keeping it on your left"][int(r.integers(3))]
    return {
        "go-corner": f"Go to the {corner} corner",
        "go-round-return": f"Go round the square{hand} and return",
        "go-round-corner": f"Go round the square object to the {corner} corner",
        "push-corner": f"Push the square into the {corner} corner",
    }.get(family, FAMILIES[family])


def _lookalike(w: World, shape: str) -> bool:
    """Whether some clutter object has the shape word the task's object has (the task would
    then name two things)."""
    from utak.ppa.tree import shape_word
    from utak.tabletop import Tabletop

    word = {"square": "square", "brick": "rectangle", "L": "L"}[shape]
    t = Tabletop(w)
    return any(shape_word(frozenset(o.squares)) == word for o in t.objects.values() if not o.name.startswith("wall"))


def _door_width(w: World) -> int:
    import re

    m = re.search(r"(\d+)-wide doorway", w.description or "")
    return int(m.group(1)) if m else 0


def _table(d: dict[str, Any]) -> np.ndarray:
    objs = [(o["name"], o["colour"], o["movable"], [tuple(p) for p in o["polygon"]]) for o in d["objects"]]
    t = _core.Tabletop(tuple(d["size"]), [tuple(p) for p in d["verge"]], objs, tuple(d["utak"]["position"]), 0.0)
    return (t.table != ord(".")) & (t.table != ord("*"))


def _with_object(w: World, shape: str, r: np.random.Generator) -> World | None:
    """``w`` with the named object placed where it keeps two free squares round it, away from
    Utak; None if it finds no place."""
    d = w.to_dict()
    occ = _table(d)
    poly = np.asarray(_SHAPES[shape], float)
    if shape == "L" or shape == "brick":
        poly = _dihedral(r, poly)
        poly = poly - poly.min(0)
    ext = poly.max(0).astype(int)
    h, wd = occ.shape
    ux, uy = d["utak"]["position"]
    spots = []
    s = np.zeros((h + 1, wd + 1), np.int64)
    s[1:, 1:] = np.cumsum(np.cumsum(occ, 0), 1)
    bw, bh = ext[0] + 4, ext[1] + 4
    n = s[bh:, bw:] - s[:-bh, bw:] - s[bh:, :-bw] + s[:-bh, :-bw]
    jj, ii = np.nonzero(n == 0)
    for i, j in zip(ii, jj):
        cx, cy = i + 2 + ext[0] / 2, j + 2 + ext[1] / 2
        if math.hypot(cx - ux, cy - uy) >= AWAY and not (i <= ux < i + bw and j <= uy < j + bh):
            spots.append((int(i) + 2, int(j) + 2))
    if not spots:
        return None
    at = spots[int(r.integers(len(spots)))]
    d["objects"].append({"name": shape, "colour": "S", "movable": True, "polygon": (poly + list(at)).tolist()})
    d["description"] = (d.get("description") or "") + f" The {shape} is at {at}."
    return World.from_dict(d)


def _corridor(r: np.random.Generator, seed: int) -> World:
    """A corridor that runs east and turns north, a brick in it, Utak behind the brick."""
    size = int(r.integers(40, 57))
    c = int(r.integers(6, 9))  # from verge to verge: c - 1 free squares across
    y0 = int(r.integers(2, size // 3))
    x1 = int(r.integers(size - 12, size - 2))
    y1 = int(r.integers(size - 10, size - 1))
    verge = np.array([[0.5, y0 + 0.5], [x1 + 0.5, y0 + 0.5], [x1 + 0.5, y1 + 0.5], [x1 - c + 0.5, y1 + 0.5], [x1 - c + 0.5, y0 + c + 0.5], [0.5, y0 + c + 0.5]])
    bx = int(r.integers(10, max(x1 - c - 14, 11)))
    brick = np.array([[bx, y0 + 2], [bx + 6, y0 + 2], [bx + 6, y0 + 4], [bx, y0 + 4]], float)
    utak = np.array([bx - 2.5 - float(r.integers(0, max(bx - 5, 1))), y0 + 3.5])
    utak[0] = max(utak[0], 2.5)
    k = _dihedral(r, np.array([[1.0, 0.0], [0.0, 1.0]]))  # the symmetry as images of the axes

    def tf(p: np.ndarray) -> np.ndarray:
        q = p - size / 2
        q = q[:, :1] * k[0] + q[:, 1:2] * k[1]
        return q + size / 2

    v = tf(verge)
    if _area(v) < 0:
        v = v[::-1]
    b = tf(brick)
    if _area(b) < 0:
        b = b[::-1]
    u = tf(utak[None, :])[0]
    d = {
        "format": FORMAT,
        "name": f"corridor seed={seed}",
        "size": [size, size],
        "description": f"A corridor {c} squares wide that turns, a 6x2 brick in it ({size} x {size}).",
        "verge": v.tolist(),
        "objects": [{"name": "brick", "colour": "R", "movable": True, "polygon": b.tolist()}],
        "utak": {"position": u.tolist(), "heading": 0.0},
    }
    return World.from_dict(d)


def _area(p: np.ndarray) -> float:
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))
