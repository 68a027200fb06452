"""Contacts and digital representations through the Python API, against shapely (GEOS).

- Digital representation: every object's squares equal the per-square GEOS intersection
  oracle of conftest (``squares_of``).
- slide: the first point of Utak's segment in the closed occupied squares is GEOS's
  segment/union intersection, nearest point along the segment.
- pushto / turn: the moving polygon is sampled densely (vectorized GEOS overlap areas) and
  the first overlapping sample bisected to 1e-12. Sampling can be late (it may step over a
  short grazing window) but never early, so the checks are one-sided in the safe direction:
  the implementation's contact is *no later* than the sampled one (and Utak's exact point
  contact), and *something is really touched* just past the implementation's contact (GEOS
  overlap area > 0, or Utak's point in a closed occupied square) -- so it is not early.
  The random worlds are in general position (random float vertices and rotations).

The implementation counts overlaps deeper than TOL = 1e-9 only, so contacts may lag by
TOL / (approach rate); the tolerances below allow that and no more than 2e-7.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from conftest import DEEP, PROPERTY, SHAPES, TOL, direction, obj, occupied_union, place, random_star, random_world, room, squares_of, verge_squares, world_dict
from hypothesis import assume, given
from hypothesis import strategies as st
from shapely.geometry import Point, Polygon, box

import utak

EPS = 0.01
LATE = 2e-7
PAST = 1e-5


# --------------------------------------------------------------------------------------
# digital representation
# --------------------------------------------------------------------------------------

shape_names = st.sampled_from(sorted(SHAPES))


@PROPERTY
@given(
    kind=st.one_of(shape_names, st.just("star")),
    seed=st.integers(0, 2**31 - 1),
    scale=st.floats(0.2, 1.5),
    theta=st.floats(0, 2 * math.pi),
    cx=st.floats(8.0, 16.0),
    cy=st.floats(8.0, 16.0),
    snap=st.booleans(),
)
def test_digital_representation_equals_geos_per_square(kind: str, seed: int, scale: float, theta: float, cx: float, cy: float, snap: bool) -> None:
    rng = np.random.default_rng(seed)
    if kind == "star":
        shape = random_star(rng, 3.0 * scale)
    else:
        shape = [(x * scale, y * scale) for x, y in SHAPES[kind]]
    if snap:
        # Grid-aligned variant: unrotated, at an integer or half-integer offset.
        theta, cx, cy = 0.0, round(cx * 2) / 2, round(cy * 2) / 2
        snapped = [(round(x * 2) / 2, round(y * 2) / 2) for x, y in shape]
        shape = [q for k, q in enumerate(snapped) if q != snapped[k - 1]]
        assume(len(shape) >= 3)
    poly = place(shape, theta, (cx, cy))
    assume(Polygon(poly).is_valid and Polygon(poly).area > 1e-6)
    assume(all(0.0 <= x <= 26.0 and 0.0 <= y <= 26.0 for x, y in poly))
    t = utak.Tabletop(world_dict((26, 26), [obj("P", "A", poly, movable=False)], (1.5, 1.5)))
    # A fixed object may run into the verge; the squares it shares show as verge.
    want = squares_of(poly, 26, 26) - verge_squares(room(26, 26), 26, 26)
    assert set(t.objects["P"].squares) == want


def test_aligned_unit_square_one_square_diagonal_four() -> None:
    u = SHAPES["unit_square"]
    for off, want in [((5.0, 5.0), 1), ((5.3, 5.2), 4), ((5.5, 5.0), 2), ((5.0 + 1e-10, 5.0), 1)]:
        t = utak.Tabletop(world_dict((12, 12), [obj("u", "A", place(u, 0.0, off))], (1.5, 1.5)))
        assert len(t.objects["u"].squares) == want, off


# --------------------------------------------------------------------------------------
# slide
# --------------------------------------------------------------------------------------


def _achieved_range(d: float, t_lo: float | None, t_hi: float | None, back: float) -> tuple[float, float]:
    def ach(t: float | None) -> float:
        return d if t is None or t > d else max(0.0, t - back)

    return ach(t_lo), ach(t_hi)


def _rate_floor(u: tuple[float, float]) -> float:
    comps = [abs(c) for c in u if c != 0.0]
    return max(0.01, min(comps))


def _random_dir(rng: np.random.Generator) -> float:
    return float(rng.integers(8)) * math.pi / 4 if rng.random() < 0.25 else float(rng.uniform(0, 2 * math.pi))


@PROPERTY
@given(seed=st.integers(0, 2**31 - 1))
def test_slide_equals_geos_segment_contact(seed: int) -> None:
    rng = np.random.default_rng(seed)
    w, h = int(rng.integers(14, 26)), int(rng.integers(14, 26))
    t = utak.Tabletop(random_world(rng, w, h, int(rng.integers(2, 8))))
    for _ in range(5):
        d = float(rng.uniform(-12, 12))
        theta = _random_dir(rng)
        u0 = direction(theta)
        u = (u0[0] * math.copysign(1, d), u0[1] * math.copysign(1, d))
        p = t.position
        own = (math.floor(p[0]), math.floor(p[1]))
        contact = point_contact_geos(t, p, u, abs(d) + 1e-6, own)
        r = t.slide(d, theta)
        early = 2 * TOL / _rate_floor(u)
        lo, hi = _achieved_range(abs(d), None if contact is None else contact - early, contact, EPS)
        assert lo - 1e-9 <= abs(r.achieved) <= hi + 1e-9, (seed, p, d, theta, contact, r)
        if contact is not None and contact < abs(d) - 1e-6:
            assert r.response == "HIT!"
        if contact is None:
            assert r.response == "OK"


def point_contact_geos(t: utak.Tabletop, p: tuple[float, float], u: tuple[float, float], d: float, own: tuple[int, int], skip: str | None = None) -> float | None:
    from conftest import point_contact

    return point_contact(p, u, d, occupied_union(t, skip=skip, own=own))


# --------------------------------------------------------------------------------------
# pushto and turn: dense sampling + bisection, one-sided checks
# --------------------------------------------------------------------------------------


def _obstacles_digital(t: utak.Tabletop, held: str) -> shapely.Geometry:
    """Closed occupied squares other than the held object's (the object's contact is with
    their open interiors, i.e. positive overlap area with their union)."""
    return occupied_union(t, skip=held)


def _obstacles_exact(t: utak.Tabletop, held: str | None) -> shapely.Geometry:
    """The Cartesian obstacles: the other objects' polygons and the outside of the verge."""
    w, h = t.size
    parts = [box(-3, -3, w + 3, h + 3).difference(Polygon(t.core.verge()))]
    parts += [Polygon(o.polygon) for n, o in t.objects.items() if n != held]
    return shapely.union_all(parts)


