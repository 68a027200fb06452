"""UTAK's senses through Python (SPEC §3): the retina against a numpy brute-force count,
the field geometry, touch, and the RetinalImpression object."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import utak
from utak import _core

from conftest import DEEP

COMPASS = ("N", "NE", "E", "SE", "S", "SW", "W", "NW")
OFFSETS = np.array([(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)])
FIELDS = _core.retinal_fields()


def occupied(t: _core.Tabletop | utak.Tabletop) -> np.ndarray:
    """bool (H, W): occupied squares (verge or object; Utak's square by its OVERLAY)."""
    table = np.asarray(t.table)
    occ = (table != ord(".")) & (table != ord("*"))
    if t.overlay != ".":
        i, j = t.utak_square
        occ[j, i] = True
    return occ


def oracle(t: _core.Tabletop | utak.Tabletop, i: int, j: int) -> np.ndarray:
    """Graylevels by direct count of the occupied squares of each field, square (i, j)
    counted occupied, off the TABLE counted verge: the 32x32 window is cut from the TABLE
    padded with verge and every field summed from an integral image at once."""
    occ = occupied(t)
    h, w = occ.shape
    pad = 17 + max(0, -i, -j, i - w, j - h)
    padded = np.pad(occ, pad, constant_values=True)
    win = padded[j + pad - 15 : j + pad + 17, i + pad - 15 : i + pad + 17].astype(np.int64)
    win[15, 15] = 1
    s = np.zeros((33, 33), dtype=np.int64)
    s[1:, 1:] = win.cumsum(0).cumsum(1)
    x0, y0, n = FIELDS[:, 0] + 15, FIELDS[:, 1] + 15, FIELDS[:, 2]
    k = s[y0 + n, x0 + n] - s[y0, x0 + n] - s[y0 + n, x0] + s[y0, x0]
    return np.minimum(7, 8 * k // (n * n)).astype(np.uint8)


def room(w: int, h: int, objects: list, utak_xy: tuple[float, float]) -> _core.Tabletop:
    verge = [(0.5, 0.5), (w - 0.5, 0.5), (w - 0.5, h - 0.5), (0.5, h - 0.5)]
    return _core.Tabletop((w, h), verge, objects, utak_xy, 0.0)


def test_field_table_has_three_rings_covering_32x32_once() -> None:
    f = _core.retinal_fields()
    assert f.shape == (160, 3)
    sizes = f[:, 2]
    assert (sizes[:64] == 1).all() and (sizes[64:112] == 2).all() and (sizes[112:] == 4).all()
    cover = np.zeros((32, 32), dtype=int)
    for dx, dy, n in f.tolist():
        cover[dy + 15 : dy + 15 + n, dx + 15 : dx + 15 + n] += 1
    assert (cover == 1).all()
    # Utak's square (offset 0, 0) is the south-west of the fovea's central four.
    fovea = f[:64]
    assert fovea[:, 0].min() == -3 and fovea[:, 0].max() == 4
    assert fovea[:, 1].min() == -3 and fovea[:, 1].max() == 4
    assert utak.Tabletop(7).retina().fields.tolist() == f.tolist()


def test_empty_room_sees_only_utak() -> None:
    r = room(40, 40, [], (20.5, 20.5)).retina()
    assert r.levels.dtype == np.uint8 and r.levels.shape == (160,)
    assert r.grid.shape == (32, 32) and r.grid.dtype == np.uint8
    assert r.grid[15, 15] == 7 and np.count_nonzero(r.grid) == 1
    assert r.centre == (20, 20)


def test_grid_shows_each_fields_level_on_its_squares() -> None:
    t = utak.Tabletop(7)
    r = t.retina()
    ids = np.full((32, 32), -1)
    for k, (dx, dy, n) in enumerate(r.fields.tolist()):
        ids[dy + 15 : dy + 15 + n, dx + 15 : dx + 15 + n] = k
    assert (r.grid == r.levels[ids]).all()


@pytest.mark.parametrize("n", range(9))
def test_predefined_worlds_match_the_direct_count(n: int) -> None:
    t = utak.Tabletop(n)
    w, h = t.size
    rng = np.random.default_rng(1979 + n)
    probes = np.column_stack([rng.integers(-20, w + 20, 300), rng.integers(-20, h + 20, 300)])
    for i, j in probes.tolist():
        assert t.retina_at(i, j).levels.tolist() == oracle(t, i, j).tolist(), (n, i, j)
    ui, uj = t.utak_square
    assert t.retina().levels.tolist() == oracle(t, ui, uj).tolist()


rects = st.lists(
    st.tuples(st.floats(0, 60), st.floats(0, 60), st.floats(0.2, 9), st.floats(0.2, 9), st.booleans()),
    max_size=6,
)


@settings(max_examples=150 * DEEP, deadline=None, derandomize=True, database=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(
    st.integers(4, 60),
    st.integers(4, 60),
    rects,
    st.floats(0, 1),
    st.floats(0, 1),
    st.lists(st.tuples(st.integers(-40, 100), st.integers(-40, 100)), min_size=10, max_size=10),
)
def test_random_worlds_match_the_direct_count(w: int, h: int, rs: list, ux: float, uy: float, probes: list) -> None:
    objects = []
    for k, (x, y, dx, dy, movable) in enumerate(rs):
        x0, y0 = min(x, w - 0.6), min(y, h - 0.6)
        x1, y1 = min(x0 + dx, w - 0.5), min(y0 + dy, h - 0.5)
        objects.append((f"o{k}", chr(ord("C") + k), movable, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]))
    try:
        t = room(w, h, objects, (0.5 + ux * (w - 1), 0.5 + uy * (h - 1)))
    except ValueError:
        assume(False)
        return
    ui, uj = t.utak_square
    assert t.retina().levels.tolist() == oracle(t, ui, uj).tolist()
    for i, j in probes:
        assert t.retina_at(i, j).levels.tolist() == oracle(t, i, j).tolist()


@pytest.mark.parametrize("seed", range(6))
def test_catalogue_worlds_match_the_direct_count(seed: int) -> None:
    # Random worlds of the shared catalogue (rotated L, stick, U, sliver, stars), probed at
    # every square of the TABLE and a margin around it.
    from conftest import random_world

    rng = np.random.default_rng(seed)
    t = utak.Tabletop(utak.World.from_dict(random_world(rng, int(rng.integers(12, 40)), int(rng.integers(12, 40)), 12)))
    w, h = t.size
    for j in range(-3, h + 3):
        for i in range(-3, w + 3):
            assert t.retina_at(i, j).levels.tolist() == oracle(t, i, j).tolist(), (seed, i, j)


def test_impressions_follow_a_session_of_actions() -> None:
    # Random actions in world 7 (grasp, push, turn, let go, slide); the overlay case included.
    t = utak.Tabletop(7)
    rng = np.random.default_rng(3)
    for _ in range(300):
        a = rng.integers(6)
        d, o = float(rng.uniform(-4, 6)), COMPASS[rng.integers(8)]
        [lambda: t.slide(d, o), lambda: t.hold(), lambda: t.pushto(d, o), lambda: t.turnd(d * 10), lambda: t.letgo(), lambda: t.slide(d, o)][a]()
        ui, uj = t.utak_square
        assert t.retina().levels.tolist() == oracle(t, ui, uj).tolist()
        table = np.pad(np.asarray(t.table), 1, constant_values=ord("B"))
        felt = [chr(table[uj + 1 + dj, ui + 1 + di]) for di, dj in OFFSETS.tolist()]
        assert t.tactile() == felt


def test_tactile_order_is_n_ne_e_se_s_sw_w_nw() -> None:
    for k, (di, dj) in enumerate(OFFSETS.tolist()):
        x, y = 5 + di, 5 + dj
        t = room(11, 11, [("cube", "C", True, [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)])], (5.5, 5.5))
        want = ["."] * 8
        want[k] = "C"
        assert t.tactile() == want, COMPASS[k]


def test_tactile_feels_the_verge_off_the_table() -> None:
    t = _core.Tabletop((3, 3), [(0, 0), (3, 0), (3, 3), (0, 3)], [], (0.5, 0.5), 0.0)
    assert t.tactile() == [".", ".", ".", "B", "B", "B", "B", "B"]


def test_retinal_impression_value_semantics() -> None:
    t = utak.Tabletop(7)
    r = t.retina()
    assert r == t.copy().retina() and hash(r) == hash(t.copy().retina())
    assert pickle.loads(pickle.dumps(r)) == r
    assert len(r) == 160
    same = _core.RetinalImpression(r.levels.tolist(), r.centre)
    assert same == r and (same.grid == r.grid).all()
    levels = r.levels  # a copy: writing to it does not change the impression
    levels[:] = 0
    assert r.levels[27] == 7


@pytest.mark.parametrize(
    ("levels", "fault"),
    [([0] * 159, "159 graylevels given"), ([0] * 159 + [8], "graylevel 8 of field 159")],
)
def test_retinal_impression_refuses_bad_levels(levels: list[int], fault: str) -> None:
    with pytest.raises(ValueError, match=fault):
        _core.RetinalImpression(levels)


def test_impression_of_a_given_window_equals_the_retina() -> None:
    # A predicted impression (ACC-SUB) from an occupancy window equals what the retina sees.
    t = utak.Tabletop(7)
    rng = np.random.default_rng(11)
    occ = np.pad(occupied(t), 40, constant_values=True)
    for _ in range(50):
        i, j = (int(v) for v in rng.integers(0, 48, 2))
        win = occ[j + 40 - 15 : j + 40 + 17, i + 40 - 15 : i + 40 + 17].copy()
        win[15, 15] = True
        r = _core.RetinalImpression.from_window(win, (i, j))
        assert r == t.retina_at(i, j)
    rand = rng.random((32, 32)) < 0.3
    assert _core.RetinalImpression.from_window(rand).levels.tolist() == _levels_by_count(rand).tolist()
    with pytest.raises(ValueError, match=r"shape \[31, 32\]"):
        _core.RetinalImpression.from_window(np.zeros((31, 32), dtype=bool))


def _levels_by_count(win: np.ndarray) -> np.ndarray:
    return np.array(
        [min(7, 8 * int(win[dy + 15 : dy + 15 + n, dx + 15 : dx + 15 + n].sum()) // (n * n)) for dx, dy, n in FIELDS.tolist()],
        dtype=np.uint8,
    )
