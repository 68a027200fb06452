"""Utak's world model (IV.4), built from what his eye and touch report and from the answers
to his actions: nothing else reaches it.

Example
-------
>>> import utak
>>> from utak.ppa import TabletopBody, WorldModel
>>> body = TabletopBody(utak.Tabletop(2))
>>> wm = WorldModel()
>>> seen = body.retina()
>>> p = wm.perceive(seen.levels, seen.fields, body.tactile())
>>> wm.nodes["$floor"].restrictions["south"]
(-2, 'INTERIOR')
>>> grid, origin = wm.occupancy()
>>> bool(grid[-3 - origin[1], 0 - origin[0]])    # the south verge, three squares below him
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from utak._core import PerceiverCore
from utak.ppa.interpret import Grids, Interpreter, borders, classes, floor_rectangle, side_moves
from utak.ppa.tree import Node, Rect, Relation, Segment

METHODS = ("segments", "labelling")
MOTIONS = ("slide", "pushto")
ACTIONS = ("slide", "hold", "letgo", "pushto", "turn", "turnd")
COMPASS = {"N": 0.0, "NE": 45.0, "E": 90.0, "SE": 135.0, "S": 180.0, "SW": 225.0, "W": 270.0, "NW": 315.0}
NEIGHBOURS = ((0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1))


@dataclass
class Perception:
    """What one perceive step found (RTI-n and the change to the world model).

    ``square`` is where Utak concluded he is (offsets from his start square); ``predicted``
    the graylevels the model predicted there; ``differences`` the fields whose graylevel
    differed; ``changed`` the squares whose belief changed; ``events`` the world model's
    changes in the thesis's words; ``ambiguous`` whether the impression fitted several
    squares equally (rival world models are kept, ``rivals`` of them).
    """

    stamp: int
    square: tuple[int, int]
    predicted: npt.NDArray[np.uint8]
    differences: list[int]
    changed: list[tuple[int, int]]
    events: list[str]
    ambiguous: bool
    rivals: int
    contradictions: int


@dataclass
class _State:
    holding: bool = False
    hold_dir: int | None = None
    log: list[str] = field(default_factory=list)


class WorldModel:
    """Utak's world model in his own frame (squares are offsets from his start square; the
    axes are the retina's, which keeps its bearing).

    Parameters
    ----------
    method
        ``"segments"`` (IV.4.3: predict, compare, move boundaries as far as the evidence
        allows) or ``"labelling"`` (IV.4.4: the consistent labelling of all fields alone).
    noise
        What Utak assumes about his motions: (fraction of the amount, radians of direction);
        his whereabouts widen by that much per motion and are narrowed by what he sees.

    The default world model, before any impression, is an empty 36x36 room centred on him.
    """

    def __init__(self, method: str = "segments", *, noise: tuple[float, float] = (0.0, 0.0)) -> None:
        if method not in METHODS:
            raise ValueError(f"method {method!r}: expected one of {', '.join(METHODS)}")
        self.method = method
        self._eye = PerceiverCore(method, (float(noise[0]), float(noise[1])))
        self._interp = Interpreter()
        self._state = _State()
        self._restrictions: dict[str, tuple[int, str]] = {}
        self._floor_borders: list[Any] = []
        self.perceptions: list[Perception] = []

    # -- senses ---------------------------------------------------------------------------
    def perceive(self, levels: Any, fields: Any, tactile: Any = None) -> Perception:
        """Accommodate one retinal impression (ACC-INIT the first time, then ACC-SUB).

        ``levels``: the 160 graylevels; ``fields``: the (160, 3) ``[dx, dy, size]`` array;
        ``tactile``: the 8 answers (colour letters, ``"."`` free) or None. Bad input raises
        ``ValueError`` naming the fault, and the world model is unchanged.
        """
        lv = _levels(levels)
        fs = _fields(fields, len(lv))
        touch = _tactile(tactile)
        old_floor = self._eye.floor
        first = self._eye.stamp == 0
        square, _cands, ambiguous, predicted, differences, changed, contradictions = self._eye.perceive(lv.tolist(), fs.tolist(), touch)
        g = self.grids()
        rect, restrictions = floor_rectangle(g, old_floor)
        self._eye.floor = rect
        self._restrictions = restrictions
        events = [] if first else side_moves(old_floor, rect)
        g = self.grids()
        _, regions = _regions(g)
        self._floor_borders = [b for r in regions if not r[1] for b in borders(r)]
        events += self._interp.update(g, rect, self._eye.stamp)
        if contradictions:
            events.append(f"{contradictions} earlier field(s) contradicted by this impression: the newer evidence is kept")
        if ambiguous:
            events.append(f"the impression fits {self._eye.rivals + 1} squares equally: rival world models kept")
        p = Perception(self._eye.stamp, square, np.frombuffer(bytes(predicted), np.uint8).copy(), list(differences), list(changed), events, ambiguous, self._eye.rivals, contradictions)
        self.perceptions.append(p)
        self._state.log.extend(f"RTI-{p.stamp}: {e}" for e in events)
        return p

    def acted(self, result: Any) -> None:
        """Take the answer to an action: ``action``, ``intended``, ``direction`` (radians or
        None), ``achieved`` and ``response`` (a :class:`utak.ActionResult` is one).

        A slide or push moves Utak's whereabouts by the achieved amount; while he holds
        something, a push or turn withdraws the evidence about the held object (it moved) until
        he sees it again.
        """
        action = getattr(result, "action", None)
        if action not in ACTIONS:
            raise ValueError(f"result.action {action!r}: expected one of {', '.join(ACTIONS)}")
        response = getattr(result, "response", None)
        if response not in ("OK", "HIT!", "NIL"):
            raise ValueError(f"result.response {response!r}: expected OK, HIT! or NIL")
        achieved = getattr(result, "achieved", None)
        direction = getattr(result, "direction", None)
        if achieved is not None and not (isinstance(achieved, (int, float)) and math.isfinite(achieved)):
            raise ValueError(f"result.achieved {achieved!r}: expected a finite number or None")
        if action in MOTIONS:
            if not (isinstance(direction, (int, float)) and math.isfinite(direction)):
                raise ValueError(f"result.direction {direction!r}: a {action} needs a finite direction in radians")
        if response == "NIL":
            return
        st = self._state
        if action == "hold":
            st.holding = True
            st.hold_dir = _grasp_direction(direction)
        elif action == "letgo":
            st.holding, st.hold_dir = False, None
        if action == "slide" and response == "HIT!" and not achieved:
            self._eye.halt(float(direction))  # type: ignore[arg-type]
        if action in MOTIONS and achieved:
            if action == "pushto" and st.holding:
                self._withdraw_held()
            self._eye.moved(float(achieved), float(direction))  # type: ignore[arg-type]
            if response == "HIT!" and action == "slide":
                self._eye.halt(float(direction))  # type: ignore[arg-type]
        elif action in ("turn", "turnd") and st.holding and achieved:
            self._withdraw_held()

    def _withdraw_held(self) -> None:
        obj = self.held_object()
        if obj is not None:
            self._eye.withdraw(sorted(obj.squares))
            self._state.log.append(f"{obj.name} moved with Utak: its evidence withdrawn until seen again")

    @property
    def holding(self) -> bool:
        """Whether Utak holds something (from the answers to his actions)."""
        return self._state.holding

    def held_object(self) -> Node | None:
        """The object next to Utak in the direction he grasped, if he holds one."""
        if not self._state.holding:
            return None
        i, j = self._eye.square
        order = list(range(8)) if self._state.hold_dir is None else [self._state.hold_dir]
        for k in order:
            s = (i + NEIGHBOURS[k][0], j + NEIGHBOURS[k][1])
            for node in self._interp.believed.values():
                if s in node.squares:
                    return node
        return None

    # -- what is believed -----------------------------------------------------------------
    def _rect(self) -> Rect:
        f = self._eye.floor
        s = self._eye.seen_rect() or f
        return (min(f[0], s[0]) - 1, min(f[1], s[1]) - 1, max(f[2], s[2]) + 1, max(f[3], s[3]) + 1)

    def grids(self) -> Grids:
        """Belief, confidence, seen and evidence over the model's rectangle."""
        r = self._rect()
        b, c, s, e = self._eye.grids(r)
        return Grids(r, b, c, s, e)

    def occupancy(self) -> tuple[npt.NDArray[np.bool_], tuple[int, int]]:
        """``(grid, origin)``: ``grid[j, i]`` is True where an object or verge is believed;
        ``origin`` the offset ``(i0, j0)`` of ``grid[0, 0]`` from Utak's start square. Squares
        never seen are believed by hypothesis: free inside the floor's rectangle."""
        g = self.grids()
        return g.belief, g.origin

    def confidence(self) -> npt.NDArray[np.float32]:
        """Confidence in each square's belief, in [0, 1], the shape of :meth:`occupancy`:
        the least probability of being right that the best evidence about the square allows
        (1 where known exactly, 0 where never seen; see ``docs/ppa.md``)."""
        return self.grids().confidence

    def seen(self) -> npt.NDArray[np.bool_]:
        """Which squares any field has covered, the shape of :meth:`occupancy`."""
        return self.grids().seen

    @property
    def square(self) -> tuple[int, int]:
        """The square Utak believes he is in (offset from his start square)."""
        return tuple(self._eye.square)  # type: ignore[return-value]

    @property
    def believed_position(self) -> tuple[float, float]:
        """The centre of Utak's whereabouts in his frame (start square = [0, 1)^2)."""
        x0, x1, y0, y1 = self._eye.whereabouts
        return (x0 + x1) / 2, (y0 + y1) / 2

    @property
    def floor(self) -> Rect:
        """The floor's containing rectangle ``(i0, j0, i1, j1)``."""
        return tuple(self._eye.floor)  # type: ignore[return-value]

    @property
    def log(self) -> list[str]:
        """Every change to the world model, in order."""
        return list(self._state.log)

    @property
    def nodes(self) -> dict[str, Node]:
        """The tree's nodes: ``$floor`` and the isolated objects."""
        f = self.floor
        floor = Node("$floor", f, list(self._floor_borders), frozenset(), "rectangle", 0.0, 1, (), dict(self._restrictions))
        return {"$floor": floor, **self._interp.believed}

    @property
    def relations(self) -> list[Relation]:
        """``($org $floor ...)`` and ``($floor object ...)``: offsets between the nodes' origins
        (each node's origin is the south-west corner of its containing rectangle)."""
        x, y = self.believed_position
        f = self.floor
        out = [Relation("$org", "$floor", f[0] - x, f[1] - y)]
        for n in self._interp.believed.values():
            out.append(Relation("$floor", n.name, n.rect[0] - f[0], n.rect[1] - f[1]))
        return out

    def predict(self, fields: Any, at: tuple[int, int] | None = None) -> npt.NDArray[np.uint8]:
        """The graylevels the model predicts for ``fields`` with Utak at square ``at``."""
        fs = _fields(fields, None)
        return np.frombuffer(bytes(self._eye.predict(at or self.square, fs.tolist())), np.uint8).copy()

    def describe(self) -> str:
        """The tree in the thesis's notation (IV.4.1)."""
        lines = [r.notation() for r in self.relations]
        for n in self.nodes.values():
            r = n.rect
            head = f"({n.name} rect ({r[0]} {r[1]} {r[2]} {r[3]})"
            if n.name == "$floor":
                rs = " ".join(f"({s} {v} {t})" for s, (v, t) in n.restrictions.items())
                lines.append(f"{head} restrictions ({rs}))")
                hypo = [s for s, (_, t) in n.restrictions.items() if t == "EXTERIOR"]
                if hypo:
                    lines.append(f"  HYPO sides: {' '.join(hypo)}")
                continue
            extra = f" against {' '.join(n.against)}" if n.against else ""
            lines.append(f"{head} {n.shape} squares {len(n.squares)} confidence {n.confidence:.2f} from RTI-{n.first_seen}{extra})")
            for k, b in enumerate(n.borders):
                kind = "boundary" if k == 0 else "hole"
                lines.append(f"  {kind} turtle-turns {b.turtle_turns:+d} max-resegs {b.max_resegs}")
                lines.extend(f"    {s.notation()}" for s in b.segments)
        return "\n".join(lines)

    def to_world(self, name: str = "world model") -> Any:
        """The believed world as a :class:`utak.World` (for SHAPE and ``plan_move``): the
        floor's rectangle as the verge, each object as the polygon of its outer boundary.
        The World's coordinates are Utak's frame shifted by :attr:`world_offset`."""
        from utak.world import World

        ox, oy = self.world_offset
        f = self.floor
        w, h = f[2] - f[0] + 2, f[3] - f[1] + 2
        objects = []
        letters = [c for c in "ACDEFGHIJKLMNOPQRSTUVWXYZ"]
        for k, n in enumerate(self._interp.believed.values()):
            outer = n.borders[0].segments if n.borders else ()
            poly = [[s.pt1[0] + ox, s.pt1[1] + oy] for s in outer]
            if len(poly) < 3:
                continue
            objects.append({"name": n.name, "colour": letters[k % len(letters)], "movable": True, "polygon": poly[::-1] if _clockwise(poly) else poly})
        x, y = self.believed_position
        d = {
            "format": "utak-world/1",
            "name": name,
            "size": [w, h],
            "verge": [[1 - 0.5, 1 - 0.5], [w - 0.5, 0.5], [w - 0.5, h - 0.5], [0.5, h - 0.5]],
            "objects": objects,
            "utak": {"position": [x + ox, y + oy], "heading": 0.0},
            "description": "believed by Utak's world model",
        }
        return World.from_dict(d)

    @property
    def world_offset(self) -> tuple[int, int]:
        """Add to frame coordinates to get :meth:`to_world` coordinates."""
        f = self.floor
        return 1 - f[0], 1 - f[1]


