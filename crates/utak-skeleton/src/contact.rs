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
        let h = Heights::compute_with(g, conn, |exact, p| {
            c.pass(p, &lo, exact, false, &mut parents, &mut scratch);
        });
        for j in 0..g.h {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in row..row + g.w {
                if g.labels[p] == 0 {
                    c.pass(p, &up, &h.exact, true, &mut parents, &mut scratch);
                    done(&c, p);
                }
            }
        }
        (h, c)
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
