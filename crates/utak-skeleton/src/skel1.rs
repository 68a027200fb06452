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
/// assert_eq!(h.exact(g.index(1, 1)), utak_skeleton::arith::Exact::new(2, 0, 0));
/// ```
#[derive(Clone, Debug)]
pub struct Heights {
    /// Float height per padded cell (the value of the exact height, correctly rounded).
    pub value: Vec<f64>,
    exact: ExactHeights,
}

/// How the exact heights are held: whole, or (the fused 8-connected scans) as the number
/// `b` of diagonal links alone, `a` being the float less `b * sqrt2`, rounded (the float is
/// within 1e-11 of `a + b * sqrt2`): 2 bytes per cell instead of 12.
#[derive(Clone, Debug)]
enum ExactHeights {
    Whole(Vec<Exact>),
    Diagonals(Vec<u16>),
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

impl Drop for Heights {
    fn drop(&mut self) {
        match &mut self.exact {
            ExactHeights::Whole(e) => crate::pool::give(std::mem::take(e)),
            ExactHeights::Diagonals(d) => crate::pool::give(std::mem::take(d)),
        }
        crate::pool::give(std::mem::take(&mut self.value));
    }
}

impl Heights {
    /// Heights held whole.
    pub(crate) fn whole(exact: Vec<Exact>, value: Vec<f64>) -> Heights {
        Heights { value, exact: ExactHeights::Whole(exact) }
    }

    /// 8-connected heights held as their floats and numbers of diagonal links.
    pub(crate) fn octile(diagonals: Vec<u16>, value: Vec<f64>) -> Heights {
        Heights { value, exact: ExactHeights::Diagonals(diagonals) }
    }

    /// The exact height of padded cell `p`.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, arith::Exact};
    /// let g = Grid::from_labels(&[0; 25], 5, 5).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C16);
    /// assert_eq!(h.exact(g.index(2, 2)), Exact::new(3, 0, 0));
    /// ```
    #[inline]
    pub fn exact(&self, p: usize) -> Exact {
        match &self.exact {
            ExactHeights::Whole(e) => e[p],
            ExactHeights::Diagonals(d) => {
                let b = d[p] as i32;
                let a = (self.value[p] - b as f64 * crate::arith::SQRT2).round() as i32;
                Exact::new(a, b, 0)
            }
        }
    }

    /// The exact heights of all padded cells.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights};
    /// let g = Grid::from_labels(&[0; 4], 4, 1).unwrap();
    /// assert_eq!(Heights::compute(&g, Connectivity::C8).exact_all().len(), g.labels.len());
    /// ```
    pub fn exact_all(&self) -> Vec<Exact> {
        (0..self.value.len()).map(|p| self.exact(p)).collect()
    }

    /// The exact heights as a slice: borrowed where they are held whole, else built.
    pub(crate) fn exact_whole(&self) -> std::borrow::Cow<'_, [Exact]> {
        match &self.exact {
            ExactHeights::Whole(e) => std::borrow::Cow::Borrowed(e),
            ExactHeights::Diagonals(_) => std::borrow::Cow::Owned(self.exact_all()),
        }
    }

    /// The exact heights as a slice, where they are held whole (the scans of this module).
    fn exact_slice(&self) -> &[Exact] {
        match &self.exact {
            ExactHeights::Whole(e) => e,
            ExactHeights::Diagonals(_) => unreachable!("the fused scans' heights are not held whole"),
        }
    }
    /// Steps 1 and 2 of SKEL-1 on the 8- or 16-connected network.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights};
    /// let g = Grid::from_labels(&[0; 25], 5, 5).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C16);
    /// assert_eq!(h.value[g.index(2, 2)], 3.0);
    /// ```
    pub fn compute(g: &Grid, conn: Connectivity) -> Heights {
        Heights::compute_with(g, conn, |_, _| {})
    }

    /// [`Heights::compute`], calling `final_at(exact, p)` in the backward scan as soon as
    /// free cell `p`'s height is final (so are those of every cell after it in raster order),
    /// which lets SKEL-2's contact unions over LOWER links run in the same scan, as the
    /// thesis writes the algorithm.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights};
    /// let g = Grid::from_labels(&[0; 6], 3, 2).unwrap();
    /// let mut order = Vec::new();
    /// Heights::compute_with(&g, Connectivity::C8, |_, p| order.push(p));
    /// assert_eq!(order.len(), 6);
    /// ```
    pub fn compute_with(
        g: &Grid,
        conn: Connectivity,
        final_at: impl FnMut(&[Exact], usize),
    ) -> Heights {
        let (mut h, stale) = Heights::scan(g, conn, final_at);
        if stale {
            h.refresh(g);
        }
        h
    }

