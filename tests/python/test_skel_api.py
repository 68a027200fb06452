"""utak.skeleton: the Python API, its conversions and its errors (V.2, V.3)."""

from __future__ import annotations

import pickle

import networkx as nx
import numpy as np
import pytest

import utak
from utak.skel import PathGraph, SkeletalGraph


def room_with_obstacles() -> np.ndarray:
    img = np.zeros((24, 36), dtype=np.int32)
    img[6:10, 8:14] = 1
    img[14:18, 22:30] = 2
    return img


def test_shapes_and_dtypes() -> None:
    sk = utak.skeleton(room_with_obstacles())
    assert sk.height.shape == (24, 36) and sk.height.dtype == np.float64
    assert sk.height_exact.shape == (24, 36, 3) and sk.height_exact.dtype == np.int32
    assert sk.ridge_cells.shape == (24, 36) and sk.ridge_cells.dtype == np.bool_
    assert sk.ridge_points.ndim == 2 and sk.ridge_points.shape[1] == 2
    assert isinstance(sk.graph, SkeletalGraph) and isinstance(sk.pathgraph, PathGraph)
    assert (sk.height[room_with_obstacles() > 0] == 0).all()


def test_exact_heights_give_the_float_heights() -> None:
    for conn in (8, 16):
        sk = utak.skeleton(room_with_obstacles(), connectivity=conn)
        e = sk.height_exact.astype(float)
        assert np.allclose(e[..., 0] + e[..., 1] * np.sqrt(2) + e[..., 2] * np.sqrt(5), sk.height)
    sk = utak.skeleton(room_with_obstacles(), connectivity="euclidean")
    assert np.allclose(np.sqrt(sk.height_exact[..., 0]), sk.height)


def test_euclidean_heights_match_scipy() -> None:
    ndimage = pytest.importorskip("scipy.ndimage")
    img = room_with_obstacles()
    free = np.pad(img == 0, 1, constant_values=False)
    want = ndimage.distance_transform_edt(free)[1:-1, 1:-1]
    sk = utak.skeleton(img, connectivity="euclidean")
    assert np.allclose(sk.height, want)


def test_boolean_mask_means_true_is_free() -> None:
    img = room_with_obstacles()
    a = utak.skeleton(img == 0)
    b = utak.skeleton((img > 0).astype(np.int64))
    assert np.array_equal(a.height, b.height)
    assert np.array_equal(a.ridge_points, b.ridge_points)


def test_contacts_are_nearest_obstacles_and_carry_objects() -> None:
    img = room_with_obstacles()
    sk = utak.skeleton(img)
    h, w = img.shape
    for x, y in [(0, 0), (11, 12), (20, 5), (35, 23)]:
        pts = sk.contacts_of(x, y)
        assert len(pts) >= 1
        d = np.abs(pts - [x, y])
        # 8-connected distance of each contact equals the height.
        dist = d.max(1) - d.min(1) + np.sqrt(2) * d.min(1)
        assert np.allclose(dist, sk.height[y, x])
    off = sk.contact_offsets
    assert off.shape == (h * w + 1,) and off[-1] == len(sk.contact_objects)
    objs = set(sk.contact_objects.tolist())
    assert objs == {-1, 1, 2}
    with pytest.raises(IndexError, match="outside"):
        sk.contacts_of(36, 0)


def test_networkx_graphs() -> None:
    sk = utak.skeleton(room_with_obstacles())
    g = sk.graph.to_networkx()
    assert g.number_of_nodes() == len(sk.graph.pos)
    assert nx.number_connected_components(g) == 1
    assert len(nx.cycle_basis(g)) == 2
    for _, d in g.nodes(data=True):
        assert set(d) >= {"pos", "quench"}
    for _, _, d in g.edges(data=True):
        assert set(d) >= {"length", "cells"} and d["length"] > 0
    p = sk.pathgraph.to_networkx()
    assert isinstance(p, nx.MultiGraph)
    assert p.number_of_edges() - p.number_of_nodes() + 1 == 2
    total = sum(d["length"] for _, _, d in p.edges(data=True))
    assert total == pytest.approx(sk.graph.length.sum())
    for _, _, d in p.edges(data=True):
        assert set(d) >= {"length", "left", "right"}


def test_pathgraph_sides_name_the_objects() -> None:
    img = np.zeros((15, 30), dtype=np.int32)
    img[6:9, 5:12] = 1
    img[6:9, 18:25] = 2
    sk = utak.skeleton(img).prune(4.0)
    inter = sk.inter_object_edges()
    assert len(inter) > 0
    sides = {frozenset(sk.pathgraph.left(k) + sk.pathgraph.right(k)) for k in inter}
    # Some passage runs between object 1 and object 2 (the gap between them).
    assert frozenset({1, 2}) in sides


