"""UTAK's retinal and tactile impressions per second through Python, against a numpy peer.

Run:  .venv/bin/python benchmarks/bench_senses.py  [--quick]

Prints the median time per impression through the Python API (the compiled core directly,
and through ``utak.Tabletop``), the cost of reading it as numpy arrays, and the ratio against
what a researcher would otherwise write: the 32x32 window cut from the TABLE padded with
verge and all 160 fields summed at once from an integral image (numpy, same answer).
Figures go into BENCHMARKS.md, section "UTAK's senses".
"""

from __future__ import annotations

import argparse

import numpy as np

import utak
from utak import _core

from timing import per_call

FIELDS = _core.retinal_fields()



def numpy_retina(table: np.ndarray, i: int, j: int) -> np.ndarray:
    """The peer: graylevels by numpy from the TABLE codes (uint8 (H, W))."""
    occ = table != ord(".")
    padded = np.pad(occ, 17, constant_values=True)
    win = padded[j + 2 : j + 34, i + 2 : i + 34].astype(np.int32)
    win[15, 15] = 1
    s = np.zeros((33, 33), dtype=np.int32)
    s[1:, 1:] = win.cumsum(0).cumsum(1)
    x0, y0, n = FIELDS[:, 0] + 15, FIELDS[:, 1] + 15, FIELDS[:, 2]
    k = s[y0 + n, x0 + n] - s[y0, x0 + n] - s[y0 + n, x0] + s[y0, x0]
    return np.minimum(7, 8 * k // (n * n)).astype(np.uint8)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    repeat = 2000 if ap.parse_args().quick else 20000
    t = utak.Tabletop(7)
    core = t.core
    w, h = t.size
    ui, uj = t.utak_square
    assert (numpy_retina(t.table, ui, uj) == core.retina().levels).all()
    squares = [(k * 7 % w, k * 7 // w % h) for k in range(w * h)]
    rows = {
        "core.retina()": per_call(lambda k: core.retina(), repeat),
        "Tabletop.retina()": per_call(lambda k: t.retina(), repeat),
        "core.retina().levels": per_call(lambda k: core.retina().levels, repeat),
        "core.retina().grid": per_call(lambda k: core.retina().grid, repeat),
        "core.retina_at(i, j), walking": per_call(lambda k: core.retina_at(*squares[k % len(squares)]), repeat),
        "core.tactile()": per_call(lambda k: core.tactile(), repeat),
    }
    table = t.table
    peer = per_call(lambda k: numpy_retina(table, ui, uj), max(200, repeat // 20))
    print(f"world 7 ({w}x{h}), {repeat} calls a round, median of 5 rounds")
    for name, sec in rows.items():
        print(f"  {name:32} {sec * 1e6:8.2f} us   {1 / sec:12,.0f} /s")
    print(f"  {'numpy peer (integral image)':32} {peer * 1e6:8.2f} us   {1 / peer:12,.0f} /s")
    print(f"  ratio numpy peer / core.retina().levels: {peer / rows['core.retina().levels']:.0f}x")
    big = utak.Tabletop(utak.World.from_dict(_big_world()))
    bc = big.core
    print(f"  {'core.retina(), 1024^2 TABLE':32} {per_call(lambda k: bc.retina(), repeat) * 1e6:8.2f} us")


def _big_world() -> dict:
    w = h = 1024
    rng = np.random.default_rng(1)
    objects = []
    for k in range(60):
        x, y = rng.uniform(40, w - 60, 2)
        objects.append({"name": f"o{k}", "colour": chr(ord("C") + k % 20), "movable": False,
                        "polygon": [[x, y], [x + 6, y], [x + 6, y + 3], [x, y + 3]]})
    return {"format": "utak-world/1", "name": "big", "size": [w, h],
            "verge": [[0.5, 0.5], [w - 0.5, 0.5], [w - 0.5, h - 0.5], [0.5, h - 0.5]],
            "objects": objects, "utak": {"position": [20.5, 20.5], "heading": 0.0}}


if __name__ == "__main__":
    main()
