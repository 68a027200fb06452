"""Howden's sofa mover (thesis II.4.7, [Howden 1968]): a baseline for object moving.

Howden planned the motion of a two-dimensional "sofa" inside the walls of a room by
state-space search: "at any (integral) point within the walls there is a small number of
possible actions of translation or rotation which may be applied to the sofa; the permissible
actions are those for which the intersection test fails. The plan is produced by executing an
undirected, looking backwards, heuristic search through the state space entailed by the set
of permissible actions at each point." The thesis adds that the approach "results in a
combinatorial explosion" and "would perform particularly badly in the simplest case - a small
sofa within a large empty containing space".

:func:`sofa_mover` is that search, built on this project's collision test: the object alone
(free-flying, no Utak, no grasps) on a lattice of poses ``(x, y, theta)`` anchored at the
goal (translations of ``step`` in the four or eight compass directions, rotations of
``dtheta`` about the object's reference point), searched backwards from the goal to the start
by A* (the heuristic: the translation to the start plus the rotation to it times the object's
radius). Every action is tested exactly, with the first-contact computations of the exact
modes (:class:`utak._core.PoseCheck`), not by samples. It is a baseline beside
:func:`utak.shape.plan_move` (which also walks Utak, grasps and regrasps) and OMPL's planners
(``benchmarks/bench_moving_peers.py``).

The helpers :func:`densify`, :func:`motion_length` and :func:`dense_overlaps` judge any
planner's motion the same way: a motion is a sequence of poses, each step moving the reference
point along a straight line while the rotation changes along the shorter arc (OMPL's SE(2)
interpolation; Howden's actions are its special cases).

Conventions are the project's: a pose is the mean of the object's vertices at ``(x, y)`` and
its rotation ``theta`` from the world file's polygon, radians clockwise
(:attr:`utak.tabletop.ObjectView.pose`). Touching is free: only interiors overlapping by
more than ``1e-9`` collide, as in TABLETOP's exact modes.
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from utak import _core
from utak.errors import PlanError

if TYPE_CHECKING:
    from utak.tabletop import Tabletop

__all__ = ["HowdenPlan", "NoPath", "dense_overlaps", "densify", "motion_length", "pose_check", "sofa_mover"]

TAU = 2.0 * math.pi


class NoPath(PlanError):
    """Howden's search found no way to the goal on its lattice (or none within its budget)."""


@dataclass(frozen=True)
class HowdenPlan:
    """A motion of the free-flying object found by :func:`sofa_mover`.

    ``poses`` is (n, 3): ``(x, y, theta)`` from the start to the goal, each step one action (a
    translation or a rotation about the reference point; the first one or two close the gap
    between the start and the lattice). ``length`` is :func:`motion_length` of ``poses``,
    ``expanded`` the states the search expanded, ``step`` and ``dtheta`` its lattice.
    """

    poses: npt.NDArray[np.float64]
    length: float
    expanded: int
    step: float
    dtheta: float


def pose_check(t: Tabletop, obj: str) -> _core.PoseCheck:
    """The collision test of object ``obj`` of ``t`` on its own, among every other shape where
    it lies now and the frame outside the verge (Cartesian pieces, whatever ``t``'s mode).

    Examples
    --------
    >>> import utak
    >>> t = utak.Tabletop(5)
    >>> c = pose_check(t, "brick")
    >>> c.free(*t.objects["brick"].pose), c.free(24.5, 5.0, 0.0)   # where it lies; in the wall
    (True, False)
    """
    names = list(t.objects)
    if obj not in t.objects:
        raise ValueError(f"object: there is no object {obj!r} (the world has {', '.join(map(repr, names)) or 'none'})")
    return _core.PoseCheck(t.core, names.index(obj))


