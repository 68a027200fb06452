"""Property tests of utak.skeleton over random shapes (hypothesis): topology, equivariance,
heights against a Dijkstra on the same network, parallel against serial (V.2, SPEC §5)."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import utak

ndimage = pytest.importorskip("scipy.ndimage")
csgraph = pytest.importorskip("scipy.sparse.csgraph")
sparse = pytest.importorskip("scipy.sparse")


@st.composite
def images(draw: st.DrawFn, max_side: int = 20) -> np.ndarray:
    h = draw(st.integers(2, max_side))
    w = draw(st.integers(2, max_side))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    kind = draw(st.sampled_from(["noise", "rects", "rotated", "corridors"]))
    img = np.zeros((h, w), dtype=np.int32)
    if kind == "noise":
        img[rng.random((h, w)) < rng.uniform(0.05, 0.45)] = 1
        img *= rng.integers(1, 4, (h, w)).astype(np.int32)
    elif kind == "rects":
        for k in range(int(rng.integers(1, 6))):
            y, x = rng.integers(0, h), rng.integers(0, w)
            img[y : y + rng.integers(1, 5), x : x + rng.integers(1, 5)] = k + 1
    elif kind == "rotated":
        yy, xx = np.mgrid[0:h, 0:w]
        for k in range(int(rng.integers(1, 3))):
            cx, cy, t = rng.uniform(0, w), rng.uniform(0, h), rng.uniform(0, np.pi)
            a, b = rng.uniform(0.5, 5), rng.uniform(0.5, 2.5)
            u = (xx - cx) * np.cos(t) + (yy - cy) * np.sin(t)
            v = -(xx - cx) * np.sin(t) + (yy - cy) * np.cos(t)
            img[(np.abs(u) <= a) & (np.abs(v) <= b)] = k + 1
    else:
        img[:] = 1
        wd = int(rng.integers(1, 5))
        y0, x0 = rng.integers(0, max(1, h - wd)), rng.integers(0, max(1, w - wd))
        img[y0 : y0 + wd, :] = 0
        img[:, x0 : x0 + wd] = 0
    return img


def holes_and_components(img: np.ndarray) -> tuple[int, int]:
    """Independent oracle: 4-connected obstacle components not touching the outside, and
    8-connected free components."""
    obst = np.pad(img > 0, 1, constant_values=True)
    _, n_obst = ndimage.label(obst)  # 4-connectivity by default
    _, n_free = ndimage.label(img == 0, structure=np.ones((3, 3)))
    return n_obst - 1, n_free


@settings(max_examples=300, deadline=None, derandomize=True, database=None)
@given(images(), st.sampled_from([8, 16, "euclidean"]))
def test_graph_has_the_components_and_holes_of_free_space(img: np.ndarray, conn: object) -> None:
    sk = utak.skeleton(img, connectivity=conn)
    holes, comps = holes_and_components(img)
    g = sk.graph.to_networkx()
    assert nx.number_connected_components(g) == comps
    assert len(nx.cycle_basis(g)) == holes
    assert sk.holes == holes and sk.components == comps
    p = sk.pathgraph.to_networkx()
    assert p.number_of_edges() - p.number_of_nodes() + comps == holes


SYMMETRIES = [
    lambda a: a,
    lambda a: a[:, ::-1],
    lambda a: a[::-1, :],
    lambda a: a[::-1, ::-1],
    lambda a: a.T,
    lambda a: a.T[:, ::-1],
    lambda a: a.T[::-1, :],
    lambda a: a.T[::-1, ::-1],
]


def map_points(k: int, pts: np.ndarray, h: int, w: int) -> np.ndarray:
    """Where (x, y) points go under SYMMETRIES[k] of an (h, w) image."""
    x, y = pts[:, 0].copy(), pts[:, 1].copy()
    if k >= 4:
        x, y = y, x
        h, w = w, h
    if k % 2 == 1:
        x = (w - 1) - x
    if k in (2, 3, 6, 7):
        y = (h - 1) - y
    out = np.stack([x, y], 1)
    return out[np.lexsort((out[:, 1], out[:, 0]))]


@settings(max_examples=100, deadline=None, derandomize=True, database=None)
@given(images(14), st.sampled_from([8, 16, "euclidean"]), st.sampled_from(["skel2", "skel3"]))
def test_heights_and_ridge_points_are_equivariant(img: np.ndarray, conn: object, alg: str) -> None:
    base = utak.skeleton(img, connectivity=conn, algorithm=alg)
    h, w = img.shape
    for k in range(1, 8):
        f = SYMMETRIES[k]
        sk = utak.skeleton(np.ascontiguousarray(f(img)), connectivity=conn, algorithm=alg)
        want = np.stack([f(base.height_exact[..., c]) for c in range(3)], -1)
        assert np.array_equal(sk.height_exact, want)
        assert np.array_equal(sk.ridge_cells, f(base.ridge_cells))
        got = sk.ridge_points[np.lexsort((sk.ridge_points[:, 1], sk.ridge_points[:, 0]))]
        assert np.array_equal(got, map_points(k, base.ridge_points, h, w))
        assert len(nx.cycle_basis(sk.graph.to_networkx())) == len(nx.cycle_basis(base.graph.to_networkx()))


def network_dijkstra(img: np.ndarray, conn: int) -> np.ndarray:
    """Shortest distance on the network from any obstacle cell (outside included), by
    scipy's Dijkstra over a graph built from the same links."""
    pad = 2
    obst = np.pad(img > 0, pad, constant_values=True)
    ph, pw = obst.shape
    idx = np.arange(ph * pw).reshape(ph, pw)
    links = [(1, 0, 1.0), (0, 1, 1.0), (1, 1, np.sqrt(2)), (1, -1, np.sqrt(2))]
    if conn == 16:
        links += [(2, 1, np.sqrt(5)), (1, 2, np.sqrt(5)), (-1, 2, np.sqrt(5)), (-2, 1, np.sqrt(5))]
    rows, cols, vals = [], [], []
    for dx, dy, t in links:
        ys = slice(max(0, -dy), ph - max(0, dy))
        xs = slice(max(0, -dx), pw - max(0, dx))
        a = idx[ys, xs].ravel()
        b = idx[ys, xs].ravel() + dy * pw + dx
        rows += [a, b]
        cols += [b, a]
        vals += [np.full(a.size, t), np.full(a.size, t)]
    n = ph * pw
    src = n  # a super-source joined to every obstacle cell at length 0 (tiny epsilon)
    o = idx[obst]
    rows.append(np.full(o.size, src))
    cols.append(o)
    vals.append(np.full(o.size, 1e-300))
    m = sparse.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n + 1, n + 1)
    )
    d = csgraph.dijkstra(m, directed=True, indices=src)[:n].reshape(ph, pw)
    d[obst] = 0.0
    return d[pad:-pad, pad:-pad]