def _poses(poly: np.ndarray, motion: tuple, ts: np.ndarray) -> np.ndarray:
    """Polygons of ``poly`` at parameters ``ts`` of a translation ("T", u) or a clockwise
    or counter-clockwise rotation ("R", centre, cw)."""
    if motion[0] == "T":
        u = np.asarray(motion[1])
        coords = poly[None, :, :] + ts[:, None, None] * u[None, None, :]
    else:
        c, cw = np.asarray(motion[1]), motion[2]
        a = ts if cw else -ts
        s, co = np.sin(a)[:, None], np.cos(a)[:, None]
        r = poly - c
        x = c[0] + r[None, :, 0] * co + r[None, :, 1] * s
        y = c[1] - r[None, :, 0] * s + r[None, :, 1] * co
        coords = np.stack([x, y], axis=-1)
    return shapely.polygons(coords)


def _overlap(polys: np.ndarray, obstacles: shapely.Geometry) -> np.ndarray:
    return shapely.area(shapely.intersection(polys, obstacles)) > 1e-15


def first_overlap(poly: np.ndarray, motion: tuple, tmax: float, obstacles: shapely.Geometry, n: int = 600) -> float | None:
    """First parameter in [0, tmax] at which the moving polygon overlaps ``obstacles`` with
    positive area, by sampling every tmax / n and bisecting the first bracket to 1e-12."""
    ts = np.linspace(0.0, tmax, n + 1)
    hit = _overlap(_poses(poly, motion, ts), obstacles)
    if not hit.any():
        return None
    k = int(np.argmax(hit))
    if k == 0:
        return 0.0
    lo, hi = float(ts[k - 1]), float(ts[k])
    while hi - lo > 1e-12:
        mid = 0.5 * (lo + hi)
        if _overlap(_poses(poly, motion, np.array([mid])), obstacles)[0]:
            hi = mid
        else:
            lo = mid
    return hi


