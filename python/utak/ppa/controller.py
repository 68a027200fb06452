"""The action cycle of IV.2 (steps 1-13): perceive, plan, act, until the task is done.

:class:`Controller` gets a task (a sentence, or a :class:`utak.tasks.Task`) and runs it on a
*body*: the actions and senses of :mod:`utak.ppa.body`, nothing else. Each cycle it

1. takes the retinal impression and touch and accommodates the world model (ACCOM:
   :class:`~utak.ppa.WorldModel`);
2. projects the world model onto a screen and asks SPLAN for a valid plan, keeping the old one
   while it stays valid (:mod:`utak.ppa.splan`);
3. takes the plan's next action, sized by the confidence along it (ACT: :mod:`utak.ppa.act`),
   and hands the body's answer to the world model. A HIT! or NIL the plan did not expect voids
   the plan: the next cycle perceives and plans again, never retries blindly. A grasp is
   confirmed by touch.

It stops when the world model judges the task done, when SPLAN finds it impossible (nothing
left to explore and no plan), or after ``max_actions``, and says why. Whether the true state
satisfies the task is for :class:`utak.tasks.Judge`, which the controller never sees.

Example
-------
>>> import utak
>>> from utak.ppa import Controller, TabletopBody
>>> run = Controller("Go to the north-east corner").run(TabletopBody(utak.Tabletop(0)), max_actions=60)
>>> run.done, run.why
(True, 'Utak is at the north-east corner')
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from utak.ppa.act import heading, step_size
from utak.ppa.body import check_body
from utak.ppa.projection import Projection
from utak.ppa.routes import grid_pts, remaining
from utak.ppa.splan import Plan, SPlan
from utak.ppa.world_model import WorldModel

NEIGHBOURS = ((0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1))
#: How far Utak edges towards the object when touch feels nothing where he meant to grasp.
EDGE = 0.4
#: How near the grasping place of an object-moving plan Utak must walk before he grasps.
ARRIVED = 0.05
#: The same obstruction met this often in a row ends the run (stuck).
STUCK = 4


@dataclass
class Cycle:
    """One turn of the cycle, as figure IV.2 prints it."""

    number: int
    impression: int
    changes: list[str]
    plan: str
    action: str
    answer: str
    model: int = 1

    def text(self) -> str:
        """The cycle in the thesis's layout: the impression, the world model it made (WM-n,
        numbered anew whenever it changed), the plan and the action."""
        lines = [f"cycle {self.number}: RTI-{self.impression} -> WM-{self.model}"]
        lines += [f"  WM-{self.model}: {c}" for c in self.changes]
        lines.append(f"  {self.plan}")
        if self.action:
            lines.append(f"  ACT: {self.action} -> {self.answer}")
        return "\n".join(lines)


@dataclass
class Run:
    """What a run did: ``done`` (the world model judges the task achieved) and ``why``; counts
    of actions, HIT! and NIL answers, plans made (``plans``) and plans voided (``replans``);
    the cycles; the world model at the end."""

    task: Any
    done: bool = False
    why: str = ""
    actions: int = 0
    hits: int = 0
    nils: int = 0
    plans: int = 0
    replans: int = 0
    cycles: list[Cycle] = field(default_factory=list)
    model: WorldModel | None = None

    def transcript(self) -> str:
        """Every cycle's text, then the outcome."""
        head = f"TASK: {self.task.text}\nGOAL: {self.task.goal}"
        tail = f"{'DONE' if self.done else 'STOPPED'}: {self.why} ({self.actions} actions, {self.hits} HIT!, {self.plans} plans, {self.replans} re-plans)"
        return "\n".join([head, *(c.text() for c in self.cycles), tail])


