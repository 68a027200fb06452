"""Pictures of TABLETOP: the world, Utak, his retinal fields and what his retina sees.

:func:`render` draws one state: on the left the TABLE (the digital representation as shaded
squares, the Cartesian polygons outlined over them, Utak and his heading, and the 160
retinal fields of SPEC §3 drawn over the table); on the right the retina's graylevels as an
image (0 white to 7 black). :func:`render_transcript` replays a session transcript
(:mod:`utak.repl`) and returns one such frame per action, for an animated GIF.

Images are built from numpy arrays (one colour lookup over the whole TABLE); only the
polygons and the 160 field outlines are drawn one by one.

Every figure the package draws (these, the route pictures of :mod:`utak.shape.draw`, the
object-moving frames of :meth:`utak.shape.MovePlan.frames`, the PPA run pictures of
:mod:`utak.ppa.picture`, the skeleton comparison of :mod:`utak.skel.compare`) is composed by
:func:`figure`: the picture at the top left, a title under each panel, a key strip (a swatch
drawn as the thing is drawn, and a short label, for each colour and mark) and the caption,
wrapped to the width of the figure, at the bottom.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from utak import _core, limits
from utak.repl import ACTIONS, Session, parse, script_lines
from utak.tabletop import Tabletop

EMPTY_RGB = (250, 250, 246)
VERGE_RGB = (92, 92, 100)
UTAK_RGB = (214, 40, 40)
# Outlines of the retinal fields by field size (SPEC section 3): the fovea's 1x1 fields, the
# intermediate ring's 2x2 and the peripheral ring's 4x4.
RING_RGB = {1: (200, 0, 120), 2: (40, 90, 200), 4: (0, 150, 190)}
FIELD_RGB = RING_RGB[2]
TEXT_RGB = (20, 20, 20)
RULE_RGB = (205, 205, 205)
# Object colours by letter: a fixed palette (deterministic pictures).
_PALETTE = [
    (230, 159, 0), (86, 180, 233), (0, 158, 115), (240, 228, 66), (0, 114, 178), (213, 94, 0),
    (204, 121, 167), (120, 94, 60), (150, 200, 90), (170, 130, 220), (90, 200, 190), (220, 110, 110),
]


#: Bytes per pixel while a picture is drawn (the numpy RGB image, its PIL copy, the
#: composed figure and the GIF's palette frame), rounded up.
BYTES_PER_PIXEL = 16


def check_picture(what: str, width: int, height: int, frames: int = 1) -> None:
    """Refuse (:class:`utak.MemoryLimitError`) a picture too large for the memory limit
    before any pixel is allocated (a 16384 x 4096 world at scale 12 would need 27 GiB).

    Examples
    --------
    >>> check_picture("a small picture", 100, 100)
    """
    limits.check(f"{what} of {width} x {height} pixels", float(width) * height * frames * BYTES_PER_PIXEL)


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


# -- figures: fonts, keys, captions ---------------------------------------------------------
RGB = tuple[int, int, int]
KINDS = ("fill", "outline", "line", "dot", "ring", "utak", "ramp")


@dataclass(frozen=True)
class Key:
    """One entry of a figure's key: a swatch drawn in ``colour`` and a short label.

    ``kind`` draws the swatch the way the thing is drawn in the picture: ``fill`` (a square of
    the colour, outlined in ``edge`` if given), ``outline`` (a square's outline), ``line`` (a
    thick line), ``dot`` (a filled disc), ``ring`` (a circle's outline), ``utak`` (a disc with
    a heading line) or ``ramp`` (a row of boxes of the ``ramp`` colours, e.g. graylevels).

    Examples
    --------
    >>> Key("verge", VERGE_RGB).kind
    'fill'
    """

    label: str
    colour: RGB = (0, 0, 0)
    kind: str = "fill"
    edge: RGB | None = None
    ramp: tuple[RGB, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"key {self.label!r}: kind {self.kind!r} is not one of {', '.join(KINDS)}")


KeyGroups = Sequence[tuple[str, Sequence[Key]]]


@functools.lru_cache(maxsize=32)
def font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """Pillow's default font at ``size`` pixels (Aileron, through FreeType); without FreeType
    the built-in bitmap font, which :func:`draw_text` scales up to about ``size``."""
    try:
        return ImageFont.load_default(size=size)
    except (ImportError, OSError, TypeError):  # no FreeType, or a Pillow older than 10.1
        return ImageFont.load_default()


def _bitmap_factor(size: int) -> int:
    return max(1, round(size / 11))


def text_width(text: str, size: int) -> int:
    """Width in pixels of ``text`` drawn by :func:`draw_text` at ``size``."""
    f = font(size)
    if isinstance(f, ImageFont.FreeTypeFont):
        return math.ceil(f.getlength(text))
    return math.ceil(f.getlength(text)) * _bitmap_factor(size)


def line_height(size: int) -> int:
    """Height in pixels of one line of text at ``size`` (ascent plus descent)."""
    f = font(size)
    if isinstance(f, ImageFont.FreeTypeFont):
        ascent, descent = f.getmetrics()
        return int(ascent + descent)
    return (int(f.getbbox("Ag")[3]) + 2) * _bitmap_factor(size)


def draw_text(im: Image.Image, xy: tuple[int, int], text: str, size: int, fill: RGB = TEXT_RGB) -> None:
    """Draw one line of ``text`` with its top left at ``xy``."""
    f = font(size)
    if isinstance(f, ImageFont.FreeTypeFont):
        ImageDraw.Draw(im).text(xy, text, font=f, fill=fill)
        return
    k = _bitmap_factor(size)
    w, h = max(1, math.ceil(f.getlength(text))), line_height(size) // k
    mask = Image.new("L", (w, h), 0)
    ImageDraw.Draw(mask).text((0, 0), text, font=f, fill=255)
    if k > 1:
        mask = mask.resize((w * k, h * k), Image.Resampling.NEAREST)
    im.paste(fill, (xy[0], xy[1], xy[0] + mask.width, xy[1] + mask.height), mask)


def wrap(text: str, width: int, size: int) -> list[str]:
    """``text`` broken into lines no wider than ``width`` pixels at ``size``: at spaces, and
    inside a word only where the word alone is too wide; newlines are kept.

    Examples
    --------
    >>> lines = wrap("(PUSHTO 2.0 N) OK and a long tail of words", 120, 14)
    >>> len(lines) > 1 and " ".join(lines) == "(PUSHTO 2.0 N) OK and a long tail of words"
    True
    """
    width = max(width, 1)
    out: list[str] = []
    for para in text.split("\n"):
        line = ""
        for word in para.split(" "):
            trial = f"{line} {word}" if line else word
            if text_width(trial, size) <= width:
                line = trial
                continue
            if line:
                out.append(line)
            line = ""
            while text_width(word, size) > width and len(word) > 1:
                n = len(word) - 1
                while n > 1 and text_width(word[:n], size) > width:
                    n -= 1
                out.append(word[:n])
                word = word[n:]
            line = word
        out.append(line)
    return out


def text_size_for(width: int) -> int:
    """The key's font size for a picture ``width`` pixels wide: 12 to 18 pixels."""
    return max(12, min(18, round(width / 55)))


