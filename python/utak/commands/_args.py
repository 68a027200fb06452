"""Argument types the commands share, so the same option is read the same way everywhere."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable


def point(text: str) -> tuple[float, float]:
    """``X,Y`` with finite numbers (``--from -10,-10`` works: see ``utak.cli``)."""
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not X,Y (two numbers, e.g. 3.5,7)") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise argparse.ArgumentTypeError(f"{text!r}: X and Y must be finite numbers")
    return (x, y)


def integer(lo: int, hi: int) -> Callable[[str], int]:
    """An integer from ``lo`` to ``hi`` (a ``--scale``, a ``--k``): anything else is refused
    by argparse with the range in the message, never silently defaulted."""

    def read(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"{v} must be an integer from {lo} to {hi}")
        return v

    read.__name__ = "integer"
    return read


def positive(text: str) -> float:
    """A finite number > 0 (a ``--resolution``)."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"{text!r} must be a finite number > 0")
    return v


def noise(text: str | None) -> tuple[float, float] | None:
    """``--noise AMOUNT,DEGREES`` (randomised action effects) as ``(amount, radians)``; None
    stays None. A fault is a ValueError naming the option (reported by the CLI in one line)."""
    if text is None:
        return None
    try:
        a, d = (float(v) for v in text.split(","))
    except ValueError:
        raise ValueError(f"--noise {text!r}: expected AMOUNT,DEGREES such as 0.05,2") from None
    if not (math.isfinite(a) and math.isfinite(d)):
        raise ValueError(f"--noise {text!r}: AMOUNT and DEGREES must be finite numbers")
    return a, math.radians(d)