class Controller:
    """PPA for one task.

    Parameters
    ----------
    task
        A sentence :func:`utak.tasks.parse` reads, or a parsed :class:`~utak.tasks.Task`.
        An unknown word raises ``ValueError`` here, before any action.
    method, noise
        Passed to :class:`~utak.ppa.WorldModel` (``noise``: what Utak assumes about his
        motions, fraction of the amount and radians of direction).
    """

    def __init__(self, task: Any, *, method: str = "segments", noise: tuple[float, float] = (0.0, 0.0)) -> None:
        from utak.tasks import Task, parse

        self.task = task if isinstance(task, Task) else parse(task)
        self.last_plan: Plan | None = None
        self.method = method
        self.noise = (float(noise[0]), float(noise[1]))
        WorldModel(method, noise=self.noise)  # a bad method or noise fails here, before acting

    def run(self, body: Any, max_actions: int = 500, *, progress: bool = False, on_cycle: Callable[[Cycle, Any], None] | None = None) -> Run:
        """Run the cycle on ``body`` until done, impossible, or ``max_actions`` actions.

        ``on_cycle(cycle, model)`` is called after every cycle (for printing or pictures);
        ``progress`` shows a bar of actions.
        """
        check_body(body)
        if isinstance(max_actions, bool) or not isinstance(max_actions, int) or max_actions < 0:
            raise ValueError(f"max_actions: {max_actions!r} must be a non-negative integer")
        model = WorldModel(self.method, noise=self.noise)
        splan = SPlan(self.task, noisy=self.noise != (0.0, 0.0))
        self._touch: list[str] = ["."] * 8
        self._splan: SPlan | None = splan
        self._snapshot: Any = None
        out = Run(self.task, model=model)
        bar = _bar(progress, max_actions)
        changes = self._perceive(body, model, splan)
        last_hit: tuple[Any, ...] | None = None
        repeats = 0
        try:
            while True:
                p = Projection.of(model)
                before = splan.made
                plan = splan.decide(p, model.holding)
                self.last_plan = plan
                new = splan.made != before
                label = f"PLAN-{plan.number} ({'new' if new else 'kept'}): {plan.kind} {plan.why}" + (f"; {plan.description}" if plan.description and new else "")
                if plan.kind in ("done", "impossible"):
                    out.done, out.why = plan.kind == "done", plan.why
                    self._record(out, changes, f"{plan.kind.upper()}: {plan.why}", "", "", model, on_cycle)
                    break
                if out.actions >= max_actions:
                    out.why = f"stopped after {max_actions} actions, the task not done ({plan.kind} {plan.why})"
                    self._record(out, changes, label, "", "", model, on_cycle)
                    break
                verb, args = self._next(plan, p)
                pivot = splan.frame_position(p)
                result = getattr(body, verb)(*args)
                out.actions += 1
                bar.update(1)
                model.acted(result)
                if verb == "hold" and result.response == "OK":
                    splan.grasped(model.held_object())
                elif verb == "hold":
                    splan.refused()
                elif verb in ("pushto", "turn", "turnd") and result.response != "NIL":
                    splan.moved(verb, float(result.achieved or 0.0), getattr(result, "direction", None), pivot)
                if result.response == "HIT!" and verb in ("slide", "pushto"):
                    splan.bumped_into(verb, float(result.achieved or 0.0), float(result.direction), pivot)
                elif result.response == "HIT!" and verb in ("turn", "turnd"):
                    splan.bumped_into(verb, 0.0, float(args[0]), pivot)
                changes = self._perceive(body, model, splan)
                expected = self._answered(plan, verb, result, splan)
                if result.response == "HIT!":
                    out.hits += 1
                elif result.response == "NIL":
                    out.nils += 1
                if not expected:
                    out.replans += 1
                    key = (verb, model.square, round(float(getattr(result, "direction", 0) or 0), 2))
                    repeats = repeats + 1 if key == last_hit else 1
                    last_hit = key
                    if repeats >= STUCK:
                        out.why = f"stuck: {verb} answered {result.response} {repeats} times at the same place"
                        self._record(out, changes, label, _act_text(verb, args), _answer(result), model, on_cycle)
                        break
                self._record(out, changes, label, _act_text(verb, args), _answer(result), model, on_cycle)
        finally:
            bar.close()
        out.plans = splan.made
        return out

    def _perceive(self, body: Any, model: WorldModel, splan: SPlan) -> list[str]:
        r = body.retina()
        touch = list(body.tactile())
        self._touch, self._splan = touch, splan
        levels = np.asarray(r.levels)
        if self._snapshot is None:
            self._snapshot = levels.copy()  # what he saw where he started, for coming back
        splan.home_match = float(np.mean(levels == self._snapshot)) if levels.shape == self._snapshot.shape else 0.0
        p = model.perceive(r.levels, r.fields, touch)
        splan.touching = self._touches_target(model, splan, touch)
        return list(p.events)

    def _touches_target(self, model: WorldModel, splan: SPlan, touch: list[str]) -> bool:
        name = splan.target
        if name is None or name not in model.nodes:
            return False
        i, j = model.square
        sq = model.nodes[name].squares
        return any(touch[k] != "." and (i + d[0], j + d[1]) in sq for k, d in enumerate(NEIGHBOURS))

    def _next(self, plan: Plan, p: Projection) -> tuple[str, tuple[Any, ...]]:
        if plan.kind == "move" and plan.route is not None:
            end = grid_pts(p, plan.route)[-1]
            if math.hypot(end[0] - p.utak[0], end[1] - p.utak[1]) < ARRIVED:
                plan.route = None
        if plan.kind == "move" and plan.route is None:
            verb, *args = plan.actions[0]
            if verb == "hold":
                d = self._grasp_direction(args[0] if args else None, p)
                if d is None:
                    # touch feels nothing of the object: edge towards it and feel again
                    return "slide", (EDGE, self._towards_target(p))
                return verb, (d,)
            return verb, tuple(args)
        assert plan.route is not None
        pts = remaining(grid_pts(p, plan.route), p.utak)
        for b in pts[1:]:
            d = math.hypot(b[0] - p.utak[0], b[1] - p.utak[1])
            if d > 0.05:
                t = heading(p.utak, (b[0], b[1]))
                return "slide", (step_size(p, p.utak, t, d), t)
        t = heading(p.utak, (pts[-1][0], pts[-1][1]))
        return "slide", (0.1, t)

    def _grasp_direction(self, planned: float | None, p: Projection) -> float | None:
        """The direction to grasp in: the planned one if touch feels something there, else one
        where touch feels a square of the object being moved (the grasp confirmed by touch)."""
        touch = self._touch
        k0 = None if planned is None else round(planned / (math.pi / 4)) % 8
        if k0 is not None and touch[k0] != ".":
            return planned
        name = self._splan.target if self._splan is not None else None
        if name is not None and name in p.believed:
            sq = set(p.squares_of(name))
            i, j = p.square(p.utak)
            for k, d in enumerate(NEIGHBOURS):
                if touch[k] != "." and (i + d[0], j + d[1]) in sq:
                    return k * math.pi / 4
        if k0 is not None:
            # he is a little off: something felt beside the planned direction is the object
            for k in (k0 + 1, k0 - 1, k0 + 2, k0 - 2):
                if touch[k % 8] != ".":
                    return (k % 8) * math.pi / 4
        return None

    def _towards_target(self, p: Projection) -> float:
        name = self._splan.target if self._splan is not None else None
        if name is None or name not in p.believed:
            return 0.0
        sq = np.asarray(p.squares_of(name), float) + 0.5
        k = int(np.argmin(np.hypot(sq[:, 0] - p.utak[0], sq[:, 1] - p.utak[1])))
        return heading(p.utak, (float(sq[k, 0]), float(sq[k, 1])))

    def _answered(self, plan: Plan, verb: str, result: Any, splan: SPlan) -> bool:
        """Whether the body answered as the plan expected; a plan it did not is voided."""
        if plan.kind == "move":
            if result.response != "OK":
                splan.broken()
                return False
            if verb == "slide" and plan.route is not None:
                return True
            plan.actions.pop(0)
            return True
        if result.response != "OK":
            splan.broken()
            return False
        return True

    def _record(self, out: Run, changes: list[str], plan: str, action: str, answer: str, model: WorldModel, on_cycle: Any) -> None:
        last = out.cycles[-1].model if out.cycles else 0
        wm = last + 1 if changes or not out.cycles else last
        c = Cycle(len(out.cycles) + 1, model.perceptions[-1].stamp if model.perceptions else 0, changes, plan, action, answer, wm)
        out.cycles.append(c)
        if on_cycle is not None:
            on_cycle(c, model)


def _act_text(verb: str, args: tuple[Any, ...]) -> str:
    if verb in ("slide", "pushto"):
        return f"({verb.upper()} {args[0]:.2f} {math.degrees(args[1]) % 360:.0f}°)"
    if verb == "turn":
        return f"(TURND {math.degrees(args[0]):.1f})"
    if verb == "hold":
        return f"(HOLD {math.degrees(args[0]) % 360:.0f}°)" if args and args[0] is not None else "(HOLD)"
    return f"({verb.upper()})"


def _answer(r: Any) -> str:
    a = getattr(r, "achieved", None)
    return f"{r.response}" + (f" {a:.2f}" if isinstance(a, float) and r.action in ("slide", "pushto") else "")


class _NoBar:
    def update(self, n: int) -> None:
        pass

    def close(self) -> None:
        pass


def _bar(progress: bool, total: int) -> Any:
    if not progress:
        return _NoBar()
    from tqdm import tqdm  # type: ignore[import-untyped]

    return tqdm(total=total, unit="action", desc="PPA")
