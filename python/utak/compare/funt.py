"""Funt's rotation on a purely digital representation (thesis II.4.7 and appendix A.3).

WHISPER [Funt 1976] keeps a shape only as squares of an array (its retina): no Cartesian
representation beside them. A rotation ``rho = (C, alpha)`` maps every square ``Q`` of a
situation independently: the centre ``P`` of ``Q`` is rotated about ``C`` by ``alpha`` to
``P'``, and the square that contains ``P'`` is the image square ``R`` of ``Q``. The new
situation is the set of all image squares. Two squares may map onto one (a *merge*: area is
lost) and two adjacent squares may map onto squares no longer adjacent (a *split*: holes and
gaps appear). Appendix A.3 proves that a sequence of rotations can collapse any situation to
one square (the collapsing theorem) or spread it arbitrarily thin (the spreading theorem), and
concludes that "Funt's object rotation scheme cannot work"; II.4.7 says that "after a few
simulated motions the depiction of an object on the array disintegrates into a multitude of
small isolated pieces". TABLETOP's answer (III.1) is to keep the Cartesian representation and
derive the squares from it after every action (see ``docs/compare.md``).

Conventions are the project's (SPEC §1): ``mask[j, i]`` is square ``(i, j)``, covering
``[i, i+1] x [j, j+1]`` (column ``i`` east, row ``j`` north), and a positive angle turns
clockwise, as :meth:`utak.Tabletop.turn` does.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

__all__ = ["FuntRotation", "exact_rotation", "funt_rotate", "funt_sequence"]

#: A rotated centre within this distance of a square's edge is taken to lie on the edge.
SNAP = 1e-9

# The four neighbour offsets (di, dj) that visit every 8-adjacent pair of squares once.
_HALF_NEIGHBOURS = ((1, 0), (0, 1), (1, 1), (1, -1))


@dataclass(frozen=True)
class FuntRotation:
    """One rotation of a situation by :func:`funt_rotate`.

    Attributes
    ----------
    mask : ndarray of bool, (H, W)
        The new situation SIT2: the image squares that lie on the array.
    sources : ndarray of int, (n, 2)
        The squares ``(i, j)`` of SIT1, in row-major order (``np.nonzero`` order).
    targets : ndarray of int, (n, 2)
        The image square ``(i, j)`` of each source square (possibly off the array).
    merged : int
        Squares lost to merges: images on the array that fell on a square another image had
        already claimed (``n - dropped - mask.sum()``).
    dropped : int
        Squares whose image fell off the array.
    splits : int
        Pairs of 8-adjacent squares of SIT1 whose images are no longer 8-adjacent (their
        axis distance, ``max(|di|, |dj|)``, is 2 or more): the thesis's splits.
    """

    mask: npt.NDArray[np.bool_]
    sources: npt.NDArray[np.int64]
    targets: npt.NDArray[np.int64]
    merged: int
    dropped: int
    splits: int

    @property
    def area(self) -> int:
        """Squares of the new situation."""
        return int(self.mask.sum())


def _rotation(angle: float) -> tuple[float, float]:
    c, s = math.cos(angle), math.sin(angle)
    # Snapped as TABLETOP snaps directions, so quarter turns are exact.
    c, s = (round(c) if abs(c - round(c)) < 1e-15 else c), (round(s) if abs(s - round(s)) < 1e-15 else s)
    return float(c), float(s)


def funt_rotate(mask: npt.ArrayLike, centre: tuple[float, float], angle: float) -> FuntRotation:
    """Rotate a situation of squares the way WHISPER does: each square's centre about
    ``centre`` by ``angle``, then re-digitised to the square that contains it.

    Parameters
    ----------
    mask : array_like of bool, (H, W)
        The situation SIT1: ``mask[j, i]`` is True where square ``(i, j)`` belongs to it.
    centre : (float, float)
        The centre of rotation ``C`` in TABLE units (square ``(i, j)`` covers
        ``[i, i+1] x [j, j+1]``; the centre of square ``(i, j)`` is ``(i + 0.5, j + 0.5)``).
    angle : float
        Radians, positive clockwise (the project's turns).

    Returns
    -------
    FuntRotation
        The new situation (``.mask``, the same shape as ``mask``) and the record of what
        happened: each square's image (``.sources``, ``.targets``) and the counts of merges,
        of squares dropped off the array and of splits.

    Notes
    -----
    Steps, for all squares at once: the centre ``P = (i + 1/2, j + 1/2)`` of each square;
    ``P' = C + R(alpha) (P - C)`` with the clockwise rotation
    ``R(alpha) (dx, dy) = (dx cos a + dy sin a, -dx sin a + dy cos a)``; the image square
    ``(floor(P'x), floor(P'y))``. A ``P'`` on an edge (within :data:`SNAP`) belongs to the
    square north or east of it: squares are half-open, ``[i, i+1) x [j, j+1)``, as Utak's
    own square is (SPEC §2). Cosines and sines within 1e-15 of 0 or ±1 are snapped, so a
    quarter turn about a square's centre or corner is an exact permutation of squares.

    Array policy: the new situation has the shape of the old one. Images off the array are
    dropped and counted in ``.dropped`` (their squares are still listed in ``.targets``);
    pad the array (``np.pad``) when nothing may fall off.

    Only the centre of each square is moved, so the image can hold fewer squares than the
    source (merges) and gaps where there were none (splits): the lemmas of A.3.

    References
    ----------
    Rowat (1979), appendix A.3 "On Funt's rigid shape rotation algorithm" (the definition of
    a rotation, the merge and split lemmas, the collapsing and spreading theorems) and II.4.7;
    Funt (1976), WHISPER, UBC technical report 76-09.

    Examples
    --------
    Two edge-adjacent squares, turned 45 degrees, merge into one (figure A3.1):

    >>> two = np.zeros((3, 4), bool)
    >>> two[1, 1:3] = True
    >>> r = funt_rotate(two, (2.0, 1.0), math.pi / 4)
    >>> r.targets.tolist(), r.area, r.merged
    ([[2, 1], [2, 1]], 1, 1)

    A quarter turn about a square's centre is exact; a 45-degree turn of a solid block
    opens holes (a split) and loses squares:

    >>> block = np.zeros((9, 9), bool)
    >>> block[2:7, 2:7] = True
    >>> q = funt_rotate(block, (4.5, 4.5), math.pi / 2)
    >>> bool((q.mask == block).all()), q.merged
    (True, 0)
    >>> d = funt_rotate(block, (4.5, 4.5), math.pi / 4)
    >>> d.area < 25, d.merged, d.splits > 0
    (True, 4, True)
    """
    m = np.asarray(mask)
    if m.ndim != 2:
        raise ValueError(f"mask: expected a 2-D array, got {m.ndim} dimensions")
    if m.dtype != np.bool_:
        raise ValueError(f"mask: expected a boolean array, got dtype {m.dtype}")
    try:
        cx, cy = (float(v) for v in centre)
    except (TypeError, ValueError):
        raise ValueError(f"centre: expected (x, y), got {centre!r}") from None
    a = float(angle)
    if not (math.isfinite(cx) and math.isfinite(cy) and math.isfinite(a)):
        raise ValueError(f"centre {centre!r} and angle {angle!r} must be finite numbers")
    h, w = m.shape
    jj, ii = np.nonzero(m)
    sources = np.stack([ii, jj], axis=1).astype(np.int64)
    c, s = _rotation(a)
    dx, dy = ii + 0.5 - cx, jj + 0.5 - cy
    px = cx + dx * c + dy * s
    py = cy - dx * s + dy * c
    ti = np.floor(np.round(px / SNAP) * SNAP).astype(np.int64)
    tj = np.floor(np.round(py / SNAP) * SNAP).astype(np.int64)
    targets = np.stack([ti, tj], axis=1)
    on = (ti >= 0) & (ti < w) & (tj >= 0) & (tj < h)
    out = np.zeros((h, w), dtype=bool)
    out[tj[on], ti[on]] = True
    dropped = int(len(ti) - on.sum())
    merged = int(on.sum() - out.sum())
    return FuntRotation(out, sources, targets, merged, dropped, _splits(m, targets))


def exact_rotation(mask: npt.ArrayLike, centre: tuple[float, float], angle: float) -> npt.NDArray[np.bool_]:
    """The reference Funt's rotation is measured against: the shape (the union of the squares
    of ``mask``) turned exactly about ``centre`` by ``angle``, then digitised once, at the
    centres of the array's squares.

    This is what a Cartesian representation gives when it is rotated exactly and projected
    afresh after every motion (sampling each square at its centre, so that the area is kept
    on average; TABLETOP's own projection claims every square the shape touches).

    Parameters
    ----------
    mask : array_like of bool, (H, W)
        The shape: ``mask[j, i]`` is square ``(i, j)``.
    centre : (float, float)
        The centre of rotation in TABLE units.
    angle : float
        Radians, positive clockwise.

    Returns
    -------
    ndarray of bool, (H, W)
        True where the centre of square ``(i, j)`` lies in the rotated shape (a centre on the
        shape's boundary counts by the half-open rule of :func:`funt_rotate`, applied to the
        centre turned back).

    Notes
    -----
    Each square's centre ``P`` of the array is turned back, ``P0 = C + R(-alpha) (P - C)``,
    and the square is in when ``P0`` lies in a square of ``mask``: the inverse of
    :func:`funt_rotate`'s mapping. Rotating back by the whole angle of a sequence, from the
    first situation, never accumulates error.

    References
    ----------
    Rowat (1979), III.1.2 (the base and rotated base representations: "the Cartesian
    representation of a movable object cannot deform"), appendix A.3.

    Examples
    --------
    >>> bar = np.zeros((5, 5), bool)
    >>> bar[2, 1:4] = True
    >>> exact_rotation(bar, (2.5, 2.5), math.pi / 4).astype(int)[::-1]
    array([[0, 0, 0, 0, 0],
           [0, 1, 0, 0, 0],
           [0, 0, 1, 0, 0],
           [0, 0, 0, 1, 0],
           [0, 0, 0, 0, 0]])
    """
    m = np.asarray(mask)
    if m.ndim != 2 or m.dtype != np.bool_:
        raise ValueError(f"mask: expected a 2-D boolean array, got {m.ndim} dimensions of {m.dtype}")
    cx, cy = (float(v) for v in centre)
    if not (math.isfinite(cx) and math.isfinite(cy) and math.isfinite(float(angle))):
        raise ValueError(f"centre {centre!r} and angle {angle!r} must be finite numbers")
    h, w = m.shape
    c, s = _rotation(-float(angle))
    jj, ii = np.mgrid[0:h, 0:w]
    dx, dy = ii + 0.5 - cx, jj + 0.5 - cy
    i0 = np.floor(np.round((cx + dx * c + dy * s) / SNAP) * SNAP).astype(np.int64)
    j0 = np.floor(np.round((cy - dx * s + dy * c) / SNAP) * SNAP).astype(np.int64)
    on = (i0 >= 0) & (i0 < w) & (j0 >= 0) & (j0 < h)
    out = np.zeros((h, w), dtype=bool)
    out[on] = m[j0[on], i0[on]]
    return out


def _splits(mask: npt.NDArray[np.bool_], targets: npt.NDArray[np.int64]) -> int:
    """8-adjacent pairs of squares of ``mask`` whose ``targets`` are 2 or more apart."""
    h, w = mask.shape
    index = np.full((h, w), -1, dtype=np.int64)
    index[mask] = np.arange(int(mask.sum()))
    total = 0
    for di, dj in _HALF_NEIGHBOURS:
        # Pairs (i, j) and (i + di, j + dj), both in the mask.
        j0, j1 = max(0, -dj), min(h, h - dj)
        a = index[j0:j1, 0 : w - di]
        b = index[j0 + dj : j1 + dj, di:w]
        both = (a >= 0) & (b >= 0)
        gap = np.abs(targets[a[both]] - targets[b[both]]).max(axis=1, initial=0)
        total += int((gap >= 2).sum())
    return total


def funt_sequence(mask: npt.ArrayLike, rotations: Iterable[tuple[Sequence[float], float]]) -> list[FuntRotation]:
    """Apply a sequence of rotations ``(centre, angle)`` in succession (A.3's "final
    situation" is the last one's ``.mask``).

    Parameters
    ----------
    mask : array_like of bool, (H, W)
        The initial situation.
    rotations : iterable of (centre, angle)
        Each as for :func:`funt_rotate`.

    Returns
    -------
    list of FuntRotation
        One per rotation; each starts from the previous one's mask.

    References
    ----------
    Rowat (1979), appendix A.3.

    Examples
    --------
    Eight turns of 45 degrees about a square's centre, one full revolution:

    >>> block = np.zeros((11, 11), bool)
    >>> block[3:8, 3:8] = True
    >>> steps = funt_sequence(block, [((5.5, 5.5), math.pi / 4)] * 8)
    >>> [r.area for r in steps]
    [21, 21, 21, 21, 21, 21, 21, 21]
    >>> bool((steps[-1].mask == block).all())
    False
    """
    out: list[FuntRotation] = []
    current = np.asarray(mask)
    for centre, angle in rotations:
        r = funt_rotate(current, (float(centre[0]), float(centre[1])), angle)
        out.append(r)
        current = r.mask
    return out
