"""Pictures of a run: the true table beside what Utak believes, coloured by confidence, with
the plan drawn on the belief.

>>> import numpy as np
>>> from utak.ppa.projection import Projection
>>> occ = np.zeros((8, 10), bool); occ[0, :] = True
>>> conf = np.linspace(0, 1, 80, dtype=np.float32).reshape(8, 10)
>>> belief_image(Projection(occ, conf, (0, 0), (4.5, 4.5), {}), scale=4).size
(40, 32)
"""

from __future__ import annotations

from typing import Any

import numpy as np
from PIL import Image, ImageDraw

from utak.ppa.projection import Projection

UNKNOWN = np.array([200, 200, 200], float)
FREE = np.array([255, 255, 255], float)
OCCUPIED = np.array([40, 60, 120], float)
ROUTE = (220, 30, 30)
REGION = (20, 160, 60)


def belief_image(p: Projection, scale: int = 8, plan: Any = None) -> Image.Image:
    """The belief over the projection's grid: occupied squares dark blue, free squares white,
    each faded to grey as the confidence in it falls; Utak red; the plan's route and goal
    region drawn over it."""
    c = np.clip(p.confidence.astype(float), 0, 1)[..., None]
    colour = np.where(p.occupied[..., None], OCCUPIED, FREE)
    rgb = (UNKNOWN * (1 - c) + colour * c).astype(np.uint8)[::-1]
    big = np.repeat(np.repeat(rgb, scale, axis=0), scale, axis=1)
    im = Image.fromarray(big, "RGB")
    d = ImageDraw.Draw(im)
    h = p.size[1]

    def px(x: float, y: float) -> tuple[float, float]:
        return x * scale, (h - y) * scale

    if plan is not None and getattr(plan, "route", None) is not None:
        pts = [px(x - p.origin[0], y - p.origin[1]) for x, y in plan.route]
        if len(pts) > 1:
            d.line(pts, fill=ROUTE, width=2)
    if plan is not None and getattr(plan, "region", None) is not None:
        d.polygon([px(x, y) for x, y in plan.region], outline=REGION, width=2)
    ux, uy = px(*p.utak)
    r = max(scale // 2, 2)
    d.ellipse((ux - r, uy - r, ux + r, uy + r), fill=ROUTE)
    return im


def belief_keys() -> list[tuple[str, list[Any]]]:
    """The key of a run picture: the truth panel's colours, then the belief's."""
    from utak.render import EMPTY_RGB, RULE_RGB, UTAK_RGB, VERGE_RGB, Key, letter_rgb, shade, tint

    # Drawn as belief_image draws a square believed occupied with confidence 0.5.
    unsure = (UNKNOWN * 0.5 + OCCUPIED * 0.5).astype(np.uint8)
    truth = [
        Key("free", EMPTY_RGB, "fill", RULE_RGB),
        Key("verge", VERGE_RGB),
        Key("an object (each its colour)", tint(letter_rgb("A")), "fill", shade(letter_rgb("A"))),
        Key("Utak", UTAK_RGB, "utak"),
    ]
    belief = [
        Key("occupied", _rgb(OCCUPIED)),
        Key("free", _rgb(FREE), "fill", RULE_RGB),
        Key("unknown (no confidence)", _rgb(UNKNOWN)),
        Key("occupied, half sure", _rgb(unsure)),
        Key("Utak", ROUTE, "dot"),
        Key("planned route", ROUTE, "line"),
        Key("goal region", REGION, "outline"),
    ]
    return [("truth", truth), ("belief", belief)]


def _rgb(a: np.ndarray) -> tuple[int, int, int]:
    r, g, b = (int(v) for v in a)
    return (r, g, b)


def side_by_side(truth: Image.Image, belief: Image.Image, caption: str, legend: bool = True) -> Image.Image:
    """Two pictures on one canvas, truth on the left and belief on the right, with a title
    under each, the key (:func:`belief_keys`; ``legend``) and ``caption`` wrapped under them.

    >>> t, b = Image.new("RGB", (60, 40), "white"), Image.new("RGB", (50, 50), "white")
    >>> side_by_side(t, b, "cycle 1: " + "word " * 40, legend=False).width
    122
    """
    from utak.render import figure

    w = truth.width + belief.width + 12
    pic = Image.new("RGB", (w, max(truth.height, belief.height)), (255, 255, 255))
    pic.paste(truth, (0, 0))
    pic.paste(belief, (truth.width + 12, 0))
    if not legend:
        return figure(pic, caption=caption)
    titles = [(0, truth.width, "truth: the table"), (truth.width + 12, w, "belief: Utak's world model")]
    return figure(pic, belief_keys(), caption, titles)
