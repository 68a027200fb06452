//! Contact points (V.2.4): the obstacle cells at the feet of a cell's fall-lines.
//!
//! Computed as SKEL-2 prescribes: contacts from LOWER parents in a backward scan, then from
//! UPPER parents in a second forward scan. This gives every foot of every fall-line: a
//! shortest path from a cell to a contact can always be reordered so that its UPPER links
//! come first (near the cell) and its LOWER links last (near the contact), because a
//! shortest path uses at most two adjacent major directions and these may be taken in
//! either order. The feet are exactly the nearest obstacle cells (definition 3).
//!
//! Storage is compact: one `u32` per cell holds the contact itself when there is one (the
//! common case), or an offset into a shared pool when there are several.
use crate::grid::{Connectivity, Grid};
use crate::skel1::{links, offsets, Heights};

/// What the last contact scan does with each free cell as soon as its contacts are final
/// (those of every cell before it are final too). A trait rather than only a closure so that
/// a caller can have its step inlined into the scan (`#[inline(always)]` on its method; LLVM
/// kept SKEL-3's closure out of line, a call per cell).
pub(crate) trait CellDone {
    /// Handle free cell `p`.
    fn done(&mut self, c: &Contacts, p: usize);
}

impl<F: FnMut(&Contacts, usize)> CellDone for F {
    #[inline(always)]
    fn done(&mut self, c: &Contacts, p: usize) {
        self(c, p)
    }
}

const FLAG: u32 = 1 << 31;
const EMPTY: u32 = u32::MAX;

/// The contact points of every padded cell (an obstacle cell is its own contact).
///
/// ```
/// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts};
/// let g = Grid::from_labels(&[0; 3], 3, 1).unwrap();
/// let h = Heights::compute(&g, Connectivity::C8);
/// let c = Contacts::compute(&g, &h, Connectivity::C8);
/// assert_eq!(c.get(g.index(1, 0)).len(), 2); // the cells above and below
/// ```
#[derive(Clone, Debug)]
pub struct Contacts {
    ct: Vec<u32>,
    pool: Vec<u32>,
}

impl Drop for Contacts {
    fn drop(&mut self) {
        crate::pool::give(std::mem::take(&mut self.ct));
    }
}

impl Contacts {
    /// Steps 2 and 3 of SKEL-2 (the contact unions) given final heights.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts};
    /// let g = Grid::from_labels(&[0, 0], 2, 1).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C8);
    /// let c = Contacts::compute(&g, &h, Connectivity::C8);
    /// assert_eq!(c.get(g.index(0, 0)).len(), 3);
    /// ```
    pub fn compute(g: &Grid, h: &Heights, conn: Connectivity) -> Contacts {
        Contacts::compute_with(g, h, conn, |_, _| {})
    }

    /// [`Contacts::compute`], calling `done(contacts, p)` in the second forward scan as soon
    /// as free cell `p`'s contacts are final (those of every cell before it in raster order
    /// are final too), so that later stages can run in the same scan.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts};
    /// let g = Grid::from_labels(&[0; 4], 4, 1).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C8);
    /// let mut seen = 0;
    /// Contacts::compute_with(&g, &h, Connectivity::C8, |_, _| seen += 1);
    /// assert_eq!(seen, 4);
    /// ```
    pub fn compute_with(
        g: &Grid,
        h: &Heights,
        conn: Connectivity,
        mut done: impl FnMut(&Contacts, usize),
    ) -> Contacts {
        let n = g.labels.len();
        let mut ct: Vec<u32> = (0..n as u32).collect();
        for p in g.interior() {
            if g.labels[p] == 0 {
                ct[p] = EMPTY;
            }
        }
        let mut c = Contacts { ct, pool: Vec::new() };
        let (up, lo) = links(conn);
        let up = offsets(g, &up);
        let lo = offsets(g, &lo);
        let mut scratch = Vec::with_capacity(64);
        let mut parents = Vec::with_capacity(16);
        for j in (0..g.h).rev() {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in (row..row + g.w).rev() {
                if g.labels[p] == 0 {
                    c.pass(p, &lo, &h.exact, false, &mut parents, &mut scratch);
                }
            }
        }
        for j in 0..g.h {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in row..row + g.w {
                if g.labels[p] == 0 {
                    c.pass(p, &up, &h.exact, true, &mut parents, &mut scratch);
                    done(&c, p);
                }
            }
        }
        c
    }

