"""Skeletal path-finding (thesis V.3) and the exact oracle (V.1)."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np
import numpy.typing as npt

from utak.shape._check import point
from utak.shape.screen import Screen

TIGHTEN = ("exact", "thesis", "none")


@dataclass(frozen=True)
class Route:
    """One route from :func:`find_path`.

    Attributes
    ----------
    points : (n, 2) ndarray
        The tightened path, world coordinates, start to goal.
    laid : (m, 2) ndarray
        The rope as laid along the skeletal cells before tightening.
    cells : (c, 2) ndarray of int64
        Screen cells ``(i, j)`` of the skeletal route.
    length, skeletal_length : float
        Lengths of ``points`` and of ``laid``.
    clearance : float
        Least distance from ``points`` to an obstacle (0 where the rope wraps a corner).
    width : float
        Least Euclidean quench (:attr:`Screen.quench`) along ``cells``: about half the width
        of the narrowest passage used.
    word : tuple of int
        The homotopy word: signed numbers of the holes whose cuts the route crosses.
    description : str
        The route in the world's terms (figure V.12).
    steps : tuple
        ``("move", left, right, distance)`` and ``("turn", degrees)`` items.

    ``description`` and ``steps`` are made on first use and kept: finding the objects on
    either side of every cell is about a third of a query's time, which a caller that only
    follows the path does not pay. Until then a route keeps its screen's planner alive; a
    pickled route takes its description along instead.
    """

    points: npt.NDArray[np.float64]
    laid: npt.NDArray[np.float64]
    cells: npt.NDArray[np.int64]
    length: float
    skeletal_length: float
    clearance: float
    width: float
    word: tuple[int, ...]
    _core: Any = field(repr=False, compare=False)

    @cached_property
    def description(self) -> str:
        """The route in the world's terms (figure V.12)."""
        return str(self._core.description)

    @cached_property
    def steps(self) -> tuple[tuple[Any, ...], ...]:
        """``("move", left, right, distance)`` and ``("turn", degrees)`` items."""
        return tuple(self._core.steps)

    def __getstate__(self) -> dict[str, Any]:
        # The core route does not pickle (it holds the planner): its description goes instead.
        state = dict(self.__dict__)
        state.update(description=self.description, steps=self.steps, _core=None)
        return state


def find_path(
    screen: Screen,
    start: tuple[float, float],
    goal: tuple[float, float],
    k: int = 1,
    radius: float = 0.0,
    tighten: str = "exact",
    candidates: int | None = None,
) -> list[Route]:
    """Find up to ``k`` topologically distinct routes from ``start`` to ``goal``.

    Parameters
    ----------
    screen : Screen
        The projected world.
    start, goal : (float, float)
        World points outside every obstacle.
    k : int, optional
        Number of distinct routes (1 to 64).
    radius : float, optional
        Move a circle of this radius (V.4.1.1): only cells whose quench stays at least
        ``radius`` are used, and the route keeps that clearance.
    tighten : {"exact", "thesis", "none"}, optional
        Rope-tightening: the taut string on the Cartesian obstacles, the thesis's relaxation
        on the screen, or none. Circle routes are always relaxed on the screen.
    candidates : int, optional
        How many distinct classes to tighten before keeping the best ``k`` (default
        ``k + 3``): the skeleton ranks classes by skeletal length, the result by taut length.

    Returns
    -------
    list of Route
        Shortest (tightened) first; empty when the goal cannot be reached.

    Notes
    -----
    Start and goal climb their fall-lines onto the skeleton; the skeleton is searched keeping
    at each cell up to ``k`` labels of distinct homotopy words, so the first ``k`` to reach the
    goal are the ``k`` shortest skeletal routes of distinct classes. ``candidates`` classes
    are found this way and each is tightened without leaving its class; the ``k`` shortest
    are kept, and the best is the true shortest path whenever its class is among them.

    References
    ----------
    Rowat (1979), V.3 "Using the skeleton for path-finding", V.3.1, V.3.2, V.4.1.1.

    Examples
    --------
    >>> scr = Screen.from_polygons({"ob1": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    >>> routes = find_path(scr, (1.5, 5), (8.5, 5), k=2)
    >>> len(routes), round(routes[0].length, 3)
    (2, 9.81)
    """
    if not isinstance(screen, Screen):
        raise ValueError(f"screen: expected a utak.shape.Screen, got {type(screen).__name__}")
    s, g = point(start, "start"), point(goal, "goal")
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 1 <= int(k) <= 64:
        raise ValueError(f"k: {k!r} must be an integer from 1 to 64")
    r = float(radius)
    if tighten not in TIGHTEN:
        raise ValueError(f"tighten: {tighten!r} must be one of {TIGHTEN}")
    n = 0 if candidates is None else candidates
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 0 <= int(n) <= 64:
        raise ValueError(f"candidates: {candidates!r} must be an integer from 0 to 64")
    out = []
    for c in screen._core.find_path(s, g, int(k), r, tighten, int(n)):
        out.append(
            Route(
                points=c.points,
                laid=c.laid,
                cells=c.cells,
                length=c.length,
                skeletal_length=c.skeletal_length,
                clearance=c.clearance,
                width=c.width,
                word=tuple(c.word),
                _core=c,
            )
        )
    return out


def exact_path(screen: Screen, start: tuple[float, float], goal: tuple[float, float]) -> tuple[npt.NDArray[np.float64], float] | None:
    """The exact Euclidean shortest path among the screen's Cartesian obstacles.

    Parameters
    ----------
    screen : Screen
        Its Cartesian polygons (not its cells) are the obstacles.
    start, goal : (float, float)
        World points.

    Returns
    -------
    (points, length) or None
        The path (n, 2) and its length; None when there is none.

    Raises
    ------
    ValueError
        A start or goal that is not finite, outside the window or inside an obstacle (as
        :func:`find_path` and :func:`utak.shape.astar`).

    Notes
    -----
    Shakey's visibility graph (V.1): the shortest path bends only at convex obstacle
    vertices, so Dijkstra over the mutually visible ones finds it.

    References
    ----------
    Rowat (1979), V.1 "Introduction to path-finding algorithms".

    Examples
    --------
    >>> scr = Screen.from_polygons({"ob1": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    >>> round(exact_path(scr, (1.5, 5), (8.5, 5))[1], 3)
    9.81
    """
    if not isinstance(screen, Screen):
        raise ValueError(f"screen: expected a utak.shape.Screen, got {type(screen).__name__}")
    return screen._core.exact_path(point(start, "start"), point(goal, "goal"))
