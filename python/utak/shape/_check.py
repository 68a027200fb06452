"""Input checks shared by the SHAPE front: clear exceptions naming the fault."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import numpy.typing as npt


def points(value: Any, what: str, min_len: int = 1) -> npt.NDArray[np.float64]:
    """``value`` as a C-contiguous (n, 2) float64 array of finite numbers."""
    try:
        arr = np.ascontiguousarray(np.asarray(value, dtype=np.float64))
    except (TypeError, ValueError) as e:
        raise ValueError(f"{what}: expected (n, 2) numbers, got {value!r}") from e
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{what}: expected an (n, 2) array of points, got shape {arr.shape}")
    if len(arr) < min_len:
        raise ValueError(f"{what}: needs at least {min_len} points, got {len(arr)}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{what}: coordinates must be finite numbers")
    return arr


def point(value: Any, what: str) -> tuple[float, float]:
    """``value`` as an (x, y) pair of finite floats."""
    try:
        x, y = (float(v) for v in value)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{what}: expected a point (x, y), got {value!r}") from e
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ValueError(f"{what}: ({x}, {y}) must be finite numbers")
    return (x, y)


def positive(value: Any, what: str) -> float:
    """``value`` as a finite positive float."""
    try:
        v = float(value)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{what}: expected a number, got {value!r}") from e
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{what}: {v} must be a finite positive number")
    return v
