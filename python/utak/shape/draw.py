"""Pictures of SHAPE: the screen, its skeleton, routes and tightened paths (Pillow).

The screen is drawn as one colour lookup over its label array (obstacles tinted per object,
the verge dark, skeletal cells light blue); the polygons, the laid ropes and the tightened
routes are drawn over it as lines. North is up.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from PIL import Image, ImageDraw

from utak.shape.pathfind import Route
from utak.shape.screen import Screen

FREE_RGB = (250, 250, 246)
VERGE_RGB = (92, 92, 100)
SKELETON_RGB = (150, 200, 240)
ROUTE_RGB = [(214, 40, 40), (0, 140, 70), (150, 60, 200), (230, 140, 0), (0, 110, 190)]
_PALETTE = [(230, 159, 0), (86, 180, 233), (0, 158, 115), (240, 228, 66), (0, 114, 178), (213, 94, 0), (204, 121, 167)]


def picture(screen: Screen, routes: Sequence[Route] = (), scale: int | None = None, start: tuple[float, float] | None = None, goal: tuple[float, float] | None = None) -> Image.Image:
    """Draw the screen, its skeleton and the routes (best first, in the first colour).

    Parameters
    ----------
    screen : Screen
    routes : sequence of Route, optional
    scale : int, optional
        Pixels per cell; by default about 800 pixels across.
    start, goal : (float, float), optional
        Marked with a dot and a ring.

    Returns
    -------
    PIL.Image.Image

    References
    ----------
    Rowat (1979), figures V.11 and V.12.

    Examples
    --------
    >>> scr = Screen.from_polygons({"a": [(3, 3), (6, 3), (6, 6), (3, 6)]}, (0, 0, 10, 10))
    >>> picture(scr, scale=4).size
    (40, 40)
    """
    w, h = screen.size
    s = int(scale) if scale else max(1, 800 // max(w, h))
    sets = screen.label_sets
    lut = np.zeros((len(sets), 3), dtype=np.uint8)
    lut[0] = FREE_RGB
    for k, names in enumerate(sets[1:], start=1):
        if "verge" in names:
            lut[k] = VERGE_RGB
        else:
            r, g, b = _PALETTE[screen.names.index(names[0]) % len(_PALETTE)]
            lut[k] = (int(r + (255 - r) * 0.45), int(g + (255 - g) * 0.45), int(b + (255 - b) * 0.45))
    rgb = lut[screen.labels]
    rgb[screen.skeleton] = SKELETON_RGB
    big = np.repeat(np.repeat(rgb[::-1], s, axis=0), s, axis=1)
    im = Image.fromarray(np.ascontiguousarray(big), "RGB")
    d = ImageDraw.Draw(im)

    def px(points: np.ndarray) -> list[tuple[float, float]]:
        sc = screen.to_screen(points)
        return [(float(x) * s, float(h - y) * s) for x, y in sc]

    for name, poly in screen._args[0].items():
        ring = px(np.vstack([poly, poly[:1]]))
        d.line(ring, fill=(60, 60, 60), width=max(1, s // 4))
    for k, route in reversed(list(enumerate(routes))):
        colour = ROUTE_RGB[k % len(ROUTE_RGB)]
        d.line(px(route.laid), fill=tuple(int(c * 0.5 + 127) for c in colour), width=max(1, s // 3))
        d.line(px(route.points), fill=colour, width=max(2, s // 2 + (2 if k == 0 else 0)))
    for p, filled in ((start, True), (goal, False)):
        if p is not None:
            (x, y), = px(np.array([p], dtype=float))
            rad = max(3, s)
            d.ellipse((x - rad, y - rad, x + rad, y + rad), fill=(0, 0, 0) if filled else None, outline=(0, 0, 0), width=2)
    return im
