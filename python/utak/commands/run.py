"""``utak run --world N --task "..." [-o run.gif] [--seed S]``: Utak solves a task on his own.

The PPA controller (:class:`utak.ppa.Controller`) gets a body (actions and senses only) on
the chosen world and the task in English; each cycle is printed as figure IV.2 prints it
(impression, world-model changes, plan, act). At the end the task's judge
(:class:`utak.tasks.Judge`), which looks at the true table, says whether the task is done.
``-o`` writes an animation: the true table beside what Utak believes (coloured by confidence)
with his plan. Exit codes: 0 the judge finds the task done, 1 not, 2 bad input (an unknown
word, an object the world has not got) before any action.
"""

from __future__ import annotations

import argparse
from typing import Any

import utak
from utak.commands import _args
from utak.ppa import Controller, TabletopBody
from utak.tasks import Judge, parse


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="Utak solves a task by perceiving, planning and acting (PPA, chapter IV)")
    p.add_argument("--world", default="2", help="a predefined world 0-8 or a world file (default 2, situation S-1)")
    p.add_argument("--task", default=None, help="the task in English (default: the world's own task)")
    p.add_argument("--noise", default=None, metavar="AMOUNT,DEGREES", help="randomised action effects, e.g. 0.05,2")
    p.add_argument("--seed", type=int, default=0, help="seed of the noise (default 0)")
    p.add_argument("--method", choices=("segments", "labelling"), default="segments", help="how the world model accommodates (default segments)")
    p.add_argument("--max-actions", type=_args.integer(1, 10**7), default=500, help="actions at most (default 500)")
    p.add_argument("-o", "--output", default=None, help="GIF (or PNG of the last frame) of the run")
    p.add_argument("--episode", default=None, metavar="FILE", help="record the run as a utak-episode/1 file (see utak replay)")
    p.add_argument("--scale", type=_args.integer(2, 64), default=6, help="pixels per square in the pictures, 2 to 64 (default 6)")
    p.add_argument("--quiet", action="store_true", help="print only the outcome (a progress bar instead of the cycles)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    spec: int | str = int(args.world) if str(args.world).isdigit() else args.world
    world = utak.World.coerce(spec)
    text = args.task or world.task
    if not text:
        raise ValueError(f"world {world.name!r} has no task of its own: give --task")
    task = parse(text)
    noise = _args.noise(args.noise)
    t = utak.Tabletop(world, noise=noise, seed=args.seed)
    judge = Judge(task, t)  # an object the world cannot have fails here, before any action
    path: list[tuple[float, float]] = []
    episode = None
    if args.episode:
        from utak.episode import EpisodeWriter

        meta = {"controller": "utak.ppa.Controller", "method": args.method, "max_actions": args.max_actions}
        episode = EpisodeWriter(args.episode, t, kind="run", task=task.text, meta=meta)
    body = TabletopBody(t, trace=path, episode=episode)
    frames: list[Any] = []
    if args.output:
        from utak.render import check_picture

        w, h = t.size
        check_picture(f"an animation of up to {args.max_actions} frames", 2 * w * args.scale, h * args.scale, args.max_actions)

    def on_cycle(cycle: Any, model: Any) -> None:
        if not args.quiet:
            print(cycle.text())
        if episode is not None and cycle.action:
            episode.note(plan=cycle.plan, model="\n".join(cycle.changes) or None, cycle=cycle.number)
        if args.output:
            frames.append(_frame(t, model, controller, cycle, args.scale))

    controller = Controller(task, method=args.method, noise=noise or (0.0, 0.0))
    print(f"TASK: {task.text}\nGOAL: {task.goal}")
    out = controller.run(body, max_actions=args.max_actions, progress=args.quiet, on_cycle=on_cycle)
    verdict = judge(t, path)
    print(f"{'DONE' if out.done else 'STOPPED'}: {out.why}")
    print(f"{out.actions} actions, {out.hits} HIT!, {out.nils} NIL, {out.plans} plans, {out.replans} re-plans")
    print(f"JUDGE (the true table): {'achieved' if verdict.ok else 'not achieved'}: {verdict.why}")
    if episode is not None:
        episode.end(success=verdict.ok, why=verdict.why)
        print(f"recorded {args.episode}")
    if args.output and frames:
        from utak.render import save_animation

        if str(args.output).lower().endswith(".png"):
            frames[-1].save(args.output)
        else:
            save_animation(frames, args.output, fps=4.0)
        print(f"wrote {args.output}")
    return 0 if verdict.ok else 1


def _frame(t: Any, model: Any, controller: Controller, cycle: Any, scale: int) -> Any:
    from utak.ppa.picture import belief_image, side_by_side
    from utak.ppa.projection import Projection
    from utak.render import render

    w, h = t.size
    truth = render(t, scale=scale, fields=False, legend=False).crop((0, 0, w * scale, h * scale))
    plan = controller.last_plan
    belief = belief_image(Projection.of(model), scale=scale, plan=plan)
    return side_by_side(truth, belief, f"cycle {cycle.number}: {cycle.plan}")
