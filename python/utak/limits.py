"""The memory limit: work whose memory grows with the input is estimated before it starts
and refused with :class:`MemoryLimitError` above the limit, instead of failing inside the
allocator (which would abort the interpreter).

The limit is ``UTAK_MAX_MEMORY`` when set (bytes, or with a suffix ``K``, ``M``, ``G``,
``T``: ``UTAK_MAX_MEMORY=32G``), else half of the machine's memory or of the process's
address-space limit (``ulimit -v``), whichever is smaller. What is estimated, at how many
bytes per cell, is listed in ``docs/limits.md``.

Examples
--------
>>> import utak
>>> import utak.limits as limits
>>> old = limits.set_max_memory("64M")
>>> try:
...     utak.Tabletop(utak.World.predefined(0)).world.size  # 40 x 40 squares: small
... finally:
...     _ = limits.set_max_memory(old)
(40, 40)
>>> limits.parse_size("1.5G")
1610612736
"""

from __future__ import annotations

import os
import re

from utak import _core
from utak._core import MemoryLimitError

__all__ = ["MemoryLimitError", "check", "default_max_memory", "max_memory", "parse_size", "set_max_memory"]

ENV = "UTAK_MAX_MEMORY"
_UNITS = {"": 1, "B": 1, "K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}
_SIZE = re.compile(r"\s*(\d+(?:\.\d*)?|\.\d+)\s*([KMGT]?)(?:I?B)?\s*", re.IGNORECASE)
# Past this many bytes a limit means nothing (and would overflow the core's counter).
_MAX = 1 << 62


def parse_size(text: str | int) -> int:
    """Bytes from ``"8G"``, ``"512M"``, ``"1.5GiB"`` or a plain number of bytes.

    Raises
    ------
    ValueError
        Naming the text when it is not a size.
    """
    if isinstance(text, int) and not isinstance(text, bool):
        n = text
    else:
        m = _SIZE.fullmatch(str(text))
        if m is None:
            raise ValueError(f"memory size {text!r}: expected bytes or a number with K, M, G or T (e.g. 8G)")
        n = int(float(m.group(1)) * _UNITS[m.group(2).upper()])
    if not (1 << 20) <= n <= _MAX:
        raise ValueError(f"memory size {text!r}: must be between 1M and {_MAX} bytes")
    return n


def default_max_memory() -> int:
    """Half of the smaller of the machine's memory and the address-space limit."""
    sizes = []
    try:
        sizes.append(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):  # pragma: no cover - platforms without sysconf
        pass
    try:
        import resource

        soft = resource.getrlimit(resource.RLIMIT_AS)[0]
        if soft != resource.RLIM_INFINITY:
            sizes.append(soft)
    except (ImportError, ValueError, OSError):  # pragma: no cover - platforms without rlimits
        pass
    return max(1 << 20, min(sizes) // 2) if sizes else 8 << 30


def max_memory() -> int:
    """The limit in bytes."""
    return int(_core.max_memory())


def set_max_memory(nbytes: int | str) -> int:
    """Set the limit (bytes, or a size such as ``"8G"``); returns the previous one."""
    return int(_core.set_max_memory(parse_size(nbytes)))


def check(what: str, nbytes: float) -> None:
    """Raise :class:`MemoryLimitError` when ``nbytes`` is above the limit; ``what`` names
    the work in the message ("a 40 x 40 picture at scale 12")."""
    _core.check_memory(what, float(nbytes))


def _from_environment() -> None:
    text = os.environ.get(ENV)
    if text is None or not text.strip():
        set_max_memory(default_max_memory())
        return
    try:
        set_max_memory(text)
    except ValueError as e:
        raise ValueError(f"{ENV}={text!r}: {e}") from None


_from_environment()
