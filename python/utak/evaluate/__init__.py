"""Batch evaluation (``utak eval``): a controller on seeded random worlds of the task families,
one Parquet row per episode, resumable, on a process pool or a Ray cluster.

* :mod:`utak.evaluate.runner`: one episode, a pure function of (family, seed, controller,
  max_actions, noise) (:func:`play`, :func:`run_episode`), and the controller API
  (:func:`load_controller`);
* :mod:`utak.evaluate.backends`: the ``local`` process pool and the ``ray`` backend;
* :mod:`utak.evaluate.store`: the Parquet output, written one part per finished episode and
  merged at the end, so that a kill loses at most the episodes in flight;
* :mod:`utak.evaluate.summary`: the summary table and figure.

:func:`evaluate` ties them together; docs/eval.md describes the command, the row schema,
resumability, the backends and the controller API.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from utak.evaluate.runner import (
    DEFAULT_CONTROLLER,
    DEFAULT_MAX_ACTIONS,
    ControllerError,
    iou,
    load_controller,
    play,
    run_episode,
)
from utak.evaluate.store import COLUMNS, VOLATILE, Store, read_rows

__all__ = [
    "COLUMNS",
    "DEFAULT_CONTROLLER",
    "DEFAULT_MAX_ACTIONS",
    "VOLATILE",
    "ControllerError",
    "Evaluation",
    "evaluate",
    "families",
    "iou",
    "load_controller",
    "play",
    "read_rows",
    "run_episode",
]


@dataclass
class Evaluation:
    """What :func:`evaluate` did: the output file, every row it now holds (sorted by family
    and seed), the ``(family, seed)`` episodes run this time and how many were skipped as
    already done."""

    output: Path
    rows: list[dict[str, Any]]
    ran: list[tuple[str, int]] = field(default_factory=list)
    skipped: int = 0


def families(spec: str) -> list[str]:
    """A ``--task-family`` value: a family of :data:`utak.tasks.FAMILIES`, several joined by
    commas, or ``all``.

    >>> families("go-room,go-corner")
    ['go-room', 'go-corner']
    >>> len(families("all"))
    10
    >>> families("go-rooms")
    Traceback (most recent call last):
    ...
    ValueError: task family 'go-rooms': expected all or one of go-corner, go-room, go-object, go-round-return, push-corner, push-room, push-door, push-around-corner, push-l-room, go-round-corner
    """
    from utak.tasks import FAMILIES

    if spec == "all":
        return list(FAMILIES)
    out: list[str] = []
    for name in (s.strip() for s in spec.split(",")):
        if name not in FAMILIES:
            raise ValueError(f"task family {name!r}: expected all or one of {', '.join(FAMILIES)}")
        if name not in out:
            out.append(name)
    return out


def _describe(controller: str, max_actions: int, noise: tuple[float, float] | None) -> str:
    return f"controller {controller}, max_actions {max_actions}, noise {'none' if noise is None else f'{noise[0]},{noise[1]} rad'}"


def evaluate(
    family: str | Sequence[str],
    episodes: int,
    output: str | Path,
    *,
    first_seed: int = 0,
    workers: int = 1,
    backend: str = "local",
    address: str | None = None,
    controller: str = DEFAULT_CONTROLLER,
    max_actions: int = DEFAULT_MAX_ACTIONS,
    noise: tuple[float, float] | None = None,
    progress: bool = False,
) -> Evaluation:
    """Run ``controller`` on seeds ``first_seed .. first_seed + episodes - 1`` of every
    family, skipping the episodes ``output`` already holds, and merge the rows into
    ``output`` (Parquet; episode files in ``output.d/episodes/``).

    Parameters
    ----------
    family
        A ``--task-family`` value (:func:`families`) or a list of family names.
    episodes
        Seeds per family.
    workers
        Episodes at a time (processes for ``local``, tasks in flight for ``ray``).
    backend, address
        ``"local"`` or ``"ray"`` (``address``: the cluster's, for ``ray.init``).
    controller, max_actions, noise
        What each episode runs (:func:`utak.evaluate.runner.play`). A resumed output must
        have been made with the same: otherwise ``ValueError``.
    progress
        Show a progress bar (tqdm, on standard error).

    Raises
    ------
    ControllerError
        ``controller`` cannot be loaded (before any episode).
    ValueError
        A bad argument, or ``output`` holds episodes run otherwise.
    """
    from tqdm import tqdm  # type: ignore[import-untyped]

    from utak.evaluate import backends

    names = families(family) if isinstance(family, str) else families(",".join(family))
    for what, v, lo in (("episodes", episodes, 0), ("first_seed", first_seed, 0), ("workers", workers, 1), ("max_actions", max_actions, 0)):
        if isinstance(v, bool) or not isinstance(v, int) or v < lo:
            raise ValueError(f"{what}: {v!r} must be an integer >= {lo}")
    if backend not in backends.BACKENDS:
        raise ValueError(f"backend {backend!r}: expected one of {', '.join(backends.BACKENDS)}")
    if address and backend != "ray":
        raise ValueError("an address is for the ray backend (--backend ray)")
    if noise is not None:
        noise = (float(noise[0]), float(noise[1]))
    load_controller(controller)  # a bad spec fails here, before any episode
    store = Store(output)
    done = store.load()
    want = (controller, max_actions, None if noise is None else noise[0], None if noise is None else noise[1])
    for r in done.values():
        have = tuple(r[c] for c in ("controller", "max_actions", "noise_amount", "noise_direction"))
        if have != want:
            raise ValueError(
                f"{store.path} holds episodes run with {_describe(r['controller'], r['max_actions'], None if r['noise_amount'] is None else (r['noise_amount'], r['noise_direction']))};"
                f" this run asks for {_describe(controller, max_actions, noise)}: choose another -o"
            )
    todo: list[tuple[str, int, str, int, tuple[float, float] | None]] = []
    skipped = 0
    for f in names:
        for seed in range(first_seed, first_seed + episodes):
            row = done.get((f, seed))
            if row is not None and (row["episode"] is None or (store.path.parent / row["episode"]).exists()):
                skipped += 1
            else:
                todo.append((f, seed, controller, max_actions, noise))
    ran: list[tuple[str, int]] = []
    if todo:
        results = backends.run(backend, todo, workers, address)  # Ray starts here, before the bar
        try:
            with tqdm(total=len(todo), unit="episode", disable=not progress, desc="utak eval") as bar:
                for row, text in results:
                    store.add(row, text)
                    ran.append((row["family"], row["seed"]))
                    bar.update()
        finally:
            close = getattr(results, "close", None)
            if close is not None:
                close()  # stop the pool or the Ray tasks on an error or a Ctrl-C
    rows = store.merge()
    return Evaluation(store.path, rows, ran, skipped)