def _swatch_size(k: Key, size: int) -> tuple[int, int]:
    if k.kind == "ramp":
        return (len(k.ramp) * max(8, size * 3 // 4), size)
    if k.kind == "line":
        return (2 * size, size)
    return (size, size)


def _draw_swatch(d: ImageDraw.ImageDraw, k: Key, x: int, y: int, size: int) -> None:
    w, h = _swatch_size(k, size)
    if k.kind == "fill":
        d.rectangle((x, y, x + w - 1, y + h - 1), fill=k.colour, outline=k.edge)
    elif k.kind == "outline":
        d.rectangle((x, y, x + w - 1, y + h - 1), outline=k.colour, width=2)
    elif k.kind == "line":
        lw = max(3, size // 4)
        d.rectangle((x, y + (h - lw) // 2, x + w - 1, y + (h - lw) // 2 + lw - 1), fill=k.colour)
    elif k.kind == "dot":
        d.ellipse((x + 1, y + 1, x + w - 2, y + h - 2), fill=k.colour)
    elif k.kind == "ring":
        d.ellipse((x + 1, y + 1, x + w - 2, y + h - 2), outline=k.colour, width=2)
    elif k.kind == "utak":
        r = max(3, size // 4)
        cx, cy = x + w // 2, y + h - r - 1
        d.line((cx, cy, cx, y), fill=k.colour, width=max(2, size // 6))
        d.ellipse((cx - r, cy - r, cx + r, cy + r), fill=k.colour)
    else:  # ramp
        cell = max(8, size * 3 // 4)
        for n, c in enumerate(k.ramp):
            d.rectangle((x + n * cell, y, x + (n + 1) * cell - 1, y + h - 1), fill=c)
        d.rectangle((x, y, x + w - 1, y + h - 1), outline=k.edge or (120, 120, 120))


def _key_layout(groups: KeyGroups, width: int, size: int) -> tuple[list[tuple[int, int, str | Key]], int, int]:
    """Flow the key's entries into rows no wider than ``width`` (each group on new rows, its
    title first): the items with their positions, the width needed and the height."""
    margin, pad, gap = size // 2 + 2, size // 2, size + size // 4
    row_h = line_height(size) + size // 3
    items: list[tuple[int, int, str | Key]] = []
    y, need = margin // 2, 0
    for title, keys in groups:
        if not keys and not title:
            continue
        x = margin
        if title:
            items.append((x, y, f"{title}:"))
            x += text_width(f"{title}:", size) + pad
        indent = x if x < width // 3 else margin + size
        for k in keys:
            ew = _swatch_size(k, size)[0] + pad + text_width(k.label, size)
            if x > indent and x + ew > width - margin:
                y += row_h
                x = indent
            items.append((x, y, k))
            x += ew
            need = max(need, x + margin)
            x += gap
        need = max(need, x - gap + margin)
        y += row_h
    return items, max(width, need), (y + margin // 2 if items else 0)


def key_strip(groups: KeyGroups, width: int, size: int | None = None) -> Image.Image:
    """The key as an image at least ``width`` wide (wider only if one entry needs it).

    Examples
    --------
    >>> im = key_strip([("TABLE", [Key("verge", VERGE_RGB), Key("Utak", UTAK_RGB, "utak")])], 300)
    >>> im.width, im.height > 12, VERGE_RGB in {c for _, c in im.getcolors(1 << 16)}
    (300, True, True)
    """
    size = size or text_size_for(width)
    items, w, h = _key_layout(groups, width, size)
    im = Image.new("RGB", (w, max(h, 1)), (255, 255, 255))
    d = ImageDraw.Draw(im)
    th = line_height(size)
    for x, y, item in items:
        if isinstance(item, str):
            draw_text(im, (x, y), item, size)
            continue
        sw, sh = _swatch_size(item, size)
        sy = y + (th - sh) // 2
        _draw_swatch(d, item, x, sy, size)
        draw_text(im, (x + sw + size // 2, y), item.label, size)
    return im


def figure(
    picture: Image.Image,
    keys: KeyGroups = (),
    caption: str | None = None,
    titles: Sequence[tuple[int, int, str]] = (),
    size: int | None = None,
) -> Image.Image:
    """Compose a figure: ``picture`` at the top left, under it each panel's title
    (``titles``: ``(x0, x1, text)``, centred between x0 and x1), then the key strip (``keys``:
    groups ``(title, [Key, ...])``), then ``caption`` wrapped to the figure's width.

    The figure is as wide as the picture, or wider where one key entry needs it; nothing of
    the text is cut off.

    Examples
    --------
    >>> pic = Image.new("RGB", (200, 100), VERGE_RGB)
    >>> fig = figure(pic, [("", [Key("verge", VERGE_RGB)])], caption="a caption " * 12)
    >>> fig.width, fig.height > 100 + 3 * line_height(text_size_for(200) + 2)
    (200, True)
    """
    size = size or text_size_for(picture.width)
    csize = size + 2
    margin = size // 2 + 2
    strip = key_strip(keys, picture.width, size) if keys else None
    w = max(picture.width, strip.width if strip else 0)
    lh, clh = line_height(size), line_height(csize)
    title_lines = [(x0, x1, wrap(text, max(x1 - x0 - 4, 20), size)) for x0, x1, text in titles]
    title_h = (max(len(t[2]) for t in title_lines) * lh + size // 2) if title_lines else 0
    cap = wrap(caption, w - 2 * margin, csize) if caption else []
    cap_h = (len(cap) * clh + size // 2) if cap else 0
    key_top = picture.height + title_h
    h = key_top + (strip.height if strip else 0) + cap_h + 2
    out = Image.new("RGB", (w, h), (255, 255, 255))
    out.paste(picture, (0, 0))
    for x0, x1, lines in title_lines:
        for n, line in enumerate(lines):
            tx = x0 + max(0, (x1 - x0 - text_width(line, size)) // 2)
            draw_text(out, (tx, picture.height + size // 4 + n * lh), line, size)
    d = ImageDraw.Draw(out)
    if strip:
        out.paste(strip, (0, key_top))
        d.line((0, key_top, w - 1, key_top), fill=RULE_RGB)
    y = key_top + (strip.height if strip else 0) + size // 4
    if cap and strip:
        d.line((0, y - size // 4, w - 1, y - size // 4), fill=RULE_RGB)
    for n, line in enumerate(cap):
        draw_text(out, (margin, y + n * clh), line, csize)
    out.info[SPLIT] = picture.height
    return out


SPLIT = "utak_picture_height"
"""``Image.info`` key of a :func:`figure`: the height of its picture (titles, key and caption
lie below it); :func:`save_animation` lines the frames' pictures and keys up by it."""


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
        d.rectangle((x0, y1 - size * scale, x0 + size * scale, y1), outline=RING_RGB.get(size, FIELD_RGB))
    x0, y1 = 15 * scale, 17 * scale
    d.rectangle((x0, y1 - scale, x0 + scale, y1), outline=UTAK_RGB, width=2)
    return im


def tint(rgb: RGB) -> RGB:
    """The light tint in which an object's squares are shaded (its outline is darker).

    Examples
    --------
    >>> tint((0, 0, 0))
    (114, 114, 114)
    """
    r, g, b = rgb
    return (int(r + (255 - r) * 0.45), int(g + (255 - g) * 0.45), int(b + (255 - b) * 0.45))


def shade(rgb: RGB) -> RGB:
    """The darker shade in which an object's Cartesian polygon is outlined.

    Examples
    --------
    >>> shade((230, 159, 0))
    (115, 79, 0)
    """
    r, g, b = rgb
    return (r // 2, g // 2, b // 2)


GRAY_RAMP: tuple[RGB, ...] = tuple((v, v, v) for v in (255 - np.arange(8) * 255 // 7).tolist())
"""The retina panel's graylevels 0 (white) to 7 (black), as drawn."""


def object_keys(t: Tabletop, most: int = 10) -> list[Key]:
    """Key entries for the objects of ``t``: each object's tint outlined in its outline colour
    and its name (up to ``most``; beyond that one entry per colour letter)."""
    objs = list(t.objects.values())
    if len(objs) <= most:
        return [
            Key(f"{o.name}{' (movable)' if o.movable else ''}", tint(letter_rgb(o.colour)), "fill", shade(letter_rgb(o.colour)))
            for o in objs
        ]
    letters = sorted({o.colour for o in objs})
    return [
        Key(f"colour {c}: {sum(o.colour == c for o in objs)} objects", tint(letter_rgb(c)), "fill", shade(letter_rgb(c)))
        for c in letters
    ]


def table_keys(t: Tabletop, fields: bool = True) -> list[tuple[str, list[Key]]]:
    """The key of :func:`render`'s TABLE panel and retina panel."""
    table = [Key("free square", EMPTY_RGB, "fill", RULE_RGB), Key("verge", VERGE_RGB)]
    table += object_keys(t)
    table.append(Key("Utak and his heading", UTAK_RGB, "utak"))
    rings = [
        Key("fovea field (1x1)", RING_RGB[1], "outline"),
        Key("intermediate field (2x2)", RING_RGB[2], "outline"),
        Key("peripheral field (4x4)", RING_RGB[4], "outline"),
    ]
    retina = [Key("graylevel 0 (empty) to 7 (full)", (0, 0, 0), "ramp", ramp=GRAY_RAMP), Key("Utak's square", UTAK_RGB, "outline")]
    return [("TABLE", table), ("retinal fields" + ("" if fields else " (retina only)"), rings), ("retina", retina)]


def render(
    t: Tabletop,
    scale: int = 12,
    fields: bool = True,
    caption: str | None = None,
    legend: bool = True,
    key: Sequence[Key] = (),
) -> Image.Image:
    """A picture of one TABLETOP state and of Utak's retinal impression, with its key.

    Parameters
    ----------
    t : Tabletop
        The state to draw.
    scale : int
        Pixels per TABLE square (2 to 64).
    fields : bool
        Draw the 160 retinal fields over the TABLE.
    caption : str, optional
        Text under the picture, wrapped to its width (default: the world's name).
    legend : bool
        Add the panels' titles and the key strip (swatches and labels) under the picture.
    key : sequence of Key
        More key entries (for marks a caller draws over the TABLE, e.g. a plan's goal).

    Returns
    -------
    PIL.Image.Image
        RGB: the TABLE (north up) at the top left, the retina's 32x32 graylevels on its right;
        then the titles, the key and the caption.

    Notes
    -----
    Squares of a digital representation are shaded in a light tint of their object's colour
    and the verge in dark grey; the current Cartesian polygons are outlined in a darker
    shade; Utak is a red dot with a line along his heading; the retinal window (32x32 squares
    centred so that Utak's square is the south-west of the central four fovea squares) is
    drawn field by field, each ring in its colour (:data:`RING_RGB`). The retina panel shows
    each field's graylevel on its squares.

    References
    ----------
    Rowat (1979), III.1.1 (the two representations), III.2.2 and figure I.3 (the retina).

    Examples
    --------
    >>> im = render(Tabletop(7), scale=4, legend=False)
    >>> im.size[0], im.size[1] > 192
    (392, True)
    >>> render(Tabletop(7), scale=4).height > im.height    # the titles and the key
    True
    """
    if not (isinstance(scale, int) and 2 <= scale <= 64):
        raise ValueError(f"scale {scale!r} must be an integer from 2 to 64")
    w, h = t.size
    check_picture("a picture of the TABLE and the retina", 2 * w * scale, h * scale)
    table = _table_image(t, scale)
    d = ImageDraw.Draw(table)

    def px(x: float, y: float) -> tuple[float, float]:
        return (x * scale, (h - y) * scale)

    d.polygon([px(x, y) for x, y in t.core.verge()], outline=VERGE_RGB)
    for o in t.objects.values():
        d.polygon([px(x, y) for x, y in o.polygon.tolist()], outline=shade(letter_rgb(o.colour)), width=2)
    ui, uj = t.utak_square
    r = t.retina()
    if fields:
        for dx, dy, size in r.fields.tolist():
            x0, y0 = px(ui + dx, uj + dy + size)
            d.rectangle((x0, y0, x0 + size * scale, y0 + size * scale), outline=RING_RGB.get(size, FIELD_RGB))
    x, y = t.position
    cx, cy = px(x, y)
    rad = max(2.0, scale * 0.35)
    hx, hy = math.sin(t.heading), math.cos(t.heading)
    d.line((cx, cy, cx + hx * scale * 1.6, cy - hy * scale * 1.6), fill=UTAK_RGB, width=max(1, scale // 5))
    d.ellipse((cx - rad, cy - rad, cx + rad, cy + rad), fill=UTAK_RGB)

    rscale = max(2, (h * scale) // 32)
    retina = _retina_image(r, rscale)
    gap = scale * 2
    pic = Image.new("RGB", (table.width + gap + retina.width, max(table.height, retina.height)), (255, 255, 255))
    pic.paste(table, (0, 0))
    pic.paste(retina, (table.width + gap, 0))
    text = caption or t.world.name
    if not legend:
        return figure(pic, caption=text)
    titles = [(0, table.width, "the TABLE (north up)"), (table.width + gap, pic.width, "the retina: what Utak sees")]
    keys = table_keys(t, fields)
    if key:
        keys.insert(1, ("marks", list(key)))
    return figure(pic, keys, text, titles)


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
    s = Session.from_transcript(text)
    w, h = s.tabletop.size
    frames_at_most = 1 + sum(1 for _ in script_lines(text))
    check_picture(f"an animation of up to {frames_at_most} frames", 2 * w * scale, h * scale, frames_at_most)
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
        From :func:`render_transcript`; frames of different sizes are placed on a white
        canvas as large as needed, never stretched: a figure's picture at the top left and
        its titles, key and caption at the same height in every frame (below the tallest
        picture), so a caption wrapped to more lines or a picture that grows moves nothing.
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
    same = _aligned(frames)
    same[0].save(path, save_all=True, append_images=list(same[1:]), duration=int(1000 / fps), loop=0)


def _aligned(frames: Sequence[Image.Image]) -> list[Image.Image]:
    """The frames on one canvas size: pictures at the top left, what lies below each
    picture (:data:`SPLIT`; 0 for an image that is not a figure) at one height."""
    splits = [f.info.get(SPLIT, 0) if isinstance(f.info.get(SPLIT, 0), int) else 0 for f in frames]
    top = max(splits)
    size = (max(f.width for f in frames), top + max(f.height - s for f, s in zip(frames, splits)))
    out = []
    for f, s in zip(frames, splits):
        rgb = f.convert("RGB")
        if rgb.size == size:
            out.append(rgb)
            continue
        canvas = Image.new("RGB", size, (255, 255, 255))
        canvas.paste(rgb.crop((0, 0, rgb.width, s)), (0, 0))
        canvas.paste(rgb.crop((0, s, rgb.width, rgb.height)), (0, top))
        out.append(canvas)
    return out
