"""Soak run: long seeded random action sequences in every collision mode, each state checked
by an independent shapely checker.

Run:  .venv/bin/python benchmarks/soak.py  [--actions 1000000] [--seed 0] [--jobs 2]

The actions are split into episodes of ``--episode-length`` actions. Episode ``i`` runs in
mode ``MODES[i % 4]`` (digital, thesis1979, exact, focus) on a world from source
``SOURCES[(i // 4) % 4]``: a predefined world 0-8 (in turn), a seeded random room
(:func:`utak.scenes.rooms`), a cluttered room (:func:`utak._core.scene_cluttered`) or a task
scene (:func:`utak.task_scenes.task_scene`), with options drawn from the episode's own seed
(epsilon, min_gap, strict_grasp, and in about one episode in seven seeded motion noise).
Every episode depends only on ``--seed`` and its index, so the run is deterministic whatever
``--jobs`` is: the printed trace digest (over every episode's final state) says so.

After every action the checker reads the current polygons (``Tabletop.objects[...].polygon``,
i.e. ``core.object_polygon(k)``), Utak's position and heading, and asserts, with shapely and
numpy alone (never the simulator's own ``check_invariants``):

* no two objects' polygons overlap: the area of their intersection is at most
  ``OVERLAP_TOL[mode]`` (closed polygons may touch);
* every movable object lies inside the verge polygon (area outside it at most the same);
* Utak is inside the verge and not inside any object (strict interior, 1e-9 from the boundary).
  In the digital modes his own square never obstructs him (SPEC section 2, the OVERLAY
  procedure), so he may stand inside a *movable* object's polygon within his own square: that
  is counted ("overlay") and is no violation; inside a fixed object it is one;
* no drift: every object's current polygon is congruent to its polygon in the world file,
  the same edge lengths, distances from the first vertex to every other, and signed area,
  each to 1e-9 relative; a fixed object never moves at all;
* only the held object moves; a NIL changes nothing; an action given a NaN or infinite
  argument raises ValueError and changes nothing;
* proprioception (motion without noise): ``|achieved| <= |intended|``, OK means achieved ==
  intended; a slide or push moves Utak (and the held object) by exactly ``achieved`` along the
  direction; a turn turns the heading by ``achieved`` and rotates the held object about Utak.

Prints a table per mode (actions, responses, the largest overlap, verge excess, drift and
proprioception error seen, violations, actions per second) and exits 1 if any violation was
found. ``--episode K`` reruns episode K alone, printing each violation with its action.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import multiprocessing
import sys
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Point, Polygon

import utak
from utak import _core, scenes, task_scenes
from utak.tabletop import MODES
from utak.tasks import FAMILIES

SOURCES = ("predefined", "rooms", "cluttered", "task")
COMPASS = ("N", "NE", "E", "SE", "S", "SW", "W", "NW")
DIGITAL = ("digital", "thesis1979")

#: Area of intersection two objects' polygons (or a movable object and the outside of the
#: verge) may have. In the digital modes the digital representations never share a square,
#: so the polygons can at most touch along grid lines; in the Cartesian modes motions halt
#: ``epsilon`` before the Cartesian contact.
OVERLAP_TOL = {"digital": 1e-10, "thesis1979": 1e-10, "exact": 1e-9, "focus": 1e-9}
#: Relative tolerance of the congruence (drift) checks.
DRIFT_TOL = 1e-9
#: Absolute tolerance (scaled by 1 + the amount) of the proprioception checks.
MOTION_TOL = 1e-9
#: Utak counts as inside a polygon when strictly inside it and this far from its boundary.
INSIDE_TOL = 1e-9
#: Violations kept (with their action) per episode.
KEEP = 20


# --------------------------------------------------------------------------------------
# episodes: which world, mode and options
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Episode:
    index: int
    seed: int
    actions: int
    mode: str
    source: str

    def rng(self, stream: int) -> np.random.Generator:
        return np.random.default_rng(np.random.SeedSequence([self.seed, self.index, stream]))


def plan(actions: int, seed: int, length: int) -> list[Episode]:
    """The episodes of a run: ``actions`` split into runs of ``length`` (the last shorter)."""
    out = []
    i = 0
    left = actions
    while left > 0:
        n = min(length, left)
        out.append(Episode(i, seed, n, MODES[i % len(MODES)], SOURCES[(i // len(MODES)) % len(SOURCES)]))
        left -= n
        i += 1
    return out


def build(ep: Episode) -> tuple[utak.Tabletop, str]:
    """The episode's tabletop and a name for its world."""
    r = ep.rng(0)
    if ep.source == "predefined":
        n = (ep.index // (len(MODES) * len(SOURCES))) % 9
        world: Any = utak.World.predefined(n)
        name = f"world {n}"
    elif ep.source == "rooms":
        s = int(r.integers(0, 2**31))
        world = scenes.rooms(s, movable="all" if r.random() < 0.5 else None)
        name = f"rooms({s})"
    elif ep.source == "cluttered":
        # Even sizes only: an odd size puts Utak on a square corner of "held" (an invalid world).
        size, count, s = 2 * int(r.integers(10, 36)), int(r.integers(2, 24)), int(r.integers(0, 2**31))
        world = _core.scene_cluttered(size, count, s)
        name = f"scene_cluttered({size}, {count}, {s})"
    else:
        fam = list(FAMILIES)[int(r.integers(len(FAMILIES)))]
        s = int(r.integers(0, 2**31))
        world, _ = task_scenes.task_scene(fam, s)
        name = f"task_scene({fam!r}, {s})"
    eps = float(r.choice([0.01, 0.01, 0.01, 0.05, 0.001, 0.2]))
    min_gap = float(r.choice([0.02, 0.02, 0.0, 0.1, 2 * eps if eps < 0.5 else 0.02]))
    strict = bool(r.random() < 0.2)
    noise = (float(r.uniform(0.01, 0.1)), float(r.uniform(0.005, 0.05))) if r.random() < 1 / 7 else None
    t = utak.Tabletop(world, mode=ep.mode, epsilon=eps, min_gap=min_gap, strict_grasp=strict, noise=noise, seed=int(r.integers(0, 2**31)))
    opts = f"eps={eps:g} min_gap={min_gap:g}" + (" strict" if strict else "") + (f" noise={noise[0]:.3f},{noise[1]:.3f}" if noise else "")
    return t, f"{name} [{ep.mode} {opts}]"


# --------------------------------------------------------------------------------------
# the random actions
# --------------------------------------------------------------------------------------

BAD = (math.nan, math.inf, -math.inf)


def random_action(rng: np.random.Generator, t: utak.Tabletop, movable: list[str]) -> tuple[str, tuple[Any, ...]]:
    """Mostly possible actions, some refused on purpose, a few degenerate amounts (0, tiny,
    huge, whole turns) and about 1 % with a NaN or infinite argument. Free slides often aim at
    a movable object (its centre or a vertex) so that grasps, pushes and turns happen."""
    x = rng.random()
    word = COMPASS[int(rng.integers(8))]
    ang = float(rng.uniform(-2 * math.pi, 4 * math.pi)) if rng.random() < 0.2 else float(rng.uniform(0, 2 * math.pi))
    dirn: Any = word if rng.random() < 0.3 else ang
    if x < 0.01:
        bad = BAD[int(rng.integers(3))]
        return [
            ("slide", (bad, dirn)),
            ("slide", (1.0, bad)),
            ("pushto", (bad, dirn)),
            ("pushto", (1.0, bad)),
            ("turn", (bad,)),
            ("turnd", (bad,)),
        ][int(rng.integers(6))]
    if x < 0.04:
        amount = float(rng.choice([0.0, -0.0, 1e-12, -1e-12, 1e-6, 1e3, -1e3, 1e9]))
        angle = float(rng.choice([0.0, 2 * math.pi, -2 * math.pi, 7 * math.pi, 1e-12, 1e3]))
        return [
            ("slide", (amount, dirn)),
            ("pushto", (amount, dirn)),
            ("turn", (angle,)),
            ("turnd", (float(rng.choice([0.0, 360.0, -720.0, 1e-9, 180.0])),)),
        ][int(rng.integers(4))]
    if t.holding is not None:
        if x < 0.45:
            return "pushto", (float(rng.uniform(-5, 5)), dirn)
        if x < 0.85:
            if rng.random() < 0.3:
                return "turnd", (float(rng.uniform(-90, 90)),)
            return "turn", (float(rng.uniform(-1.6, 1.6)),)
        if x < 0.95:
            return "letgo", ()
        return ("slide", (1.0, dirn)) if x < 0.975 else ("hold", ())
    if x < 0.55:
        if movable and rng.random() < 0.6:
            poly = t.objects[movable[int(rng.integers(len(movable)))]].polygon
            target = poly.mean(axis=0) if rng.random() < 0.6 else poly[int(rng.integers(len(poly)))]
            v = target - np.asarray(t.position)
            return "slide", (float(np.hypot(*v)), float(math.atan2(v[0], v[1])))
        return "slide", (float(rng.uniform(-6, 6)), dirn)
    if x < 0.9:
        k = int(rng.integers(4))
        if k == 0:
            return "hold", ()
        if k == 1:
            return "hold", (word,)
        if k == 2:
            return "hold", (float(rng.uniform(-7, 7)),)
        names = list(t.objects)
        return "hold", ((t.objects[names[int(rng.integers(len(names)))]].colour if names else "A"),)
    return [("pushto", (2.0, dirn)), ("turn", (0.5,)), ("letgo", ()), ("slide", (0.5, dirn))][int(rng.integers(4))]


def radians(d: Any) -> float:
    return COMPASS.index(d) * math.pi / 4 if isinstance(d, str) else float(d)


# --------------------------------------------------------------------------------------
# the independent checker
# --------------------------------------------------------------------------------------


def _align(ref: np.ndarray, cur: np.ndarray) -> np.ndarray | None:
    """``ref`` with its vertices renumbered to match ``cur`` (a cyclic shift, perhaps
    reversed), or None if no renumbering matches to 1e-12."""
    if ref.shape != cur.shape:
        return None
    for r in (ref, ref[::-1]):
        for s in range(len(r)):
            c = np.roll(r, -s, axis=0)
            if np.abs(c - cur).max() <= 1e-12 * (1 + np.abs(cur).max()):
                return c
    return None


def _shape(p: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Edge lengths, distances from vertex 0 to every other, signed area (shoelace)."""
    e = np.roll(p, -1, axis=0) - p
    d = p[1:] - p[0]
    x, y = p[:, 0], p[:, 1]
    area = 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
    return np.hypot(e[:, 0], e[:, 1]), np.hypot(d[:, 0], d[:, 1]), area


def _rot_cw(p: np.ndarray, a: float, about: np.ndarray) -> np.ndarray:
    s, c = math.sin(a), math.cos(a)
    q = p - about
    return np.column_stack((q[:, 0] * c + q[:, 1] * s, -q[:, 0] * s + q[:, 1] * c)) + about


@dataclass
class Stats:
    episodes: int = 0
    actions: int = 0
    responses: dict[str, int] = field(default_factory=lambda: {"OK": 0, "HIT!": 0, "NIL": 0})
    refused_args: int = 0
    moves: int = 0
    overlay: int = 0
    max_overlap: float = 0.0
    max_verge: float = 0.0
    max_drift: float = 0.0
    max_motion: float = 0.0
    violations: int = 0
    seconds: float = 0.0
    sim_seconds: float = 0.0
    kinds: dict[str, int] = field(default_factory=dict)
    #: Per kind of violation: ``(episode, step, what)``, at most KEEP per episode.
    examples: dict[str, list[tuple[int, int, str]]] = field(default_factory=dict)

    def add(self, o: Stats) -> None:
        self.episodes += o.episodes
        self.actions += o.actions
        for k, v in o.responses.items():
            self.responses[k] = self.responses.get(k, 0) + v
        self.refused_args += o.refused_args
        self.moves += o.moves
        self.overlay += o.overlay
        self.max_overlap = max(self.max_overlap, o.max_overlap)
        self.max_verge = max(self.max_verge, o.max_verge)
        self.max_drift = max(self.max_drift, o.max_drift)
        self.max_motion = max(self.max_motion, o.max_motion)
        self.violations += o.violations
        self.seconds += o.seconds
        self.sim_seconds += o.sim_seconds
        for k, v in o.kinds.items():
            self.kinds[k] = self.kinds.get(k, 0) + v
        for k, ex in o.examples.items():
            self.examples.setdefault(k, []).extend(ex)

    def example_lines(self, per_kind: int = KEEP) -> list[str]:
        """The first violations of each kind, in episode and step order."""
        out = []
        for kind in sorted(self.examples):
            ex = sorted(self.examples[kind])
            out.append(f"{kind}: {self.kinds.get(kind, 0)}")
            out += [f"  {e[2]}" for e in ex[:per_kind]]
        return out


class Checker:
    """Checks a tabletop's state after every action from its current polygons alone."""

    def __init__(self, t: utak.Tabletop, mode: str, stats: Stats, label: str, index: int = 0) -> None:
        self.t, self.core, self.mode, self.stats, self.label, self.index = t, t.core, mode, stats, label, index
        self.tol = OVERLAP_TOL[mode]
        self.verge = Polygon(t.core.verge())
        shapely.prepare(self.verge)
        self.names = list(t.objects)
        self.n = len(self.names)
        self.movable = [t.objects[k].movable for k in self.names]
        self.step: int = -1
        self.action: Any = None
        world_polys = {o.name: np.asarray(o.polygon, dtype=float) for o in t.world.objects}
        cur = self.polygons()
        self.ref: list[tuple[np.ndarray, np.ndarray, float]] = []
        for k, name in enumerate(self.names):
            aligned = _align(world_polys[name], cur[k])
            if aligned is None:
                self.fail("initial", f"{name}: initial polygon is not the world file's")
                aligned = cur[k]
            self.ref.append(_shape(aligned))
        self.fixed0 = [p.copy() for p in cur]
        self.prev = cur
        self.geoms = np.array([Polygon(p) for p in cur], dtype=object)
        self.bounds = np.array([[p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max()] for p in cur]).reshape(-1, 4)
        for k in range(self.n):
            self.check_object(k, range(k + 1, self.n))
        self.pos = np.asarray(t.position, dtype=float)
        self.heading = t.heading
        self.inside: set[int] = set()
        self.check_utak()

    def fail(self, kind: str, msg: str) -> None:
        s = self.stats
        s.violations += 1
        s.kinds[kind] = s.kinds.get(kind, 0) + 1
        ex = s.examples.setdefault(kind, [])
        if len(ex) < KEEP:
            ex.append((self.index, self.step, f"{self.label} step {self.step} {self.action}: {msg}"))

    def polygons(self) -> list[np.ndarray]:
        return [self.core.object_polygon(k) for k in range(len(self.names))]

    def check_object(self, k: int, others: Any) -> None:
        """Congruence, verge containment and overlap of object ``k`` with ``others``."""
        name, p, s = self.names[k], self.prev[k], self.stats
        edges0, diag0, area0 = self.ref[k]
        edges, diag, area = _shape(p)
        drift = max(
            float(np.max(np.abs(edges - edges0) / edges0)),
            float(np.max(np.abs(diag - diag0) / diag0)) if len(diag) else 0.0,
            abs(area - area0) / abs(area0),
        )
        s.max_drift = max(s.max_drift, drift)
        if not drift <= DRIFT_TOL:
            self.fail("drift", f"{name} drifted: relative error {drift:.3g} in its edges, diagonals or area")
            return
        g = self.geoms[k]
        if self.movable[k]:
            out = float(shapely.area(shapely.difference(g, self.verge)))
            s.max_verge = max(s.max_verge, out)
            if not out <= self.tol:
                self.fail("object outside verge", f"{name} lies outside the verge by area {out:.3g}")
        b = self.bounds[k]
        others = np.fromiter((m for m in others if m != k), dtype=np.int64)
        if not len(others):
            return
        ob = self.bounds[others]
        near = others[(ob[:, 0] < b[2]) & (b[0] < ob[:, 2]) & (ob[:, 1] < b[3]) & (b[1] < ob[:, 3])]
        if not len(near):
            return
        areas = shapely.area(shapely.intersection(g, self.geoms[near]))
        for m, a in zip(near.tolist(), areas.tolist()):
            s.max_overlap = max(s.max_overlap, a)
            if not a <= self.tol:
                self.fail("overlap", f"{name} overlaps {self.names[m]} by area {a:.3g}")

    def check_utak(self, moved_square: bool = False) -> None:
        x, y = float(self.pos[0]), float(self.pos[1])
        if not (shapely.contains_xy(self.verge, x, y) and self.verge.exterior.distance(Point(x, y)) > INSIDE_TOL):
            self.fail("Utak outside verge", f"Utak at ({x!r}, {y!r}) is not inside the verge")
        inside = set()
        if self.n:
            b = self.bounds
            cand = np.flatnonzero((b[:, 0] < x) & (x < b[:, 2]) & (b[:, 1] < y) & (y < b[:, 3]))
            for k in cand.tolist():
                g = self.geoms[k]
                if shapely.contains_xy(g, x, y) and g.exterior.distance(Point(x, y)) > INSIDE_TOL:
                    inside.add(k)
        for k in sorted(inside - self.inside):
            # Utak's own square never obstructs him (the OVERLAY procedure), so in the digital
            # modes he may enter a movable object's polygon within his own square, never more.
            if self.mode in DIGITAL and self.movable[k] and not moved_square:
                self.stats.overlay += 1
            else:
                self.fail("Utak inside object", f"Utak at ({x!r}, {y!r}) is inside {self.names[k]}")
        self.inside = inside

    def after(self, name: str, args: tuple[Any, ...], r: Any, held_before: str | None) -> None:
        """Check the state after action ``name(*args)`` answered ``r`` (None: it raised
        ValueError)."""
        s = self.stats
        cur = self.polygons()
        pos = np.asarray(self.t.position, dtype=float)
        heading = self.t.heading
        changed = [k for k in range(self.n) if not np.array_equal(cur[k], self.prev[k])]
        prev, prev_pos, prev_heading = self.prev, self.pos, self.heading
        self.prev, self.pos, self.heading = cur, pos, heading
        for k in changed:
            self.geoms[k] = Polygon(cur[k])
            p = cur[k]
            self.bounds[k] = (p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max())
        nothing = not changed and np.array_equal(pos, prev_pos) and heading == prev_heading
        if r is None or r.response == "NIL":
            if not nothing:
                self.fail("refused action changed state", "a refused action changed the state")
        for k in changed:
            s.moves += 1
            if not self.movable[k]:
                self.fail("fixed object moved", f"fixed object {self.names[k]} moved")
            elif self.names[k] != held_before:
                self.fail("unheld object moved", f"{self.names[k]} moved but {held_before} was held")
            # Pairs of changed objects are checked once.
            self.check_object(k, [m for m in range(self.n) if m not in changed or m > k])
        self.check_utak(moved_square=bool((np.floor(pos) != np.floor(prev_pos)).any()))
        if r is not None and r.response != "NIL":
            self.proprioception(name, r, prev, prev_pos, prev_heading, held_before, changed)

    def proprioception(self, name: str, r: Any, prev: list[np.ndarray], p0: np.ndarray, h0: float, held: str | None, changed: list[int]) -> None:
        s = self.stats
        real = getattr(r, "actual", None)
        if real is None:  # no noise: the answer is the simulator's own
            real = r
            if not abs(r.achieved) <= abs(r.intended) + 1e-12:
                self.fail("achieved > intended", f"achieved {r.achieved!r} exceeds intended {r.intended!r}")
            if r.response == "OK" and r.achieved != r.intended:
                self.fail("OK short of intended", f"OK but achieved {r.achieved!r} != intended {r.intended!r}")
            # (A zero motion already in contact answers HIT! 0: the contact is at t = 0 <= d.)
            if r.response == "HIT!" and not (abs(r.achieved) < abs(r.intended) or r.intended == 0):
                self.fail("HIT! with achieved == intended", f"HIT! but achieved {r.achieved!r} == intended {r.intended!r}")
        a = real.achieved
        tol = MOTION_TOL * (1 + abs(a) + float(np.abs(p0).max()))
        if name in ("slide", "pushto"):
            u = np.array([math.sin(real.direction), math.cos(real.direction)])
            err = float(np.abs(self.pos - (p0 + a * u)).max())
            if name == "pushto" and held is not None:
                k = self.names.index(held)
                err = max(err, float(np.abs(self.prev[k] - (prev[k] + a * u)).max()))
            s.max_motion = max(s.max_motion, err)
            if not err <= tol:
                self.fail("translation error", f"moved {err:.3g} away from where achieved {a!r} along {real.direction!r} leads")
            if self.heading != h0:
                self.fail("heading changed in translation", "the heading changed in a translation")
        elif name in ("turn", "turnd"):
            d = (self.heading - h0 - a + math.pi) % (2 * math.pi) - math.pi
            err = abs(d)
            if not np.array_equal(self.pos, p0):
                self.fail("Utak moved in a turn", "Utak moved in a turn")
            if held is not None:
                k = self.names.index(held)
                want = _rot_cw(prev[k], a, p0)
                err = max(err, float(np.abs(self.prev[k] - want).max()) / (1 + float(np.abs(prev[k] - p0).max())))
            s.max_motion = max(s.max_motion, err)
            if not err <= tol:
                self.fail("rotation error", f"turned {err:.3g} away from achieved {a!r}")
        elif changed or not np.array_equal(self.pos, p0) or self.heading != h0:
            self.fail("hold/letgo moved something", f"{name} moved something")


def run_episode(ep: Episode) -> tuple[int, str, Stats, str]:
    """Run one episode; returns its index, mode, stats and final-state fingerprint."""
    stats = Stats(episodes=1)
    t0 = time.perf_counter()
    t, label = build(ep)
    label = f"episode {ep.index} ({label})"
    chk = Checker(t, ep.mode, stats, label, ep.index)
    rng = ep.rng(1)
    movable = [n for n, o in t.objects.items() if o.movable]
    sim = 0.0
    for step in range(ep.actions):
        name, args = random_action(rng, t, movable)
        chk.step, chk.action = step, f"{name}{args!r}"
        held = t.holding
        a0 = time.perf_counter()
        try:
            r = getattr(t, name)(*args)
        except ValueError:
            r = None
        sim += time.perf_counter() - a0
        bad = any(isinstance(v, float) and not math.isfinite(v) for v in args)
        if r is None:
            stats.refused_args += 1
            if not bad:
                chk.fail("ValueError on finite arguments", "raised ValueError on finite arguments")
        else:
            stats.responses[r.response] += 1
            if bad:
                chk.fail("accepted non-finite argument", f"accepted a non-finite argument: {r.response}")
        stats.actions += 1
        chk.after(name, args, r, held)
    stats.seconds = time.perf_counter() - t0
    stats.sim_seconds = sim
    return ep.index, ep.mode, stats, f"{ep.index}:{t.fingerprint():016x}"


# --------------------------------------------------------------------------------------
# the run
# --------------------------------------------------------------------------------------


@dataclass
class Summary:
    by_mode: dict[str, Stats]
    total: Stats
    wall: float
    digest: str
    jobs: int

    @property
    def violations(self) -> int:
        return self.total.violations

    def table(self) -> str:
        head = (
            "| mode | episodes | actions | OK | HIT! | NIL | refused args | objects moved | overlay | "
            "max overlap | max verge excess | max drift | max motion err | violations | actions/s |"
        )
        rows = [head, "|" + "---|" * 15]
        for mode, s in [*self.by_mode.items(), ("all", self.total)]:
            rate = s.actions / s.seconds if s.seconds else 0.0
            if mode == "all":
                rate = s.actions / self.wall if self.wall else 0.0
            rows.append(
                f"| {mode} | {s.episodes} | {s.actions} | {s.responses['OK']} | {s.responses['HIT!']} | "
                f"{s.responses['NIL']} | {s.refused_args} | {s.moves} | {s.overlay} | {s.max_overlap:.2g} | "
                f"{s.max_verge:.2g} | {s.max_drift:.2g} | {s.max_motion:.2g} | {s.violations} | {rate:,.0f} |"
            )
        return "\n".join(rows)

    def report(self) -> str:
        t = self.total
        sim = t.sim_seconds / t.seconds if t.seconds else 0.0
        lines = [
            self.table(),
            "",
            f"{t.actions} actions in {t.episodes} episodes, {self.wall:.1f} s wall on {self.jobs} job(s) "
            f"({t.actions / self.wall if self.wall else 0:,.0f} actions/s overall; per mode: per core, checks included; "
            f"{100 * sim:.0f} % of the time in the simulator)",
            f"trace digest {self.digest}",
            f"violations: {t.violations}",
        ]
        if t.violations:
            kinds = sorted(t.kinds)
            lines += ["", "| violation | " + " | ".join(self.by_mode) + " |", "|---|" + "---|" * len(self.by_mode)]
            lines += [f"| {k} | " + " | ".join(str(s.kinds.get(k, 0)) for s in self.by_mode.values()) + " |" for k in kinds]
            lines += ["", "first violations of each kind:"] + t.example_lines(5)
        return "\n".join(lines)


def soak(actions: int, seed: int = 0, jobs: int = 1, length: int = 500, progress: bool = False) -> Summary:
    """Run ``actions`` checked actions (see the module docs) and summarise them."""
    eps = plan(actions, seed, length)
    by_mode = {m: Stats() for m in MODES}
    total = Stats()
    prints: list[str] = [""] * len(eps)
    t0 = time.perf_counter()
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=actions, unit="act", unit_scale=True, smoothing=0.05, file=sys.stderr)

    def take(res: tuple[int, str, Stats, str]) -> None:
        i, mode, s, fp = res
        by_mode[mode].add(s)
        total.add(s)
        prints[i] = fp
        if bar is not None:
            bar.update(s.actions)
            bar.set_postfix(violations=total.violations, refresh=False)

    if jobs <= 1:
        for ep in eps:
            take(run_episode(ep))
    else:
        with multiprocessing.get_context("fork").Pool(jobs) as pool:
            for res in pool.imap_unordered(run_episode, eps, chunksize=4):
                take(res)
    if bar is not None:
        bar.close()
    wall = time.perf_counter() - t0
    digest = hashlib.sha256("\n".join(prints).encode()).hexdigest()[:16]
    return Summary(by_mode, total, wall, digest, max(1, jobs))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--actions", type=int, default=10**6, help="actions in all (default 10^6)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the whole run (default 0)")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    ap.add_argument("--episode-length", type=int, default=500, help="actions per episode (default 500)")
    ap.add_argument("--episode", type=int, default=None, help="rerun only this episode and print its violations")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    a = ap.parse_args(argv)
    if a.actions < 1 or a.episode_length < 1 or a.jobs < 1:
        ap.error("--actions, --episode-length and --jobs must be positive")
    if a.episode is not None:
        eps = plan(a.actions, a.seed, a.episode_length)
        if not 0 <= a.episode < len(eps):
            ap.error(f"--episode: the run has episodes 0 to {len(eps) - 1}")
        _, mode, s, fp = run_episode(eps[a.episode])
        print(f"episode {a.episode} ({mode}): {s.actions} actions, {s.violations} violations, final {fp}")
        for e in s.example_lines():
            print(" ", e)
        return 1 if s.violations else 0
    summary = soak(a.actions, a.seed, a.jobs, a.episode_length, progress=not a.no_progress)
    print(f"soak: --actions {a.actions} --seed {a.seed} --jobs {a.jobs} --episode-length {a.episode_length} (utak {utak.__version__})")
    print(summary.report())
    return 1 if summary.violations else 0


if __name__ == "__main__":
    sys.exit(main())
