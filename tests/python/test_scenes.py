"""Seeded random worlds (utak.scenes): validity, spacing, the doorway, connectivity, Utak's
start, the mix of shapes, determinism and argument checking.

Every spacing check reads the digital TABLE the core builds (``Tabletop(world).table`` and
each object's squares), not the generator's own bookkeeping; a few worlds are also checked
against the shapely oracle of conftest.
"""

from __future__ import annotations

import json
import math
import time
from typing import Any

import numpy as np
import pytest
from conftest import oracle_table
from scipy import ndimage

import utak
from utak import scenes
from utak.world import World

SEEDS = range(200)
EMPTY, UTAK, VERGE = ord("."), ord("*"), ord("B")
FRAME = ("wall-a", "wall-b")  # fixed walls may touch the verge: one label with it


def _case(seed: int, **kw: Any) -> tuple[World, utak.Tabletop]:
    w = scenes.rooms(seed, **kw)
    return w, utak.Tabletop(w)


@pytest.fixture(scope="module")
def cases() -> list[tuple[World, utak.Tabletop]]:
    return [_case(s) for s in SEEDS]


def _labels(t: utak.Tabletop) -> np.ndarray:
    """(H, W) int: 0 free, 1 the verge and the walls, 2 + k the k-th clutter object."""
    tab = t.table
    lab = np.zeros(tab.shape, dtype=np.int64)
    lab[tab == VERGE] = 1
    for k, (name, view) in enumerate(t.objects.items()):
        sq = np.array(view.squares, dtype=np.intp).reshape(-1, 2)
        assert sq.size, f"{name} has no squares"
        # The TABLE shows the object's colour on each of its squares.
        assert (tab[sq[:, 1], sq[:, 0]] == ord(view.colour)).all(), name
        lab[sq[:, 1], sq[:, 0]] = 1 if name in FRAME else 2 + k
    # Nothing occupied is unaccounted for.
    assert ((lab == 0) == ((tab == EMPTY) | (tab == UTAK))).all()
    return lab


def _touching(lab: np.ndarray) -> set[tuple[int, int]]:
    """Pairs of different labels on 8-adjacent occupied squares."""
    out: set[tuple[int, int]] = set()
    h, w = lab.shape
    for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
        if dj >= 0:
            a, b = lab[0 : h - dj, 0 : w - di], lab[dj:h, di:w]
        else:
            a, b = lab[-dj:h, 0 : w - di], lab[0 : h + dj, di:w]
        bad = (a != b) & (a != 0) & (b != 0)
        out |= {(int(x), int(y)) for x, y in zip(a[bad], b[bad])}
    return out


def _door(w: World) -> tuple[bool, int, int, int]:
    """(vertical, c, d0, d1): the wall's column (or row) c and the doorway squares d0..d1-1."""
    a, b = w.object("wall-a").polygon, w.object("wall-b").polygon
    vertical = bool(np.ptp(a[:, 0]) == 1.0)
    x = 0 if vertical else 1
    c = int(a[:, x].min())
    return vertical, c, int(a[:, 1 - x].max()), int(b[:, 1 - x].min())


# -- 200 seeds ------------------------------------------------------------------------------
def test_worlds_are_valid_and_round_trip(cases: list[tuple[World, utak.Tabletop]]) -> None:
    for w, _ in cases:
        d = w.to_dict()
        assert World.from_dict(json.loads(json.dumps(d))).to_dict() == d


def test_names_and_descriptions(cases: list[tuple[World, utak.Tabletop]]) -> None:
    for s, (w, _) in zip(SEEDS, cases):
        assert w.name == f"rooms seed={s}"
        clutter = [o for o in w.objects if o.name not in FRAME]
        assert [o.name for o in clutter] == [f"obj{k}" for k in range(1, len(clutter) + 1)]
        wd, hd = w.size
        assert f"{wd} x {hd}" in w.description
        assert f"{len(clutter)} objects" in w.description
        assert ("doorway" in w.description) == ("wall-a" in [o.name for o in w.objects])


