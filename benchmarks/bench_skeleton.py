"""The skeleton against the peers a user would pick today, in one process, same images.

Run:  .venv/bin/python benchmarks/bench_skeleton.py  [--quick] [--sizes 256 1024 4096]

Images: an n x n room (outside = walls) holding 12 rectangular obstacles, the same seeded
layout scaled to each size. Timed (median of repeated runs, single thread, ns per cell of the
whole image):

- utak.skeleton: SKEL-3 heights, contacts, ridge points, ridge-following, skeletal graph and
  pathgraph (everything), serial; and with ``parallel=True``;
- the distances alone: scipy.ndimage.distance_transform_edt, OpenCV distanceTransform (L2,
  3x3 mask), and the ``edt`` package when installed;
- a skeleton graph the way users get one: skimage.morphology.medial_axis then skan's
  Skeleton + summarize (or, when skan is missing, medial_axis alone, said in the output);
- skimage.morphology.skeletonize and OpenCV ximgproc.thinning (pixels only).

Peers missing from the environment are reported as such, never guessed. Figures go into the
"## Skeleton" section of BENCHMARKS.md.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np

import utak


def room(n: int, seed: int = 0) -> np.ndarray:
    """The benchmark room: free interior, 12 rectangles, labels 1..12."""
    rng = np.random.default_rng(seed)
    img = np.zeros((n, n), dtype=np.int32)
    for k in range(12):
        y, x = (rng.random(2) * (n - n // 8)).astype(int)
        img[y : y + n // 16, x : x + n // 10] = k + 1
    return img


def timed(fn: Callable[[], Any], budget: float, min_runs: int = 3, cpu: bool = True) -> float:
    """Median seconds of repeated runs within a time budget (at least ``min_runs``).

    ``cpu=True`` measures the calling thread's CPU time (``time.thread_time``): every
    single-threaded tool here runs on the calling thread, and CPU time is what stays
    comparable on a machine shared with other jobs. The parallel variant gets wall time.
    """
    clock = time.thread_time if cpu else time.perf_counter
    times = []
    t_end = time.perf_counter() + budget
    while len(times) < min_runs or (time.perf_counter() < t_end and len(times) < 25):
        t0 = clock()
        fn()
        times.append(clock() - t0)
    return statistics.median(times)


def peers(img: np.ndarray) -> dict[str, Callable[[], Any] | str]:
    free = img == 0
    out: dict[str, Callable[[], Any] | str] = {}
    out["utak.skeleton (SKEL-3 + graph + pathgraph)"] = lambda: utak.skeleton(img).pathgraph
    out["utak.skeleton parallel=True"] = lambda: utak.skeleton(img, parallel=True).pathgraph
    try:
        from scipy import ndimage

        out["scipy distance_transform_edt"] = lambda: ndimage.distance_transform_edt(free)
    except ImportError:
        out["scipy distance_transform_edt"] = "scipy not installed"
    try:
        import cv2

        cv2.setNumThreads(1)
        f8 = free.astype(np.uint8)
        out["OpenCV distanceTransform L2 3x3"] = lambda: cv2.distanceTransform(f8, cv2.DIST_L2, 3)
        if hasattr(cv2, "ximgproc"):
            f255 = f8 * 255
            out["OpenCV ximgproc.thinning"] = lambda: cv2.ximgproc.thinning(f255)
        else:
            out["OpenCV ximgproc.thinning"] = "opencv-contrib not installed"
    except ImportError:
        out["OpenCV distanceTransform L2 3x3"] = "opencv not installed"
    try:
        import edt

        out["edt.edt"] = lambda: edt.edt(free, parallel=1)
    except ImportError:
        out["edt.edt"] = "edt not installed"
    try:
        from skimage.morphology import medial_axis, skeletonize

        try:
            import skan

            def ma_skan() -> Any:
                sk = medial_axis(free, rng=0)
                return skan.summarize(skan.Skeleton(sk), separator="_")

            out["skimage medial_axis + skan summarize"] = ma_skan
        except ImportError:
            out["skimage medial_axis + skan summarize"] = "skan not installed"
        out["skimage medial_axis alone"] = lambda: medial_axis(free, rng=0)
        out["skimage skeletonize"] = lambda: skeletonize(free)
    except ImportError:
        out["skimage medial_axis alone"] = "scikit-image not installed"
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="256^2 and 1024^2 only, short budgets")
    ap.add_argument("--sizes", type=int, nargs="*", default=None)
    ap.add_argument("--skip-slow-at", type=int, default=4096,
                    help="at this size and above, skip peers slower than 1 us/cell at 1024^2")
    args = ap.parse_args()
    sizes = args.sizes or ([256, 1024] if args.quick else [256, 1024, 4096])
    budget = 1.0 if args.quick else 3.0
    os.environ.setdefault("RAYON_NUM_THREADS", str(os.cpu_count() or 1))
    print(f"# bench_skeleton: {platform.processor() or platform.machine()}, {os.cpu_count()} cores,"
          f" numpy {np.__version__}")
    slow: set[str] = set()
    base = "utak.skeleton (SKEL-3 + graph + pathgraph)"
    for n in sizes:
        img = room(n)
        cells = n * n
        print(f"\n## {n}x{n} room, {cells} cells")
        print(f"{'tool':45s} {'ns/cell':>10s} {'vs utak':>9s}   (CPU time; parallel: wall time)")
        results: dict[str, float] = {}
        for name, fn in peers(img).items():
            if isinstance(fn, str):
                print(f"{name:45s} {'-':>10s}   ({fn})")
                continue
            if n >= args.skip_slow_at and name in slow:
                print(f"{name:45s} {'-':>10s}   (skipped: over 1 us/cell at 1024^2)")
                continue
            fn()  # warm up caches and lazy imports
            t = timed(
                fn,
                budget if n <= 1024 else budget * 2,
                min_runs=3 if n <= 1024 else 1,
                cpu="parallel" not in name,
            )
            results[name] = t
            if n == 1024 and t * 1e9 / cells > 1000:
                slow.add(name)
        for name, t in results.items():
            ratio = t / results[base] if base in results else float("nan")
            print(f"{name:45s} {t * 1e9 / cells:10.1f} {ratio:8.2f}x")


if __name__ == "__main__":
    main()
