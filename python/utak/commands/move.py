"""``utak move WORLD --object NAME --into X0,Y0,X1,Y1 -o plan.gif``: plan an object's move.

Plans with :func:`utak.shape.plan_move` (object moving, V.4.1) to bring the object wholly into
a goal region (``--into``: a rectangle ``X0,Y0,X1,Y1`` or a polygon ``X,Y X,Y X,Y ...``) or to a
pose (``--to X Y THETA``, THETA in degrees clockwise), prints the actions in the command
language of A.1, and draws the plan as an animated GIF: the table, the object's trail, the
grasps and the goal. Exit codes: 0 a plan, 1 no plan exists, 2 bad input.
"""

from __future__ import annotations

import argparse
import math

import utak
from utak.commands import _args
from utak.render import save_animation
from utak.shape import NoPlan, plan_move


def _region(text: str) -> list[tuple[float, float]]:
    try:
        parts = text.replace(";", " ").split()
        if len(parts) == 1:
            x0, y0, x1, y1 = (float(v) for v in parts[0].split(","))
            return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        pts = [tuple(float(v) for v in p.split(",")) for p in parts]
    except ValueError as e:
        raise argparse.ArgumentTypeError(f"{text!r} is neither X0,Y0,X1,Y1 nor points X,Y X,Y X,Y ...") from e
    if len(pts) < 3 or any(len(p) != 2 for p in pts):
        raise argparse.ArgumentTypeError(f"{text!r}: a polygon needs at least three points X,Y")
    return [(p[0], p[1]) for p in pts]


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("move", help="plan and draw an object's move to a region or pose (object moving, V.4.1)")
    p.add_argument("world", help="a predefined world number 0-8 or a world file")
    p.add_argument("--object", required=True, help="the movable object's name")
    goal = p.add_mutually_exclusive_group(required=True)
    goal.add_argument("--into", type=_region, metavar="X0,Y0,X1,Y1", help="goal region: a rectangle, or a polygon 'X,Y X,Y X,Y ...'")
    goal.add_argument("--to", type=float, nargs=3, metavar=("X", "Y", "THETA"), help="goal pose: vertex mean at X,Y, rotation THETA degrees clockwise")
    p.add_argument("--mode", choices=("digital", "thesis1979", "exact", "focus"), default="digital", help="TABLETOP's collision mode (default digital)")
    p.add_argument("--timeout", type=float, default=None, help="seconds of search at most")
    p.add_argument("-o", "--output", default=None, help="GIF (or PNG of the last frame) to write")
    p.add_argument("--scale", type=_args.integer(2, 64), default=8, help="pixels per TABLE square, 2 to 64 (default 8)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    spec: int | str = int(args.world) if str(args.world).isdigit() else args.world
    t = utak.Tabletop(utak.World.coerce(spec), mode=args.mode)
    goal = args.into if args.into is not None else (args.to[0], args.to[1], math.radians(args.to[2]))
    try:
        plan = plan_move(t, args.object, goal, timeout=args.timeout)
    except NoPlan as e:
        print(f"no plan: {e}")
        return 1
    print(f"{len(plan)} actions, {plan.grasps} grasp(s), motion length {plan.length:.2f}, walk {plan.walk:.2f}")
    for verb, *a in plan.actions:
        if verb in ("slide", "pushto"):
            print(f"({verb.upper()} {a[0]:.4f} {a[1]:.4f})")
        elif verb == "turn":
            print(f"(TURND {math.degrees(a[0]):.4f})")
        elif verb == "hold":
            print(f"(HOLD {a[0]:.4f})")
        else:
            print(f"({verb.upper()})")
    if args.output:
        frames = plan.frames(t, goal if args.into is not None else None, scale=args.scale)
        if str(args.output).lower().endswith(".png"):
            frames[-1].save(args.output)
        else:
            save_animation(frames, args.output, fps=3.0)
        print(f"wrote {args.output}")
    return 0
