"""Hardening of TABLETOP (issue "Hardening"): restoring a state validates it as loading a
world does, in every mode; ``check_invariants`` checks what it claims; large polygons load
in O(n log n); a sliver is refused as degenerate, not as "outside the verge".
"""

from __future__ import annotations

import math
import pickle
from typing import Any

import numpy as np
import pytest
from conftest import obj, world_dict

import utak

MODES = ("digital", "thesis1979", "exact", "focus")


def rect(x0: float, y0: float, x1: float, y1: float) -> list[tuple[float, float]]:
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def small_world() -> dict[str, Any]:
    """A 12 x 12 room: a movable box, a fixed wall off the grid lines, Utak near the SW."""
    return world_dict(
        (12, 12),
        [obj("box", "A", rect(5.0, 5.0, 6.0, 6.0)), obj("wall", "W", rect(8.5, 2.0, 9.5, 10.0), movable=False)],
        (2.5, 2.5),
    )


def poses(box: tuple[float, float, float]) -> list[tuple[float, float, float]]:
    """``restore``'s poses: the box at (theta, dx, dy), the wall where it is."""
    return [box, (0.0, 0.0, 0.0)]


# (case, Utak's position, holding, poses, words the error must say; per mode family)
REFUSED: list[tuple[str, tuple[float, float], int | None, list[tuple[float, float, float]], tuple[str, ...], tuple[str, ...]]] = [
    ("nan-theta", (2.5, 2.5), None, poses((math.nan, 0.0, 0.0)), ('"box"', "pose", "finite"), ('"box"', "pose", "finite")),
    ("inf-offset", (2.5, 2.5), None, poses((0.0, math.inf, 0.0)), ('"box"', "pose", "finite"), ('"box"', "pose", "finite")),
    ("off-table", (2.5, 2.5), None, poses((0.0, -20.0, 0.0)), ('"box"', "pose", "off the 12 x 12 TABLE"), ('"box"', "pose", "off the 12 x 12 TABLE")),
    ("on-verge", (2.5, 2.5), None, poses((0.0, -4.7, 0.0)), ('"box"', "pose", "the verge"), ('"box"', "pose", "outside the verge")),
    ("overlap", (2.5, 2.5), None, poses((0.0, 3.0, 0.0)), ('"box"', "pose", '"wall"'), ('"box"', "pose", 'overlaps object "wall"')),
    ("hold-fixed", (2.5, 2.5), 1, poses((0.0, 0.0, 0.0)), ("holding", '"wall" is fixed'), ("holding", '"wall" is fixed')),
    ("hold-nothing", (2.5, 2.5), 7, poses((0.0, 0.0, 0.0)), ("holding", "names no object"), ("holding", "names no object")),
    ("hold-negative", (2.5, 2.5), -1, poses((0.0, 0.0, 0.0)), ("holding", "names no object"), ("holding", "names no object")),
    ("move-fixed", (2.5, 2.5), None, [(0.0, 0.0, 0.0), (0.0, -1.0, 0.0)], ('"wall"', "pose", "fixed"), ('"wall"', "pose", "fixed")),
    ("utak-in-wall", (9.0, 5.5), None, poses((0.0, 0.0, 0.0)), ("utak.position", '"wall"'), ("utak.position", '"wall"')),
    ("utak-on-wall", (8.0, 5.5), None, poses((0.0, 0.0, 0.0)), ("utak.position", "(8, 5)", '"wall"'), ()),
    ("utak-in-verge", (0.2, 5.5), None, poses((0.0, 0.0, 0.0)), ("utak.position", "verge"), ("utak.position", "verge")),
    ("utak-off-table", (12.5, 5.5), None, poses((0.0, 0.0, 0.0)), ("utak.position", "TABLE"), ("utak.position", "TABLE")),
    ("utak-nan", (math.nan, 5.5), None, poses((0.0, 0.0, 0.0)), ("utak.position",), ("utak.position",)),
    ("too-few-poses", (2.5, 2.5), None, [(0.0, 0.0, 0.0)], ("poses",), ("poses",)),
]


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("case", REFUSED, ids=[c[0] for c in REFUSED])
def test_restore_refuses_what_loading_refuses(mode: str, case: tuple[Any, ...]) -> None:
    _, position, holding, ps, digital_says, cartesian_says = case
    says = cartesian_says if mode in ("exact", "focus") else digital_says
    t = utak.Tabletop(small_world(), mode=mode)
    before = t.fingerprint()
    if not says:
        # On the wall's square's boundary but outside its polygon: a digital fault only.
        t.core.restore(position, 0.0, holding, ps)
        t.check_invariants()
        return
    with pytest.raises(ValueError) as e:
        t.core.restore(position, 0.0, holding, ps)
    for word in says:
        assert word in str(e.value), (mode, str(e.value), word)
    assert t.fingerprint() == before, "a refused restore changed the state"
    t.check_invariants()


