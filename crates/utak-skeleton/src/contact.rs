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
use crate::rowchain::{chain, fmin};
use crate::skel1::{links, offsets, Heights};

/// What the last contact scan does with each free cell as soon as its contacts are final
/// (those of every cell before it are final too). A trait rather than only a closure so that
/// a caller can have its step inlined into the scan (`#[inline(always)]` on its method; LLVM
/// kept SKEL-3's closure out of line, a call per cell).
pub(crate) trait CellDone {
    /// Handle free cell `p`.
    fn done(&mut self, c: &Contacts, p: usize);
    /// Handle the free cells of the image row starting at padded index `r` (`w` cells), in
    /// order, once all of them are final (the fused 8-connected scans call this instead of
    /// [`CellDone::done`] cell by cell, so that an implementation can sift the row at once).
    #[inline(always)]
    fn row(&mut self, c: &Contacts, labels: &[i32], r: usize, w: usize) {
        for (p, &l) in labels.iter().enumerate().skip(r).take(w) {
            if l == 0 {
                self.done(c, p);
            }
        }
    }
    /// Every cell of the image row starting at padded index `r` has been handled, and its
    /// floats are final (the fused 8-connected scans only).
    #[inline(always)]
    fn row_done(&mut self, _value: &[f64], _r: usize) {}
}

impl<F: FnMut(&Contacts, usize)> CellDone for F {
    #[inline(always)]
    fn done(&mut self, c: &Contacts, p: usize) {
        self(c, p)
    }
}

