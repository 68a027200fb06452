"""The ``skeleton`` function and the ``Skeleton`` result (V.2)."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from utak import _core
from utak.skel.graphs import PathGraph, SkeletalGraph

_CONNECTIVITY = {8: "8", 16: "16", "8": "8", "16": "16", "euclidean": "euclidean"}
_ALGORITHMS = ("skel1", "skel2", "skel3")


def _labels(image: Any) -> npt.NDArray[np.int32]:
    try:
        arr = np.asarray(image)
    except (ValueError, TypeError) as e:
        raise ValueError(f"image: cannot be read as a 2-D array ({e})") from None
    if arr.ndim != 2:
        raise ValueError(f"image: expected a 2-D array, got {arr.ndim} dimension(s)")
    if arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ValueError(f"image: expected at least one row and one column, got shape {arr.shape}")
    if arr.dtype == np.bool_:
        return np.ascontiguousarray(~arr, dtype=np.int32)
    if not np.issubdtype(arr.dtype, np.integer):
        raise TypeError(
            f"image: expected a boolean free-space mask or integer labels, got dtype {arr.dtype}"
        )
    if arr.dtype == np.int32:
        # Every value fits, and the Rust grid refuses negative labels itself (with the same
        # message) as it reads them: two passes over the image fewer, which on a small
        # image cost several percent of the whole job.
        return np.ascontiguousarray(arr)
    if arr.size and int(arr.min()) < 0:
        raise ValueError(f"image: labels must be >= 0 (0 = free), found {int(arr.min())}")
    if arr.size and int(arr.max()) > np.iinfo(np.int32).max:
        raise ValueError(f"image: labels must fit in int32, found {int(arr.max())}")
    return np.ascontiguousarray(arr, dtype=np.int32)


class Skeleton:
    """The skeleton of the free space of an image; returned by :func:`skeleton`.

    Attributes are computed in Rust once and handed over as numpy arrays; properties cache
    them. Pickling recomputes from the image and the parameters.
    """

    def __init__(
        self,
        core: _core.SkeletonCore,
        labels: npt.NDArray[np.int32],
        connectivity: str,
        algorithm: str,
        parallel: bool,
        bay: float | None = None,
        without_steps: float | None = None,
    ) -> None:
        self._core = core
        self._labels = labels
        self._params = (connectivity, algorithm, parallel, bay, without_steps)
        self._cache: dict[str, Any] = {}

    def _get(self, name: str, make: Any) -> Any:
        if name not in self._cache:
            self._cache[name] = make()
        return self._cache[name]

    @property
    def shape(self) -> tuple[int, int]:
        """(H, W) of the image."""
        h, w = self._core.shape
        return (h, w)

    @property
    def connectivity(self) -> str:
        """The network: ``"8"``, ``"16"`` or ``"euclidean"``."""
        return self._params[0]

    @property
    def algorithm(self) -> str:
        """``"skel1"``, ``"skel2"`` or ``"skel3"``."""
        return self._params[1]

    @property
    def height(self) -> npt.NDArray[np.float64]:
        """Distance of every cell to the nearest obstacle cell, float64 (H, W), 0 on
        obstacles (V.2.3); ``image[j, i]`` indexing."""
        return self._get("height", self._core.height)  # type: ignore[no-any-return]

    @property
    def height_exact(self) -> npt.NDArray[np.int32]:
        """Exact heights, int32 (H, W, 3): the integers (a, b, c) of ``a + b*sqrt2 +
        c*sqrt5`` (c = 0 on the 8-connected network); for ``"euclidean"`` a is the squared
        distance and b = c = 0 (V.2.5)."""
        return self._get("height_exact", self._core.height_exact)  # type: ignore[no-any-return]

    def _contacts(self) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.int64], npt.NDArray[np.int32]]:
        return self._get("contacts", self._core.contacts)  # type: ignore[no-any-return]

    @property
    def contact_offsets(self) -> npt.NDArray[np.int64]:
        """CSR offsets, int64 (H*W + 1,): the contacts of cell (i, j) are rows
        ``contact_offsets[k]:contact_offsets[k+1]`` of :attr:`contact_points`, k = j*W + i."""
        return self._contacts()[0]

    @property
    def contact_points(self) -> npt.NDArray[np.int64]:
        """Contact points, int64 (m, 2) of (x, y); cells outside the image have x or y in
        {-1, W} or {-1, H}."""
        return self._contacts()[1]

    @property
    def contact_objects(self) -> npt.NDArray[np.int32]:
        """The object of each contact point, int32 (m,); -1 for outside the image."""
        return self._contacts()[2]

    def contacts_of(self, x: int, y: int) -> npt.NDArray[np.int64]:
        """Contact points (k, 2) of cell (x, y) = (column, row); empty on obstacles."""
        h, w = self.shape
        if not (0 <= x < w and 0 <= y < h):
            raise IndexError(f"contacts_of: cell ({x}, {y}) is outside the {w}x{h} image")
        off = self.contact_offsets
        k = y * w + x
        return self.contact_points[off[k] : off[k + 1]]

    @property
    def ridge_cells(self) -> npt.NDArray[np.bool_]:
        """The ridge cells of the chosen algorithm, bool (H, W) (SKEL-1: cells on no
        fall-line; SKEL-2 and SKEL-3: cells with several contacts)."""
        return self._get("ridge_cells", self._core.ridge_cells)  # type: ignore[no-any-return]

    @property
    def ridge_points(self) -> npt.NDArray[np.float64]:
        """All ridge points, float64 (n, 2) of (x, y) = (column, row): ridge cells at
        integers, SKEL-3's constructed ridge points at half-integers."""
        return self._get("ridge_points", self._core.ridge_points)  # type: ignore[no-any-return]

    @property
    def graph(self) -> SkeletalGraph:
        """The skeletal graph from ridge-following (V.2.5)."""
        return self._get("graph", lambda: SkeletalGraph(*self._core.graph()))  # type: ignore[no-any-return]

    @property
    def pathgraph(self) -> PathGraph:
        """The pathgraph: junctions and ends, chains as edges (V.3)."""
        return self._get("pathgraph", lambda: PathGraph(self.graph, *self._core.pathgraph()))  # type: ignore[no-any-return]

    def prune(self, bay: float = 2.0) -> Skeleton:
        """A skeleton whose graph and pathgraph lack superfluous branches (V.2.7).

        Parameters
        ----------
        bay : float
            Contact points closer than this (in cells) count as "very close together": a
            branch whose contacts all stay that close, or which keeps one contact while
            the other approaches, and whose quench goes to zero, is removed.

        Returns
        -------
        Skeleton
            Same heights, contacts and ridge points; pruned ``graph`` and ``pathgraph``.

        References
        ----------
        Rowat (1979), section V.2.7 "Paths between objects and superfluous branches".
        """
        if isinstance(bay, bool) or not isinstance(bay, (int, float)):
            raise TypeError(f"bay: expected a number, got {type(bay).__name__}")
        core = self._core.prune(float(bay))
        c, a, p, _, steps = self._params
        return Skeleton(core, self._labels, c, a, p, float(bay), steps)

    def inter_object_edges(self) -> npt.NDArray[np.int64]:
        """Indices of the pathgraph edges with objects on both sides and none in common:
        the edges to keep when routing through an archipelago (V.2.7)."""
        return np.flatnonzero(self.pathgraph.inter_object)

    def ridge_image(self, scale: int = 1) -> npt.NDArray[np.bool_]:
        """The skeletal graph's points as a boolean image.

        ``scale=1``: (H, W), a cell is set when a graph point lies in its closed square
        of half-width 1/2 around its centre, rounding half-integers down (so the image is
        one cell thick where the graph is). ``scale=2``: the half-grid, (2H - 1, 2W - 1),
        point (x, y) at ``[2y, 2x]``.
        """
        h, w = self.shape
        pts = self.graph.pos
        if scale == 2:
            out = np.zeros((2 * h - 1, 2 * w - 1), dtype=bool)
            xy = np.rint(pts * 2).astype(np.int64)
            out[xy[:, 1], xy[:, 0]] = True
            return out
        if scale != 1:
            raise ValueError(f"scale: expected 1 or 2, got {scale!r}")
        out = np.zeros((h, w), dtype=bool)
        xy = np.floor(pts).astype(np.int64)
        out[xy[:, 1], xy[:, 0]] = True
        return out

    @property
    def holes(self) -> int:
        """Number of holes of the free region (isolated obstacles, 4-connected)."""
        return self._core.holes()

    @property
    def components(self) -> int:
        """Number of 8-connected components of the free region."""
        return self._core.free_components()

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild, (self._labels, *self._params))

    def __repr__(self) -> str:
        h, w = self.shape
        g = self.graph
        return (
            f"Skeleton({w}x{h}, connectivity={self.connectivity!r}, algorithm={self.algorithm!r},"
            f" {len(g.pos)} graph vertices, {len(g.edges)} crests,"
            f" {len(self.pathgraph.edges)} pathgraph edges)"
        )