def _regions(g: Grids) -> tuple[Any, list[Any]]:
    from utak._core import find_regions_core

    labels, regions = find_regions_core(classes(g), g.evidence, g.origin)
    return labels, regions


def _clockwise(poly: list[list[int]]) -> bool:
    a = sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(poly, poly[1:] + poly[:1]))
    return a < 0


def _grasp_direction(direction: Any) -> int | None:
    if isinstance(direction, (int, float)) and math.isfinite(direction):
        return int(round(math.degrees(direction) / 45.0)) % 8
    return None


def _levels(levels: Any) -> npt.NDArray[np.int64]:
    a = np.asarray(levels)
    if a.ndim != 1:
        raise ValueError(f"levels: expected a 1-d array of graylevels, got shape {a.shape}")
    if a.dtype.kind == "f":
        if not np.isfinite(a).all():
            raise ValueError(f"levels: graylevel {a[~np.isfinite(a)][0]} at field {int(np.flatnonzero(~np.isfinite(a))[0])} is not a number")
        if (a != np.round(a)).any():
            raise ValueError(f"levels: graylevel {a[a != np.round(a)][0]} is not an integer")
    elif a.dtype.kind not in "iub":
        raise ValueError(f"levels: expected integers 0-7, got dtype {a.dtype}")
    bad = np.flatnonzero((a < 0) | (a > 7))
    if bad.size:
        raise ValueError(f"levels: graylevel {a[bad[0]]} at field {int(bad[0])} is outside 0-7")
    return a.astype(np.int64)


