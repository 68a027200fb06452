"""Recorded episodes: the versioned JSON-lines format ``utak-episode/1``.

An episode file is UTF-8 text, one JSON object per line:

line 1, the header::

    {"format": "utak-episode/1", "kind": "env" | "run" | "repl",
     "world": {... a utak-world/1 world ...},
     "options": {"mode": "digital", "epsilon": 0.01, "noise": null | [amount, radians], "seed": 0},
     "task": "Push the square into the north-east corner" | null, "meta": {...}}

line 2, the start (``step`` 0): what Utak senses and the true state before any action::

    {"step": 0, "impression": {"retina": [160 graylevels 0-7], "tactile": ["." x 8]},
     "state": {"position": [x, y], "heading": h, "holding": null | "name",
               "poses": [[theta, dx, dy], ...], "fingerprint": "16 hex digits"}}

then one line per action (``step`` 1, 2, ...)::

    {"step": k, "action": ["slide", 3.0, "NE"],
     "answer": {"response": "OK", "intended": 3.0, "achieved": 3.0, "direction": 0.785..., "object": null},
     "impression": {...}, "state": {...},
     "plan": "optional text", "model": "optional text", "reward": optional number}

a line ``{"step": k, "world": {...}}`` (the REPL's ``(WORLD n)``) starts a new tabletop, and
an optional last line ``{"end": {"success": true, "why": "..."}}`` closes the episode.

Actions are ``[verb, *arguments]`` exactly as :class:`utak.Tabletop`'s methods take them
(``hold`` with ``null``, a compass word, radians or a colour letter). Floats are written with
Python's shortest round-trip repr, so :func:`replay` reproduces an episode bit for bit from its
world, options and actions, and names the first line where it does not.

Examples
--------
>>> import io, utak
>>> from utak.episode import EpisodeWriter, read, replay
>>> buf = io.StringIO()
>>> t = utak.Tabletop(7)
>>> with EpisodeWriter(buf, t, kind="repl") as w:
...     w.act(("hold", None), t.hold())
...     w.act(("pushto", 2.0, "N"), t.pushto(2.0, "N"))
>>> episode = read(buf.getvalue())
>>> [s["answer"]["response"] for s in episode.steps]
['OK', 'OK']
>>> replay(episode).ok
True
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from utak.tabletop import Tabletop
from utak.world import World, WorldError

FORMAT = "utak-episode/1"
KINDS = ("env", "run", "repl")
VERBS = ("slide", "hold", "letgo", "pushto", "turn", "turnd")


class EpisodeError(ValueError):
    """An episode file that cannot be read: ``line`` (1-based) and what is wrong there."""

    def __init__(self, line: int, message: str) -> None:
        self.line = line
        super().__init__(f"episode line {line}: {message}")


# -- what is recorded ---------------------------------------------------------------------
def impression(t: Tabletop) -> dict[str, Any]:
    """Utak's senses now: the 160 graylevels and the 8 tactile colours."""
    return {"retina": [int(v) for v in t.retina().levels], "tactile": list(t.tactile())}


def state(t: Tabletop) -> dict[str, Any]:
    """The true movable state now (exact floats) and the bit-exact fingerprint."""
    pos, heading, holding, poses = t.core.poses()
    return {
        "position": [pos[0], pos[1]],
        "heading": heading,
        "holding": None if holding is None else t.core.object_names()[holding],
        "poses": [list(p) for p in poses],
        "fingerprint": f"{t.fingerprint():016x}",
    }


def answer(r: Any) -> dict[str, Any]:
    """An action's answer as a dict."""
    return {
        "response": r.response,
        "intended": r.intended,
        "achieved": r.achieved,
        "direction": r.direction,
        "object": r.object,
    }


def _options(t: Tabletop) -> dict[str, Any]:
    noise = t._noise
    return {
        "mode": t.mode,
        "epsilon": t.epsilon,
        "noise": None if noise is None else [noise.amount, noise.direction],
        "seed": 0 if noise is None else noise.seed,
    }


def _dumps(obj: Any) -> str:
    return json.dumps(obj, allow_nan=False, separators=(",", ":"))


