"""A browser replay viewer for recorded episodes (``utak-episode/1``): one self-contained HTML
file, no server, no network, no build step.

:func:`write_html` reads episodes (from ``utak run --episode``, ``utak repl --episode`` or the
environment) and writes a page that shows, step by step, the TABLE as it truly was (drawn
from the recorded state), Utak's retina and touch (the recorded impression), the action and
its answer, and what Utak believed: the plan and the world-model changes a ``run`` episode
records with each action. The page has play / pause / step / scrub, a speed, and a list of
the episodes to pick from; ``docs/viewer.md`` describes its panels and its JavaScript API
(``window.utakViewer``).

Every drawing is a pure function of the episode and the step. The TABLE's digital
representation (the shaded squares) is rebuilt here from each recorded pose on a tabletop
of the episode's world and checked against the recorded fingerprint; the page marks a step
where it does not match (or where the world is too large to carry its squares) and then draws
the Cartesian polygons alone.

Examples
--------
>>> import io, tempfile, utak
>>> from pathlib import Path
>>> from utak.episode import EpisodeWriter, read
>>> buf = io.StringIO()
>>> t = utak.Tabletop(7)
>>> with EpisodeWriter(buf, t, kind="repl") as w:
...     w.act(("slide", 2.0, "N"), t.slide(2.0, "N"))
>>> out = write_html([read(buf.getvalue())], Path(tempfile.mkdtemp()) / "view.html")
>>> text = out.read_text(encoding="utf-8")
>>> text.startswith("<!DOCTYPE html>"), "window.utakViewer" in text, "http" in text.split("<script")[0]
(True, True, False)
>>> table_scale(40, 40), table_scale(200, 100)
(16, 3)
"""

from __future__ import annotations

import html
import json
import re
from collections.abc import Iterable, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

from utak import _core
from utak.episode import Episode, read
from utak.render import EMPTY_RGB, GRAY_RAMP, RING_RGB, UTAK_RGB, VERGE_RGB, letter_rgb, shade, tint
from utak.tabletop import Tabletop

__all__ = ["RETINA_SCALE", "TABLE_PIXELS", "episode_data", "page", "table_scale", "write_html"]

#: The TABLE canvas is about this many pixels along the world's longer side.
TABLE_PIXELS = 640
#: Pixels per square of the TABLE canvas at most.
MAX_SCALE = 16
#: Pixels per square of the retina canvas (its 32 x 32 squares).
RETINA_SCALE = 8
#: Squares of a world times the steps of its episode beyond which the page carries no
#: digital representation (it draws the polygons alone).
MAX_TABLE_WORK = 20_000_000

# Fields of a step line the page shows in their own panels; any other is listed as "other".
_KNOWN = {"step", "action", "answer", "impression", "state", "plan", "model", "reward", "world", "line"}


