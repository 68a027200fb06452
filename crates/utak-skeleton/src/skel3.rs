//! SKEL-3 (V.2.4): constructed ridge points between HV-adjacent cells whose contact sets are
//! not neighbourly; the skeleton is these points plus the cells with several contacts.
use crate::contact::{neighbourly_cells, neighbourly_sets, Contacts};
use crate::grid::Grid;
use crate::ridge::CoarseRows;
use crate::steps::Steps;

/// Whether the contact sets of cells `q` and `p` are not neighbourly; the common case, one
/// contact on each side, without building slices. A function (not a closure) so that it is
/// inlined into the scan's cell step.
#[inline(always)]
fn apart(c: &Contacts, q: usize, p: usize, pw: usize) -> bool {
    match (c.single(q), c.single(p)) {
        (Some(a), Some(b)) => !neighbourly_cells(a, b, pw),
        _ => !neighbourly_sets(c.get(q), c.get(p), pw),
    }
}

/// SKEL-2's and SKEL-3's tests on a cell as soon as its contacts are final: whether it has
/// several contacts, and whether it is apart from its west and north neighbours. The same
/// as the closure in [`RidgePoints::scans`], as a type whose step is always inlined.
struct PairTests<'a> {
    labels: &'a [i32],
    pw: usize,
    cells: &'a mut [bool],
    east: &'a mut [bool],
    south: &'a mut [bool],
    /// The coarse pass's first stage, done a row behind (see [`CoarseRows`]).
    band: Option<(&'a Grid, CoarseRows)>,
    /// Step points are not kept (see [`crate::steps`]).
    steps: Option<(&'a Grid, Steps)>,
    /// A row's cells that need the tests, 1 where they do (reused; bytes, so that they
    /// are looked through eight at a time).
    need: Vec<u8>,
}

impl PairTests<'_> {
    /// Whether `cells` make a step point that is not kept (never without `steps`).
    #[inline(always)]
    fn step(&mut self, c: &Contacts, cells: &[usize]) -> bool {
        self.steps.as_mut().is_some_and(|(g, s)| s.is_step(g, c, cells))
    }
}

