"""World files: validation of every fault of SPEC §2, and the TABLE of a loaded world.

Each fault is planted in an otherwise valid world; the error must name the object at fault
(None for the world itself) and the field, and nothing may be built. ``t.table`` is compared
with a direct computation (shapely, conftest.oracle_table) of every digital representation.
"""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from conftest import PROPERTY, SHAPES, obj, oracle_table, place, random_world, room, squares_of, touching_verge, world_dict

import utak

#: The example world of issue 2, verbatim.
ISSUE_EXAMPLE = {
    "format": "utak-world/1",
    "name": "two rooms",
    "size": [48, 48],
    "verge": [[0.5, 0.5], [47.5, 0.5], [47.5, 47.5], [0.5, 47.5]],
    "objects": [
        {
            "name": "L",
            "colour": "A",
            "movable": True,
            "polygon": [[10, 10], [16, 10], [16, 12], [12, 12], [12, 17], [10, 17]],
        }
    ],
    "utak": {"position": [9.5, 9.5], "heading": 0.0},
    "task": "Push the L-shaped object into the next room",
}


def base_world() -> dict[str, Any]:
    """Three valid objects: a movable box, a fixed post, and a movable triangle (the one that
    gets the planted faults, so that the error must name it and not an earlier object)."""
    return world_dict(
        (20, 20),
        [
            obj("box", "A", place(SHAPES["unit_square"], 0.0, (4.0, 4.0))),
            obj("post", "P", place(SHAPES["square"], 0.0, (12.0, 12.0)), movable=False),
            obj("tri", "T", place(SHAPES["triangle"], 0.0, (8.0, 14.0))),
        ],
        (2.5, 2.5),
    )


def test_issue_example_loads_and_round_trips() -> None:
    w = utak.World.from_dict(copy.deepcopy(ISSUE_EXAMPLE))
    assert w.size == (48, 48) and w.name == "two rooms"
    assert [o.name for o in w.objects] == ["L"]
    assert w.task == "Push the L-shaped object into the next room"
    again = utak.World.from_dict(w.to_dict())
    assert again.to_dict() == w.to_dict()
    t = utak.Tabletop(w)
    # The L at [10, 16] x [10, 17] with integer vertices: its squares by hand, 6*2 + 2*5.
    assert set(t.objects["L"].squares) == {(i, j) for i in range(10, 16) for j in range(10, 12)} | {
        (i, j) for i in range(10, 12) for j in range(12, 17)
    }
    np.testing.assert_array_equal(t.table, oracle_table(t))


def test_world_load_from_file(tmp_path: Path) -> None:
    p = tmp_path / "w.json"
    p.write_text(json.dumps(ISSUE_EXAMPLE))
    assert utak.World.load(p).to_dict() == utak.World.from_dict(ISSUE_EXAMPLE).to_dict()
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(utak.WorldError):
        utak.World.load(bad)


def _set(d: dict[str, Any], path: str, value: Any) -> None:
    """Set a field by a dotted path, with ``objects.N`` for the N-th object."""
    keys = path.split(".")
    cur: Any = d
    for k in keys[:-1]:
        cur = cur[int(k)] if k.isdigit() else cur[k]
    last = keys[-1]
    if value is _DELETE:
        del cur[last]
    elif last.isdigit():
        cur[int(last)] = value
    else:
        cur[last] = value


_DELETE = object()

