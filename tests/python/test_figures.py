"""Every figure the package draws carries a key: swatches in the colours the picture is drawn
in, with labels, under a picture that the key leaves untouched; GIF captions are wrapped, not
cut; a Tabletop shows itself in a notebook and turns back into a World."""

from __future__ import annotations

import io
import random
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from PIL import Image

import utak
from utak.cli import main
from utak.ppa.picture import FREE, OCCUPIED, REGION, ROUTE, UNKNOWN, belief_image, side_by_side
from utak.ppa.projection import Projection
from utak.render import (
    SPLIT,
    GRAY_RAMP,
    RING_RGB,
    UTAK_RGB,
    VERGE_RGB,
    Key,
    figure,
    key_strip,
    letter_rgb,
    line_height,
    render,
    tint,
    wrap,
)
from utak.scenes import rooms
from utak.shape import Screen, find_path, plan_move
from utak.shape.draw import MARK_RGB, ROUTE_RGB, SKELETON_RGB, laid_rgb, picture
from utak.shape.moving import GOAL_RGB, TRAIL_RGB

WHITE = (255, 255, 255)


def colours(a: np.ndarray) -> set[tuple[int, int, int]]:
    """The distinct RGB colours of an image region."""
    flat = np.asarray(a)[..., :3].reshape(-1, 3)
    return {(int(r), int(g), int(b)) for r, g, b in np.unique(flat, axis=0)}


def split(im: Image.Image, plain: Image.Image) -> tuple[np.ndarray, np.ndarray]:
    """The picture part and the part below it (titles, key, caption) of a figure, checking
    that the picture is pixel for pixel the one drawn without the key."""
    h = im.info[SPLIT]
    assert h == plain.info[SPLIT]
    a, b = np.asarray(im), np.asarray(plain)
    assert np.array_equal(a[:h, : plain.width], b[:h]), "the key changed the picture"
    return a[:h], a[h:]


# -- the key itself ----------------------------------------------------------------------------
def test_key_swatches_are_drawn_in_their_exact_colours() -> None:
    keys = [Key("fill", (10, 20, 30)), Key("line", (40, 50, 60), "line"), Key("dot", (70, 80, 90), "dot"),
            Key("ring", (100, 110, 120), "ring"), Key("box", (130, 140, 150), "outline"),
            Key("utak", (160, 170, 180), "utak"), Key("ramp", (0, 0, 0), "ramp", ramp=((1, 2, 3), (4, 5, 6)))]
    im = key_strip([("all kinds", keys)], 600, 14)
    seen = colours(np.asarray(im))
    for k in keys:
        assert (k.ramp[0] if k.kind == "ramp" else k.colour) in seen, k
    assert (4, 5, 6) in seen
    with pytest.raises(ValueError, match="kind"):
        Key("bad", (0, 0, 0), "blob")


def test_key_wraps_into_rows_and_widens_only_for_one_long_entry() -> None:
    keys = [Key(f"entry number {n}", (n, n, n)) for n in range(12)]
    one_row = key_strip([("", keys)], 3000, 14)
    rows = key_strip([("", keys)], 300, 14)
    assert rows.width == 300 and rows.height >= 4 * line_height(14) > one_row.height
    narrow = key_strip([("", [Key("a label far wider than the tiny picture it explains", VERGE_RGB)])], 40, 14)
    assert narrow.width > 40
    text = np.asarray(narrow)
    assert (text[:, -3:] == 255).all(), "the label is not cut off at the right"


def test_caption_is_wrapped_to_the_width_and_not_cut() -> None:
    words = "(PUSHTO 2.0 N) > HIT! (1.3 0.0) and then a long explanation of what happened " * 4
    lines = wrap(words.strip(), 300, 16)
    assert len(lines) > 3 and " ".join(lines) == words.strip()
    pic = Image.new("RGB", (300, 50), VERGE_RGB)
    short, long = figure(pic, caption="short"), figure(pic, caption=words)
    assert short.width == long.width == 300
    assert long.height - short.height >= (len(lines) - 1) * line_height(14)
    below = np.asarray(long)[50:]
    ink = np.argwhere((below < 128).all(axis=2))
    assert ink[:, 1].max() < 300 - 2, "text runs to the figure's edge"
    # Rows of text: the dark pixels fall in at least as many separate bands as lines.
    rows = np.unique(ink[:, 0])
    bands = 1 + int((np.diff(rows) > 1).sum())
    assert bands >= len(lines)
    # One word wider than the figure is broken, not clipped.
    assert all(len(part) > 0 for part in wrap("x" * 200, 100, 14))


