"""Tasks: a restricted English for the thesis's tasks, and judges that check them on the truth.

:func:`parse` reads the ten sentences of SPEC §8 and their natural variations into a
:class:`Task` (IV.2, research problem 2(a)): a verb (``go`` or ``push``), the object named, the
place to reach, the object to go round and on which hand, and whether to return.
``str(task.goal)`` prints the goal in the thesis's terms. :class:`Judge` holds the success
predicate on the *true* state, for tests, benchmarks and ``utak run``; the controller never
sees it (it judges by its world model). Both read places through :mod:`utak.places`.

Compass words are in Utak's frame: his north is the retina's up (the retina keeps its bearing,
so that is the way he faced at his first impression).

>>> t = parse("Go round the square object to the south-east corner")
>>> t.family, t.goal
('go-round-corner', '($org at (corner south-east)) (path (round square))')
>>> parse("Push the L-shaped object into the next room").goal
'(L in (room next))'
>>> parse("Go to the kitchen")
Traceback (most recent call last):
...
ValueError: task 'Go to the kitchen': unknown word 'kitchen' (places: the <compass> corner, the <compass> wall, the next room, the door, the corner, an object; objects: the square, the brick, the L, the small object, the object)
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from utak import places
from utak.places import COMPASS

#: The object words, as the world model's shape words (``utak.ppa.tree.shape_word``) or a size.
OBJECTS = {"square": "square", "brick": "rectangle", "l": "L", "small": "small", "object": "any"}
_FILLER = {"the", "a", "an", "object", "shape", "shaped", "thing", "your", "please", "then", "room's", "of"}
_HELP = (
    "places: the <compass> corner, the <compass> wall, the next room, the door, the corner, an object; "
    "objects: the square, the brick, the L, the small object, the object"
)

#: The task families of SPEC §8, one sentence each.
FAMILIES = {
    "go-corner": "Go to the northeast corner",
    "go-room": "Go to the next room",
    "go-object": "Go to the square",
    "go-round-return": "Go round the square and return",
    "push-corner": "Push the square into the northeast corner",
    "push-room": "Push the square into the next room",
    "push-door": "Push the brick through the door",
    "push-around-corner": "Push the brick around the corner",
    "push-l-room": "Push the L-shaped object into the next room",
    "go-round-corner": "Go round the square object to the south-east corner",
}


@dataclass(frozen=True)
class Place:
    """Where a task ends: ``kind`` is ``corner``, ``side``, ``room`` (the next room), ``door``
    (through it), ``around-corner`` or ``object``; ``compass`` names a corner or side;
    ``obj`` an object word."""

    kind: str
    compass: str | None = None
    obj: str | None = None

    def __str__(self) -> str:
        if self.kind in ("corner", "side"):
            return f"({self.kind} {self.compass})"
        if self.kind == "object":
            return f"(next-to {noun(self.obj)})"
        return {"room": "(room next)", "door": "(room next) (via door)", "around-corner": "(out-of-sight (around corner))"}[self.kind]


@dataclass(frozen=True)
class Task:
    """A parsed task (see the module docs). ``obj`` is the object pushed (``push``) or gone
    round; ``hand`` is ``right``, ``left`` or None (either)."""

    text: str
    verb: str
    place: Place | None
    obj: str | None = None
    round: str | None = None
    hand: str | None = None
    ret: bool = False

    @property
    def family(self) -> str:
        """The SPEC §8 family this task belongs to."""
        if self.verb == "push":
            if self.place is not None and self.place.kind in ("room", "door") and self.obj == "L":
                return "push-l-room"
            return {"corner": "push-corner", "side": "push-corner", "room": "push-room", "door": "push-door", "around-corner": "push-around-corner"}[self.place.kind]  # type: ignore[union-attr]
        if self.round is not None:
            return "go-round-return" if self.ret else "go-round-corner"
        return {"corner": "go-corner", "side": "go-corner", "room": "go-room", "door": "go-room", "object": "go-object"}[self.place.kind]  # type: ignore[union-attr]

    @property
    def goal(self) -> str:
        """The goal world model, in the thesis's terms."""
        parts = []
        if self.verb == "push":
            parts.append(f"({noun(self.obj)} in {self.place})")
        elif self.place is not None:
            parts.append(f"($org at {self.place})")
        if self.round is not None:
            hand = f" (keep-{self.hand}-of {noun(self.round)})" if self.hand else ""
            parts.append(f"(path (round {noun(self.round)}){hand})")
        if self.ret:
            parts.append("($org at start)")
        return " ".join(parts)

    def __str__(self) -> str:
        return self.goal