    /// Heights and contacts in three scans: the forward height scan, the backward one with
    /// the contact unions over LOWER parents of each cell as soon as its height is final
    /// (SKEL-2's step 2), and the second forward scan (step 3), calling `done(contacts, p)`
    /// as in [`Contacts::compute_with`].
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts};
    /// let g = Grid::from_labels(&[0, 0, 1, 0, 0, 0], 3, 2).unwrap();
    /// let (h, c) = Contacts::scans(&g, Connectivity::C8, |_, _| {});
    /// let c2 = Contacts::compute(&g, &h, Connectivity::C8);
    /// assert!(g.interior().all(|p| c.get(p) == c2.get(p)));
    /// ```
    pub fn scans(
        g: &Grid,
        conn: Connectivity,
        mut done: impl FnMut(&Contacts, usize),
    ) -> (Heights, Contacts) {
        if conn == Connectivity::C8 && g.w + g.h < (1 << 15) {
            return Contacts::scans8(g, done);
        }
        let n = g.labels.len();
        let mut ct: Vec<u32> = (0..n as u32).collect();
        for p in g.interior() {
            if g.labels[p] == 0 {
                ct[p] = EMPTY;
            }
        }
        let mut c = Contacts { ct, pool: Vec::new() };
        let (up, lo) = links(conn);
        let up = offsets(g, &up);
        let lo = offsets(g, &lo);
        let mut scratch = Vec::with_capacity(64);
        let mut parents = Vec::with_capacity(16);
        let (mut h, stale) = Heights::scan(g, conn, |exact, p| {
            c.pass(p, &lo, exact, false, &mut parents, &mut scratch);
        });
        for j in 0..g.h {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in row..row + g.w {
                if g.labels[p] == 0 {
                    if stale {
                        h.value[p] = h.exact[p].value();
                    }
                    c.pass(p, &up, &h.exact, true, &mut parents, &mut scratch);
                    done(&c, p);
                }
            }
        }
        (h, c)
    }

    /// [`Contacts::scans`] on the 8-connected network for images whose sides add up to less
    /// than 2^15, with every exact test replaced by a float test that is provably decisive
    /// there (see `relax8` in `skel1`): two different heights `a + b*sqrt2` below `M` differ
    /// by at least `1 / (2 M)` (`a^2 - 2 b^2` is a non-zero integer), 7.6e-6 for `M = 2^15`,
    /// while the floats compared are within 5e-7 of their exact values, so "within
    /// [`PARENT_TOL`]" is exactly "equal". The parents of a cell along its LOWER links are
    /// read off the candidates of its own relaxation (its height is final there, and so are
    /// those of its LOWER neighbours), which spares the contact pass of the backward scan all
    /// its height reads; the parents along UPPER links come from the final floats. The link
    /// lengths are constants (even links 1, odd links sqrt2, in both link orders), and the
    /// order of the cells is that of [`Heights::compute_with`], so the contact pool is built
    /// in the same order too. Pinned to the exact scans on thousands of images (tests).
    pub(crate) fn scans8(g: &Grid, mut done: impl CellDone) -> (Heights, Contacts) {
        let n = g.labels.len();
        let pw = g.pw as isize;
        // Every element is written before it is read: the ring here, the image cells in the
        // first scan (obstacles 0).
        let mut exact = crate::pool::take_stale(n);
        let mut value = crate::pool::take_stale(n);
        crate::grid::fill_ring(&mut exact, g.pw, g.ph, crate::arith::Exact::ZERO);
        crate::grid::fill_ring(&mut value, g.pw, g.ph, 0.0);
        // Obstacle cells are their own contact; free cells get EMPTY in the first scan.
        let mut ct = crate::pool::take_stale(n);
        ct.iter_mut().enumerate().for_each(|(p, c)| *c = p as u32);
        let mut c = Contacts { ct, pool: Vec::new() };
        let up = [-1, -pw - 1, -pw, -pw + 1];
        let lo = [1, pw + 1, pw, pw - 1];
        let pad = crate::grid::PAD;
        let row = |j: usize| (j + pad) * g.pw + pad;
        let free = |p: usize| g.labels[p] == 0;
        let mut scratch = Vec::with_capacity(64);
        let mut parents = Vec::with_capacity(16);
        // Two rows at once, the second two cells behind the first, as in `Heights::scan`.
        let mut j = 0;
        while j < g.h {
            let (r0, r1, two) = (row(j), row(j + 1), j + 1 < g.h);
            for k in 0..g.w + 2 {
                if k < g.w {
                    if free(r0 + k) {
                        c.ct[r0 + k] = EMPTY;
                        relax8c(&mut exact, &mut value, r0 + k, &up, f64::INFINITY);
                    } else {
                        (exact[r0 + k], value[r0 + k]) = (crate::arith::Exact::ZERO, 0.0);
                    }
                }
                if two && k >= 2 {
                    if free(r1 + k - 2) {
                        c.ct[r1 + k - 2] = EMPTY;
                        relax8c(&mut exact, &mut value, r1 + k - 2, &up, f64::INFINITY);
                    } else {
                        (exact[r1 + k - 2], value[r1 + k - 2]) = (crate::arith::Exact::ZERO, 0.0);
                    }
                }
            }
            j += 2;
        }
        let mut j = g.h as isize - 1;
        while j >= 0 {
            let (r0, two) = (row(j as usize), j >= 1);
            let r1 = if two { row(j as usize - 1) } else { 0 };
            for k in (0..g.w + 2).rev() {
                if k >= 2 && free(r0 + k - 2) {
                    let p = r0 + k - 2;
                    let vp = value[p];
                    let m = relax8c(&mut exact, &mut value, p, &lo, vp);
                    c.pass_mask(p, &lo, m, false, &mut parents, &mut scratch);
                }
                if two && k < g.w && free(r1 + k) {
                    let p = r1 + k;
                    let vp = value[p];
                    let m = relax8c(&mut exact, &mut value, p, &lo, vp);
                    c.pass_mask(p, &lo, m, false, &mut parents, &mut scratch);
                }
            }
            j -= 2;
        }
        for j in 0..g.h {
            let r = row(j);
            for p in r..r + g.w {
                if !free(p) {
                    continue;
                }
                // The final float (the coefficients' value); the UPPER neighbours have theirs.
                let vp = exact[p].value();
                value[p] = vp;
                let at = |o: isize| (p as isize + o) as usize;
                // A neighbour is never closer than `vp` less its link (the triangle
                // inequality), so "within PARENT_TOL" needs no absolute value.
                let thr = vp + PARENT_TOL;
                let mut m = 0u8;
                for (k, &o) in up.iter().enumerate() {
                    m |= ((value[at(o)] + LINK8[k] < thr) as u8) << k;
                }
                c.pass_mask(p, &up, m, true, &mut parents, &mut scratch);
                done.done(&c, p);
            }
        }
        (Heights { exact, value }, c)
    }

    /// [`Contacts::pass`] with the parents given as a mask over the links `offs`.
    #[inline(always)]
    fn pass_mask(
        &mut self,
        p: usize,
        offs: &[isize; 4],
        mask: u8,
        keep: bool,
        parents: &mut Vec<usize>,
        scratch: &mut Vec<u32>,
    ) {
        let at = |o: isize| (p as isize + o) as usize;
        let mut first = if keep { self.ct[p] } else { EMPTY };
        let mut simple = first == EMPTY || first & FLAG == 0;
        if simple {
            // Only the set bits, lowest first: the links in their order, as in `pass`.
            let mut m = mask;
            while m != 0 {
                let v = self.ct[at(offs[m.trailing_zeros() as usize])];
                m &= m - 1;
                if v == EMPTY {
                    continue;
                }
                if v & FLAG != 0 || (first != EMPTY && v != first) {
                    simple = false;
                    break;
                }
                first = v;
            }
        }
        if simple {
            self.ct[p] = first;
            return;
        }
        parents.clear();
        for (k, &o) in offs.iter().enumerate() {
            if mask >> k & 1 != 0 {
                parents.push(at(o));
            }
        }
        self.union_into(p, parents, keep, scratch);
    }

    /// Build from per-cell results computed elsewhere (the parallel variant): `single[p]` is
    /// the contact when there is one, `multi` lists the cells with several.
    pub(crate) fn from_parts(single: Vec<u32>, multi: Vec<(usize, Vec<u32>)>) -> Contacts {
        let mut c = Contacts { ct: single, pool: Vec::new() };
        for (p, s) in multi {
            c.store(p, &s);
        }
        c
    }

    fn store(&mut self, p: usize, s: &[u32]) {
        match s.len() {
            0 => self.ct[p] = EMPTY,
            1 => self.ct[p] = s[0],
            _ => {
                self.ct[p] = FLAG | self.pool.len() as u32;
                self.pool.push(s.len() as u32);
                self.pool.extend_from_slice(s);
            }
        }
    }

    /// One cell of a contact scan: the union over the parents along `ls` (and the cell's
    /// own set when `keep`), with a fast path for the common single shared contact.
    #[inline(always)]
    fn pass(
        &mut self,
        p: usize,
        ls: &[(isize, crate::arith::Exact, f64)],
        exact: &[crate::arith::Exact],
        keep: bool,
        parents: &mut Vec<usize>,
        scratch: &mut Vec<u32>,
    ) {
        let dp = exact[p];
        let mut first = if keep { self.ct[p] } else { EMPTY };
        let mut simple = first == EMPTY || first & FLAG == 0;
        if simple {
            for &(off, t, _) in ls {
                let q = (p as isize + off) as usize;
                if dp == exact[q].add(&t) {
                    let v = self.ct[q];
                    if v == EMPTY {
                        continue;
                    }
                    if v & FLAG != 0 || (first != EMPTY && v != first) {
                        simple = false;
                        break;
                    }
                    first = v;
                }
            }
        }
        if simple {
            self.ct[p] = first;
            return;
        }
        parents.clear();
        for &(off, t, _) in ls {
            let q = (p as isize + off) as usize;
            if dp == exact[q].add(&t) {
                parents.push(q);
            }
        }
        self.union_into(p, parents, keep, scratch);
    }

    fn union_into(&mut self, p: usize, parents: &[usize], keep: bool, scratch: &mut Vec<u32>) {
        let mut first = EMPTY;
        let mut multi = false;
        let own = if keep { Some(p) } else { None };
        for q in own.into_iter().chain(parents.iter().copied()) {
            let v = self.ct[q];
            if v == EMPTY {
                continue;
            }
            if v & FLAG != 0 || (first != EMPTY && v != first) {
                multi = true;
                break;
            }
            first = v;
        }
        if !multi {
            self.ct[p] = first;
            return;
        }
        scratch.clear();
        for q in own.into_iter().chain(parents.iter().copied()) {
            scratch.extend_from_slice(self.get(q));
        }
        scratch.sort_unstable();
        scratch.dedup();
        if keep && self.get(p).len() == scratch.len() {
            return;
        }
        let s = std::mem::take(scratch);
        self.store(p, &s);
        *scratch = s;
    }

    /// The contacts of padded cell `p` (padded indices, ascending).
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts};
    /// let g = Grid::from_labels(&[7], 1, 1).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C8);
    /// let c = Contacts::compute(&g, &h, Connectivity::C8);
    /// assert_eq!(c.get(g.index(0, 0)), &[g.index(0, 0) as u32]);
    /// ```
    #[inline]
    pub fn get(&self, p: usize) -> &[u32] {
        let v = self.ct[p];
        if v == EMPTY {
            &[]
        } else if v & FLAG == 0 {
            std::slice::from_ref(&self.ct[p])
        } else {
            let o = (v & !FLAG) as usize;
            let len = self.pool[o] as usize;
            &self.pool[o + 1..o + 1 + len]
        }
    }

    /// The contact of padded cell `p` when it has exactly one.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts};
    /// let g = Grid::from_labels(&[0, 0, 0], 1, 3).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C8);
    /// let c = Contacts::compute(&g, &h, Connectivity::C8);
    /// assert_eq!(c.single(g.index(0, 1)), None);        // west and east walls
    /// assert_eq!(c.single(g.index(0, -1)), Some(g.index(0, -1) as u32)); // an obstacle
    /// ```
    #[inline]
    pub fn single(&self, p: usize) -> Option<u32> {
        let v = self.ct[p];
        (v & FLAG == 0).then_some(v)
    }

    /// Number of contacts of padded cell `p`.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts};
    /// let g = Grid::from_labels(&[0], 1, 1).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C8);
    /// assert_eq!(Contacts::compute(&g, &h, Connectivity::C8).count(g.index(0, 0)), 4);
    /// ```
    #[inline]
    pub fn count(&self, p: usize) -> usize {
        let v = self.ct[p];
        if v == EMPTY {
            0
        } else if v & FLAG == 0 {
            1
        } else {
            self.pool[(v & !FLAG) as usize] as usize
        }
    }
}

