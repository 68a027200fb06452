"""``utak demo``: the main job on the built-in default world.

Loads the paradigm problem of figure III.14 (world 7: the L-shaped object and the doorway),
lists the predefined worlds, and steers Utak through a short session (grasp the L, push it
north and east, turn it), printing the TABLE and each response as TABLETOP does.
"""

from __future__ import annotations

import argparse

import utak
from utak.world import catalogue

SESSION = (("hold", ()), ("pushto", (6.0, "N")), ("pushto", (4.0, "E")), ("turnd", (-90.0,)),
           ("pushto", (3.0, "E")), ("turnd", (45.0,)), ("letgo", ()), ("slide", (3.0, "SW")))


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="run a short session on the default world (world 7)")
    p.add_argument("--world", type=int, default=7, help="predefined world 0-8 (default 7)")
    p.add_argument("--mode", default="digital", choices=utak.tabletop.MODES)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    print("Predefined worlds:")
    for n, name, description, task in catalogue():
        print(f"  {n}  {name:28} {task or '(thesis figures)'}")
    t = utak.Tabletop(args.world, mode=args.mode)
    print(f"\n(WORLD {args.world})  {t.world.name}: {t.world.description}")
    if t.world.task:
        print(f"Task (read by the user, not Utak!): {t.world.task}")
    print(t.render_ascii())
    for name, params in SESSION:
        r = getattr(t, name)(*params)
        shown = " ".join(str(p) for p in params)
        print(f"({name.upper()}{' ' + shown if shown else ''})  ->  {r.response}  achieved {r.achieved:.5g}")
    print(t.render_ascii())
    t.check_invariants()
    return 0