def _wrap(a: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Angles into [-pi, pi)."""
    return np.asarray((a + math.pi) % TAU - math.pi, dtype=np.float64)


def _steps(poses: npt.NDArray[np.float64]) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    p = np.asarray(poses, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"poses: expected shape (n, 3), got {p.shape}")
    d = np.diff(p, axis=0)
    return p, np.column_stack([d[:, 0], d[:, 1], _wrap(d[:, 2])])


def motion_length(poses: npt.NDArray[np.float64], radius: float) -> float:
    """The object's motion along ``poses``: the reference point's path length plus every
    rotation (the shorter arc) times ``radius`` (the largest distance of a vertex from the
    reference point, :attr:`utak._core.PoseCheck.radius`), which bounds how far any point of
    the object moves. With OMPL's SE(2) subspace weights ``(1, radius)`` it is OMPL's path length.

    >>> motion_length(np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0], [3.0, 4.0, 0.5]]), 2.0)
    6.0
    """
    _, d = _steps(poses)
    return float(np.sum(np.hypot(d[:, 0], d[:, 1]) + radius * np.abs(d[:, 2])))


def densify(poses: npt.NDArray[np.float64], radius: float, delta: float = 0.01) -> npt.NDArray[np.float64]:
    """Poses along the motion ``poses`` so close that no point of the object moves more than
    ``delta`` between neighbours (each step interpolated linearly in ``x, y`` and along the
    shorter arc in ``theta``), the given poses included; (m, 3).

    >>> densify(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), 1.0, 0.25)[:, 0].tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    """
    if not delta > 0:
        raise ValueError(f"delta: {delta} must be positive")
    p, d = _steps(poses)
    if len(p) < 2:
        return p.copy()
    n = np.maximum(1, np.ceil((np.hypot(d[:, 0], d[:, 1]) + radius * np.abs(d[:, 2])) / delta).astype(np.int64))
    seg = np.repeat(np.arange(len(d)), n)
    frac = (np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
    out = p[seg] + d[seg] * frac[:, None]
    return np.vstack([out, p[-1:]])


def dense_overlaps(check: _core.PoseCheck, poses: npt.NDArray[np.float64], delta: float = 0.01) -> int:
    """How many of the :func:`densify` poses of the motion overlap an obstacle (0: the motion
    is clear at that density; a dense check, not a proof, that misses only overlaps met
    between samples ``delta`` apart).

    >>> import utak
    >>> t = utak.Tabletop(5)
    >>> c = pose_check(t, "brick")
    >>> x, y, th = t.objects["brick"].pose
    >>> dense_overlaps(c, np.array([[x, y, th], [x + 20, y, th]]))       # through the door
    0
    >>> dense_overlaps(c, np.array([[x, y, th], [x + 20, y - 8, th]]))   # through the wall
    754
    """
    free = check.free_many(densify(poses, check.radius, delta))
    return int(np.count_nonzero(~free))


# Lattice moves (di, dj, dk): the compass translations, then the two rotations.
_MOVES4 = [(1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0)]
_MOVES8 = _MOVES4 + [(1, 1, 0), (-1, 1, 0), (-1, -1, 0), (1, -1, 0)]


def sofa_mover(
    t: Tabletop,
    obj: str,
    goal: tuple[float, float, float],
    *,
    step: float = 0.5,
    dtheta: float = math.radians(5.0),
    directions: int = 8,
    weight: float = 1.0,
    timeout: float | None = None,
    max_expansions: int = 2_000_000,
) -> HowdenPlan:
    """Plan the free-flying motion of object ``obj`` of ``t`` from where it lies to the pose
    ``goal`` ``(x, y, theta)``, by Howden's backward heuristic search over translations and
    rotations (see the module's description).

    Parameters
    ----------
    step, dtheta : float
        The lattice: translations of ``step``, rotations of ``dtheta`` radians (``2 pi /
        dtheta`` must be a whole number).
    directions : 4 or 8
        The compass translations allowed (8 adds the diagonals, ``step * sqrt(2)`` long).
    weight : float
        The heuristic's weight (1: A*, the shortest motion on the lattice; more: faster, longer).
    timeout : float, optional
        Seconds of search at most.
    max_expansions : int
        States expanded at most.

    Raises
    ------
    ValueError
        An unknown or fixed object, a bad lattice or a goal off the TABLE.
    NoPath
        The start or the goal overlaps something, or the search ran out of lattice, budget or
        time.

    Examples
    --------
    >>> import utak
    >>> t = utak.Tabletop(5)                    # the brick through the door, 4 wide
    >>> x, y, th = t.objects["brick"].pose
    >>> plan = sofa_mover(t, "brick", (x + 24, y, th))
    >>> round(plan.length, 6), len(plan.poses)
    (24.0, 49)
    """
    check = pose_check(t, obj)
    if not t.objects[obj].movable:
        raise ValueError(f"object: {obj!r} is fixed")
    if not (step > 0 and math.isfinite(step)):
        raise ValueError(f"step: {step} must be a positive number")
    turns = round(TAU / dtheta) if dtheta > 0 and math.isfinite(dtheta) else 0
    if turns < 2 or abs(turns * dtheta - TAU) > 1e-9:
        raise ValueError(f"dtheta: {dtheta} must divide a full turn (2 pi / dtheta a whole number >= 2)")
    if directions not in (4, 8):
        raise ValueError(f"directions: {directions} must be 4 or 8")
    if not weight >= 1.0:
        raise ValueError(f"weight: {weight} must be at least 1")
    gx, gy, gth = (float(v) for v in goal)
    w, h = t.size
    if not (0 <= gx <= w and 0 <= gy <= h and math.isfinite(gth)):
        raise ValueError(f"goal: the pose ({gx}, {gy}, {gth}) lies off the {w} x {h} TABLE")
    sx, sy, sth = t.objects[obj].pose
    if not check.free(sx, sy, sth):
        raise NoPath(f"{obj!r} overlaps something where it lies")
    if not check.free(gx, gy, gth):
        raise NoPath(f"{obj!r} at the goal ({gx}, {gy}, {gth}) would overlap something")
    deadline = None if timeout is None else time.perf_counter() + timeout
    lattice = f"steps of {step}, {math.degrees(dtheta):.3g} degrees"
    radius = check.radius
    moves = np.array(_MOVES8 if directions == 8 else _MOVES4, dtype=np.int64)
    moves = np.vstack([moves, [[0, 0, 1], [0, 0, -1]]])
    cost = np.where(moves[:, 2] != 0, radius * dtheta, step * np.hypot(moves[:, 0], moves[:, 1]))
    imax, jmax = math.floor((w - gx) / step), math.floor((h - gy) / step)
    imin, jmin = -math.floor(gx / step), -math.floor(gy / step)

    def pose(i: int, j: int, k: int) -> tuple[float, float, float]:
        return gx + i * step, gy + j * step, math.remainder(gth + k * dtheta, TAU)

    def heuristic(i: int, j: int, k: int) -> float:
        x, y, th = pose(i, j, k)
        return math.hypot(x - sx, y - sy) + radius * abs(math.remainder(th - sth, TAU))

    def closing(i: int, j: int, k: int) -> list[tuple[float, float, float]] | None:
        """From the start onto lattice state (i, j, k): a turn, then a translation."""
        x, y, th = pose(i, j, k)
        dth = math.remainder(th - sth, TAU)
        if abs(x - sx) > step + 1e-9 or abs(y - sy) > step + 1e-9 or abs(dth) > dtheta + 1e-9:
            return None
        path = [(sx, sy, sth)]
        q, m = [], []
        if dth != 0:
            q.append((sx, sy, sth))
            m.append((0.0, 0.0, dth))
            path.append((sx, sy, sth + dth))
        if x != sx or y != sy:
            q.append((sx, sy, sth + dth))
            m.append((x - sx, y - sy, 0.0))
            path.append((x, y, sth + dth))
        if q and not check.moves_free(np.array(q), np.array(m)).all():
            return None
        return path

    # The search runs backwards: from the goal, state (0, 0, 0), towards the start.
    origin = (0, 0, 0)
    g: dict[tuple[int, int, int], float] = {origin: 0.0}
    parent: dict[tuple[int, int, int], tuple[int, int, int] | None] = {origin: None}
    closed: set[tuple[int, int, int]] = set()
    heap = [(weight * heuristic(*origin), 0.0, origin)]
    offsets = moves * np.array([step, step, dtheta])
    back = -offsets
    move_list = [tuple(int(v) for v in m) for m in moves]
    costs = [float(c) for c in cost]
    expanded = 0
    while heap:
        _, gs, s = heapq.heappop(heap)
        if s in closed or gs > g[s]:
            continue
        closed.add(s)
        tail = closing(*s)
        if tail is not None:
            chain = []
            n: tuple[int, int, int] | None = s
            while n is not None:
                chain.append(pose(*n))
                n = parent[n]
            poses = np.array(tail[:-1] + chain, dtype=np.float64)
            # Keep the rotation continuous along the motion (the lattice wraps it).
            poses[1:, 2] = poses[0, 2] + np.cumsum(_wrap(np.diff(poses[:, 2])))
            return HowdenPlan(poses, motion_length(poses, radius), expanded, step, dtheta)
        expanded += 1
        if expanded > max_expansions:
            raise NoPath(f"no way for {obj!r} found within {max_expansions} expansions ({lattice})")
        if deadline is not None and time.perf_counter() > deadline:
            raise NoPath(f"no way for {obj!r} found within {timeout} s ({expanded} expansions)")
        i, j, k = s
        # Every neighbour's pose is this one's plus a fixed offset, and the motion from it
        # to this state (the plan runs that way) is minus the offset: one exact test for all.
        free = check.moves_free(np.array(pose(i, j, k)) + offsets, back)
        for (di, dj, dk), c, f in zip(move_list, costs, free.tolist()):
            if not f:
                continue
            n2 = (i + di, j + dj, (k + dk) % turns)
            if n2 in closed or not (imin <= n2[0] <= imax and jmin <= n2[1] <= jmax):
                continue
            g2 = gs + c
            if g2 < g.get(n2, math.inf):
                g[n2] = g2
                parent[n2] = s
                heapq.heappush(heap, (g2 + weight * heuristic(*n2), g2, n2))
    raise NoPath(f"no way for {obj!r} to the goal on the lattice ({lattice}): every reachable state expanded ({expanded})")
