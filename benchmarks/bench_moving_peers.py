"""Object moving beside its peers: plan_move, Howden's sofa mover and OMPL, on doorway scenes.

One process, one collision test. Each scene asks for the object, from where it lies, at the
pose 24 east of it (the same rotation) in the next room:

- the square through the door of world 4 (8 wide), the brick through world 5's (4 wide),
- world 7's L (arms 6 and 7, width 2) through its 4.0 door,
- the 8/6/2 L (arms 8 and 6, width 2) through a 4.0 and a 3.6 door in a 1-thick wall
  (its critical width is about 3.38).

Methods, each with a limit of ``--limit`` seconds (10) per plan:

- ``plan_move`` (digital and exact modes) plans what Utak does: walks, grasps, regrasps,
  pushes and turns of the sum object (the object held by Utak), every motion tested with
  TABLETOP's own contact computations, the plan replayed before it is returned. Its time
  includes all of that. Deterministic: run up to 3 times (once when it fails).
- Howden's sofa mover (``utak.compare.howden.sofa_mover``: A* backwards from the goal over
  translations of 0.5 and rotations of 5 degrees of the object alone, every action tested
  exactly). Deterministic, run as ``plan_move``.
- OMPL 2.0.1 (its Python bindings, the ``bench`` extra): RRTConnect, PRM, KPIECE1 and BIT* in
  SE(2) over the object alone, ``--seeds`` runs each. The state validity checker is
  ``utak._core.PoseCheck.free`` (the exact modes' rule: Cartesian pieces, touching is free);
  motions are checked by OMPL at every ``--ompl-step`` of vertex motion (the subspace
  weights (1, R), R the object's radius about its reference point, make OMPL's distance bound
  how far any point of the object moves). RRTConnect, PRM and KPIECE1 stop at their first
  solution, which is then simplified (``PathSimplifier.simplify``, at most 1 s, counted in
  the time; where ``simplify`` answers that its result is invalid, the unsimplified path is
  kept); BIT* stops at each improvement to time its first solution, then runs on to the
  limit (or until its length is the straight motion's, then optimal): its length is the one
  it ends with, its time the first solution's. OMPL's random
  generator is seeded once per process (``--seed``, ``RNG.setSeed``), so a run depends on
  the runs before it.

So OMPL and Howden move the object alone, free-flying; plan_move moves it held by Utak (whose
own body must pass as well) and includes Utak's walks and regrasps. The motion length is
the same measure for all: the object's reference point's path plus every rotation times R
(OMPL's path length under those weights), computed on the dense samples below.

Every returned motion is then checked densely with the same test: poses so close that no
point of the object moves more than 0.01 between them (plan_move's turns about Utak sampled
about Utak). *overlaps* counts the runs whose motion overlaps an obstacle somewhere; such a
run is not a success. Success: a plan within the limit whose motion passes that check.

    .venv/bin/python benchmarks/bench_moving_peers.py             # 3 seeds: about 6 min
    .venv/bin/python benchmarks/bench_moving_peers.py --seeds 20  # about 20 min

Prints one markdown table (BENCHMARKS.md, "Object moving").
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

import utak
from utak.compare.howden import NoPath, dense_overlaps, densify, motion_length, pose_check, sofa_mover
from utak.shape import NoPlan, plan_move

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_moving import l_world  # noqa: E402

#: How far east the goal pose lies from the start (the next room, the same rotation).
SHIFT = 24.0
#: The dense check: no point of the object moves more than this between samples.
DELTA = 0.01


@dataclass(frozen=True)
class Scene:
    name: str
    world: Any
    obj: str


SCENES = [
    Scene("square through the door (world 4)", 4, "square"),
    Scene("brick through the door (world 5)", 5, "brick"),
    Scene("L into the next room (world 7)", 7, "L"),
    Scene("L 8/6/2 through a 4.0 door", l_world(4.0), "L"),
    Scene("L 8/6/2 through a 3.6 door", l_world(3.6), "L"),
]


@dataclass
class Run:
    ok: bool  # a plan within the limit (before the dense check)
    seconds: float
    poses: np.ndarray | None = None  # the motion, densely sampled
    note: str = ""
    overlaps: bool = False  # the dense check found an overlap
    cpu: float = 0.0  # process CPU seconds to the plan


def _rot_cw(v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Vectors ``v`` (2,) turned clockwise by each angle of ``a``: (len(a), 2)."""
    s, c = np.sin(a), np.cos(a)
    return np.column_stack([v[0] * c + v[1] * s, -v[0] * s + v[1] * c])


