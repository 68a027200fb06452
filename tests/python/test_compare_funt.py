"""Funt's rotation on a purely digital representation (thesis appendix A.3), and its lemmas.

Line numbers refer to the thesis text ``../shared/seed/000_3507bfd9cd4114eb.txt``. The
definition (line 2409): "The image square R of Q after rotation rho is computed by the
following method. Let P be the centrepoint of square Q. Now with centre C and radius CP,
rotate P by amount alpha to a new position P' and determine which square of the array
contains P'. [...] The transformed situation SIT2 consists of the set of all image squares
under rho."

The lemmas are existential ("there is a sequence of rotations such that ..."): the tests build
the sequences the way the thesis's proofs do (45-degree rotations alternating with staggered
rotations), searching the staggered rotations over a small set of centres and angles with a
per-square oracle, and then replay every sequence through :func:`funt_sequence`.
"""

from __future__ import annotations

import functools
import math
from collections import deque
from collections.abc import Callable, Iterator

import numpy as np
import pytest
from conftest import PROPERTY
from hypothesis import given
from hypothesis import strategies as st
from scipy import ndimage

import utak
from utak.compare import exact_rotation, funt_rotate, funt_sequence

Square = tuple[int, int]
Move = tuple[tuple[float, float], float]


# -- the oracle: one square at a time, complex arithmetic ------------------------------------
def image(q: Square, centre: tuple[float, float], angle: float) -> tuple[int, int]:
    """The image square of square ``q`` (A.3, line 2409), computed alone: P' = C + (P - C)
    e^{-i alpha} (clockwise), then the square containing P' (half-open, edges snapped at 1e-9)."""
    z = complex(q[0] + 0.5 - centre[0], q[1] + 0.5 - centre[1]) * complex(math.cos(angle), -math.sin(angle))
    return (math.floor(round(centre[0] + z.real, 9)), math.floor(round(centre[1] + z.imag, 9)))


def oracle_image_exact(q: Square, centre: tuple[float, float], angle: float) -> tuple[float, float]:
    z = complex(q[0] + 0.5 - centre[0], q[1] + 0.5 - centre[1]) * complex(math.cos(angle), -math.sin(angle))
    return (centre[0] + z.real, centre[1] + z.imag)


def axis(d: tuple[int, int]) -> int:
    """The axis distance of A.3 (line 2469): max(|ix|, |iy|)."""
    return max(abs(d[0]), abs(d[1]))


def holes(m: np.ndarray) -> int:
    return int((ndimage.binary_fill_holes(m) & ~m).sum())


def pieces(m: np.ndarray) -> int:
    return int(ndimage.label(m, structure=np.ones((3, 3), bool))[1])


masks = st.integers(1, 10).flatmap(
    lambda h: st.integers(1, 10).flatmap(
        lambda w: st.lists(st.booleans(), min_size=h * w, max_size=h * w).map(lambda v: np.array(v, bool).reshape(h, w))
    )
)
centres = st.tuples(st.floats(-3, 13, allow_nan=False), st.floats(-3, 13, allow_nan=False))
angles = st.floats(-7, 7, allow_nan=False)


