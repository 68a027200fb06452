"""Finding empty space (thesis V.4.2, Sussman's FINDSPACE)."""

from __future__ import annotations

from typing import NamedTuple

from utak.shape.screen import Screen


class Space(NamedTuple):
    """A maximal empty circle: centre ``(x, y)`` and ``radius`` (world units)."""

    x: float
    y: float
    radius: float


def maximal_circles(screen: Screen) -> list[Space]:
    """The maximal empty circles: local maxima of the quench along the skeleton.

    Parameters
    ----------
    screen : Screen

    Returns
    -------
    list of Space
        Largest first; each radius is the Cartesian distance from the centre to the nearest
        obstacle.

    References
    ----------
    Rowat (1979), V.4.2 "Finding empty space".

    Examples
    --------
    >>> scr = Screen.from_polygons({}, bounds=(0, 0, 11, 11))
    >>> maximal_circles(scr)[0]
    Space(x=5.5, y=5.5, radius=5.5)
    """
    if not isinstance(screen, Screen):
        raise ValueError(f"screen: expected a utak.shape.Screen, got {type(screen).__name__}")
    return [Space(*s) for s in screen._core.maximal_circles()]


def findspace(screen: Screen, radius: float = 0.0) -> list[Space]:
    """Where a circle of ``radius`` can be put down: the maximal circles at least that big.

    Parameters
    ----------
    screen : Screen
    radius : float, optional
        Radius of a circle containing the object to place.

    Returns
    -------
    list of Space
        Largest first; empty when nothing fits (then :func:`maximal_circles` gives the
        thesis's "good candidates").

    References
    ----------
    Rowat (1979), V.4.2; Sussman (1973), "The FINDSPACE problem".

    Examples
    --------
    >>> scr = Screen.from_polygons({"ob": [(0, 0), (6, 0), (6, 11), (0, 11)]}, bounds=(0, 0, 11, 11))
    >>> [round(s.radius, 1) for s in findspace(scr, 2.0)]
    [2.5]
    """
    r = float(radius)
    if not r >= 0:
        raise ValueError(f"radius: {radius!r} must be a number >= 0")
    return [s for s in maximal_circles(screen) if s.radius >= r]