def _overlaps_at(poly: np.ndarray, motion: tuple, t: float, obstacles: shapely.Geometry) -> bool:
    return bool(_overlap(_poses(poly, motion, np.array([t])), obstacles)[0])


def _grasped(rng: np.random.Generator, mode: str) -> utak.Tabletop | None:
    w, h = int(rng.integers(16, 26)), int(rng.integers(16, 26))
    t = utak.Tabletop(random_world(rng, w, h, int(rng.integers(3, 8))), mode=mode)
    if t.hold().response != "OK":
        return None
    return t


def _disk_clear(t: utak.Tabletop, p: tuple[float, float], held: str, r: float) -> bool:
    return _obstacles_exact(t, held).distance(Point(p)) > r + 1e-6


def check_pushto(t: utak.Tabletop, d: float, theta: float, mode: str) -> None:
    held = t.holding
    assert held is not None
    poly = np.asarray(t.objects[held].polygon)
    p = t.position
    u0 = direction(theta)
    u = (u0[0] * math.copysign(1, d), u0[1] * math.copysign(1, d))
    dd = abs(d)
    own = (math.floor(p[0]), math.floor(p[1]))
    if mode == "exact":
        obstacles = _obstacles_exact(t, held)
        others = obstacles
        r_gap = 0.01
        line_pt = None

        def pt_touch(s: float) -> bool:
            return others.distance(Point(p[0] + u[0] * s, p[1] + u[1] * s)) <= r_gap + 1e-9

        # Utak's disk: first s where distance <= r, by sampling + bisection of the distance.
        ss = np.linspace(0, dd, 601)
        dist = shapely.distance(shapely.points(np.array(p)[None, :] + ss[:, None] * np.array(u)[None, :]), others)
        close = dist <= r_gap
        if close.any():
            k = int(np.argmax(close))
            lo, hi = float(ss[max(k - 1, 0)]), float(ss[k])
            while hi - lo > 1e-12:
                mid = 0.5 * (lo + hi)
                lo, hi = (lo, mid) if pt_touch(mid) else (mid, hi)
            line_pt = hi
        t_pt = line_pt
        pt_early = 1e-9
    else:
        obstacles = _obstacles_digital(t, held)
        t_pt = point_contact_geos(t, p, u, dd + 1e-6, own, skip=held)
        pt_early = 2 * TOL / _rate_floor(u)

        def pt_touch(s: float) -> bool:
            return t_pt is not None and t_pt <= s + pt_early
    t_obj = first_overlap(poly, ("T", u), dd + 1e-6, obstacles)
    r = t.pushto(d, theta)
    a = abs(r.achieved)
    what = (mode, held, p, d, theta, t_obj, t_pt, r)
    firsts = [x for x in (t_obj, t_pt) if x is not None]
    first = min(firsts) if firsts else None
    if r.response == "OK":
        assert a == dd
        assert first is None or first >= dd - LATE, what
        return
    assert r.response == "HIT!", what
    t_i = a + EPS if a > 0 else EPS  # contact at or before this
    # Not late: nothing was touched before the implementation's contact.
    if a > 0:
        assert first is not None and t_i <= first + LATE + pt_early, what
    # Not early: just past it, the object overlaps an obstacle or Utak's point touches one.
    assert _overlaps_at(poly, ("T", u), t_i + PAST, obstacles) or pt_touch(t_i + PAST), what