/// Whether two cells are neighbourly: identical or HV-adjacent (V.2.4).
///
/// ```
/// use utak_skeleton::contact::neighbourly_cells;
/// assert!(neighbourly_cells(10, 11, 7) && neighbourly_cells(10, 17, 7));
/// assert!(!neighbourly_cells(10, 18, 7));
/// ```
#[inline]
pub fn neighbourly_cells(a: u32, b: u32, pw: usize) -> bool {
    let d = a as i64 - b as i64;
    d == 0 || d == 1 || d == -1 || d == pw as i64 || d == -(pw as i64)
}

/// Whether two non-empty sets of cells are neighbourly: some pair, one from each, is.
///
/// ```
/// use utak_skeleton::contact::neighbourly_sets;
/// assert!(neighbourly_sets(&[3, 40], &[41], 7));
/// assert!(!neighbourly_sets(&[3], &[5], 7));
/// ```
pub fn neighbourly_sets(a: &[u32], b: &[u32], pw: usize) -> bool {
    a.iter().any(|&x| b.iter().any(|&y| neighbourly_cells(x, y, pw)))
}

/// Lengths of the 8-connected links in the order of `UPPER8` and `LOWER8` (HV, diagonal,
/// HV, diagonal).
const LINK8: [f64; 4] = [1.0, crate::arith::SQRT2, 1.0, crate::arith::SQRT2];
/// Floats of 8-connected heights within this of each other are equal heights (see
/// [`Contacts::scans8`]): 2e-6 is 4 times the float error and under a third of the gap.
const PARENT_TOL: f64 = 2e-6;

