"""The public Python API of TABLETOP: names, directions, errors, copies, pickling."""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pytest

import utak


@pytest.fixture
def l_world() -> utak.Tabletop:
    return utak.Tabletop(utak.World.predefined(7))


def test_compass_words_equal_radians() -> None:
    for k, word in enumerate(["N", "NE", "E", "SE", "S", "SW", "W", "NW"]):
        a, b = utak.Tabletop(0), utak.Tabletop(0)
        ra, rb = a.slide(3.0, word.lower()), b.slide(3.0, k * math.pi / 4)
        assert ra.achieved == rb.achieved
        assert a.position == pytest.approx(b.position, abs=1e-12)


def test_negative_distance_moves_backwards() -> None:
    t = utak.Tabletop(0)
    x, y = t.position
    r = t.slide(-2.0, "N")
    assert r.achieved == -2.0 and r.response == "OK"
    assert t.position == pytest.approx((x, y - 2.0))


def test_refused_actions_answer_nil_and_change_nothing(l_world: utak.Tabletop) -> None:
    t = l_world
    before = t.fingerprint()
    for r in (t.pushto(3.0, "N"), t.turn(0.5), t.letgo()):
        assert r.response == "NIL" and r.achieved == 0.0
    assert t.fingerprint() == before
    assert t.hold().response == "OK" and t.holding == "L"
    held = t.fingerprint()
    assert t.slide(1.0, "S").response == "NIL" and t.hold().response == "NIL"
    assert t.fingerprint() == held


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda t: t.slide(float("nan"), "N"), "slide: argument distance"),
        (lambda t: t.slide(1.0, "UP"), 'slide: direction "UP"'),
        (lambda t: t.pushto(1.0, "north-ish"), "pushto: direction"),
        (lambda t: t.turn(float("inf")), "turn: argument angle"),
        (lambda t: t.hold("north"), "hold:"),
    ],
)
def test_bad_arguments_name_the_fault_and_change_nothing(l_world: utak.Tabletop, call, needle: str) -> None:
    before = l_world.fingerprint()
    with pytest.raises(ValueError, match=needle):
        call(l_world)
    assert l_world.fingerprint() == before


def test_bad_mode_is_refused() -> None:
    with pytest.raises(ValueError, match='mode "fast"'):
        utak.Tabletop(0, mode="fast")


def test_copy_is_independent(l_world: utak.Tabletop) -> None:
    t = l_world
    t.hold()
    c = t.copy()
    c.pushto(5.0, "N")
    assert c.fingerprint() != t.fingerprint()
    assert not np.array_equal(c.objects["L"].polygon, t.objects["L"].polygon)
    assert copy.deepcopy(t).fingerprint() == t.fingerprint()


def test_pickle_restores_the_exact_state(l_world: utak.Tabletop) -> None:
    t = l_world
    t.hold()
    for step in range(20):
        t.pushto(0.7, step * 0.31)
        t.turnd(7.0 * (-1) ** step)
    t2 = pickle.loads(pickle.dumps(t))
    assert t2.fingerprint() == t.fingerprint()
    assert t2.holding == "L"
    np.testing.assert_array_equal(t2.objects["L"].polygon, t.objects["L"].polygon)
    # and it goes on identically
    assert t2.pushto(3.0, "E").achieved == t.pushto(3.0, "E").achieved
    assert t2.fingerprint() == t.fingerprint()


def test_restore_refuses_impossible_poses(l_world: utak.Tabletop) -> None:
    t = l_world
    pos, heading, holding, poses = t.core.poses()
    k = t.core.object_names().index("L")
    bad = list(poses)
    bad[k] = (0.0, 13.5, 0.0)  # onto the wall
    before = t.fingerprint()
    with pytest.raises(ValueError, match="restore"):
        t.core.restore(pos, heading, holding, bad)
    assert t.fingerprint() == before


def test_table_codes_and_utak_view(l_world: utak.Tabletop) -> None:
    t = l_world
    table = t.table
    w, h = t.size
    assert table.shape == (h, w) and table.dtype == np.uint8
    i, j = t.utak.square
    assert chr(table[j, i]) == "*"
    assert chr(table[0, 0]) == "B"
    assert {chr(c) for c in np.unique(table)} == {"*", ".", "A", "B", "W"}
    assert set(t.objects["L"].squares) == {(i, j) for j, i in zip(*np.nonzero(table == ord("A")))}
    text = t.render_ascii().splitlines()
    assert len(text) == h and text[h - 1 - j][i] == "*"


def test_modes_agree_far_from_obstacles() -> None:
    results = {m: utak.Tabletop(0, mode=m).slide(10.0, 0.4).achieved for m in utak.tabletop.MODES}
    assert set(results.values()) == {10.0}
