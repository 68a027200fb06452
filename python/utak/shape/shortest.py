"""The shortest distance between two shapes (thesis V.4.3)."""

from __future__ import annotations

from typing import Any, NamedTuple

from utak import _core
from utak.shape._check import points, positive


class Gap(NamedTuple):
    """A shortest line: ends ``a`` on the first shape and ``b`` on the second, its
    ``distance``, and the skeleton's ``digital`` estimate."""

    a: tuple[float, float]
    b: tuple[float, float]
    distance: float
    digital: float


def shortest_distance(a: Any, b: Any, resolution: float = 4.0) -> Gap:
    """A shortest straight line between two polygons.

    Parameters
    ----------
    a, b : (n, 2) array_like
        Simple polygons.
    resolution : float, optional
        Cells per world unit of the screen the skeleton is built on.

    Returns
    -------
    Gap

    Notes
    -----
    The inter-shape edges of the skeleton of the space around the shapes (cells whose
    neighbouring contacts lie one on each shape) are scanned for the least quench; its two
    contacts give the digital answer, refined exactly on the Cartesian edges near them.

    References
    ----------
    Rowat (1979), V.4.3 "Finding the shortest distance between two shapes".

    Examples
    --------
    >>> g = shortest_distance([(0, 0), (2, 0), (2, 2), (0, 2)], [(5, 1), (7, 1), (7, 3), (5, 3)])
    >>> g.distance, g.a, g.b
    (3.0, (2.0, 1.0), (5.0, 1.0))
    """
    pa, pb = points(a, "first shape", 3), points(b, "second shape", 3)
    ax, ay, bx, by, d, dig = _core.shape_shortest_distance(pa, pb, positive(resolution, "resolution"))
    return Gap((ax, ay), (bx, by), d, dig)