def plan_move_motion(t: utak.Tabletop, obj: str, actions: list[tuple[Any, ...]], radius: float) -> np.ndarray:
    """The object's poses along a plan replayed on a copy of ``t``, sampled every ``DELTA`` of
    vertex motion: pushes translate it, turns rotate it about Utak."""
    run = t.copy()
    o = run.objects[obj]
    out = [np.array([o.pose])]
    for verb, *args in actions:
        x0, y0, th0 = o.pose
        pivot = np.array(run.position)
        r = getattr(run, verb)(*args)
        assert r.response == "OK", (verb, args, r.response)
        x1, y1, th1 = o.pose
        if (x1, y1, th1) == (x0, y0, th0):
            continue
        c0 = np.array([x0, y0])
        if verb == "turn":
            phi = th1 - th0
            n = max(1, math.ceil((np.hypot(*(c0 - pivot)) + radius) * abs(phi) / DELTA))
            a = phi * np.arange(1, n + 1) / n
            c = pivot + _rot_cw(c0 - pivot, a)
            seg = np.column_stack([c, th0 + a])
            assert np.allclose(seg[-1], [x1, y1, th1], atol=1e-6), (seg[-1], (x1, y1, th1))
        else:
            seg = densify(np.array([[x0, y0, th0], [x1, y1, th1]]), radius, DELTA)[1:]
        out.append(seg)
    return np.vstack(out)


def run_plan_move(t: utak.Tabletop, obj: str, goal: tuple[float, float, float], limit: float) -> Run:
    radius = pose_check(t, obj).radius
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        plan = plan_move(t, obj, goal, timeout=limit)
    except NoPlan as e:
        return Run(False, time.perf_counter() - t0, note=str(e).split(";")[0])
    dt, dc = time.perf_counter() - t0, time.process_time() - c0
    return Run(dt <= limit, dt, plan_move_motion(t, obj, plan.actions, radius), cpu=dc)


def run_howden(t: utak.Tabletop, obj: str, goal: tuple[float, float, float], limit: float) -> Run:
    check = pose_check(t, obj)
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        plan = sofa_mover(t, obj, goal, timeout=limit)
    except NoPath as e:
        return Run(False, time.perf_counter() - t0, note=str(e))
    dt, dc = time.perf_counter() - t0, time.process_time() - c0
    return Run(True, dt, densify(plan.poses, check.radius, DELTA), cpu=dc)


OMPL_PLANNERS = ("RRTConnect", "PRM", "KPIECE1", "BITstar")


def ompl_available() -> bool:
    try:
        import ompl  # noqa: F401
    except ImportError:
        return False
    return True


def ompl_setup(seed: int) -> None:
    from ompl import util as ou

    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    ou.RNG.setSeed(seed)