def test_sizes_and_counts_in_range(cases: list[tuple[World, utak.Tabletop]]) -> None:
    doors = 0
    for w, _ in cases:
        assert all(40 <= v <= 56 for v in w.size)
        assert w.verge == [(0.5, 0.5), (w.size[0] - 0.5, 0.5), (w.size[0] - 0.5, w.size[1] - 0.5), (0.5, w.size[1] - 0.5)]
        names = [o.name for o in w.objects]
        has_door = "wall-a" in names
        doors += has_door
        assert names[:2] == ["wall-a", "wall-b"] if has_door else "wall-b" not in names
        assert 2 <= len(names) - 2 * has_door <= 8
        for o in w.objects:
            assert o.colour not in "BW" if o.name not in FRAME else o.colour == "W"
    assert 60 <= doors <= 140  # drawn with probability 1/2
    assert len({w.size for w, _ in cases}) > 50


def test_default_movable_is_every_other(cases: list[tuple[World, utak.Tabletop]]) -> None:
    for w, _ in cases:
        for o in w.objects:
            if o.name in FRAME:
                assert not o.movable
            else:
                assert o.movable == (int(o.name[3:]) % 2 == 1), o.name


def test_objects_keep_a_free_square_between_them(cases: list[tuple[World, utak.Tabletop]]) -> None:
    for w, t in cases:
        t.check_invariants()
        assert _touching(_labels(t)) == set(), w.name


def test_touching_detects_adjacent_objects() -> None:
    # The check above can fail: two objects diagonally adjacent, and one beside the verge.
    d: dict[str, Any] = {
        "format": "utak-world/1", "name": "x", "size": [20, 20],
        "verge": [[0.5, 0.5], [19.5, 0.5], [19.5, 19.5], [0.5, 19.5]],
        "objects": [
            {"name": "p", "colour": "A", "polygon": [[5, 5], [7, 5], [7, 7], [5, 7]]},
            {"name": "q", "colour": "C", "polygon": [[7, 7], [8, 7], [8, 8], [7, 8]]},
            {"name": "r", "colour": "D", "polygon": [[1, 12], [2, 12], [2, 13], [1, 13]]},
        ],
        "utak": {"position": [12.5, 12.5]},
    }  # fmt: skip
    assert _touching(_labels(utak.Tabletop(World.from_dict(d)))) == {(2, 3), (1, 4)}


def test_doorway_and_its_margin_are_free(cases: list[tuple[World, utak.Tabletop]]) -> None:
    seen = set()
    for w, t in cases:
        if "wall-a" not in [o.name for o in w.objects]:
            continue
        vertical, c, d0, d1 = _door(w)
        seen.add(vertical)
        across, along = w.size if vertical else w.size[::-1]
        assert 3 <= d1 - d0 <= 8
        assert d0 - 1 >= 3 and along - 1 - d1 >= 3  # at least 3 wall squares from the verge
        assert 0.35 * across <= c + 0.5 <= 0.65 * across
        tab = t.table if vertical else t.table.T  # tab[along, across]
        door = tab[d0:d1, c - 2 : c + 3]
        assert ((door == EMPTY) | (door == UTAK)).all(), w.name
        # ... and nothing but free squares and the wall within one square of that.
        ring = tab[d0 - 1 : d1 + 1, c - 3 : c + 4]
        assert np.isin(ring, [EMPTY, UTAK, ord("W")]).all(), w.name
        # The wall itself is whole on both sides of the doorway.
        assert (tab[1:d0, c] == ord("W")).all() and (tab[d1 : along - 1, c] == ord("W")).all()
    assert seen == {True, False}


def test_free_space_is_one_component(cases: list[tuple[World, utak.Tabletop]]) -> None:
    for w, t in cases:
        free = (t.table == EMPTY) | (t.table == UTAK)
        _, n = ndimage.label(free)  # 4-connectivity
        assert n == 1, w.name