def test_text_is_large_enough_to_read() -> None:
    im = render(utak.Tabletop(7), scale=4)  # the smallest GIF scale in the docs
    below = np.asarray(im)[im.info[SPLIT]:]
    ink_rows = np.unique(np.argwhere((below < 100).all(axis=2))[:, 0])
    # The first text band (the panels' titles): at least 10 pixels from ascender to descender.
    band = ink_rows[: 1 + int(np.argmax(np.diff(ink_rows) > 1))] if (np.diff(ink_rows) > 1).any() else ink_rows
    assert band.max() - band.min() + 1 >= 10
    assert line_height(12) >= 14


# -- render: the TABLE and the retina ----------------------------------------------------------
@pytest.mark.parametrize("world", [2, 7, 8])
def test_table_figure_keys_every_colour_it_draws(world: int) -> None:
    t = utak.Tabletop(world)
    t.slide(3.0, "NE")
    im, plain = render(t, scale=6), render(t, scale=6, legend=False)
    assert im.height > plain.height and im.width == plain.width
    pic, below = split(im, plain)
    key = colours(below)
    drawn = colours(pic)
    for o in t.objects.values():
        assert tint(letter_rgb(o.colour)) in drawn and tint(letter_rgb(o.colour)) in key, o.name
    for c in (VERGE_RGB, UTAK_RGB, *RING_RGB.values()):
        assert c in drawn and c in key, c
    # The retina panel's graylevels, all eight in the key as drawn (0 white ... 7 black).
    assert set(GRAY_RAMP) <= key
    g = t.retina().grid
    assert {GRAY_RAMP[int(v)] for v in np.unique(g)} <= drawn


def test_each_field_ring_is_outlined_in_its_own_colour() -> None:
    t = utak.Tabletop(0)
    t.slide(2.0, "NE")
    scale = 6
    pic = np.asarray(render(t, scale=scale, legend=False))
    w, h = t.size
    ui, uj = t.utak_square
    rs, rx = (h * scale) // 32, w * scale + 2 * scale  # the retina panel: pixels a square, left
    fields = np.asarray(t.retina().fields)
    for size, rgb in RING_RGB.items():
        ring = fields[fields[:, 2] == size]
        lo_x, hi_x = ring[:, 0].min(), (ring[:, 0] + size).max()  # squares from Utak's
        lo_y, hi_y = ring[:, 1].min(), (ring[:, 1] + size).max()
        panels = {
            # (pixel columns, pixel rows) of the panel, and the ring's box in pixels
            "table": ((0, w * scale), (0, h * scale), ((ui + lo_x) * scale, (ui + hi_x) * scale, (h - uj - hi_y) * scale, (h - uj - lo_y) * scale)),
            "retina": ((rx, rx + 32 * rs + 1), (0, 32 * rs + 1), (rx + (lo_x + 15) * rs, rx + (hi_x + 15) * rs, (17 - hi_y) * rs, (17 - lo_y) * rs)),
        }
        for name, ((c0, c1), (r0, r1), (bx0, bx1, by0, by1)) in panels.items():
            ys, xs = np.nonzero((pic[r0:r1, c0:c1] == rgb).all(axis=2))
            xs, ys = xs + c0, ys + r0
            assert len(xs) > 0, (name, size)
            # Every pixel in the ring's colour lies on that ring's fields.
            assert bx0 <= xs.min() and xs.max() <= bx1 and by0 <= ys.min() and ys.max() <= by1, (name, size)
    assert len(set(RING_RGB.values())) == 3


def test_extra_marks_join_the_table_key() -> None:
    t = utak.Tabletop(7)
    extra = [Key("goal region", (1, 150, 60), "outline")]
    with_mark = render(t, scale=4, key=extra)
    assert (1, 150, 60) in colours(np.asarray(with_mark)[with_mark.info[SPLIT]:])
    assert (1, 150, 60) not in colours(np.asarray(render(t, scale=4)))