def test_branch_table_matches_the_pathgraph() -> None:
    sk = utak.skeleton(room_with_obstacles())
    t = sk.pathgraph.branch_table()
    n = len(sk.pathgraph.edges)
    assert all(len(v) == n for v in t.values())
    assert np.allclose(t["branch-distance"], sk.pathgraph.length)
    assert (t["euclidean-distance"] <= t["branch-distance"] + 1e-9).all()
    assert set(t["branch-type"].tolist()) <= {0, 1, 2, 3}
    assert (t["skeleton-id"] == 0).all()


def rotated_room() -> np.ndarray:
    """A room turned by 0.1 rad (its walls digitise into staircases) with a block in it."""
    h, w = 50, 70
    yy, xx = np.mgrid[0:h, 0:w]
    t = 0.1
    u = (xx - 35) * np.cos(t) + (yy - 25) * np.sin(t)
    v = -(xx - 35) * np.sin(t) + (yy - 25) * np.cos(t)
    img = ((np.abs(u) > 30) | (np.abs(v) > 18)).astype(np.int32)
    img[20:28, 30:38] = 2
    return img


def test_prune_keeps_topology_and_drops_branches() -> None:
    sk = utak.skeleton(rotated_room())
    pr = sk.prune(4.0)
    assert len(pr.pathgraph.edges) < len(sk.pathgraph.edges)
    g0, g1 = sk.graph.to_networkx(), pr.graph.to_networkx()
    assert len(nx.cycle_basis(g1)) == len(nx.cycle_basis(g0)) == 1
    assert nx.is_connected(g1)


def test_without_steps_keeps_topology_and_skips_step_branches() -> None:
    """SHAPE's skeleton: the step points of the slanted walls grow no branches."""
    img = rotated_room()
    full = utak.skeleton(img)
    lean = utak.skeleton(img, without_steps=4.0)
    pruned = full.prune(4.0)
    assert len(lean.graph.pos) <= len(pruned.graph.pos) < len(full.graph.pos)
    g = lean.graph.to_networkx()
    assert nx.is_connected(g) and len(nx.cycle_basis(g)) == 1
    # The same heights and contacts; only ridge points left out, none added.
    assert np.array_equal(lean.height, full.height)
    assert not (lean.ridge_cells & ~full.ridge_cells).any()
    assert lean.ridge_cells.sum() < full.ridge_cells.sum()
    sk2 = pickle.loads(pickle.dumps(lean.prune(2.0)))
    assert np.array_equal(sk2.graph.edges, lean.prune(2.0).graph.edges)
    with pytest.raises(ValueError, match="without_steps"):
        utak.skeleton(img, without_steps=-1.0)
    with pytest.raises(TypeError, match="without_steps"):
        utak.skeleton(img, without_steps=True)  # type: ignore[arg-type]


def test_ridge_image_scales() -> None:
    sk = utak.skeleton(room_with_obstacles())
    a = sk.ridge_image()
    b = sk.ridge_image(scale=2)
    assert a.shape == (24, 36) and b.shape == (47, 71)
    assert b.sum() == len(sk.graph.pos) - 0 or b.sum() <= len(sk.graph.pos)
    assert not (a & (room_with_obstacles() > 0)).any()
    with pytest.raises(ValueError, match="scale"):
        sk.ridge_image(scale=3)


def test_pickle_round_trip() -> None:
    sk = utak.skeleton(room_with_obstacles(), connectivity=16).prune(3.0)
    sk2 = pickle.loads(pickle.dumps(sk))
    assert np.array_equal(sk.height, sk2.height)
    assert np.array_equal(sk.graph.edges, sk2.graph.edges)
    assert sk2.connectivity == "16"


@pytest.mark.parametrize(
    ("kwargs", "exc", "match"),
    [
        ({"image": np.zeros((3, 3, 3))}, ValueError, "image: expected a 2-D array"),
        ({"image": np.zeros((0, 3), dtype=int)}, ValueError, "at least one row"),
        ({"image": np.zeros((3, 3))}, TypeError, "dtype float64"),
        ({"image": -np.ones((3, 3), dtype=int)}, ValueError, "labels must be >= 0"),
        ({"image": np.array([[0, 3], [-2, 0]], dtype=np.int32)}, ValueError, r"image: labels must be >= 0 \(0 = free\), found -2"),
        ({"image": np.array([[0, 2**40]], dtype=np.int64)}, ValueError, "fit in int32"),
        ({"image": np.zeros((3, 3), dtype=int), "connectivity": 4}, ValueError, "connectivity"),
        ({"image": np.zeros((3, 3), dtype=int), "connectivity": True}, ValueError, "connectivity"),
        ({"image": np.zeros((3, 3), dtype=int), "algorithm": "skel4"}, ValueError, "algorithm"),
        ({"image": np.zeros((3, 3), dtype=int), "parallel": 1}, TypeError, "parallel"),
        (
            {"image": np.zeros((3, 3), dtype=int), "algorithm": "skel1", "connectivity": "euclidean"},
            ValueError,
            "skel1",
        ),
    ],
)
def test_bad_input_names_the_fault(kwargs: dict, exc: type, match: str) -> None:
    with pytest.raises(exc, match=match):
        utak.skeleton(**kwargs)