def test_connectivity_check_can_fail() -> None:
    w = World.predefined(1)
    d = w.to_dict()
    d["objects"].append({"name": "plug", "colour": "A", "polygon": [[24, 13], [25, 13], [25, 19], [24, 19]]})
    t = utak.Tabletop(World.from_dict(d))
    assert ndimage.label((t.table == EMPTY) | (t.table == UTAK))[1] == 2


def test_utak_starts_clear_and_off_centre(cases: list[tuple[World, utak.Tabletop]]) -> None:
    offsets = []
    for w, t in cases:
        i, j = t.utak.square
        x, y = w.utak_position
        assert (i, j) == (math.floor(x), math.floor(y))
        assert 0.2 <= x - i < 0.8 and 0.2 <= y - j < 0.8
        block = t.table[j - 1 : j + 2, i - 1 : i + 2]
        assert block[1, 1] == UTAK
        assert (np.delete(block.ravel(), 4) == EMPTY).all(), w.name
        assert w.utak_heading == 0.0
        offsets.append((x - i, y - j))
    # Drawn, not always the centre: spread over [0.2, 0.8) in each axis.
    off = np.array(offsets)
    assert len({(round(a, 3), round(b, 3)) for a, b in offsets}) > 190
    assert (off.min(axis=0) < 0.25).all() and (off.max(axis=0) > 0.75).all()


def _kind(p: np.ndarray) -> str:
    """concave, rectangle (axis-aligned), rotated (other vertices), triangle or convex."""
    n = len(p)
    e = np.roll(p, -1, axis=0) - p
    turns = e[:, 0] * np.roll(e, -1, axis=0)[:, 1] - e[:, 1] * np.roll(e, -1, axis=0)[:, 0]
    convex = bool((turns > 0).all() or (turns < 0).all())
    if not convex:
        return "concave"
    half = bool((p * 2 == np.round(p * 2)).all())
    axis_rect = n == 4 and len(set(p[:, 0])) == 2 and len(set(p[:, 1])) == 2
    if axis_rect and half:
        return "rectangle"
    if not half:
        return "rotated"
    return "triangle" if n == 3 else "convex"


def test_the_mix_of_shapes(cases: list[tuple[World, utak.Tabletop]]) -> None:
    kinds: dict[str, int] = {}
    for w, _ in cases:
        for o in w.objects:
            if o.name not in FRAME:
                k = _kind(o.polygon)
                kinds[k] = kinds.get(k, 0) + 1
                if k == "rectangle":
                    ext = np.ptp(o.polygon, axis=0)
                    assert (1 <= ext).all() and (ext <= 6).all()
                if k == "rotated":  # sides 1 to 6, opposite sides equal, right angles
                    e = np.roll(o.polygon, -1, axis=0) - o.polygon
                    sides = np.hypot(e[:, 0], e[:, 1])
                    assert len(sides) == 4 and (sides >= 1 - 1e-2).all() and (sides <= 6 + 1e-2).all()
                    assert abs(sides[0] - sides[2]) < 1e-2 and abs(float(e[0] @ e[1])) < 2e-2
                else:
                    assert (np.ptp(o.polygon, axis=0) <= 6.0).all()
    assert set(kinds) == {"concave", "rectangle", "rotated", "triangle", "convex"}, kinds
    total = sum(kinds.values())
    assert 0.15 * total <= kinds["concave"] <= 0.6 * total, kinds


def test_oracle_agrees_on_some_tables() -> None:
    for s in range(0, 200, 25):
        _, t = _case(s)
        assert (t.table == oracle_table(t)).all()


# -- arguments ------------------------------------------------------------------------------
def test_arguments_are_obeyed() -> None:
    for s in range(20):
        w, t = _case(s, size=(17, 250), door=True, clutter=6, movable="all")
        assert w.size == (17, 250)
        assert [o.name for o in w.objects][:2] == ["wall-a", "wall-b"]
        assert all(o.movable for o in w.objects[2:]) and len(w.objects) > 2
        assert _touching(_labels(t)) == set()
        assert ndimage.label((t.table == EMPTY) | (t.table == UTAK))[1] == 1
        w = scenes.rooms(s, door=False, clutter=8, movable="none")
        assert len(w.objects) == 8 and not any(o.movable for o in w.objects)
        assert scenes.rooms(s, clutter=0, door=False).objects == []