/// The bit of a raw entry that points into the pool ([`Contacts::raw`]).
pub(crate) const FLAG: u32 = 1 << 31;
/// The raw entry of a cell without contacts.
pub(crate) const EMPTY: u32 = u32::MAX;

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
        let exact = h.exact_whole();
        let (up, lo) = links(conn);
        let up = offsets(g, &up);
        let lo = offsets(g, &lo);
        let mut scratch = Vec::with_capacity(64);
        for j in (0..g.h).rev() {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in (row..row + g.w).rev() {
                if g.labels[p] == 0 {
                    c.pass(p, &lo, &exact, false, &mut scratch);
                }
            }
        }
        for j in 0..g.h {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in row..row + g.w {
                if g.labels[p] == 0 {
                    c.pass(p, &up, &exact, true, &mut scratch);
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
            return Contacts::scans8(g, &mut done);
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
        let (mut h, stale) = Heights::scan(g, conn, |exact, p| {
            c.pass(p, &lo, exact, false, &mut scratch);
        });
        for j in 0..g.h {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in row..row + g.w {
                if g.labels[p] == 0 {
                    if stale {
                        let v = h.exact(p).value();
                        h.value[p] = v;
                    }
                    c.pass(p, &up, &h.exact_whole(), true, &mut scratch);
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
    /// [`PARENT_TOL`]" is exactly "equal". The floats carried along the two height scans are
    /// those of `relax8` (the same additions and minima, in rows: the three links from the
    /// row already done for the whole row, then the link along the row cell by cell); the
    /// parents of a row's cells come from its final floats, a row at a time. The exact
    /// coefficients are not carried at all: once a cell's contacts are final, its height is
    /// the octile distance to any of them (a nearest obstacle cell), which gives `a` and `b`
    /// and the final float. Pinned to the exact scans on thousands of images (tests); the
    /// contact pool's layout differs from theirs, its sets do not.
    pub(crate) fn scans8(g: &Grid, done: &mut impl CellDone) -> (Heights, Contacts) {
        crate::hint::wide(|| Contacts::scans8_body(g, done))
    }

    /// [`Contacts::scans8`]'s work, inlined into the caller's instruction set.
    #[inline(always)]
    fn scans8_body(g: &Grid, done: &mut impl CellDone) -> (Heights, Contacts) {
        let n = g.labels.len();
        let (w, pwu) = (g.w, g.pw);
        let pw = pwu as isize;
        let free = |p: usize| g.labels[p] == 0;
        // Every element is written before it is read: the ring here, the image cells in the
        // first scan (values) or the last (diagonal links).
        let mut diagonals = crate::pool::take_stale::<u16>(n);
        let mut value: Vec<f64> = crate::pool::take_stale(n);
        crate::grid::fill_ring(&mut diagonals, g.pw, g.ph, 0);
        crate::grid::fill_ring(&mut value, g.pw, g.ph, 0.0);
        // Obstacle cells are their own contact, free cells start with none: the ring's
        // here, the image's in the first scan (a pass over the array fewer).
        let mut ct = crate::pool::take_stale(n);
        crate::grid::ring_with(&mut ct, g.pw, g.ph, |p| p as u32);
        let mut c = Contacts { ct, pool: Vec::new() };
        let up = [-1, -pw - 1, -pw, -pw + 1];
        let lo = [1, pw + 1, pw, pw - 1];
        let pad = crate::grid::PAD;
        let row = |j: usize| (j + pad) * pwu + pad;
        // Each scan takes a row at a time: the candidates from the row already done (three
        // links, independent, so the loop vectorises), then the one sequential link along
        // the row (a min and an add per cell), then the parent masks from the final values
        // (vectorises again), then the contact unions cell by cell.
        let mut cand = vec![0.0f64; w];
        let mut mask = vec![0u8; w];
        let (s2, one) = (crate::arith::SQRT2, 1.0f64);
        let mut scratch = Vec::with_capacity(64);
        // Forward: heights over UPPER links.
        for j in 0..g.h {
            let r = row(j);
            {
                let (above, here) = value.split_at_mut(r);
                let a = &above[r - pwu - 1..r - pwu + w + 1];
                for i in 0..w {
                    let x = fmin(fmin(a[i] + s2, a[i + 1] + one), a[i + 2] + s2);
                    cand[i] = if g.labels[r + i] == 0 { x } else { 0.0 };
                }
                // An obstacle's candidate is 0, below any height: it stays 0.
                chain::<false>(&cand, above[r - 1], &mut here[..w]);
            }
            let ct = &mut c.ct[r..r + w];
            for (i, x) in ct.iter_mut().enumerate() {
                *x = if free(r + i) { EMPTY } else { (r + i) as u32 };
            }
        }
        // Backward: heights over LOWER links, each cell starting from its forward height,
        // then the unions over its LOWER parents.
        for j in (0..g.h).rev() {
            let r = row(j);
            {
                let (here, below) = value.split_at_mut(r + pwu - 1);
                let b = &below[..w + 2];
                let here = &mut here[r..r + w];
                for i in 0..w {
                    let x = fmin(fmin(here[i], b[i + 2] + s2), fmin(b[i + 1] + one, b[i] + s2));
                    cand[i] = if g.labels[r + i] == 0 { x } else { 0.0 };
                }
            }
            let east = value[r + w];
            chain::<true>(&cand, east, &mut value[r..r + w]);
            parent_masks(&value, r, w, &lo, &mut mask);
            // An obstacle cell has no parents (its height 0 is below every neighbour's plus a
            // link), so the masks alone pick the free cells that take a union here and below.
            for i in (0..w).rev() {
                // No lower parent: the cell keeps the first scan's empty set.
                if mask[i] != 0 {
                    c.pass_mask(r + i, &lo, mask[i], false, &mut scratch);
                }
            }
        }
        // Forward again: unions over UPPER parents and `done`, cell by cell, keeping each
        // cell's first contact (an obstacle its own); then, for the whole row at once (it
        // vectorises), the exact height from that contact (an octile distance; any contact
        // gives the same one) and its float.
        let mut first = vec![0u32; w];
        for j in 0..g.h {
            let r = row(j);
            // The masks from the floats carried along the scans for this row and the final
            // ones above: both are within 5e-7 of exact, so the decisions are the same.
            parent_masks(&value, r, w, &up, &mut mask);
            for (i, &m) in mask.iter().enumerate() {
                let p = r + i;
                // No upper parent (never on an obstacle): the union of the cell's own set
                // alone leaves it as it is, so its entry is read (an obstacle's is itself);
                // else the union's new entry as returned, not reloaded from the store just made.
                let cv = if m != 0 { c.pass_mask(p, &up, m, true, &mut scratch) } else { c.ct[p] };
                first[i] = if cv & FLAG == 0 { cv } else { c.pool[(cv & !FLAG) as usize + 1] };
            }
            done.row(&c, &g.labels, r, w);
            octile_row(&first, r, pwu, g.ph, &mut diagonals[r..r + w], &mut value[r..r + w]);
            done.row_done(&value, r);
        }
        (Heights::octile(diagonals, value), c)
    }

    /// [`Contacts::pass`] with the parents given as a mask over the links `offs` (set bits,
    /// lowest first: the links in their order, as in `pass`); the cell's new raw entry.
    #[inline(always)]
    fn pass_mask(&mut self, p: usize, offs: &[isize; 4], mask: u8, keep: bool, scratch: &mut Vec<u32>) -> u32 {
        if mask.count_ones() <= 2 {
            // One or two parents (nearly every union on the benchmark room; eight in ten have
            // one): when their entries and the cell's own, leaving out empty ones, are all
            // the same, that entry is the union (as in `union_into`, without its loop).
            let at = |k: u32| (p as isize + offs[k as usize]) as usize;
            let (a, b) = (self.ct[at(mask.trailing_zeros())], self.ct[at(7 - mask.leading_zeros())]);
            let own = if keep { self.ct[p] } else { EMPTY };
            let join = |x: u32, y: u32| match (x, y) {
                (EMPTY, _) => Some(y),
                (_, EMPTY) => Some(x),
                _ => (x == y).then_some(x),
            };
            if let Some(v) = join(a, b).and_then(|v| join(own, v)) {
                self.ct[p] = v;
                return v;
            }
        }
        let parents = Bits(mask).map(move |k| (p as isize + offs[k]) as usize);
        self.union_into(p, parents, keep, scratch)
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
    /// own set when `keep`).
    #[inline(always)]
    fn pass(
        &mut self,
        p: usize,
        ls: &[(isize, crate::arith::Exact, f64)],
        exact: &[crate::arith::Exact],
        keep: bool,
        scratch: &mut Vec<u32>,
    ) {
        let dp = exact[p];
        let parents = ls.iter().filter_map(move |&(off, t, _)| {
            let q = (p as isize + off) as usize;
            (dp == exact[q].add(&t)).then_some(q)
        });
        self.union_into(p, parents, keep, scratch);
    }

    /// The union of the contacts of `parents` (and of `p`'s own when `keep`) into `p`, with
    /// a fast path for the common case of one entry shared by all (no set is built); `p`'s
    /// new raw entry.
    #[inline(always)]
    fn union_into(&mut self, p: usize, parents: impl Iterator<Item = usize> + Clone, keep: bool, scratch: &mut Vec<u32>) -> u32 {
        let own = if keep { Some(p) } else { None };
        let cells = own.into_iter().chain(parents);
        let mut first = EMPTY;
        let mut multi = false;
        // Equal entries are one set, a pooled one included (shared, not copied: the pool is
        // append-only, its sets never change).
        for q in cells.clone() {
            let v = self.ct[q];
            if v == EMPTY {
                continue;
            }
            if first != EMPTY && v != first {
                multi = true;
                break;
            }
            first = v;
        }
        if !multi {
            self.ct[p] = first;
            return first;
        }
        scratch.clear();
        for q in cells {
            scratch.extend_from_slice(self.get(q));
        }
        scratch.sort_unstable();
        scratch.dedup();
        if keep && self.get(p).len() == scratch.len() {
            return self.ct[p];
        }
        let s = std::mem::take(scratch);
        self.store(p, &s);
        *scratch = s;
        self.ct[p]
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

    /// The raw entries: a cell's contact, or [`FLAG`] and an offset into the pool when it
    /// has several ([`EMPTY`] when none); for the ridge tests that sift whole rows at once.
    #[inline]
    pub(crate) fn raw(&self) -> &[u32] {
        &self.ct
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

/// The set bits of a mask, lowest first.
#[derive(Clone, Copy)]
struct Bits(u8);

impl Iterator for Bits {
    type Item = usize;
    #[inline(always)]
    fn next(&mut self) -> Option<usize> {
        (self.0 != 0).then(|| {
            let k = self.0.trailing_zeros() as usize;
            self.0 &= self.0 - 1;
            k
        })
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

/// The octile heights of the cells of the row starting at padded index `r`, from a nearest
/// obstacle cell of each (`first[i]`, padded; an obstacle's is itself): the number of
/// diagonal links and the float of `(hi - lo) + lo * sqrt2`, as
/// [`crate::arith::Exact::value`] rounds it.
///
/// The row offset of a contact `d = q - p` is `d / pw` rounded: `|dx| <= (w + 1) / 2`, so
/// `d + ph * pw + pw / 2` divided by `pw` is `dy + ph` plus a fraction at least `1 / pw`
/// from either integer; the float quotient (relative error 2^-52, absolute below 2^-21 for
/// values under 2^31) cannot cross one, and truncation gives `dy + ph`. In floats and
/// 32-bit lanes so that the loop vectorises (the fused scans' images have `w + h < 2^15`).
#[inline(always)]
fn octile_row(first: &[u32], r: usize, pw: usize, ph: usize, diagonals: &mut [u16], value: &mut [f64]) {
    let n = first.len();
    let (diagonals, value) = (&mut diagonals[..n], &mut value[..n]);
    let (pwi, phi) = (pw as i32, ph as i32);
    let bias = phi * pwi + pwi / 2;
    let inv = 1.0 / pw as f64;
    for i in 0..n {
        let d = first[i] as i32 - (r + i) as i32;
        // SAFETY: `d + bias` is a positive `i32` and `inv <= 1`, so the product lies in
        // [0, 2^31) and truncates to an `i32` (the checked `as` does not vectorise).
        let dy = unsafe { ((d + bias) as f64 * inv).to_int_unchecked::<i32>() } - phi;
        let (ax, ay) = ((d - dy * pwi).abs(), dy.abs());
        let (hi, lo) = (ax.max(ay), ax.min(ay));
        diagonals[i] = lo as u16;
        value[i] = (hi - lo) as f64 + lo as f64 * crate::arith::SQRT2;
    }
}

/// Lengths of the 8-connected links in the order of `UPPER8` and `LOWER8` (HV, diagonal,
/// HV, diagonal).
const LINK8: [f64; 4] = [1.0, crate::arith::SQRT2, 1.0, crate::arith::SQRT2];
/// Floats of 8-connected heights within this of each other are equal heights (see
/// [`Contacts::scans8`]): 2e-6 is 4 times the float error and under a third of the gap.
const PARENT_TOL: f64 = 2e-6;

/// The masks of the parents of the free cells of the row starting at `r` (`w` cells) along
/// the links `offs` (UPPER or LOWER, in that order), from the floats: bit `k` is set when
/// the neighbour along `offs[k]` plus the link's length is the cell's height (within
/// [`PARENT_TOL`], which is exact; a neighbour is never closer than the height less its link,
/// so no absolute value is needed).
#[inline(always)]
fn parent_masks(value: &[f64], r: usize, w: usize, offs: &[isize; 4], mask: &mut [u8]) {
    let at = |o: isize| (r as isize + o) as usize;
    let lo = offs.iter().map(|&o| at(o)).min().expect("four links");
    let hi = offs.iter().map(|&o| at(o)).max().expect("four links") + w;
    let v = &value[lo.min(r)..hi.max(r + w)];
    let base = lo.min(r);
    let n: [&[f64]; 4] = offs.map(|o| &v[at(o) - base..at(o) - base + w]);
    let here = &v[r - base..r - base + w];
    // The four bits are added up as floats (each test selects its bit's value or zero),
    // and only the sum is narrowed to a byte: narrowing each test's lanes apart took four
    // times the shuffles, which bounded this loop.
    let bit = |parent: bool, v: f64| if parent { v } else { 0.0 };
    for i in 0..w {
        let thr = here[i] + PARENT_TOL;
        let m = bit(n[0][i] + LINK8[0] < thr, 1.0)
            + bit(n[1][i] + LINK8[1] < thr, 2.0)
            + bit(n[2][i] + LINK8[2] < thr, 4.0)
            + bit(n[3][i] + LINK8[3] < thr, 8.0);
        // SAFETY: `m` is a whole number from 0 to 15.
        mask[i] = unsafe { m.to_int_unchecked::<i32>() } as u8;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The scans as dispatched (compiled for AVX2 on a processor that has it) give the
        /// plain x86-64 build's heights and contacts bit for bit.
        #[test]
        fn wide_scans_equal_plain_scans(w in 1usize..70, h in 1usize..40, seed in any::<u64>(), density in 0u64..40) {
            let mut s = seed | 1;
            let labels: Vec<i32> = (0..w * h)
                .map(|_| {
                    s ^= s << 13;
                    s ^= s >> 7;
                    s ^= s << 17;
                    if s % 100 < density { 1 + (s >> 40) as i32 % 3 } else { 0 }
                })
                .collect();
            let g = Grid::from_labels(&labels, w, h).unwrap();
            let (h1, c1) = Contacts::scans8(&g, &mut |_: &Contacts, _| {});
            let (h2, c2) = Contacts::scans8_body(&g, &mut |_: &Contacts, _| {});
            prop_assert_eq!(h1.value.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), h2.value.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
            for p in 0..g.labels.len() {
                prop_assert_eq!(h1.exact(p), h2.exact(p));
                prop_assert_eq!(c1.get(p), c2.get(p));
            }
        }
    }
}