def noun(obj: str | None) -> str:
    """The English for an object word: ``rectangle`` is "brick", ``any`` "object".

    >>> noun("rectangle"), noun("L"), noun(None)
    ('brick', 'L', 'object')
    """
    return {"rectangle": "brick", "any": "object"}.get(obj or "any", obj or "object")


def parse(text: str) -> Task:
    """Read a task sentence (see the module docs); ``ValueError`` names unknown words."""
    if not isinstance(text, str) or not text.strip():
        raise ValueError(f"task {text!r}: expected a sentence such as {FAMILIES['go-corner']!r}")
    words = _tokens(text)
    p = _Parser(text, words)
    return p.task()


def _tokens(text: str) -> list[str]:
    s = text.lower().replace("l-shaped", "l").replace("l-shape", "l").replace("l shaped", "l")
    s = re.sub(r"[.,!;:]", " ", s)
    s = re.sub(r"\b(north|south)[- ]?(east|west)\b", r"\1-\2", s)
    s = re.sub(r"\b(n|s)(e|w)\b", lambda m: {"n": "north", "s": "south"}[m.group(1)] + "-" + {"e": "east", "w": "west"}[m.group(2)], s)
    s = s.replace("next-door", "next")
    return [w for w in s.split() if w not in _FILLER]


class _Parser:
    def __init__(self, text: str, words: list[str]) -> None:
        self.text, self.w, self.k = text, words, 0

    def fail(self, why: str) -> ValueError:
        return ValueError(f"task {self.text!r}: {why} ({_HELP})")

    def peek(self) -> str | None:
        return self.w[self.k] if self.k < len(self.w) else None

    def take(self, *options: str) -> str | None:
        if self.peek() in options:
            self.k += 1
            return self.w[self.k - 1]
        return None

    def unknown(self) -> ValueError:
        rest = [w for w in self.w[self.k :] if w not in _KNOWN]
        if rest:
            return self.fail("unknown word" + ("s " if len(rest) > 1 else " ") + ", ".join(map(repr, rest)))
        return self.fail(f"cannot read {' '.join(self.w[self.k:])!r} here")

    def obj(self) -> str | None:
        small = self.take("small") is not None
        for word, kind in OBJECTS.items():
            if word != "small" and self.take(word):
                return "small" if small and kind == "any" else kind
        return "small" if small else None

    def place(self) -> Place:
        if self.take("next"):
            if not self.take("room"):
                raise self.unknown()
            return Place("room")
        if self.take("door", "doorway"):
            return Place("door")
        c = self.peek()
        if c in COMPASS:
            self.k += 1
            if self.take("corner"):
                if "-" not in c:  # type: ignore[operator]
                    raise self.fail(f"{c!r} is a side, not a corner: say e.g. 'the north-east corner' or 'the {c} wall'")
                return Place("corner", c)
            if self.take("wall", "side", "edge"):
                if "-" in c:  # type: ignore[operator]
                    raise self.fail(f"{c!r} is a corner, not a wall: say 'the {c} corner'")
                return Place("side", c)
            raise self.unknown()
        if self.take("corner"):
            return Place("around-corner")
        o = self.obj()
        if o is not None:
            return Place("object", obj=o)
        raise self.unknown()

    def task(self) -> Task:
        verb = self.take("go", "move", "walk", "push", "carry", "take")
        if verb is None:
            raise self.fail(f"a task starts with 'go' or 'push', not {self.peek()!r}")
        if verb in ("push", "carry", "take"):
            return self.push()
        return self.go()

    def go(self) -> Task:
        round_obj = hand = None
        place = None
        ret = False
        if self.take("round", "around"):
            round_obj = self.obj()
            if round_obj is None:
                if self.peek() == "corner":
                    raise self.fail("'go around the corner' names no place to reach: say e.g. 'go to the next room'")
                raise self.unknown()
            hand = self.hand(round_obj)
        if self.take("to", "into", "through", "in"):
            place = self.place()
            if place.kind == "around-corner":
                raise self.fail("Utak goes to a place; 'the corner' alone names none: say which corner")
        if self.take("and"):
            if not self.take("return", "come"):
                raise self.unknown()
            self.take("back")
            ret = True
        if self.peek() is not None:
            raise self.unknown()
        if place is None and round_obj is None:
            raise self.fail("'go' needs a place ('to the ...') or an object to go round")
        if round_obj is not None and place is None and not ret:
            raise self.fail("going round an object needs a place to reach or 'and return'")
        if ret and place is not None:
            raise self.fail("'and return' with a place to reach: Utak cannot end at both")
        return Task(self.text, "go", place, None, round_obj, hand, ret)

    def hand(self, round_obj: str) -> str | None:
        if not self.take("keeping"):
            return None
        if self.take("it") is None and self.obj() is None:
            raise self.unknown()
        self.take("on")
        side = self.take("right", "left")
        if side is None:
            raise self.unknown()
        return side

    def push(self) -> Task:
        obj = self.obj()
        if obj is None:
            raise self.fail(f"'push' needs an object, not {self.peek()!r}")
        prep = self.take("into", "to", "in", "through", "around", "round")
        if prep is None:
            raise self.unknown() if self.peek() else self.fail("'push' needs a place: 'into the ...', 'through the door', 'around the corner'")
        place = self.place()
        if place.kind == "object":
            raise self.fail("Utak pushes an object to a place, not to another object")
        if (prep in ("around", "round")) != (place.kind == "around-corner"):
            raise self.fail(f"'{prep} the {' '.join(self.w[self.k - 1:self.k])}' does not go together: say 'around the corner' or 'into the ...'")
        if place.kind == "door" and prep != "through":
            raise self.fail("an object goes 'through the door'")
        if self.peek() is not None:
            raise self.unknown()
        return Task(self.text, "push", place, obj)