class EpisodeWriter:
    """Write an episode as it happens: the header and the start at once, then one line per
    action (:meth:`act`; :meth:`note` adds the plan or world model to the last one).

    Parameters
    ----------
    out : path or text stream
        Where to write (a path is opened and closed by the writer).
    t : Tabletop
        The tabletop at the start of the episode (its world, options and state are recorded).
    kind : {"env", "run", "repl"}
        Who recorded it.
    task : str, optional
        The task in English.
    meta : dict, optional
        Anything JSON-able (the controller, the seed of a scene, ...).
    """

    def __init__(self, out: str | Path | IO[str], t: Tabletop, kind: str, task: str | None = None, meta: dict[str, Any] | None = None) -> None:
        if kind not in KINDS:
            raise ValueError(f"kind {kind!r}: expected one of {KINDS}")
        self._own = isinstance(out, (str, Path))
        self._out: IO[str] = open(out, "w", encoding="utf-8") if isinstance(out, (str, Path)) else out  # noqa: SIM115
        self._t = t
        self._step = 0
        self._pending: dict[str, Any] | None = None
        header = {"format": FORMAT, "kind": kind, "world": t.world.to_dict(), "options": _options(t), "task": task, "meta": meta or {}}
        self._write(header)
        self._write({"step": 0, "impression": impression(t), "state": state(t)})

    def _write(self, obj: dict[str, Any]) -> None:
        self._out.write(_dumps(obj) + "\n")

    def _flush(self) -> None:
        if self._pending is not None:
            self._write(self._pending)
            self._pending = None

    def act(self, action: tuple[Any, ...], result: Any) -> None:
        """Record an action just taken on the tabletop and its answer."""
        self._flush()
        verb, *args = action
        if verb not in VERBS:
            raise ValueError(f"action {verb!r}: expected one of {VERBS}")
        self._step += 1
        self._pending = {
            "step": self._step,
            "action": [verb, *args],
            "answer": answer(result),
            "impression": impression(self._t),
            "state": state(self._t),
        }

    def note(self, **fields: Any) -> None:
        """Add ``plan=``, ``model=``, ``reward=`` ... to the last action's line."""
        if self._pending is not None:
            self._pending.update({k: v for k, v in fields.items() if v is not None})

    def world(self, t: Tabletop) -> None:
        """A new tabletop from here on (the REPL's ``(WORLD n)``)."""
        self._flush()
        self._t = t
        self._step += 1
        self._write({"step": self._step, "world": t.world.to_dict(), "impression": impression(t), "state": state(t)})

    def end(self, success: bool | None = None, why: str = "") -> None:
        """Close the episode with its outcome."""
        self._flush()
        self._write({"end": {"success": success, "why": why}})
        self.close(ended=True)

    def close(self, ended: bool = False) -> None:
        """Flush and, for a path, close the file."""
        self._flush()
        if self._own and not self._out.closed:
            self._out.close()

    def __enter__(self) -> EpisodeWriter:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


# -- reading ------------------------------------------------------------------------------
@dataclass
class Episode:
    """A read episode: the header's fields, the start, the steps (action lines and world
    lines, in order, each with its ``line`` number) and the end (or None)."""

    kind: str
    world: dict[str, Any]
    options: dict[str, Any]
    task: str | None
    meta: dict[str, Any]
    start: dict[str, Any]
    steps: list[dict[str, Any]] = field(default_factory=list)
    end: dict[str, Any] | None = None

    def tabletop(self, world: dict[str, Any] | None = None) -> Tabletop:
        """A fresh tabletop at the episode's start (or on ``world`` with its options)."""
        o = self.options
        noise = None if o.get("noise") is None else tuple(o["noise"])
        return Tabletop(World.from_dict(world or self.world), mode=o["mode"], epsilon=o["epsilon"], noise=noise, seed=o.get("seed", 0))


def _require(obj: dict[str, Any], key: str, kind: type | tuple[type, ...], line: int, what: str) -> Any:
    if key not in obj:
        raise EpisodeError(line, f"{what} has no field {key!r}")
    v = obj[key]
    if not isinstance(v, kind) or isinstance(v, bool):
        raise EpisodeError(line, f"{what} field {key!r} has the wrong type ({type(v).__name__})")
    return v


def _lines(text: str) -> Iterator[tuple[int, dict[str, Any]]]:
    if text and not text.endswith("\n"):
        # A file cut off mid-line: its last line is not a complete record.
        last = text.count("\n") + 1
        raise EpisodeError(last, "the file ends in the middle of a line (truncated?)")
    for n, raw in enumerate(text.splitlines(), start=1):
        try:
            obj = json.loads(raw)
        except RecursionError:
            raise EpisodeError(n, "nested too deeply") from None
        except json.JSONDecodeError as e:
            raise EpisodeError(n, f"not valid JSON ({e.msg} at column {e.colno})") from None
        if not isinstance(obj, dict):
            raise EpisodeError(n, f"expected a JSON object, got {type(obj).__name__}")
        yield n, obj