@pytest.mark.parametrize("mode", MODES)
def test_shared_squares_are_a_state_of_the_cartesian_modes_only(mode: str) -> None:
    # The box 0.3 west of the wall: their digital representations share column 8.
    t = utak.Tabletop(small_world(), mode=mode)
    if mode in ("exact", "focus"):
        t.core.restore((2.5, 2.5), 0.0, None, poses((0.0, 2.2, 0.0)))
        t.check_invariants()
    else:
        with pytest.raises(ValueError, match='shares square .* with object "wall"'):
            t.core.restore((2.5, 2.5), 0.0, None, poses((0.0, 2.2, 0.0)))


@pytest.mark.parametrize("mode", MODES)
def test_overlay_inside_a_movable_object(mode: str) -> None:
    # Utak inside the movable box: the overlay case of the digital modes (after a letgo he
    # may slide on inside the object, within his own square); never in the Cartesian ones.
    t = utak.Tabletop(small_world(), mode=mode)
    if mode in ("exact", "focus"):
        with pytest.raises(ValueError, match='utak.position: .* is inside object "box"'):
            t.core.restore((5.5, 5.5), 0.0, None, poses((0.0, 0.0, 0.0)))
    else:
        t.core.restore((5.5, 5.5), 0.0, None, poses((0.0, 0.0, 0.0)))
        t.check_invariants()


@pytest.mark.parametrize("mode", MODES)
def test_pickle_and_copy_round_trip_in_every_mode(mode: str) -> None:
    t = utak.Tabletop(small_world(), mode=mode)
    t.slide(2.0, "E")
    t.slide(3.0, "N")
    assert t.hold().response == "OK"
    t.pushto(1.5, "E")
    t.turn(0.4)
    t.check_invariants()
    for u in (pickle.loads(pickle.dumps(t)), t.copy()):
        assert u.fingerprint() == t.fingerprint()
        u.check_invariants()


def test_a_tampered_pickle_is_refused() -> None:
    t = utak.Tabletop(small_world())
    state = t.__getstate__()
    (x, y), heading, holding, ps = state["poses"]
    state["poses"] = ((x, y), heading, holding, [(0.0, 3.0, 0.0), ps[1]])
    u = utak.Tabletop.__new__(utak.Tabletop)
    with pytest.raises(ValueError, match='restore: object "box", field pose: shares square'):
        u.__setstate__(state)


def test_a_sliver_is_degenerate_not_outside_the_verge() -> None:
    d = world_dict((20, 20), [obj("sliver", "S", [(10, 10), (11, 10), (10.5, 10.000000000002)])], (2.5, 2.5))
    with pytest.raises(utak.WorldError) as e:
        utak.World.from_dict(d)
    assert (e.value.object, e.value.field) == ("sliver", "polygon")
    assert "degenerate" in str(e.value) and "covers no square" in str(e.value)
    assert "verge" not in str(e.value)
    # A polygon that really lies in the verge ring is still said to.
    d = world_dict((20, 20), [obj("post", "P", [(0.1, 10), (0.4, 10), (0.3, 12)], movable=False)], (2.5, 2.5))
    with pytest.raises(utak.WorldError, match="outside the verge"):
        utak.World.from_dict(d)