    /// The two scans of [`Heights::compute_with`]; when the second value is `true` the floats
    /// of free cells are still the ones carried along the scans (within the error bound of
    /// `relax8`, so every decision taken on them is exact, but not bit-equal to the
    /// coefficients' value) and the caller must [`Heights::refresh`] them, which the fused
    /// contact scan does on its way, sparing a pass over both arrays.
    pub(crate) fn scan(
        g: &Grid,
        conn: Connectivity,
        mut final_at: impl FnMut(&[Exact], usize),
    ) -> (Heights, bool) {
        assert!(conn != Connectivity::Euclidean, "Euclidean heights come from crate::euclid");
        let n = g.labels.len();
        let mut exact = zeroed_exact(n);
        let mut value = vec![0.0f64; n];
        let (up, lo) = links(conn);
        let up = offsets(g, &up);
        let lo = offsets(g, &lo);
        // The float-only relaxation keeps its exactness argument for images whose sides add
        // up to less than 2^15 (see `relax8`).
        let fast = conn == Connectivity::C8 && g.w + g.h < (1 << 15);
        let pad = crate::grid::PAD;
        let row = |j: usize| (j + pad) * g.pw + pad;
        if fast {
            // Two rows at once, the second two cells behind the first: the two dependency
            // chains (each cell waits for its west or east neighbour) then overlap.
            let mut j = 0;
            while j < g.h {
                let (r0, r1, two) = (row(j), row(j + 1), j + 1 < g.h);
                for k in 0..g.w + 2 {
                    if k < g.w && g.labels[r0 + k] == 0 {
                        relax8::<true>(&mut exact, &mut value, r0 + k, &up);
                    }
                    if two && k >= 2 && g.labels[r1 + k - 2] == 0 {
                        relax8::<true>(&mut exact, &mut value, r1 + k - 2, &up);
                    }
                }
                j += 2;
            }
            let mut j = g.h as isize - 1;
            while j >= 0 {
                let (r0, two) = (row(j as usize), j >= 1);
                let r1 = if two { row(j as usize - 1) } else { 0 };
                for k in (0..g.w + 2).rev() {
                    if k >= 2 && g.labels[r0 + k - 2] == 0 {
                        relax8::<false>(&mut exact, &mut value, r0 + k - 2, &lo);
                        final_at(&exact, r0 + k - 2);
                    }
                    if two && k < g.w && g.labels[r1 + k] == 0 {
                        relax8::<false>(&mut exact, &mut value, r1 + k, &lo);
                        final_at(&exact, r1 + k);
                    }
                }
                j -= 2;
            }
        } else {
            for p in g.interior() {
                if g.labels[p] == 0 {
                    value[p] = f64::INFINITY;
                }
            }
            for j in 0..g.h {
                for p in row(j)..row(j) + g.w {
                    if g.labels[p] == 0 {
                        relax(&mut exact, &mut value, p, &up);
                    }
                }
            }
            for j in (0..g.h).rev() {
                for p in (row(j)..row(j) + g.w).rev() {
                    if g.labels[p] == 0 {
                        relax(&mut exact, &mut value, p, &lo);
                        final_at(&exact, p);
                    }
                }
            }
        }
        // `relax` stores the coefficients' value, so only the fast scans leave stale floats.
        (Heights::whole(exact, value), fast)
    }

    /// Replace the float of every free cell by the value of its coefficients.
    pub(crate) fn refresh(&mut self, g: &Grid) {
        for p in g.interior() {
            if g.labels[p] == 0 {
                self.value[p] = self.exact_slice()[p].value();
            }
        }
    }
}

/// `n` zero heights, from zeroed memory: fresh pages then cost nothing until written, where
/// `vec![Exact::ZERO; n]` writes every element (Exact is not known to the standard library
/// as all-zero bits).
pub(crate) fn zeroed_exact(n: usize) -> Vec<Exact> {
    let mut v = std::mem::ManuallyDrop::new(vec![[0i32; 3]; n]);
    let (ptr, len, cap) = (v.as_mut_ptr(), v.len(), v.capacity());
    // SAFETY: `Exact` is three `i32` fields, so it has the size and alignment of `[i32; 3]`
    // (asserted) and the allocation's layout matches; all-zero bits are `Exact::ZERO`.
    const _: () = assert!(
        std::mem::size_of::<Exact>() == 12 && std::mem::align_of::<Exact>() == 4
    );
    unsafe { Vec::from_raw_parts(ptr.cast::<Exact>(), len, cap) }
}

/// [`relax`] for the 8-connected network, where the float comparison alone is exact: two
/// different values `a + b*sqrt2` below `M` differ by at least `1 / (2.5 M)` (since
/// `a^2 - 2b^2` is a non-zero integer), while a float carried along a path of at most `M`
/// links is within `M * ulp(M) ~ M^2 * 2^-52` of its exact value; for `M < 2^15` the error
/// is 50 times smaller than the gap. The float is carried (not recomputed from the exact
/// coefficients) to keep the conversion off the scan's dependency chain; the stored floats are
/// recomputed from the coefficients after the scans. `FIRST` (the forward scan) starts from
/// infinity instead of reading the cell's float, so that no pass has to store it first.
#[inline(always)]
fn relax8<const FIRST: bool>(exact: &mut [Exact], value: &mut [f64], p: usize, ls: &[(isize, Exact, f64)]) {
    debug_assert!(ls.len() == 4);
    let at = |off: isize| (p as isize + off) as usize;
    let (o0, o1, o2, o3) = (ls[0].0, ls[1].0, ls[2].0, ls[3].0);
    assert!(at(o0.min(o1).min(o2).min(o3)) < value.len() && at(o0.max(o1).max(o2).max(o3)) < value.len());
    // SAFETY: the four neighbours are in bounds (asserted just above; the padding ring
    // guarantees it for every image cell).
    let v = |off: isize| unsafe { *value.get_unchecked(at(off)) };
    let c = [v(o0) + ls[0].2, v(o1) + ls[1].2, v(o2) + ls[2].2, v(o3) + ls[3].2];
    // Selects rather than branches: which link wins is data-dependent and unpredictable.
    let mut bv = if FIRST { f64::INFINITY } else { value[p] };
    let mut best = 4usize;
    for (k, &cv) in c.iter().enumerate() {
        let take = cv < bv;
        bv = if take { cv } else { bv };
        best = if take { k } else { best };
    }
    if best != 4 {
        let (off, t, _) = ls[best];
        exact[p] = exact[at(off)].add(&t);
        value[p] = bv;
    } else if FIRST {
        value[p] = bv;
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
        let dp = h.exact(p);
        out[p] = !all.iter().any(|&(off, t, _)| {
            let k = (p as isize + off) as usize;
            g.labels[k] == 0 && h.exact(k) == dp.add(&t)
        });
    }
    out
}
