"""Pictures: the TABLE panel shows the digital representation, the retina panel shows the
graylevels, a transcript animates one frame per action."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import utak
from utak.cli import main
from utak.render import (
    EMPTY_RGB,
    GRAY_RAMP,
    RING_RGB,
    SPLIT,
    UTAK_RGB,
    VERGE_RGB,
    letter_rgb,
    line_height,
    render,
    render_transcript,
    save_animation,
    text_size_for,
    tint,
    wrap,
)
from utak.repl import transcript


def test_table_panel_shades_every_square_by_its_owner() -> None:
    t = utak.Tabletop(7)  # aligned polygons: outlines run along square edges, not centres
    scale = 10
    px = np.asarray(render(t, scale=scale, fields=False))
    w, h = t.size
    table = np.asarray(t.table)
    centres = px[(h - 1 - np.arange(h))[:, None] * scale + scale // 2, np.arange(w)[None, :] * scale + scale // 2]
    want = np.empty((h, w, 3), dtype=np.uint8)
    want[:] = EMPTY_RGB
    want[table == ord("B")] = VERGE_RGB
    for letter in {chr(c) for c in np.unique(table)} - {".", "B", "*"}:
        r, g, b = letter_rgb(letter)
        tint = (int(r + (255 - r) * 0.45), int(g + (255 - g) * 0.45), int(b + (255 - b) * 0.45))
        want[table == ord(letter)] = tint
    ui, uj = t.utak_square
    mask = np.ones((h, w), dtype=bool)
    mask[max(0, uj - 1) : uj + 3, max(0, ui - 1) : ui + 2] = False  # Utak's dot and heading line
    # The verge polygon and the walls end at 0.5 from the TABLE's edge: their outlines run
    # through the centres of the outermost ring of squares.
    mask[[0, -1], :] = mask[:, [0, -1]] = False
    assert (centres[mask] == want[mask]).all()
    assert (table == ord("A")).sum() > 0 and (centres[table == ord("A")] != EMPTY_RGB).all()


def test_retina_panel_shows_the_graylevels() -> None:
    t = utak.Tabletop(7)
    t.slide(4.0, "NE")
    scale = 12
    im = render(t, scale=scale)
    px = np.asarray(im)
    w, h = t.size
    rscale = (h * scale) // 32
    x0 = w * scale + 2 * scale
    g = t.retina().grid
    rows = (31 - np.arange(32))[:, None] * rscale + rscale // 2
    cols = x0 + np.arange(32)[None, :] * rscale + rscale // 2
    seen = px[rows, cols]
    want = (255 - g.astype(int) * 255 // 7).astype(np.uint8)
    assert (seen[..., 0] == want).all() and (seen[..., 1] == want).all()
    assert im.width == x0 + 32 * rscale
    assert im.info[SPLIT] == max(h * scale, 32 * rscale)  # the picture; titles, key, caption below
    assert im.height > im.info[SPLIT] + 3 * line_height(text_size_for(im.width))


def test_the_key_strip_is_added_under_an_unchanged_picture() -> None:
    t = utak.Tabletop(7)
    t.slide(4.0, "NE")
    plain, keyed = render(t, scale=6, legend=False), render(t, scale=6)
    top = plain.info[SPLIT]
    assert keyed.width == plain.width and keyed.height > plain.height + 3 * line_height(text_size_for(plain.width))
    a, b = np.asarray(keyed), np.asarray(plain)
    assert np.array_equal(a[:top], b[:top])
    key = {tuple(int(v) for v in c) for c in np.unique(a[top:].reshape(-1, 3), axis=0)}
    # Swatches in exactly the colours the picture is drawn in: the verge, the L's tint, Utak,
    # the three field rings, the eight graylevels.
    want = {VERGE_RGB, tint(letter_rgb("A")), UTAK_RGB, *RING_RGB.values(), *GRAY_RAMP}
    assert want <= key
    drawn = {tuple(int(v) for v in c) for c in np.unique(a[:top].reshape(-1, 3), axis=0)}
    assert {VERGE_RGB, tint(letter_rgb("A")), UTAK_RGB, *RING_RGB.values()} <= drawn


def test_a_long_caption_is_wrapped_not_cut() -> None:
    t = utak.Tabletop(7)
    text = "(PUSHTO 2.0 N) > HIT! (1.23456 0.0) " + "more words of the answer " * 12
    one, many = render(t, scale=3, caption="(HOLD) > OK"), render(t, scale=3, caption=text)
    assert one.width == many.width
    lines = wrap(text, one.width, text_size_for(one.width) + 2)
    assert len(lines) >= 3
    assert many.height - one.height >= (len(lines) - 2) * line_height(text_size_for(one.width) + 2)
    ink = np.argwhere((np.asarray(many)[many.info[SPLIT]:] < 100).all(axis=2))
    assert ink[:, 1].max() < many.width - 2


def test_pictures_are_deterministic() -> None:
    a = np.asarray(render(utak.Tabletop(7), scale=5))
    b = np.asarray(render(utak.Tabletop(7), scale=5))
    assert np.array_equal(a, b)


@pytest.mark.parametrize("scale", [1, 65, 2.5])
def test_bad_scale_is_refused(scale: object) -> None:
    with pytest.raises(ValueError, match="scale"):
        render(utak.Tabletop(7), scale=scale)  # type: ignore[arg-type]


def test_transcript_animates_one_frame_per_action(tmp_path: Path) -> None:
    text = transcript(7, ["(HOLD)", "(PUSHTO 2.0 N)", "(THLOOK)", "(BAD)", "(TURND -20)", "(WORLD 0)", "(TABLETOP)"])
    frames = render_transcript(text, scale=3)
    assert len(frames) == 1 + 4  # start, HOLD, PUSHTO, TURND, WORLD
    out = tmp_path / "s.gif"
    save_animation(frames, out, fps=4)
    with Image.open(out) as im:
        assert im.n_frames == 5
    with pytest.raises(ValueError, match="fps"):
        save_animation(frames, out, fps=0)
    with pytest.raises(ValueError, match="no frames"):
        save_animation([], out)


def test_cli_render(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    png = tmp_path / "w.png"
    assert main(["render", "7", "-o", str(png), "--scale", "4"]) == 0
    with Image.open(png) as im:
        assert im.size == render(utak.Tabletop(7), scale=4).size
        assert im.height > render(utak.Tabletop(7), scale=4, legend=False).height  # with its key
    script = tmp_path / "t.txt"
    script.write_text(transcript(7, ["(HOLD)", "(TURND 30)"]), encoding="utf-8")
    gif = tmp_path / "s.gif"
    assert main(["render", "--transcript", str(script), "-o", str(gif), "--scale", "2"]) == 0
    with Image.open(gif) as im:
        assert im.n_frames == 3
    assert main(["render", "-o", str(png)]) == 2
    assert "give either a WORLD or --transcript" in capsys.readouterr().err
