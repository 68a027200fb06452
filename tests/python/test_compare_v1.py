"""The path-finders of V.1 beside SHAPE (``utak.compare.pathfinders``) against shapely and
the exact shortest path, on the predefined worlds, seeded cluttered scenes and random boxes."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_shape_scenes import same_class

import utak
from utak.compare import pathfinders as pf
from utak.shape import Screen, exact_path

#: Longest 8-connected path over the straight line it follows: sqrt(4 - 2 sqrt 2), at the
#: bearing atan(sqrt 2 - 1) = 22.5 degrees.
OCTILE = math.sqrt(4 - 2 * math.sqrt(2))

#: SHAPE's documented tolerance: the best of k = 4 tightened routes is within 1% of the exact
#: shortest path on scenes of separated boxes (it is the exact path whenever its class is
#: among the candidates: docs/shape.md); over the worlds and cluttered scenes 90% are.
SKELETAL_TOLERANCE = 1.01


def material(scr: Screen) -> shapely.Geometry:
    """Everything a route may touch but not enter, as shapely sees it: the objects, the
    outside of the verge and of the window."""
    objs, _, wdt, hgt, _, _, verge, _, _ = scr._args
    w, h = scr.size
    window = shapely.Polygon(scr.to_world(np.array([[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]])))
    frame = window.buffer(10, join_style="mitre").difference(window)
    parts = [shapely.Polygon(p) for p in objs.values()] + [frame]
    if verge is not None:
        parts.append(window.buffer(10, join_style="mitre").difference(shapely.Polygon(verge)))
    return shapely.union_all(parts)


def enters(route: np.ndarray, mat: shapely.Geometry) -> bool:
    """Whether some segment of the route crosses into the material's interior."""
    inner = mat.buffer(-1e-7)
    return any(shapely.LineString(route[k : k + 2]).intersects(inner) for k in range(len(route) - 1))


def world_screens() -> list[tuple[str, Screen]]:
    out = [(f"world {n}", Screen.from_world(utak.World.predefined(n), resolution=2.0)) for n in range(9)]
    for seed in (1, 2):
        w = utak.World.from_dict(utak._core.scene_cluttered(64, 30, seed))
        out.append((f"cluttered {seed}", Screen.from_world(w, resolution=2.0)))
    return out


def queries(scr: Screen, n: int, seed: int) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """``n`` seeded start/goal pairs with clearance >= 0.5 that the exact path joins."""
    rng = np.random.default_rng(seed)
    w, h = scr.size
    hi = np.array([w, h]) / scr.resolution
    out: list[tuple[tuple[float, float], tuple[float, float]]] = []
    while len(out) < n:
        p = rng.uniform(0, hi, (2, 2))
        if (scr.clearance(p) >= 0.5).all():
            s, g = (float(p[0, 0]), float(p[0, 1])), (float(p[1, 0]), float(p[1, 1]))
            if exact_path(scr, s, g) is not None:
                out.append((s, g))
    return out


@pytest.fixture(scope="module")
def screens() -> list[tuple[str, Screen]]:
    return world_screens()


def boxes(seed: int, size: int = 24) -> dict[str, list[tuple[int, int]]]:
    """Up to six aligned boxes with integer corners, at least 2 apart and 1 from the walls."""
    rng = np.random.default_rng(seed)
    want = int(rng.integers(1, 7))
    out: dict[str, tuple[int, int, int, int]] = {}
    for _ in range(200):
        if len(out) == want:
            break
        w, h = (int(v) for v in rng.integers(1, 6, 2))
        x, y = int(rng.integers(1, size - w)), int(rng.integers(1, size - h))
        b = (x, y, x + w, y + h)
        if any(b[0] < c[2] + 2 and c[0] < b[2] + 2 and b[1] < c[3] + 2 and c[1] < b[3] + 2 for c in out.values()):
            continue
        out[f"b{len(out)}"] = b
    return {k: [(b[0], b[1]), (b[2], b[1]), (b[2], b[3]), (b[0], b[3])] for k, b in out.items()}


# --------------------------------------------------------------------------------------
# Shakey's visibility graph
# --------------------------------------------------------------------------------------


def test_visibility_graph_is_the_exact_path(screens: list[tuple[str, Screen]]) -> None:
    for k, (name, scr) in enumerate(screens):
        for s, g in queries(scr, 3, k):
            r = pf.visibility_graph(scr, s, g)
            e = exact_path(scr, s, g)
            assert e is not None and r.found, name
            assert r.length == e[1], name
            np.testing.assert_array_equal(r.routes[0], e[0])
            assert r.distinct == 1 and r.clearances[0] >= 0.0


