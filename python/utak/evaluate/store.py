"""The results of a batch evaluation on disk: one Parquet file, written so that a kill loses at
most the episodes in flight.

For an output ``results.parquet`` the working folder ``results.parquet.d/`` beside it holds

* ``episodes/<family>-<seed>.jsonl``: each finished episode's ``utak-episode/1`` file (kept);
* ``parts/<family>-<seed>.parquet``: a one-row Parquet file per finished episode, written
  after its episode file (removed once merged).

Every file is written to a temporary name in its folder and renamed (:func:`os.replace`),
so a part exists only whole and only once its episode file is whole. :meth:`Store.merge`
writes ``results.parquet`` (the rows it had, the parts, one row per ``(family, seed)``,
sorted) the same way and then removes ``parts/``: a kill at any moment leaves either the
old or the new ``results.parquet`` and the parts, from which the next run carries on.

A row's ``episode`` is the episode file's path relative to the folder of
``results.parquet`` (``results.parquet.d/episodes/go-room-00007.jsonl``).
"""

from __future__ import annotations

import shutil
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from utak.errors import optional
from utak.evaluate.runner import episode_name, write_atomic

#: The row schema: (column, Arrow type name). See docs/eval.md.
COLUMNS: tuple[tuple[str, str], ...] = (
    ("family", "string"),
    ("seed", "int64"),
    ("controller", "string"),
    ("max_actions", "int64"),
    ("noise_amount", "float64"),
    ("noise_direction", "float64"),
    ("success", "bool"),
    ("claimed", "bool"),
    ("actions", "int64"),
    ("hits", "int64"),
    ("replans", "int64"),
    ("iou", "float64"),
    ("why", "string"),
    ("verdict", "string"),
    ("time", "float64"),
    ("episode", "string"),
)
#: The columns that say how the episodes were run: a resumed run must ask for the same.
CONFIG = ("controller", "max_actions", "noise_amount", "noise_direction")
#: The columns that vary between runs of the same episode (left out of equality checks).
VOLATILE = ("time",)


def _pa() -> Any:
    return optional("pyarrow", "eval", "utak eval")


def _pq() -> Any:
    return optional("pyarrow.parquet", "eval", "utak eval")


def schema() -> Any:
    """The Arrow schema of :data:`COLUMNS`."""
    pa = _pa()
    return pa.schema([(name, getattr(pa, "bool_" if kind == "bool" else kind)()) for name, kind in COLUMNS])


def read_rows(path: str | Path) -> list[dict[str, Any]]:
    """The rows of a results file (or a part), as dicts."""
    table = _pq().read_table(str(path))
    missing = [c for c, _ in COLUMNS if c not in table.column_names]
    if missing:
        raise ValueError(f"{path}: not a utak eval results file (no column {', '.join(missing)})")
    return list(table.select([c for c, _ in COLUMNS]).to_pylist())


def write_rows(path: str | Path, rows: Iterable[dict[str, Any]]) -> None:
    """Write rows (dicts with :data:`COLUMNS`) to a Parquet file, atomically."""
    pa, pq = _pa(), _pq()
    table = pa.Table.from_pylist([{c: r.get(c) for c, _ in COLUMNS} for r in rows], schema=schema())
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    write_atomic(path, sink.getvalue().to_pybytes())


def key(row: dict[str, Any]) -> tuple[str, int]:
    return (str(row["family"]), int(row["seed"]))


class Store:
    """The output ``path`` (``results.parquet``) and its working folder ``path.d/``."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.folder = self.path.with_name(self.path.name + ".d")
        self.episodes = self.folder / "episodes"
        self.parts = self.folder / "parts"

    def episode_file(self, family: str, seed: int) -> Path:
        return self.episodes / episode_name(family, seed)

    def relative(self, p: Path) -> str:
        """``p`` as a row's ``episode`` names it: relative to the output's folder."""
        return p.relative_to(self.path.parent).as_posix()

    def load(self) -> dict[tuple[str, int], dict[str, Any]]:
        """Every finished episode's row: those of the output file, then the parts (which win).
        A part that cannot be read (a disk that lost it) is removed and its episode counts as
        not done; an output file that cannot be read is an error (it is never overwritten)."""
        rows: dict[tuple[str, int], dict[str, Any]] = {}
        if self.path.exists():
            try:
                for r in read_rows(self.path):
                    rows[key(r)] = r
            except (OSError, ValueError) as e:  # pyarrow's errors are ValueError or OSError
                raise ValueError(f"{self.path}: cannot read the results ({e}); move it away or choose another -o") from None
        if self.parts.is_dir():
            for p in sorted(self.parts.glob(".*.tmp")):
                p.unlink(missing_ok=True)  # a kill in the middle of writing a part
            for p in sorted(self.parts.glob("*.parquet")):
                try:
                    for r in read_rows(p):
                        rows[key(r)] = r
                except (OSError, ValueError):
                    p.unlink(missing_ok=True)
        if self.episodes.is_dir():
            for p in self.episodes.glob(".*.tmp"):
                p.unlink(missing_ok=True)
        return rows

    def add(self, row: dict[str, Any], episode: str | None) -> dict[str, Any]:
        """Record one finished episode: its episode file, then its part. Returns the row with
        ``episode`` set."""
        family, seed = key(row)
        row = dict(row)
        if episode is not None:
            self.episodes.mkdir(parents=True, exist_ok=True)
            path = self.episode_file(family, seed)
            write_atomic(path, episode)
            row["episode"] = self.relative(path)
        self.parts.mkdir(parents=True, exist_ok=True)
        write_rows(self.parts / f"{family}-{seed:05d}.parquet", [row])
        return row

    def merge(self) -> list[dict[str, Any]]:
        """Write the output file from what it had and the parts, then remove the parts.
        Returns the rows, sorted by family and seed."""
        rows = sorted(self.load().values(), key=key)
        if self.parts.is_dir() or not self.path.exists():
            self.path.parent.mkdir(parents=True, exist_ok=True)
            write_rows(self.path, rows)
            shutil.rmtree(self.parts, ignore_errors=True)
        return rows