impl crate::contact::CellDone for PairTests<'_> {
    #[inline(always)]
    fn done(&mut self, c: &Contacts, p: usize) {
        let pw = self.pw;
        self.cells[p] = c.count(p) > 1 && !self.step(c, &[p]);
        if self.labels[p - 1] == 0 && apart(c, p - 1, p, pw) && !self.step(c, &[p - 1, p]) {
            self.east[p - 1] = true;
        }
        if self.labels[p - pw] == 0 && apart(c, p - pw, p, pw) && !self.step(c, &[p - pw, p]) {
            self.south[p - pw] = true;
        }
    }

    /// The tests give nothing on a cell with one contact whose west and north neighbours
    /// (where free) have one contact each, neighbourly with it: nearly every cell. Those
    /// are sifted out for the whole row at once (without branches, so that it vectorises);
    /// without step points to leave out, so are all the cells with one contact about them
    /// (their pairs are settled in the same loop). The rest get [`PairTests::done`], in
    /// order.
    #[inline(always)]
    fn row(&mut self, c: &Contacts, labels: &[i32], r: usize, w: usize) {
        let pw = self.pw;
        let ct = c.raw();
        let (here, west, north) = (&ct[r..r + w], &ct[r - 1..r - 1 + w], &ct[r - pw..r - pw + w]);
        let (lh, lw, ln) = (&labels[r..r + w], &labels[r - 1..r - 1 + w], &labels[r - pw..r - pw + w]);
        let need = &mut self.need[..w];
        // `&` and `|`, not `&&` and `||`, here and below: no branches, so that the loops
        // vectorise.
        let near = |a: u32, b: u32| {
            let d = a.wrapping_sub(b) as i32;
            (d == 0) | (d == 1) | (d == -1) | (d == pw as i32) | (d == -(pw as i32))
        };
        if self.steps.is_none() {
            // Without step points to leave out, a cell whose three entries are single
            // contacts is settled here too: it is no ridge cell, and its pairs are apart
            // exactly when their contacts are not neighbourly (what `done` would find). Only
            // the cells with several contacts about them are left to `done`, which marks
            // nothing false (these marks are written once, by this row's cells).
            let (east, south) = (&mut self.east[r - 1..r - 1 + w], &mut self.south[r - pw..r - pw + w]);
            for i in 0..w {
                let (a, b, n) = (here[i], west[i], north[i]);
                // Several contacts somewhere (or none, which a free cell never has here).
                let several = (a | b | n) & crate::contact::FLAG != 0;
                let single = (lh[i] == 0) & !several;
                east[i] = single & (lw[i] == 0) & !near(a, b);
                south[i] = single & (ln[i] == 0) & !near(a, n);
                need[i] = ((lh[i] == 0) & several) as u8;
            }
        } else {
            for i in 0..w {
                let (a, b, n) = (here[i], west[i], north[i]);
                // Several contacts somewhere (or none, which a free cell never has here).
                let several = (a | b | n) & crate::contact::FLAG != 0;
                let apart_w = (lw[i] == 0) & !near(a, b);
                let apart_n = (ln[i] == 0) & !near(a, n);
                need[i] = ((lh[i] == 0) & (several | apart_w | apart_n)) as u8;
            }
        }
        let need = std::mem::take(&mut self.need);
        for i in crate::ridge::set_bytes(&need[..w], 1) {
            self.done(c, r + i);
        }
        self.need = need;
    }

    #[inline(always)]
    fn row_done(&mut self, value: &[f64], r: usize) {
        let Some((g, band)) = &mut self.band else { return };
        let pw = self.pw;
        // The row above is final now: its south points were decided on this row.
        if r >= (crate::grid::PAD + 1) * pw {
            band.row(g, r - pw, self.cells, self.east, self.south, value);
        }
        // The last row has no south points.
        if r / pw == crate::grid::PAD + g.h - 1 {
            band.row(g, r, self.cells, self.east, self.south, value);
        }
    }
}

/// Constructed ridge points, as two masks over padded cells: `east[p]` marks a point between
/// `p` and its east neighbour `p + 1`, `south[p]` one between `p` and `p + pw` (the next row).
///
/// ```
/// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts, skel3};
/// // Even corridor of width 2: a ridge point between the two rows in every column.
/// let g = Grid::from_labels(&[0; 20], 10, 2).unwrap();
/// let h = Heights::compute(&g, Connectivity::C8);
/// let c = Contacts::compute(&g, &h, Connectivity::C8);
/// let r = skel3::RidgePoints::compute(&g, &c);
/// assert!(r.south[g.index(5, 0)]);
/// ```
#[derive(Clone, Debug)]
pub struct RidgePoints {
    /// A constructed point between `p` and `p + 1`.
    pub east: Vec<bool>,
    /// A constructed point between `p` and `p + pw`.
    pub south: Vec<bool>,
}

impl Drop for RidgePoints {
    fn drop(&mut self) {
        crate::pool::give(std::mem::take(&mut self.east));
        crate::pool::give(std::mem::take(&mut self.south));
    }
}

impl RidgePoints {
    /// Step 4 of SKEL-3.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts, skel3};
    /// let g = Grid::from_labels(&[0; 9], 9, 1).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C8);
    /// let c = Contacts::compute(&g, &h, Connectivity::C8);
    /// assert_eq!(skel3::RidgePoints::compute(&g, &c).count(), 0);
    /// ```
    pub fn compute(g: &Grid, c: &Contacts) -> RidgePoints {
        let n = g.labels.len();
        let mut east = vec![false; n];
        let mut south = vec![false; n];
        let pw = g.pw;
        for p in g.interior() {
            if g.labels[p] != 0 {
                continue;
            }
            let cp = c.get(p);
            for (q, out) in [(p + 1, &mut east), (p + pw, &mut south)] {
                if g.labels[q] == 0 && !neighbourly_sets(cp, c.get(q), pw) {
                    out[p] = true;
                }
            }
        }
        RidgePoints { east, south }
    }

