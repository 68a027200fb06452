"""Howden's sofa mover (utak.compare.howden), the free-flying object's collision test
(utak._core.PoseCheck) it shares with OMPL in benchmarks/bench_moving_peers.py, and (when
OMPL's Python bindings are installed) a short OMPL run through that benchmark."""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import shapely
from conftest import PROPERTY
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import Polygon, box

import utak
from utak._core import PoseCheck
from utak.compare.howden import NoPath, dense_overlaps, densify, motion_length, pose_check, sofa_mover

L_SMALL: list[list[float]] = [[3, 3], [7, 3], [7, 4], [4, 4], [4, 6], [3, 6]]  # arms 4 and 3, width 1


def door_world(door: float, polygon: list[list[float]], size: tuple[int, int] = (24, 16), wall: float = 11.0) -> utak.World:
    """Two rooms split by a 1-thick wall at ``x = wall`` with a door ``door`` wide from y = 4."""
    w, h = size
    return utak.World.from_dict(
        {
            "format": "utak-world/1",
            "name": f"door {door}",
            "size": [w, h],
            "verge": [[0.5, 0.5], [w - 0.5, 0.5], [w - 0.5, h - 0.5], [0.5, h - 0.5]],
            "objects": [
                {"name": "wall-south", "colour": "W", "polygon": [[wall, 0.5], [wall + 1, 0.5], [wall + 1, 4], [wall, 4]]},
                {"name": "wall-north", "colour": "W", "polygon": [[wall, 4 + door], [wall + 1, 4 + door], [wall + 1, h - 0.5], [wall, h - 0.5]]},
                {"name": "L", "colour": "A", "movable": True, "polygon": polygon},
            ],
            "utak": {"position": [1.5, 1.5]},
        }
    )


def straight_bound(start: tuple[float, float, float], goal: tuple[float, float, float], radius: float) -> float:
    return math.hypot(goal[0] - start[0], goal[1] - start[1]) + radius * abs(math.remainder(goal[2] - start[2], 2 * math.pi))


# -- Howden's sofa mover -------------------------------------------------------------------


@pytest.mark.parametrize(
    ("world", "obj", "shift"),
    [(5, "brick", 24.0), (door_world(2.5, L_SMALL), "L", 12.0)],
    ids=["brick world 5", "L through 2.5"],
)
def test_howden_plans_are_clear_under_dense_checking(world: Any, obj: str, shift: float) -> None:
    t = utak.Tabletop(world, mode="exact")
    check = pose_check(t, obj)
    start = t.objects[obj].pose
    goal = (start[0] + shift, start[1], start[2])
    plan = sofa_mover(t, obj, goal)
    assert np.allclose(plan.poses[0], start) and np.allclose(plan.poses[-1], goal)
    assert dense_overlaps(check, plan.poses, 0.005) == 0
    # Each step is one action: a translation or a rotation, never both.
    d = np.diff(plan.poses, axis=0)
    assert np.all((np.abs(d[:, 2]) < 1e-12) | (np.hypot(d[:, 0], d[:, 1]) < 1e-12))
    assert check.moves_free(plan.poses[:-1], d).all()
    # Its length: the measure of its poses, at least the straight motion's.
    assert plan.length == pytest.approx(motion_length(plan.poses, check.radius))
    assert plan.length >= straight_bound(start, goal, check.radius) - 1e-9
    assert t.objects[obj].pose == start  # the tabletop is not changed


def test_howden_needs_rotations_through_a_narrow_door() -> None:
    # The L's 3-long arm must turn to pass a 2.5 door: the motion is longer than the straight one.
    t = utak.Tabletop(door_world(2.5, L_SMALL), mode="exact")
    check = pose_check(t, "L")
    start = t.objects["L"].pose
    goal = (start[0] + 12, start[1], start[2])
    plan = sofa_mover(t, "L", goal)
    assert np.ptp(plan.poses[:, 2]) > math.radians(30)
    assert plan.length > straight_bound(start, goal, check.radius) + 1.0


