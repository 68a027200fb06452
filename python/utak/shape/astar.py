"""The A* baseline on the screen's 8-connected network (thesis V.1, figure V.2)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from utak.shape._check import point
from utak.shape.screen import Screen


@dataclass(frozen=True)
class AStarResult:
    """The answer of :func:`astar`: ``cells`` (n, 2) or None, ``length`` (world units),
    ``expanded`` (nodes expanded) and ``order`` (the expanded cells in order, when recorded)."""

    cells: npt.NDArray[np.int64] | None
    length: float
    expanded: int
    order: npt.NDArray[np.int64]


def astar(
    screen: Screen, start: tuple[float, float], goal: tuple[float, float], heuristic: str = "octile", record: bool = False
) -> AStarResult:
    """Shortest path on the 8-connected network of free cells by A*.

    Parameters
    ----------
    screen : Screen
        The network: free cells, edges of length 1 and sqrt(2) (a diagonal needs one free
        cell beside it).
    start, goal : (float, float)
        World points; their cells are the network's S and D.
    heuristic : {"octile", "euclidean"}, optional
        ``h``: the thesis uses the Euclidean distance; octile is tighter.
    record : bool, optional
        Keep the expanded cells in order (to draw the bucket of figure V.2).

    Returns
    -------
    AStarResult
        ``length`` inf and ``cells`` None when the network does not join the two cells.

    Raises
    ------
    ValueError
        A start or goal that is not finite, outside the window or inside an obstacle (as
        :func:`utak.shape.find_path` and :func:`utak.shape.exact_path`).

    References
    ----------
    Rowat (1979), V.1 and figure V.2 "the bucket phenomenon"; Hart, Nilsson and Raphael (1968).

    Examples
    --------
    >>> scr = Screen.from_polygons({}, bounds=(0, 0, 8, 8))
    >>> r = astar(scr, (0.5, 0.5), (7.5, 0.5))
    >>> r.length, r.expanded
    (7.0, 8)
    """
    if not isinstance(screen, Screen):
        raise ValueError(f"screen: expected a utak.shape.Screen, got {type(screen).__name__}")
    cells, length, expanded, order = screen._core.astar(point(start, "start"), point(goal, "goal"), heuristic, bool(record))
    return AStarResult(cells, length, expanded, order)
