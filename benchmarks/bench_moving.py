"""Object-moving benchmark: plan_move on the thesis's tasks and on seeded doorway scenes.

Each case is planned 5 times in one process (the planner is deterministic: the same plan each
time); the table gives the median wall time and process CPU time of one plan, the actions,
grasps, the object's motion length and the states expanded. Run:

    .venv/bin/python benchmarks/bench_moving.py [--repeat 5]

Prints one markdown table (the "## Object moving" section of BENCHMARKS.md). OMPL is not run
here (see BENCHMARKS.md for what the figures are compared with).
"""

from __future__ import annotations

import argparse
import statistics
import time

from tqdm import tqdm

import utak
from utak.shape import plan_move

EAST_48 = [(25, 0.5), (47.5, 0.5), (47.5, 47.5), (25, 47.5)]
EAST_48x32 = [(25, 0.5), (47.5, 0.5), (47.5, 31.5), (25, 31.5)]


def l_world(door: float) -> utak.World:
    """The 8/6/2 L (arms 8 and 6, width 2) west of a door ``door`` wide in a 1-thick wall."""
    return utak.World.from_dict(
        {
            "format": "utak-world/1",
            "name": f"L 8/6/2, door {door}",
            "size": [48, 48],
            "verge": [[0.5, 0.5], [47.5, 0.5], [47.5, 47.5], [0.5, 47.5]],
            "objects": [
                {"name": "wall-south", "colour": "W", "polygon": [[24, 0.5], [25, 0.5], [25, 20], [24, 20]]},
                {"name": "wall-north", "colour": "W", "polygon": [[24, 20 + door], [25, 20 + door], [25, 47.5], [24, 47.5]]},
                {"name": "L", "colour": "A", "movable": True, "polygon": [[10, 10], [18, 10], [18, 12], [12, 12], [12, 16], [10, 16]]},
            ],
            "utak": {"position": [9.5, 9.5]},
        }
    )


CASES = [
    ("square into the NE corner (world 3)", 3, "square", [(30, 30), (39.5, 30), (39.5, 39.5), (30, 39.5)]),
    ("square into the next room (world 4)", 4, "square", EAST_48x32),
    ("brick through the door (world 5)", 5, "brick", EAST_48x32),
    ("brick around the corner (world 6)", 6, "brick", [(30.5, 20), (36.5, 20), (36.5, 38.5), (30.5, 38.5)]),
    ("L into the next room (world 7)", 7, "L", EAST_48),
    ("L 8/6/2 through a 4.0 door", l_world(4.0), "L", EAST_48),
    ("L 8/6/2 through a 5.0 door", l_world(5.0), "L", EAST_48),
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    print("| task | mode | median wall | median CPU | actions | grasps | motion length | expanded |")
    print("|---|---|---|---|---|---|---|---|")
    jobs = [(c, m) for c in CASES for m in ("digital", "exact")]
    for (what, world, obj, region), mode in tqdm(jobs, desc="plans", leave=False):
        t = utak.Tabletop(world, mode=mode)
        walls, cpus = [], []
        for _ in range(args.repeat):
            w0, c0 = time.perf_counter(), time.process_time()
            plan = plan_move(t, obj, region)
            walls.append(time.perf_counter() - w0)
            cpus.append(time.process_time() - c0)
        assert all(r.response == "OK" for r in plan.execute(t.copy()))
        print(
            f"| {what} | {mode} | {statistics.median(walls) * 1e3:.1f} ms | {statistics.median(cpus) * 1e3:.1f} ms "
            f"| {len(plan)} | {plan.grasps} | {plan.length:.1f} | {plan.expanded} |"
        )


if __name__ == "__main__":
    main()
