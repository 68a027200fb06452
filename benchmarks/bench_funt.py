"""Funt's digital rotation (appendix A.3) beside TABLETOP's Cartesian + digital turn.

Three shapes are turned about Utak in repeated equal steps: the L of world 7 (Utak at its
corner), an 8x8 square and a digital disc of radius 5 (a staircase polygon: the squares whose
centres lie within 5.2 of its centre), in 48x48 worlds. Each is turned two ways, from the same
squares and about the same centre (Utak's position):

- Funt: :func:`utak.compare.funt_rotate` on the squares alone, step after step (WHISPER keeps
  nothing else);
- TABLETOP: ``t.hold()`` then ``t.turnd(step)`` repeatedly; its squares are read back from
  the object after each turn.

After each step the squares are measured: how many, how many 8-connected pieces, how many hole
squares (empty squares the shape encloses), the perimeter (unit edges between the shape and the
rest), and the IoU with a reference. Funt's reference is "the true shape digitised once": the
start squares turned exactly by the whole angle and sampled at square centres
(:func:`utak.compare.exact_rotation`). TABLETOP's reference is its own projection (SPEC §2,
every square the polygon covers with positive area) of the start polygon turned exactly by the
whole angle, computed by a fresh :class:`utak.Tabletop`; "drift" is the largest distance
between TABLETOP's current polygon and that exact rotation. Run:

    .venv/bin/python benchmarks/bench_funt.py [--figure docs/img/funt_rotation.png]

Prints the tables of ``docs/compare.md`` ("Funt's digital rotation (A.3)") and writes the
figure. Needs scipy (``pip install 'utak[compare]'``).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image, ImageDraw
from scipy import ndimage

import utak
from utak.compare import exact_rotation, funt_rotate
from utak.render import EMPTY_RGB, RULE_RGB, TEXT_RGB, UTAK_RGB, Key, draw_text, figure, letter_rgb, line_height, shade, text_width, tint

ROOT = Path(__file__).resolve().parents[1]
VERGE_48 = [[0.5, 0.5], [47.5, 0.5], [47.5, 47.5], [0.5, 47.5]]


def staircase(mask: np.ndarray) -> list[tuple[float, float]]:
    """The boundary polygon of a row- and column-convex set of squares (counter-clockwise)."""
    rows = [j for j in range(mask.shape[0]) if mask[j].any()]
    right, left = [], []
    for j in rows:
        cols = np.nonzero(mask[j])[0]
        right += [(float(cols[-1] + 1), float(j)), (float(cols[-1] + 1), float(j + 1))]
    for j in rows[::-1]:
        cols = np.nonzero(mask[j])[0]
        left += [(float(cols[0]), float(j + 1)), (float(cols[0]), float(j))]
    pts = right + left
    out: list[tuple[float, float]] = []
    for p in pts:
        if out and p == out[-1]:
            continue
        out.append(p)
    # Drop collinear vertices.
    keep = []
    n = len(out)
    for k in range(n):
        (ax, ay), (bx, by), (cx, cy) = out[k - 1], out[k], out[(k + 1) % n]
        if (bx - ax) * (cy - by) - (by - ay) * (cx - bx) != 0:
            keep.append(out[k])
    return keep


def disc_polygon() -> list[tuple[float, float]]:
    jj, ii = np.mgrid[0:48, 0:48]
    mask = (ii + 0.5 - 24.5) ** 2 + (jj + 0.5 - 26.5) ** 2 <= 5.2**2
    return staircase(mask)


def one_object_world(name: str, polygon: list[tuple[float, float]], utak_at: tuple[float, float]) -> utak.World:
    return utak.World.from_dict(
        {
            "format": "utak-world/1",
            "name": name,
            "size": [48, 48],
            "verge": VERGE_48,
            "objects": [{"name": "shape", "colour": "A", "movable": True, "polygon": [list(p) for p in polygon]}],
            "utak": {"position": list(utak_at)},
        }
    )


def shapes() -> list[tuple[str, utak.World, str]]:
    """(label, world, the object's name): the three shapes."""
    square = [(21.0, 21.0), (29.0, 21.0), (29.0, 29.0), (21.0, 29.0)]
    return [
        ("L (world 7)", utak.World.predefined(7), "L"),
        ("square 8x8", one_object_world("square 8x8", square, (20.5, 20.5)), "shape"),
        ("disc r=5", one_object_world("digital disc", disc_polygon(), (24.5, 20.5)), "shape"),
    ]


def squares_mask(t: utak.Tabletop, name: str) -> np.ndarray:
    w, h = t.size
    m = np.zeros((h, w), dtype=bool)
    sq = np.array(t.objects[name].squares, dtype=np.int64).reshape(-1, 2)
    m[sq[:, 1], sq[:, 0]] = True
    return m


def rotate_polygon(poly: np.ndarray, centre: tuple[float, float], angle: float) -> np.ndarray:
    """Clockwise by ``angle`` about ``centre``, exactly as from the start (no accumulation)."""
    c, s = math.cos(angle), math.sin(angle)
    dx, dy = poly[:, 0] - centre[0], poly[:, 1] - centre[1]
    return np.stack([centre[0] + dx * c + dy * s, centre[1] - dx * s + dy * c], axis=1)


def projection(world: utak.World, name: str, polygon: np.ndarray) -> np.ndarray:
    """TABLETOP's digital representation of ``polygon`` in place of object ``name`` (Utak put
    aside: the disc's projection takes his square, the overlay case a world file refuses)."""
    d = world.to_dict()
    d["utak"] = {"position": [2.5, 2.5]}
    for o in d["objects"]:
        if o["name"] == name:
            o["polygon"] = polygon.tolist()
    return squares_mask(utak.Tabletop(utak.World.from_dict(d)), name)


EIGHT = np.ones((3, 3), dtype=bool)


def pieces(m: np.ndarray) -> int:
    return int(ndimage.label(m, structure=EIGHT)[1])


def holes(m: np.ndarray) -> np.ndarray:
    """Empty squares the shape encloses (not 4-connected to the array's border)."""
    return ndimage.binary_fill_holes(m) & ~m


def perimeter(m: np.ndarray) -> int:
    p = np.pad(m, 1)
    return int((p[1:, :] != p[:-1, :]).sum() + (p[:, 1:] != p[:, :-1]).sum())


def iou(a: np.ndarray, b: np.ndarray) -> float:
    u = (a | b).sum()
    return float((a & b).sum() / u) if u else 1.0


def run(world: utak.World, name: str, degrees: float, steps: int) -> dict[str, Any]:
    """Turn the object ``steps`` times by ``degrees`` both ways; the per-step measurements."""
    t = utak.Tabletop(world)
    assert t.hold().response == "OK" and t.holding == name, f"Utak must hold {name!r}"
    centre = t.position
    start = squares_mask(t, name)
    base = np.array(t.objects[name].polygon, dtype=float)
    funt = start.copy()
    rows = []
    frames = []
    for k in range(steps + 1):
        if k:
            funt = funt_rotate(funt, centre, math.radians(degrees)).mask
            r = t.turnd(degrees)
            assert r.response == "OK", f"{world.name}: turn {k} answered {r.response}"
        total = math.radians(degrees * k)
        truth = exact_rotation(start, centre, total)
        exact_poly = rotate_polygon(base, centre, total)
        tab = squares_mask(t, name)
        tab_ref = projection(world, name, exact_poly)
        poly = np.array(t.objects[name].polygon, dtype=float)
        rows.append(
            {
                "step": k,
                "turned": degrees * k,
                "funt": int(funt.sum()),
                "funt_pieces": pieces(funt),
                "funt_holes": int(holes(funt).sum()),
                "funt_perimeter": perimeter(funt),
                "funt_iou": iou(funt, truth),
                "truth": int(truth.sum()),
                "truth_perimeter": perimeter(truth),
                "tab": int(tab.sum()),
                "tab_pieces": pieces(tab),
                "tab_holes": int(holes(tab).sum()),
                "tab_iou": iou(tab, tab_ref),
                "drift": float(np.abs(poly - exact_poly).max()),
            }
        )
        frames.append((funt.copy(), tab, exact_poly, poly))
    return {"centre": centre, "rows": rows, "frames": frames, "start": int(start.sum())}


HEADER = (
    "| turns | angle | Funt squares | pieces | holes | perimeter | IoU | digitised once: squares | perimeter "
    "| TABLETOP squares | pieces | holes | IoU | drift |"
)


def table(label: str, res: dict[str, Any], show: list[int]) -> str:
    out = [f"**{label}**, {res['start']} squares, turned about Utak at {res['centre']}", "", HEADER, "|" + "---|" * 14]
    for r in res["rows"]:
        if r["step"] not in show:
            continue
        out.append(
            f"| {r['step']} | {r['turned']:g}° | {r['funt']} | {r['funt_pieces']} | {r['funt_holes']} | {r['funt_perimeter']} "
            f"| {r['funt_iou']:.2f} | {r['truth']} | {r['truth_perimeter']} | {r['tab']} | {r['tab_pieces']} | {r['tab_holes']} "
            f"| {r['tab_iou']:.2f} | {r['drift']:.0e} |"
        )
    return "\n".join(out)


# -- the figure --------------------------------------------------------------------------------
PIECE_RGB = (150, 90, 200)
HOLE_RGB = (235, 80, 80)
SHAPE_RGB = letter_rgb("A")


def panel(mask: np.ndarray, polygon: np.ndarray, centre: tuple[float, float], half: int, scale: int) -> Image.Image:
    """The squares of ``mask`` in a window of ``2 * half + 1`` squares about ``centre``."""
    ci, cj = int(math.floor(centre[0])), int(math.floor(centre[1]))
    i0, j0, n = ci - half, cj - half, 2 * half + 1
    win = np.pad(mask, half)[j0 + half : j0 + half + n, i0 + half : i0 + half + n]
    labels, count = ndimage.label(win, structure=EIGHT)
    rgb = np.zeros((n, n, 3), dtype=np.uint8)
    rgb[:] = EMPTY_RGB
    if count:
        sizes = np.bincount(labels.ravel())[1:]
        main = 1 + int(np.argmax(sizes))
        rgb[win] = PIECE_RGB
        rgb[labels == main] = tint(SHAPE_RGB)
    rgb[holes(win)] = HOLE_RGB
    big = np.repeat(np.repeat(rgb[::-1], scale, axis=0), scale, axis=1)
    im = Image.fromarray(big, "RGB")
    d = ImageDraw.Draw(im)
    for k in range(n + 1):
        d.line((k * scale, 0, k * scale, n * scale), fill=RULE_RGB)
        d.line((0, k * scale, n * scale, k * scale), fill=RULE_RGB)

    def px(x: float, y: float) -> tuple[float, float]:
        return ((x - i0) * scale, (j0 + n - y) * scale)

    d.polygon([px(x, y) for x, y in polygon.tolist()], outline=shade(SHAPE_RGB), width=2)
    cx, cy = px(*centre)
    r = max(2.0, scale * 0.4)
    d.ellipse((cx - r, cy - r, cx + r, cy + r), fill=UTAK_RGB)
    d.rectangle((0, 0, im.width - 1, im.height - 1), outline=(120, 120, 120))
    return im


def draw_figure(results: list[tuple[str, dict[str, Any]]], columns: list[int], degrees: float, path: Path) -> None:
    scale, half = 7, 13
    size = 13
    lh = line_height(size)
    side = (2 * half + 1) * scale
    label_w = max(text_width(f"{label}, TABLETOP", size) for label, _ in results) + 16
    gap = 10
    head = 2 * lh + 6
    row_h = lh + 4 + side + gap
    width = label_w + len(columns) * (side + gap)
    pic = Image.new("RGB", (width, head + 2 * len(results) * row_h), (255, 255, 255))
    for c, k in enumerate(columns):
        x0 = label_w + c * (side + gap)
        for n, text in enumerate((f"after {k} turn{'' if k == 1 else 's'}", f"({degrees * k:g}° in all)")):
            draw_text(pic, (x0 + (side - text_width(text, size)) // 2, 2 + n * lh), text, size)
    for s, (label, res) in enumerate(results):
        for w, who in enumerate(("Funt", "TABLETOP")):
            y0 = head + (2 * s + w) * row_h
            for n, text in enumerate((label, "Funt (squares only)" if w == 0 else "TABLETOP (Cartesian", "" if w == 0 else "+ digital)")):
                draw_text(pic, (4, y0 + lh + 4 + side // 2 - lh + n * lh - lh // 2), text, size, TEXT_RGB)
            for c, k in enumerate(columns):
                x0 = label_w + c * (side + gap)
                funt, tab, exact_poly, poly = res["frames"][k]
                row = res["rows"][k]
                if w == 0:
                    im = panel(funt, exact_poly, res["centre"], half, scale)
                    text = f"{row['funt']} sq, {row['funt_pieces']} pc, {row['funt_holes']} hole{'' if row['funt_holes'] == 1 else 's'}"
                else:
                    im = panel(tab, poly, res["centre"], half, scale)
                    text = f"{row['tab']} sq, {row['tab_pieces']} pc, {row['tab_holes']} hole{'' if row['tab_holes'] == 1 else 's'}"
                draw_text(pic, (x0 + (side - text_width(text, size)) // 2, y0), text, size)
                pic.paste(im, (x0, y0 + lh + 4))
    keys = [
        (
            "squares",
            [
                Key("square of the shape", tint(SHAPE_RGB), "fill", RULE_RGB),
                Key("a piece broken off (8-connected)", PIECE_RGB),
                Key("hole: an empty square the shape encloses", HOLE_RGB),
            ],
        ),
        (
            "marks",
            [
                Key("the start shape turned exactly (Cartesian)", shade(SHAPE_RGB), "line"),
                Key("Utak: the centre of every turn", UTAK_RGB, "dot"),
            ],
        ),
    ]
    caption = (
        f"Funt's rotation (thesis appendix A.3) against TABLETOP's (III.1): each shape is turned {len(res['rows']) - 1} "
        f"times by {degrees:g}° about Utak. Funt's method moves only each square's centre and takes the square it lands "
        "in, so squares merge (area is lost) and split (holes and loose pieces appear), and the errors add up. TABLETOP "
        "turns the Cartesian polygon from its base and projects it afresh (every square it covers), so its squares at "
        "360° are the squares at 0°. sq = squares, pc = pieces. Drawn by benchmarks/bench_funt.py."
    )
    fig = figure(pic, keys, caption)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.save(path, optimize=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--figure", type=Path, default=ROOT / "docs" / "img" / "funt_rotation.png")
    ap.add_argument("--no-figure", action="store_true")
    args = ap.parse_args()
    series = [(10.0, 36, [0, 1, 2, 3, 6, 9, 18, 27, 36]), (45.0, 8, [0, 1, 2, 3, 8])]
    summary = []
    for degrees, steps, show in series:
        print(f"### {steps} turns of {degrees:g}°\n")
        results = []
        for label, world, name in shapes():
            res = run(world, name, degrees, steps)
            results.append((label, res))
            print(table(label, res, show) + "\n")
            last = res["rows"][-1]
            summary.append(
                f"{label}, {steps} x {degrees:g}°: Funt {last['funt']}/{res['start']} squares in {last['funt_pieces']} "
                f"piece{'' if last['funt_pieces'] == 1 else 's'}, IoU {last['funt_iou']:.2f}; TABLETOP {last['tab']} squares, IoU {last['tab_iou']:.2f}"
            )
        if degrees == 10.0 and not args.no_figure:
            draw_figure(results, [0, 1, 3, 9, 18, 36], degrees, args.figure)
    print("\n".join(summary))


if __name__ == "__main__":
    main()
