"""Timing helpers shared by the benchmark scripts (run them as ``python benchmarks/<script>``)."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def per_call(fn: Callable[[int], object], repeat: int, rounds: int = 5) -> float:
    """Median over ``rounds`` of the mean seconds per call of ``fn(k)``, k = 0..repeat-1."""
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        for k in range(repeat):
            fn(k)
        times.append((time.perf_counter() - t0) / repeat)
    return statistics.median(times)