# (case id, path to change, new value, expected object, expected field)
FAULTS: list[tuple[str, str, Any, str | None, str]] = [
    # Unknown format versions and missing format.
    ("format-version", "format", "utak-world/2", None, "format"),
    ("format-missing", "format", _DELETE, None, "format"),
    # Bad numbers for the TABLE size.
    ("size-zero", "size", [0, 20], None, "size"),
    ("size-float", "size", [20.5, 20], None, "size"),
    ("size-one-number", "size", [20], None, "size"),
    ("size-string", "size", "20x20", None, "size"),
    # The verge: self-intersecting, degenerate, off the TABLE, NaN.
    ("verge-bowtie", "verge", [[1, 1], [19, 19], [19, 1], [1, 19]], None, "verge"),
    ("verge-degenerate", "verge", [[1, 1], [10, 10], [19, 19]], None, "verge"),
    ("verge-off-table", "verge", [[0.5, 0.5], [25, 0.5], [25, 19.5], [0.5, 19.5]], None, "verge"),
    ("verge-nan", "verge.1", [math.nan, 0.5], None, "verge"),
    # Object polygons: self-intersecting, degenerate (collinear, repeated vertex, too few),
    # NaN / infinite / non-numeric coordinates, missing, off the TABLE.
    ("polygon-bowtie", "objects.2.polygon", [[8, 14], [10, 16], [10, 14], [8, 16]], "tri", "polygon"),
    ("polygon-collinear", "objects.2.polygon", [[8, 14], [9, 15], [10, 16]], "tri", "polygon"),
    ("polygon-repeated-vertex", "objects.2.polygon", [[8, 14], [10, 14], [10, 14], [9, 16]], "tri", "polygon"),
    ("polygon-two-vertices", "objects.2.polygon", [[8, 14], [10, 14]], "tri", "polygon"),
    ("polygon-nan", "objects.2.polygon.1", [math.nan, 14], "tri", "polygon"),
    ("polygon-inf", "objects.2.polygon.1", [math.inf, 14], "tri", "polygon"),
    ("polygon-string", "objects.2.polygon.1", ["x", 14], "tri", "polygon"),
    ("polygon-missing", "objects.2.polygon", _DELETE, "tri", "polygon"),
    ("polygon-self-touching", "objects.2.polygon", [[8, 14], [10, 14], [9, 15], [10, 16], [8, 16], [9, 15]], "tri", "polygon"),
    ("polygon-fold-back", "objects.2.polygon", [[8, 14], [10, 14], [12, 14], [11, 14], [9, 16]], "tri", "polygon"),
    ("polygon-not-a-list", "objects.2.polygon", "triangle", "tri", "polygon"),
    ("polygon-off-table", "objects.2.polygon", [[18, 14], [22, 14], [20, 16]], "tri", "polygon"),
    # Objects whose digital representations share a square: with another object (a
    # triangle overlapping the box's square, and one merely reaching into it), and a movable
    # object sharing a square with the verge.
    ("shares-with-object", "objects.2.polygon", [[4.5, 4.5], [7, 5], [6, 7]], "tri", "polygon"),
    ("movable-on-verge", "objects.2.polygon", [[0.8, 10], [3, 10], [2, 12]], "tri", "polygon"),
    ("outside-verge", "objects.2.polygon", [[0.1, 10], [0.4, 10], [0.3, 12]], "tri", "polygon"),
    ("fixed-outside-verge", "objects.1.polygon", [[0.1, 10], [0.4, 10], [0.3, 12]], "post", "polygon"),
    # Bad colours.
    ("colour-verge-B", "objects.2.colour", "B", "tri", "colour"),
    ("colour-lowercase", "objects.2.colour", "t", "tri", "colour"),
    ("colour-two-letters", "objects.2.colour", "TT", "tri", "colour"),
    ("colour-digit", "objects.2.colour", "1", "tri", "colour"),
    ("colour-number", "objects.2.colour", 3, "tri", "colour"),
    ("colour-empty", "objects.2.colour", "", "tri", "colour"),
    # Names and other object fields.
    ("name-duplicate", "objects.2.name", "box", "box", "name"),
    ("movable-not-bool", "objects.2.movable", "yes", "tri", "movable"),
    # Utak in or on the closed area of an occupied square, off the TABLE, NaN; bad heading.
    ("utak-in-object", "utak.position", [4.5, 4.5], None, "utak.position"),
    ("utak-on-object-boundary", "utak.position", [5.0, 4.5], None, "utak.position"),
    ("utak-on-object-corner", "utak.position", [5.0, 5.0], None, "utak.position"),
    ("utak-in-verge", "utak.position", [0.2, 10.0], None, "utak.position"),
    ("utak-on-verge-boundary", "utak.position", [1.0, 10.5], None, "utak.position"),
    ("utak-off-table", "utak.position", [25.0, 10.0], None, "utak.position"),
    ("utak-nan", "utak.position", [math.nan, 10.0], None, "utak.position"),
    ("heading-nan", "utak.heading", math.nan, None, "utak.heading"),
    ("heading-string", "utak.heading", "north", None, "utak.heading"),
    ("heading-bool", "utak.heading", True, None, "utak.heading"),
    ("size-bool", "size", [True, 20], None, "size"),
    ("utak-missing", "utak", _DELETE, None, "utak"),
]