def _rebuild(
    labels: Any,
    connectivity: str,
    algorithm: str,
    parallel: bool,
    bay: float | None,
    without_steps: float | None = None,
) -> Skeleton:
    sk = skeleton(labels, connectivity=connectivity, algorithm=algorithm, parallel=parallel, without_steps=without_steps)
    return sk if bay is None else sk.prune(bay)


def skeleton(
    image: Any,
    connectivity: int | str = 8,
    algorithm: str = "skel3",
    parallel: bool = False,
    without_steps: float | None = None,
) -> Skeleton:
    """Compute the digital skeleton of the free space of an image.

    Parameters
    ----------
    image : array_like, (H, W)
        Integer labels (0 = free, k > 0 = a cell of object k) or a boolean free-space mask
        (True = free). Cells outside the array count as obstacle (object -1).
    connectivity : {8, 16, "euclidean"}
        The network: the thesis's 8-connected one (links 1 and sqrt2), the 16-connected one
        (adds knight links sqrt5; research problem 3(a)), or exact Euclidean distance.
    algorithm : {"skel3", "skel2", "skel1"}
        SKEL-1 (Montanari: cells on no fall-line), SKEL-2 (cells with several contact
        points) or SKEL-3 (SKEL-2 plus ridge points constructed between HV-adjacent cells
        whose contact sets are not neighbourly).
    parallel : bool
        Use the data-parallel wavefront variant (V.2.6); the result is identical. It is the
        thesis's parallel algorithm, not a faster path: it does far more work than the
        serial raster scans and is about 20x slower on two cores (BENCHMARKS.md).
    without_steps : float, optional
        A bay size (cells): leave out the *step points* (ridge points whose contacts all
        lie on one object within the bay of each other, V.2.7's first rule on one point)
        before ridge-following, so that the branches of digitisation steps are never built,
        and prune the rest at that bay. SHAPE plans on this skeleton (bay 4); on images of
        slanted edges it is about twice as fast as ``skeleton(...).prune(bay)``, with the
        same topology but not the same graph (docs/skeleton.md, "Step points"). ``ridge``
        and ``ridge_points`` then hold the ridge points kept.

    Returns
    -------
    Skeleton
        Heights, contact points, ridge cells and points, the skeletal graph and the
        pathgraph.

    Notes
    -----
    Heights come from SKEL-1's two raster passes (UPPER then LOWER links), contact points
    from SKEL-2's unions along fall-lines, ridge points from SKEL-2 or SKEL-3. Every
    decision is taken in exact arithmetic on ``a + b*sqrt2 (+ c*sqrt5)``. Ridge-following
    links the ridge points on the half-grid of cells, side midpoints and csquare centres by
    removing, lowest quench first, every point whose removal keeps the topology: the
    skeletal graph of a connected free region is connected and has one independent cycle
    per hole (8-connected free space, 4-connected obstacles).

    References
    ----------
    Rowat (1979), sections V.2.3-V.2.6 and V.3; appendix A.2.

    Examples
    --------
    >>> import numpy as np, utak
    >>> room = np.zeros((5, 9), dtype=int)
    >>> sk = utak.skeleton(room)
    >>> float(sk.height[2, 4])
    3.0
    >>> sk.graph.to_networkx().number_of_nodes() > 0
    True
    """
    labels = _labels(image)
    if isinstance(connectivity, bool) or connectivity not in _CONNECTIVITY:
        raise ValueError(f"connectivity: expected 8, 16 or 'euclidean', got {connectivity!r}")
    if algorithm not in _ALGORITHMS:
        raise ValueError(f"algorithm: expected 'skel1', 'skel2' or 'skel3', got {algorithm!r}")
    if not isinstance(parallel, bool):
        raise TypeError(f"parallel: expected a bool, got {type(parallel).__name__}")
    if without_steps is not None:
        if isinstance(without_steps, bool) or not isinstance(without_steps, (int, float)):
            raise TypeError(f"without_steps: expected a number (a bay size) or None, got {type(without_steps).__name__}")
        without_steps = float(without_steps)
    conn = _CONNECTIVITY[connectivity]
    core = _core.skeleton_compute(labels, conn, algorithm, parallel, without_steps)
    return Skeleton(core, labels, conn, algorithm, parallel, None, without_steps)