def test_howden_refuses_a_door_narrower_than_the_object() -> None:
    t = utak.Tabletop(door_world(0.8, L_SMALL, size=(16, 10), wall=8.0), mode="exact")
    start = t.objects["L"].pose
    with pytest.raises(NoPath, match="every reachable state expanded"):
        sofa_mover(t, "L", (start[0] + 8, start[1], start[2]), step=1.0, dtheta=math.radians(30))


def test_howden_refuses_bad_input_and_blocked_goals() -> None:
    t = utak.Tabletop(5, mode="exact")
    x, y, th = t.objects["brick"].pose
    with pytest.raises(ValueError, match="no object"):
        sofa_mover(t, "sofa", (x, y, th))
    with pytest.raises(ValueError, match="fixed"):
        sofa_mover(t, "wall-south", (x, y, th))
    with pytest.raises(ValueError, match="divide a full turn"):
        sofa_mover(t, "brick", (x + 24, y, th), dtheta=0.3)
    with pytest.raises(ValueError, match="off the"):
        sofa_mover(t, "brick", (x + 100, y, th))
    with pytest.raises(NoPath, match="at the goal"):
        sofa_mover(t, "brick", (24.5, 5.0, 0.0))  # in the wall
    with pytest.raises(NoPath, match="expansions"):
        sofa_mover(t, "brick", (x + 24, y, th), max_expansions=3)


def test_densify_and_motion_length() -> None:
    poses = np.array([[0.0, 0.0, 3.0], [1.0, 0.0, -3.0]])  # the rotation wraps: 2 pi - 6 the short way
    d = densify(poses, 2.0, 0.01)
    steps = np.diff(d, axis=0)
    moved = np.hypot(steps[:, 0], steps[:, 1]) + 2.0 * np.abs(np.remainder(steps[:, 2] + math.pi, 2 * math.pi) - math.pi)
    assert moved.max() <= 0.01 + 1e-12
    assert motion_length(poses, 2.0) == pytest.approx(1.0 + 2.0 * (2 * math.pi - 6.0))
    assert motion_length(d, 2.0) == pytest.approx(motion_length(poses, 2.0))
    with pytest.raises(ValueError):
        densify(poses, 1.0, 0.0)


# -- the collision test against shapely ----------------------------------------------------


def _obstacles(t: utak.Tabletop, obj: str) -> Any:
    w, h = t.size
    verge = Polygon(t.world.verge)
    frame = box(-2, -2, w + 2, h + 2).difference(verge)
    others = [Polygon(o.polygon) for n, o in t.objects.items() if n != obj]
    return shapely.union_all([frame, *others])


def _posed(t: utak.Tabletop, obj: str, x: float, y: float, theta: float) -> Polygon:
    base = np.asarray(t.objects[obj].base, dtype=float)
    v = base - base.mean(axis=0)
    s, c = math.sin(theta), math.cos(theta)
    rot = np.column_stack([v[:, 0] * c + v[:, 1] * s, -v[:, 0] * s + v[:, 1] * c])  # clockwise
    return Polygon(rot + [x, y])


_W7 = utak.Tabletop(7, mode="exact")
_W7_OBSTACLES = _obstacles(_W7, "L")
_W7_CHECK = pose_check(_W7, "L")

poses = st.tuples(st.floats(-1.0, 49.0), st.floats(-1.0, 49.0), st.floats(-4.0, 4.0))


@PROPERTY
@given(st.lists(poses, min_size=1, max_size=20))
def test_pose_check_agrees_with_shapely(qs: list[tuple[float, float, float]]) -> None:
    free = _W7_CHECK.free_many(np.array(qs, dtype=float))
    for (x, y, th), f in zip(qs, free):
        assert f == _W7_CHECK.free(x, y, th)
        p = _posed(_W7, "L", x, y, th)
        if p.intersection(_W7_OBSTACLES).area > 1e-6:
            assert not f, (x, y, th)
        elif p.distance(_W7_OBSTACLES) > 1e-6:
            assert f, (x, y, th)


