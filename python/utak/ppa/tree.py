"""The world model's tree (IV.4.1): ``$org`` -> ``$floor`` -> isolated objects.

Each node has its containing rectangle, its boundary as circuits of straight segments
``(pt1 pt2 dirn len type evidence)`` (IV.4.2.1), and each relation ``(node1 node2 (dx dy
rot))`` gives the offset from one node's coordinate system to the other's. Coordinates are
squares of Utak's frame: offsets from the square he started in.

Example
-------
>>> s = Segment((0, 0), (0, 4), "N", 4, "INTERIOR", ((7, 1, 0, 1, 4),))
>>> s.notation()
'((0 0) (0 4) N 4 INTERIOR ((7 1 0 1)x4))'
"""

from __future__ import annotations

from dataclasses import dataclass, field

Rect = tuple[int, int, int, int]


@dataclass(frozen=True)
class Segment:
    """A straight piece of a boundary, traversed with the occupied side on the right.

    ``type`` is ``"EXTERIOR"`` where the segment borders squares not yet seen (the thesis:
    "coincides with an edge of the retina"), ``"INTERIOR"`` otherwise, ``"HYPO"`` where it is
    hypothesised (the floor's rectangle where no verge has been seen). ``evidence`` lists
    ``(graylevel, field side)`` of the occupied and free squares along it, run-length grouped
    as ``(g_full, n_full, g_free, n_free, count)``.
    """

    pt1: tuple[int, int]
    pt2: tuple[int, int]
    dirn: str
    len: int
    type: str
    evidence: tuple[tuple[int, int, int, int, int], ...] = ()

    def notation(self) -> str:
        """The segment in the thesis's list notation."""
        ev = " ".join(f"({a} {b} {c} {d})x{n}" for a, b, c, d, n in self.evidence)
        return f"(({self.pt1[0]} {self.pt1[1]}) ({self.pt2[0]} {self.pt2[1]}) {self.dirn} {self.len} {self.type} ({ev}))"


@dataclass(frozen=True)
class Border:
    """A closed segment-circuit with its total turtle turns (+4 outer, -4 a hole)."""

    segments: tuple[Segment, ...]
    turtle_turns: int
    max_resegs: int


@dataclass
class Node:
    """A shape: ``$floor`` or an isolated object.

    ``squares`` is its set of squares; ``confidence`` the mean confidence of its squares;
    ``shape`` a word for it (``square``, ``rectangle``, ``L``, ``irregular``); ``first_seen``
    the impression (1 = RTI-1) that introduced it.
    """

    name: str
    rect: Rect
    borders: list[Border]
    squares: frozenset[tuple[int, int]]
    shape: str = "irregular"
    confidence: float = 0.0
    first_seen: int = 0
    against: tuple[str, ...] = ()
    restrictions: dict[str, tuple[int, str]] = field(default_factory=dict)

    @property
    def holes(self) -> list[Border]:
        """Borders other than the outer one."""
        return self.borders[1:]


@dataclass(frozen=True)
class Relation:
    """``(node1 node2 (dx dy rot))``: node2's origin in node1's coordinates."""

    node1: str
    node2: str
    dx: float
    dy: float
    rot: float = 0.0

    def notation(self) -> str:
        """The relation in the thesis's list notation."""
        return f"({self.node1} {self.node2} ({_num(self.dx)} {_num(self.dy)} {_num(self.rot)}))"


def _num(v: float) -> str:
    return str(int(v)) if float(v).is_integer() else f"{v:.2f}"


def shape_word(squares: frozenset[tuple[int, int]]) -> str:
    """Name a set of squares: ``square``, ``rectangle``, ``L`` or ``irregular``.

    >>> shape_word(frozenset((i, j) for i in range(3) for j in range(3)))
    'square'
    >>> shape_word(frozenset([(0, 0), (1, 0), (2, 0), (0, 1), (0, 2)]))
    'L'
    """
    if not squares:
        return "irregular"
    xs = [s[0] for s in squares]
    ys = [s[1] for s in squares]
    w, h = max(xs) - min(xs) + 1, max(ys) - min(ys) + 1
    if len(squares) == w * h:
        return "square" if w == h else "rectangle"
    # an L: the bounding box minus one rectangle at a corner
    x0, y0 = min(xs), min(ys)
    missing = {(x0 + a, y0 + b) for a in range(w) for b in range(h)} - set(squares)
    mx = [s[0] for s in missing]
    my = [s[1] for s in missing]
    mw, mh = max(mx) - min(mx) + 1, max(my) - min(my) + 1
    corner = (min(mx) == x0 or max(mx) == x0 + w - 1) and (min(my) == y0 or max(my) == y0 + h - 1)
    return "L" if len(missing) == mw * mh and corner else "irregular"
