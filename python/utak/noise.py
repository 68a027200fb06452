"""Randomised action effects (the thesis's research problem 1(d)).

:class:`MotionNoise` perturbs each motion before TABLETOP carries it out: the amount of a slide,
push or turn by a factor ``1 + amount * N(0, 1)``, the direction of a slide or push by
``direction * N(0, 1)`` radians (one seeded generator, so a run replays exactly). The answer
Utak gets speaks of what he *commanded*: :class:`Commanded` carries the commanded amount and
direction, ``achieved`` in the commanded scale (the true achieved amount over the factor, so an
unobstructed motion answers ``achieved == intended``), and the response; ``actual`` keeps the
simulator's own answer for judges and tests.

>>> import utak
>>> t = utak.Tabletop(0, noise=(0.05, 0.035), seed=3)
>>> r = t.slide(10.0, "N")
>>> r.response, r.intended, r.achieved, r.direction
('OK', 10.0, 10.0, 0.0)
>>> abs(r.actual.achieved - 10.0) > 0
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

COMPASS = {"N": 0, "NE": 1, "E": 2, "SE": 3, "S": 4, "SW": 5, "W": 6, "NW": 7}


@dataclass(frozen=True)
class Commanded:
    """An action's answer as Utak knows it (see the module docs)."""

    action: str
    intended: float
    achieved: float
    direction: float
    response: str
    object: str | None
    actual: Any


class MotionNoise:
    """Seeded perturbation of motions: ``amount`` (a fraction) and ``direction`` (radians),
    each the standard deviation of a normal draw."""

    def __init__(self, amount: float, direction: float, seed: int = 0) -> None:
        for name, v in (("amount", amount), ("direction", direction)):
            if not (isinstance(v, (int, float)) and math.isfinite(v) and 0 <= v < 1):
                raise ValueError(f"noise: {name} {v!r} must be a number in [0, 1)")
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"seed: {seed!r} must be a non-negative integer")
        self.amount, self.direction, self.seed = float(amount), float(direction), int(seed)
        self.rng = np.random.default_rng(self.seed)

    def draw(self) -> tuple[float, float]:
        """``(factor, turn)`` for the next motion; the factor stays positive."""
        a, b = self.rng.standard_normal(2)
        return max(1.0 + self.amount * float(a), 0.05), self.direction * float(b)

    def motion(self, do: Any, verb: str, distance: float, direction: Any) -> Commanded:
        """Carry out ``do(distance', direction')`` perturbed; answer in commanded terms."""
        t = radians(direction)
        f, dt = self.draw()
        r = do(distance * f, t + dt)
        return Commanded(verb, float(distance), r.achieved / f, t, r.response, r.object, r)

    def turn(self, do: Any, radians_: float) -> Commanded:
        """Carry out a perturbed turn; answer in commanded terms."""
        f, _ = self.draw()
        r = do(radians_ * f)
        return Commanded("turn", float(radians_), r.achieved / f, r.direction, r.response, r.object, r)


def radians(direction: Any) -> float:
    """A direction in radians (clockwise from north) from radians or a compass word."""
    if isinstance(direction, str):
        w = direction.strip().upper()
        if w not in COMPASS:
            raise ValueError(f"direction {direction!r}: expected radians or one of {' '.join(COMPASS)}")
        return COMPASS[w] * math.pi / 4
    return float(direction)