@pytest.mark.parametrize("case, path, value, who, field", FAULTS, ids=[f[0] for f in FAULTS])
def test_every_fault_is_refused_naming_object_and_field(case: str, path: str, value: Any, who: str | None, field: str) -> None:
    d = base_world()
    # The unmodified world is valid: the fault planted below is the only one.
    utak.World.from_dict(copy.deepcopy(d))
    _set(d, path, value)
    frozen = copy.deepcopy(d)
    with pytest.raises(utak.WorldError) as info:
        utak.World.from_dict(d)
    e = info.value
    assert e.field == field, f"{case}: field {e.field!r}, message {e}"
    assert e.object == who, f"{case}: object {e.object!r}, message {e}"
    if who is not None:
        assert repr(who) in str(e) or who in str(e)
    assert field in str(e)
    # Nothing half-loaded: the input is untouched (compared as JSON: NaN != NaN), and a
    # Tabletop refuses it the same way.
    assert json.dumps(d, default=str, sort_keys=True) == json.dumps(frozen, default=str, sort_keys=True)
    with pytest.raises(utak.WorldError):
        utak.Tabletop(d)


def test_sharing_a_square_without_touching_is_refused() -> None:
    # Two polygons that do not meet, but both reach into square (4, 4): refused, naming the
    # later object; the same pair a square apart is accepted.
    small = [(4.1, 4.1), (4.4, 4.1), (4.4, 4.4), (4.1, 4.4)]
    tri = [(4.6, 4.6), (7.0, 4.6), (7.0, 7.0)]
    d = world_dict((12, 12), [obj("small", "S", small), obj("tri", "T", tri)], (2.5, 2.5))
    with pytest.raises(utak.WorldError) as info:
        utak.World.from_dict(d)
    assert (info.value.object, info.value.field) == ("tri", "polygon")
    d["objects"][1]["polygon"] = [[x + 1.0, y] for x, y in tri]
    t = utak.Tabletop(d)
    assert t.objects["small"].squares == [(4, 4)]


def test_fixed_object_may_run_into_the_verge() -> None:
    # SPEC §2: a fixed object may run into the verge; the squares it shares show as verge.
    d = world_dict((20, 20), [touching_verge(20)], (10.5, 10.5))
    t = utak.Tabletop(d)
    assert (2, 0) not in set(t.objects["wall"].squares)
    assert t.table[0, 5] == ord("B") and t.table[1, 5] == ord("W")
    np.testing.assert_array_equal(t.table, oracle_table(t))
    # The same block movable is refused.
    d["objects"][0]["movable"] = True
    with pytest.raises(utak.WorldError) as info:
        utak.World.from_dict(d)
    assert info.value.object == "wall" and info.value.field == "polygon"


def test_objects_touching_edge_to_edge_are_accepted() -> None:
    # Sharing an edge or a corner is not sharing a square (open interiors).
    d = world_dict(
        (12, 12),
        [
            obj("a", "A", place(SHAPES["unit_square"], 0.0, (4.0, 4.0))),
            obj("c", "C", place(SHAPES["unit_square"], 0.0, (5.0, 4.0))),
            obj("d", "D", place(SHAPES["unit_square"], 0.0, (6.0, 5.0))),
        ],
        (2.5, 2.5),
    )
    t = utak.Tabletop(d)
    assert [t.objects[n].squares for n in "acd"] == [[(4, 4)], [(5, 4)], [(6, 5)]]


def test_clockwise_and_counter_clockwise_polygons_are_the_same_object() -> None:
    poly = place(SHAPES["L"], 0.3, (10.0, 6.0))
    a = utak.Tabletop(world_dict((24, 24), [obj("L", "A", poly)], (2.5, 2.5)))
    b = utak.Tabletop(world_dict((24, 24), [obj("L", "A", poly[::-1])], (2.5, 2.5)))
    assert set(a.objects["L"].squares) == set(b.objects["L"].squares) == squares_of(poly, 24, 24)
    np.testing.assert_array_equal(a.table, b.table)