def test_bad_bay() -> None:
    sk = utak.skeleton(np.zeros((4, 4), dtype=int))
    with pytest.raises(ValueError, match="bay"):
        sk.prune(-1.0)
    with pytest.raises(TypeError, match="bay"):
        sk.prune("big")  # type: ignore[arg-type]


def test_input_is_not_modified() -> None:
    img = room_with_obstacles()
    before = img.copy()
    utak.skeleton(img[:, ::2])  # a non-contiguous view too
    assert np.array_equal(img, before)


def test_even_corridor_skel2_nothing_skel3_ridge() -> None:
    """V.2.4: SKEL-2 finds nothing in an even-width corridor; SKEL-3 finds the ridge."""
    img = np.zeros((4, 40), dtype=int)
    s2 = utak.skeleton(img, algorithm="skel2")
    assert not s2.ridge_cells[:, 4:-4].any()
    s3 = utak.skeleton(img, algorithm="skel3")
    mid = s3.ridge_points[(s3.ridge_points[:, 0] >= 4) & (s3.ridge_points[:, 0] <= 35)]
    assert len(mid) >= 32 and np.all(mid[:, 1] == 1.5)


@pytest.mark.parametrize(
    "img",
    [
        np.zeros((1, 1), int),
        np.ones((1, 1), int),
        np.ones((5, 7), int),
        np.zeros((1, 30), int),
        np.zeros((30, 1), int),
        np.full((3, 3), 2**31 - 1),
        np.array([[True]]),
        np.zeros((2, 2), np.uint8),
    ],
)
def test_degenerate_images_work_everywhere(img: np.ndarray) -> None:
    for conn in (8, 16, "euclidean"):
        for alg in ("skel1", "skel2", "skel3"):
            if alg == "skel1" and conn == "euclidean":
                continue
            sk = utak.skeleton(img, connectivity=conn, algorithm=alg)
            g = sk.graph.to_networkx()
            free = int((np.asarray(img) == 0).sum()) if img.dtype != np.bool_ else int(img.sum())
            assert (g.number_of_nodes() > 0) == (free > 0)
            sk.pathgraph.to_networkx()
            sk.pathgraph.branch_table()
            sk.prune(2.0)


def test_ragged_list_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="image: cannot be read"):
        utak.skeleton([[0, 1], [1]])


def test_left_and_right_follow_the_chain_direction() -> None:
    """Rows increase northward (SPEC §1): walking east along a corridor, the object on the
    higher rows is on the left."""
    img = np.zeros((11, 40), dtype=np.int32)
    img[:4, :] = 1  # rows 0-3: object 1 (south)
    img[7:, :] = 2  # rows 7-10: object 2 (north)
    sk = utak.skeleton(img)
    pg = sk.pathgraph
    checked = 0
    for k in range(len(pg.edges)):
        pts = sk.graph.pos[pg.chain(k)]
        if len(pts) < 10 or not np.all(pts[:, 1] == 5.0):
            continue
        east = pts[-1, 0] > pts[0, 0]
        assert (pg.left(k), pg.right(k)) == (((2,), (1,)) if east else ((1,), (2,)))
        assert pg.inter_object[k]
        checked += 1
    assert checked >= 1


def _everything(sk: utak.Skeleton) -> tuple:
    g = sk.graph.to_networkx()
    p = sk.pathgraph.to_networkx()
    return (
        sk.height.tobytes(),
        sk.height_exact.tobytes(),
        sk.ridge_points.tobytes(),
        sorted(g.nodes(data="pos")),
        sorted(g.edges()),
        sorted((a, b, d["length"]) for a, b, d in p.edges(data=True)),
    )


def test_reused_buffers_give_the_same_skeleton() -> None:
    """A skeleton computed in the buffers an earlier, different one left (larger and smaller
    images, other obstacles) equals the one computed in fresh memory."""
    rng = np.random.default_rng(5)
    images = []
    for n in (90, 40, 64):
        img = np.zeros((n, n + 7), dtype=np.int32)
        for k in range(6):
            y, x = rng.integers(0, n - 8, 2)
            img[y : y + 6, x : x + 9] = k + 1
        images.append(img)
    old = utak.skel.set_buffer_limit(0)
    try:
        utak.skel.release_buffers()
        fresh = [_everything(utak.skeleton(img)) for img in images]
        assert utak.skel.buffers_held() == 0
    finally:
        utak.skel.set_buffer_limit(old)
    for _ in range(2):
        reused = [_everything(utak.skeleton(img)) for img in images]
        assert utak.skel.buffers_held() > 0
        assert reused == fresh
    utak.skel.release_buffers()
    assert utak.skel.buffers_held() == 0


def test_buffer_limit_is_checked() -> None:
    with pytest.raises(ValueError, match="nbytes"):
        utak.skel.set_buffer_limit(-1)