def test_pose_check_where_the_object_lies_and_touching() -> None:
    t = utak.Tabletop(door_world(2.5, L_SMALL), mode="exact")
    c = pose_check(t, "L")
    x, y, th = t.objects["L"].pose
    assert c.free(x, y, th)
    # Flush against the wall's west face (x = 11): the L's east edge is 7 - x_ref from it.
    dx = 11.0 - 7.0
    assert c.free(x + dx, y - 2.0, th)  # touching counts as free
    assert not c.free(x + dx + 0.01, y - 2.0, th)
    assert c.radius == pytest.approx(max(math.hypot(*(np.array(v) - [x, y])) for v in L_SMALL))
    with pytest.raises(ValueError, match="no object"):
        PoseCheck(t.core, 9)
    with pytest.raises(ValueError, match="shape"):
        c.free_many(np.zeros((3, 2)))


@PROPERTY
@given(
    st.tuples(st.floats(2.0, 46.0), st.floats(2.0, 46.0), st.floats(-3.2, 3.2)),
    st.one_of(
        st.tuples(st.floats(-6.0, 6.0), st.floats(-6.0, 6.0), st.just(0.0)),
        st.tuples(st.just(0.0), st.just(0.0), st.floats(-1.5, 1.5)),
    ),
)
def test_exact_moves_agree_with_dense_samples(q: tuple[float, float, float], m: tuple[float, float, float]) -> None:
    c = _W7_CHECK
    free = bool(c.moves_free(np.array([q]), np.array([m]))[0])
    samples = densify(np.array([q, np.add(q, m)]), c.radius, 0.002)
    clear = bool(c.free_many(samples).all())
    if free:
        assert clear, (q, m)  # exact: every sample of a free motion is free
    elif clear:
        # Blocked, yet every sample clear: a graze between the samples, or a contact at the
        # very end (which counts, as in pushto and turn): 0.999 of the motion is then free.
        deeper = densify(np.array([q, np.add(q, m)]), c.radius, 1e-4)
        assert not c.free_many(deeper).all() or c.moves_free(np.array([q]), np.array([np.multiply(m, 0.999)]))[0], (q, m)


def test_moves_free_refuses_mixed_moves() -> None:
    c = pose_check(utak.Tabletop(5), "brick")
    with pytest.raises(ValueError, match="not both"):
        c.moves_free(np.array([[13.0, 16.0, 0.0]]), np.array([[1.0, 0.0, 0.1]]))
    with pytest.raises(ValueError, match="poses for"):
        c.moves_free(np.zeros((2, 3)), np.zeros((1, 3)))


# -- OMPL through the benchmark (only where its bindings are installed) -------------------

_BENCH = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_moving_peers.py"


def _bench() -> Any:
    spec = importlib.util.spec_from_file_location("utak_bench_moving_peers", _BENCH)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules["utak_bench_moving_peers"] = mod
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("planner", ["RRTConnect", "KPIECE1", "BITstar"])
def test_ompl_plans_through_the_shared_test(planner: str) -> None:
    pytest.importorskip("ompl")
    bench = _bench()
    bench.ompl_setup(7)
    t = utak.Tabletop(5, mode="exact")
    x, y, th = t.objects["brick"].pose
    run, first = bench.run_ompl(planner, t, "brick", (x + 24, y, th), 2.0, 0.1)
    assert run.ok and run.poses is not None
    check = pose_check(t, "brick")
    assert np.allclose(run.poses[0], (x, y, th)) and np.allclose(run.poses[-1], (x + 24, y, th))
    assert dense_overlaps(check, run.poses) == 0
    assert motion_length(run.poses, check.radius) >= 24.0 - 1e-9
    assert (first is not None) == (planner == "BITstar")