@settings(max_examples=150, deadline=None, derandomize=True, database=None)
@given(images(), st.sampled_from([8, 16]))
def test_height_equals_dijkstra_on_the_same_network(img: np.ndarray, conn: int) -> None:
    sk = utak.skeleton(img, connectivity=conn)
    assert np.allclose(sk.height, network_dijkstra(img, conn), atol=1e-9)


@settings(max_examples=80, deadline=None, derandomize=True, database=None)
@given(images(24), st.sampled_from([8, 16, "euclidean"]), st.sampled_from(["skel1", "skel2", "skel3"]))
def test_parallel_equals_serial(img: np.ndarray, conn: object, alg: str) -> None:
    if alg == "skel1" and conn == "euclidean":
        return
    a = utak.skeleton(img, connectivity=conn, algorithm=alg)
    b = utak.skeleton(img, connectivity=conn, algorithm=alg, parallel=True)
    assert np.array_equal(a.height_exact, b.height_exact)
    assert np.array_equal(a.contact_points, b.contact_points)
    assert np.array_equal(a.ridge_points, b.ridge_points)
    assert np.array_equal(a.graph.edges, b.graph.edges)
    assert np.array_equal(a.pathgraph.edges, b.pathgraph.edges)


@pytest.mark.slow
@settings(max_examples=3000, deadline=None, derandomize=True, database=None)
@given(images(40), st.sampled_from([8, 16, "euclidean"]))
def test_topology_deep(img: np.ndarray, conn: object) -> None:
    test_graph_has_the_components_and_holes_of_free_space.hypothesis.inner_test(img, conn)  # type: ignore[attr-defined]