def test_visibility_graph_counts_the_lines_of_shakey_s_graph() -> None:
    # A box: S, D and its 4 corners are the nodes; a notched verge adds its reflex corner.
    scr = Screen.from_polygons({"a": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    assert pf.visibility_graph(scr, (1, 1), (9, 9)).cost == 6 * 5 // 2
    w6 = Screen.from_world(utak.World.predefined(6))
    n = 2 + 1 + 4  # S, D, the L-shaped verge's inner corner, the brick's corners
    assert pf.visibility_graph(w6, (3, 5), (33, 35)).cost == n * (n - 1) // 2


# --------------------------------------------------------------------------------------
# Thomson's AND/OR recursion
# --------------------------------------------------------------------------------------


def test_thomson_single_box_offers_the_left_and_the_right_route() -> None:
    #   D is east of the box, S west; SD hits it.        L1 ____ L2
    #   Passing on the left (north) bends at its          |    |
    #   NW and NE corners, on the right at SW and SE.  S  |    |  D
    #                                                  R1 |____| R2
    scr = Screen.from_polygons({"box": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    r = pf.thomson(scr, (1.5, 5), (8.5, 5))
    assert r.distinct == 2 and len(r.routes) == 2
    got = sorted(tuple(map(tuple, p.tolist())) for p in r.routes)
    assert got == [
        ((1.5, 5.0), (4.0, 2.0), (6.0, 2.0), (8.5, 5.0)),
        ((1.5, 5.0), (4.0, 8.0), (6.0, 8.0), (8.5, 5.0)),
    ]
    e = exact_path(scr, (1.5, 5), (8.5, 5))
    assert e is not None
    assert r.lengths == pytest.approx([e[1], e[1]], abs=1e-12)


def test_thomson_zeroth_order_is_the_straight_line() -> None:
    scr = Screen.from_polygons({"box": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    r = pf.thomson(scr, (1, 1), (9, 1))
    assert [p.tolist() for p in r.routes] == [[[1.0, 1.0], [9.0, 1.0]]]
    # Grazing the box's edge is no obstruction; at depth 0 an obstructed SD offers nothing.
    assert pf.thomson(scr, (1, 2), (9, 2)).lengths == (8.0,)
    assert not pf.thomson(scr, (1.5, 5), (8.5, 5), depth=0).found


def test_thomson_routes_are_collision_free_and_never_shorter(screens: list[tuple[str, Screen]]) -> None:
    solved = total = 0
    for k, (name, scr) in enumerate(screens):
        mat = material(scr)
        for s, g in queries(scr, 4, 100 + k):
            r = pf.thomson(scr, s, g)
            e = exact_path(scr, s, g)
            assert e is not None
            total += 1
            solved += r.found
            for route, length in zip(r.routes, r.lengths):
                assert not enters(route, mat), f"{name}: {route.tolist()} enters an obstacle"
                assert length >= e[1] - 1e-9, name
                assert length == pytest.approx(float(np.hypot(*np.diff(route, axis=0).T).sum()))
                np.testing.assert_array_equal(route[[0, -1]], [s, g])
            assert list(r.lengths) == sorted(r.lengths)
    assert solved >= 0.9 * total


def test_thomson_passes_a_notched_verge_by_its_notch() -> None:
    # World 6: an L-shaped corridor; the notch (the hull's piece outside the verge) is a shape.
    scr = Screen.from_world(utak.World.predefined(6))
    r = pf.thomson(scr, (3, 5), (33, 35))
    e = exact_path(scr, (3, 5), (33, 35))
    assert r.found and e is not None
    assert r.length == pytest.approx(e[1])
    assert not enters(r.routes[0], material(scr))


# --------------------------------------------------------------------------------------
# A* and SHAPE
# --------------------------------------------------------------------------------------


def test_astar_route_is_the_network_path_with_its_ends(screens: list[tuple[str, Screen]]) -> None:
    for k, (name, scr) in enumerate(screens[:4]):
        mat = material(scr)
        for s, g in queries(scr, 3, 200 + k):
            r = pf.grid_astar(scr, s, g)
            a = utak.shape.astar(scr, s, g, heuristic="euclidean")
            e = exact_path(scr, s, g)
            assert r.found and e is not None, name
            assert r.cost == a.expanded
            assert r.length >= e[1] - 1e-9
            assert not enters(r.routes[0], mat), name
            # The cell path's length and the two ends' offsets within their cells.
            cell = 1 / scr.resolution
            assert a.length - 1e-9 <= r.length <= a.length + 2 * cell * math.sqrt(0.5) + 1e-9


def test_skeletal_best_route_within_tolerance(screens: list[tuple[str, Screen]]) -> None:
    within = total = 0
    for k, (name, scr) in enumerate(screens):
        mat = material(scr)
        for s, g in queries(scr, 4, 300 + k):
            r = pf.skeletal(scr, s, g, k=4)
            e = exact_path(scr, s, g)
            assert e is not None
            if not r.found:  # a doorway closed on the screen: the exact path goes through
                continue
            total += 1
            within += r.length <= e[1] * SKELETAL_TOLERANCE
            assert r.length >= e[1] - 1e-9
            assert all(not enters(p, mat) for p in r.routes), name
    assert total >= 0.9 * 4 * len(screens) and within >= 0.9 * total


def test_distinct_classes_agree_with_the_winding_oracle() -> None:
    w = utak.World.from_dict(utak._core.scene_cluttered(64, 30, 3))
    scr = Screen.from_world(w, resolution=2.0)
    polys = {o.name: np.asarray(o.polygon) for o in w.objects}
    for s, g in queries(scr, 3, 7):
        for r in (pf.skeletal(scr, s, g, k=4), pf.thomson(scr, s, g)):
            classes: list[np.ndarray] = []
            for p in r.routes:
                if not any(same_class(p, q, polys) for q in classes):
                    classes.append(p)
            assert r.distinct == len(classes)
    # SHAPE's own homotopy words count the same classes.
    for s, g in queries(scr, 5, 8):
        words = {tuple(x.word) for x in utak.shape.find_path(scr, s, g, k=4)}
        assert pf.skeletal(scr, s, g, k=4).distinct == len(words)


def test_route_clearance_is_shapely_s_distance(screens: list[tuple[str, Screen]]) -> None:
    rng = np.random.default_rng(5)
    for name, scr in screens[::3]:
        mat = material(scr)
        w, h = np.array(scr.size) / scr.resolution
        for _ in range(5):
            p = rng.uniform(0, [w, h], (4, 2))
            want = 0.0 if enters(p, mat) else float(shapely.LineString(p).distance(mat.boundary))
            assert pf.route_clearance(scr, p) == pytest.approx(want, abs=1e-9), name


def test_unreachable_goal_and_bad_input() -> None:
    # The wall runs past the window's edge (flush with it, utak.shape.exact_path would pass
    # along the edge: a passage of no width).
    wall = {"wall": [(4, -1), (6, -1), (6, 11), (4, 11)]}
    scr = Screen.from_polygons(wall, bounds=(0, 0, 10, 10))
    for f in (pf.visibility_graph, pf.thomson, pf.grid_astar, pf.skeletal):
        r = f(scr, (1, 5), (9, 5))
        assert not r.found and r.length == math.inf and r.distinct == 0
        with pytest.raises(ValueError, match="start"):
            f(scr, (5, 5), (9, 5))
        with pytest.raises(ValueError, match="goal"):
            f(scr, (1, 5), (11, 5))
    with pytest.raises(ValueError, match="depth"):
        pf.thomson(scr, (1, 5), (2, 5), depth=-1)
    with pytest.raises(ValueError, match="keep"):
        pf.thomson(scr, (1, 5), (2, 5), keep=0)


# --------------------------------------------------------------------------------------
# property: random box scenes
# --------------------------------------------------------------------------------------


@settings(max_examples=40, deadline=None, derandomize=True, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10_000), st.sampled_from([1.0, 2.0]), st.tuples(*[st.floats(0.5, 23.5)] * 4))
def test_every_method_on_random_boxes(seed: int, resolution: float, ends: tuple[float, float, float, float]) -> None:
    polys = boxes(seed)
    scr = Screen.from_polygons(polys, (0, 0, 24, 24), resolution=resolution)
    s, g = ends[:2], ends[2:]
    if not (scr.clearance(np.array([s, g])) >= 0.5).all():
        return
    e = exact_path(scr, s, g)
    assert e is not None  # separated boxes never close the room
    mat = material(scr)
    vis, tho = pf.visibility_graph(scr, s, g), pf.thomson(scr, s, g)
    ast, ske = pf.grid_astar(scr, s, g), pf.skeletal(scr, s, g, k=4)
    assert vis.length == e[1]
    assert tho.found and ast.found and ske.found
    for r in (tho, ast, ske):
        for p, length in zip(r.routes, r.lengths):
            assert not enters(p, mat), f"{r.method}: {p.tolist()}"
            assert length >= e[1] - 1e-9, r.method
    # The octile bound: 8-connected steps are at most OCTILE times the straight line they
    # follow; each segment of the exact path adds at most 2 sqrt 2 cells where it begins and
    # ends (the ends snap to cell centres, a corner is rounded on the cells beside it).
    cell = 1 / resolution
    assert ast.length <= OCTILE * e[1] + 2 * math.sqrt(2) * cell * (len(e[0]) - 1) + 1e-9
    assert ske.length <= e[1] * SKELETAL_TOLERANCE
    assert tho.distinct == len(tho.routes) and 1 <= ske.distinct <= 4
