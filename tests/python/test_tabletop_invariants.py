"""Invariants under long random action sequences, through the Python API (SPEC §2).

After every action: the digital representations do not overlap (``check_invariants``) and
``t.table`` equals the direct shapely computation of every representation (every few
actions: it is the slow part); every object stays congruent to its base polygon within
1e-9; a refused action (NIL) leaves the fingerprint identical. The same seed gives the same
trace; copies are independent; a pickled state continues identically.
"""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pytest
from conftest import DEEP, PROPERTY, congruence_error, oracle_table, random_world
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import Point, Polygon

import utak


def random_action(rng: np.random.Generator, t: utak.Tabletop) -> tuple[str, tuple]:
    """Mostly possible actions, some refused on purpose; free slides often aim at a movable
    object so that grasps, pushes and turns happen."""
    x = rng.random()
    word = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"][int(rng.integers(8))]
    ang = float(rng.uniform(0, 2 * math.pi))
    dirn = word if rng.random() < 0.3 else ang
    if t.holding is not None:
        if x < 0.45:
            return "pushto", (float(rng.uniform(-5, 5)), dirn)
        if x < 0.85:
            return ("turnd", (float(rng.uniform(-90, 90)),)) if rng.random() < 0.3 else ("turn", (float(rng.uniform(-1.6, 1.6)),))
        if x < 0.95:
            return "letgo", ()
        return ("slide", (1.0, dirn)) if x < 0.975 else ("hold", ())
    if x < 0.55:
        movable = [o for o in t.objects.values() if o.movable]
        if movable and rng.random() < 0.6:
            o = movable[int(rng.integers(len(movable)))]
            c = np.asarray(o.polygon).mean(axis=0)
            v = c - np.asarray(t.position)
            return "slide", (float(np.hypot(*v)), float(math.atan2(v[0], v[1])))
        return "slide", (float(rng.uniform(-6, 6)), dirn)
    if x < 0.9:
        k = int(rng.integers(3))
        if k == 0:
            return "hold", ()
        if k == 1:
            return "hold", (word,)
        names = list(t.objects)
        return "hold", ((t.objects[names[int(rng.integers(len(names)))]].colour if names else "A"),)
    return [("pushto", (2.0, dirn)), ("turn", (0.5,)), ("letgo", ())][int(rng.integers(3))]


def apply(t: utak.Tabletop, act: tuple[str, tuple]) -> utak.ActionResult:
    name, args = act
    return getattr(t, name)(*args)


def make(seed: int, mode: str) -> utak.Tabletop:
    rng = np.random.default_rng(seed)
    w, h = int(rng.integers(18, 28)), int(rng.integers(18, 28))
    return utak.Tabletop(random_world(rng, w, h, int(rng.integers(4, 9))), mode=mode)


def _assert_utak_outside_shapes(t: utak.Tabletop, mode: str, what: object) -> None:
    """Utak stays inside the verge and outside every shape; in the digital modes he may be
    inside the polygon whose representation holds his own square (OVERLAY: his own square
    never counts), in the Cartesian modes never."""
    p = Point(t.position)
    assert Polygon(t.core.verge()).contains(p), what
    square = t.utak.square
    for name, o in t.objects.items():
        if Polygon(o.polygon).contains(p):
            assert mode in ("digital", "thesis1979") and tuple(square) in {tuple(s) for s in o.squares}, (what, name)


def run(seed: int, mode: str, n: int, check: bool = True, table_every: int = 20) -> tuple[list[int], dict[str, int]]:
    t = make(seed, mode)
    rng = np.random.default_rng(seed + 10_000)
    trace: list[int] = []
    counts = {"OK": 0, "HIT!": 0, "NIL": 0}
    for step in range(n):
        act = random_action(rng, t)
        before = t.fingerprint()
        r = apply(t, act)
        counts[r.response] += 1
        trace.append(t.fingerprint())
        if not check:
            continue
        what = (seed, mode, step, act, r)
        if r.response == "NIL":
            assert t.fingerprint() == before, what
            assert r.achieved == 0.0
        assert abs(r.achieved) <= abs(r.intended) + 1e-12, what
        if mode in ("digital", "thesis1979"):
            t.check_invariants()
            if step % table_every == 0:
                np.testing.assert_array_equal(t.table, oracle_table(t), err_msg=str(what))
        _assert_utak_outside_shapes(t, mode, what)
        if step % 10 == 0:
            for name, o in t.objects.items():
                assert congruence_error(np.asarray(o.base), np.asarray(o.polygon)) < 1e-9, (what, name)
    return trace, counts