/// `relax8` of `skel1` with the link lengths as constants, starting from `init` (infinity
/// in the forward scan, the cell's float in the backward one); returns the mask of the
/// links along which the cell's (new) height is reached, which is the mask of its parents
/// when the neighbours along `offs` are final.
#[inline(always)]
fn relax8c(
    exact: &mut [crate::arith::Exact],
    value: &mut [f64],
    p: usize,
    offs: &[isize; 4],
    init: f64,
) -> u8 {
    let at = |o: isize| (p as isize + o) as usize;
    let (lo, hi) = (offs.iter().min().unwrap_or(&0), offs.iter().max().unwrap_or(&0));
    assert!(at(*lo) < value.len() && at(*hi) < value.len());
    // SAFETY: the four neighbours are in bounds (asserted just above; the padding ring
    // guarantees it for every image cell).
    let v = |o: isize| unsafe { *value.get_unchecked(at(o)) };
    let c = [v(offs[0]) + LINK8[0], v(offs[1]) + LINK8[1], v(offs[2]) + LINK8[2], v(offs[3]) + LINK8[3]];
    let bv = init.min(c[0]).min(c[1]).min(c[2]).min(c[3]);
    // The candidates equal to the least height (decided within PARENT_TOL, which is exact;
    // no candidate is below `bv`, so no absolute value is needed). Any of them gives the
    // same coefficients, since `a + b*sqrt2` represents a number uniquely; when `init` ties
    // with a candidate the coefficients are rewritten with equal ones.
    let thr = bv + PARENT_TOL;
    let m = (c[0] < thr) as u8
        | ((c[1] < thr) as u8) << 1
        | ((c[2] < thr) as u8) << 2
        | ((c[3] < thr) as u8) << 3;
    if m != 0 {
        let k = m.trailing_zeros() as usize;
        // SAFETY: in bounds, as asserted above.
        let e = unsafe { *exact.get_unchecked(at(offs[k])) };
        let diag = (k & 1) as i32;
        exact[p] = crate::arith::Exact::new(e.a + 1 - diag, e.b + diag, e.c);
    }
    value[p] = bv;
    m
}
