"""Utak as a Gymnasium environment: ids, registration, and the classes (``docs/env.md``).

``import utak`` registers these ids with Gymnasium (1.x) when Gymnasium is installed, without
importing it: Gymnasium takes about 0.2 s to import, more than ``import utak`` itself, and
since 1.0 it has no plugin entry-point group to find third-party environments by. So

- if ``gymnasium`` is already imported, :func:`register` runs at once (it is cheap then);
- otherwise a one-shot import hook (a finder on :data:`sys.meta_path` that answers only for
  the module ``gymnasium``, with the spec the other finders give, and leaves once it has
  found it) lets Gymnasium load as usual and runs :func:`register` just after, whenever and
  wherever ``import gymnasium`` first happens;
- without Gymnasium installed the hook never fires and nothing else happens.

``gymnasium.make("utak/GoCorner-v0")`` therefore works after ``import utak`` in either order;
:func:`register` may also be called directly (it skips ids already registered).

The ids are ``utak/Tabletop-v0`` (a random task family each episode) and one per task family
of :data:`utak.tasks.FAMILIES`, named by :func:`env_id`:

>>> from utak.env import env_ids
>>> for name, family in env_ids().items():
...     print(f"{name:28} {family}")
utak/Tabletop-v0             None
utak/GoCorner-v0             go-corner
utak/GoNextRoom-v0           go-room
utak/GoObject-v0             go-object
utak/GoRoundReturn-v0        go-round-return
utak/PushCorner-v0           push-corner
utak/PushNextRoom-v0         push-room
utak/PushDoor-v0             push-door
utak/PushAroundCorner-v0     push-around-corner
utak/PushLNextRoom-v0        push-l-room
utak/GoRoundCorner-v0        go-round-corner

The classes load Gymnasium when first named: :class:`~utak.env.core.TabletopEnv`,
:class:`~utak.env.wrappers.CompassActions`, :class:`~utak.env.wrappers.RecordEpisode` and
:class:`~utak.env.body.EnvBody` (the PPA controller's body on an environment).
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from utak.env.body import EnvBody, EpisodeEnded
    from utak.env.core import TabletopEnv
    from utak.env.wrappers import CompassActions, RecordEpisode

__all__ = ["CompassActions", "EnvBody", "EpisodeEnded", "RecordEpisode", "TabletopEnv", "env_id", "env_ids", "register"]

#: Where Gymnasium finds the environment class.
ENTRY_POINT = "utak.env.core:TabletopEnv"
_LAZY = {
    "TabletopEnv": "utak.env.core",
    "CompassActions": "utak.env.wrappers",
    "RecordEpisode": "utak.env.wrappers",
    "EnvBody": "utak.env.body",
    "EpisodeEnded": "utak.env.body",
}


def env_id(family: str | None) -> str:
    """The Gymnasium id of a task family: its words capitalised and joined, "room" read as
    "NextRoom" (every room task means the next room); None is the id of all families.

    >>> env_id("push-l-room"), env_id(None)
    ('utak/PushLNextRoom-v0', 'utak/Tabletop-v0')
    """
    if family is None:
        return "utak/Tabletop-v0"
    words = {"room": "NextRoom", "l": "L"}
    return "utak/" + "".join(words.get(w, w.capitalize()) for w in family.split("-")) + "-v0"


def env_ids() -> dict[str, str | None]:
    """Every id this package registers, with its task family (None: any family)."""
    from utak.tasks import FAMILIES

    return {env_id(f): f for f in (None, *FAMILIES)}


def register() -> None:
    """Register every id of :func:`env_ids` with Gymnasium (importing it); ids already in its
    registry are left as they are."""
    import gymnasium

    for name, family in env_ids().items():
        if name not in gymnasium.registry:
            gymnasium.register(name, entry_point=ENTRY_POINT, kwargs={"family": family})


class _Loader:
    """Gymnasium's own loader, and :func:`register` once it has run."""

    def __init__(self, loader: Any) -> None:
        self._loader = loader

    def create_module(self, spec: Any) -> Any:
        return self._loader.create_module(spec)

    def exec_module(self, module: Any) -> None:
        # The module keeps its real loader (importlib.resources and reloads read it).
        module.__loader__ = self._loader
        if getattr(module, "__spec__", None) is not None:
            module.__spec__.loader = self._loader
        self._loader.exec_module(module)
        register()


class _WhenImported:
    """A one-shot finder: the first ``import gymnasium`` that finds it runs :func:`register`
    after it (then the finder leaves :data:`sys.meta_path`)."""

    def __init__(self) -> None:
        self._busy = False

    def find_spec(self, name: str, path: Any = None, target: Any = None) -> Any:
        if name != "gymnasium" or self._busy:
            return None
        import importlib.util

        self._busy = True
        try:
            spec = importlib.util.find_spec(name)  # the other finders' answer
        finally:
            self._busy = False
        if spec is None or spec.loader is None:
            return None
        if self in sys.meta_path:
            sys.meta_path.remove(self)
        spec.loader = _Loader(spec.loader)  # type: ignore[assignment]
        return spec


def register_when_imported() -> None:
    """What ``import utak`` calls: :func:`register` now if Gymnasium is imported, else the
    import hook of the module docs (installed once)."""
    if sys.modules.get("gymnasium") is not None:
        register()
    elif not any(isinstance(f, _WhenImported) for f in sys.meta_path):
        sys.meta_path.insert(0, _WhenImported())  # type: ignore[arg-type]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'utak.env' has no attribute {name!r}")
