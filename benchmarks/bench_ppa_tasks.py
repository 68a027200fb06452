"""PPA planning and acting: the controller on seeded random worlds of every task family
(SPEC §8), exact and with randomised action effects, and the cost of one cycle on the
predefined worlds.

Per family: success (the judge on the true table), claims the judge refuses (must be 0),
actions used against an omniscient planner's (SPLAN's first plan made on the true world:
SHAPE routes for Utak, ``plan_move`` for the object), HIT! answers, re-plans, and the world
model's IoU with the truth over the squares it has seen, at the end.

    .venv/bin/python benchmarks/bench_ppa_tasks.py [--seeds 50] [--push-seeds 20] [--jobs 2] [--families a,b]
"""

from __future__ import annotations

import argparse
import math
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np
from tqdm import tqdm

import utak
from utak.evaluate.runner import play
from utak.ppa import Controller, TabletopBody
from utak.ppa.projection import Projection
from utak.ppa.splan import SPlan
from utak.ppa.tree import Node
from utak.task_scenes import task_scene
from utak.tasks import FAMILIES, occupied, parse

NOISE = (0.05, math.radians(2))


def omniscient(world: Any, text: str) -> int | None:
    """Actions of SPLAN's first plan made on the true world (None if it makes none)."""
    t = utak.Tabletop(world)
    occ = occupied(t)
    objects = {}
    polygons = {}
    for name, o in t.objects.items():
        if o.movable:
            sq = frozenset(o.squares)
            xs, ys = [s[0] for s in sq], [s[1] for s in sq]
            from utak.ppa.tree import shape_word

            objects[name] = Node(name, (min(xs), min(ys), max(xs) + 1, max(ys) + 1), [], sq, shape_word(sq), 1.0)
            polygons[name] = np.asarray(o.polygon, float)
    p = Projection(occ, np.ones(occ.shape, np.float32), (0, 0), tuple(t.position), objects, polygons)
    task = parse(text)
    sp = SPlan(task)
    sp.inspected = set(objects)
    total = 0
    plan = sp.decide(p, False)
    if plan.kind == "move":
        total += len(plan.actions) + (0 if plan.route is None else len(plan.route) - 1)
    elif plan.kind == "walk" and plan.route is not None:
        total += len(plan.route) - 1
        if task.ret or task.round is not None:
            total *= 2  # out and back round the object
    else:
        return None
    return total


def episode(args: tuple[str, int, bool]) -> dict[str, Any]:
    """One seeded world of ``family``: the shared runner of ``utak eval``
    (:func:`utak.evaluate.runner.play`, not recorded) and the omniscient planner's actions."""
    family, seed, noisy = args
    row, _ = play(family, seed, max_actions=400, noise=NOISE if noisy else None, record=False)
    world, text = task_scene(family, seed)
    dt = row["time"]
    return dict(
        family=family, seed=seed, noisy=noisy, ok=row["success"], claimed=row["claimed"], false=row["claimed"] and not row["success"],
        actions=row["actions"], hits=row["hits"], replans=row["replans"], iou=row["iou"], omni=omniscient(world, text),
        ms=1e3 * dt / max(row["actions"], 1), seconds=dt,
    )


def cycle_cost() -> None:
    print("one perceive-plan-act cycle on the predefined worlds, ms (median / p95 over the run)")
    print(f"{'world':>5} {'median':>7} {'p95':>7} {'actions':>8}  task")
    for n in range(8):
        world = utak.World.predefined(n)
        t = utak.Tabletop(world)
        times: list[float] = []
        last = [time.perf_counter()]

        def on_cycle(cycle: Any, model: Any) -> None:
            now = time.perf_counter()
            times.append(now - last[0])
            last[0] = now

        run = Controller(world.task).run(TabletopBody(t), max_actions=400, on_cycle=on_cycle)
        a = np.array(times) * 1e3
        print(f"{n:>5} {np.median(a):>7.2f} {np.percentile(a, 95):>7.2f} {run.actions:>8}  {world.task}{'' if run.done else ' (not done)'}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seeds", type=int, default=50, help="worlds per go family")
    ap.add_argument("--push-seeds", type=int, default=None, help="worlds per push family (default: --seeds)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--families", default=",".join(FAMILIES))
    ap.add_argument("--no-cycles", action="store_true")
    args = ap.parse_args()
    if not args.no_cycles:
        cycle_cost()
    fams = args.families.split(",")
    def seeds(f: str) -> int:
        return args.seeds if f.startswith("go") or args.push_seeds is None else args.push_seeds

    jobs = [(f, s, noisy) for noisy in (False, True) for f in fams for s in range(seeds(f))]
    with ProcessPoolExecutor(args.jobs) as ex:
        res = list(tqdm(ex.map(episode, jobs, chunksize=1), total=len(jobs), unit="episode"))
    print(f"\nseeded worlds per family: {args.seeds} (go), {seeds('push-room')} (push); noise: {NOISE[0]:.0%} of the amount, {math.degrees(NOISE[1]):.0f} degrees")
    print(f"{'family':>20} {'noise':>5} {'success':>8} {'false':>6} {'actions':>8} {'omni':>5} {'HIT!':>5} {'replans':>8} {'IoU':>6} {'ms/act':>7} {'s/ep':>6}")
    for noisy in (False, True):
        for f in fams:
            rs = [r for r in res if r["family"] == f and r["noisy"] == noisy]
            if not rs:
                continue
            omni = [r["omni"] for r in rs if r["omni"] is not None]
            print(
                f"{f:>20} {'yes' if noisy else 'no':>5} {sum(r['ok'] for r in rs) / len(rs):>8.0%} {sum(r['false'] for r in rs):>6}"
                f" {np.mean([r['actions'] for r in rs]):>8.1f} {np.mean(omni) if omni else float('nan'):>5.1f} {np.mean([r['hits'] for r in rs]):>5.1f}"
                f" {np.mean([r['replans'] for r in rs]):>8.1f} {np.mean([r['iou'] for r in rs]):>6.3f} {np.median([r['ms'] for r in rs]):>7.1f} {np.mean([r['seconds'] for r in rs]):>6.2f}"
            )


if __name__ == "__main__":
    main()
