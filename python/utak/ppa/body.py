"""The body: all the controller ever gets of the world (SPEC §7).

A body offers the actions ``slide``, ``hold``, ``letgo``, ``pushto``, ``turn``, ``turnd``
(each answering an object with ``action``, ``intended``, ``direction``, ``achieved``,
``response``), ``retina()`` (an object with ``levels`` (160,) and ``fields`` (160, 3)) and
``tactile()`` (8 answers, N NE E SE S SW W NW). Any object with those methods is a body.

:class:`TabletopBody` is the usual one and the only place in :mod:`utak.ppa` that holds a
simulator: it passes the actions and senses through and hides everything else (the TABLE,
Utak's absolute position, the objects' names).

Example
-------
>>> import utak
>>> from utak.ppa import TabletopBody
>>> body = TabletopBody(utak.Tabletop(2))
>>> body.retina().levels.shape
(160,)
>>> hasattr(body, "table")
False
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

BODY_METHODS = ("slide", "hold", "letgo", "pushto", "turn", "turnd", "retina", "tactile")


class Impression(Protocol):
    """What ``retina()`` answers: graylevels and their fields' geometry."""

    @property
    def levels(self) -> npt.NDArray[np.uint8]: ...

    @property
    def fields(self) -> npt.NDArray[np.int64]: ...


@runtime_checkable
class Body(Protocol):
    """Actions and senses; nothing else (see the module docs)."""

    def slide(self, distance: float, direction: Any) -> Any: ...
    def hold(self, direction: Any = None) -> Any: ...
    def letgo(self) -> Any: ...
    def pushto(self, distance: float, direction: Any) -> Any: ...
    def turn(self, radians: float) -> Any: ...
    def turnd(self, degrees: float) -> Any: ...
    def retina(self) -> Impression: ...
    def tactile(self) -> list[str]: ...


def check_body(body: object) -> None:
    """Raise ``TypeError`` naming the first method a body lacks.

    >>> check_body(object())
    Traceback (most recent call last):
    ...
    TypeError: not a body: it has no method 'slide' (a body needs slide, hold, letgo, pushto, turn, turnd, retina, tactile)
    """
    for name in BODY_METHODS:
        if not callable(getattr(body, name, None)):
            raise TypeError(f"not a body: it has no method {name!r} (a body needs {', '.join(BODY_METHODS)})")


class TabletopBody:
    """Utak's body on a simulator: actions and senses only.

    Parameters
    ----------
    tabletop
        A :class:`utak.Tabletop`; the body keeps it out of reach.
    trace
        A list the caller keeps: Utak's true position is appended to it at the start and
        after every slide and push, for a judge (:class:`utak.tasks.Judge`) to read after the
        run. The controller is never given it.
    episode
        An :class:`utak.episode.EpisodeWriter` on the same tabletop: every action and its
        answer is recorded (``utak run --episode``). The controller never sees it either.
    """

    __slots__ = ("_episode", "_sim", "_trace")

    def __init__(self, tabletop: Any, trace: list[tuple[float, float]] | None = None, episode: Any = None) -> None:
        self._sim = tabletop
        self._trace = trace
        self._episode = episode
        if trace is not None:
            trace.append(tabletop.position)

    def _do(self, verb: str, *args: Any) -> Any:
        r = getattr(self._sim, verb)(*args)
        if self._trace is not None and verb in ("slide", "pushto"):
            self._trace.append(self._sim.position)
        if self._episode is not None:
            self._episode.act((verb, *args), r)
        return r

    def slide(self, distance: float, direction: Any) -> Any:
        """Slide free Utak (see :meth:`utak.Tabletop.slide`)."""
        return self._do("slide", distance, direction)

    def hold(self, direction: Any = None) -> Any:
        """Grasp an adjacent movable object."""
        return self._do("hold", direction)

    def letgo(self) -> Any:
        """Release the held object."""
        return self._do("letgo")

    def pushto(self, distance: float, direction: Any) -> Any:
        """Translate Utak with what he holds."""
        return self._do("pushto", distance, direction)

    def turn(self, radians: float) -> Any:
        """Rotate Utak with what he holds (radians, clockwise)."""
        return self._do("turn", radians)

    def turnd(self, degrees: float) -> Any:
        """Rotate Utak with what he holds (degrees, clockwise)."""
        return self._do("turnd", degrees)

    def retina(self) -> Impression:
        """The retinal impression: ``levels`` and ``fields``."""
        r = self._sim.retina()
        return _Seen(r.levels, r.fields)

    def tactile(self) -> list[str]:
        """The colours of the 8 adjacent squares, N NE E SE S SW W NW."""
        return list(self._sim.tactile())

    def __repr__(self) -> str:
        return "TabletopBody(...)"


class _Seen:
    """An impression with nothing but graylevels and field geometry."""

    __slots__ = ("levels", "fields")

    def __init__(self, levels: npt.NDArray[np.uint8], fields: npt.NDArray[np.int64]) -> None:
        self.levels = levels
        self.fields = fields