@pytest.mark.parametrize("mode", ["digital", "thesis1979", "exact", "focus"])
def test_random_sequences_keep_invariants(mode: str) -> None:
    totals = {"OK": 0, "HIT!": 0, "NIL": 0}
    for seed in range(3):
        _, c = run(seed, mode, 400)
        for k in totals:
            totals[k] += c[k]
    assert all(v > 30 for v in totals.values()), totals


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["digital", "thesis1979", "exact", "focus"])
def test_random_sequences_keep_invariants_deep(mode: str) -> None:
    for seed in range(100, 100 + 10 * DEEP):
        run(seed, mode, 2500, table_every=50)


@PROPERTY
@given(seed=st.integers(0, 2**31 - 1), mode=st.sampled_from(["digital", "thesis1979"]))
def test_table_equals_direct_computation_after_actions(seed: int, mode: str) -> None:
    # Every 5th action, the whole TABLE against the shapely computation.
    run(seed, mode, 60, table_every=5)


def test_same_seed_same_trace() -> None:
    for mode in ("digital", "thesis1979", "exact"):
        a, _ = run(77, mode, 600, check=False)
        b, _ = run(77, mode, 600, check=False)
        c, _ = run(78, mode, 600, check=False)
        assert a == b, mode
        assert a != c, mode


def test_copy_is_independent_and_replays_identically() -> None:
    for seed, mode in [(3, "digital"), (4, "exact"), (5, "thesis1979")]:
        t = make(seed, mode)
        rng = np.random.default_rng(seed)
        for _ in range(300):
            apply(t, random_action(rng, t))
        frozen = t.fingerprint()
        table = t.table.copy()
        c = t.copy()
        d = copy.deepcopy(t)
        assert c.fingerprint() == d.fingerprint() == frozen
        rng_c = copy.deepcopy(rng)
        fc = []
        for _ in range(300):
            apply(c, random_action(rng_c, c))
            fc.append(c.fingerprint())
        assert t.fingerprint() == frozen and (t.table == table).all(), "acting on the copy changed the original"
        assert c.fingerprint() != frozen
        # The deep copy is independent of the first copy too.
        assert d.fingerprint() == frozen
        for k, want in enumerate(fc):
            apply(t, random_action(rng, t))
            assert t.fingerprint() == want, (seed, k)


@pytest.mark.parametrize("mode", ["digital", "exact"])
def test_pickle_round_trip_continues_identically(mode: str) -> None:
    # In the exact mode too: the restored state, TABLE included (shared squares and all),
    # must be the original's, or its fingerprint, later grasps and retina differ.
    for seed in (0, 1, 11):
        t = make(seed, mode)
        rng = np.random.default_rng(seed)
        for step in range(400):
            apply(t, random_action(rng, t))
            if step % 50 == 49:
                u = pickle.loads(pickle.dumps(t))
                np.testing.assert_array_equal(u.table, t.table, err_msg=f"seed {seed} step {step}")
                assert u.fingerprint() == t.fingerprint(), (seed, step)
        u = pickle.loads(pickle.dumps(t))
        rng_u = copy.deepcopy(rng)
        for _ in range(200):
            apply(t, random_action(rng, t))
            apply(u, random_action(rng_u, u))
            assert u.fingerprint() == t.fingerprint()


def test_no_drift_after_many_turns() -> None:
    # The L-shape turned and pushed 3000 times stays congruent to its base (III.1.2).
    t = utak.Tabletop(utak.World.predefined(7))
    assert t.hold().response == "OK"
    for k in range(1000):
        t.turn(0.7)
        t.pushto(0.2, k * 0.37)
        t.turn(-0.31)
    o = t.objects[t.holding]
    assert congruence_error(np.asarray(o.base), np.asarray(o.polygon)) < 1e-9
    t.check_invariants()
    np.testing.assert_array_equal(t.table, oracle_table(t))
