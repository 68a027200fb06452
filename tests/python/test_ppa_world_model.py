"""The world model (IV.4) against the truth, seen only through a body that hides the TABLE.

The truth is read from the simulator by the test alone; the world model gets graylevels,
field geometry, touch and the answers to actions.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

import utak
from utak.ppa import TabletopBody, WorldModel, wander
from utak.scenes import rooms


class SealedBody:
    """A body and nothing more: the methods a body has, the simulator in a closure."""

    def __init__(self, t: utak.Tabletop, looked: list[tuple[int, int]]) -> None:
        inner = TabletopBody(t)

        def retina() -> Any:
            looked.append(tuple(int(math.floor(v)) for v in t.position))  # type: ignore[arg-type]
            return inner.retina()

        self.slide = inner.slide
        self.hold = inner.hold
        self.letgo = inner.letgo
        self.pushto = inner.pushto
        self.turn = inner.turn
        self.turnd = inner.turnd
        self.retina = retina
        self.tactile = inner.tactile


def truth(t: utak.Tabletop, start: tuple[int, int], squares: np.ndarray) -> np.ndarray:
    """Occupancy of frame squares (rows (i, j)) on the true TABLE (off the TABLE: verge)."""
    table = t.table
    h, w = table.shape
    i = squares[:, 0] + start[0]
    j = squares[:, 1] + start[1]
    off = (i < 0) | (j < 0) | (i >= w) | (j >= h)
    out = np.ones(len(squares), bool)
    on = ~off
    cell = table[j[on], i[on]]
    out[on] = (cell != ord(".")) & (cell != ord("*")) if cell.dtype.kind in "iu" else (cell != ".") & (cell != "*")
    return out


def covered(looked: list[tuple[int, int]], start: tuple[int, int], sizes: tuple[int, ...]) -> np.ndarray:
    """Frame squares that fell in a field of one of ``sizes`` at any impression."""
    fields = utak._core.retinal_fields()
    offs = [(dx + a, dy + b) for dx, dy, s in fields if s in sizes for a in range(s) for b in range(s)]
    pts = {(x - start[0] + a, y - start[1] + b) for x, y in looked for a, b in offs}
    return np.array(sorted(pts), dtype=np.int64)


def believed(wm: WorldModel, squares: np.ndarray) -> np.ndarray:
    grid, (i0, j0) = wm.occupancy()
    h, w = grid.shape
    i, j = squares[:, 0] - i0, squares[:, 1] - j0
    inside = (i >= 0) & (j >= 0) & (i < w) & (j < h)
    out = np.ones(len(squares), bool)
    out[inside] = grid[j[inside], i[inside]]
    return out


def run(seed: int, method: str, actions: int = 300, strict: bool = True) -> dict[str, float]:
    """One seeded room explored; with ``strict``, assert Utak ends where he believes and every
    square seen in a 1x1 field is believed truly (else count the faults)."""
    world = rooms(seed)
    t = utak.Tabletop(world)
    start = tuple(int(math.floor(v)) for v in t.position)
    looked: list[tuple[int, int]] = []
    wm = WorldModel(method)
    wander(SealedBody(t, looked), wm, actions=actions, seed=seed)
    now = tuple(int(math.floor(v)) for v in t.position)
    me = (now[0] - start[0], now[1] - start[1])
    lost = wm.square != me
    assert not (strict and lost), f"seed {seed}: Utak believes he is at {wm.square}, he is at {me}"
    exact = covered(looked, start, (1,))
    fine = covered(looked, start, (1, 2))
    every = covered(looked, start, (1, 2, 4))
    b_exact, t_exact = believed(wm, exact), truth(t, start, exact)
    mine = (exact[:, 0] == me[0]) & (exact[:, 1] == me[1])
    wrong = np.flatnonzero((b_exact != t_exact) & ~mine)
    assert not strict or wrong.size == 0, f"seed {seed} {method}: squares seen in a 1x1 field believed wrongly: {exact[wrong][:5].tolist()}"

    def iou(sq: np.ndarray) -> float:
        b, tr = believed(wm, sq), truth(t, start, sq)
        return float((b & tr).sum() / max(1, (b | tr).sum()))

    grid, (i0, j0) = wm.occupancy()
    conf = wm.confidence()
    sure = np.argwhere(conf >= 0.9)
    sq = np.stack([sure[:, 1] + i0, sure[:, 0] + j0], axis=1)
    right = believed(wm, sq) == truth(t, start, sq)
    return {"fine": iou(fine), "all": iou(every), "calibration": float(right.mean()) if len(right) else 1.0, "lost": float(lost), "exact_wrong": float(wrong.size)}


SEEDS = range(50)


@pytest.mark.parametrize("method", ["segments", "labelling"])
def test_random_worlds_map_truly(method: str) -> None:
    """50 seeded rooms (40-56 squares, clutter, doors), a 300-action exploring walk each.

    The default method must localise and map every 1x1-seen square exactly in every world;
    the labelling alternative (whose coarse beliefs rank rival positions less well) may end
    lost in a few (BENCHMARKS.md reports how many)."""
    results = [run(s, method, strict=method == "segments") for s in SEEDS]
    lost = sum(r["lost"] for r in results)
    assert lost <= 5, f"{method}: lost in {lost:.0f} of {len(results)} worlds"
    worst = min(r["fine"] for r in results)
    assert worst >= 0.9, f"{method}: worst IoU over 1x1/2x2-covered squares {worst:.3f}"
    calibration = np.mean([r["calibration"] for r in results])
    assert calibration >= 0.9, f"{method}: squares believed with confidence >= 0.9 are right only {calibration:.3f} of the time"


def test_body_rule_world_model_takes_no_tabletop() -> None:
    wm = WorldModel()
    t = utak.Tabletop(3)
    with pytest.raises(ValueError, match="levels"):
        wm.perceive(t, t.retina().fields)  # a Tabletop is not an impression


@pytest.mark.parametrize(
    "levels, fields, message",
    [
        (np.zeros((160, 1)), None, "1-d"),
        (np.full(160, 8), None, "outside 0-7"),
        (np.full(160, np.nan), None, "not a number"),
        (np.zeros(159), None, "159"),
        (np.zeros(160), np.zeros((160, 2)), r"\(n, 3\)"),
        (np.r_[np.full(159, 0), 3], None, "impossible"),
    ],
)
def test_bad_impressions_are_refused_and_change_nothing(levels: Any, fields: Any, message: str) -> None:
    t = utak.Tabletop(2)
    wm = WorldModel()
    r = t.retina()
    wm.perceive(r.levels, r.fields, t.tactile())
    before = (wm.occupancy()[0].copy(), wm.confidence().copy(), wm.describe(), wm.square, len(wm.perceptions))
    fs = r.fields if fields is None else fields
    if message == "impossible":
        fs = r.fields  # the last field is peripheral: 3 is possible there; use a fovea field
        levels = r.levels.copy()
        levels[5] = 3
    with pytest.raises(ValueError, match=message):
        wm.perceive(levels, fs, t.tactile())
    after = (wm.occupancy()[0], wm.confidence(), wm.describe(), wm.square, len(wm.perceptions))
    assert (before[0] == after[0]).all() and (before[1] == after[1]).all() and before[2:] == after[2:]


def test_bad_tactile_and_results_are_refused() -> None:
    t = utak.Tabletop(2)
    wm = WorldModel()
    r = t.retina()
    with pytest.raises(ValueError, match="tactile"):
        wm.perceive(r.levels, r.fields, ["."] * 7)
    with pytest.raises(ValueError, match="action"):
        wm.acted(type("R", (), {"action": "fly", "response": "OK", "achieved": 1.0, "direction": 0.0})())
    with pytest.raises(ValueError, match="direction"):
        wm.acted(type("R", (), {"action": "slide", "response": "OK", "achieved": 1.0, "direction": None})())
    with pytest.raises(ValueError, match="method"):
        WorldModel("guess")


def test_first_impression_sets_the_floor_restrictions() -> None:
    """World 2: Utak three squares from the south and west verge, open to the north and east."""
    t = utak.Tabletop(2)
    wm = WorldModel()
    r = t.retina()
    wm.perceive(r.levels, r.fields, t.tactile())
    f = wm.nodes["$floor"].restrictions
    assert f["south"] == (-2, "INTERIOR") and f["west"] == (-2, "INTERIOR")
    assert f["north"][1] == "EXTERIOR" and f["east"][1] == "EXTERIOR"
    assert wm.floor == (-2, -2, 34, 34)  # 36 squares from the interior sides (the default room)


def test_double_take_verge_becomes_object() -> None:
    """Figure IV.5: close to something wide Utak takes it for the verge; seen from elsewhere it
    is an isolated object."""
    d = {
        "format": "utak-world/1",
        "name": "double-take",
        "size": [56, 56],
        "verge": [[0.5, 0.5], [55.5, 0.5], [55.5, 55.5], [0.5, 55.5]],
        "objects": [{"name": "slab", "colour": "S", "movable": False, "polygon": [[10, 32], [46, 32], [46, 48], [10, 48]]}],
        "utak": {"position": [28.5, 29.5], "heading": 0.0},
    }
    t = utak.Tabletop(utak.World.from_dict(d))
    body = TabletopBody(t)
    wm = WorldModel()
    r = body.retina()
    wm.perceive(r.levels, r.fields, body.tactile())
    assert wm.nodes["$floor"].restrictions["north"][1] == "INTERIOR"  # the slab taken for the north verge
    assert not [n for n in wm.nodes if n.startswith("object")]
    # go east past the slab's end, north beside it, and look along its far side
    for d, n in (("E", 5), ("N", 5), ("W", 3)):
        for _ in range(n):
            wm.acted(body.slide(4.0, d))
            r = body.retina()
            wm.perceive(r.levels, r.fields, body.tactile())
    assert any("double-take" in e for e in wm.log), wm.log
    objects = [n for n in wm.nodes.values() if n.name.startswith("object")]
    # the slab's south side and east end, seen in the fovea, are where they are
    assert any(n.rect[1] == 32 - 29 and n.rect[2] == 46 - 28 for n in objects), [n.rect for n in objects]


def test_deterministic() -> None:
    def once() -> str:
        t = utak.Tabletop(rooms(7))
        wm = WorldModel()
        wander(TabletopBody(t), wm, actions=40, seed=2)
        return wm.describe() + "\n".join(wm.log)

    assert once() == once()


def test_to_world_round_trips_the_belief() -> None:
    t = utak.Tabletop(2)
    wm = WorldModel()
    wander(TabletopBody(t), wm, actions=60, seed=4)
    w = wm.to_world()
    believed_t = utak.Tabletop(w)
    grid, (i0, j0) = wm.occupancy()
    ox, oy = wm.world_offset
    table = believed_t.table
    # every believed object square is occupied in the rebuilt world
    for name, n in wm.nodes.items():
        if name == "$floor":
            continue
        for i, j in n.squares:
            assert table[j + oy, i + ox] not in (ord("."), "."), (name, i, j)
