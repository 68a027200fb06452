"""TABLETOP: the simulated world and UTAK's five actions (thesis III.1-III.2, A.1).

The state lives in Rust (:class:`utak._core.Tabletop`); this class adds the Python
conveniences: the world it came from, object views, pickling.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from utak import _core
from utak.noise import MotionNoise
from utak.world import World

Direction = float | str
MODES = ("digital", "thesis1979", "exact", "focus")


@dataclass(frozen=True)
class UtakView:
    """Utak's body: ``position`` (x, y) and ``heading`` (radians clockwise from north)."""

    position: tuple[float, float]
    heading: float
    square: tuple[int, int]


class ObjectView:
    """A live view of one object: ``name``, ``colour``, ``movable``, ``polygon`` (current
    Cartesian representation, (n, 2)), ``base``, ``theta``, ``pose`` and ``squares``."""

    __slots__ = ("_t", "_k", "name", "colour", "movable")

    def __init__(self, core: _core.Tabletop, k: int) -> None:
        self._t = core
        self._k = k
        self.name, self.colour, self.movable = core.object_info(k)

    @property
    def polygon(self) -> np.ndarray:
        return self._t.object_polygon(self._k)

    @property
    def base(self) -> np.ndarray:
        return self._t.object_base(self._k)

    @property
    def theta(self) -> float:
        return self._t.object_theta(self._k)

    @property
    def pose(self) -> tuple[float, float, float]:
        """``(x, y, theta)``: the mean of the vertices and the clockwise rotation from
        the world file's polygon (the pose a goal of :func:`utak.shape.plan_move` names)."""
        x, y = self.polygon.mean(axis=0)
        return float(x), float(y), self.theta

    @property
    def squares(self) -> list[tuple[int, int]]:
        return self._t.object_squares(self._k)

    def __repr__(self) -> str:
        kind = "movable" if self.movable else "fixed"
        return f"<object {self.name!r} colour {self.colour} {kind}>"