# -- SHAPE: routes, start and goal -------------------------------------------------------------
def test_route_picture_keys_the_routes_in_their_drawn_colours() -> None:
    scr = Screen.from_world(utak.World.predefined(7), resolution=2.0)
    routes = find_path(scr, (10, 30), (40, 10), k=3)
    assert len(routes) >= 2
    im = picture(scr, routes, scale=6, start=(10, 30), goal=(40, 10))
    plain = picture(scr, routes, scale=6, start=(10, 30), goal=(40, 10), legend=False)
    assert im.info[SPLIT] == plain.height and im.height > plain.height
    assert np.array_equal(np.asarray(im)[: plain.height], np.asarray(plain))
    drawn, key = colours(np.asarray(plain)), colours(np.asarray(im)[plain.height:])
    route_colours = {c for c in ROUTE_RGB if c in drawn}
    assert route_colours == set(ROUTE_RGB[: len(routes)])  # what is drawn is exactly the routes
    assert route_colours <= key  # ... and each is keyed
    assert set(ROUTE_RGB[len(routes):]).isdisjoint(key)  # ... and no route that is not there
    assert laid_rgb(ROUTE_RGB[0]) in drawn and laid_rgb(ROUTE_RGB[0]) in key
    assert SKELETON_RGB in drawn and SKELETON_RGB in key
    assert MARK_RGB in drawn and MARK_RGB in key  # the start dot and goal ring


def test_path_command_writes_the_key(tmp_path: Path) -> None:
    out = tmp_path / "p.png"
    assert main(["path", "7", "--from", "10,30", "--to", "40,10", "-o", str(out), "--k", "1", "--scale", "4", "--resolution", "2"]) == 0
    with Image.open(out) as im:
        a = np.asarray(im.convert("RGB"))
    scr = Screen.from_world(utak.World.predefined(7), resolution=2.0)
    assert a.shape[0] > scr.size[1] * 4  # the picture plus its key
    assert ROUTE_RGB[0] in colours(a[scr.size[1] * 4:])


# -- object moving -----------------------------------------------------------------------------
def test_move_frames_key_the_goal_the_trail_and_the_grasps() -> None:
    t = utak.Tabletop(3)
    goal = [(30, 30), (39.5, 30), (39.5, 39.5), (30, 39.5)]
    plan = plan_move(t, "square", goal)
    frames = plan.frames(t, goal, scale=4)
    last = frames[-1]
    h = last.info[SPLIT]
    drawn, key = colours(np.asarray(last)[:h]), colours(np.asarray(last)[h:])
    for c in (GOAL_RGB, TRAIL_RGB):
        assert c in drawn and c in key, c
    assert tint(letter_rgb(t.objects["square"].colour)) in key
    # Each frame's caption is its action and response.
    first = np.asarray(frames[1])[frames[1].info[SPLIT]:]
    assert (first < 100).all(axis=2).any()


# -- PPA: truth beside belief ------------------------------------------------------------------
def test_run_picture_keys_the_belief_colours_and_titles_both_panels() -> None:
    occ = np.zeros((12, 16), bool)
    occ[0, :] = occ[:, 0] = True
    conf = np.ones((12, 16), np.float32)
    conf[6:, 8:] = 0.0
    p = Projection(occ, conf, (0, 0), (4.5, 4.5), {})
    plan = SimpleNamespace(route=[(4.5, 4.5), (10.5, 8.5)], region=[(10, 8), (14, 8), (14, 11), (10, 11)])
    belief = belief_image(p, scale=6, plan=plan)
    truth = render(utak.Tabletop(2), scale=3, fields=False).crop((0, 0, 120, 120))
    caption = "cycle 3: PLAN-2 (new): go round the square (object5) to the south-east corner, " * 3
    im, plain = side_by_side(truth, belief, caption), side_by_side(truth, belief, caption, legend=False)
    pic, below = split(im, plain)
    key = colours(below)
    for c in (OCCUPIED, FREE, UNKNOWN):
        rgb = tuple(int(v) for v in c)
        assert rgb in colours(pic) and rgb in key, rgb
    for c in (ROUTE, REGION):
        assert c in colours(pic) and c in key, c
    # A title under each panel: ink below the truth and below the belief, before the key.
    titles = np.asarray(im)[im.info[SPLIT]: im.info[SPLIT] + line_height(12)]
    ink = (titles < 100).all(axis=2)
    assert ink[:, : truth.width].any() and ink[:, truth.width + 12:].any()
    # The long caption is all there: wrapped, the figure no wider than the pictures.
    assert im.width == truth.width + 12 + belief.width