# -- the definition --------------------------------------------------------------------------
@PROPERTY
@given(masks, centres, angles)
def test_each_square_maps_as_the_definition_says(mask: np.ndarray, centre: tuple[float, float], angle: float) -> None:
    """A.3, line 2409: "The transformation is carried out by rotating each square Q in SIT1
    independently" -- each image square equals the per-square oracle's, and the new situation
    is "the set of all image squares" on the array; merges, drops and splits recount."""
    r = funt_rotate(mask, centre, angle)
    h, w = mask.shape
    src = [(i, j) for j in range(h) for i in range(w) if mask[j, i]]
    assert [tuple(s) for s in r.sources.tolist()] == src
    targets = [tuple(t) for t in r.targets.tolist()]
    for q, t in zip(src, targets):
        x, y = oracle_image_exact(q, centre, angle)
        for v, got in ((x, t[0]), (y, t[1])):
            # Where P' lies within 1e-6 of an edge the two arithmetics may round apart.
            assert got in {math.floor(v - 1e-6), math.floor(v + 1e-6)}
            if abs(v - round(v)) > 1e-6:
                assert got == math.floor(v)
    on = {t for t in targets if 0 <= t[0] < w and 0 <= t[1] < h}
    assert {(i, j) for j, i in zip(*np.nonzero(r.mask))} == on
    assert r.dropped == sum(1 for t in targets if not (0 <= t[0] < w and 0 <= t[1] < h))
    assert r.merged == len(src) - r.dropped - len(on)
    by = dict(zip(src, targets))
    splits = 0
    for (i, j), t in by.items():
        for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
            u = by.get((i + di, j + dj))
            if u is not None and axis((u[0] - t[0], u[1] - t[1])) >= 2:
                splits += 1
    assert r.splits == splits


def test_conventions_follow_the_table() -> None:
    """SPEC §1: square (i, j) is ``mask[j, i]``; positive angles turn clockwise, so a square
    north of the centre goes east under a quarter turn."""
    m = np.zeros((5, 5), bool)
    m[4, 2] = True  # square (2, 4): two north of the centre square (2, 2)
    r = funt_rotate(m, (2.5, 2.5), math.pi / 2)
    assert r.targets.tolist() == [[4, 2]] and r.mask[2, 4]


def test_bad_input_is_refused() -> None:
    with pytest.raises(ValueError, match="2-D"):
        funt_rotate(np.zeros(4, bool), (0, 0), 1.0)
    with pytest.raises(ValueError, match="boolean"):
        funt_rotate(np.zeros((2, 2), int), (0, 0), 1.0)
    with pytest.raises(ValueError, match="finite"):
        funt_rotate(np.zeros((2, 2), bool), (0, math.nan), 1.0)
    with pytest.raises(ValueError, match="centre"):
        funt_rotate(np.zeros((2, 2), bool), (0,), 1.0)  # type: ignore[arg-type]


# -- collapsing: area never grows -----------------------------------------------------------
@PROPERTY
@given(masks, centres, angles)
def test_area_never_increases(mask: np.ndarray, centre: tuple[float, float], angle: float) -> None:
    """A.3, line 2411: "the centres of two edge-adjacent squares, when rotated by 45°, can map
    into the same square. This is a merge of two squares into one." Every square has exactly
    one image, so a rotation can only lose squares: area + merged + dropped = the old area."""
    r = funt_rotate(mask, centre, angle)
    assert r.area + r.merged + r.dropped == int(mask.sum())
    assert r.area <= int(mask.sum()) and r.merged >= 0


def test_figure_a31_merge_of_two_edge_adjacent_squares() -> None:
    """A.3, line 2411 (figure A3.1): two edge-adjacent squares turned by 45° can merge. Their
    centres are 1 apart, and a square holds two points 1 apart only across its diagonal: a
    45° turn is the one that lines them up so."""
    two = np.zeros((4, 5), bool)
    two[1, 1:3] = True
    def images(x: float, y: float, angle: float) -> int:
        return len({tuple(t) for t in funt_rotate(two, (x, y), angle).targets.tolist()})

    grid = [(x, y) for x in np.arange(0, 5, 0.25) for y in np.arange(0, 4, 0.25)]
    found = [(x, y) for x, y in grid if images(x, y, math.pi / 4) == 1]
    assert found and funt_rotate(two, found[0], math.pi / 4).merged == 1
    # Turned along an axis, never: two points 1 apart on a line parallel to an edge of the
    # grid always lie in different (half-open) squares.
    assert all(images(x, y, k * math.pi / 2) == 2 for x, y in grid for k in range(4))


