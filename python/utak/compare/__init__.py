"""Comparisons with the systems the thesis measured itself against (II.4, V.1, A.3).

See ``docs/compare.md``.
"""

from utak.compare import howden as howden
from utak.compare import pathfinders as pathfinders
from utak.compare.funt import FuntRotation, exact_rotation, funt_rotate, funt_sequence

__all__ = ["FuntRotation", "exact_rotation", "funt_rotate", "funt_sequence"]
