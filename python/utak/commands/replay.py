"""``utak replay FILE``: replay a recorded episode (``utak-episode/1``) bit for bit.

The episode's world and options make a fresh tabletop; its actions are taken again and every
answer, impression and true state compared with the record. Exit codes: 0 the replay matches
bit for bit, 1 it diverges (the first differing line and field are named), 2 the file cannot
be read (the line at fault is named).
"""

from __future__ import annotations

import argparse

from utak.episode import read, replay


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("replay", help="replay a recorded episode bit for bit and say where it diverges")
    p.add_argument("episode", help="a utak-episode/1 file (from utak run --episode, utak repl --episode or the env)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    ep = read(args.episode)
    r = replay(ep)
    print(f"{args.episode}: {ep.kind} episode on {ep.world.get('name', '?')!r}, {len(ep.steps)} steps: {r}")
    return 0 if r.ok else 1