    /// Heights, contacts, SKEL-2's ridge cells and SKEL-3's constructed points in three
    /// raster scans (the thesis counts four with ridge-following, V.2.6): the ridge tests
    /// run inside the contacts' last scan, on each pair as soon as both cells are final.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts, skel2, skel3};
    /// let g = Grid::from_labels(&[0; 40], 20, 2).unwrap();
    /// let (h, c, cells, pts) = skel3::RidgePoints::scans(&g, Connectivity::C8);
    /// assert_eq!(cells, skel2::ridge_cells(&g, &c));
    /// assert_eq!(pts.south, skel3::RidgePoints::compute(&g, &c).south);
    /// ```
    #[allow(clippy::type_complexity)]
    pub fn scans(
        g: &Grid,
        conn: crate::grid::Connectivity,
    ) -> (crate::skel1::Heights, Contacts, Vec<bool>, RidgePoints) {
        let (h, c, cells, pts, _) = RidgePoints::scans_banded(g, conn, false, None);
        (h, c, cells, pts)
    }

    /// [`RidgePoints::scans`], and with `band` also the first stage of ridge-following's
    /// coarse pass where the fused 8-connected scans can do it on their way; with `steps`
    /// (a bay size) the step points are left out of the ridge cells and points.
    #[allow(clippy::type_complexity)]
    pub(crate) fn scans_banded(
        g: &Grid,
        conn: crate::grid::Connectivity,
        band: bool,
        steps: Option<f64>,
    ) -> (crate::skel1::Heights, Contacts, Vec<bool>, RidgePoints, Option<CoarseRows>) {
        let n = g.labels.len();
        let pw = g.pw;
        let mut cells = crate::pool::take(n, false);
        let mut east = crate::pool::take(n, false);
        let mut south = crate::pool::take(n, false);
        if conn == crate::grid::Connectivity::C8 && g.w + g.h < (1 << 15) {
            // The fused 8-connected scans, with the pair tests inlined into their last scan.
            let band = band.then(|| (g, CoarseRows::new(g)));
            let steps = steps.map(|b| (g, Steps::new(b)));
            let need = vec![0u8; g.w];
            let mut t = PairTests { labels: &g.labels, pw, cells: &mut cells, east: &mut east, south: &mut south, band, steps, need };
            let (h, c) = Contacts::scans8(g, &mut t);
            let rows = t.band.map(|(_, b)| b);
            return (h, c, cells, RidgePoints { east, south }, rows);
        }
        let mut steps = steps.map(Steps::new);
        let mut step = |c: &Contacts, cells: &[usize]| steps.as_mut().is_some_and(|s| s.is_step(g, c, cells));
        let (h, c) = Contacts::scans(g, conn, |c, p| {
            cells[p] = c.count(p) > 1 && !step(c, &[p]);
            if g.labels[p - 1] == 0 && apart(c, p - 1, p, pw) && !step(c, &[p - 1, p]) {
                east[p - 1] = true;
            }
            if g.labels[p - pw] == 0 && apart(c, p - pw, p, pw) && !step(c, &[p - pw, p]) {
                south[p - pw] = true;
            }
        });
        (h, c, cells, RidgePoints { east, south }, None)
    }

    /// Number of constructed ridge points.
    ///
    /// ```
    /// let r = utak_skeleton::skel3::RidgePoints { east: vec![true, false], south: vec![true, true] };
    /// assert_eq!(r.count(), 3);
    /// ```
    pub fn count(&self) -> usize {
        self.east.iter().filter(|&&x| x).count() + self.south.iter().filter(|&&x| x).count()
    }
}
