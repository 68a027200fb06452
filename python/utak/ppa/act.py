"""ACT (IV.3): the next action from the plan, its size growing with the confidence in the world
model along it.

A slide along the plan's first leg goes as far as the squares it crosses (and their
neighbours) are believed free with confidence at least :data:`~utak.ppa.goals.CONFIDENT`, at
least :data:`MIN_STEP` and at most :data:`MAX_STEP`: near Utak, where the fovea's fine fields
have looked, he strides; into what he has only glimpsed, he edges and looks again.

>>> import numpy as np
>>> from utak.ppa.projection import Projection
>>> conf = np.ones((10, 20), np.float32); conf[:, 12:] = 0.3
>>> p = Projection(np.zeros((10, 20), bool), conf, (0, 0), (2.5, 5.5), {})
>>> round(confident_reach(p, (2.5, 5.5), np.pi / 2, 15.0), 2)
8.75
"""

from __future__ import annotations

import math

import numpy as np

from utak.ppa.goals import CONFIDENT
from utak.ppa.projection import Projection

MIN_STEP = 1.0
MAX_STEP = 16.0
#: Spacing of the samples along a leg.
SAMPLE = 0.25


def heading(a: tuple[float, float], b: tuple[float, float]) -> float:
    """The direction from ``a`` to ``b``, radians clockwise from north."""
    return math.atan2(b[0] - a[0], b[1] - a[1])


def confident_reach(p: Projection, start: tuple[float, float], direction: float, length: float) -> float:
    """How far along ``direction`` from ``start`` (grid coordinates) the squares within half a
    square of the line stay believed free with confidence (at most ``length``)."""
    n = max(int(length / SAMPLE), 1)
    t = np.linspace(0.0, length, n + 1)[1:]
    x = start[0] + t * math.sin(direction)
    y = start[1] + t * math.cos(direction)
    w, h = p.size
    ok = np.ones(t.size, bool)
    for dx in (-0.5, 0.0, 0.5):
        for dy in (-0.5, 0.0, 0.5):
            i = np.floor(x + dx).astype(int)
            j = np.floor(y + dy).astype(int)
            inside = (i >= 0) & (j >= 0) & (i < w) & (j < h)
            ic, jc = np.clip(i, 0, w - 1), np.clip(j, 0, h - 1)
            ok &= inside & (p.confidence[jc, ic] >= CONFIDENT)
    bad = np.flatnonzero(~ok)
    return float(length if bad.size == 0 else (t[bad[0]] - SAMPLE if bad[0] > 0 else 0.0))


def step_size(p: Projection, start: tuple[float, float], direction: float, length: float) -> float:
    """The slide ACT takes along a leg of ``length``: the confident reach, clamped."""
    reach = confident_reach(p, start, direction, min(length, MAX_STEP))
    return float(min(length, MAX_STEP, max(reach, MIN_STEP)))
