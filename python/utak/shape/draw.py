"""Pictures of SHAPE: the screen, its skeleton, routes and tightened paths (Pillow).

The screen is drawn as one colour lookup over its label array (obstacles tinted per object,
the verge dark, skeletal cells light blue); the polygons, the laid ropes and the tightened
routes are drawn over it as lines. North is up.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from PIL import Image, ImageDraw

from utak.shape.pathfind import Route
from utak.shape.screen import Screen

FREE_RGB = (250, 250, 246)
VERGE_RGB = (92, 92, 100)
SKELETON_RGB = (150, 200, 240)
ROUTE_RGB = [(214, 40, 40), (0, 140, 70), (150, 60, 200), (230, 140, 0), (0, 110, 190)]
OUTLINE_RGB = (60, 60, 60)
MARK_RGB = (0, 0, 0)
_PALETTE = [(230, 159, 0), (86, 180, 233), (0, 158, 115), (240, 228, 66), (0, 114, 178), (213, 94, 0), (204, 121, 167)]


def picture(
    screen: Screen,
    routes: Sequence[Route] = (),
    scale: int | None = None,
    start: tuple[float, float] | None = None,
    goal: tuple[float, float] | None = None,
    legend: bool = True,
    caption: str | None = None,
) -> Image.Image:
    """Draw the screen, its skeleton and the routes (best first, in the first colour).

    Parameters
    ----------
    screen : Screen
    routes : sequence of Route, optional
    scale : int, optional
        Pixels per cell; by default about 800 pixels across.
    start, goal : (float, float), optional
        Marked with a dot and a ring.
    legend : bool
        Add the key strip under the picture: the routes' colours (with their lengths), the
        rope as laid, the start and goal markers, the skeleton, the obstacles.
    caption : str, optional
        Text under the key, wrapped to the figure's width.

    Returns
    -------
    PIL.Image.Image
        The screen (north up) at the top left, ``scale`` pixels per cell; then the key.

    References
    ----------
    Rowat (1979), figures V.11 and V.12.

    Examples
    --------
    >>> scr = Screen.from_polygons({"a": [(3, 3), (6, 3), (6, 6), (3, 6)]}, (0, 0, 10, 10))
    >>> picture(scr, scale=4, legend=False).size
    (40, 40)
    >>> picture(scr, scale=4).height > 40    # the key strip
    True
    """
    w, h = screen.size
    s = int(scale) if scale else max(1, 800 // max(w, h))
    from utak.render import check_picture

    check_picture("a picture of the screen", w * s, h * s)
    sets = screen.label_sets
    lut = np.zeros((len(sets), 3), dtype=np.uint8)
    lut[0] = FREE_RGB
    for k, names in enumerate(sets[1:], start=1):
        if "verge" in names:
            lut[k] = VERGE_RGB
        else:
            r, g, b = _PALETTE[screen.names.index(names[0]) % len(_PALETTE)]
            lut[k] = _tint((r, g, b))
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
        d.line(ring, fill=OUTLINE_RGB, width=max(1, s // 4))
    for k, route in reversed(list(enumerate(routes))):
        colour = ROUTE_RGB[k % len(ROUTE_RGB)]
        d.line(px(route.laid), fill=laid_rgb(colour), width=max(1, s // 3))
        d.line(px(route.points), fill=colour, width=max(2, s // 2 + (2 if k == 0 else 0)))
    for p, filled in ((start, True), (goal, False)):
        if p is not None:
            (x, y), = px(np.array([p], dtype=float))
            rad = max(3, s)
            d.ellipse((x - rad, y - rad, x + rad, y + rad), fill=MARK_RGB if filled else None, outline=MARK_RGB, width=2)
    if not legend:
        return im
    from utak.render import figure

    return figure(im, keys(screen, routes, start, goal), caption)


def laid_rgb(colour: tuple[int, int, int]) -> tuple[int, int, int]:
    """The paler colour of a route's rope as laid on the skeleton, before tightening."""
    r, g, b = colour
    return (int(r * 0.5 + 127), int(g * 0.5 + 127), int(b * 0.5 + 127))


def keys(
    screen: Screen,
    routes: Sequence[Route] = (),
    start: tuple[float, float] | None = None,
    goal: tuple[float, float] | None = None,
    most: int = 8,
) -> list[tuple[str, list[Any]]]:
    """The key of :func:`picture`: routes, markers, then the screen's colours."""
    from utak.render import Key

    route_keys = [
        Key(f"route {k + 1}{' (best)' if k == 0 and len(routes) > 1 else ''}: length {r.length:.2f}", ROUTE_RGB[k % len(ROUTE_RGB)], "line")
        for k, r in enumerate(routes)
    ]
    if routes:
        route_keys.append(Key("rope as laid on the skeleton (paler)", laid_rgb(ROUTE_RGB[0]), "line"))
    marks = []
    if start is not None:
        marks.append(Key("start", MARK_RGB, "dot"))
    if goal is not None:
        marks.append(Key("goal", MARK_RGB, "ring"))
    names = [n for n in screen._args[0]]
    obstacles = [Key("free", FREE_RGB, "fill", (200, 200, 200)), Key("skeleton", SKELETON_RGB), Key("verge", VERGE_RGB)]
    if len(names) <= most:
        obstacles += [Key(n, _tint(_PALETTE[screen.names.index(n) % len(_PALETTE)]), "fill", OUTLINE_RGB) for n in names if n in screen.names]
    elif names:
        obstacles.append(Key(f"{len(names)} obstacles, each its tint", _tint(_PALETTE[0]), "fill", OUTLINE_RGB))
    return [g for g in (("routes", route_keys), ("", marks + obstacles)) if g[1]]


def _tint(rgb: tuple[int, int, int]) -> tuple[int, int, int]:
    r, g, b = rgb
    return (int(r + (255 - r) * 0.45), int(g + (255 - g) * 0.45), int(b + (255 - b) * 0.45))