def check_turn(t: utak.Tabletop, phi: float, mode: str) -> None:
    held = t.holding
    assert held is not None
    poly = np.asarray(t.objects[held].polygon)
    c = t.position
    obstacles = _obstacles_exact(t, held) if mode == "exact" else _obstacles_digital(t, held)
    r_max = float(np.hypot(*(poly - np.asarray(c)).T).max())
    motion = ("R", c, phi >= 0)
    amount = abs(phi)
    n = max(600, int(amount * r_max / 0.01))
    psi = first_overlap(poly, motion, amount, obstacles, n=n)
    r = t.turn(phi)
    a = abs(r.achieved)
    what = (mode, held, c, phi, psi, r)
    back = EPS / r_max
    if r.response == "OK":
        assert a == amount
        assert psi is None or psi >= amount - LATE, what
        return
    assert r.response == "HIT!", what
    psi_i = a + back if a > 0 else back
    if a > 0:
        assert psi is not None and psi_i <= psi + LATE, what
    assert _overlaps_at(poly, motion, psi_i + PAST / r_max, obstacles), what


@PROPERTY
@given(seed=st.integers(0, 2**31 - 1), mode=st.sampled_from(["digital", "exact"]))
def test_pushto_and_turn_against_sampled_geos_contacts(seed: int, mode: str) -> None:
    rng = np.random.default_rng(seed)
    t = _grasped(rng, mode)
    if t is None:
        return
    for _ in range(4):
        held = t.holding
        assert held is not None
        if mode == "exact" and not _disk_clear(t, t.position, held, 0.01):
            # The implementation shrinks Utak's disk toward an obstacle he already touches;
            # such starts are not compared.
            return
        if rng.random() < 0.5:
            check_pushto(t, float(rng.uniform(-6, 6)), _random_dir(rng), mode)
        else:
            check_turn(t, float(rng.uniform(-math.pi, math.pi)), mode)
        if mode == "digital":
            t.check_invariants()


@pytest.mark.slow
def test_pushto_and_turn_against_geos_deep() -> None:
    rng = np.random.default_rng(99)
    for _ in range(200 * DEEP):
        seed = int(rng.integers(2**31))
        for mode in ("digital", "exact"):
            r2 = np.random.default_rng(seed)
            t = _grasped(r2, mode)
            if t is None:
                continue
            for _ in range(6):
                if mode == "exact" and not _disk_clear(t, t.position, t.holding, 0.01):
                    break
                if r2.random() < 0.5:
                    check_pushto(t, float(r2.uniform(-6, 6)), _random_dir(r2), mode)
                else:
                    check_turn(t, float(r2.uniform(-math.pi, math.pi)), mode)


# --------------------------------------------------------------------------------------
# exact and focus slides
# --------------------------------------------------------------------------------------


@PROPERTY
@given(seed=st.integers(0, 2**31 - 1), levels=st.integers(3, 8))
def test_focus_contact_bounds(seed: int, levels: int) -> None:
    # The focus method's contact is never beyond the exact point contact with the Cartesian
    # shapes, and there Utak is within one last-level cell diagonal of an obstacle.
    rng = np.random.default_rng(seed)
    w, h = int(rng.integers(14, 26)), int(rng.integers(14, 26))
    t = utak.Tabletop(random_world(rng, w, h, int(rng.integers(2, 8))), mode="focus", focus_levels=levels)
    obstacles = _obstacles_exact(t, None)
    boundary = obstacles.boundary
    p = t.position
    for _ in range(4):
        d = float(rng.uniform(0.5, 15))
        theta = _random_dir(rng)
        u = direction(theta)
        f = t.focus_contact(d, theta)
        line = shapely.LineString([p, (p[0] + u[0] * d, p[1] + u[1] * d)])
        hit = line.intersection(boundary)
        exact = None if hit.is_empty else min(line.project(Point(c)) for c in shapely.get_coordinates(hit))
        if f is None:
            assert exact is None, (seed, theta, d, exact)
            continue
        if exact is not None:
            assert f <= exact + 1e-9
        q = Point(p[0] + u[0] * f, p[1] + u[1] * f)
        assert obstacles.distance(q) <= math.sqrt(2) * 0.5**levels + 1e-9


