"""SPLAN (IV.4.5): a valid plan at all times, made with SHAPE on the world model's projection.

Each cycle SPLAN either keeps its plan (it is still valid: a route whose squares are still
believed free and whose goal has not moved, or an object-moving plan whose actions have all
answered as planned) or makes a new one from the task and the world model:

- a *walk*: a SHAPE route (:func:`utak.shape.find_path`, kept a little off the obstacles) to
  the task's place, or to a waypoint round the object to go round;
- a *move*: :func:`utak.shape.plan_move` on the believed TABLETOP, carrying the object into a
  goal region the task's place gives;
- an *exploration*: a walk to the nearest little-known square, where the task needs what the
  world model does not hold yet (the object not seen, no next room, no plan);
- *done* when the world model judges the task achieved, *impossible* when nothing is left to
  explore and still no plan exists.

Routes are kept in Utak's frame, so that the projection's grid may grow under them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from utak import places
from utak.ppa import goals
from utak.ppa.carried import Carried
from utak.ppa.projection import Projection, outline
from utak.ppa.routes import STANDOFF, cell_steps, clearance, frame, frame_pts, grid_point, grid_pts, pull, remaining, route_free
from utak.shape import NoPlan, find_path, plan_move
from utak.tasks import noun

#: How far beyond an object "go round ... and return" first goes.
ROUND_GAP = 1.5
#: How near (squares, along the axes) Utak goes to a believed object to look at it closely.
INSPECT = 3.0
#: Distinct routes SHAPE offers when one must go round an object.
ROUTES = 4
#: How close to a waypoint or place counts as there; how close to the start counts as back
#: (the judge allows 1.5: the world model may be a little out).
THERE = 1.0
HOME = 0.5
#: Share of the retina's fields that must see what they saw at the start for Utak to be back
#: (the impression is a function of his square: all of them means the same square).
HOME_MATCH = 0.99
#: Offsets from the believed start tried when he is back but does not see what he saw.
HOME_STEPS = ((1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (-1, 1), (-1, -1), (1, -1), (2, 0), (0, 2), (-2, 0), (0, -2))
#: How deep into the next room (squares free all round) Utak goes before he says he is in it.
DEEP = 3
#: How far ahead of a halted motion the obstruction is looked for, and for how many cycles
#: the squares it must be in stay believed occupied.
BUMP_REACH = 0.3
BUMP_TURN = 0.1
BUMP_MEMORY = 25
#: How far a held object that was stopped is drawn back before Utak lets go and plans anew,
#: so that the next plan does not start wedged against what stopped it.
BACK_OFF = 0.3
BACK_TURN = math.radians(3)
#: States each lattice of an object-moving plan may expand (a count, not seconds, so that a
#: run replays exactly on any machine).
PLAN_STATES = 25_000
#: How many times longer the search for the nearest region goes when the budget ran out.
LONG_SEARCH = 4
#: Object-moving plans tried before the task is given up (each after a failed one).
MAX_MOVES = 6
#: Little-known squares tried as exploration targets per cycle.
EXPLORE_TRIES = 6


@dataclass
class Plan:
    """``kind``: ``walk``, ``move``, ``explore``, ``done`` or ``impossible``; ``why`` in words;
    ``route`` (frame coordinates) for walks; ``actions`` still to do for moves; ``number``
    counts the plans made (PLAN-n)."""

    kind: str
    why: str
    route: np.ndarray | None = None
    actions: list[tuple[Any, ...]] = field(default_factory=list)
    number: int = 0
    description: str = ""
    region: list[tuple[float, float]] | None = None


class SPlan:
    """The planner for one task (a :class:`utak.tasks.Task`); ``noisy`` when Utak's motions are
    assumed inexact."""

    def __init__(self, task: Any, noisy: bool = False) -> None:
        self.task = task
        self.noisy = noisy  # motions are not exact: dead reckoning alone proves nothing
        self.plan: Plan | None = None
        self.made = 0
        self.exclude: set[str] = set()
        self.target: str | None = None
        self.far_side = False
        self.home_match = 1.0  # share of fields seeing what they saw at the start
        self.homing = 0
        self.start_tries: list[tuple[float, float]] = []
        self.backoff: tuple[Any, ...] | None = None
        self.nils: dict[str, int] = {}
        self.anchored = False
        self.seen_whole = True  # False while the object is known only by dead reckoning
        self.bumped: dict[tuple[int, int], int] = {}
        self.clock = 0
        self.sides = -1
        self.carried: Carried | None = None
        self.inspected: set[str] = set()
        self.trail: list[tuple[float, float]] = []  # where Utak believed he was, frame
        self.start: tuple[float, float] | None = None  # frame
        self.anchor: tuple[float, float] | None = None  # frame: where the pushed object started
        self.moves = 0
        self.explored: set[tuple[int, int]] = set()
        self.touching = False

    # -- the cycle ----------------------------------------------------------------------------
    def decide(self, p: Projection, holding: bool) -> Plan:
        """The plan to follow now: the current one while it stays valid, else a new one."""
        if self.start is None:
            self.start = frame(p, p.utak)
        here = frame(p, p.utak)
        if not self.trail or math.hypot(here[0] - self.trail[-1][0], here[1] - self.trail[-1][1]) > 0.05:
            self.trail.append(here)
        self.clock += 1
        self.bumped = {q: until for q, until in self.bumped.items() if until > self.clock}
        p.believe_occupied(self.bumped)
        if self.plan is not None and self._valid(p):
            return self.plan
        plan = self._make(p, holding)
        if plan.kind in ("walk", "move", "explore"):
            self.made += 1
            plan.number = self.made
        self.plan = plan
        return plan

    def frame_position(self, p: Projection) -> tuple[float, float]:
        """Where Utak believes he is, in his frame."""
        return frame(p, p.utak)

    def grasped(self, node: Any) -> None:
        """Utak grasped ``node`` (a believed object): follow it by what he does. An object he
        has moved before is followed on from where dead reckoning has it (perception may have
        merged it with what it touches)."""
        if self.carried is not None and node is not None and node.squares & self.carried.squares():
            return
        if node is not None and node.borders and len(node.squares) <= goals.MAX_OBJECT:
            self.carried = Carried(node.name, outline(node))
            if self.task.verb == "push" and not self.anchored:
                # where the object starts from: it has not moved yet, and is seen up close
                sq = np.asarray(sorted(node.squares), float)
                self.anchor = (float(sq[:, 0].mean() + 0.5), float(sq[:, 1].mean() + 0.5))
                self.anchored = True

    def moved(self, action: str, achieved: float, direction: float | None, pivot: tuple[float, float]) -> None:
        """A push or turn achieved this much while holding: move the carried object too."""
        if self.carried is None or not achieved:
            return
        if action == "pushto" and direction is not None:
            self.carried.pushed(achieved, direction)
        elif action == "turn":
            self.carried.turned(achieved, pivot)
        elif action == "turnd":
            self.carried.turned(math.radians(achieved), pivot)

    def bumped_into(self, action: str, achieved: float, direction: float, at: tuple[float, float]) -> None:
        """A HIT!: whatever stopped the motion is just ahead, seen or not. The squares it must
        be in are believed occupied for a while (:data:`BUMP_MEMORY` cycles): for a slide the
        square ahead of Utak, for a push those the carried object was about to enter."""
        if action == "pushto":
            self.backoff = ("pushto", BACK_OFF, direction + math.pi)
        elif action in ("turn", "turnd"):
            self.backoff = ("turn", -math.copysign(BACK_TURN, direction))
        u = np.array([math.sin(direction), math.cos(direction)])
        ahead = np.asarray(at, float) + (achieved + BUMP_REACH) * u
        own = (int(math.floor(at[0])), int(math.floor(at[1])))
        if action == "slide":
            new = {(int(math.floor(ahead[0])), int(math.floor(ahead[1])))}
        elif action == "pushto" and self.carried is not None:
            now = self.carried.squares()
            moved = Carried(self.carried.name, self.carried.polygon + BUMP_REACH * u)
            new = moved.squares() - now
        elif action in ("turn", "turnd") and self.carried is not None:
            now = self.carried.squares()
            moved = Carried(self.carried.name, self.carried.polygon)
            moved.turned(math.copysign(BUMP_TURN, direction), at)
            new = moved.squares() - now
        else:
            return
        for q in new - {own}:
            self.bumped[q] = self.clock + BUMP_MEMORY

    def refused(self) -> None:
        """A grasp answered NIL: twice for the same object, and it is withdrawn as the object
        the task names (it is fixed, or not what it seemed)."""
        if self.target is None:
            return
        self.nils[self.target] = self.nils.get(self.target, 0) + 1
        if self.nils[self.target] >= 2 and self.carried is None:
            self.exclude.add(self.target)
            self.target = None

    def broken(self) -> None:
        """An action did not answer as the plan said: the plan is void."""
        if self.plan is not None and self.plan.kind == "move":
            self.moves += 1
        self.plan = None

    def _valid(self, p: Projection) -> bool:
        plan = self.plan
        assert plan is not None
        if plan.kind == "move":
            return bool(plan.actions)
        if plan.kind not in ("walk", "explore") or plan.route is None:
            return False
        pts = grid_pts(p, plan.route)
        end = pts[-1]
        if math.hypot(end[0] - p.utak[0], end[1] - p.utak[1]) < THERE:
            return False
        pts = remaining(pts, p.utak)
        return route_free(p, pts)

    # -- making plans --------------------------------------------------------------------------
    def _make(self, p: Projection, holding: bool) -> Plan:
        t = self.task
        if holding:
            back = self.backoff
            self.backoff = None
            if back is not None:
                return Plan("move", "back off what stopped the object, let go, and plan anew", actions=[back, ("letgo",)])
            return Plan("move", "let go before planning anew", actions=[("letgo",)])
        if t.verb == "push":
            return self._push(p)
        if t.round is not None:
            return self._round(p)
        return self._go(p, t.place)

    def _go(self, p: Projection, place: Any) -> Plan:
        if place.kind == "object":
            name = self._object(p, place.obj)
            if name is None:
                return self._search(p, place.obj)
            sq = set(p.squares_of(name))
            here = p.square(p.utak)
            if self.touching and any((here[0] + a, here[1] + b) in sq for a in (-1, 0, 1) for b in (-1, 0, 1)):
                return Plan("done", f"Utak is next to the {noun(place.obj)} ({name}) and touches it")
            spots = [(i + a, j + b) for i, j in sq for a in (-1, 0, 1) for b in (-1, 0, 1)]
            spots = sorted({s for s in spots if p.free(s)}, key=lambda s: math.hypot(s[0] + 0.5 - p.utak[0], s[1] + 0.5 - p.utak[1]))
            for s in spots[:EXPLORE_TRIES]:
                plan = self._walk(p, (s[0] + 0.5, s[1] + 0.5), f"to the {noun(place.obj)} ({name})")
                if plan is not None:
                    return plan
            return self._explore(p, f"for a way to the {noun(place.obj)}")
        if place.kind in ("corner", "side"):
            c = goals.corner(p, place.compass, grid_point(p, self.start))
            if c is None:
                return self._explore(p, f"for the {place.compass} {place.kind}")
            here = p.square(p.utak)
            sense = places.sense_of(place.compass)
            if places.near_place(here, c, sense, 1) and goals.wall_seen(p, c, place.compass):
                return Plan("done", f"Utak is at the {place.compass} {place.kind}")
            target = (c[0] + 0.5 - 0.5 * sense[0], c[1] + 0.5 - 0.5 * sense[1])
            plan = self._walk(p, target, f"to the {place.compass} {place.kind}")
            return plan or self._explore(p, f"for a way to the {place.compass} {place.kind}")
        # the next room (or through the door)
        labels, count = places.rooms(p.occupied)
        room0 = goals.start_room(p, labels, grid_point(p, self.start))
        mine = p.square(p.utak)
        if count >= 2:
            other = (labels >= 0) & (labels != room0)
            core = goals.boxes_free(p.occupied, 2 * DEEP + 1, 2 * DEEP + 1)
            cand = np.zeros_like(other)
            cand[DEEP:, DEEP:] = core[:-DEEP, :-DEEP]
            cand &= other
            if p.inside(mine) and labels[mine[1], mine[0]] not in (-1, room0) and cand[mine[1], mine[0]]:
                return Plan("done", "Utak is in the next room")
            jj, ii = np.nonzero(cand)
            order = np.argsort(np.hypot(ii + 0.5 - p.utak[0], jj + 0.5 - p.utak[1]), kind="stable")
            for k in order[:EXPLORE_TRIES]:
                plan = self._walk(p, (ii[k] + 0.5, jj[k] + 0.5), "to the next room")
                if plan is not None:
                    return plan
        return self._explore(p, "for the next room")

    def _round(self, p: Projection) -> Plan:
        """Go round an object: among SHAPE's topologically distinct routes, the one that makes
        the path walked so far, the route and the straight way back to the start wind round
        the object (on the hand the task asks). "And return" first goes to the object's far
        side, then home round the other way."""
        t = self.task
        name = self._object(p, t.round)
        if name is None:
            return self._search(p, t.round)
        centre = goals.centre(p.squares_of(name))
        what = f"the {noun(t.round)} ({name})"
        if t.ret:
            s = grid_point(p, self.start_tries[-1] if self.start_tries else self.start)
            if not self.far_side:
                far = self._far_point(p, name, s)
                if far is None or math.hypot(far[0] - p.utak[0], far[1] - p.utak[1]) < THERE + 1:
                    self.far_side = True
                else:
                    plan = None
                    if t.hand is not None:
                        # pass the object on the hand's side: wind round a point just that side
                        dx, dy = far[0] - s[0], far[1] - s[1]
                        n = math.hypot(dx, dy) or 1.0
                        k = 0.5 if t.hand == "left" else -0.5
                        beside = (centre[0] + k * dy / n, centre[1] - k * dx / n)
                        plan = self._walk(p, far, f"to the far side of {what}, keeping it on the {t.hand}", round_about=beside)
                    plan = plan or self._walk(p, far, f"to the far side of {what}")
                    if plan is not None:
                        return plan
                    self.far_side = True
            if math.hypot(s[0] - p.utak[0], s[1] - p.utak[1]) < HOME and self._wound(p, centre):
                if self.home_match >= HOME_MATCH:
                    return Plan("done", f"Utak went round {what} and is back where he started (he sees what he saw there)")
                home = self._home_search(p)
                if home is not None:
                    return home
                return Plan("impossible", f"Utak went round {what} but cannot find where he started: what he sees there differs from what he saw")
            plan = self._walk(p, s, f"back to the start round {what}", round_about=centre)
            return plan or self._explore(p, f"for a way round {what}")
        place = t.place
        c = goals.corner(p, place.compass, grid_point(p, self.start))
        if c is None:
            return self._explore(p, f"for the {place.compass} {place.kind}")
        sense = places.sense_of(place.compass)
        here = p.square(p.utak)
        if places.near_place(here, c, sense, 1) and goals.wall_seen(p, c, place.compass) and self._wound(p, centre):
            return Plan("done", f"Utak went round {what} to the {place.compass} {place.kind}")
        target = (c[0] + 0.5 - 0.5 * sense[0], c[1] + 0.5 - 0.5 * sense[1])
        plan = self._walk(p, target, f"round {what} to the {place.compass} {place.kind}", round_about=centre)
        return plan or self._explore(p, f"for a way round {what}")

    def _home_search(self, p: Projection) -> Plan | None:
        """Back where he believes he started, Utak does not see what he saw there: he is a
        square or so out. He tries the squares round the believed start in turn (visual
        homing), one short walk each."""
        s = grid_point(p, self.start)
        while self.homing < len(HOME_STEPS):
            dx, dy = HOME_STEPS[self.homing]
            self.homing += 1
            spot = (s[0] + dx, s[1] + dy)
            if p.free(p.square(spot)):
                plan = self._walk(p, spot, "look for the start: what he sees differs from what he saw there")
                if plan is not None:
                    self.start_tries.append(frame(p, spot))
                    return plan
        return None

    def _wound(self, p: Projection, centre: tuple[float, float]) -> bool:
        """Whether the path walked so far, closed back to the start, winds round ``centre`` on
        the task's hand."""
        return _winds(np.asarray(self.trail, float), frame(p, centre), self.task.hand)

    def _far_point(self, p: Projection, name: str, start: tuple[float, float]) -> tuple[float, float] | None:
        sq = np.asarray(p.squares_of(name))
        c = goals.centre(p.squares_of(name))
        r = 0.5 * math.hypot(*(sq.max(0) - sq.min(0) + 1)) + ROUND_GAP
        d = np.asarray(c) - np.asarray(start)
        n = float(np.hypot(*d)) or 1.0
        return goals.nearest_free(p, (c[0] + d[0] / n * r, c[1] + d[1] / n * r), 3.0)

    def _push(self, p: Projection) -> Plan:
        t = self.task
        name = self._object(p, t.obj)
        if name is None:
            return self._search(p, t.obj)
        if not self.anchored:
            self.anchor = frame(p, goals.centre(p.squares_of(name)))
        anchor = grid_point(p, self.anchor)
        got = goals.region_for(p, name, t.place, anchor)
        if got is None:
            return self._explore(p, f"for {t.place} to push the {noun(t.obj)} into")
        regions, done = got
        if done(p.squares_of(name)):
            if self.seen_whole:
                return Plan("done", f"the {noun(t.obj)} ({name}) is {t.place} in the world model")
            if not self.noisy and all(p.confidence[j, i] >= goals.CONFIDENT for i, j in p.squares_of(name)):
                return Plan("done", f"the {noun(t.obj)} is {t.place}: the world model sees it where Utak put it, against what it touches")
            look = self._look_around(p, name, f"to see the {noun(t.obj)} apart from what it touches")
            if look is not None:
                return look
        if self.moves >= MAX_MOVES:
            return Plan("impossible", f"{self.moves} plans to move the {noun(t.obj)} failed")
        if t.place.kind == "around-corner" and goals.hidden_by_belief(p, name, anchor):
            # out of sight is judged by walls seen: look at those between it and where it was
            near = [(int(anchor[0]), int(anchor[1]))] + p.squares_of(name)
            look = self._look(p, goals.unsure_between(p, near, [anchor, anchor, anchor], walls=True), "at the corner's walls")
            if look is not None:
                return look
        if not regions:
            return self._explore(p, f"for a place {t.place} to push the {noun(t.obj)} into", name)
        look = self._look(p, goals.unsure_between(p, p.squares_of(name), regions[0], walls=True), f"at the way to {t.place} before moving the {noun(t.obj)}")
        if look is not None:
            return look
        sq = set(p.squares_of(name))
        here = p.square(p.utak)
        if here in sq or clearance(p, p.utak) < STANDOFF:
            # the object lies over his square (it turned over it): step out before planning
            c = goals.centre(sorted(sq))
            out = [(here[0] + a, here[1] + b) for a in (-1, 0, 1) for b in (-1, 0, 1) if (a or b) and p.free((here[0] + a, here[1] + b)) and (here[0] + a, here[1] + b) not in sq]
            if out:
                s = max(out, key=lambda q: (q[0] + 0.5 - c[0]) ** 2 + (q[1] + 0.5 - c[1]) ** 2)
                return Plan("walk", f"step clear of the {noun(t.obj)} before planning the move", route=frame_pts(p, np.array([p.utak, (s[0] + 0.5, s[1] + 0.5)])))
        why = ""
        try:
            table = p.tabletop(name)
        except ValueError as e:
            return self._explore(p, f"because the believed world is not a world ({e})", name)
        for k, region in enumerate(regions):
            try:
                mp = plan_move(table, name, region, max_expansions=PLAN_STATES)
            except NoPlan as e:
                why = str(e)
                if k > 0 or "budget" not in why:
                    continue
                try:  # a way may exist that the small budget did not reach: search longer, once
                    mp = plan_move(table, name, region, max_expansions=PLAN_STATES * LONG_SEARCH)
                except NoPlan as e2:
                    why = str(e2)
                    continue
            except ValueError as e:
                return self._explore(p, f"because the believed {name} cannot be planned with ({e})", name)
            if not any(a[0] in ("pushto", "turn") for a in mp.actions):
                why = "the planner finds it there already, the world model not"
                continue
            plan = Plan("move", f"move the {noun(t.obj)} ({name}) {t.place}: {len(mp.actions)} actions, {mp.grasps} grasp(s)", actions=list(mp.actions), region=region)
            self._approach(p, plan)
            return plan
        self.moves += 1
        return self._explore(p, f"because no plan moves the {noun(t.obj)} yet ({why})", name)

    def _search(self, p: Projection, word: str | None) -> Plan:
        """Look for the object a word names: first go close to the believed objects it might
        be (seen only coarsely, they may take their true shape under the fovea), nearest first;
        then explore."""
        for name in goals.lookalikes(p, self.inspected):
            sq = np.asarray(p.squares_of(name))
            lo, hi = sq.min(0), sq.max(0) + 1
            gap = max(lo[0] - p.utak[0], 0.0, p.utak[0] - hi[0]) + max(lo[1] - p.utak[1], 0.0, p.utak[1] - hi[1])
            if gap <= INSPECT:
                self.inspected.add(name)
                continue
            c = goals.centre(p.squares_of(name))
            d = math.hypot(c[0] - p.utak[0], c[1] - p.utak[1]) or 1.0
            r = 0.5 * float(np.hypot(*(hi - lo))) + 1.5
            spot = goals.nearest_free(p, (c[0] + (p.utak[0] - c[0]) / d * r, c[1] + (p.utak[1] - c[1]) / d * r), 3.0)
            plan = None if spot is None else self._walk(p, spot, f"look closely at {name} (is it the {noun(word)}?)", "explore")
            if plan is not None:
                return plan
            self.inspected.add(name)
        return self._explore(p, f"to find the {noun(word)}")

    def _look(self, p: Projection, unsure: list[tuple[int, int]], why: str) -> Plan | None:
        """A walk to where little-known squares can be seen closely, or None if none is left
        that Utak can reach."""
        for s in unsure:
            key = (s[0] + p.origin[0], s[1] + p.origin[1])
            if key in self.explored:
                continue
            self.explored.add(key)
            spot = goals.nearest_free(p, (s[0] + 0.5, s[1] + 0.5), 3.0)
            if spot is None or math.hypot(spot[0] - p.utak[0], spot[1] - p.utak[1]) < THERE:
                continue
            plan = self._walk(p, spot, f"look {why}", "explore")
            if plan is not None:
                return plan
        return None

    def _approach(self, p: Projection, plan: Plan) -> None:
        """Walk to the first grasp by a route of Utak's own, which keeps off what he is not
        sure of, instead of the plan's slides, which may graze the object."""
        at = np.asarray(p.utak, float)
        k = 0
        while k < len(plan.actions) and plan.actions[k][0] == "slide":
            d, t = plan.actions[k][1], plan.actions[k][2]
            at = at + d * np.array([math.sin(t), math.cos(t)])
            k += 1
        if k == 0:
            return
        walk = self._walk(p, (float(at[0]), float(at[1])), "to the grasp")
        if walk is None or walk.route is None:
            return
        plan.actions = plan.actions[k:]
        plan.route = walk.route

    def _object(self, p: Projection, word: str | None) -> str | None:
        """The believed object the task's word names. Once Utak has moved it, the object seen
        where dead reckoning puts it, if perception shows it whole; else the carried polygon."""
        if self.carried is not None:
            sq = self.carried.squares()
            best = max(p.believed, key=lambda k: len(p.believed[k].squares & sq), default=None)
            if best is not None:
                node = p.believed[best]
                # seen whole: where dead reckoning has it, and no bigger than it is (not merged
                # with what it touches); its shape may have turned off the grid
                n = len(node.squares)
                whole = 2 * len(node.squares & sq) >= len(sq) and n <= 1.3 * len(sq) + 2
                if whole and node.borders:
                    self.carried = Carried(best, outline(node))
                    self.target = best
                    self.seen_whole = True
                    return best
            self.seen_whole = False
            p.carry(self.carried.name, self.carried.polygon, sq, word or "irregular")
            self.target = self.carried.name
            return self.target
        if self.target is not None and self.target in p.believed and self.target not in self.exclude:
            return self.target
        self.target = goals.find_object(p, word or "any", self.exclude, self.inspected)
        return self.target

    def _walk(self, p: Projection, goal: tuple[float, float], why: str, kind: str = "walk", round_about: tuple[float, float] | None = None) -> Plan | None:
        """A route to ``goal`` (grid); with ``round_about``, the shortest of SHAPE's distinct
        routes that makes the walk wind round that point (None if none does)."""
        scr = p.screen()
        start = p.utak
        lead: list[tuple[float, float]] = []
        if clearance(p, start) < STANDOFF:
            # Pressed against something (a HIT! pins him to its face): first back to the middle
            # of his square, so the route does not graze what stopped him.
            i, j = p.square(start)
            start = (i + 0.5, j + 0.5)
            lead = [p.utak]
        if math.hypot(goal[0] - start[0], goal[1] - start[1]) < 1e-6:
            return None
        try:
            routes = find_path(scr, start, goal, k=1 if round_about is None else ROUTES, tighten="none")
        except ValueError:
            return None
        for n, route in enumerate(routes):
            pts = pull(p, cell_steps(p, np.asarray(route.points, float), start, goal))
            pts = np.vstack([np.asarray(lead, float).reshape(-1, 2), pts])
            route_f = frame_pts(p, pts)
            if round_about is not None and not _winds(np.vstack([np.asarray(self.trail, float), route_f]), frame(p, round_about), self.task.hand):
                continue
            which = f"route {n + 1} of {len(routes)} distinct, " if round_about is not None else ""
            return Plan(kind, why, route=route_f, description=f"{which}{len(pts) - 1} leg(s) along the skeleton, {route.skeletal_length:.1f} squares")
        return None

    def _explore(self, p: Projection, why: str, around: str | None = None) -> Plan:
        """Walk to the nearest little-known square; with ``around`` (an object), when none is
        left, to a side of that object not yet looked from, so that it is seen anew."""
        tried = 0
        for xy in goals.frontier(p) or goals.frontier(p, goals.CONFIDENT):
            sq = p.square(xy)
            key = (sq[0] + p.origin[0], sq[1] + p.origin[1])
            if key in self.explored:
                continue
            tried += 1
            plan = self._walk(p, xy, why, "explore")
            if plan is not None:
                self.explored.add(key)
                return plan
            self.explored.add(key)
            if tried >= EXPLORE_TRIES:
                break
        if around is not None:
            plan = self._look_around(p, around, why)
            if plan is not None:
                return plan
        return Plan("impossible", f"nothing left to explore {why}")

    def _look_around(self, p: Projection, name: str, why: str) -> Plan | None:
        """A walk to the next side of an object (N, E, S, W in turn), to see it anew."""
        if name not in p.believed:
            return None
        sq = np.asarray(p.squares_of(name))
        lo, hi = sq.min(0) - INSPECT, sq.max(0) + 1 + INSPECT
        c = (lo + hi) / 2
        for _ in range(4):
            self.sides = (self.sides + 1) % 4
            side = [(c[0], hi[1]), (hi[0], c[1]), (c[0], lo[1]), (lo[0], c[1])][self.sides]
            spot = goals.nearest_free(p, (float(side[0]), float(side[1])), 3.0)
            plan = None if spot is None else self._walk(p, spot, f"look at {name} from another side {why}", "explore")
            if plan is not None:
                return plan
        return None


def _winds(path: np.ndarray, centre: tuple[float, float], hand: str | None) -> bool:
    w = places.winding(path, centre)
    return w != 0 and (hand is None or (w < 0) == (hand == "right"))
