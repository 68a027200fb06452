"""Seeded random cluttered scenes and independent oracles (shapely, networkx) for the SHAPE
tests. Other test_shape_* files import from here."""

from __future__ import annotations

import itertools

import networkx as nx
import numpy as np
import shapely

import utak


def clutter(seed: int, n: int = 14, size: float = 60.0) -> dict[str, np.ndarray]:
    """``n`` random convex polygons (5-7 sides) kept apart in a ``size`` square room."""
    rng = np.random.default_rng(seed)
    out: dict[str, np.ndarray] = {}
    centres: list[tuple[np.ndarray, float]] = []
    for _ in range(5000):
        if len(out) == n:
            break
        r = rng.uniform(0.06, 0.14) * size / 2.5
        c = rng.uniform(r + 2, size - r - 2, 2)
        if any(np.hypot(*(c - d)) < r + s + 2.5 for d, s in centres):
            continue
        k = int(rng.integers(5, 8))
        a = 2 * np.pi * (np.arange(k) + rng.uniform(0, 1) + 0.3 * rng.uniform(0, 1, k)) / k
        rad = r * rng.uniform(0.7, 1.0, k)
        out[f"ob{len(out) + 1}"] = c + np.stack([np.cos(a), np.sin(a)], axis=1) * rad[:, None]
        centres.append((c, r))
    return out


def obstacles(polys: dict[str, np.ndarray], bounds: tuple[float, float, float, float]) -> shapely.Geometry:
    """All material as one shapely geometry: the polygons and the outside of ``bounds``."""
    x0, y0, x1, y1 = bounds
    frame = shapely.box(x0 - 10, y0 - 10, x1 + 10, y1 + 10).difference(shapely.box(x0, y0, x1, y1))
    return shapely.union_all([shapely.Polygon(p) for p in polys.values()] + [frame])


def crosses(points: np.ndarray, material: shapely.Geometry) -> bool:
    """Whether a polyline enters the interior of the material (touching is allowed)."""
    return bool(shapely.LineString(points).intersects(material.buffer(-1e-7)))


def free_point(rng: np.random.Generator, material: shapely.Geometry, size: float, margin: float = 1.0) -> tuple[float, float]:
    while True:
        p = rng.uniform(1, size - 1, 2)
        if shapely.Point(p).distance(material) >= margin:
            return (float(p[0]), float(p[1]))


def visibility_shortest(polys: dict[str, np.ndarray], bounds: tuple[float, float, float, float], s: tuple[float, float], g: tuple[float, float]) -> tuple[np.ndarray, float]:
    """The exact shortest path by a visibility graph built with shapely and networkx (all
    polygon vertices; segments may touch but not enter the material)."""
    material = obstacles(polys, bounds)
    shrunk = material.buffer(-1e-7)
    nodes = [s, g] + [tuple(v) for p in polys.values() for v in p]
    pairs = list(itertools.combinations(range(len(nodes)), 2))
    lines = shapely.linestrings([[nodes[a], nodes[b]] for a, b in pairs])
    ok = ~shapely.intersects(lines, shrunk)
    graph = nx.Graph()
    for (a, b), free in zip(pairs, ok):
        if free:
            graph.add_edge(a, b, weight=float(np.hypot(*np.subtract(nodes[a], nodes[b]))))
    path = nx.dijkstra_path(graph, 0, 1)
    pts = np.array([nodes[k] for k in path])
    return pts, float(np.sum(np.hypot(*np.diff(pts, axis=0).T)))


def winding(loop: np.ndarray, x: np.ndarray) -> int:
    """Winding number of a closed polyline round the point ``x`` (vectorised)."""
    u = loop[:-1] - x
    v = loop[1:] - x
    ang = np.arctan2(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0], np.sum(u * v, axis=1))
    return int(round(ang.sum() / (2 * np.pi)))


def same_class(p: np.ndarray, q: np.ndarray, polys: dict[str, np.ndarray]) -> bool:
    """Homologous paths (same ends): the loop p + reversed q winds round no obstacle."""
    loop = np.vstack([p, q[::-1][1:]])
    return all(winding(loop, shapely.Polygon(poly).representative_point().coords[0]) == 0 for poly in polys.values())


def test_visibility_oracle_agrees_with_the_rust_oracle() -> None:
    polys = clutter(3)
    bounds = (0.0, 0.0, 60.0, 60.0)
    scr = utak.shape.Screen.from_polygons(polys, bounds)
    rng = np.random.default_rng(1)
    material = obstacles(polys, bounds)
    for _ in range(3):
        s, g = free_point(rng, material, 60), free_point(rng, material, 60)
        _, want = visibility_shortest(polys, bounds, s, g)
        got = utak.shape.exact_path(scr, s, g)
        assert got is not None and abs(got[1] - want) < 1e-7
