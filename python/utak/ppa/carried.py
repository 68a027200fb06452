"""The object Utak moves, followed by what his actions answered (dead reckoning).

While he holds an object its evidence is withdrawn (it moves with him), and once he lets go it
may touch a wall, so that the eye sees one region where there are two. Utak knows what he did,
though: a push translated the object by the achieved amount, a turn rotated it about him. A
:class:`Carried` keeps the object's polygon in Utak's frame through those motions, so SPLAN
can still name it, and can hand SHAPE its polygon, when perception cannot yet separate it.

>>> c = Carried("object1", [(2, 0), (4, 0), (4, 2), (2, 2)])
>>> c.pushed(1.0, 0.0)                  # one square north
>>> sorted(c.squares())
[(2, 1), (2, 2), (3, 1), (3, 2)]
>>> c.turned(3.141592653589793 / 2, (1.0, 1.0))   # a quarter turn clockwise about (1, 1)
>>> c.polygon.round(6).tolist()
[[1.0, 0.0], [1.0, -2.0], [3.0, -2.0], [3.0, 0.0]]
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import numpy.typing as npt


class Carried:
    """An object's polygon (frame coordinates) and the name perception last gave it."""

    def __init__(self, name: str, polygon: Any) -> None:
        self.name = name
        self.polygon: npt.NDArray[np.float64] = np.asarray(polygon, float).reshape(-1, 2)

    def pushed(self, distance: float, direction: float) -> None:
        """Translate by ``distance`` along ``direction`` (radians clockwise from north)."""
        self.polygon = self.polygon + distance * np.array([math.sin(direction), math.cos(direction)])

    def turned(self, angle: float, pivot: tuple[float, float]) -> None:
        """Rotate clockwise by ``angle`` radians about ``pivot``."""
        c, s = math.cos(angle), math.sin(angle)
        d = self.polygon - np.asarray(pivot, float)
        self.polygon = np.asarray(pivot, float) + np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]])

    def squares(self) -> set[tuple[int, int]]:
        """The squares whose open interior the polygon meets: those with a sample of the
        polygon's inside (every 1/8 of a square) or a point of an edge off the grid lines."""
        lo = np.floor(self.polygon.min(0)).astype(int)
        hi = np.ceil(self.polygon.max(0)).astype(int)
        xs = lo[0] + (np.arange((hi[0] - lo[0]) * 8) + 0.5) / 8
        ys = lo[1] + (np.arange((hi[1] - lo[1]) * 8) + 0.5) / 8
        gx, gy = (a.ravel() for a in np.meshgrid(xs, ys))
        inside = _inside(self.polygon, gx, gy)
        px, py = gx[inside], gy[inside]
        a, b = self.polygon, np.roll(self.polygon, -1, axis=0)
        t = np.linspace(0.0, 1.0, 201)[:, None, None]
        e = (a + t * (b - a)).reshape(-1, 2)
        off = (np.abs(e - np.round(e)) > 1e-9).all(1)
        px, py = np.concatenate([px, e[off, 0]]), np.concatenate([py, e[off, 1]])
        return set(zip(np.floor(px).astype(int).tolist(), np.floor(py).astype(int).tolist()))


def _inside(poly: npt.NDArray[np.float64], x: npt.NDArray[np.float64], y: npt.NDArray[np.float64]) -> npt.NDArray[np.bool_]:
    """Even-odd point-in-polygon, vectorised over the points."""
    out = np.zeros(x.shape, bool)
    for (x1, y1), (x2, y2) in zip(poly, np.roll(poly, -1, axis=0)):
        if y1 == y2:
            continue
        cross = ((y1 > y) != (y2 > y)) & (x < x1 + (y - y1) * (x2 - x1) / (y2 - y1))
        out ^= cross
    return out
