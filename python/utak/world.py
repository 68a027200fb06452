"""World files: the TABLE, the verge, the objects and Utak's start (SPEC §2 "Worlds").

A world file is JSON (or TOML) in the versioned format ``utak-world/1``::

    {"format": "utak-world/1", "name": "two rooms", "size": [48, 48],
     "description": "one line about it",
     "verge": [[0.5, 0.5], [47.5, 0.5], [47.5, 47.5], [0.5, 47.5]],
     "objects": [{"name": "L", "colour": "A", "movable": true,
                  "polygon": [[10, 10], [16, 10], [16, 12], [12, 12], [12, 17], [10, 17]]}],
     "utak": {"position": [9.5, 9.5], "heading": 0.0},
     "task": "Push the L-shaped object into the next room"}

Fields
------
format
    Must be ``"utak-world/1"``.
name, description, task
    Strings of one printable line (control characters such as newlines are refused, so a
    name can never become a command in a transcript); ``description`` and ``task`` are
    optional.
size
    ``[W, H]``, each from 1 to 16384, at most 2^26 squares in all and within the memory limit
    (:mod:`utak.limits`): the
    TABLE is W columns by H rows of unit squares; square ``(i, j)`` covers
    ``[i, i+1] x [j, j+1]``.
verge
    The tabletop's restraining boundary, a simple polygon; every square outside it or crossed by
    it is verge (colour ``B``).
objects
    Each a simple polygon (either orientation, concave allowed, no holes) with a unique
    ``name``, a ``colour`` letter A-Z other than B, and ``movable`` (default false). Fixed
    objects may run into the verge; nothing else may share a square.
utak
    ``position`` ``[x, y]`` (not in or on an occupied square) and ``heading`` (radians
    clockwise from north, default 0); no other fields.

Every fault is refused with a :class:`WorldError` naming the object and the field.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from utak import _core

FORMAT = "utak-world/1"
PREDEFINED = 9
#: The largest side of a TABLE in squares; at most 2^26 squares in all (``docs/limits.md``).
MAX_SIDE = 16384


class WorldError(ValueError):
    """A world was refused. ``object`` names the object at fault (None: the world itself),
    ``field`` the field, and the message says what is wrong."""

    def __init__(self, object: str | None, field: str, message: str) -> None:
        self.object = object
        # A field named by the input (an unknown key) may hold anything: keep it on one line.
        field = "".join(c if c.isprintable() else repr(c)[1:-1] for c in field)
        self.field = field
        where = f"object {object!r}, field {field}" if object is not None else f"world field {field}"
        super().__init__(f"{where}: {message}")


@dataclass(frozen=True)
class WorldObject:
    """One object of a world: ``name``, ``colour`` letter, ``movable``, ``polygon`` (n, 2)."""

    name: str
    colour: str
    movable: bool
    polygon: np.ndarray

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "colour": self.colour,
            "movable": self.movable,
            "polygon": self.polygon.tolist(),
        }


@dataclass(frozen=True)
class World:
    """A TABLETOP world: build with :meth:`from_dict`, :meth:`load` or :meth:`predefined`.

    Examples
    --------
    >>> w = World.predefined(7)
    >>> w.name, w.size
    ('L-shape and doorway', (48, 48))
    >>> [o.name for o in w.objects if o.movable]
    ['L']
    """

    name: str
    size: tuple[int, int]
    verge: list[tuple[float, float]]
    objects: list[WorldObject]
    utak_position: tuple[float, float]
    utak_heading: float = 0.0
    task: str | None = None
    description: str = ""

    # -- construction ---------------------------------------------------------------------
    @classmethod
    def from_dict(cls, d: Any) -> World:
        """Read and validate a world in the ``utak-world/1`` format (see the module docs).

        Raises
        ------
        WorldError
            Naming the object and field at fault; nothing is half-built.
        """
        if not isinstance(d, dict):
            raise WorldError(None, "(top level)", f"expected an object, got {type(d).__name__}")
        fmt = d.get("format")
        if fmt != FORMAT:
            raise WorldError(None, "format", f"{_short(fmt)} is not a known format version (expected {FORMAT!r})")
        known = {"format", "name", "size", "verge", "objects", "utak", "task", "description"}
        unknown = sorted(set(d) - known)
        if unknown:
            raise WorldError(None, unknown[0], "is not a field of a world")
        name = _string(d.get("name", ""), None, "name")
        size = d.get("size")
        if not (isinstance(size, (list, tuple)) and len(size) == 2 and all(_is_int(v) for v in size)):
            raise WorldError(None, "size", f"{_short(size)} must be [W, H] with positive integers")
        w, h = int(size[0]), int(size[1])
        if not (1 <= w <= MAX_SIDE and 1 <= h <= MAX_SIDE):
            raise WorldError(None, "size", f"{_short(size)} must be [W, H] with integers from 1 to {MAX_SIDE}")
        verge = _points(d.get("verge"), None, "verge")
        objects_in = d.get("objects", [])
        if not isinstance(objects_in, list):
            raise WorldError(None, "objects", "must be a list")
        objects = []
        for k, o in enumerate(objects_in):
            if not isinstance(o, dict):
                raise WorldError(f"#{k}", "(object)", "must be an object with name, colour, polygon")
            oname = o.get("name")
            if not isinstance(oname, str) or not oname:
                raise WorldError(f"#{k}", "name", f"{_short(oname)} must be a non-empty string")
            _string(oname, f"#{k}", "name")
            colour = o.get("colour")
            if not (isinstance(colour, str) and len(colour) == 1 and "A" <= colour <= "Z" and colour != "B"):
                raise WorldError(oname, "colour", f"{_short(colour)} must be one letter A-Z other than B (the verge's)")
            movable = o.get("movable", False)
            if not isinstance(movable, bool):
                raise WorldError(oname, "movable", f"{_short(movable)} must be true or false")
            extra = set(o) - {"name", "colour", "movable", "polygon"}
            if extra:
                raise WorldError(oname, sorted(extra)[0], "is not a field of an object")
            poly = np.array(_points(o.get("polygon"), oname, "polygon"), dtype=np.float64)
            poly.setflags(write=False)
            objects.append(WorldObject(oname, colour, movable, poly))
        u = d.get("utak")
        if not isinstance(u, dict):
            raise WorldError(None, "utak", "must be an object with position and heading")
        unknown_u = sorted(set(u) - {"position", "heading"})
        if unknown_u:
            raise WorldError(None, f"utak.{unknown_u[0]}", "is not a field of utak (position, heading)")
        pos = _points([u.get("position")], None, "utak.position")[0]
        heading = u.get("heading", 0.0)
        if not _is_number(heading):
            raise WorldError(None, "utak.heading", f"{_short(heading)} is not a finite number")
        task = d.get("task")
        if task is not None:
            task = _string(task, None, "task")
        description = _string(d.get("description", ""), None, "description")
        world = cls(
            name=name,
            size=(w, h),
            verge=verge,
            objects=objects,
            utak_position=pos,
            utak_heading=float(heading),
            task=task,
            description=description,
        )
        fault = _core.validate_world(*world._core_args())
        if fault is not None:
            raise WorldError(*fault)
        return world

    @classmethod
    def load(cls, path: str | Path) -> World:
        """Read a world file (``.json``, or ``.toml`` on Python 3.11+)."""
        p = Path(path)
        try:
            text = p.read_text(encoding="utf-8")
        except UnicodeDecodeError as e:
            raise WorldError(None, "(file)", f"{p}: not UTF-8 text ({e.reason} at byte {e.start})") from None
        try:
            if p.suffix.lower() == ".toml":
                import tomllib

                try:
                    data = tomllib.loads(text)
                except ValueError as e:  # TOMLDecodeError, or an integer past 4300 digits
                    raise WorldError(None, "(file)", f"{p}: not valid TOML: {e}") from None
            else:
                try:
                    data = json.loads(text)
                except ValueError as e:  # bad JSON, or an integer past Python's 4300 digits
                    raise WorldError(None, "(file)", f"{p}: not valid JSON: {e}") from None
        except RecursionError:
            raise WorldError(None, "(file)", f"{p}: nested too deeply to be a world") from None
        return cls.from_dict(data)

    @classmethod
    def predefined(cls, n: int) -> World:
        """The thesis's ``(WORLD n)``: predefined environments 0-8 (see :func:`catalogue`)."""
        if not (_is_int(n) and 0 <= int(n) < PREDEFINED):
            raise ValueError(f"WORLD {n!r}: predefined worlds are 0 to {PREDEFINED - 1}")
        text = resources.files("utak.worlds").joinpath(f"world{int(n)}.json").read_text(encoding="utf-8")
        return cls.from_dict(json.loads(text))

    @classmethod
    def coerce(cls, world: World | dict[str, Any] | str | Path | int) -> World:
        """A World from a World, a dict, a path or a predefined number."""
        if isinstance(world, World):
            return world
        if isinstance(world, dict):
            return cls.from_dict(world)
        if isinstance(world, int) and not isinstance(world, bool):
            return cls.predefined(world)
        if isinstance(world, (str, Path)):
            if isinstance(world, str) and world.isdigit():
                return cls.predefined(int(world))
            return cls.load(world)
        raise TypeError(f"cannot make a World from {type(world).__name__}")

    # -- output ---------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The world in the ``utak-world/1`` format."""
        d: dict[str, Any] = {"format": FORMAT, "name": self.name, "size": list(self.size)}
        if self.description:
            d["description"] = self.description
        d["verge"] = [list(p) for p in self.verge]
        d["objects"] = [o.to_dict() for o in self.objects]
        d["utak"] = {"position": list(self.utak_position), "heading": self.utak_heading}
        if self.task is not None:
            d["task"] = self.task
        return d

    def save(self, path: str | Path) -> None:
        """Write the world as JSON."""
        Path(path).write_text(json.dumps(self.to_dict(), indent=1) + "\n", encoding="utf-8")

    def object(self, name: str) -> WorldObject:
        """The object called ``name``."""
        for o in self.objects:
            if o.name == name:
                return o
        raise KeyError(f"no object named {name!r} in world {self.name!r}")

    def _core_args(self) -> tuple[Any, ...]:
        objs = [(o.name, o.colour, o.movable, [tuple(p) for p in o.polygon.tolist()]) for o in self.objects]
        return (self.size, list(self.verge), objs, self.utak_position, self.utak_heading)


