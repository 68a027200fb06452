"""``utak path WORLD --from X,Y --to X,Y -o path.png``: skeletal path-finding on a world.

Projects the world onto a screen, finds up to ``--k`` topologically distinct routes, prints
each one's length and description (figure V.12), and draws the skeleton, the routes as laid
and their tightened paths over the world. Exit codes: 0 a route was found, 1 none exists,
2 bad input.
"""

from __future__ import annotations

import argparse

import utak
from utak.commands import _args
from utak.shape import Screen, find_path
from utak.shape.draw import picture


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("path", help="find and draw skeletal routes between two points (SHAPE, V.3)")
    p.add_argument("world", help="a predefined world number 0-8 or a world file")
    p.add_argument("--from", dest="start", type=_args.point, required=True, metavar="X,Y", help="start point")
    p.add_argument("--to", dest="goal", type=_args.point, required=True, metavar="X,Y", help="destination point")
    p.add_argument("-o", "--output", default=None, help="PNG to write (default: print only)")
    p.add_argument("-k", "--k", type=_args.integer(1, 64), default=3, help="topologically distinct routes (default 3)")
    p.add_argument("--resolution", type=_args.positive, default=1.0, help="screen cells per TABLE square (default 1, as Screen.from_world)")
    p.add_argument("--radius", type=float, default=0.0, help="move a circle of this radius (default 0: a point)")
    p.add_argument("--tighten", choices=("exact", "thesis", "none"), default="exact", help="rope-tightening (default exact)")
    p.add_argument("--skeleton", choices=("skel3",), default="skel3", help="skeleton to search: the thesis's SKEL-3 without step points, pruned at bay 4 (the only one)")
    p.add_argument("--refine", type=_args.integer(0, 101), default=0, help="re-project where objects touch this many times finer (IV.4.5; default 0: off)")
    p.add_argument("--scale", type=_args.integer(1, 64), default=None, help="pixels per screen cell (1 to 64; default: the picture about 800 pixels wide)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    spec: int | str = int(args.world) if str(args.world).isdigit() else args.world
    world = utak.World.coerce(spec)
    scr = Screen.from_world(world, resolution=args.resolution, skeleton=args.skeleton, refine=args.refine)
    routes = find_path(scr, args.start, args.goal, k=args.k, radius=args.radius, tighten=args.tighten)
    for n, r in enumerate(routes, start=1):
        print(f"route {n}: length {r.length:.3f} (laid {r.skeletal_length:.3f}), clearance {r.clearance:.3f}")
        print(f"  {r.description}")
    if not routes:
        print("no route")
    if args.output:
        picture(scr, routes, scale=args.scale, start=args.start, goal=args.goal).save(args.output)
        print(f"wrote {args.output}")
    return 0 if routes else 1