def _fields(fields: Any, n: int | None) -> npt.NDArray[np.int64]:
    a = np.asarray(fields)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"fields: expected an (n, 3) array of [dx, dy, size], got shape {a.shape}")
    if n is not None and a.shape[0] != n:
        raise ValueError(f"fields: {a.shape[0]} rows but levels has {n} graylevels")
    if a.dtype.kind == "f" and not np.isfinite(a).all():
        raise ValueError("fields: not a number in the field geometry")
    if a.dtype.kind not in "iuf" or (a.dtype.kind == "f" and (a != np.round(a)).any()):
        raise ValueError("fields: [dx, dy, size] must be integers")
    return a.astype(np.int64)


def _tactile(tactile: Any) -> list[bool] | None:
    if tactile is None:
        return None
    t = list(tactile)
    if len(t) != 8:
        raise ValueError(f"tactile: {len(t)} answers, expected 8 (N NE E SE S SW W NW)")
    out = []
    for k, v in enumerate(t):
        if isinstance(v, (bool, np.bool_)):
            out.append(bool(v))
        elif isinstance(v, str) and len(v) == 1:
            out.append(v != ".")
        else:
            raise ValueError(f"tactile[{k}] {v!r}: expected a colour letter ('.' free) or a bool")
    return out


__all__ = ["Perception", "WorldModel", "Segment"]
