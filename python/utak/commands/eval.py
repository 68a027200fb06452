"""``utak eval --task-family F --episodes N -o results.parquet``: a controller on N seeded
random worlds of each family, one Parquet row per episode, a summary table and figure.

The controller (``utak.ppa:Controller`` unless ``--controller module:Class``) runs on seeds
``--first-seed`` .. ``--first-seed + N - 1`` of each family (:func:`utak.task_scenes.task_scene`)
on ``--workers`` processes (``--backend local``) or Ray tasks (``--backend ray``); each
episode's ``utak-episode/1`` file goes to ``results.parquet.d/episodes/``. Re-running with the
same options skips the episodes the output already holds, so a killed run carries on where it
stopped. The summary table is printed and the figure written next to the output
(``results.png``). See docs/eval.md. Exit codes: 0 the evaluation is complete, 2 bad input
(an unknown family, a controller that cannot be loaded, an output made with other options).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from utak.commands import _args


def add_parser(sub: argparse._SubParsersAction) -> None:
    from utak.evaluate import DEFAULT_CONTROLLER, DEFAULT_MAX_ACTIONS

    p = sub.add_parser("eval", help="evaluate a controller on seeded random worlds of the task families (Parquet rows, summary)")
    p.add_argument("--task-family", required=True, metavar="F", help="a task family (utak.tasks.FAMILIES), several joined by commas, or all")
    p.add_argument("--episodes", required=True, type=_args.integer(1, 10**7), metavar="N", help="seeded worlds per family")
    p.add_argument("--first-seed", type=_args.integer(0, 2**62), default=0, help="the first seed (default 0)")
    p.add_argument("--workers", type=_args.integer(1, 4096), default=1, metavar="W", help="episodes at a time (default 1)")
    p.add_argument("--backend", choices=("local", "ray"), default="local", help="a local process pool (default) or a Ray cluster (pip install 'utak[ray]')")
    p.add_argument("--address", default=None, help="the Ray cluster's address for ray.init (default: a local cluster of --workers CPUs)")
    p.add_argument("--controller", default=DEFAULT_CONTROLLER, metavar="MODULE:CLASS", help=f"a class with the controller API (default {DEFAULT_CONTROLLER})")
    p.add_argument("--max-actions", type=_args.integer(0, 10**7), default=DEFAULT_MAX_ACTIONS, help=f"actions at most per episode (default {DEFAULT_MAX_ACTIONS})")
    p.add_argument("--noise", default=None, metavar="AMOUNT,DEGREES", help="randomised action effects, e.g. 0.05,2 (seeded by each episode's seed)")
    p.add_argument("-o", "--output", required=True, help="the results, a Parquet file (episodes in OUTPUT.d/episodes/)")
    p.add_argument("--figure", default=None, help="the summary figure (default: the output with .png)")
    p.add_argument("--no-figure", action="store_true", help="write no figure")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from utak.evaluate import evaluate, families, summary

    names = families(args.task_family)
    out = evaluate(
        names,
        args.episodes,
        args.output,
        first_seed=args.first_seed,
        workers=args.workers,
        backend=args.backend,
        address=args.address,
        controller=args.controller,
        max_actions=args.max_actions,
        noise=_args.noise(args.noise),
        progress=not args.quiet,
    )
    print(f"{out.output}: {len(out.rows)} episodes ({len(out.ran)} run now, {out.skipped} already done); controller {args.controller}")
    print(summary.text(out.rows))
    if not args.no_figure:
        path = Path(args.figure) if args.figure else out.output.with_suffix(".png")
        summary.figure(out.rows, path, title=f"utak eval: {args.controller}, {len(out.rows)} episodes")
        print(f"wrote {path}")
    return 0