_KNOWN = set(_FILLER) | set(OBJECTS) | set(COMPASS) | {
    "go", "move", "walk", "push", "carry", "take", "to", "into", "in", "through", "round", "around", "next", "room",
    "door", "doorway", "corner", "wall", "side", "edge", "keeping", "it", "on", "right", "left", "and", "return",
    "come", "back",
}  # fmt: skip


# -- judges on the truth ---------------------------------------------------------------------
@dataclass(frozen=True)
class Verdict:
    """Whether the true state satisfies the task, and why."""

    ok: bool
    why: str

    def __bool__(self) -> bool:
        return self.ok


def find_object(t: Any, word: str | None) -> str:
    """The true world's movable object a task's word names (``ValueError`` if none or many)."""
    from utak.ppa.tree import shape_word

    movable = [n for n, o in t.objects.items() if o.movable]
    if not movable:
        raise ValueError(f"task names {noun(word)!r}, but world {t.world.name!r} has no movable object")
    if word == "small":
        return min(movable, key=lambda n: (len(t.objects[n].squares), n))
    if word in (None, "any"):
        if len(movable) > 1:
            raise ValueError(f"task says 'the object', but world {t.world.name!r} has {len(movable)} movable ones: name its shape")
        return movable[0]
    hits = [n for n in movable if shape_word(frozenset(t.objects[n].squares)) == word]
    if not hits:
        raise ValueError(f"task names the {noun(word)}, but world {t.world.name!r} has no movable {noun(word)}")
    return hits[0]


def occupied(t: Any, without: str | None = None) -> np.ndarray:
    """The true TABLE's occupied squares (Utak's square free), optionally without one object."""
    occ = (t.table != ord(".")) & (t.table != ord("*"))
    if without is not None:
        for i, j in t.objects[without].squares:
            occ[j, i] = False
    return occ


def fixed(t: Any) -> np.ndarray:
    """The squares of the verge and the fixed objects."""
    occ = occupied(t)
    for o in t.objects.values():
        if o.movable:
            for i, j in o.squares:
                occ[j, i] = False
    return occ


