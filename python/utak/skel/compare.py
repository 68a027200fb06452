"""Side-by-side comparison with scikit-image's ``medial_axis`` and ``skeletonize``: the
numbers and pictures of ``docs/skeleton.md`` (run ``utak skeleton compare``).

scikit-image, scipy and networkx are needed here: ``pip install 'utak[compare]'``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from utak.errors import optional
from utak.skel.api import skeleton


def catalogue(n: int = 96) -> dict[str, npt.NDArray[np.int32]]:
    """The comparison images: free = 0, obstacles labelled; outside counts as obstacle."""
    out: dict[str, npt.NDArray[np.int32]] = {}
    rng = np.random.default_rng(7)
    img = np.zeros((n, n), np.int32)
    for k in range(6):
        y, x = (rng.random(2) * (n - n // 5)).astype(int)
        img[y : y + n // 8, x : x + n // 6] = k + 1
    out["room with six boxes"] = img
    yy, xx = np.mgrid[0:n, 0:n]
    t = 0.12
    u = (xx - n / 2) * np.cos(t) + (yy - n / 2) * np.sin(t)
    v = -(xx - n / 2) * np.sin(t) + (yy - n / 2) * np.cos(t)
    rot = ((np.abs(u) > 0.42 * n) | (np.abs(v) > 0.3 * n)).astype(np.int32)
    rot[(np.abs(u) < 0.1 * n) & (np.abs(v) < 0.08 * n)] = 2
    out["rotated room, one box"] = rot
    arch = np.zeros((n, n), np.int32)
    for k in range(14):
        cy, cx = rng.random(2) * n
        r = 2 + rng.random() * n / 12
        arch[(yy - cy) ** 2 + (xx - cx) ** 2 <= r * r] = k + 1
    out["archipelago of discs"] = arch
    maze = np.ones((n, n), np.int32)
    cells = n // 8
    maze_cells = np.zeros((cells, cells), bool)
    stack = [(0, 0)]
    maze_cells[0, 0] = True
    while stack:
        cy, cx = stack[-1]
        nbrs = [
            (cy + dy, cx + dx)
            for dy, dx in ((0, 1), (1, 0), (0, -1), (-1, 0))
            if 0 <= cy + dy < cells and 0 <= cx + dx < cells and not maze_cells[cy + dy, cx + dx]
        ]
        if not nbrs:
            stack.pop()
            continue
        ny, nx_ = nbrs[int(rng.integers(len(nbrs)))]
        maze_cells[ny, nx_] = True
        y0, y1 = sorted((cy, ny))
        x0, x1 = sorted((cx, nx_))
        maze[8 * y0 + 2 : 8 * y1 + 7, 8 * x0 + 2 : 8 * x1 + 7] = 0
        stack.append((ny, nx_))
    out["maze (corridors of width 5)"] = maze
    noise = (np.random.default_rng(0).random((n, n)) < 0.03).astype(np.int32)
    out["scattered single cells (3%)"] = noise
    return out


def pixel_stats(sk: npt.NDArray[np.bool_]) -> dict[str, int]:
    """Components, independent cycles and end pixels of a pixel skeleton (8-connected)."""
    from scipy import ndimage  # type: ignore[import-untyped]
    from skimage.measure import euler_number

    _, comps = ndimage.label(sk, structure=np.ones((3, 3)))
    cycles = comps - int(euler_number(sk, connectivity=2))
    nb = ndimage.convolve(sk.astype(int), np.ones((3, 3), int), mode="constant") - 1
    ends = int((sk & (nb == 1)).sum())
    return {"components": int(comps), "cycles": int(cycles), "ends": ends}


def mean_distance(a: npt.NDArray[np.float64], b: npt.NDArray[np.float64]) -> tuple[float, float]:
    """Symmetric mean and Hausdorff distance between two point sets (x, y)."""
    from scipy.spatial import cKDTree  # type: ignore[import-untyped]

    if len(a) == 0 or len(b) == 0:
        return (float("nan"), float("nan"))
    da = cKDTree(b).query(a)[0]
    db = cKDTree(a).query(b)[0]
    return (float((da.mean() + db.mean()) / 2), float(max(da.max(), db.max())))


def compare(img: npt.NDArray[np.int32], bay: float = 4.0) -> dict[str, Any]:
    """Our skeleton (unpruned and pruned) against medial_axis and skeletonize on one image."""
    from scipy import ndimage  # type: ignore[import-untyped]
    from skimage.morphology import medial_axis, skeletonize

    free = img == 0
    # scikit-image treats outside the array as background only if we pad it.
    pad = np.pad(free, 1)
    ma = medial_axis(pad, rng=0)[1:-1, 1:-1]
    sz = skeletonize(pad)[1:-1, 1:-1]
    ours = skeleton(img)
    pruned = ours.prune(bay)
    _, free_comps = ndimage.label(free, structure=np.ones((3, 3)))
    res: dict[str, Any] = {"free components": int(free_comps), "holes": ours.holes}
    for name, s in (("utak", ours), (f"utak pruned (bay {bay:g})", pruned)):
        import networkx as nx  # type: ignore[import-untyped]

        g = s.graph.to_networkx()
        deg = s.pathgraph.degrees()
        res[name] = {
            "components": nx.number_connected_components(g),
            "cycles": len(nx.cycle_basis(g)),
            "ends": int((deg == 1).sum()),
        }
    res["medial_axis"] = pixel_stats(ma)
    res["skeletonize"] = pixel_stats(sz)
    pts = pruned.graph.pos
    ma_pts = np.argwhere(ma)[:, ::-1].astype(float)
    sz_pts = np.argwhere(sz)[:, ::-1].astype(float)
    res["distance utak-medial_axis (mean, max)"] = mean_distance(pts, ma_pts)
    res["distance utak-skeletonize (mean, max)"] = mean_distance(pts, sz_pts)
    res["_pictures"] = (ours, pruned, ma, sz)
    return res


OBSTACLE_RGB = (70, 70, 80)
FREE_RGB = (235, 235, 228)
SKELETON_RGB = (200, 30, 30)
VERTEX_RGB = (20, 90, 200)


def figure(img: npt.NDArray[np.int32], res: dict[str, Any], scale: int = 3, legend: bool = True) -> Any:
    """Four panels side by side: utak, utak pruned, medial_axis, skeletonize (obstacles dark,
    skeleton red, the pathgraph's vertices blue), each titled, with the key under them."""
    from PIL import Image

    from utak.render import Key, figure as compose

    pic = Image.fromarray(_panels(img, res, scale))
    if not legend:
        return pic
    pruned = next((k for k in res if k.startswith("utak pruned")), "utak pruned")
    pw, gap = 2 * img.shape[1] * scale, 6
    names = ["utak: SKEL-3 skeletal graph", f"{pruned}", "scikit-image medial_axis", "scikit-image skeletonize"]
    titles = [(k * (pw + gap), k * (pw + gap) + pw, n) for k, n in enumerate(names)]
    keys = [
        (
            "",
            [
                Key("free", FREE_RGB, "fill", (200, 200, 200)),
                Key("obstacle", OBSTACLE_RGB),
                Key("skeleton (graph points or pixels)", SKELETON_RGB),
                Key("pathgraph vertex: junction or end (utak only)", VERTEX_RGB),
            ],
        )
    ]
    # The four panels are shown scaled down to a page's width: text in proportion to a panel.
    return compose(pic, keys, titles=titles, size=max(14, pw // 22))


def picture(img: npt.NDArray[np.int32], res: dict[str, Any], path: Path, scale: int = 3) -> None:
    """Write :func:`figure` to ``path`` (PNG)."""
    figure(img, res, scale).save(path)


def _panels(img: npt.NDArray[np.int32], res: dict[str, Any], scale: int) -> npt.NDArray[np.uint8]:
    ours, pruned, ma, sz = res["_pictures"]
    h, w = img.shape
    base = np.where(img[..., None] > 0, np.array(OBSTACLE_RGB), np.array(FREE_RGB))
    panels = []
    for kind, sk in (("graph", ours), ("graph", pruned), ("pixels", ma), ("pixels", sz)):
        big = np.repeat(np.repeat(base, 2 * scale, 0), 2 * scale, 1).astype(np.uint8)
        if kind == "graph":
            xy = np.rint(sk.graph.pos * 2 * scale + scale).astype(int)
            for dy in range(-1, 2):
                for dx in range(-1, 2):
                    big[np.clip(xy[:, 1] + dy, 0, 2 * h * scale - 1), np.clip(xy[:, 0] + dx, 0, 2 * w * scale - 1)] = SKELETON_RGB
            v = sk.graph.pos[sk.pathgraph.vertices]
            vxy = np.rint(v * 2 * scale + scale).astype(int)
            for dy in range(-3, 4):
                for dx in range(-3, 4):
                    big[np.clip(vxy[:, 1] + dy, 0, 2 * h * scale - 1), np.clip(vxy[:, 0] + dx, 0, 2 * w * scale - 1)] = VERTEX_RGB
        else:
            mask = np.repeat(np.repeat(sk, 2 * scale, 0), 2 * scale, 1)
            big[mask] = SKELETON_RGB
        panels.append(big)
        panels.append(np.full((big.shape[0], 6, 3), 255, np.uint8))
    return np.ascontiguousarray(np.concatenate(panels[:-1], 1))


def run(out_dir: Path, n: int = 96, bay: float = 4.0) -> list[str]:
    """Write one PNG per catalogue image into ``out_dir`` and return report lines."""
    for module in ("skimage", "scipy", "networkx"):
        optional(module, "compare", "the skeleton comparison")
    out_dir.mkdir(parents=True, exist_ok=True)
    lines = []
    for k, (name, img) in enumerate(catalogue(n).items()):
        res = compare(img, bay)
        path = out_dir / f"skeleton_compare_{k}.png"
        picture(img, res, path)
        lines.append(f"### {name} ({n}x{n}): {path.name}")
        lines.append(f"free components {res['free components']}, holes {res['holes']}")
        for tool in ("utak", f"utak pruned (bay {bay:g})", "medial_axis", "skeletonize"):
            st = res[tool]
            lines.append(f"  {tool:22s} components {st['components']:3d}  cycles {st['cycles']:3d}  ends {st['ends']:4d}")
        for key in ("distance utak-medial_axis (mean, max)", "distance utak-skeletonize (mean, max)"):
            m, x = res[key]
            lines.append(f"  {key}: {m:.2f}, {x:.2f}")
    return lines