def read(source: str | Path) -> Episode:
    """Read an episode from its text or a path; every fault is an :class:`EpisodeError`
    naming the line.
    """
    if isinstance(source, Path) or (isinstance(source, str) and "\n" not in source and not source.startswith("{")):
        try:
            text = Path(source).read_text(encoding="utf-8")
        except UnicodeDecodeError as e:
            raise EpisodeError(1, f"not UTF-8 text ({e.reason} at byte {e.start})") from None
    else:
        text = str(source)
    lines = list(_lines(text))
    if not lines:
        raise EpisodeError(1, "the file is empty")
    n, head = lines[0]
    if head.get("format") != FORMAT:
        raise EpisodeError(n, f"format {str(head.get('format'))[:40]!r} is not {FORMAT!r}")
    kind = _require(head, "kind", str, n, "the header")
    if kind not in KINDS:
        raise EpisodeError(n, f"kind {kind[:20]!r} is not one of {KINDS}")
    world = _require(head, "world", dict, n, "the header")
    try:
        World.from_dict(world)
    except WorldError as e:
        raise EpisodeError(n, f"the world: {e}") from None
    options = _require(head, "options", dict, n, "the header")
    for key, kinds in (("mode", str), ("epsilon", (int, float))):
        _require(options, key, kinds, n, "the header's options")
    task = head.get("task")
    if task is not None and not isinstance(task, str):
        raise EpisodeError(n, "the header field 'task' must be a string or null")
    if len(lines) < 2:
        raise EpisodeError(n + 1, "no start line (step 0) after the header")
    n, start = lines[1]
    if start.get("step") != 0:
        raise EpisodeError(n, "the start line must have step 0")
    _check_record(start, n, action=False)
    ep = Episode(kind, world, options, task, head.get("meta") or {}, start)
    expected = 1
    for n, rec in lines[2:]:
        if ep.end is not None:
            raise EpisodeError(n, "a line after the end line")
        if "end" in rec:
            ep.end = _require(rec, "end", dict, n, "the end line")
            continue
        step = _require(rec, "step", int, n, "a step line")
        if step != expected:
            raise EpisodeError(n, f"step {step} where step {expected} was expected")
        expected += 1
        if "world" in rec:
            try:
                World.from_dict(rec["world"])
            except WorldError as e:
                raise EpisodeError(n, f"the world: {e}") from None
            _check_record(rec, n, action=False)
        else:
            _check_record(rec, n, action=True)
        rec["line"] = n
        ep.steps.append(rec)
    return ep


def _check_record(rec: dict[str, Any], n: int, action: bool) -> None:
    what = "the step line" if action else "the start line"
    if action:
        act = _require(rec, "action", list, n, what)
        if not act or act[0] not in VERBS:
            raise EpisodeError(n, f"action {str(act)[:60]} does not start with one of {VERBS}")
        _require(rec, "answer", dict, n, what)
    imp = _require(rec, "impression", dict, n, what)
    retina = _require(imp, "retina", list, n, "the impression")
    if len(retina) != 160:
        raise EpisodeError(n, f"the retina has {len(retina)} graylevels, not 160")
    st = _require(rec, "state", dict, n, what)
    _require(st, "fingerprint", str, n, "the state")


# -- replaying ----------------------------------------------------------------------------
@dataclass
class Replay:
    """The outcome of :func:`replay`: ``ok``, and where it first diverged (``line``, the
    ``field`` that differs, ``recorded`` and ``replayed`` values)."""

    ok: bool
    steps: int
    line: int | None = None
    field: str | None = None
    recorded: Any = None
    replayed: Any = None

    def __str__(self) -> str:
        if self.ok:
            return f"replayed {self.steps} steps bit for bit"
        return f"diverges at line {self.line}: {self.field} recorded {_short(self.recorded)}, replayed {_short(self.replayed)}"


def _short(v: Any) -> str:
    text = json.dumps(v) if not isinstance(v, str) else repr(v)
    return text if len(text) <= 120 else text[:117] + "..."


def _first_difference(recorded: Any, replayed: Any, path: str) -> tuple[str, Any, Any] | None:
    if isinstance(recorded, dict) and isinstance(replayed, dict):
        for k in recorded:
            d = _first_difference(recorded[k], replayed.get(k), f"{path}.{k}")
            if d:
                return d
        return None
    if isinstance(recorded, float) and isinstance(replayed, float) and math.isnan(recorded) and math.isnan(replayed):
        return None
    return None if recorded == replayed else (path, recorded, replayed)


def replay(episode: Episode | str | Path) -> Replay:
    """Replay an episode's actions from its world and options on a fresh tabletop and
    compare every answer, impression and state with the record.

    Returns
    -------
    Replay
        ``ok`` when everything matched bit for bit; otherwise the first line that differs.
    """
    ep = episode if isinstance(episode, Episode) else read(episode)
    t = ep.tabletop()
    d = _first_difference(ep.start["state"], state(t), "state") or _first_difference(ep.start["impression"], impression(t), "impression")
    if d:
        return Replay(False, 0, 2, *d)
    for k, rec in enumerate(ep.steps, start=1):
        if "world" in rec:
            t = ep.tabletop(rec["world"])
            got: dict[str, Any] = {"impression": impression(t), "state": state(t)}
        else:
            verb, *args = rec["action"]
            try:
                r = getattr(t, verb)(*args)
            except (ValueError, TypeError) as e:
                return Replay(False, k - 1, rec["line"], "action", rec["action"], f"refused: {e}")
            got = {"answer": answer(r), "impression": impression(t), "state": state(t)}
        for key in got:
            d = _first_difference(rec[key], got[key], key)
            if d:
                return Replay(False, k - 1, rec["line"], *d)
    return Replay(True, len(ep.steps))