def test_figure_a31_split_of_two_corner_adjacent_squares() -> None:
    """A.3, lines 2411-2456: "Similarly, the centres of two corner-adjacent squares can map
    into two non-edge-adjacent squares in a row. This is a split between two previously
    adjacent squares." Their centres are root2 apart; turned by 45° they lie in a row, 1 or 2
    squares apart."""
    two = np.zeros((5, 5), bool)
    two[1, 1] = two[2, 2] = True
    seen = set()
    for x in np.arange(0, 5, 0.125):
        for y in np.arange(0, 5, 0.125):
            r = funt_rotate(two, (x, y), math.pi / 4)
            (a, b) = r.targets.tolist()
            seen.add((abs(b[0] - a[0]), abs(b[1] - a[1])))
    assert seen == {(1, 0), (2, 0)}


def test_squares_collapse_at_generic_angles() -> None:
    """One turn of a solid 30x30 block loses squares at every whole degree from 2° to 86°
    about a generic centre, and from 2° to 88° about a square's corner except at 37° and
    53°, the whole degrees nearest the bijective 3-4-5 angles (36.87°, 53.13°) of the next
    test. Only turns of a degree or so (no square moves far enough to meet another) and
    quarter turns keep every square."""
    block = np.zeros((90, 90), bool)
    block[30:60, 30:60] = True

    def kept(centre: tuple[float, float]) -> list[int]:
        return [d for d in range(1, 90) if funt_rotate(block, centre, math.radians(d)).merged == 0]

    assert set(kept((45.3, 45.1))) <= {1, 87, 88, 89}
    assert set(kept((45.0, 45.0))) <= {1, 37, 53, 89}


@pytest.mark.parametrize("k", [1, 2, 3])
@pytest.mark.parametrize("about", ["centre", "corner"])
def test_pythagorean_angles_are_bijective(k: int, about: str) -> None:
    """What A.3 does not say: one turn need not lose a square. About a square's centre or
    corner, the turn whose cosine and sine are (2k^2+2k)/(2k^2+2k+1) and (2k+1)/(2k^2+2k+1)
    (the 3-4-5, 5-12-13, 7-24-25 triangles: 36.87°, 22.62°, 16.26°) maps squares one to one
    (Nouvel & Rémila, "Characterization of bijective discretized rotations", IWCIA 2004), and
    turning back restores the shape. Funt's scheme fails anyway: the lemmas need only some
    sequence of rotations, and the splits are there even at these angles."""
    a, b, c = 2 * k + 1, 2 * k * k + 2 * k, 2 * k * k + 2 * k + 1
    assert a * a + b * b == c * c
    angle = math.atan2(a, b)
    rng = np.random.default_rng(k)
    m = np.zeros((60, 60), bool)
    m[15:45, 15:45] = rng.random((30, 30)) < 0.6
    centre = (30.5, 30.5) if about == "centre" else (30.0, 30.0)
    r = funt_rotate(m, centre, angle)
    assert r.merged == 0 and r.dropped == 0 and r.splits > 0
    assert (funt_rotate(r.mask, centre, -angle).mask == m).all()


# -- spreading: holes and pieces ------------------------------------------------------------
@PROPERTY
@given(st.tuples(st.floats(6, 12), st.floats(6, 12)))
def test_spreading_opens_holes_at_45_degrees(centre: tuple[float, float]) -> None:
    """A.3, line 2456 (the split) and II.4.7, line 759 ("the depiction of an object on the
    array disintegrates"): a solid 6x6 block turned once by 45°, about any centre, merges
    squares and opens holes inside (empty squares it encloses), with splits between
    neighbours."""
    block = np.zeros((18, 18), bool)
    block[6:12, 6:12] = True
    r = funt_rotate(block, centre, math.pi / 4)
    assert r.merged >= 1 and r.splits >= 1 and holes(r.mask) >= 1


