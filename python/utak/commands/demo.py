"""``utak demo``: a short TABLETOP session on any predefined world.

Lists the predefined worlds, then steers Utak through a short session, printing the TABLE
and each command with TABLETOP's response as the REPL does (A.1): on world 7 (the default,
the paradigm problem of figure III.14) he grasps the L, pushes it north and east and turns
it; on another world with a movable object he walks to it and pushes it about three squares
(the route planned by :func:`utak.shape.plan_move` from the true world: this is a
demonstration of the actions, not of Utak's own problem solving, which ``utak run`` shows);
on a world without one he slides round a square.
"""

from __future__ import annotations

import argparse
import math
from typing import Any

import utak
from utak.repl import COMPASS, Command, format_response, lisp_number, parse
from utak.world import catalogue

#: The session on world 7, in the command language.
SESSION_7 = ("(HOLD)", "(PUSHTO 6.0 N)", "(PUSHTO 4.0 E)", "(TURND -90)", "(PUSHTO 3.0 E)", "(TURND 45)", "(LETGO)", "(SLIDE 3.0 SW)")
#: The session on a world without movable objects.
SESSION_EMPTY = ("(SLIDE 5.0 N)", "(SLIDE 5.0 E)", "(SLIDE 5.0 S)", "(SLIDE 5.0 W)", "(SLIDE 3.0 NE)")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="run a short TABLETOP session on a predefined world (default 7)")
    p.add_argument("--world", type=int, default=7, help="predefined world 0-8 (default 7)")
    p.add_argument("--mode", default="digital", choices=utak.tabletop.MODES)
    p.set_defaults(run=run)


def session(t: utak.Tabletop) -> list[Command]:
    """The demonstration's commands for the world of ``t`` (see the module docs)."""
    if t.world.name == utak.World.predefined(7).name:
        return [parse(line) for line in SESSION_7]
    movable = [o for o in t.world.objects if o.movable]
    if not movable:
        return [parse(line) for line in SESSION_EMPTY]
    obj = movable[0]
    for dx, dy in ((0, 3), (3, 0), (0, -3), (-3, 0)):
        lo, hi = obj.polygon.min(axis=0) + (dx, dy) - 0.5, obj.polygon.max(axis=0) + (dx, dy) + 0.5
        goal = [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])]
        try:
            plan = utak.shape.plan_move(t, obj.name, goal, timeout=5.0)
        except (ValueError, utak.PlanError):
            continue
        return [_command(a) for a in plan.actions]
    return [parse(line) for line in SESSION_EMPTY]


def _command(action: tuple[Any, ...]) -> Command:
    """A planned action as a command: exact arguments, the text rounded for reading."""
    verb, *args = action
    verb = verb.upper()
    if verb in ("SLIDE", "PUSHTO"):
        d, theta = float(args[0]), float(args[1])
        return Command(verb, (d, theta), f"({verb} {lisp_number(d)} {_orientation(theta)})")
    if verb == "HOLD":
        which = args[0] if args else None
        shown = "" if which is None else " " + (_orientation(which) if isinstance(which, float) else str(which))
        return Command(verb, (which,), f"(HOLD{shown})")
    if verb == "TURN":
        return Command(verb, (float(args[0]),), f"(TURN {lisp_number(float(args[0]))})")
    return Command(verb, tuple(args), f"({verb})")


def _orientation(theta: float) -> str:
    """A compass word where ``theta`` is one, else the radians as TABLETOP prints them."""
    k = theta / (math.pi / 4)
    return COMPASS[round(k) % 8] if abs(k - round(k)) < 1e-12 else lisp_number(theta)


def run(args: argparse.Namespace) -> int:
    print("Predefined worlds:")
    for n, name, description, task in catalogue():
        print(f"  {n}  {name:28} {task or '(thesis figures)'}")
    t = utak.Tabletop(args.world, mode=args.mode)
    print(f"\n(WORLD {args.world})  {t.world.name}: {t.world.description}")
    if t.world.task:
        print(f"Task (read by the user, not Utak!): {t.world.task}")
    print(t.render_ascii())
    s = utak.repl.Session(t.world, mode=args.mode)
    s.tabletop = t
    for cmd in session(t):
        r = s.act(cmd)
        print(f"* {cmd.text}\n{format_response(cmd, r)}")
    print(t.render_ascii())
    t.check_invariants()
    return 0