def run_ompl(
    planner: str, t: utak.Tabletop, obj: str, goal: tuple[float, float, float], limit: float, step: float
) -> tuple[Run, float | None]:
    """One OMPL run; also BIT*'s length at its first solution (None for the others)."""
    from ompl import base as ob
    from ompl import geometric as og

    check = pose_check(t, obj)
    radius = check.radius
    w, h = t.size
    space = ob.SE2StateSpace()
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, 0.0)
    bounds.setHigh(0, float(w))
    bounds.setLow(1, 0.0)
    bounds.setHigh(1, float(h))
    space.setBounds(bounds)
    space.setSubspaceWeight(1, radius)
    si = ob.SpaceInformation(space)
    free = check.free
    si.setStateValidityChecker(lambda s: free(s.getX(), s.getY(), s.getYaw()))
    si.setStateValidityCheckingResolution(step / space.getMaximumExtent())
    si.setup()

    def state(p: tuple[float, float, float]) -> Any:
        s = si.allocState()
        s.setX(p[0])
        s.setY(p[1])
        s.setYaw(math.remainder(p[2], 2 * math.pi))
        return s

    pdef = ob.ProblemDefinition(si)
    pdef.setStartAndGoalStates(state(t.objects[obj].pose), state(goal))
    p = getattr(og, planner)(si)
    p.setProblemDefinition(pdef)
    p.setup()
    first_len = None
    note = ""

    def poses_of(path: Any) -> np.ndarray:
        return np.array([(s.getX(), s.getY(), s.getYaw()) for s in path.getStates()])

    t0, c0 = time.perf_counter(), time.process_time()
    if planner == "BITstar":
        p.setStopOnSolnImprovement(True)
        first, first_cpu = None, 0.0
        # The straight motion's length: a solution that long is optimal, so BIT* may stop.
        s0, g0 = np.array(t.objects[obj].pose), np.array(goal)
        bound = motion_length(np.array([s0, g0]), radius) + 1e-9
        while (left := limit - (time.perf_counter() - t0)) > 0:
            p.solve(left)
            if not pdef.hasExactSolution():
                continue
            if first is None:
                first, first_cpu = time.perf_counter() - t0, time.process_time() - c0
                first_len = motion_length(poses_of(pdef.getSolutionPath()), radius)
            if p.bestCost().value() <= bound:
                break
        if first is None:
            return Run(False, time.perf_counter() - t0), None
        path = og.PathGeometric(pdef.getSolutionPath())
        dt, dc = first, first_cpu
    else:
        p.solve(limit)
        if not pdef.hasExactSolution():
            return Run(False, time.perf_counter() - t0), None
        raw = og.PathGeometric(pdef.getSolutionPath())
        path = og.PathGeometric(raw)
        if not og.PathSimplifier(si).simplify(path, min(1.0, max(0.0, limit - (time.perf_counter() - t0)))):
            # OMPL's own verdict: the simplified path "may slightly touch on an invalid region"
            # (its B-spline smoothing); keep the planner's path, every motion of it checked.
            path, note = raw, "simplify() returned an invalid path; the unsimplified one kept"
        dt, dc = time.perf_counter() - t0, time.process_time() - c0
    poses = densify(poses_of(path), radius, DELTA)
    return Run(dt <= limit, dt, poses, note=note, cpu=dc), first_len


def _secs(v: float) -> str:
    return f"{v * 1e3:.1f} ms" if v < 0.01 else f"{v * 1e3:.0f} ms" if v < 1 else f"{v:.2f} s"


