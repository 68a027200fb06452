"""``utak view FILE... [-o view.html]``: a browser replay viewer for recorded episodes.

Writes one self-contained HTML file (no server, no network) that replays the episodes
(``utak-episode/1``, from ``utak run --episode``, ``utak repl --episode`` or the environment):
the TABLE as it truly was, Utak's retina and touch, the action and its answer, the plan and
the world-model changes, with play / pause / step / scrub, a speed and a list of the
episodes (docs/viewer.md). Exit codes: 0 written, 2 a file cannot be read (the file and the
line at fault are named).
"""

from __future__ import annotations

import argparse

from utak.episode import EpisodeError, read


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("view", help="write a self-contained HTML page that replays recorded episodes in a browser")
    p.add_argument("episodes", nargs="+", metavar="FILE", help="utak-episode/1 files (from utak run --episode, utak repl --episode or the env)")
    p.add_argument("-o", "--output", default="view.html", help="the HTML file to write (default view.html)")
    p.add_argument("--title", default=None, help="the page's title")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from utak.view import write_html

    episodes = []
    for path in args.episodes:
        try:
            episodes.append(read(path))
        except EpisodeError as e:
            raise ValueError(f"{path}: {e}") from None
    names = [str(p) for p in args.episodes]
    out = write_html(episodes, args.output, names=names, title=args.title)
    steps = sum(len(ep.steps) for ep in episodes)
    print(f"wrote {out}: {len(episodes)} episode{'s' if len(episodes) != 1 else ''}, {steps} steps")
    return 0
