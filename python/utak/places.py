"""Places that tasks speak of, defined on an occupancy grid (SPEC §8).

One definition serves both sides of the body rule: :mod:`utak.tasks` judges a task on the true
TABLE, and :class:`utak.ppa.Controller` resolves the same words on Utak's world model, so
"the north-east corner" means the same square to both.

- A *room* is free space cut at its doorways: openings at most ``DOOR_MAX`` squares wide
  (``utak_ppa::rooms``; every free square belongs to the nearest room's heart).
- A *corner* in a compass direction ``(sx, sy)`` is the square of the free space Utak stands
  in (all he can reach, doorways included) farthest that way (largest ``sx * i + sy * j``,
  ties to the first in row order); a *side* (``north`` ...) is its row or column farthest
  that way. (Rooms would split a room that clutter nearly cuts; the floor does not.)
- *Round*: a path goes round a point when the path, closed by the straight segment from its end
  back to its start, has a non-zero winding number about the point (negative: clockwise, the
  point on Utak's right).
- *Around the corner*: out of the line of sight (:func:`visible`).

Grids are numpy arrays indexed ``[j, i]`` with ``True`` where occupied.

>>> import numpy as np
>>> occ = np.zeros((20, 41), bool); occ[:, 20] = True; occ[8:12, 20] = False
>>> labels, n = rooms(occ)
>>> n, bool(labels[10, 2] != labels[10, 38])
(2, True)
>>> floor, _ = components(occ)
>>> corner_square(floor, int(floor[10, 2]), (1, 1)), corner_square(labels, int(labels[10, 2]), (1, 1))
((40, 19), (19, 19))
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import numpy.typing as npt

from utak import _core

#: The widest opening that still separates two rooms, and the least heart a room must have.
DOOR_MAX = 8
MIN_CORE = 64
#: How near (squares, each axis) Utak or an object must come to a corner or side.
NEAR = 2

COMPASS: dict[str, tuple[int, int]] = {
    "north": (0, 1), "south": (0, -1), "east": (1, 0), "west": (-1, 0),
    "north-east": (1, 1), "north-west": (-1, 1), "south-east": (1, -1), "south-west": (-1, -1),
}  # fmt: skip

Grid = npt.NDArray[np.bool_]


def rooms(occupied: Grid) -> tuple[npt.NDArray[np.int32], int]:
    """``(labels, count)``: each free square's room (-1 for occupied or in no room)."""
    return _core.rooms_core(np.ascontiguousarray(occupied, dtype=bool), DOOR_MAX, MIN_CORE)


def components(occupied: Grid) -> tuple[npt.NDArray[np.int32], int]:
    """``(labels, count)``: the 4-connected components of free space (rooms with no doorway
    too narrow to cut)."""
    return _core.rooms_core(np.ascontiguousarray(occupied, dtype=bool), 0, 1)


def corner_square(labels: npt.NDArray[np.int32], room: int, sense: tuple[int, int]) -> tuple[int, int] | None:
    """The room's square farthest in direction ``sense`` (a corner or, with one zero, a side)."""
    jj, ii = np.nonzero(labels == room)
    if ii.size == 0:
        return None
    score = sense[0] * ii + sense[1] * jj
    k = int(np.argmax(score))
    return int(ii[k]), int(jj[k])


def near_place(square: tuple[int, int], place: tuple[int, int], sense: tuple[int, int], near: int = NEAR) -> bool:
    """Whether ``square`` is at the corner (or side) ``place`` faces: within ``near`` of it
    along each axis the sense names (a side names one axis)."""
    for axis in (0, 1):
        if sense[axis] != 0 and sense[axis] * (place[axis] - square[axis]) > near:
            return False
    if sense[0] != 0 and sense[1] != 0:
        return abs(place[0] - square[0]) <= near and abs(place[1] - square[1]) <= near
    return True


def winding(path: Any, point: tuple[float, float]) -> int:
    """Winding number about ``point`` of ``path`` (``(n, 2)``) closed by the segment from its
    last point back to its first: positive anticlockwise, negative clockwise.

    >>> winding([(0, 0), (2, 0), (2, 2), (0, 2)], (1, 1))
    1
    >>> winding([(0, 0), (0, 2), (2, 2), (2, 0)], (1, 1))
    -1
    """
    p = np.asarray(path, dtype=float)
    if p.ndim != 2 or p.shape[0] < 2:
        return 0
    d = p - np.asarray(point, dtype=float)
    a = np.arctan2(d[:, 1], d[:, 0])
    steps = np.diff(np.concatenate([a, a[:1]]))
    steps = (steps + math.pi) % (2 * math.pi) - math.pi
    return int(round(float(steps.sum()) / (2 * math.pi)))


def visible(occupied: Grid, point: tuple[float, float]) -> Grid:
    """Which squares the straight line from ``point`` (grid coordinates) reaches unobstructed."""
    return _core.visible_core(np.ascontiguousarray(occupied, dtype=bool), (float(point[0]), float(point[1])))


def sense_of(word: str) -> tuple[int, int]:
    """``(sx, sy)`` of a compass word in :data:`COMPASS`."""
    return COMPASS[word]