def test_the_l_of_world_7_disintegrates() -> None:
    """II.4.7, line 759: "after a few simulated motions the depiction of an object on the
    array disintegrates into a multitude of small isolated pieces." The L of world 7 turned
    about Utak by 10° at a time falls into pieces within three turns and keeps falling
    apart, while TABLETOP's turns of the same object keep it whole and exact."""
    t = utak.Tabletop(7)
    assert t.hold().response == "OK"
    w, h = t.size
    start = np.zeros((h, w), bool)
    for i, j in t.objects["L"].squares:
        start[j, i] = True
    steps = funt_sequence(start, [(t.position, math.radians(10))] * 36)
    assert pieces(steps[2].mask) >= 2
    assert pieces(steps[-1].mask) >= 4 and steps[-1].area < start.sum()
    for _ in range(36):
        assert t.turnd(10).response == "OK"
    again = np.zeros((h, w), bool)
    for i, j in t.objects["L"].squares:
        again[j, i] = True
    assert (again == start).all()


def test_squares_near_the_centre_of_a_small_turn_never_move() -> None:
    """Why repeated small turns lag: about a square's centre, a square's image is the nearest
    lattice point of its turned offset, so a square whose centre moves less than half a square
    along each axis (it moves 2 r sin(alpha / 2): 0.49 at r = 2 root2, alpha = 10°) lands back
    in itself. At 10° the 5x5 squares about the centre never move, however many turns either
    way; the 7x7 ones do at the first turn."""
    m = np.zeros((9, 9), bool)
    m[2:7, 2:7] = True
    for sign in (1, -1):
        assert (funt_sequence(m, [((4.5, 4.5), sign * math.radians(10))] * 36)[-1].mask == m).all()
    m[1:8, 1:8] = True
    assert not (funt_rotate(m, (4.5, 4.5), math.radians(10)).mask == m).all()


# -- exactness of quarter turns; no way back in general -------------------------------------
@PROPERTY
@given(masks, st.integers(-3, 12), st.integers(-3, 12), st.booleans(), st.integers(-4, 4))
def test_quarter_turns_about_a_square_centre_or_corner_are_exact(mask: np.ndarray, ci: int, cj: int, corner: bool, k: int) -> None:
    """A quarter turn about a square's centre or corner maps square centres onto square
    centres: a bijection with nothing merged or split, equal to the exact rotation."""
    centre = (float(ci), float(cj)) if corner else (ci + 0.5, cj + 0.5)
    r = funt_rotate(mask, centre, k * math.pi / 2)
    assert r.merged == 0 and r.splits == 0
    for q, t in zip(r.sources.tolist(), r.targets.tolist()):
        dx, dy = q[0] + 0.5 - centre[0], q[1] + 0.5 - centre[1]
        for _ in range(k % 4):
            dx, dy = dy, -dx  # clockwise quarter turn
        # centre + the turned offset is a square's centre: the image is that square.
        assert t == [math.floor(centre[0] + dx), math.floor(centre[1] + dy)]
    if r.dropped == 0:
        assert (r.mask == exact_rotation(mask, centre, k * math.pi / 2)).all()
        assert (funt_rotate(r.mask, centre, -k * math.pi / 2).mask == mask).all()


def test_rotating_back_does_not_restore() -> None:
    """The lost squares do not come back: a 6x6 block turned by 45° and back by -45° about
    its centre has fewer squares than it had (the merges of the first turn are final), and
    the L of world 7 turned 10° and back is not the L."""
    block = np.zeros((14, 14), bool)
    block[4:10, 4:10] = True
    there = funt_rotate(block, (7.0, 7.0), math.pi / 4)
    back = funt_rotate(there.mask, (7.0, 7.0), -math.pi / 4)
    assert back.area < block.sum() and not (back.mask == block).all()
    t = utak.Tabletop(7)
    w, h = t.size
    start = np.zeros((h, w), bool)
    for i, j in t.objects["L"].squares:
        start[j, i] = True
    there = funt_rotate(start, t.position, math.radians(10))
    back = funt_rotate(there.mask, t.position, math.radians(-10))
    assert not (back.mask == start).all()


