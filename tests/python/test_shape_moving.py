"""Object moving (V.4.1): plans for the thesis's tasks replay with every action OK and end
with the object inside the goal (checked with shapely); poses are reached; the tabletop
planned on is unchanged; bad requests are named errors; impossible moves are NoPlan."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image
from shapely.geometry import Polygon

import utak
from utak import cli
from utak.shape import NoPlan, plan_move

EAST_48 = [(25, 0.5), (47.5, 0.5), (47.5, 47.5), (25, 47.5)]
EAST_48x32 = [(25, 0.5), (47.5, 0.5), (47.5, 31.5), (25, 31.5)]
TASKS = [
    pytest.param(3, "square", [(30, 30), (39.5, 30), (39.5, 39.5), (30, 39.5)], id="square-into-the-NE-corner"),
    pytest.param(4, "square", EAST_48x32, id="square-into-the-next-room"),
    pytest.param(5, "brick", EAST_48x32, id="brick-through-the-door"),
    pytest.param(6, "brick", [(30.5, 20), (36.5, 20), (36.5, 38.5), (30.5, 38.5)], id="brick-around-the-corner"),
    pytest.param(7, "L", EAST_48, id="L-into-the-next-room"),
]


@pytest.mark.parametrize("mode", ["digital", "exact"])
@pytest.mark.parametrize(("world", "obj", "region"), TASKS)
def test_thesis_tasks_are_planned_and_replay(world: int, obj: str, region: list, mode: str) -> None:
    t = utak.Tabletop(world, mode=mode)
    before = t.fingerprint()
    plan = plan_move(t, obj, region)
    assert t.fingerprint() == before, "planning must not change the tabletop"
    results = plan.execute(t)
    assert [r.response for r in results] == ["OK"] * len(plan)
    assert plan.actions[-1] == ("letgo",)
    assert plan.grasps == sum(verb == "hold" for verb, *_ in plan.actions) >= 1
    assert Polygon(region).buffer(1e-9).contains(Polygon(t.objects[obj].polygon))
    t.check_invariants()


def test_a_pose_goal_is_reached() -> None:
    t = utak.Tabletop(3)
    plan = plan_move(t, "square", (10.0, 30.0, math.radians(30)))
    plan.execute(t)
    x, y, theta = t.objects["square"].pose
    assert abs(x - 10.0) < 1e-9 and abs(y - 30.0) < 1e-9 and abs(theta - math.radians(30)) < 1e-9


@settings(max_examples=8, deadline=None)
@given(st.floats(6.0, 34.0), st.floats(6.0, 34.0), st.floats(-math.pi, math.pi))
def test_random_poses_in_an_open_room_are_reached(x: float, y: float, theta: float) -> None:
    # The 4x4 square's circumradius is 2.83: every such pose lies clear of the verge.
    t = utak.Tabletop(3)
    plan = plan_move(t, "square", (x, y, theta))
    assert all(r.response == "OK" for r in plan.execute(t))
    px, py, pt = t.objects["square"].pose
    assert math.hypot(px - x, py - y) < 1e-9
    assert abs(math.remainder(pt - theta, math.tau)) < 1e-9


def test_planning_while_holding_starts_with_the_carry() -> None:
    t = utak.Tabletop(7)
    assert t.hold().response == "OK"
    plan = plan_move(t, "L", EAST_48)
    assert plan.actions[0][0] in ("pushto", "turn")
    assert all(r.response == "OK" for r in plan.execute(t))


@pytest.mark.parametrize(
    ("obj", "goal", "message"),
    [
        ("Q", EAST_48x32, "no object 'Q'"),
        ("wall-south", EAST_48x32, "'wall-south' is fixed"),
        ("square", [(30, 2), (60, 2), (60, 10), (30, 10)], "off the 48 x 32 TABLE"),
        ("square", [(30, 2), (40, 10), (40, 2), (30, 10)], "not a simple polygon"),
        ("square", [(30, 2), (40, 2)], "at least 3 points"),
        ("square", (1.0, float("nan"), 0.0), "not finite"),
        ("square", "east", "expected a region"),
    ],
)
def test_bad_requests_are_named(obj: str, goal: object, message: str) -> None:
    t = utak.Tabletop(4)
    with pytest.raises(ValueError, match=message):
        plan_move(t, obj, goal)  # type: ignore[arg-type]


def test_impossible_moves_are_noplan() -> None:
    t = utak.Tabletop(4)
    with pytest.raises(NoPlan, match="cannot hold"):
        plan_move(t, "square", [(30, 2), (33, 2), (33, 5), (30, 5)])
    w = utak.World.predefined(4).to_dict()
    w["objects"][0]["polygon"] = [[24, 0.5], [25, 0.5], [25, 14.5], [24, 14.5]]
    w["objects"][1]["polygon"] = [[24, 17.5], [25, 17.5], [25, 31.5], [24, 31.5]]   # a 3-wide door
    narrow = utak.Tabletop(utak.World.from_dict(w))
    with pytest.raises(utak.PlanError, match="narrowest passage"):
        plan_move(narrow, "square", EAST_48x32)


def test_move_command_draws_the_plan(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "plan.gif"
    assert cli.main(["move", "5", "--object", "brick", "--into", "25,0.5,47.5,31.5", "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "(HOLD" in text and "(PUSHTO" in text and text.rstrip().endswith(f"wrote {out}")
    with Image.open(out) as im:
        assert im.n_frames >= 3
        im.seek(im.n_frames - 1)
        assert np.asarray(im.convert("RGB")).std() > 0


def test_move_command_exit_codes(capsys) -> None:  # type: ignore[no-untyped-def]
    assert cli.main(["move", "4", "--object", "square", "--into", "30,2,33,5"]) == 1
    assert "no plan: " in capsys.readouterr().out
    assert cli.main(["move", "4", "--object", "nothing", "--into", "30,2,40,10"]) == 2
    assert "no object 'nothing'" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        cli.main(["move", "4", "--object", "square", "--into", "30,2"])
