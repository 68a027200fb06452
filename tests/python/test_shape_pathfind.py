"""Skeletal path-finding (thesis V.3) against independent oracles."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from test_shape_scenes import clutter, crosses, free_point, obstacles, same_class, visibility_shortest

import utak
from utak.shape import Screen, find_path

BOUNDS = (0.0, 0.0, 60.0, 60.0)


def test_best_route_is_the_true_shortest_path_when_its_class_is_found() -> None:
    found = total = 0
    for seed in range(8):
        polys = clutter(seed)
        material = obstacles(polys, BOUNDS)
        scr = Screen.from_polygons(polys, BOUNDS, resolution=2.0)
        rng = np.random.default_rng(100 + seed)
        for _ in range(3):
            s, g = free_point(rng, material, 60), free_point(rng, material, 60)
            vg, exact = visibility_shortest(polys, BOUNDS, s, g)
            routes = find_path(scr, s, g, k=3)
            assert routes, f"seed {seed}: no route in a connected room"
            total += 1
            for r in routes:
                assert not crosses(r.points, material), f"seed {seed}: a tightened route enters an obstacle"
                assert r.length >= exact * (1 - 1e-9)
                np.testing.assert_allclose(r.points[[0, -1]], [s, g])
            if any(same_class(r.points, vg, polys) for r in routes):
                found += 1
                assert routes[0].length <= exact * 1.01, f"seed {seed}: {routes[0].length} vs exact {exact}"
    assert found >= 0.8 * total, f"the shortest path's class was among the k routes only {found} of {total} times"


def test_k_routes_are_pairwise_non_homotopic() -> None:
    for seed in range(6):
        polys = clutter(seed, n=10)
        material = obstacles(polys, BOUNDS)
        scr = Screen.from_polygons(polys, BOUNDS, resolution=2.0)
        rng = np.random.default_rng(seed)
        s, g = free_point(rng, material, 60), free_point(rng, material, 60)
        routes = find_path(scr, s, g, k=4)
        assert len(routes) == 4
        for a in range(4):
            for b in range(a + 1, 4):
                assert routes[a].word != routes[b].word
                # Independent check: the two taut paths differ and some obstacle lies between
                # them, or they are different taut strings (one class has one taut string).
                between = not same_class(routes[a].points, routes[b].points, polys)
                differ = routes[a].points.shape != routes[b].points.shape or not np.allclose(routes[a].points, routes[b].points)
                assert between or differ


def test_circle_routes_keep_clearance_r() -> None:
    r = 1.2
    n_routes = 0
    for seed in range(6):
        polys = clutter(seed, n=9)
        material = obstacles(polys, BOUNDS)
        scr = Screen.from_polygons(polys, BOUNDS, resolution=2.0)
        rng = np.random.default_rng(seed + 50)
        s, g = free_point(rng, material, 60, 3.5), free_point(rng, material, 60, 3.5)
        for route in find_path(scr, s, g, k=2, radius=r):
            n_routes += 1
            assert shapely.LineString(route.points).distance(material) >= r - 1e-9
            assert route.clearance >= r - 1e-9
    assert n_routes > 0


def test_thesis_relaxation_lies_between_the_laid_rope_and_the_taut_string() -> None:
    polys = clutter(4)
    material = obstacles(polys, BOUNDS)
    scr = Screen.from_polygons(polys, BOUNDS, resolution=1.0)
    s, g = free_point(np.random.default_rng(2), material, 60), free_point(np.random.default_rng(3), material, 60)
    none, thesis, exact = (find_path(scr, s, g, tighten=t)[0] for t in ("none", "thesis", "exact"))
    assert exact.length <= thesis.length <= none.length
    assert not crosses(thesis.points, material)


def test_figure_v12_description_names_the_objects_on_each_side() -> None:
    # Going east between ob1 (north) and ob2 (south), then turning north between ob2 (east,
    # on the right) and ob3 (west, on the left).
    polys = {
        "ob1": [(0, 12), (30, 12), (30, 20), (0, 20)],
        "ob2": [(0, 0), (40, 0), (40, 8), (0, 8)],
        "ob3": [(34, 12), (36, 12), (36, 40), (34, 40)],
    }
    scr = Screen.from_polygons(polys, (0, 0, 60, 40), resolution=2.0)
    r = find_path(scr, (2.0, 10.0), (44.0, 36.0))[0]
    moves = [s for s in r.steps if s[0] == "move"]
    assert moves[0][1:3] == ("ob1", "ob2"), r.description   # ob1 on the left, ob2 on the right
    assert any(m[1] == "ob3" for m in moves[1:]), r.description  # later ob3 is on the left
    assert "(turn left" in r.description
    assert r.description.startswith("(move ((keep-right-of ob1) & (keep-left-of ob2))")
    total = sum(m[3] for m in moves)
    assert abs(total - r.length) < 1e-6


def test_a_route_describes_itself_on_first_use_and_pickles_with_its_description() -> None:
    polys = {"ob1": [(4, 2), (6, 2), (6, 8), (4, 8)]}
    scr = Screen.from_polygons(polys, (0, 0, 10, 10))
    a, b = find_path(scr, (1.5, 5), (8.5, 5), k=2)
    assert "description" not in vars(a)  # not made until asked for
    assert a.description.startswith("(move") and a.steps[0][0] == "move"
    assert a.description != b.description  # one goes round ob1's top, one its bottom
    again = pickle.loads(pickle.dumps(b))
    assert (again.description, again.steps) == (b.description, b.steps)
    assert np.array_equal(again.points, b.points) and again.length == b.length


def test_bad_input_is_refused_naming_the_fault() -> None:
    polys = {"ob1": [(4, 2), (6, 2), (6, 8), (4, 8)]}
    scr = Screen.from_polygons(polys, (0, 0, 10, 10))
    with pytest.raises(ValueError, match="inside ob1"):
        find_path(scr, (5, 5), (8, 8))
    with pytest.raises(ValueError, match="outside the window"):
        find_path(scr, (1, 1), (18, 8))
    with pytest.raises(ValueError, match="k"):
        find_path(scr, (1, 1), (8, 8), k=0)
    with pytest.raises(ValueError, match="tighten"):
        find_path(scr, (1, 1), (8, 8), tighten="loose")
    with pytest.raises(ValueError, match="radius"):
        find_path(scr, (1, 1), (8, 8), radius=-1)
    with pytest.raises(ValueError, match="start"):
        find_path(scr, (float("nan"), 1), (8, 8))
    assert len(find_path(scr, (1, 1), (8, 8))) == 1  # nothing changed


def test_from_world_routes_avoid_the_verge_and_objects() -> None:
    world = utak.World.predefined(7)
    scr = Screen.from_world(world, resolution=2.0)
    polys = {o.name: o.polygon for o in world.objects}
    w, h = world.size
    verge = shapely.Polygon(world.verge)
    material = shapely.union_all([shapely.Polygon(p) for p in polys.values()] + [shapely.box(-5, -5, w + 5, h + 5).difference(verge)])
    rng = np.random.default_rng(0)
    for _ in range(4):
        s, g = free_point(rng, material, w), free_point(rng, material, w)
        routes = find_path(scr, s, g, k=2)
        for r in routes:
            assert not crosses(r.points, material)


@settings(max_examples=25, deadline=None)
@given(st.floats(1.0, 59.0), st.floats(1.0, 59.0), st.floats(1.0, 59.0), st.floats(1.0, 59.0))
def test_any_query_gives_collision_free_routes_or_a_clear_error(x0: float, y0: float, x1: float, y1: float) -> None:
    polys = clutter(11)
    material = obstacles(polys, BOUNDS)
    scr = _screen11()
    try:
        routes = find_path(scr, (x0, y0), (x1, y1), k=2)
    except ValueError as e:
        assert "inside" in str(e) or "no usable free cell" in str(e)
        return
    for r in routes:
        assert not crosses(r.points, material)


_CACHE: dict[str, Screen] = {}


def _screen11() -> Screen:
    if "s" not in _CACHE:
        _CACHE["s"] = Screen.from_polygons(clutter(11), BOUNDS, resolution=2.0)
    return _CACHE["s"]


def test_reprojection_opens_a_gap_narrower_than_a_cell() -> None:
    # Two blocks 0.4 apart touch on the unit screen; 9 times finer the gap is free.
    polys = {"a": [(2, 0), (5.3, 0), (5.3, 10), (2, 10)], "b": [(5.7, 0), (9, 0), (9, 10), (5.7, 10)]}
    bounds = (0.0, -6.0, 11.0, 16.0)
    material = obstacles(polys, bounds)
    coarse = Screen.from_polygons(polys, bounds)
    fine = Screen.from_polygons(polys, bounds, refine=9)
    s, g = (5.5, -4.0), (5.5, 14.0)
    assert find_path(coarse, s, g, k=3)[0].length > 20
    routes = find_path(fine, s, g, k=3)
    assert abs(routes[0].length - 18.0) < 1e-9
    assert not crosses(routes[0].laid, material) and not crosses(routes[0].points, material)
    (names, pts, length, clearance), = fine.passages()
    assert names == ["a", "b"] and 0 < clearance < 0.2
    assert shapely.LineString(pts).distance(material) > 0


@pytest.mark.parametrize("rotation", [0.4, -1.1])
def test_a_rotated_window_finds_the_same_shortest_path(rotation: float) -> None:
    polys = clutter(5, n=8, size=40.0)
    bounds = (0.0, 0.0, 40.0, 40.0)
    # A window turned about the room's centre, big enough to hold the room; outside the room
    # the (turned) window's corners are free, so walls close the room off as obstacles.
    walls = {"wall-s": [(-30, -30), (70, -30), (70, 0), (-30, 0)], "wall-n": [(-30, 40), (70, 40), (70, 70), (-30, 70)],
             "wall-w": [(-30, 0), (0, 0), (0, 40), (-30, 40)], "wall-e": [(40, 0), (70, 0), (70, 40), (40, 40)]}
    c = np.array([20.0, 20.0])
    up = np.array([np.sin(rotation), np.cos(rotation)])
    east = np.array([up[1], -up[0]])
    origin = c - 30 * east - 30 * up
    turned = Screen(polys | walls, origin=tuple(origin), width=60, height=60, rotation=rotation, resolution=2.0)
    material = obstacles(polys, bounds)
    rng = np.random.default_rng(9)
    for _ in range(3):
        s, g = free_point(rng, material, 40), free_point(rng, material, 40)
        _, exact = visibility_shortest(polys, bounds, s, g)
        routes = find_path(turned, s, g, k=3)
        assert routes and routes[0].length <= exact * 1.01 + 1e-9
        for r in routes:
            assert not crosses(r.points, material)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10_000), st.floats(1.0, 5.0))
def test_shortest_distance_equals_shapely_on_random_shapes(seed: int, resolution: float) -> None:
    polys = list(clutter(seed, n=2, size=30.0).values())
    if len(polys) < 2:
        return
    gap = utak.shape.shortest_distance(polys[0], polys[1], resolution=resolution)
    assert abs(gap.distance - shapely.Polygon(polys[0]).distance(shapely.Polygon(polys[1]))) < 1e-9


@pytest.mark.parametrize("n", [1, 2, 4, 5, 7])
def test_exact_paths_never_run_along_a_crack_between_flush_materials(n: int) -> None:
    # A wall flush with the verge (worlds 1, 4, 5, 7; bar-east in 2) touches it along an edge:
    # each alone is only touched by a segment along that edge, but their union is solid.
    from shapely.ops import unary_union

    from utak.shape import exact_path

    world = utak.World.predefined(n)
    scr = Screen.from_world(world, resolution=2)
    w, h = world.size
    outside = shapely.box(-1, -1, w + 1, h + 1).difference(shapely.Polygon(world.verge))
    solid = unary_union([outside] + [shapely.Polygon(o.polygon) for o in world.objects]).buffer(-1e-6)
    rng = np.random.default_rng(n)
    checked = 0
    while checked < 25:
        a, b = (tuple(rng.uniform(1, (w - 1, h - 1))) for _ in range(2))
        if solid.buffer(1e-6).contains(shapely.Point(a)) or solid.buffer(1e-6).contains(shapely.Point(b)):
            continue
        try:
            found = exact_path(scr, a, b)
        except ValueError:  # on a boundary: refused as inside
            continue
        checked += 1
        if found is None:
            continue
        line = shapely.LineString(found[0])
        assert line.intersection(solid).length < 1e-6, (a, b, found[1])
    # The issue's case: over the top of world 1's north wall is no way through.
    if n == 1:
        assert exact_path(scr, (23, 31), (26, 31))[1] > 20  # type: ignore[index]
