"""The screen (thesis IV.4.5) against shapely, and its Python behaviour."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
import shapely
from test_shape_scenes import clutter

import utak
from utak.shape import Screen


@pytest.mark.parametrize("rotation", [0.0, 0.3, -2.0])
def test_cells_carry_exactly_the_objects_whose_polygon_enters_them(rotation: float) -> None:
    polys = clutter(7, n=5, size=30.0)
    scr = Screen(polys, origin=(3.0, -1.0), width=25.0, height=27.0, rotation=rotation, resolution=1.5)
    w, h = scr.size
    i, j = np.meshgrid(np.arange(w), np.arange(h))
    corners = np.stack([i, j, i + 1, j, i + 1, j + 1, i, j + 1], axis=-1).reshape(-1, 4, 2).astype(float)
    world = scr.to_world(corners.reshape(-1, 2)).reshape(-1, 4, 2)
    cells = shapely.polygons(world)
    labels = scr.labels.reshape(-1)
    sets = scr.label_sets
    for name, poly in polys.items():
        area = shapely.area(shapely.intersection(cells, shapely.Polygon(poly)))
        want = area > 1e-9
        got = np.array([name in sets[k] for k in labels])
        # Cells the polygon reaches into by less than 1e-9 of area are rounding either way.
        sure = (area > 1e-6) | (area == 0)
        assert np.array_equal(got[sure], want[sure]), name


def test_touching_objects_share_a_cell_and_names_are_listed() -> None:
    scr = Screen.from_polygons({"a": [(2, 2), (3, 2), (3, 3), (2, 3)], "b": [(2.5, 2), (3.5, 2), (3.5, 3), (2.5, 3)]}, (0, 0, 6, 6))
    assert scr.names_at(2, 2) == ["a", "b"]
    assert scr.names_at(3, 2) == ["b"]
    assert scr.occupied.sum() == 2


def test_from_world_marks_the_verge_and_every_object() -> None:
    world = utak.World.predefined(7)
    scr = Screen.from_world(world)
    assert scr.size == world.size
    seen = {n for s in scr.label_sets for n in s}
    assert seen == {"verge"} | {o.name for o in world.objects}
    assert scr.names_at(0, 0) == ["verge"]


def test_pickle_round_trip_gives_the_same_screen_and_routes() -> None:
    scr = Screen.from_polygons(clutter(2, n=6, size=40.0), (0, 0, 40, 40), resolution=1.5)
    again = pickle.loads(pickle.dumps(scr))
    assert np.array_equal(again.labels, scr.labels) and again.label_sets == scr.label_sets
    a = utak.shape.find_path(scr, (1.0, 1.0), (39.0, 39.0), k=2)
    b = utak.shape.find_path(again, (1.0, 1.0), (39.0, 39.0), k=2)
    assert [r.length for r in a] == [r.length for r in b]


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"polygons": {"bow": [(0, 0), (2, 2), (2, 0), (0, 2)]}}, "bow"),
        ({"polygons": {"p": [(0, 0), (1, 0)]}}, "at least 3"),
        ({"polygons": {"p": [(0, 0), (1, np.nan), (1, 1)]}}, "finite"),
        ({"resolution": 0}, "resolution"),
        ({"width": -4}, "width"),
        ({"skeleton": "skel9"}, "skeleton"),
        ({"skeleton": "feature"}, "skel3"),
    ],
)
def test_bad_screens_are_refused_naming_the_fault(kwargs: dict, match: str) -> None:
    args = {"polygons": {}, "origin": (0, 0), "width": 10, "height": 10, "rotation": 0.0, "resolution": 1.0} | kwargs
    with pytest.raises(ValueError, match=match):
        Screen(**args)


def test_skeleton_and_quench_arrays() -> None:
    scr = Screen.from_polygons({}, (0, 0, 9, 5))
    assert scr.skeleton.shape == (5, 9) and scr.skeleton[2, 4]
    assert scr.quench[2, 4] == 3.0
    assert scr.holes == 0