def test_giving_the_drawn_values_changes_nothing() -> None:
    for s in range(30):
        w = scenes.rooms(s)
        has_door = w.objects[0].name == "wall-a" if w.objects else False
        n = len(w.objects) - 2 * has_door
        same = scenes.rooms(s, size=w.size, door=has_door, clutter=n, movable=None)
        assert same.to_dict() == w.to_dict()


def test_crowded_rooms_terminate_with_fewer_objects() -> None:
    t0 = time.perf_counter()
    for s in range(5):
        w, t = _case(s, size=(16, 16), clutter=256, door=True)
        assert 2 < len(w.objects) < 258
        assert _touching(_labels(t)) == set()
        assert ndimage.label((t.table == EMPTY) | (t.table == UTAK))[1] == 1
    assert time.perf_counter() - t0 < 5.0


def test_fast() -> None:
    t0 = time.perf_counter()
    scenes.rooms_batch(100, seed=1000)
    per = (time.perf_counter() - t0) / 100
    assert per < 0.05, f"{per * 1e3:.1f} ms a world"


# -- determinism ----------------------------------------------------------------------------
def test_same_seed_same_world_and_different_seeds_differ() -> None:
    a = [json.dumps(w.to_dict()) for w in scenes.rooms_batch(50, seed=7)]
    b = [json.dumps(scenes.rooms(7 + k).to_dict()) for k in range(50)]
    assert a == b
    assert len(set(a)) == 50
    w1, w2 = scenes.rooms(123), scenes.rooms(123)
    assert w1.utak_position == w2.utak_position
    assert all(np.array_equal(p.polygon, q.polygon) for p, q in zip(w1.objects, w2.objects, strict=True))
    starts = {scenes.rooms(s).utak_position for s in range(50)}
    assert len(starts) == 50


def test_no_global_random_state() -> None:
    np.random.seed(1)
    import random

    random.seed(1)
    a = scenes.rooms(9).to_dict()
    np.random.seed(2)
    random.seed(2)
    state = (np.random.get_state()[1][:5].tolist(), random.getstate())  # type: ignore[index]
    assert scenes.rooms(9).to_dict() == a
    assert (np.random.get_state()[1][:5].tolist(), random.getstate()) == state  # type: ignore[index]


@pytest.mark.parametrize(
    ("kw", "word"),
    [
        ({"seed": -1}, "seed"),
        ({"seed": 1.5}, "seed"),
        ({"seed": True}, "seed"),
        ({"size": (15, 40)}, "size"),
        ({"size": (40, 257)}, "size"),
        ({"size": (40,)}, "size"),
        ({"size": (40.0, 40)}, "size"),
        ({"size": "40x40"}, "size"),
        ({"door": "yes"}, "door"),
        ({"door": 1}, "door"),
        ({"clutter": -1}, "clutter"),
        ({"clutter": 2.5}, "clutter"),
        ({"clutter": 257}, "clutter"),
        ({"movable": "some"}, "'some'"),
        ({"movable": True}, "movable"),
    ],
)
def test_bad_arguments(kw: dict[str, Any], word: str) -> None:
    seed = kw.pop("seed", 0)
    with pytest.raises(ValueError, match=word):
        scenes.rooms(seed, **kw)


def test_bad_batch_arguments() -> None:
    with pytest.raises(ValueError, match="n "):
        scenes.rooms_batch(-1)
    with pytest.raises(ValueError, match="seed"):
        scenes.rooms_batch(2, seed=-3)
    with pytest.raises(ValueError, match="size"):
        scenes.rooms_batch(2, size=(8, 8))
    assert scenes.rooms_batch(0) == []
