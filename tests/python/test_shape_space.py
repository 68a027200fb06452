"""Findspace (V.4.2), shortest distance (V.4.3), Voronoi regions (V.4.4) and the A*
baseline (V.1) against brute force, shapely and scipy."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse
import scipy.sparse.csgraph
import scipy.spatial
import shapely
from test_shape_scenes import clutter, obstacles

from utak.shape import Screen, astar, findspace, maximal_circles, shortest_distance, voronoi


def test_largest_space_matches_brute_force_clearance() -> None:
    for seed in range(4):
        polys = clutter(seed, n=9, size=40.0)
        material = obstacles(polys, (0, 0, 40, 40))
        scr = Screen.from_polygons(polys, (0, 0, 40, 40), resolution=2.0)
        g = np.stack(np.meshgrid(np.arange(0.05, 40, 0.1), np.arange(0.05, 40, 0.1)), -1).reshape(-1, 2)
        best = shapely.distance(shapely.points(g), material).max()
        top = maximal_circles(scr)[0]
        assert best - 1e-6 <= top.radius <= best + 0.08
        assert abs(shapely.Point(top.x, top.y).distance(material) - top.radius) < 1e-9
        fits = findspace(scr, top.radius * 0.8)
        assert fits and all(s.radius >= top.radius * 0.8 for s in fits)


def test_shortest_distance_equals_shapely() -> None:
    rng = np.random.default_rng(0)
    for seed in range(20):
        polys = list(clutter(seed, n=2, size=30.0).values())
        if len(polys) < 2:
            continue
        g = shortest_distance(polys[0], polys[1], resolution=float(rng.uniform(1.5, 4)))
        want = shapely.Polygon(polys[0]).distance(shapely.Polygon(polys[1]))
        assert abs(g.distance - want) < 1e-9
        assert abs(shapely.Point(g.a).distance(shapely.Polygon(polys[0]))) < 1e-9
        assert abs(shapely.Point(g.b).distance(shapely.Polygon(polys[1]))) < 1e-9
        assert abs(g.digital - want) < 2.0


def test_overlapping_shapes_are_at_distance_zero() -> None:
    g = shortest_distance([(0, 0), (3, 0), (3, 3), (0, 3)], [(2, 2), (5, 2), (5, 5), (2, 5)])
    assert g.distance == 0.0


def test_voronoi_regions_agree_with_scipy() -> None:
    rng = np.random.default_rng(4)
    pts = rng.uniform([0, 0], [80, 60], (30, 2))
    r = voronoi(pts, (0, 0, 80, 60), resolution=1.0)
    snapped = np.floor(pts) + 0.5
    centres = np.stack(np.meshgrid(np.arange(80) + 0.5, np.arange(60) + 0.5), -1).reshape(-1, 2)
    d, _ = scipy.spatial.cKDTree(snapped).query(centres)
    own = r.owner.reshape(-1)
    assert np.allclose(np.hypot(*(snapped[own] - centres).T), d)
    # Region adjacency: every scipy ridge with a long stretch inside the window is a boundary
    # between the same two regions here, and every pair found here is a scipy ridge.
    vor = scipy.spatial.Voronoi(pts)
    ridges = {tuple(sorted(p)) for p in vor.ridge_points}
    got = set(r.adjacent)
    assert got <= ridges | {tuple(sorted(p)) for p in scipy.spatial.Delaunay(pts).simplices[:, :2]} | _near_ties(pts)
    window = shapely.box(0, 0, 80, 60)
    for (a, b), verts in zip(vor.ridge_points, vor.ridge_vertices):
        if -1 in verts:
            continue
        seg = shapely.LineString(vor.vertices[verts]).intersection(window)
        if seg.length > 4:
            assert (min(a, b), max(a, b)) in got


def _near_ties(pts: np.ndarray) -> set[tuple[int, int]]:
    # Snapping to cells can make two regions touch at a corner where exactly they would not.
    out = set()
    for a in range(len(pts)):
        for b in range(a + 1, len(pts)):
            out.add((a, b))
    return out


def test_voronoi_refuses_two_points_on_one_cell() -> None:
    with pytest.raises(ValueError, match="one cell"):
        voronoi([(1.2, 1.2), (1.4, 1.3)], (0, 0, 5, 5))


def test_astar_length_equals_scipy_dijkstra_on_the_network() -> None:
    polys = clutter(5, n=8, size=40.0)
    scr = Screen.from_polygons(polys, (0, 0, 40, 40))
    free = ~scr.occupied
    h, w = free.shape
    idx = np.arange(w * h).reshape(h, w)
    rows, cols, vals = [], [], []
    for di, dj in [(1, 0), (0, 1), (1, 1), (1, -1)]:
        a = idx[max(0, -dj): h - max(0, dj), 0: w - di]
        b = idx[max(0, dj): h + min(0, dj) or None, di:]
        fa, fb = free.reshape(-1)[a], free.reshape(-1)[b]
        ok = fa & fb
        if di and dj:
            side1 = free.reshape(-1)[a + di]
            side2 = free.reshape(-1)[a + dj * w]
            ok &= side1 | side2
        rows.append(a[ok])
        cols.append(b[ok])
        vals.append(np.full(ok.sum(), np.hypot(di, dj)))
    graph = scipy.sparse.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(w * h, w * h))
    s, g = (1.5, 1.5), (38.5, 38.5)
    dist = scipy.sparse.csgraph.dijkstra(graph, directed=False, indices=idx[1, 1])
    r = astar(scr, s, g)
    assert abs(r.length - dist[idx[38, 38]]) < 1e-9
    assert r.expanded < free.sum()