@PROPERTY
@given(seed=st.integers(0, 2**31 - 1))
def test_exact_slide_against_geos_disk_distance(seed: int) -> None:
    # Exact mode: Utak is a disk of diameter min_gap = 0.02; he halts epsilon before the
    # first point of his segment within 0.01 of a Cartesian obstacle.
    rng = np.random.default_rng(seed)
    w, h = int(rng.integers(14, 26)), int(rng.integers(14, 26))
    t = utak.Tabletop(random_world(rng, w, h, int(rng.integers(2, 8))), mode="exact")
    obstacles = _obstacles_exact(t, None)
    for _ in range(4):
        p = t.position
        if obstacles.distance(Point(p)) <= 0.01 + 1e-6:
            return
        d = float(rng.uniform(0.5, 12))
        theta = _random_dir(rng)
        u = direction(theta)
        ss = np.linspace(0, d + 1e-6, 2001)
        dist = shapely.distance(shapely.points(np.array(p)[None, :] + ss[:, None] * np.array(u)[None, :]), obstacles)
        r = t.slide(d, theta)
        close = dist <= 0.01
        if r.response == "OK":
            assert not close[:-1].any() or float(ss[int(np.argmax(close))]) >= d - LATE
            continue
        s_i = r.achieved + EPS
        # Not late: sampling finds no touch before it; not early: a touch just past it.
        # (An achieved 0 only says the contact is within epsilon.)
        if close.any() and r.achieved > 0:
            assert s_i <= float(ss[int(np.argmax(close))]) + 1e-9
        q = Point(p[0] + u[0] * (s_i + PAST), p[1] + u[1] * (s_i + PAST))
        assert obstacles.distance(q) <= 0.01 + 1e-9, (seed, p, theta, d, r)


# --------------------------------------------------------------------------------------
# the thesis's cases through the Python API (sketches in crates/utak-tabletop/tests/it/thesis_cases.rs)
# --------------------------------------------------------------------------------------


def _stick(mode: str, utak_x: float, post: tuple[float, float]) -> utak.Tabletop:
    stick = obj("stick", "S", place(SHAPES["stick"], 0.0, (20.0, 6.0)))
    block = obj("post", "P", place(SHAPES["unit_square"], 0.0, post), movable=False)
    t = utak.Tabletop(world_dict((40, 40), [stick, block], (utak_x, 5.5)), mode=mode)
    assert t.hold("N").response == "OK"
    return t


def test_figure_iii_11_thesis1979_jumps_the_post_digital_does_not() -> None:
    # Stick [20, 21] x [6, 20] held at its south end from (20.8, 5.5); post at square (21, 20).
    # The exact contact: the post's corner (0.2, 14.5) from Utak enters the stick's top edge
    # when psi = 2 atan(0.2 / 14.5); achieved = psi - epsilon / |(-0.8, 14.5)|.
    d = _stick("digital", 20.8, (21.0, 20.0))
    r = d.turnd(15)
    assert r.response == "HIT!"
    assert r.achieved == pytest.approx(2 * math.atan(0.2 / 14.5) - 0.01 / math.hypot(0.8, 14.5), abs=1e-8)
    t = _stick("thesis1979", 20.8, (21.0, 20.0))
    r = t.turnd(15)
    assert r.response == "OK" and r.achieved == pytest.approx(math.radians(15), abs=1e-12)
    # After the jump the stick lies beyond the post: both on the TABLE, not overlapping.
    t.check_invariants()
    post = Polygon(t.objects["post"].polygon)
    assert Polygon(t.objects["stick"].polygon).intersection(post).area == 0.0


def test_figure_iii_12_canal_trap_and_figure_iii_13_remedy() -> None:
    canal = [(10, 10), (17, 10), (17, 20), (14.5, 20), (14.5, 12), (13, 12), (13, 20), (10, 20)]
    d = world_dict((30, 30), [obj("canal", "A", canal)], (13.5, 24.5))
    t = utak.Tabletop(d)
    t.slide(20, "S")
    assert t.utak.square == (13, 12) and t.hold().response == "OK"
    assert t.pushto(0.25, "E").response == "OK"
    assert t.overlay == "A"
    t.letgo()
    for k in range(16):
        s = t.copy()
        s.slide(5, k * math.pi / 8)
        assert s.utak.square == (13, 12), k
    strict = utak.Tabletop(d, strict_grasp=True)
    strict.slide(20, "S")
    before = strict.fingerprint()
    assert strict.hold().response == "NIL" and strict.fingerprint() == before
