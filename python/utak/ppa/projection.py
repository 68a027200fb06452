"""The world model projected onto a screen for SHAPE (IV.4.5): what SPLAN plans on.

A :class:`Projection` is one snapshot of the world model's belief over its rectangle, in
*grid coordinates*: square ``(i, j)`` of the arrays covers ``[i, i+1] x [j, j+1]`` and is the
frame square ``(i + i0, j + j0)`` (``origin = (i0, j0)``). From it come a SHAPE
:class:`~utak.shape.Screen` (believed-occupied squares as rectangles, one per run of a row)
and the believed world as a TABLETOP state for :func:`~utak.shape.plan_move` (built from the
belief alone), with the object to move as the one movable polygon.

>>> import numpy as np
>>> occ = np.zeros((6, 8), bool); occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
>>> occ[2:4, 3:5] = True
>>> p = Projection(occ, np.ones((6, 8), np.float32), (0, 0), (1.5, 1.5), {})
>>> sorted(p.runs())[:2]
[((0, 0), (8, 1)), ((0, 1), (1, 2))]
>>> p.screen().size
(8, 6)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from utak.ppa.tree import Node


@dataclass
class Projection:
    """Belief (``occupied``), ``confidence``, ``origin`` of the grid in Utak's frame, Utak's
    believed position ``utak`` in grid coordinates, the ``believed`` objects by name, and
    ``polygons`` (frame coordinates) for objects known better by what Utak did to them than
    by their boundary (:mod:`utak.ppa.carried`)."""

    occupied: npt.NDArray[np.bool_]
    confidence: npt.NDArray[np.float32]
    origin: tuple[int, int]
    utak: tuple[float, float]
    believed: dict[str, Node]
    polygons: dict[str, Any] = field(default_factory=dict)
    _screen: Any = field(default=None, repr=False)

    @classmethod
    def of(cls, model: Any) -> Projection:
        """Project a :class:`~utak.ppa.WorldModel` as it is now."""
        g = model.grids()
        x, y = model.believed_position
        o = g.origin
        believed = {k: v for k, v in model.nodes.items() if k != "$floor"}
        return cls(g.belief.copy(), g.confidence, o, (x - o[0], y - o[1]), believed)

    @property
    def size(self) -> tuple[int, int]:
        """``(W, H)`` in squares."""
        return self.occupied.shape[1], self.occupied.shape[0]

    def to_grid(self, frame_square: tuple[int, int]) -> tuple[int, int]:
        """A frame square's grid square."""
        return frame_square[0] - self.origin[0], frame_square[1] - self.origin[1]

    def squares_of(self, name: str) -> list[tuple[int, int]]:
        """A believed object's squares, in grid coordinates, sorted."""
        return sorted(self.to_grid(s) for s in self.believed[name].squares)

    def square(self, xy: tuple[float, float]) -> tuple[int, int]:
        """The grid square holding a grid point."""
        return int(np.floor(xy[0])), int(np.floor(xy[1]))

    def inside(self, ij: tuple[int, int]) -> bool:
        """Whether a grid square lies on the grid."""
        return 0 <= ij[0] < self.size[0] and 0 <= ij[1] < self.size[1]

    def free(self, ij: tuple[int, int]) -> bool:
        """Whether a grid square is believed free (off the grid is not)."""
        return self.inside(ij) and not bool(self.occupied[ij[1], ij[0]])

    def carry(self, name: str, polygon: Any, squares: set[tuple[int, int]], shape: str) -> None:
        """Put an object where dead reckoning says it is: ``squares`` (frame) believed
        occupied and named ``name``, taken from whatever other object held them."""
        from dataclasses import replace

        for k, node in list(self.believed.items()):
            if k != name and node.squares & squares:
                self.believed[k] = replace(node, squares=node.squares - squares)
        sq = frozenset(squares)
        xs, ys = [s[0] for s in sq], [s[1] for s in sq]
        self.believed[name] = Node(name, (min(xs), min(ys), max(xs) + 1, max(ys) + 1), [], sq, shape, 1.0)
        self.polygons[name] = polygon
        self.believe_occupied(sq)

    def believe_occupied(self, squares: Any) -> None:
        """Believe these frame squares occupied (all but Utak's own square)."""
        here = self.square(self.utak)
        for q in squares:
            g = self.to_grid(q)
            if self.inside(g) and g != here:
                self.occupied[g[1], g[0]] = True
                self._screen = None

    def runs(self, occupied: npt.NDArray[np.bool_] | None = None) -> list[tuple[tuple[int, int], tuple[int, int]]]:
        """Occupied squares as row runs ``((i0, j), (i1, j + 1))``, corners of rectangles."""
        occ = self.occupied if occupied is None else occupied
        pad = np.zeros((occ.shape[0], occ.shape[1] + 2), np.int8)
        pad[:, 1:-1] = occ
        d = np.diff(pad, axis=1)
        js, starts = np.nonzero(d == 1)
        _, ends = np.nonzero(d == -1)
        return [((int(a), int(j)), (int(b), int(j) + 1)) for j, a, b in zip(js, starts, ends)]

    def screen(self) -> Any:
        """A SHAPE screen of the belief (cached)."""
        from utak.shape import Screen

        if self._screen is None:
            polys = {f"r{k}": _rect(a, b) for k, (a, b) in enumerate(self.runs())}
            w, h = self.size
            self._screen = Screen.from_polygons(polys, bounds=(0, 0, w, h))
        return self._screen

    def tabletop(self, movable: str) -> Any:
        """A believed TABLETOP: the grid's edge as verge, every believed-occupied square fixed
        except those of ``movable``, which is a movable polygon (its outer boundary)."""
        from utak.tabletop import Tabletop
        from utak.world import FORMAT, World

        w, h = self.size
        occ = self.occupied.copy()
        for i, j in self.squares_of(movable):
            occ[j, i] = False
        occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = False  # the verge covers them
        node = self.believed[movable]
        if movable in self.polygons:
            poly = (self.polygons[movable] - self.origin).tolist()
        else:
            poly = [[x - self.origin[0], y - self.origin[1]] for x, y in outline(node)]
        if _area(poly) < 0:
            poly = poly[::-1]
        objects = [{"name": f"r{k}", "colour": "W", "movable": False, "polygon": _rect(a, b)} for k, (a, b) in enumerate(self.runs(occ))]
        objects.append({"name": movable, "colour": "A", "movable": True, "polygon": poly})
        d = {
            "format": FORMAT,
            "name": "believed",
            "size": [w, h],
            "verge": [[0.5, 0.5], [w - 0.5, 0.5], [w - 0.5, h - 0.5], [0.5, h - 0.5]],
            "objects": objects,
            "utak": {"position": list(self.utak), "heading": 0.0},
        }
        return Tabletop(World.from_dict(d))


def outline(node: Node) -> list[list[int]]:
    """A believed object's outer boundary as a polygon (frame coordinates)."""
    outer = node.borders[0].segments if node.borders else ()
    return [[s.pt1[0], s.pt1[1]] for s in outer]


def _rect(a: tuple[int, int], b: tuple[int, int]) -> list[list[float]]:
    return [[a[0], a[1]], [b[0], a[1]], [b[0], b[1]], [a[0], b[1]]]


def _area(poly: list[list[int]]) -> float:
    return 0.5 * sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(poly, poly[1:] + poly[:1]))
