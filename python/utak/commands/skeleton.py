"""``utak skeleton``: the skeleton of an image file, or the scikit-image comparison."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np


def add_parser(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "skeleton",
        help="skeleton of a .npy label image (V.2), or the scikit-image comparison",
        description="Compute the SKEL-3 skeleton of a .npy image (0 free, k > 0 object k; or "
        "boolean, True free) and print its pathgraph; or, with 'compare', write the pictures "
        "and numbers of docs/skeleton.md.",
    )
    p.add_argument("image", help="a .npy file, or the word 'compare'")
    p.add_argument("--connectivity", default="8", choices=["8", "16", "euclidean"])
    p.add_argument("--algorithm", default="skel3", choices=["skel1", "skel2", "skel3"])
    p.add_argument("--bay", type=float, default=None, help="prune branches with this bay size")
    p.add_argument(
        "--without-steps",
        action="store_true",
        help="leave out the step points at the bay size (4 by default) before ridge-following, "
        "then prune at it: the skeleton SHAPE plans on",
    )
    p.add_argument("--out", default="docs/img", help="output folder for 'compare'")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from utak.skel import skeleton

    if args.image == "compare":
        from utak.skel.compare import run as compare

        for line in compare(Path(args.out), bay=4.0 if args.bay is None else args.bay):
            print(line)
        return 0
    path = Path(args.image)
    if not path.is_file():
        raise ValueError(f"image: no such file {str(path)!r}")
    img = np.load(path, allow_pickle=False)
    if not (img.dtype == np.bool_ or np.issubdtype(img.dtype, np.integer)):
        raise ValueError(
            f"image {str(path)!r}: expected a boolean free-space mask or integer labels, got dtype {img.dtype}"
        )
    conn: int | str = args.connectivity if args.connectivity == "euclidean" else int(args.connectivity)
    if args.without_steps:
        bay = 4.0 if args.bay is None else args.bay
        sk = skeleton(img, connectivity=conn, algorithm=args.algorithm, without_steps=bay)
    else:
        sk = skeleton(img, connectivity=conn, algorithm=args.algorithm)
        if args.bay is not None:
            sk = sk.prune(args.bay)
    pg = sk.pathgraph
    print(sk)
    print(f"holes {sk.holes}, free components {sk.components}")
    for k, (a, b) in enumerate(pg.edges.tolist()):
        pa, pb = sk.graph.pos[pg.vertices[[a, b]]]
        print(
            f"edge {k}: ({pa[0]:g}, {pa[1]:g}) -> ({pb[0]:g}, {pb[1]:g}) length {pg.length[k]:.2f}"
            f" left {list(pg.left(k))} right {list(pg.right(k))}"
        )
    return 0
