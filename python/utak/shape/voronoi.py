"""Nearest-neighbourhood (Voronoi) regions of a point set (thesis V.4.4)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from utak import _core
from utak.shape._check import points, positive


@dataclass(frozen=True)
class Regions:
    """``owner`` (H, W): the point nearest each cell; ``boundary`` (H, W): cells on the
    skeleton (a 4-neighbour has another owner); ``adjacent``: pairs of points whose regions
    meet."""

    owner: npt.NDArray[np.uint32]
    boundary: npt.NDArray[np.bool_]
    adjacent: list[tuple[int, int]]


def voronoi(pts: Any, bounds: tuple[float, float, float, float], resolution: float = 1.0) -> Regions:
    """The nearest-neighbourhood regions of points, from the skeleton of the space around them.

    Parameters
    ----------
    pts : (n, 2) array_like
        The points; no two on one cell.
    bounds : (x0, y0, x1, y1)
        The window.
    resolution : float, optional
        Cells per world unit.

    Returns
    -------
    Regions

    Notes
    -----
    Each point is projected onto its cell and every cell takes the point whose cell centre is
    nearest (exact Euclidean contacts); the lemma of V.4.4 says the skeleton of the space
    around the points is the boundaries of these regions.

    References
    ----------
    Rowat (1979), V.4.4 "Finding nearest neighbourhood regions"; Green and Sibson (1978).

    Examples
    --------
    >>> r = voronoi([(2.5, 2.5), (7.5, 2.5)], bounds=(0, 0, 10, 5))
    >>> r.owner[0, 0], r.owner[0, 9], r.adjacent
    (np.uint32(0), np.uint32(1), [(0, 1)])
    """
    p = points(pts, "points")
    try:
        x0, y0, x1, y1 = (float(b) for b in bounds)
    except (TypeError, ValueError) as e:
        raise ValueError(f"bounds: expected (x0, y0, x1, y1), got {bounds!r}") from e
    owner, boundary, adjacent = _core.shape_voronoi(p, (x0, y0, x1, y1), positive(resolution, "resolution"))
    return Regions(owner, boundary, adjacent)
