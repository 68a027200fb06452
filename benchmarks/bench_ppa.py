"""PPA perceiving: the cost of one perceive step (ACC-SUB: localise, predict, compare,
accommodate, interpret) on the predefined worlds, and the world model's accuracy on seeded
random rooms, for both methods.

    .venv/bin/python benchmarks/bench_ppa.py [--worlds N] [--actions A]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

import utak
from utak.ppa import TabletopBody, WorldModel, wander
from utak.scenes import rooms

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "python"))


def step_cost(n: int, method: str, actions: int = 60) -> tuple[float, float]:
    """Median and 95th percentile milliseconds of one perceive call along a walk."""
    t = utak.Tabletop(n)
    body = TabletopBody(t)
    wm = WorldModel(method)
    rng = np.random.default_rng(n)
    times = []
    for _ in range(actions):
        r = body.retina()
        touch = body.tactile()
        t0 = time.perf_counter()
        wm.perceive(r.levels, r.fields, touch)
        times.append(time.perf_counter() - t0)
        wm.acted(body.slide(float(rng.uniform(1.5, 8)), float(rng.uniform(0, 2 * math.pi))))
    a = np.array(times) * 1e3
    return float(np.median(a)), float(np.percentile(a, 95))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--worlds", type=int, default=50)
    ap.add_argument("--actions", type=int, default=300)
    args = ap.parse_args()
    print("one perceive step, ms (median / p95 over a 60-slide walk)")
    print(f"{'world':>5} {'segments':>16} {'labelling':>16}")
    for n in range(9):
        s = step_cost(n, "segments")
        lab = step_cost(n, "labelling")
        print(f"{n:>5} {s[0]:>7.2f} / {s[1]:<6.2f} {lab[0]:>7.2f} / {lab[1]:<6.2f}")
    from test_ppa_world_model import run  # the test's oracle: truth read from the simulator

    print(f"\nseeded rooms 0..{args.worlds - 1}, {args.actions}-action exploring walks")
    print(f"{'method':>10} {'IoU 1x1/2x2 min':>16} {'mean':>7} {'IoU all fields':>15} {'calibration':>12} {'lost':>5} {'s/world':>8}")
    for method in ("segments", "labelling"):
        t0 = time.perf_counter()
        res = [run(s, method, args.actions, strict=False) for s in range(args.worlds)]
        dt = (time.perf_counter() - t0) / args.worlds
        fine = [r["fine"] for r in res]
        print(f"{method:>10} {min(fine):>16.4f} {np.mean(fine):>7.4f} {np.mean([r['all'] for r in res]):>15.4f} {np.mean([r['calibration'] for r in res]):>12.5f} {int(sum(r['lost'] for r in res)):>5} {dt:>8.2f}")


if __name__ == "__main__":
    main()
