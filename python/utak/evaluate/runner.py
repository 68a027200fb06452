"""One episode of a batch evaluation: a pure function of (family, seed, controller,
max_actions, noise).

:func:`play` builds the seeded world of the family (:func:`utak.task_scenes.task_scene`),
constructs the controller on its task, runs it on a :class:`~utak.ppa.TabletopBody` (recording
a ``utak-episode/1`` episode in memory), lets the family's judge look at the true table, and
returns the row and the episode's text. :func:`run_episode` does the same and writes the
episode file into a folder. Everything in the row but ``time`` (wall seconds of the
controller's run) is the same on every machine and in every process for the same arguments.

The controller API (see docs/eval.md): a class named ``"module:Class"``, constructed as
``Class(task)`` with the parsed :class:`utak.tasks.Task` (``Class(task, noise=(amount,
radians))`` when the actions are noisy), whose ``run(body, max_actions=N)`` returns an object
with ``done``, ``actions``, ``hits`` and ``replans`` (``why`` and ``model`` are read when it
has them).

>>> load_controller("utak.ppa:Controller").__name__
'Controller'
>>> load_controller("utak.ppa")
Traceback (most recent call last):
...
utak.evaluate.runner.ControllerError: controller 'utak.ppa': expected module:Class, e.g. 'utak.ppa:Controller'
>>> row, text = play("go-corner", 0)
>>> row["family"], row["seed"], row["success"], row["actions"] > 0, text.startswith('{"format":"utak-episode/1"')
('go-corner', 0, True, True, True)
"""

from __future__ import annotations

import importlib
import io
import os
import time
from pathlib import Path
from typing import Any

import numpy as np

#: The controller ``utak eval`` runs unless told otherwise.
DEFAULT_CONTROLLER = "utak.ppa:Controller"
#: Actions at most per episode unless told otherwise (as benchmarks/bench_ppa_tasks.py).
DEFAULT_MAX_ACTIONS = 400
#: What a controller's ``run`` must return (attributes).
RESULT_FIELDS = ("done", "actions", "hits", "replans")


class ControllerError(ValueError):
    """A controller named ``module:Class`` that cannot be loaded, or that breaks the
    controller API; the message names the spec and what is wrong."""


def load_controller(spec: str) -> Any:
    """The class named by ``"module:Class"`` (``Class`` may be dotted: ``mod:Outer.Inner``).

    Raises
    ------
    ControllerError
        The spec is not ``module:Class``, the module does not import, it has no such
        attribute, or the attribute is not a class with a ``run`` method.
    """
    if not isinstance(spec, str) or spec.count(":") != 1 or not all(spec.split(":")):
        raise ControllerError(f"controller {spec!r}: expected module:Class, e.g. {DEFAULT_CONTROLLER!r}")
    module_name, attr = spec.split(":")
    try:
        obj: Any = importlib.import_module(module_name)
    except ImportError as e:
        raise ControllerError(f"controller {spec!r}: cannot import module {module_name!r} ({e})") from None
    except Exception as e:  # the module itself is broken: say so, with its error
        raise ControllerError(f"controller {spec!r}: importing module {module_name!r} failed: {type(e).__name__}: {e}") from None
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise ControllerError(f"controller {spec!r}: module {module_name!r} has no attribute {attr!r}")
        obj = getattr(obj, part)
    if not isinstance(obj, type):
        raise ControllerError(f"controller {spec!r}: {attr!r} is a {type(obj).__name__}, not a class")
    if not callable(getattr(obj, "run", None)):
        raise ControllerError(f"controller {spec!r}: class {attr!r} has no run(body, max_actions=...) method")
    return obj


def iou(model: Any, t0: Any, t: Any) -> float:
    """The world model's occupancy against the true table's, over the squares the model has
    seen (intersection over union; 1.0 when both are empty). ``t0`` is the tabletop at the
    start (the model's frame is Utak's starting square), ``t`` at the end."""
    from utak.tasks import occupied

    grid, (i0, j0) = model.occupancy()
    seen = model.seen()
    si, sj = t0.utak_square
    occ = occupied(t)
    h, w = occ.shape
    jj, ii = np.nonzero(seen)
    ti, tj = ii + i0 + si, jj + j0 + sj
    inside = (ti >= 0) & (tj >= 0) & (ti < w) & (tj < h)
    truth = np.ones(ii.size, bool)
    truth[inside] = occ[tj[inside], ti[inside]]
    belief = grid[jj, ii]
    union = (truth | belief).sum()
    return float((truth & belief).sum() / union) if union else 1.0


def episode_name(family: str, seed: int) -> str:
    """The episode file's name for ``family`` and ``seed``: ``go-room-00007.jsonl``."""
    return f"{family}-{seed:05d}.jsonl"


