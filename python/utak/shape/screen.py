"""The screen (thesis IV.4.5): the world projected through a window onto a digital array."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import numpy.typing as npt

from utak import _core
from utak.shape._check import point, points, positive


class Screen:
    """Named polygons seen through a rectangular window of any position, size, rotation and
    resolution; each cell is free or carries the names of the objects on it.

    Parameters
    ----------
    polygons : mapping of str to (n, 2) array_like
        Obstacles by name, world coordinates.
    origin : (float, float)
        World position of the window's south-west corner (the corner of cell (0, 0)).
    width, height : float
        Window size in world units.
    rotation : float, optional
        Bearing of the window's up axis, radians clockwise from north (0: aligned).
    resolution : float, optional
        Cells per world unit.
    verge : (m, 2) array_like, optional
        A bounding polygon: outside it, and on its boundary, is verge.
    skeleton : {"skel3"}, optional
        The skeleton path-finding uses: the thesis's SKEL-3 on the 8-connected network
        (:func:`utak.skeleton` with ``without_steps=4``): the ridge points that only describe
        digitisation steps left out before ridge-following, the rest pruned at bay size 4
        (V.2.7). It is the only one; the name is kept so that scripts can say so.
    refine : int, optional
        Where two objects touch on the screen, re-project a small window ``refine`` times
        finer and let routes through any passage found there (IV.4.5); 0 (default) does not.

    Notes
    -----
    A cell is marked with an object when its open interior meets the closed polygon (the
    TABLETOP rule). Outside the window is obstacle (the verge, id 0). Arrays are indexed
    ``[j, i]`` with row ``j = 0`` at the window's south edge.

    References
    ----------
    Rowat (1979), IV.4.5 "The spatial planner"; SPEC §6.

    Examples
    --------
    >>> scr = Screen.from_polygons({"a": [(2, 2), (4, 2), (4, 4), (2, 4)]}, bounds=(0, 0, 6, 6))
    >>> scr.size
    (6, 6)
    >>> scr.names_at(2, 3), scr.names_at(0, 0)
    (['a'], [])
    """

    def __init__(
        self,
        polygons: Mapping[str, Any],
        origin: tuple[float, float],
        width: float,
        height: float,
        rotation: float = 0.0,
        resolution: float = 1.0,
        verge: Any = None,
        skeleton: str = "skel3",
        refine: int = 0,
    ) -> None:
        if not isinstance(polygons, Mapping):
            raise ValueError(f"polygons: expected a mapping of name to points, got {type(polygons).__name__}")
        names = [str(n) for n in polygons]
        polys = [points(p, f"object {n!r}", 3) for n, p in polygons.items()]
        ox, oy = point(origin, "origin")
        w, h = positive(width, "width"), positive(height, "height")
        rot = float(rotation)
        if not math.isfinite(rot):
            raise ValueError(f"rotation: {rot} must be a finite number of radians")
        res = positive(resolution, "resolution")
        v = None if verge is None else points(verge, "verge", 3)
        if skeleton != "skel3":
            raise ValueError(f"skeleton: {skeleton!r} must be 'skel3' (the thesis's skeleton, pruned)")
        if isinstance(refine, bool) or not isinstance(refine, (int, np.integer)) or not 0 <= int(refine) <= 101:
            raise ValueError(f"refine: {refine!r} must be an integer from 0 to 101")
        self._core = _core.ShapeScreen(names, polys, (ox, oy), w, h, rot, res, v, skeleton, int(refine))
        self._args = (dict(zip(names, polys)), (ox, oy), w, h, rot, res, v, skeleton, int(refine))
        self._labels: tuple[npt.NDArray[np.int32], list[list[int]]] | None = None

    @classmethod
    def from_polygons(
        cls,
        polygons: Mapping[str, Any],
        bounds: tuple[float, float, float, float],
        resolution: float = 1.0,
        skeleton: str = "skel3",
        refine: int = 0,
    ) -> Screen:
        """Project named polygons over the rectangle ``bounds = (x0, y0, x1, y1)``; outside it
        is obstacle.

        Parameters
        ----------
        polygons : mapping of str to (n, 2) array_like
            Obstacles by name.
        bounds : (x0, y0, x1, y1)
            The window, axis-aligned.
        resolution : float, optional
            Cells per world unit.
        skeleton : {"skel3"}, optional
            See :class:`Screen`.
        refine : int, optional
            See :class:`Screen`.

        Returns
        -------
        Screen

        References
        ----------
        Rowat (1979), IV.4.5.

        Examples
        --------
        >>> Screen.from_polygons({}, bounds=(0, 0, 4, 2), resolution=2).size
        (8, 4)
        """
        try:
            x0, y0, x1, y1 = (float(b) for b in bounds)
        except (TypeError, ValueError) as e:
            raise ValueError(f"bounds: expected (x0, y0, x1, y1), got {bounds!r}") from e
        if not (x1 > x0 and y1 > y0):
            raise ValueError(f"bounds: {bounds!r} must have x1 > x0 and y1 > y0")
        return cls(polygons, (x0, y0), x1 - x0, y1 - y0, 0.0, resolution, skeleton=skeleton, refine=refine)

    @classmethod
    def from_world(
        cls,
        world: Any,
        resolution: float = 1.0,
        window: tuple[float, float, float, float, float] | None = None,
        skeleton: str = "skel3",
        refine: int = 0,
    ) -> Screen:
        """Project a world (a :class:`utak.World`, or anything with ``size``, ``verge`` and
        ``objects`` whose items have ``name`` and ``polygon``) onto a screen.

        Parameters
        ----------
        world : utak.World or compatible
            The world model.
        resolution : float, optional
            Cells per TABLE square.
        window : (x0, y0, width, height, rotation), optional
            A window onto part of the world; default the whole TABLE.
        skeleton : {"skel3"}, optional
            See :class:`Screen`.
        refine : int, optional
            See :class:`Screen`.

        Returns
        -------
        Screen

        References
        ----------
        Rowat (1979), IV.4.5: "the world model is projected through this window onto the screen".

        Examples
        --------
        >>> import utak
        >>> scr = Screen.from_world(utak.World.predefined(0))
        >>> scr.size == utak.World.predefined(0).size
        True
        """
        try:
            size = world.size
            verge = world.verge
            objects = list(world.objects)
        except AttributeError as e:
            raise ValueError(f"world: expected an object with size, verge and objects ({e})") from e
        polys = {str(o.name): o.polygon for o in objects}
        if window is None:
            wdt, hgt = float(size[0]), float(size[1])
            return cls(polys, (0.0, 0.0), wdt, hgt, 0.0, resolution, verge, skeleton, refine)
        try:
            x0, y0, wdt, hgt, rot = (float(v) for v in window)
        except (TypeError, ValueError) as e:
            raise ValueError(f"window: expected (x0, y0, width, height, rotation), got {window!r}") from e
        return cls(polys, (x0, y0), wdt, hgt, rot, resolution, verge, skeleton, refine)

    def __reduce__(self) -> tuple[Any, ...]:
        return (Screen, self._args)

    @property
    def size(self) -> tuple[int, int]:
        """(W, H) in cells."""
        return self._core.size

    @property
    def resolution(self) -> float:
        """Cells per world unit."""
        return self._core.window[3]

    @property
    def names(self) -> list[str]:
        """Object names by id; id 0 is ``"verge"``."""
        return self._core.names

    def _label_sets(self) -> tuple[npt.NDArray[np.int32], list[list[int]]]:
        if self._labels is None:
            self._labels = self._core.label_sets()
        return self._labels

    @property
    def labels(self) -> npt.NDArray[np.int32]:
        """(H, W) int32: index into :attr:`label_sets` of each cell (0 = free)."""
        return self._label_sets()[0]

    @property
    def label_sets(self) -> list[tuple[str, ...]]:
        """The distinct sets of object names found on cells; set 0 is empty (free)."""
        names = self.names
        return [tuple(names[k] for k in s) for s in self._label_sets()[1]]

    @property
    def occupied(self) -> npt.NDArray[np.bool_]:
        """(H, W) bool: cells carrying at least one object."""
        return self.labels > 0

    def names_at(self, i: int, j: int) -> list[str]:
        """The names of the objects on cell ``(i, j)`` (column i, row j)."""
        w, h = self.size
        if not (0 <= i < w and 0 <= j < h):
            raise ValueError(f"cell ({i}, {j}) is outside the {w} x {h} screen")
        return list(self.label_sets[int(self.labels[j, i])])

    def to_screen(self, pts: Any) -> npt.NDArray[np.float64]:
        """World points (n, 2) to screen coordinates in cells."""
        return self._core.to_screen(points(pts, "points"))

    def to_world(self, pts: Any) -> npt.NDArray[np.float64]:
        """Screen coordinates (n, 2) in cells to world points."""
        return self._core.to_world(points(pts, "points"))

    @property
    def skeleton(self) -> npt.NDArray[np.bool_]:
        """(H, W) bool: the skeletal cells path-finding searches (built on first use)."""
        return self._core.skeleton()

    @property
    def quench(self) -> npt.NDArray[np.float64]:
        """(H, W) float64: distance from each cell centre to the nearest obstacle cell centre,
        world units (the quench function on the skeleton)."""
        return self._core.quench()

    def passages(self) -> list[tuple[list[str], npt.NDArray[np.float64], float, float]]:
        """Passages found by re-projection where objects touch (needs ``refine > 0``): object
        names, the fine path (n, 2), its length and clearance. Thesis IV.4.5."""
        return self._core.passages()

    @property
    def skeleton_kind(self) -> str:
        """``"skel3"``: the thesis's skeleton, pruned (V.2.7)."""
        return self._core.skeleton_kind

    @property
    def holes(self) -> int:
        """Obstacles that do not touch the window's edge (each one doubles the routes round it)."""
        return self._core.holes

    def clearance(self, pts: Any) -> npt.NDArray[np.float64]:
        """Cartesian distance from world points (n, 2) to the nearest obstacle."""
        return self._core.clearance(points(pts, "points"))

    def __repr__(self) -> str:
        w, h = self.size
        return f"Screen({w} x {h} cells, {len(self.names) - 1} objects, resolution {self.resolution:g})"