def test_run_command_frames_have_the_key(tmp_path: Path) -> None:
    png = tmp_path / "run.png"
    main(["run", "--world", "2", "-o", str(png), "--scale", "3", "--quiet", "--max-actions", "3"])
    with Image.open(png) as im:
        a = np.asarray(im.convert("RGB"))
    key = colours(a[a.shape[0] // 2:])
    assert tuple(int(v) for v in OCCUPIED) in key and REGION in key


# -- the skeleton comparison -------------------------------------------------------------------
def test_skeleton_comparison_titles_its_four_panels_and_keys_its_colours(tmp_path: Path) -> None:
    pytest.importorskip("skimage")
    pytest.importorskip("networkx")
    from utak.skel import compare as cmp

    img = cmp.catalogue(32)["room with six boxes"]
    res = cmp.compare(img)
    im, plain = cmp.figure(img, res, scale=2), cmp.figure(img, res, scale=2, legend=False)
    h = plain.height
    assert im.info[SPLIT] == h and np.array_equal(np.asarray(im)[:h], np.asarray(plain))
    drawn, below = colours(np.asarray(plain)), np.asarray(im)[h:]
    for c in (cmp.SKELETON_RGB, cmp.VERTEX_RGB, cmp.OBSTACLE_RGB, cmp.FREE_RGB):
        assert c in drawn and c in colours(below), c
    pw = 2 * img.shape[1] * 2
    ink = (below[: line_height(14) + 4] < 100).all(axis=2)
    for k in range(4):
        assert ink[:, k * (pw + 6): k * (pw + 6) + pw].any(), f"panel {k} has no title"
    cmp.picture(img, res, tmp_path / "c.png", scale=2)
    with Image.open(tmp_path / "c.png") as saved:
        assert saved.size == im.size


# -- GIFs --------------------------------------------------------------------------------------
def test_animation_lines_frames_up_and_never_stretches(tmp_path: Path) -> None:
    from utak.render import _aligned, save_animation

    t = utak.Tabletop(7)
    short = render(t, scale=3, caption="(HOLD) > OK")
    long = render(t, scale=3, caption="(PUSHTO 2.0 N) > OK " + "and some words " * 30)
    small = render(utak.Tabletop(0), scale=3, caption="(WORLD 0)")
    frames = _aligned([short, long, small])
    w = max(f.width for f in (short, long, small))
    h = max(f.info[SPLIT] for f in (short, long, small)) + max(f.height - f.info[SPLIT] for f in (short, long, small))
    assert all(f.size == (w, h) for f in frames)
    # The pictures are where they were, unscaled, and so are the keys of same-sized pictures.
    assert np.array_equal(np.asarray(frames[0])[: short.height, : short.width], np.asarray(short))
    top = max(f.info[SPLIT] for f in (short, long, small))
    assert np.array_equal(np.asarray(frames[2])[: small.info[SPLIT], : small.width], np.asarray(small)[: small.info[SPLIT]])
    assert np.array_equal(np.asarray(frames[2])[top: top + small.height - small.info[SPLIT], : small.width], np.asarray(small)[small.info[SPLIT]:])
    out = tmp_path / "a.gif"
    save_animation([short, long, small], out)
    with Image.open(out) as gif:
        assert gif.size == (w, h) and gif.n_frames == 3


def test_transcript_frames_caption_each_action_in_full() -> None:
    from utak.render import render_transcript
    from utak.repl import transcript

    frames = render_transcript(transcript(7, ["(HOLD)", "(PUSHTO 2.0 N)"]), scale=3)
    assert len(frames) == 3
    for f in frames:
        below = np.asarray(f)[f.info[SPLIT]:]
        assert (below < 100).all(axis=2).any()
        assert set(GRAY_RAMP) <= colours(below)


# -- notebooks and back to a World -------------------------------------------------------------
def test_repr_png_is_the_rendered_table() -> None:
    t = utak.Tabletop(7)
    t.slide(4.0, "NE")
    data = t._repr_png_()
    assert isinstance(data, bytes) and data[:8] == b"\x89PNG\r\n\x1a\n"
    with Image.open(io.BytesIO(data)) as im:
        im.load()
        assert im.format == "PNG"
        assert np.array_equal(np.asarray(im.convert("RGB")), np.asarray(render(t, scale=8)))


DIRS = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"]


def _walk(t: utak.Tabletop, rng: random.Random) -> None:
    """One random action: free Utak grasps, heads for a movable object (halting beside it) or
    slides anywhere; holding, he pushes, turns or lets go."""
    a = rng.random()
    movable = [o for o in t.objects.values() if o.movable]
    if t.holding is None:
        if t.overlay != ".":  # let go inside the object's squares: step out (III.1.2.1)
            for d in rng.sample(DIRS, len(DIRS)):
                t.slide(2.0, d)
                if t.overlay == ".":
                    break
        elif a < 0.3:
            t.hold()
        elif a < 0.65 and movable:
            x, y = rng.choice(movable).polygon.mean(axis=0)
            dx, dy = x - t.position[0], y - t.position[1]
            t.slide(float(np.hypot(dx, dy)), float(np.arctan2(dx, dy)))
        else:
            t.slide(rng.uniform(0.5, 6.0), rng.choice(DIRS))
    elif a < 0.4:
        t.pushto(rng.uniform(0.5, 5.0), rng.choice(DIRS))
    elif a < 0.7:
        t.turnd(rng.uniform(-40.0, 40.0))
    else:
        t.letgo()


def _check_round_trip(t: utak.Tabletop) -> bool:
    """``Tabletop(t.to_world())`` has ``t``'s TABLE; False where the state is the overlay case."""
    if t.overlay != ".":
        with pytest.raises(utak.WorldError, match="utak.position"):
            t.to_world()
        return False
    w = t.to_world()
    u = utak.Tabletop(w)
    assert u.render_ascii() == t.render_ascii()
    assert np.array_equal(u.table, t.table)
    assert u.position == t.position and u.heading == t.heading and u.holding is None
    assert (w.name, w.size, w.verge, w.task, w.description) == (t.world.name, t.world.size, t.world.verge, t.world.task, t.world.description)
    for o in w.objects:
        assert np.array_equal(o.polygon, t.objects[o.name].polygon)
        assert (o.colour, o.movable) == (t.objects[o.name].colour, t.objects[o.name].movable)
    assert u.to_world().to_dict() == w.to_dict()  # a second trip changes nothing
    if t.holding is None:  # the copy goes on as the original would
        a, b = t.copy(), u.copy()
        ra, rb = a.slide(3.0, "SW"), b.slide(3.0, "SW")
        assert (ra.response, a.position) == (rb.response, b.position)
        assert np.array_equal(a.table, b.table)
    return True


def _walk_and_check(t: utak.Tabletop, seed: int, steps: int = 60) -> tuple[int, int, int]:
    """Walk ``steps`` random actions, checking the round trip after each: how many states
    made the trip, how many of those had an object away from its world file's polygon, and
    how many were taken while Utak held an object."""
    rng = random.Random(seed)
    start = {o.name: o.polygon.tolist() for o in t.world.objects}
    assert _check_round_trip(t)
    trips = moved = held = 0
    for _ in range(steps):
        _walk(t, rng)
        if _check_round_trip(t):
            trips += 1
            moved += any(o.polygon.tolist() != start[o.name] for o in t.objects.values())
            held += t.holding is not None
    return trips, moved, held


@pytest.mark.parametrize("n", range(9))
def test_to_world_round_trip_on_the_predefined_worlds(n: int) -> None:
    t = utak.Tabletop(n)
    trips, moved, held = _walk_and_check(t, n)
    assert trips >= 30
    if any(o.movable for o in t.objects.values()):
        # Objects pushed and turned (rotated polygons), some states taken mid-grasp.
        assert moved >= 20 and held >= 3, (moved, held)


@pytest.mark.parametrize("seed", [0, 3, 11, 42])
def test_to_world_round_trip_on_seeded_scenes(seed: int) -> None:
    trips, moved, _ = _walk_and_check(utak.Tabletop(rooms(seed, movable="all")), seed)
    assert trips >= 30 and moved >= 20, (trips, moved)
