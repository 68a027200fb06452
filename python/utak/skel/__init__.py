"""The digital skeleton of free space: SKEL-1, SKEL-2, SKEL-3, ridge-following, the skeletal
graph and the pathgraph (Rowat 1979, chapter V.2-V.3).

The entry point is :func:`skeleton`; see ``docs/skeleton.md``.
"""

from utak.skel.api import Skeleton, skeleton
from utak.skel.buffers import buffers_held, release_buffers, set_buffer_limit
from utak.skel.graphs import PathGraph, SkeletalGraph

__all__ = [
    "PathGraph",
    "SkeletalGraph",
    "Skeleton",
    "buffers_held",
    "release_buffers",
    "set_buffer_limit",
    "skeleton",
]