@PROPERTY
@given(masks, centres, angles)
def test_rotating_back_never_gains(mask: np.ndarray, centre: tuple[float, float], angle: float) -> None:
    """Turning back is a rotation like any other: it can only lose more."""
    there = funt_rotate(mask, centre, angle)
    back = funt_rotate(there.mask, centre, -angle)
    assert back.area <= there.area <= int(mask.sum())


def test_exact_rotation_is_the_reference() -> None:
    """``exact_rotation`` digitises the exactly rotated shape at square centres: at angle 0 it
    is the shape, and a whole sequence turned at once is one digitisation (no drift)."""
    m = np.zeros((20, 20), bool)
    m[5:9, 6:15] = True
    assert (exact_rotation(m, (3.3, 7.1), 0.0) == m).all()
    full = exact_rotation(m, (10.0, 10.0), 2 * math.pi)
    assert (full == m).all()
    # Funt's 36 turns of 10 degrees do not come back; the exact turn does.
    steps = funt_sequence(m, [((10.0, 10.0), math.radians(10))] * 36)
    assert not (steps[-1].mask == m).all()


# -- the lemmas of A.3, built the way the proofs build them ---------------------------------
STAGGER_ANGLES = [math.radians(s * d) for d in (1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 30, 45) for s in (1, -1)]
STAGGER_CENTRES = [(u, v) for u in (0.0, 0.5, 1.0) for v in (0.0, 0.5, 1.0)]


def _moves(off: tuple[int, int]) -> Iterator[tuple[Move, tuple[int, int]]]:
    """Rotations of the two-square situation A = (0, 0), B = ``off``: centres near either
    square (relative to A's corner), the angles above. Yields ((centre, angle), new offset)."""
    for base in ((0, 0), off):
        for u, v in STAGGER_CENTRES:
            c = (base[0] + u, base[1] + v)
            for a in STAGGER_ANGLES:
                ta, tb = image((0, 0), c, a), image(off, c, a)
                yield (c, a), (tb[0] - ta[0], tb[1] - ta[1])


Tree = dict[tuple[int, int], "tuple[tuple[int, int], Move] | None"]


@functools.lru_cache(maxsize=None)
def _stagger_tree(start: tuple[int, int]) -> Tree:
    """Breadth-first search over the offsets of the same axis distance as ``start``."""
    m = axis(start)
    prev: Tree = {start: None}
    queue = deque([start])
    while queue:
        s = queue.popleft()
        for mv, t in _moves(s):
            if axis(t) == m and t not in prev:
                prev[t] = (s, mv)
                queue.append(t)
    return prev


def stagger(start: tuple[int, int], goal: tuple[int, int]) -> list[Move]:
    """The staggered rotation lemma (line 2464): a sequence keeping the axis distance that
    takes offset ``start`` to offset ``goal`` (same axis distance); centres relative to A."""
    assert axis(goal) == axis(start)
    prev = _stagger_tree(start)
    assert goal in prev, f"no staggered rotation from {start} to {goal}"
    path: list[Move] = []
    s = goal
    while prev[s] is not None:
        step = prev[s]
        assert step is not None
        s, mv = step
        path.append(mv)
    return path[::-1]


def turn_45(off: tuple[int, int], choose: Callable[[tuple[int, int]], float]) -> Move:
    """The 45° rotation about the centre (relative to A) whose result ``choose`` prefers."""
    best = None
    for u in np.arange(-1, 1, 0.125):
        for v in np.arange(-1, 1, 0.125):
            c = (float(u), float(v))
            ta, tb = image((0, 0), c, math.pi / 4), image(off, c, math.pi / 4)
            d = (tb[0] - ta[0], tb[1] - ta[1])
            if best is None or choose(d) < choose(best[1]):
                best = (c, d)
    assert best is not None
    return (best[0], math.pi / 4)