# -- large polygons: O(n log n) validation, digitisation and triangulation ----------------

N = 100_000
SIZE = 2048


def star(n: int, r_in: float = 20.0, r_out: float = 1000.0) -> list[list[float]]:
    """``n`` vertices, alternately on two circles: ``n / 2`` long spikes."""
    out = []
    for k in range(n):
        a = 2 * math.pi * k / n
        r = r_out if k % 2 == 0 else r_in
        out.append([1024 + r * math.cos(a), 1024 + r * math.sin(a)])
    return out


def comb(n: int) -> list[list[float]]:
    """A comb of ``(n - 2) / 4`` teeth of varying heights along a 2000-long back."""
    teeth = (n - 2) // 4
    dx = 2000.0 / teeth
    pts = [[10.0, 10.0]]
    for t in range(teeth):
        x = 10.0 + t * dx
        top = 30.0 + 750.0 + 750.0 * ((t * 7919) % 1000) / 1000
        pts += [[x, 30.0], [x, top], [x + dx / 2, top], [x + dx / 2, 30.0]]
    pts += [[2010.0, 30.0], [2010.0, 10.0]]
    return pts


def circle(n: int) -> list[list[float]]:
    return [[1024 + 1000 * math.cos(2 * math.pi * k / n), 1024 + 1000 * math.sin(2 * math.pi * k / n)] for k in range(n)]


def big_world(polygon: list[list[float]], movable: bool = False) -> dict[str, Any]:
    return world_dict((SIZE, SIZE), [obj("big", "A", [tuple(p) for p in polygon], movable=movable)], (1.5, 2040.5))


@pytest.mark.parametrize("shape", ["star", "comb", "circle"])
def test_a_hundred_thousand_vertex_polygon_loads(shape: str) -> None:
    poly = {"star": star, "comb": comb, "circle": circle}[shape](N)
    assert len(poly) >= N - 2
    t = utak.Tabletop(big_world(poly))
    covered = int(np.count_nonzero(t.table == ord("A")))
    area = abs(sum(poly[k - 1][0] * poly[k][1] - poly[k][0] * poly[k - 1][1] for k in range(len(poly)))) / 2
    # Every square it covers with area, and those its boundary crosses: at least its area.
    assert area <= covered <= area + 8 * sum(math.dist(poly[k - 1], poly[k]) for k in range(len(poly))) + 4
    t.check_invariants()


@pytest.mark.parametrize("shape", ["star", "comb", "circle"])
def test_a_hundred_thousand_vertex_polygon_that_touches_itself_is_refused(shape: str) -> None:
    poly = {"star": star, "comb": comb, "circle": circle}[shape](N)
    # One vertex moved onto another vertex far along the ring.
    poly[N // 3] = list(poly[2 * N // 3])
    with pytest.raises(utak.WorldError) as e:
        utak.World.from_dict(big_world(poly))
    assert (e.value.object, e.value.field) == ("big", "polygon")
    assert "coincide" in str(e.value) or "self-intersects" in str(e.value)


def test_a_large_movable_polygon_moves_and_restores() -> None:
    # A 20 000-vertex movable circle: triangulated (exact mode), pushed, pickled.
    poly = [[300 + 100 * math.cos(2 * math.pi * k / 20000), 300 + 100 * math.sin(2 * math.pi * k / 20000)] for k in range(20000)]
    d = world_dict((600, 600), [obj("disc", "D", [tuple(p) for p in poly])], (199.5, 300.5))
    for mode in ("digital", "exact"):
        t = utak.Tabletop(d, mode=mode)
        assert t.hold("E").response == "OK"
        assert t.pushto(10.0, "S").response == "OK"
        t.check_invariants()
        u = pickle.loads(pickle.dumps(t))
        assert u.fingerprint() == t.fingerprint()
