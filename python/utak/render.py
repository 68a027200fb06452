"""Pictures of TABLETOP: the world, Utak, his retinal fields and what his retina sees.

:func:`render` draws one state: on the left the TABLE (the digital representation as shaded
squares, the Cartesian polygons outlined over them, Utak and his heading, and the 160
retinal fields of SPEC §3 drawn over the table); on the right the retina's graylevels as an
image (0 white to 7 black). :func:`render_transcript` replays a session transcript
(:mod:`utak.repl`) and returns one such frame per action, for an animated GIF.

Images are built from numpy arrays (one colour lookup over the whole TABLE); only the
polygons and the 160 field outlines are drawn one by one.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from utak import _core
from utak.repl import ACTIONS, Session, parse, script_lines, transcript_options
from utak.tabletop import Tabletop

EMPTY_RGB = (250, 250, 246)
VERGE_RGB = (92, 92, 100)
UTAK_RGB = (214, 40, 40)
FIELD_RGB = (40, 90, 200)
TEXT_RGB = (20, 20, 20)
# Object colours by letter: a fixed palette (deterministic pictures).
_PALETTE = [
    (230, 159, 0), (86, 180, 233), (0, 158, 115), (240, 228, 66), (0, 114, 178), (213, 94, 0),
    (204, 121, 167), (120, 94, 60), (150, 200, 90), (170, 130, 220), (90, 200, 190), (220, 110, 110),
]


def letter_rgb(letter: str) -> tuple[int, int, int]:
    """The picture colour of an object colour letter (``B``, the verge, is dark grey).

    Examples
    --------
    >>> letter_rgb("B"), letter_rgb("A")
    ((92, 92, 100), (230, 159, 0))
    """
    if letter == "B":
        return VERGE_RGB
    return _PALETTE[(ord(letter) - ord("A")) % len(_PALETTE)]


def _lookup() -> np.ndarray:
    lut = np.zeros((256, 3), dtype=np.uint8)
    lut[:] = EMPTY_RGB
    for c in range(ord("A"), ord("Z") + 1):
        r, g, b = letter_rgb(chr(c))
        # Squares are a light tint; the outline of the polygon is drawn in the full colour.
        lut[c] = (int(r + (255 - r) * 0.45), int(g + (255 - g) * 0.45), int(b + (255 - b) * 0.45))
    lut[ord("B")] = VERGE_RGB
    lut[ord("*")] = EMPTY_RGB
    return lut


_LUT = _lookup()


def _table_image(t: Tabletop, scale: int) -> Image.Image:
    rgb = _LUT[t.table[::-1]]
    ov = t.overlay
    if ov != ".":
        w, h = t.size
        i, j = t.utak_square
        rgb[h - 1 - j, i] = _LUT[ord(ov)]
    big = np.repeat(np.repeat(rgb, scale, axis=0), scale, axis=1)
    return Image.fromarray(big, "RGB")


def _retina_image(r: _core.RetinalImpression, scale: int) -> Image.Image:
    gray = (255 - r.grid.astype(np.int32) * 255 // 7).astype(np.uint8)[::-1]
    big = np.repeat(np.repeat(gray, scale, axis=0), scale, axis=1)
    im = Image.fromarray(big, "L").convert("RGB")
    d = ImageDraw.Draw(im)
    for dx, dy, size in r.fields.tolist():
        x0, y1 = (dx + 15) * scale, (32 - (dy + 15)) * scale
        d.rectangle((x0, y1 - size * scale, x0 + size * scale, y1), outline=FIELD_RGB)
    x0, y1 = 15 * scale, 17 * scale
    d.rectangle((x0, y1 - scale, x0 + scale, y1), outline=UTAK_RGB, width=2)
    return im


def render(t: Tabletop, scale: int = 12, fields: bool = True, caption: str | None = None) -> Image.Image:
    """A picture of one TABLETOP state and of Utak's retinal impression.

    Parameters
    ----------
    t : Tabletop
        The state to draw.
    scale : int
        Pixels per TABLE square (2 to 64).
    fields : bool
        Draw the 160 retinal fields over the TABLE.
    caption : str, optional
        A line of text under the picture (default: the world's name).

    Returns
    -------
    PIL.Image.Image
        RGB: the TABLE (north up) on the left, the retina's 32x32 graylevels on the right.

    Notes
    -----
    Squares of a digital representation are shaded in a light tint of their object's colour
    and the verge in dark grey; the current Cartesian polygons are outlined in full colour;
    Utak is a red dot with a line along his heading; the retinal window (32x32 squares
    centred so that Utak's square is the south-west of the central four fovea squares) is
    drawn in blue. The retina panel shows each field's graylevel on its squares.

    References
    ----------
    Rowat (1979), III.1.1 (the two representations), III.2.2 and figure I.3 (the retina).

    Examples
    --------
    >>> im = render(Tabletop(7), scale=4)
    >>> im.size
    (392, 208)
    """
    if not (isinstance(scale, int) and 2 <= scale <= 64):
        raise ValueError(f"scale {scale!r} must be an integer from 2 to 64")
    w, h = t.size
    table = _table_image(t, scale)
    d = ImageDraw.Draw(table)

    def px(x: float, y: float) -> tuple[float, float]:
        return (x * scale, (h - y) * scale)

    d.polygon([px(x, y) for x, y in t.core.verge()], outline=VERGE_RGB)
    for o in t.objects.values():
        d.polygon([px(x, y) for x, y in o.polygon.tolist()], outline=tuple(c // 2 for c in letter_rgb(o.colour)), width=2)
    ui, uj = t.utak_square
    r = t.retina()
    if fields:
        for dx, dy, size in r.fields.tolist():
            x0, y0 = px(ui + dx, uj + dy + size)
            d.rectangle((x0, y0, x0 + size * scale, y0 + size * scale), outline=FIELD_RGB)
    x, y = t.position
    cx, cy = px(x, y)
    rad = max(2.0, scale * 0.35)
    hx, hy = math.sin(t.heading), math.cos(t.heading)
    d.line((cx, cy, cx + hx * scale * 1.6, cy - hy * scale * 1.6), fill=UTAK_RGB, width=max(1, scale // 5))
    d.ellipse((cx - rad, cy - rad, cx + rad, cy + rad), fill=UTAK_RGB)

    rscale = max(2, (h * scale) // 32)
    retina = _retina_image(r, rscale)
    gap, text_h = scale * 2, 16
    out = Image.new("RGB", (table.width + gap + retina.width, max(table.height, retina.height) + text_h), (255, 255, 255))
    out.paste(table, (0, 0))
    out.paste(retina, (table.width + gap, 0))
    ImageDraw.Draw(out).text((2, max(table.height, retina.height) + 2), caption or t.world.name, fill=TEXT_RGB)
    return out


def render_transcript(text: str, scale: int = 8, fields: bool = True) -> list[Image.Image]:
    """Replay a session transcript (or script) and draw one frame per action.

    Parameters
    ----------
    text : str
        A transcript written by ``utak repl`` (its header names the world and options) or a
        plain script of commands (then world 7).
    scale : int
        Pixels per TABLE square.
    fields : bool
        Draw the retinal fields over the TABLE.

    Returns
    -------
    list of PIL.Image.Image
        The starting state, then one frame after each action or ``(WORLD n)`` (looks and
        malformed commands change nothing and make no frame).

    References
    ----------
    Rowat (1979), the session of figure III.14.

    Examples
    --------
    >>> frames = render_transcript("(HOLD)\\n(PUSHTO 2.0 N)\\n(THLOOK)\\n(SLIDE x N)", scale=2)
    >>> len(frames)
    3
    """
    o = transcript_options(text)
    s = Session(o["world"], mode=o["mode"], epsilon=o["epsilon"])
    frames = [render(s.tabletop, scale, fields, caption=f"start: {s.tabletop.world.name}")]
    for line in script_lines(text):
        out = s.execute(line)
        if out.startswith("> ERROR"):
            continue
        verb = parse(line).verb
        if verb in ACTIONS or verb == "WORLD":
            response = next((ln for ln in out.splitlines() if ln.startswith("> ")), "")
            frames.append(render(s.tabletop, scale, fields, caption=f"{line.strip()}  {response}"))
        if s.done:
            break
    return frames


def save_animation(frames: Sequence[Image.Image], path: str | Path, fps: float = 2.0) -> None:
    """Write frames as an animated GIF (looping), one frame per action.

    Parameters
    ----------
    frames : sequence of PIL.Image.Image
        From :func:`render_transcript`; frames of another size are resized to the first's.
    path : str or Path
        The GIF to write.
    fps : float
        Frames per second.

    References
    ----------
    Rowat (1979), the session of figure III.14.
    """
    if not frames:
        raise ValueError("no frames to save")
    if not (fps > 0 and math.isfinite(fps)):
        raise ValueError(f"fps {fps!r} must be a positive number")
    size = frames[0].size
    same = [f if f.size == size else f.resize(size) for f in frames]
    same[0].save(path, save_all=True, append_images=list(same[1:]), duration=int(1000 / fps), loop=0)