def play(
    family: str,
    seed: int,
    controller: str = DEFAULT_CONTROLLER,
    max_actions: int = DEFAULT_MAX_ACTIONS,
    noise: tuple[float, float] | None = None,
    record: bool = True,
) -> tuple[dict[str, Any], str | None]:
    """Run one episode; return its row and the recorded episode's text (None without
    ``record``).

    Parameters
    ----------
    family, seed
        The world: :func:`utak.task_scenes.task_scene` ``(family, seed)``.
    controller
        ``"module:Class"`` of a class with the controller API (module docs).
    max_actions
        Actions at most.
    noise
        Randomised action effects ``(amount, radians)`` for the tabletop (seeded with
        ``seed``), passed to the controller as ``noise=``; None: exact actions.
    record
        Record the episode (``utak-episode/1``); the row's ``episode`` is None either way
        (the caller names the file).

    Returns
    -------
    row : dict
        ``family, seed, controller, max_actions, noise_amount, noise_direction, success``
        (the judge on the true table), ``claimed`` (the controller's ``done``), ``actions,
        hits, replans, iou`` (None when the result has no world ``model``), ``why`` (the
        controller's), ``verdict`` (the judge's), ``time`` (wall seconds of ``run``),
        ``episode`` (None).
    """
    import utak
    from utak.episode import EpisodeWriter
    from utak.ppa import TabletopBody
    from utak.task_scenes import task_scene
    from utak.tasks import Judge, parse

    cls = load_controller(controller)
    if isinstance(max_actions, bool) or not isinstance(max_actions, int) or max_actions < 0:
        raise ValueError(f"max_actions: {max_actions!r} must be a non-negative integer")
    world, text = task_scene(family, seed)
    t = utak.Tabletop(world, noise=noise, seed=seed)
    t0 = t.copy()
    task = parse(text)
    judge = Judge(task, t)
    path: list[tuple[float, float]] = []
    buf = io.StringIO() if record else None
    writer = None
    if buf is not None:
        meta = {"controller": controller, "family": family, "seed": int(seed), "max_actions": max_actions}
        writer = EpisodeWriter(buf, t, kind="run", task=task.text, meta=meta)
    body = TabletopBody(t, trace=path, episode=writer)
    ctrl = cls(task) if noise is None else cls(task, noise=noise)
    start = time.perf_counter()
    result = ctrl.run(body, max_actions=max_actions)
    seconds = time.perf_counter() - start
    missing = [f for f in RESULT_FIELDS if not hasattr(result, f)]
    if missing:
        raise ControllerError(f"controller {controller!r}: the result of run() ({type(result).__name__}) has no {', '.join(missing)}")
    verdict = judge(t, path)
    model = getattr(result, "model", None)
    score = iou(model, t0, t) if callable(getattr(model, "occupancy", None)) and callable(getattr(model, "seen", None)) else None
    if writer is not None:
        writer.end(success=bool(verdict.ok), why=verdict.why)
    row: dict[str, Any] = {
        "family": family,
        "seed": int(seed),
        "controller": controller,
        "max_actions": max_actions,
        "noise_amount": None if noise is None else float(noise[0]),
        "noise_direction": None if noise is None else float(noise[1]),
        "success": bool(verdict.ok),
        "claimed": bool(result.done),
        "actions": int(result.actions),
        "hits": int(result.hits),
        "replans": int(result.replans),
        "iou": score,
        "why": str(getattr(result, "why", "")),
        "verdict": str(verdict.why),
        "time": seconds,
        "episode": None,
    }
    return row, None if buf is None else buf.getvalue()


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and
    :func:`os.replace`: a kill leaves either the old file or the whole new one."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    if isinstance(data, str):
        tmp.write_text(data, encoding="utf-8")
    else:
        tmp.write_bytes(data)
    os.replace(tmp, path)


def run_episode(
    family: str,
    seed: int,
    controller: str = DEFAULT_CONTROLLER,
    max_actions: int = DEFAULT_MAX_ACTIONS,
    noise: tuple[float, float] | None = None,
    episode_dir: str | Path | None = None,
) -> dict[str, Any]:
    """:func:`play`, writing the episode file into ``episode_dir`` (made if missing) as
    :func:`episode_name`; the row's ``episode`` is then that file's path. Without
    ``episode_dir`` nothing is recorded."""
    row, text = play(family, seed, controller, max_actions, noise, record=episode_dir is not None)
    if episode_dir is not None and text is not None:
        folder = Path(episode_dir)
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / episode_name(family, seed)
        write_atomic(path, text)
        row["episode"] = str(path)
    return row


def play_job(job: tuple[str, int, str, int, tuple[float, float] | None]) -> tuple[dict[str, Any], str | None]:
    """:func:`play` of one ``(family, seed, controller, max_actions, noise)`` job, recorded
    (what the backends send to their workers)."""
    family, seed, controller, max_actions, noise = job
    return play(family, seed, controller, max_actions, noise, record=True)