class Pair:
    """A two-square situation followed through a sequence of rotations (the oracle), the
    absolute rotations recorded for :func:`funt_sequence`."""

    def __init__(self, a: Square, b: Square) -> None:
        self.a, self.b = a, b
        self.rotations: list[Move] = []

    @property
    def offset(self) -> tuple[int, int]:
        return (self.b[0] - self.a[0], self.b[1] - self.a[1])

    def apply(self, moves: list[Move]) -> None:
        for (cu, cv), angle in moves:
            c = (self.a[0] + cu, self.a[1] + cv)
            self.a, self.b = image(self.a, c, angle), image(self.b, c, angle)
            self.rotations.append((c, angle))


def replay(a: Square, b: Square, rotations: list[Move], size: int = 96) -> np.ndarray:
    m = np.zeros((size, size), bool)
    m[a[1], a[0]] = m[b[1], b[0]] = True
    steps = funt_sequence(m, rotations)
    assert all(r.dropped == 0 for r in steps)
    return steps[-1].mask if steps else m


def test_staggered_rotation_lemma() -> None:
    """A.3, lines 2464-2469: "The staggered rotation lemma then says that any two-square
    situation can be transformed into any other in which the axis distance between the
    squares is the same." Checked for every pair of offsets of axis distance 1 to 4 from the
    horizontal one (the other way round by symmetry of the search), replayed."""
    for m in range(1, 5):
        ring = [(x, y) for x in range(-m, m + 1) for y in range(-m, m + 1) if axis((x, y)) == m]
        for goal in ring:
            p = Pair((48, 48), (48 + m, 48))
            p.apply(stagger((m, 0), goal))
            assert p.offset == goal
            final = replay((48, 48), (48 + m, 48), p.rotations)
            assert {(i, j) for j, i in zip(*np.nonzero(final))} == {p.a, p.b}


def test_shrinking_lemma_figure_a31() -> None:
    """A.3, lines 2471-2477 and figure A3.1 (line 2438): "SHRINKING LEMMA 3 root2 < 5 < 4 root2:
    QR = 5 shrinks to Q''R'' = 4" -- one 45° rotation plus one staggered rotation. (The lemma
    as printed asks for "some integer m > n"; with (m - 1) root2 < n < m root2 it must read
    m < n.) A 45° turn of two squares n apart in a row leaves them floor or ceil of n/root2
    apart on each axis, as the centre decides: 5 -> 4 (the lemma) or 5 -> 3."""
    n = 5
    got = set()
    for u in np.arange(-1, 1, 0.125):
        for v in np.arange(-1, 1, 0.125):
            ta, tb = image((0, 0), (u, v), math.pi / 4), image((n, 0), (u, v), math.pi / 4)
            got.add((abs(tb[0] - ta[0]), abs(tb[1] - ta[1])))
    assert got == {(3, 3), (3, 4), (4, 3), (4, 4)}
    p = Pair((40, 40), (45, 40))
    p.apply([turn_45(p.offset, lambda d: -min(abs(d[0]), abs(d[1])))])
    assert axis(p.offset) == 4
    p.apply(stagger(p.offset, (4, 0)))
    assert p.offset == (4, 0)
    final = replay((40, 40), (45, 40), p.rotations)
    assert {(i, j) for j, i in zip(*np.nonzero(final))} == {p.a, p.b}


def test_expanding_lemma_figure_a31() -> None:
    """A.3, lines 2483-2489 and figure A3.1 (line 2440): "EXPANDING LEMMA 8 - 1/2 < 6 root2 <
    8 + 1/2: QR = 6 expands to Q'R' = 8" (the printed "m + root 2" must be m * root2) -- one
    staggered rotation plus one 45° rotation. Two squares on a diagonal, axis distance 6,
    turned 45° land in a row 8 or 9 apart."""
    got = set()
    for u in np.arange(-1, 1, 0.125):
        for v in np.arange(-1, 1, 0.125):
            ta, tb = image((0, 0), (u, v), math.pi / 4), image((6, 6), (u, v), math.pi / 4)
            got.add((tb[0] - ta[0], tb[1] - ta[1]))
    assert got == {(8, 0), (9, 0)}
    p = Pair((30, 30), (36, 30))
    p.apply(stagger((6, 0), (6, 6)))
    p.apply([turn_45(p.offset, lambda d: abs(abs(d[0]) - 8) + abs(d[1]))])
    assert p.offset == (8, 0)
    final = replay((30, 30), (36, 30), p.rotations)
    assert {(i, j) for j, i in zip(*np.nonzero(final))} == {p.a, p.b}


