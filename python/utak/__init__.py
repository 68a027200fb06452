"""Utak: Rowat's 1979 simulated robot world and its spatial problem solver.

TABLETOP (the world), UTAK (the robot's body and senses), SHAPE (the skeleton planner) and
PPA (the perceive-plan-act controller). See the README and ``docs/glossary.md``.
"""

from utak import limits, shape
from utak._core import ActionResult, MemoryLimitError, RetinalImpression, __version__
from utak.errors import PlanError
from utak.skel import Skeleton, skeleton
from utak.tabletop import Tabletop
from utak.world import World, WorldError, WorldObject

# Gymnasium ids (utak/Tabletop-v0, ...), registered without importing gymnasium: docs/env.md.
from utak.env import register_when_imported as _register_gym

_register_gym()

__all__ = [
    "ActionResult",
    "MemoryLimitError",
    "PlanError",
    "RetinalImpression",
    "Skeleton",
    "Tabletop",
    "World",
    "WorldError",
    "WorldObject",
    "__version__",
    "limits",
    "shape",
    "skeleton",
]