def summarise(runs: list[Run], radius: float) -> tuple[str, str, str, str, int]:
    """(success, median wall time, median CPU time, median length, overlapping runs)."""
    good, bad = [], 0
    for r in runs:
        if r.ok and r.poses is not None:
            if r.overlaps:
                bad += 1
            else:
                good.append(r)
    succ = f"{len(good)}/{len(runs)}"
    if not good:
        return succ, "-", "-", "-", bad
    tm = statistics.median(r.seconds for r in good)
    cpu = statistics.median(r.cpu for r in good)
    ln = statistics.median(motion_length(r.poses, radius) for r in good if r.poses is not None)
    return succ, _secs(tm), _secs(cpu), f"{ln:.1f}", bad


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3, help="OMPL runs per planner and scene (3; 20 for the long run)")
    ap.add_argument("--seed", type=int, default=1, help="OMPL's random seed, set once")
    ap.add_argument("--limit", type=float, default=10.0, help="seconds per plan (10)")
    ap.add_argument("--ompl-step", type=float, default=0.1, help="OMPL's motion check: vertex motion between checked states")
    ap.add_argument("--scenes", type=str, default="", help="comma-separated scene numbers (1-5), default all")
    ap.add_argument("--no-ompl", action="store_true", help="leave OMPL out")
    args = ap.parse_args()
    scenes = [SCENES[int(i) - 1] for i in args.scenes.split(",")] if args.scenes else SCENES
    use_ompl = not args.no_ompl and ompl_available()
    if use_ompl:
        ompl_setup(args.seed)
    elif not args.no_ompl:
        print("(OMPL is not installed: pip install 'utak[bench]'; its rows are left out)", file=sys.stderr)

    methods: list[tuple[str, int, Callable[[utak.Tabletop, Scene, tuple[float, float, float]], Run]]] = []
    for mode in ("digital", "exact"):

        def pm(t: utak.Tabletop, s: Scene, g: tuple[float, float, float], mode: str = mode) -> Run:
            return run_plan_move(utak.Tabletop(s.world, mode=mode), s.obj, g, args.limit)

        methods.append((f"plan_move, {mode}", 3, pm))

    def howden(t: utak.Tabletop, s: Scene, g: tuple[float, float, float]) -> Run:
        return run_howden(t, s.obj, g, args.limit)

    methods.append(("Howden (0.5, 5 deg, A*)", 3, howden))
    bit_first: dict[str, list[float]] = {}
    if use_ompl:
        for name in OMPL_PLANNERS:

            def go(t: utak.Tabletop, s: Scene, g: tuple[float, float, float], name: str = name) -> Run:
                r, first = run_ompl(name, t, s.obj, g, args.limit, args.ompl_step)
                if first is not None:
                    bit_first.setdefault(s.name, []).append(first)
                return r

            methods.append((f"OMPL {name}", args.seeds, go))

    rows = []
    load0 = os.getloadavg()[0]
    jobs = [(s, m) for s in scenes for m in methods]
    for s, (label, reps, fn) in tqdm(jobs, desc="scenes x methods", leave=False):
        t = utak.Tabletop(s.world, mode="exact")
        check = pose_check(t, s.obj)
        x, y, th = t.objects[s.obj].pose
        goal = (x + SHIFT, y, th)
        runs: list[Run] = []
        deterministic = not label.startswith("OMPL")
        for _ in range(reps):
            r = fn(t, s, goal)
            hits = 0 if r.poses is None else dense_overlaps(check, r.poses, DELTA)
            r.overlaps = hits > 0
            if hits:
                tqdm.write(f"{s.name}, {label}: the motion overlaps an obstacle at {hits} of its dense samples", file=sys.stderr)
            runs.append(r)
            if deterministic and not r.ok:
                break
        succ, tm, cpu, ln, bad = summarise(runs, check.radius)
        if deterministic:
            succ = "always" if succ.split("/")[0] == succ.split("/")[1] else "never" if succ.startswith("0/") else succ
        if label == "OMPL BITstar" and s.name in bit_first:
            ln += f" (first {statistics.median(bit_first[s.name]):.1f})"
        notes = [r.note for r in runs if r.note]
        if notes:
            tqdm.write(f"{s.name}, {label}: {notes[0]} ({len(notes)} of {len(runs)} runs)", file=sys.stderr)
        rows.append(f"| {s.name} | {label} | {succ} | {tm} | {cpu} | {ln} | {bad} |")
        gc.collect()
    print(
        f"Limit {args.limit:g} s a plan (wall clock); OMPL: {args.seeds} runs a planner, seed {args.seed}, motion check "
        f"every {args.ompl_step:g}; load average {load0:.1f} at the start, {os.getloadavg()[0]:.1f} at the end."
    )
    print()
    print(f"| scene | method | success in {args.limit:g} s | median wall time to a plan | median CPU | median motion length | overlaps |")
    print("|---|---|---|---|---|---|---|")
    for row in rows:
        print(row)


if __name__ == "__main__":
    main()