@pytest.mark.parametrize("n", range(9))
def test_predefined_world_table_is_the_direct_computation(n: int) -> None:
    t = utak.Tabletop(utak.World.predefined(n))
    np.testing.assert_array_equal(t.table, oracle_table(t))
    t.check_invariants()


def test_random_world_tables_are_the_direct_computation() -> None:
    rng = np.random.default_rng(2026)
    for _ in range(30):
        w, h = int(rng.integers(14, 30)), int(rng.integers(14, 30))
        d = random_world(rng, w, h, int(rng.integers(2, 9)))
        for mode in ("digital", "exact"):
            t = utak.Tabletop(d, mode=mode)
            np.testing.assert_array_equal(t.table, oracle_table(t))
            for name, o in t.objects.items():
                assert set(o.squares) == squares_of(o.polygon, w, h), name


def test_concave_verge_table_is_the_direct_computation() -> None:
    # A star-shaped, concave verge: every square outside it or crossed by it is verge.
    rng = np.random.default_rng(7)
    for _ in range(10):
        n = int(rng.integers(7, 13))
        verge = []
        for k in range(n):
            a = (k + rng.uniform(0.2, 0.8)) * 2 * math.pi / n
            r = rng.uniform(0.7, 1.0) * 11.0
            verge.append((12 + r * math.cos(a), 12 + r * math.sin(a)))
        t = utak.Tabletop(world_dict((24, 24), [], (12.5, 12.5), verge=verge))
        np.testing.assert_array_equal(t.table, oracle_table(t))


def test_room_helper_matches_conftest() -> None:
    # The verge of WorldSpec-style rooms: the outer ring of squares is verge.
    t = utak.Tabletop(world_dict((10, 8), [], (4.5, 4.5), verge=room(10, 8)))
    tab = t.table
    assert (tab[0, :] == ord("B")).all() and (tab[-1, :] == ord("B")).all()
    assert (tab[:, 0] == ord("B")).all() and (tab[:, -1] == ord("B")).all()
    assert (tab[1:-1, 1:-1] != ord("B")).all()


@pytest.mark.parametrize(
    "polygon",
    [
        [(2, 2), (4, 2), (6, 2), (6, 4), (2, 4)],  # a straight-angle (collinear) vertex
        [(2, 2), (2, 4), (6, 4), (6, 2)],  # clockwise
        [(2, 2), (9, 2), (9, 2.05)],  # a thin sliver
        place(SHAPES["U"], 0.7, (6.0, 6.0)),  # concave, rotated
        [(3 + 2 * math.cos(a) * (1 if k % 2 else 0.45), 8 + 2 * math.sin(a) * (1 if k % 2 else 0.45)) for k, a in enumerate(np.linspace(0, 2 * math.pi, 24, endpoint=False))],
    ],
    ids=["collinear-vertex", "clockwise", "sliver", "rotated-U", "24-star"],
)
def test_unusual_but_valid_polygons_are_accepted(polygon: list[tuple[float, float]]) -> None:
    t = utak.Tabletop(world_dict((14, 14), [obj("P", "A", polygon)], (12.5, 12.5)))
    assert set(t.objects["P"].squares) == squares_of(polygon, 14, 14)
    np.testing.assert_array_equal(t.table, oracle_table(t))


# Any JSON-like value in any field: the loader answers a World or a WorldError, never
# another exception (no TypeError, OverflowError or panic from the core).
_json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(2**70), 2**70)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=4),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=3), children, max_size=3),
    max_leaves=8,
)
_paths = st.sampled_from(
    [
        "format", "name", "size", "size.0", "size.1", "verge", "verge.0", "verge.0.1", "objects",
        "objects.0", "objects.0.name", "objects.0.colour", "objects.0.movable", "objects.0.polygon",
        "objects.0.polygon.2", "objects.0.polygon.2.0", "objects.1.polygon", "utak", "utak.position",
        "utak.position.0", "utak.heading", "task", "description",
    ]
)


@PROPERTY
@given(path=_paths, value=_json_values)
def test_any_value_in_any_field_is_a_world_or_a_world_error(path: str, value: Any) -> None:
    d = base_world()
    _set(d, path, value)
    try:
        w = utak.World.from_dict(d)
    except utak.WorldError as e:
        assert e.field and str(e)
        return
    # Accepted: it must then also build a Tabletop.
    utak.Tabletop(w)