class Tabletop:
    """A running TABLETOP world.

    Parameters
    ----------
    world : World, dict, path or int
        The world (a predefined number 0-8 is accepted).
    mode : {"digital", "thesis1979", "exact", "focus"}
        Contact computation: the thesis's TABLE (default); the thesis's implemented 10-degree
        turns; Cartesian contacts (cure 1 of III.3); Cartesian with focus-method slides (cure 2).
    epsilon : float
        Back-off distance of every halted motion, in (0, 1).
    min_gap : float
        In the Cartesian modes a gap narrower than this stops Utak.
    strict_grasp : bool
        The grasp rule of figure III.13.
    focus_levels : int
        Levels of the focus method, 0 to 30.
    noise : (float, float), optional
        Randomised action effects (research problem 1(d)): each motion's amount is scaled by
        ``1 + noise[0] * N(0, 1)`` and its direction turned by ``noise[1] * N(0, 1)`` radians;
        the answers speak of what was commanded (:class:`utak.noise.Commanded`, the
        simulator's own answer in ``.actual``). None (default): motions are exact.
    seed : int
        Seed of the noise.

    Examples
    --------
    >>> t = Tabletop(World.predefined(0))
    >>> r = t.slide(5.0, "NE")
    >>> r.response, round(r.achieved, 5)
    ('OK', 5.0)
    >>> t.hold().response          # nothing movable adjacent
    'NIL'

    References
    ----------
    Rowat (1979), III.1 (TABLETOP), III.2.2 (UTAK's motor outputs), A.1 (user's manual).
    """

    def __init__(
        self,
        world: World | dict[str, Any] | str | int,
        mode: str = "digital",
        epsilon: float = 0.01,
        min_gap: float = 0.02,
        strict_grasp: bool = False,
        focus_levels: int = 7,
        noise: tuple[float, float] | None = None,
        seed: int = 0,
    ) -> None:
        self.world = World.coerce(world)
        self._options: dict[str, Any] = dict(mode=mode, epsilon=epsilon, min_gap=min_gap, strict_grasp=strict_grasp, focus_levels=focus_levels)
        self._noise = None if noise is None else MotionNoise(*_pair(noise), seed=seed)
        self._t = _core.Tabletop(*self.world._core_args(), **self._options)
        self._names = self._t.object_names()
        self.objects: dict[str, ObjectView] = {n: ObjectView(self._t, k) for k, n in enumerate(self._names)}

    # -- the five actions -----------------------------------------------------------------
    def slide(self, distance: float, direction: Direction) -> _core.ActionResult:
        """Free Utak moves ``distance`` along ``direction`` and halts ``epsilon`` before the
        first contact with a closed occupied square (SPEC §2). Alias: :meth:`roll`."""
        if self._noise is not None:
            return self._noise.motion(self._t.slide, "slide", distance, direction)  # type: ignore[return-value]
        return self._t.slide(distance, direction)

    roll = slide

    def hold(self, which: Direction | None = None) -> _core.ActionResult:
        """Grasp an adjacent movable object; ``which`` (a direction or a colour letter) picks
        one of several, else the first in the order N NE E SE S SW W NW."""
        return self._t.hold(which)

    def letgo(self) -> _core.ActionResult:
        """Release the held object."""
        return self._t.letgo()

    def pushto(self, distance: float, direction: Direction) -> _core.ActionResult:
        """Translate Utak and the held object together."""
        if self._noise is not None:
            return self._noise.motion(self._t.pushto, "pushto", distance, direction)  # type: ignore[return-value]
        return self._t.pushto(distance, direction)

    def turn(self, radians: float) -> _core.ActionResult:
        """Rotate Utak and the held object about Utak by ``radians`` (positive clockwise)."""
        if self._noise is not None:
            return self._noise.turn(self._t.turn, radians)  # type: ignore[return-value]
        return self._t.turn(radians)

    def turnd(self, degrees: float) -> _core.ActionResult:
        """Rotate by ``degrees`` (positive clockwise)."""
        if self._noise is not None:
            return self.turn(math.radians(degrees))
        return self._t.turnd(degrees)

    # -- the senses (III.2.2) -------------------------------------------------------------
    def retina(self) -> _core.RetinalImpression:
        """The retinal impression: 160 fields of graylevels centred on Utak (SPEC §3)."""
        return self._t.retina()

    def retina_at(self, i: int, j: int) -> _core.RetinalImpression:
        """The retinal impression Utak would have with his square at ``(i, j)``."""
        return self._t.retina_at(i, j)

    def tactile(self) -> list[str]:
        """The tactile impression: colours of the 8 adjacent squares, N NE E SE S SW W NW."""
        return self._t.tactile()

    # -- state ----------------------------------------------------------------------------
    @property
    def table(self) -> np.ndarray:
        """uint8 (H, W): ``table[j, i]`` is square (i, j) as a colour code (``ord('.')``
        empty, ``ord('B')`` verge, ``ord('*')`` Utak)."""
        return self._t.table

    @property
    def utak(self) -> UtakView:
        """Utak's position, heading and square."""
        return UtakView(self._t.position, self._t.heading, self._t.utak_square)

    @property
    def position(self) -> tuple[float, float]:
        return self._t.position

    @property
    def heading(self) -> float:
        return self._t.heading

    @property
    def holding(self) -> str | None:
        """Name of the held object, or None."""
        return self._t.holding

    @property
    def overlay(self) -> str:
        """The OVERLAY colour under Utak (III.1.2.1): '.' unless inside an object's square."""
        return self._t.overlay

    @property
    def size(self) -> tuple[int, int]:
        return self._t.size

    @property
    def mode(self) -> str:
        return self._t.mode

    @property
    def epsilon(self) -> float:
        return self._t.epsilon

    @property
    def core(self) -> _core.Tabletop:
        """The Rust state (for bulk work without Python overhead)."""
        return self._t

    def render_ascii(self) -> str:
        """The TABLE as text, north up, ``*`` for Utak."""
        return self._t.render_ascii()

    def fingerprint(self) -> int:
        """A 64-bit fingerprint of the whole state, equal for bit-identical states."""
        return self._t.fingerprint()

    def to_world(self) -> World:
        """The current state as a :class:`~utak.World`: every object's current polygon (the
        Cartesian representation after all the pushes and turns, in world coordinates), Utak's
        current position and heading, and this world's name, size, verge, task and
        description. ``Tabletop(t.to_world())`` has the same digital TABLE as ``t``.

        What is lost: the grasp (the new tabletop holds nothing, so ``t.holding`` is not
        carried over; grasp again with :meth:`hold`), the options (mode, epsilon, min_gap,
        strict_grasp, focus_levels, noise and seed: pass them to :class:`Tabletop` again), and
        the objects' rotations from the original world file (each current polygon becomes
        the new base, so ``theta`` and ``base`` start afresh and :meth:`fingerprint`, which
        counts them, differs). Vertex coordinates are the simulator's floating-point values.

        Raises
        ------
        WorldError
            Where the state is not a world a file may hold: in the thesis's overlay case
            (Utak's square inside the object he holds or has just let go, III.1.2.1) Utak
            stands on an occupied square, which a world refuses.

        Examples
        --------
        >>> t = Tabletop(7)
        >>> _ = t.hold(); _ = t.pushto(3.0, "E"); _ = t.turnd(-20); _ = t.letgo()
        >>> Tabletop(t.to_world()).render_ascii() == t.render_ascii()
        True
        """
        d = self.world.to_dict()
        current = {name: view.polygon.tolist() for name, view in self.objects.items()}
        for o in d["objects"]:
            o["polygon"] = current[o["name"]]
        x, y = self.position
        d["utak"] = {"position": [x, y], "heading": self.heading}
        return World.from_dict(d)

    def _repr_png_(self) -> bytes:
        """PNG bytes of :func:`utak.render.render` of this state (Jupyter shows a Tabletop
        as its picture, with the key)."""
        import io

        from utak.render import render

        buf = io.BytesIO()
        render(self, scale=8).save(buf, format="PNG")
        return buf.getvalue()

    def check_invariants(self) -> None:
        """Raise ValueError if digital representations overlap (overlay aside)."""
        self._t.check_invariants()

    def focus_contact(self, distance: float, direction: Direction) -> float | None:
        """The focus method's contact distance for a slide from Utak's position."""
        return self._t.focus_contact(distance, direction)

    def copy(self) -> Tabletop:
        """An independent copy of the whole state (cheap: planners try actions on copies)."""
        new = Tabletop.__new__(Tabletop)
        new.world = self.world
        new._options = dict(self._options)
        new._t = self._t.copy()
        new._noise = copy.deepcopy(self._noise)
        new._names = self._names
        new.objects = {n: ObjectView(new._t, k) for k, n in enumerate(self._names)}
        return new

    __copy__ = copy

    def __deepcopy__(self, memo: dict[int, Any]) -> Tabletop:
        return self.copy()

    def __getstate__(self) -> dict[str, Any]:
        return {"world": self.world.to_dict(), "options": self._options, "poses": self._t.poses(), "noise": self._noise}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__init__(World.from_dict(state["world"]), **state["options"])  # type: ignore[misc]
        self._t.restore(*state["poses"])
        self._noise = state.get("noise")

    def __getattr__(self, name: str) -> Any:
        # Core methods added by other parts (the senses) are reachable directly.
        if name.startswith("__") or name == "_t":
            raise AttributeError(name)
        return getattr(self._t, name)

    def __repr__(self) -> str:
        x, y = self.position
        return f"<Tabletop {self.world.name!r} {self.size[0]}x{self.size[1]} mode={self.mode} utak=({x:.3f}, {y:.3f})>"


def _pair(noise: Any) -> tuple[float, float]:
    try:
        a, b = noise
    except (TypeError, ValueError) as e:
        raise ValueError(f"noise: {noise!r} must be (amount fraction, direction radians)") from e
    return a, b
