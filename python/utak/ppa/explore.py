"""Gathering evidence (the default task of IV.2): a seeded exploring walk.

Each step Utak perceives, then draws a few slides at random and takes the one whose end lies
nearest the most squares not yet seen (so the walk spreads instead of circling); a slide that
hits something is answered by perceiving again, as every slide is.

Example
-------
>>> import utak
>>> from utak.ppa import TabletopBody, WorldModel, wander
>>> wm = WorldModel()
>>> results = wander(TabletopBody(utak.Tabletop(0)), wm, actions=5, seed=1)
>>> len(results), len(wm.perceptions)
(5, 6)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from utak.ppa.body import check_body
from utak.ppa.world_model import WorldModel

REACH = 8  # squares around a slide's end counted as what it would reveal


def wander(body: Any, model: WorldModel, actions: int = 300, seed: int = 0, *, choices: int = 6, progress: bool = False) -> list[Any]:
    """Walk ``actions`` slides, perceiving before each and after the last; returns the
    action answers. Deterministic for a seed."""
    check_body(body)
    if not (isinstance(actions, int) and actions >= 0):
        raise ValueError(f"actions {actions!r}: expected a whole number >= 0")
    rng = np.random.default_rng(seed)
    out: list[Any] = []
    steps: Any = range(actions)
    if progress:
        from tqdm import tqdm  # type: ignore[import-untyped]

        steps = tqdm(steps, desc="wander", unit="action")
    seen = body.retina()
    model.perceive(seen.levels, seen.fields, body.tactile())
    for _ in steps:
        g = model.grids()
        unseen = (~g.seen).astype(np.int64)
        integral = np.pad(unseen, ((1, 0), (1, 0))).cumsum(0).cumsum(1)
        x, y = model.believed_position
        best: tuple[float, float, float] | None = None
        for _k in range(choices):
            d = float(rng.uniform(1.5, 10.0))
            t = float(rng.uniform(0.0, 2 * math.pi))
            ex, ey = x + d * math.sin(t), y + d * math.cos(t)
            i, j = int(math.floor(ex)) - g.rect[0], int(math.floor(ey)) - g.rect[1]
            h, w = unseen.shape
            a0, a1 = min(max(i - REACH, 0), w), min(max(i + REACH + 1, 0), w)
            b0, b1 = min(max(j - REACH, 0), h), min(max(j + REACH + 1, 0), h)
            score = float(integral[b1, a1] - integral[b0, a1] - integral[b1, a0] + integral[b0, a0]) + float(rng.uniform(0, 1))
            if best is None or score > best[0]:
                best = (score, d, t)
        assert best is not None
        r = body.slide(best[1], best[2])
        model.acted(r)
        out.append(r)
        seen = body.retina()
        model.perceive(seen.levels, seen.fields, body.tactile())
    return out