class Judge:
    """The success predicate of ``task`` on the true state, set at the start ``t0`` (a
    :class:`utak.Tabletop`; copied). ``judge(t, path)`` checks the state ``t`` reached along
    Utak's true ``path`` (``(n, 2)`` positions from the start).

    >>> import utak
    >>> t = utak.Tabletop(0)
    >>> j = Judge(parse("Go to the north-east corner"), t)
    >>> j(t, [t.position]).ok
    False
    """

    def __init__(self, task: Task, t0: Any) -> None:
        self.task = task
        self.start = t0.copy()
        self.obj = find_object(t0, task.obj) if task.verb == "push" else None
        self.round = find_object(t0, task.round) if task.round is not None else None
        if task.place is not None and task.place.kind == "object":
            self.target = find_object(t0, task.place.obj)
        occ = occupied(t0, self.obj)
        self.labels, self.count = places.rooms(occ)
        self.floor, _ = places.components(occ)
        anchor = _centre(t0.objects[self.obj].squares) if self.obj else t0.position
        self.room = int(self.labels[int(anchor[1]), int(anchor[0])])
        self.component = int(self.floor[int(anchor[1]), int(anchor[0])])
        self._corners: dict[tuple[int, int], tuple[int, int] | None] = {}
        self._sight: Any = None
        if task.place is not None and task.place.kind in ("room", "door") and self.count < 2:
            raise ValueError(f"task {task.text!r}: world {t0.world.name!r} has only {self.count} room(s) (doorways at most {places.DOOR_MAX} wide)")

    def __call__(self, t: Any, path: Any) -> Verdict:
        task, place = self.task, self.task.place
        if task.verb == "push":
            sq = t.objects[self.obj].squares
            return self._place_of(sq, place, t)  # type: ignore[arg-type]
        pos = tuple(t.position)
        here = (int(pos[0]), int(pos[1]))
        if task.round is not None:
            c = _centre(self.start.objects[self.round].squares)
            w = places.winding(np.asarray(path, float), c)
            want = {"right": -1, "left": 1}.get(task.hand or "", 0)
            if w == 0 or (want and np.sign(w) != want):
                return Verdict(False, f"the path winds {w} times round the {noun(task.round)}" + (f"; keeping it on the {task.hand} needs {want}" if want else ""))
        if task.ret:
            d = float(np.hypot(pos[0] - path[0][0], pos[1] - path[0][1]))
            return Verdict(d <= 1.5, f"{'back' if d <= 1.5 else 'not back'} at the start ({d:.2f} squares from it)")
        return self._place_of([here], place, t)  # type: ignore[arg-type]

    def _place_of(self, squares: list[tuple[int, int]], place: Place, t: Any) -> Verdict:
        what = f"the {noun(self.task.obj)}" if self.task.verb == "push" else "Utak"
        if place.kind in ("corner", "side"):
            sense = places.sense_of(place.compass)  # type: ignore[arg-type]
            if sense not in self._corners:  # the start's floor is fixed: compute it once
                self._corners[sense] = places.corner_square(self.floor, self.component, sense)
            c = self._corners[sense]
            best = max(squares, key=lambda s: sense[0] * s[0] + sense[1] * s[1])
            ok = c is not None and places.near_place(best, c, sense)
            return Verdict(ok, f"{what} {'at' if ok else 'not at'} the {place.compass} {place.kind} (its square {c}, nearest {best})")
        if place.kind in ("room", "door"):
            rs = {int(self.labels[j, i]) for i, j in squares}
            ok = self.room not in rs and -1 not in rs
            return Verdict(ok, f"{what} {'in' if ok else 'not wholly in'} the next room (rooms {sorted(rs)}, started in {self.room})")
        if place.kind == "around-corner":
            c0 = _centre(self.start.objects[self.obj].squares)
            c1 = _centre(squares)
            if self._sight is None:
                self._sight = places.visible(fixed(self.start), c0)
            v = self._sight
            ok = not bool(v[int(c1[1]), int(c1[0])])
            return Verdict(ok, f"{what} {'out of' if ok else 'still in'} sight of where it started")
        sq = set(t.objects[self.target].squares)
        i, j = squares[0]
        ok = any((i + di, j + dj) in sq for di in (-1, 0, 1) for dj in (-1, 0, 1))
        return Verdict(ok, f"{what} {'next to' if ok else 'not next to'} the {noun(place.obj)}")


def _centre(squares: Any) -> tuple[float, float]:
    a = np.asarray(list(squares), float)
    return float(a[:, 0].mean() + 0.5), float(a[:, 1].mean() + 0.5)
