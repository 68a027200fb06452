"""``utak render``: pictures of a world (PNG) or of a recorded session (animated GIF).

    utak render 7 -o world.png                      # a predefined world or a world file
    utak render --transcript session.txt -o session.gif

Exit codes: 0 written, 2 bad arguments, an unreadable world or transcript.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from utak.commands import _args
from utak.render import render, render_transcript, save_animation
from utak.tabletop import MODES, Tabletop


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "render",
        help="draw a world and Utak's retina (PNG), or animate a session transcript (GIF)",
        description="The TABLE with its Cartesian polygons and digital squares, Utak and his heading, "
        "the 160 retinal fields, and beside it the retina's graylevels.",
    )
    p.add_argument("world", nargs="?", help="a predefined world 0-8 or a world file")
    p.add_argument("--transcript", metavar="FILE", help="a transcript (or script) written by utak repl")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="the PNG (world) or GIF (transcript) to write")
    p.add_argument("--scale", type=_args.integer(2, 64), default=None, help="pixels per TABLE square, 2 to 64 (default 12, 8 for GIFs)")
    p.add_argument("--no-fields", action="store_true", help="do not draw the retinal fields over the TABLE")
    p.add_argument("--fps", type=float, default=2.0, help="frames per second of the animation (default 2)")
    p.add_argument("--mode", default="digital", choices=MODES, help="collision mode for a world picture")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if (args.world is None) == (args.transcript is None):
        raise ValueError("give either a WORLD or --transcript FILE")
    fields = not args.no_fields
    if args.transcript is not None:
        text = Path(args.transcript).read_text(encoding="utf-8")
        frames = render_transcript(text, scale=8 if args.scale is None else args.scale, fields=fields)
        save_animation(frames, args.output, fps=args.fps)
        print(f"{args.output}: {len(frames)} frames")
        return 0
    image = render(Tabletop(args.world, mode=args.mode), scale=12 if args.scale is None else args.scale, fields=fields)
    image.save(args.output)
    print(f"{args.output}: {image.width} x {image.height}")
    return 0