def catalogue() -> list[tuple[int, str, str, str | None]]:
    """``(n, name, description, task)`` of every predefined world."""
    out = []
    for n in range(PREDEFINED):
        w = World.predefined(n)
        out.append((n, w.name, w.description, w.task))
    return out


def _is_int(v: Any) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


def _is_number(v: Any) -> bool:
    if not isinstance(v, (int, float, np.integer, np.floating)) or isinstance(v, bool):
        return False
    try:
        return math.isfinite(float(v))
    except OverflowError:  # an int too large for a float
        return False


def _short(v: Any) -> str:
    """``repr(v)`` cut to 60 characters, so a 401-digit number does not fill the message."""
    try:
        text = repr(v)
    except ValueError:  # an int past Python's digit limit for str()
        return f"an integer of about {int(v).bit_length() * 0.30103:.0f} digits"
    except RecursionError:  # lists nested thousands deep
        return f"a {type(v).__name__} nested too deeply to print"
    return text if len(text) <= 60 else text[:57] + "..."


def _string(v: Any, obj: str | None, fieldname: str) -> str:
    if not isinstance(v, str):
        raise WorldError(obj, fieldname, f"{_short(v)} must be a string")
    bad = next((c for c in v if not c.isprintable()), None)
    if bad is not None:
        raise WorldError(
            obj, fieldname, f"{_short(v)} holds the control character U+{ord(bad):04X}; texts are one printable line"
        )
    return v


def _points(v: Any, obj: str | None, fieldname: str) -> list[tuple[float, float]]:
    if not isinstance(v, (list, tuple)) or not v:
        raise WorldError(obj, fieldname, f"{_short(v)} must be a list of [x, y] points")
    out = []
    for k, p in enumerate(v):
        if not (isinstance(p, (list, tuple)) and len(p) == 2 and all(_is_number(c) for c in p)):
            raise WorldError(obj, fieldname, f"point {k} {_short(p)} must be [x, y] with finite numbers")
        out.append((float(p[0]), float(p[1])))
    return out