def merge(p: Pair) -> None:
    """The proof of the merge lemma (line 2479): stagger the pair into a row, turn 45° (the
    centre chosen so the new axis distance is the smaller, floor(n / root2)), repeat."""
    while p.offset != (0, 0):
        n = axis(p.offset)
        if p.offset != (n, 0):
            p.apply(stagger(p.offset, (n, 0)))
        p.apply([turn_45(p.offset, axis)])
        assert axis(p.offset) <= math.floor(n / math.sqrt(2)) or p.offset == (0, 0)


@pytest.mark.parametrize("offset", [(1, 0), (1, 1), (2, 1), (3, 0), (0, 5), (-4, 4), (6, -2), (7, 7)])
def test_merge_lemma(offset: tuple[int, int]) -> None:
    """A.3, line 2458: "Merge lemma. For any two-square situation there is a sequence of
    rotations such that the final situation is a one-square situation." Built as the proof
    says (shrinking and staggered rotations alternately; line 2479) and replayed."""
    a = (48, 48)
    b = (48 + offset[0], 48 + offset[1])
    p = Pair(a, b)
    merge(p)
    final = replay(a, b, p.rotations)
    assert int(final.sum()) == 1 and final[p.a[1], p.a[0]]


@pytest.mark.parametrize("offset", [(1, 0), (0, 1), (1, 1), (-1, 1), (2, 3)])
def test_split_lemma(offset: tuple[int, int]) -> None:
    """A.3, line 2460: "Split lemma. For any two-square situation and arbitrarily large
    number X, there is a sequence of rotations such that the final situation is a two-square
    situation and the distance between the centres of the squares is at least X." Built as
    the proof says (expanding and staggered rotations alternately; line 2491), for X = 12,
    and replayed: the two squares survive every step."""
    x = 12
    a = (48, 48)
    b = (48 + offset[0], 48 + offset[1])
    p = Pair(a, b)
    while math.dist(p.a, p.b) < x:
        m = axis(p.offset)
        if p.offset != (m, m):
            p.apply(stagger(p.offset, (m, m)))
        p.apply([turn_45(p.offset, lambda d: -axis(d))])
        assert axis(p.offset) >= round(m * math.sqrt(2))
    final = replay(a, b, p.rotations)
    got = {(i, j) for j, i in zip(*np.nonzero(final))}
    assert got == {p.a, p.b} and math.dist(p.a, p.b) >= x


def test_collapsing_theorem() -> None:
    """A.3, line 2493: "Collapsing theorem. Given any initial situation there is a sequence
    of rotations such that the final situation contains only one square." By "successive
    applications of the merge lemma": merge two squares of the situation (the others move
    too, and never come apart into more squares), until one is left. Shown on the L tromino
    and a 2x3 block."""
    for cells in ([(40, 40), (41, 40), (40, 41)], [(40 + i, 40 + j) for i in range(3) for j in range(2)]):
        m = np.zeros((96, 96), bool)
        for i, j in cells:
            m[j, i] = True
        counts = [int(m.sum())]
        while m.sum() > 1:
            (j0, j1), (i0, i1) = np.nonzero(m)[0][:2], np.nonzero(m)[1][:2]
            p = Pair((int(i0), int(j0)), (int(i1), int(j1)))
            merge(p)
            steps = funt_sequence(m, p.rotations)
            assert all(r.dropped == 0 for r in steps)
            m = steps[-1].mask
            assert m[p.a[1], p.a[0]]
            counts.append(int(m.sum()))
        assert counts[-1] == 1 and all(b < a for a, b in zip(counts, counts[1:]))
