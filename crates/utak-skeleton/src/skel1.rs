//! SKEL-1: Montanari's two raster passes (V.2.3, figure V.6) and its skeleton points.
//!
//! The forward scan uses only UPPER links, the backward scan adds LOWER links; after the two
//! scans every cell holds its exact distance ("height") to the nearest obstacle cell on the
//! network. SKEL-1's skeleton points are the free cells that lie on no other cell's
//! fall-line.
use crate::arith::Exact;
use crate::grid::{Connectivity, Grid, Link, LOWER16X, LOWER8, UPPER16X, UPPER8};

/// Heights of every padded cell, exact and as floats (`inf` never survives on a free cell,
/// since the outside counts as obstacle).
///
/// ```
/// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights};
/// let g = Grid::from_labels(&[0; 9], 3, 3).unwrap();
/// let h = Heights::compute(&g, Connectivity::C8);
/// assert_eq!(h.value[g.index(1, 1)], 2.0);
/// ```
#[derive(Clone, Debug)]
pub struct Heights {
    /// Exact height per padded cell.
    pub exact: Vec<Exact>,
    /// Float height per padded cell.
    pub value: Vec<f64>,
}

/// The UPPER and LOWER links of a network.
///
/// ```
/// use utak_skeleton::{grid::Connectivity, skel1::links};
/// assert_eq!(links(Connectivity::C16).0.len(), 8);
/// ```
pub fn links(conn: Connectivity) -> (Vec<Link>, Vec<Link>) {
    let mut up = UPPER8.to_vec();
    let mut lo = LOWER8.to_vec();
    if conn == Connectivity::C16 {
        up.extend_from_slice(&UPPER16X);
        lo.extend_from_slice(&LOWER16X);
    }
    (up, lo)
}

/// Link offsets as padded-index deltas with their exact and float lengths.
pub(crate) fn offsets(g: &Grid, ls: &[Link]) -> Vec<(isize, Exact, f64)> {
    ls.iter()
        .map(|&(dx, dy, t)| {
            let e = Exact::new(t[0], t[1], t[2]);
            (dy as isize * g.pw as isize + dx as isize, e, e.value())
        })
        .collect()
}

impl Heights {
    /// Steps 1 and 2 of SKEL-1 on the 8- or 16-connected network.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights};
    /// let g = Grid::from_labels(&[0; 25], 5, 5).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C16);
    /// assert_eq!(h.value[g.index(2, 2)], 3.0);
    /// ```
    pub fn compute(g: &Grid, conn: Connectivity) -> Heights {
        assert!(conn != Connectivity::Euclidean, "Euclidean heights come from crate::euclid");
        let n = g.labels.len();
        let mut exact = vec![Exact::ZERO; n];
        let mut value = vec![0.0f64; n];
        let (up, lo) = links(conn);
        let up = offsets(g, &up);
        let lo = offsets(g, &lo);
        for p in g.interior() {
            if g.labels[p] == 0 {
                value[p] = f64::INFINITY;
            }
        }
        let fast = conn == Connectivity::C8;
        for j in 0..g.h {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in row..row + g.w {
                if g.labels[p] == 0 {
                    if fast {
                        relax8(&mut exact, &mut value, p, &up);
                    } else {
                        relax(&mut exact, &mut value, p, &up);
                    }
                }
            }
        }
        for j in (0..g.h).rev() {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in (row..row + g.w).rev() {
                if g.labels[p] == 0 {
                    if fast {
                        relax8(&mut exact, &mut value, p, &lo);
                    } else {
                        relax(&mut exact, &mut value, p, &lo);
                    }
                }
            }
        }
        Heights { exact, value }
    }
}

/// [`relax`] for the 8-connected network, where the float comparison alone is exact: two
/// different values `a + b*sqrt2` with `|a|, |b| < 2^21` differ by at least
/// `1 / (|a| + |b|*sqrt2) > 1.6e-7` (since `a^2 - 2b^2` is a non-zero integer), while every
/// float here is within a few ulps (below 1e-9) of its exact value, because it is recomputed
/// from the exact coefficients at each cell.
#[inline]
fn relax8(exact: &mut [Exact], value: &mut [f64], p: usize, ls: &[(isize, Exact, f64)]) {
    let mut bv = value[p];
    let mut best = usize::MAX;
    for (k, &(off, _, tv)) in ls.iter().enumerate() {
        let cv = value[(p as isize + off) as usize] + tv;
        if cv < bv {
            bv = cv;
            best = k;
        }
    }
    if best != usize::MAX {
        let (off, t, _) = ls[best];
        let e = exact[(p as isize + off) as usize].add(&t);
        exact[p] = e;
        value[p] = e.value();
    }
}

/// `D(p) = min(D(p), min T + D(q))` over the given links, decided exactly.
#[inline]
fn relax(exact: &mut [Exact], value: &mut [f64], p: usize, ls: &[(isize, Exact, f64)]) {
    let mut be = exact[p];
    let mut bv = value[p];
    for &(off, t, tv) in ls {
        let q = (p as isize + off) as usize;
        let qv = value[q];
        if qv == f64::INFINITY {
            continue;
        }
        let cv = qv + tv;
        if cv < bv - 1e-7 {
            be = exact[q].add(&t);
            bv = be.value();
        } else if cv < bv + 1e-7 {
            let ce = exact[q].add(&t);
            if ce.cmp_exact(&be).is_lt() {
                be = ce;
                bv = be.value();
            }
        }
    }
    exact[p] = be;
    value[p] = bv;
}

/// Step 3 of SKEL-1: free cells on no other cell's fall-line, i.e. with no neighbour `k`
/// such that `D(k) = T(p, k) + D(p)` exactly. Returns a mask over padded cells.
///
/// ```
/// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::{Heights, skel1_points}};
/// let g = Grid::from_labels(&[0; 9], 3, 3).unwrap();
/// let h = Heights::compute(&g, Connectivity::C8);
/// let s = skel1_points(&g, &h, Connectivity::C8);
/// assert!(s[g.index(1, 1)] && !s[g.index(0, 1)]);
/// ```
pub fn skel1_points(g: &Grid, h: &Heights, conn: Connectivity) -> Vec<bool> {
    let (up, lo) = links(conn);
    let mut all = offsets(g, &up);
    all.extend(offsets(g, &lo));
    let mut out = vec![false; g.labels.len()];
    for p in g.interior() {
        if g.labels[p] != 0 {
            continue;
        }
        let dp = h.exact[p];
        out[p] = !all.iter().any(|&(off, t, _)| {
            let k = (p as isize + off) as usize;
            g.labels[k] == 0 && h.exact[k] == dp.add(&t)
        });
    }
    out
}
