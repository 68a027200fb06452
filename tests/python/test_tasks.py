"""The task language (research problem 2(a)) and the judges on the true state."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import utak
from utak import places
from utak.tasks import FAMILIES, Judge, parse


@pytest.mark.parametrize("family", list(FAMILIES))
def test_every_family_sentence_reads_back_into_its_family(family: str) -> None:
    task = parse(FAMILIES[family])
    assert task.family == family
    assert task.goal == str(task)


@pytest.mark.parametrize(
    ("text", "goal"),
    [
        ("Go to the south-west corner", "($org at (corner south-west))"),
        ("go to the SW corner.", "($org at (corner south-west))"),
        ("Go to the north east corner", "($org at (corner north-east))"),
        ("Go to the north wall", "($org at (side north))"),
        ("Go to the next room", "($org at (room next))"),
        ("Go through the door", "($org at (room next) (via door))"),
        ("Go to the brick", "($org at (next-to brick))"),
        ("Go round the L keeping it on your left and return", "(path (round L) (keep-left-of L)) ($org at start)"),
        ("Push the small object into the north-west corner", "(small in (corner north-west))"),
        ("Push the L-shape through the door", "(L in (room next) (via door))"),
        ("push the brick round the corner", "(brick in (out-of-sight (around corner)))"),
    ],
)
def test_variations_read_as_the_thesis_goal(text: str, goal: str) -> None:
    assert parse(text).goal == goal


@pytest.mark.parametrize(
    ("text", "named"),
    [
        ("Go to the kitchen", "'kitchen'"),
        ("Push the sofa into the next room", "'sofa'"),
        ("Fly to the north-east corner", "'fly'"),
        ("Go to the north corner", "'north' is a side"),
        ("Go to the south-east wall", "is a corner, not a wall"),
        ("Push the square", "needs a place"),
        ("Push the brick into the door", "through the door"),
        ("Push the square around the north-east corner", "does not go together"),
        ("Go round the square", "'and return'"),
        ("Go to the square and return", "cannot end at both"),
        ("", "expected a sentence"),
    ],
)
def test_bad_tasks_name_the_fault(text: str, named: str) -> None:
    with pytest.raises(ValueError, match="task") as e:
        parse(text)
    assert named in str(e.value)


def test_judge_refuses_an_object_the_world_has_not() -> None:
    with pytest.raises(ValueError, match="no movable L"):
        Judge(parse("Push the L into the north-east corner"), utak.Tabletop(3))
    with pytest.raises(ValueError, match="only 1 room"):
        Judge(parse("Go to the next room"), utak.Tabletop(0))


def test_corner_judge_against_brute_force_on_the_empty_room() -> None:
    t = utak.Tabletop(0)
    j = Judge(parse("Go to the north-east corner"), t)
    free = np.argwhere(t.table[::1] == ord("."))
    jmax, imax = free.max(0)
    for i, jj in [(imax, jmax), (imax - 2, jmax - 2), (imax - 3, jmax), (imax, jmax - 3), (10, 10)]:
        t2 = utak.Tabletop(0)
        x, y = t2.position
        t2.slide(math.hypot(i + 0.5 - x, jj + 0.5 - y), math.atan2(i + 0.5 - x, jj + 0.5 - y))
        want = imax - i <= places.NEAR and jmax - jj <= places.NEAR
        assert j(t2, [t2.position]).ok == want, (i, jj)


def test_next_room_judge_tells_the_sides_of_the_wall() -> None:
    t = utak.Tabletop(1)
    j = Judge(parse("Go to the next room"), t)
    assert not j(t, [t.position]).ok
    t.slide(20.0, "E")  # into the wall
    assert not j(t, [t.position]).ok
    t2 = utak.Tabletop(1)
    path = [t2.position]
    for d, a in [(5.5, "N"), (24.0, "E"), (5.0, "S")]:
        t2.slide(d, a)
        path.append(t2.position)
    assert j(t2, path).ok == (t2.position[0] > 25.5)


@given(st.floats(0.5, 6.0), st.integers(3, 40), st.booleans())
def test_winding_of_a_sampled_circle(r: float, n: int, clockwise: bool) -> None:
    a = np.linspace(0, 2 * np.pi, n, endpoint=False) * (-1 if clockwise else 1)
    path = np.column_stack([r * np.cos(a), r * np.sin(a)]) + [10.0, 7.0]
    assert places.winding(path, (10.0, 7.0)) == (-1 if clockwise else 1)
    assert places.winding(path, (10.0 + r * 3, 7.0)) == 0


def test_round_judge_needs_the_loop_and_the_hand() -> None:
    t = utak.Tabletop(3)  # the square is at (16..20, 16..20), Utak at (12.5, 12.5)
    loop = [(12.5, 12.5), (22.5, 12.5), (22.5, 22.5), (12.5, 22.5), (12.5, 12.5)]  # anticlockwise
    left = Judge(parse("Go round the square keeping it on your left and return"), t)
    right = Judge(parse("Go round the square keeping it on your right and return"), t)
    either = Judge(parse("Go round the square and return"), t)
    assert left(t, loop).ok and either(t, loop).ok and not right(t, loop).ok
    assert right(t, loop[::-1]).ok
    there_and_back = [(12.5, 12.5), (22.5, 12.5), (12.5, 12.5)]
    assert not either(t, there_and_back).ok


def test_around_the_corner_judge_uses_the_line_of_sight() -> None:
    t = utak.Tabletop(6)
    j = Judge(parse("Push the brick around the corner"), t)
    assert not j(t, [t.position]).ok
    along = t.copy()
    along.slide(1.0, "E")
    assert along.hold().response == "OK"
    along.pushto(15.0, "E")
    assert not j(along, [along.position]).ok  # still in the corridor's first leg
    plan = utak.shape.plan_move(t, "brick", [(31, 20), (36.5, 20), (36.5, 32), (31, 32)])
    assert all(r.response == "OK" for r in plan.execute(t))
    assert j(t, [t.position]).ok  # up the second leg, round the corner
