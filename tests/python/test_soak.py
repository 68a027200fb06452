"""The soak run of ``benchmarks/soak.py``, small by default.

The default run checks 2,000 random actions (times ``UTAK_DEEP``, at most 10^6) in every
collision mode with the soak's independent shapely checker; ``-m slow`` runs the full 10^6
(on every CPU). A checker that never complains proves nothing, so the checker is also shown
states it must refuse: an object moved onto another, moved off the verge, stretched, and
Utak inside a fixed object.
"""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import DEEP

import utak

_PATH = Path(__file__).resolve().parents[2] / "benchmarks" / "soak.py"


def _load() -> Any:
    spec = importlib.util.spec_from_file_location("utak_soak", _PATH)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules["utak_soak"] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


soak = _load()

FULL = 10**6
#: Actions of the default run, scaled by UTAK_DEEP (10^6 from UTAK_DEEP=500 on).
SMALL = min(FULL, 2000 * DEEP)


def _assert_clean(s: Any, actions: int) -> None:
    assert s.total.actions == actions
    assert s.violations == 0, "\n".join(s.total.example_lines())
    for mode, m in s.by_mode.items():
        assert m.actions > 0, mode
        assert m.responses["OK"] and m.responses["HIT!"] and m.responses["NIL"], (mode, m.responses)
        assert m.moves > 0, f"{mode}: no object ever moved"


def test_soak_small() -> None:
    # Episodes of 125 actions, so that even 2,000 actions cover every mode on every source.
    s = soak.soak(SMALL, seed=0, jobs=1, length=125)
    _assert_clean(s, SMALL)
    assert s.total.refused_args > 0


def test_soak_is_deterministic() -> None:
    a = soak.soak(400, seed=5, jobs=1, length=50)
    b = soak.soak(400, seed=5, jobs=1, length=50)
    c = soak.soak(400, seed=6, jobs=1, length=50)
    assert a.digest == b.digest != c.digest
    assert a.total.responses == b.total.responses


def test_plan_covers_every_mode_and_source() -> None:
    eps = soak.plan(16 * 10, seed=0, length=10)
    assert {(e.mode, e.source) for e in eps} == {(m, s) for m in utak.tabletop.MODES for s in soak.SOURCES}
    assert sum(e.actions for e in soak.plan(1001, 0, 100)) == 1001


@pytest.mark.slow
def test_soak_full() -> None:
    s = soak.soak(FULL, seed=0, jobs=os.cpu_count() or 1)
    _assert_clean(s, FULL)


# -- the checker refuses bad states --------------------------------------------------------


class _Doctored:
    """A tabletop whose core reports doctored polygons (so the checker sees a bad state)."""

    def __init__(self, t: utak.Tabletop) -> None:
        self._t = t
        self.polys: dict[int, np.ndarray] = {}
        self.pos: tuple[float, float] | None = None
        self.core = self
        self.objects, self.world, self.heading = t.objects, t.world, t.heading

    @property
    def position(self) -> tuple[float, float]:
        return self._t.position if self.pos is None else self.pos

    def object_polygon(self, k: int) -> np.ndarray:
        return self.polys.get(k, self._t.core.object_polygon(k))

    def verge(self) -> list[tuple[float, float]]:
        return self._t.core.verge()


def _checker(mode: str = "digital") -> tuple[Any, _Doctored, Any]:
    d = _Doctored(utak.Tabletop(7, mode=mode))
    stats = soak.Stats()
    return soak.Checker(d, mode, stats, "doctored"), d, stats


def test_checker_accepts_the_predefined_worlds() -> None:
    for n in range(9):
        for mode in utak.tabletop.MODES:
            stats = soak.Stats()
            soak.Checker(utak.Tabletop(n, mode=mode), mode, stats, f"world {n}")
            assert stats.violations == 0, stats.examples


@pytest.mark.parametrize(
    ("doctor", "says"),
    [
        (lambda p: p + [12.0, 0.0], "overlaps wall-south"),  # the L onto the wall (x 24..25)
        (lambda p: p + [40.0, 0.0], "outside the verge"),
        (lambda p: p * [1.0, 1.0 + 1e-8], "drifted"),
        (lambda p: p[:, ::-1] * [1.0, 1.0], "drifted"),  # mirrored: same edges, opposite area
    ],
)
def test_checker_refuses_a_doctored_object(doctor: Any, says: str) -> None:
    chk, d, stats = _checker()
    k = list(d.objects).index("L")
    d.polys[k] = doctor(d._t.core.object_polygon(k))
    chk.after("pushto", (1.0, 0.0), None, "L")
    assert stats.violations and any(says in e for e in stats.example_lines()), stats.examples


def test_checker_refuses_utak_in_a_fixed_object() -> None:
    for mode in ("digital", "exact"):
        chk, d, stats = _checker(mode)
        d.pos = (24.5, 10.0)  # inside wall-south
        chk.after("slide", (1.0, 0.0), None, None)
        assert any("inside wall-south" in e for e in stats.example_lines()), stats.examples
        assert any("refused action changed" in e for e in stats.example_lines())


def test_checker_refuses_a_moved_fixed_object() -> None:
    chk, d, stats = _checker()
    k = list(d.objects).index("wall-north")
    d.polys[k] = d._t.core.object_polygon(k) + [0.0, -0.5]
    chk.after("hold", (), None, None)
    assert any("fixed object wall-north moved" in e for e in stats.example_lines()), stats.examples
