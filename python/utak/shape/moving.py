"""Object moving (Rowat 1979, V.4.1; the paradigm problem of III.1): carry an object to a goal.

:func:`plan_move` plans, from the state a :class:`~utak.Tabletop` is in, the actions that walk
Utak to a grasp point, grasp the object, push and turn it (regrasping where one grasp cannot
do it) until it lies wholly inside a goal region or at a goal pose, and let go. The planner
(the Rust crate ``utak-moving``) searches the sum object's configuration space
``(x, y, theta)`` on lattices from coarse to fine, testing every motion with TABLETOP's own
contact computations in the tabletop's mode; before a plan is returned it is replayed on a
copy and every action must answer ``OK``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from utak import _core
from utak.errors import PlanError

if TYPE_CHECKING:
    from utak.tabletop import Tabletop


GOAL_RGB = (0, 150, 60)
TRAIL_RGB = (150, 150, 150)


class NoPlan(PlanError):
    """No plan moves the object to the goal at the planner's resolution (or none was found
    within the budget); the message names the narrowest passage and what the object needs."""


@dataclass(frozen=True)
class MovePlan:
    """A plan that TABLETOP accepts: every action answered ``OK`` when it was replayed.

    ``actions`` are tuples ``(verb, *args)`` that ``getattr(t, verb)(*args)`` replays:
    ``("slide", d, dir)``, ``("hold", dir)``, ``("pushto", d, dir)``, ``("turn", radians)``,
    ``("letgo",)``; directions in radians clockwise from north. ``length`` is the object's
    motion (translation plus each rotation times the object's radius about the grasp),
    ``grasps`` how often Utak grasps it, ``walk`` how far he walks on his own, ``expanded`` the
    states the search expanded, ``step`` and ``dtheta`` the finest lattice it used.
    """

    actions: list[tuple[Any, ...]]
    length: float
    grasps: int
    walk: float
    expanded: int
    step: float
    dtheta: float

    def execute(self, t: Tabletop) -> list[_core.ActionResult]:
        """Carry the actions out on ``t`` (in the state the plan was made from); the results."""
        return [getattr(t, verb)(*args) for verb, *args in self.actions]

    def __len__(self) -> int:
        return len(self.actions)

    def frames(self, t: Tabletop, goal: Any = None, scale: int = 8) -> list[Any]:
        """Pictures of the plan carried out on a copy of ``t``: the start, then one frame per
        action, each with the object's trail so far (its outline after every earlier action),
        the grasp points (green rings) and, if given, the goal region (green outline); each
        frame has :func:`utak.render.render`'s key with these marks added, and the action
        with its response as the caption.

        Examples
        --------
        >>> import utak
        >>> t = utak.Tabletop(3)
        >>> plan = utak.shape.plan_move(t, "square", [(30, 30), (39.5, 30), (39.5, 39.5), (30, 39.5)])
        >>> len(plan.frames(t, scale=2)) == len(plan) + 1
        True
        """
        from PIL import ImageDraw

        from utak.render import Key, check_picture, render

        check_picture(f"{len(self) + 1} frames of the plan", 2 * t.size[0] * scale, t.size[1] * scale, len(self) + 1)
        run = t.copy()
        moved = [n for n, o in run.objects.items() if o.movable]
        h = run.size[1]
        trail: list[list[tuple[float, float]]] = []
        holds: list[tuple[float, float]] = []
        region = None if goal is None else _goal(t, goal)[0]

        def px(x: float, y: float) -> tuple[float, float]:
            return (x * scale, (h - y) * scale)

        marks = [Key("goal region", GOAL_RGB, "outline")] if region else []
        marks += [Key("the object's earlier places", TRAIL_RGB, "outline"), Key("grasp point", GOAL_RGB, "ring")]

        def frame(caption: str) -> Any:
            im = render(run, scale, fields=False, caption=caption, key=marks)
            d = ImageDraw.Draw(im)
            if region:
                d.polygon([px(x, y) for x, y in region], outline=GOAL_RGB, width=2)
            for poly in trail:
                d.polygon([px(x, y) for x, y in poly], outline=TRAIL_RGB)
            for x, y in holds:
                cx, cy = px(x, y)
                r = max(3.0, scale * 0.6)
                d.ellipse((cx - r, cy - r, cx + r, cy + r), outline=GOAL_RGB, width=2)
            return im

        out = [frame("start")]
        for verb, *args in self.actions:
            before = {n: run.objects[n].polygon.tolist() for n in moved}
            r = getattr(run, verb)(*args)
            if verb == "hold":
                holds.append(run.position)
            for n in moved:
                if run.objects[n].polygon.tolist() != before[n]:
                    trail.append([tuple(p) for p in before[n]])
            shown = ", ".join(f"{a:.3f}" for a in args)
            out.append(frame(f"({verb.upper()} {shown}) {r.response}"))
        return out


def _goal(t: Tabletop, goal: Any) -> tuple[list[tuple[float, float]] | None, tuple[float, float, float] | None]:
    try:
        arr = np.asarray(goal, dtype=float)
    except (TypeError, ValueError) as e:
        raise ValueError(f"goal: expected a region [(x, y), ...] or a pose (x, y, theta), got {goal!r}") from e
    if arr.ndim == 1 and arr.shape == (3,):
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"goal: the pose {tuple(arr)} is not finite")
        return None, (float(arr[0]), float(arr[1]), float(arr[2]))
    if arr.ndim == 2 and arr.shape[1] == 2 and arr.shape[0] >= 3:
        if not np.all(np.isfinite(arr)):
            raise ValueError("goal: the region has a coordinate that is not finite")
        return [(float(x), float(y)) for x, y in arr], None
    raise ValueError(f"goal: expected a region of at least 3 points (x, y) or a pose (x, y, theta), got shape {arr.shape}")


def plan_move(
    t: Tabletop,
    obj: str,
    goal: Sequence[Sequence[float]] | Sequence[float],
    *,
    timeout: float | None = None,
    max_expansions: int | None = None,
    regrasp: bool = True,
) -> MovePlan:
    """Plan to move object ``obj`` of ``t`` into ``goal``.

    Parameters
    ----------
    t : Tabletop
        The world as known, in the state to plan from (Utak anywhere, free or holding); its
        mode decides the collision rules the plan obeys. It is not changed.
    obj : str
        The movable object's name.
    goal : region or pose
        A simple polygon ``[(x, y), ...]`` the object must end wholly inside, or a pose
        ``(x, y, theta)``: the mean of the object's vertices at ``(x, y)`` and its rotation from
        the world file's polygon ``theta`` (radians, clockwise; :attr:`ObjectView.pose`).
    timeout : float, optional
        Seconds of search at most (None: the lattices' budgets alone bound it).
    max_expansions : int, optional
        States each lattice may expand.
    regrasp : bool
        Whether Utak may let go and grasp elsewhere on the way.

    Raises
    ------
    ValueError
        An unknown or fixed object, or a goal off the TABLE or not a simple polygon.
    NoPlan
        No plan exists at the planner's resolution (or none was found in the budget).

    Examples
    --------
    >>> import utak
    >>> t = utak.Tabletop(utak.World.predefined(3))
    >>> plan = utak.shape.plan_move(t, "square", [(30, 30), (39.5, 30), (39.5, 39.5), (30, 39.5)])
    >>> all(r.response == "OK" for r in plan.execute(t))
    True
    """
    names = list(t.objects)
    if obj not in t.objects:
        raise ValueError(f"object: there is no object {obj!r} (the world has {', '.join(map(repr, names)) or 'none'})")
    if not t.objects[obj].movable:
        raise ValueError(f"object: {obj!r} is fixed: Utak cannot move it")
    region, pose = _goal(t, goal)
    if timeout is not None and not (timeout > 0):
        raise ValueError(f"timeout: {timeout} must be a positive number of seconds")
    why, actions, length, grasps, walk, expanded, step, dtheta = _core.plan_move_core(
        t.core, names.index(obj), region, pose, timeout, max_expansions, regrasp
    )
    if why is not None:
        raise NoPlan(why)
    return MovePlan([(verb, *args) for verb, args in actions], length, grasps, walk, expanded, step, dtheta)