def table_scale(width: int, height: int) -> int:
    """Pixels per square of the page's TABLE canvas for a world of ``width`` x ``height``
    squares: ``max(1, min(16, floor(640 / max(width, height))))``.

    A world point ``(x, y)`` is drawn at canvas pixel ``(x * scale, (height - y) * scale)``
    (north up); the canvas is ``width * scale`` by ``height * scale`` pixels.
    """
    return max(1, min(MAX_SCALE, TABLE_PIXELS // max(int(width), int(height), 1)))


def _rle(text: str) -> str:
    """Run-length code a TABLE string: each run as its character and, if longer than one,
    its length (the characters are never digits)."""
    return re.sub(r"(.)\1+", lambda m: f"{m[1]}{len(m[0])}", text)


class _Digital:
    """The digital representations of one episode, rebuilt from the recorded poses."""

    def __init__(self, ep: Episode, frames: int) -> None:
        self.ep = ep
        self.enabled = True
        size = ep.world.get("size", [0, 0])
        if float(size[0]) * float(size[1]) * frames > MAX_TABLE_WORK:
            self.enabled = False
        self.tables: list[str] = []
        self._index: dict[str, int] = {}
        self.t: Tabletop | None = None
        self.names: list[str] = []

    def world(self, world: dict[str, Any]) -> None:
        self.t = None
        if not self.enabled:
            return
        try:
            self.t = self.ep.tabletop(world)
        except (ValueError, MemoryError, OverflowError):
            return
        self.names = self.t.core.object_names()

    def table(self, st: dict[str, Any]) -> tuple[int | None, bool]:
        """The index of the TABLE at this recorded state (or None) and whether restoring the
        state gives the recorded fingerprint."""
        t = self.t
        if t is None:
            return None, False
        try:
            holding = st.get("holding")
            k = None if holding is None else self.names.index(holding)
            t.core.restore(tuple(st["position"]), float(st["heading"]), k, [tuple(p) for p in st["poses"]])
        except (ValueError, TypeError, KeyError, IndexError):
            return None, False
        exact = f"{t.fingerprint():016x}" == st.get("fingerprint")
        table = t.table
        h, w = table.shape
        flat = bytearray(table.tobytes())
        i, j = t.utak_square
        if 0 <= i < w and 0 <= j < h:
            flat[j * w + i] = ord(t.overlay)  # the square under Utak, as utak.render draws it
        code = _rle(flat.decode("latin-1"))
        if code not in self._index:
            self._index[code] = len(self.tables)
            self.tables.append(code)
        return self._index[code], exact


def _world(d: dict[str, Any]) -> dict[str, Any]:
    return {
        "name": d.get("name", ""),
        "size": d["size"],
        "verge": d.get("verge") or [],
        "objects": [{k: o.get(k) for k in ("name", "colour", "movable", "polygon")} for o in d.get("objects", [])],
    }


def episode_data(ep: Episode, name: str = "episode") -> dict[str, Any]:
    """The page's record of one episode: its header, worlds, digital TABLEs (run-length
    coded) and one frame per step (step 0 the start)."""
    records = [ep.start, *ep.steps]
    digital = _Digital(ep, len(records))
    worlds = [_world(ep.world)]
    digital.world(ep.world)
    frames = []
    for rec in records:
        action = rec.get("action")
        if "world" in rec:
            worlds.append(_world(rec["world"]))
            digital.world(rec["world"])
        st = rec["state"]
        table, exact = digital.table(st)
        imp = rec["impression"]
        frames.append(
            {
                "step": rec["step"],
                "line": rec.get("line", 2),
                "world": len(worlds) - 1,
                "new_world": "world" in rec,
                "action": action,
                "answer": rec.get("answer"),
                "retina": imp["retina"],
                "tactile": imp.get("tactile", []),
                "position": st.get("position"),
                "heading": st.get("heading"),
                "holding": st.get("holding"),
                "poses": st.get("poses", []),
                "fingerprint": st.get("fingerprint"),
                "table": table,
                "exact": exact,
                "plan": rec.get("plan"),
                "model": rec.get("model"),
                "reward": rec.get("reward"),
                "other": {k: v for k, v in rec.items() if k not in _KNOWN},
            }
        )
    return {
        "name": name,
        "kind": ep.kind,
        "task": ep.task,
        "meta": ep.meta,
        "options": ep.options,
        "end": ep.end,
        "worlds": worlds,
        "tables": digital.tables,
        "frames": frames,
    }


def _colours() -> dict[str, Any]:
    letters = {}
    for c in range(ord("A"), ord("Z") + 1):
        ch = chr(c)
        rgb = letter_rgb(ch)
        # The TABLE's squares: a light tint of the object's colour (the verge, B, dark grey).
        letters[ch] = {"rgb": list(rgb), "tint": list(VERGE_RGB if ch == "B" else tint(rgb)), "shade": list(shade(rgb))}
    return {
        "empty": list(EMPTY_RGB),
        "verge": list(VERGE_RGB),
        "utak": list(UTAK_RGB),
        "rings": {str(k): list(v) for k, v in RING_RGB.items()},
        "gray": [list(g) for g in GRAY_RAMP],
        "letters": letters,
    }


def _json_for_script(obj: Any) -> str:
    # Inside <script type="application/json"> nothing may close the element: "<" appears
    # only inside JSON strings, where \u003c means the same.
    text = json.dumps(obj, allow_nan=False, separators=(",", ":"), ensure_ascii=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029")


def _resource(name: str) -> str:
    return resources.files(__name__).joinpath(name).read_text(encoding="utf-8")


def _load(item: Episode | str | Path, n: int) -> tuple[Episode, str]:
    if isinstance(item, Episode):
        return item, f"episode {n + 1}"
    path = Path(item)
    return read(path), path.name


def page(episodes: Iterable[Episode | str | Path], names: Sequence[str] | None = None, title: str | None = None) -> str:
    """The viewer page for ``episodes`` (read episodes or paths) as HTML text.

    ``names`` labels the episodes in the page's list (default: a path's file name, or
    "episode n"); ``title`` is the page's title.
    """
    loaded = [_load(item, n) for n, item in enumerate(episodes)]
    if not loaded:
        raise ValueError("no episodes to view")
    labels = list(names) if names is not None else [name for _, name in loaded]
    if len(labels) != len(loaded):
        raise ValueError(f"{len(labels)} names for {len(loaded)} episodes")
    data = {
        "format": "utak-view/1",
        "table": {"pixels": TABLE_PIXELS, "max_scale": MAX_SCALE},
        "retina_scale": RETINA_SCALE,
        "fields": _core.retinal_fields().tolist(),
        "colours": _colours(),
        "episodes": [episode_data(ep, label) for (ep, _), label in zip(loaded, labels)],
    }
    js = _resource("viewer.js")
    if "</script" in js.lower():
        raise AssertionError("viewer.js must not contain a closing script tag")
    heading = title or ("utak view: " + (labels[0] if len(labels) == 1 else f"{len(labels)} episodes"))
    parts = {"TITLE": html.escape(heading), "CSS": _resource("viewer.css"), "JS": js, "DATA": _json_for_script(data)}
    return re.sub(r"\{\{(TITLE|CSS|JS|DATA)\}\}", lambda m: parts[m[1]], _resource("viewer.html"))


def write_html(episodes: Iterable[Episode | str | Path], out: str | Path, names: Sequence[str] | None = None, title: str | None = None) -> Path:
    """Write the viewer page for ``episodes`` to ``out`` and return its path.

    Parameters
    ----------
    episodes : iterable of Episode, str or Path
        Read episodes (:func:`utak.episode.read`) or episode files; a file that cannot be read
        raises :class:`utak.episode.EpisodeError` naming the line.
    out : str or Path
        The HTML file to write (one self-contained file: the episodes, the script and the
        style inside it; it needs no server and no network).
    names : sequence of str, optional
        Labels of the episodes in the page's list.
    title : str, optional
        The page's title.
    """
    path = Path(out)
    path.write_text(page(episodes, names, title), encoding="utf-8")
    return path

