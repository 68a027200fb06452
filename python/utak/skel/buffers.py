"""The buffers a thread keeps between skeletons.

A skeleton of an n-cell image works in about 32 bytes per cell of arrays. Allocated afresh
on every call, each page of them costs a page fault when first written, which was about a
quarter of the whole job; so a skeleton that is dropped gives its arrays to the next one
computed on the same thread (``utak_skeleton::pool`` in the Rust crate). The price is memory
held after the last skeleton is gone, at most :func:`set_buffer_limit` bytes in all threads
together (1 GiB by default; a 4096^2 skeleton uses about 530 MB). Free it with
:func:`release_buffers`.

>>> import numpy as np, utak
>>> sk = utak.skeleton(np.zeros((256, 256), dtype=bool) | True)
>>> del sk
>>> utak.skel.buffers_held() > 0
True
>>> utak.skel.release_buffers()
>>> utak.skel.buffers_held()
0
"""

from __future__ import annotations

from utak import _core


def release_buffers() -> None:
    """Free the skeleton buffers the calling thread keeps.

    >>> release_buffers()
    """
    _core.skeleton_release_buffers()


def buffers_held() -> int:
    """Bytes of skeleton buffers the calling thread keeps.

    >>> release_buffers(); buffers_held()
    0
    """
    return int(_core.skeleton_buffers_held())


def set_buffer_limit(nbytes: int) -> int:
    """Keep at most ``nbytes`` of buffers in all threads (0: none); returns the previous limit.

    Buffers already kept stay until used or released.

    >>> old = set_buffer_limit(0)
    >>> set_buffer_limit(old)
    0
    """
    if isinstance(nbytes, bool) or not isinstance(nbytes, int) or nbytes < 0:
        raise ValueError(f"nbytes: expected an int >= 0, got {nbytes!r}")
    return int(_core.skeleton_set_buffer_limit(nbytes))
