//! Ridge-following (V.2.5): linking the ridge cells into a thin connected structure.
//!
//! The thesis links contiguous ridge cells (cells and constructed points on a common
//! csquare) into crests. Here the links live on the *half-grid*: the lattice of cell centres,
//! side midpoints of csquares (where constructed ridge points sit) and csquare centres. A
//! half-grid point is free when the network's links through it are: a cell when free, a side
//! midpoint when both its cells are, a centre when either diagonal pair is. With
//! 8-connected free space and 4-connected obstacles this lattice has the topology of the
//! free region of the network.
//!
//! The ridge points are anchors; every other free point is removed, lowest first (by
//! quench), whenever it is *simple* (its removal changes no connectivity). Then anchors that
//! are simple and not the tip of a branch are removed the same way, to thin double rows. Only
//! simple points ever go, so the result has exactly the connected components and holes of
//! the free region, whatever the ridge points were: the skeletal graph of a connected region
//! is connected, with one independent cycle per hole. Points kept that are not ridge points
//! are *connectors*: they show where the ridge points alone would break the topology.
//!
//! For speed the removal runs twice: first on the network's cells ([`coarse`], keeping the
//! ridge cells and both cells of every constructed point), then on the half-grid built over
//! the band of cells that remains ([`HalfGrid::thin`]). Each pass removes only simple points,
//! so the guarantee holds for the two together. The coarse pass follows in order only the
//! cells where the order can matter (the crate-private `coarse` module): elsewhere each
//! cell is removed at its turn, as a grassfire from the obstacles would.
use crate::contact::Contacts;
use crate::grid::Grid;
use crate::skel1::Heights;
use crate::skel3::RidgePoints;

/// In the thinned set.
pub const IN: u8 = 1;
/// A ridge point (never removed in the first phase).
pub const ANCHOR: u8 = 2;
/// Looked at (the coarse pass and thinning).
pub(crate) const DONE: u8 = 4;
/// Waiting for a second look.
pub(crate) const QUEUED: u8 = 8;

/// Offsets of the 8 neighbours in the order of the bits of a neighbourhood mask.
pub const RING: [(i64, i64); 8] =
    [(1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1), (0, 1), (1, 1)];

/// The half-grid: one byte of state per point.
///
/// ```
/// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, ridge::HalfGrid};
/// let g = Grid::from_labels(&[0; 4], 2, 2).unwrap();
/// let hg = HalfGrid::new(&g);
/// assert_eq!(hg.w, 2 * g.pw - 1);
/// ```
#[derive(Clone, Debug)]
pub struct HalfGrid {
    /// Width of the half-grid.
    pub w: usize,
    /// Height of the half-grid.
    pub h: usize,
    /// State bits per point ([`IN`], [`ANCHOR`], ...).
    pub state: Vec<u8>,
    /// The padded cells that can carry points of the set, by rows, when known (see
    /// [`HalfGrid::mark_band`]); thinning only takes points out, so it stays true.
    cells: Option<Rows>,
}

/// Padded cells by rows: those of row `y` are `cells[start[y]..start[y + 1]]`, ascending.
#[derive(Clone, Debug, Default)]
struct Rows {
    cells: Vec<u32>,
    start: Vec<u32>,
}

impl Rows {
    /// Every cell off the padding's outer ring (those whose points [`HalfGrid::mark`] sets).
    fn interior(g: &Grid) -> Rows {
        let mut r = Rows { cells: Vec::new(), start: vec![0] };
        for py in 0..g.ph {
            if py >= 1 && py + 1 < g.ph {
                r.cells.extend((1..g.pw - 1).map(|px| (py * g.pw + px) as u32));
            }
            r.start.push(r.cells.len() as u32);
        }
        r
    }

    /// The rows with their cells: `(y, cells)`.
    fn iter(&self) -> impl Iterator<Item = (usize, &[u32])> + '_ {
        self.start.windows(2).enumerate().map(|(y, s)| (y, &self.cells[s[0] as usize..s[1] as usize]))
    }
}

/// Whether a point with this neighbourhood mask is simple for 8-connected foreground and
/// 4-connected background (exactly one foreground 8-component and one background
/// 4-component touching the point in its 8-neighbourhood).
///
/// ```
/// use utak_skeleton::ridge::simple_table;
/// let t = simple_table();
/// assert!(t[0b0000_0001]);   // an end point
/// assert!(!t[0b0001_0001]);  // a point between east and west
/// assert!(!t[0b1111_1111]);  // an interior point
/// assert!(!t[0]);            // an isolated point
/// ```
pub fn simple_table() -> [bool; 256] {
    let mut t = [false; 256];
    for (m, slot) in t.iter_mut().enumerate() {
        let fg: Vec<usize> = (0..8).filter(|&k| m >> k & 1 == 1).collect();
        let bg: Vec<usize> = (0..8).filter(|&k| m >> k & 1 == 0).collect();
        let c8 = components(&fg, |a, b| {
            let (da, db) = (RING[a], RING[b]);
            (da.0 - db.0).abs().max((da.1 - db.1).abs()) == 1
        });
        let c4 = components(&bg, |a, b| {
            let (da, db) = (RING[a], RING[b]);
            (da.0 - db.0).abs() + (da.1 - db.1).abs() == 1
        });
        let touching = c4.iter().filter(|c| c.iter().any(|&k| k % 2 == 0)).count();
        *slot = c8.len() == 1 && touching == 1;
    }
    t
}

/// The points of `(bucket, point)` pairs in bucket order, and in their given order within a
/// bucket (a stable counting sort), with the start of each bucket (`start[b]..start[b + 1]`).
fn bucket_order(items: &[(u16, u32)]) -> (Vec<u32>, Vec<u32>) {
    let nb = items.iter().map(|&(k, _)| k as usize + 1).max().unwrap_or(0);
    let mut start = vec![0u32; nb + 1];
    for &(k, _) in items {
        start[k as usize + 1] += 1;
    }
    crate::csr::offsets_from_counts(&mut start);
    let mut at = start.clone();
    let mut out = vec![0u32; items.len()];
    for &(k, x) in items {
        out[at[k as usize] as usize] = x;
        at[k as usize] += 1;
    }
    (out, start)
}

/// [`simple_table`], computed once per process: building it takes a few hundred small
/// allocations, which showed in the profile of small images.
fn simple() -> &'static [bool; 256] {
    static TABLE: std::sync::OnceLock<[bool; 256]> = std::sync::OnceLock::new();
    TABLE.get_or_init(simple_table)
}

fn components(set: &[usize], adj: impl Fn(usize, usize) -> bool) -> Vec<Vec<usize>> {
    let mut seen = vec![false; set.len()];
    let mut out = Vec::new();
    for s in 0..set.len() {
        if seen[s] {
            continue;
        }
        seen[s] = true;
        let mut comp = vec![set[s]];
        let mut stack = vec![s];
        while let Some(i) = stack.pop() {
            for j in 0..set.len() {
                if !seen[j] && adj(set[i], set[j]) {
                    seen[j] = true;
                    comp.push(set[j]);
                    stack.push(j);
                }
            }
        }
        out.push(comp);
    }
    out
}

/// The coarse pass of ridge-following: the same removal of simple points, lowest first, on
/// the network's cells instead of the half-grid, keeping the ridge cells and both cells of
/// every constructed ridge point. What remains is a band around the ridge with the topology
/// of the free region; the half-grid is then built on that band only, which spares the fine
/// pass most of the image. Returns the kept cells (a padded mask).
///
/// ```
/// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, ridge::coarse};
/// let g = Grid::from_labels(&[0; 9], 3, 3).unwrap();
/// let h = Heights::compute(&g, Connectivity::C8);
/// let mut ridge = vec![false; g.labels.len()];
/// ridge[g.index(1, 1)] = true;
/// let kept = coarse(&g, &h, &ridge, None);
/// assert_eq!(kept.iter().filter(|&&k| k).count(), 1);
/// ```
pub fn coarse(g: &Grid, h: &Heights, cells: &[bool], pts: Option<&RidgePoints>) -> Vec<bool> {
    coarse_state(g, h, cells, pts).iter().map(|&s| s & IN != 0).collect()
}

/// [`coarse`], returning the state bytes of the cells instead of a mask (a cell is kept
/// when its [`IN`] bit is set), which spares the whole job a pass and an array.
pub(crate) fn coarse_state(
    g: &Grid,
    h: &Heights,
    cells: &[bool],
    pts: Option<&RidgePoints>,
) -> Vec<u8> {
    let mut rows = CoarseRows::new(g);
    let none = vec![false; if pts.is_some() { 0 } else { g.labels.len() }];
    let (east, south) = pts.map_or((&none, &none), |r| (&r.east, &r.south));
    let pad = crate::grid::PAD;
    for j in 0..g.h {
        rows.row(g, (j + pad) * g.pw + pad, cells, east, south, &h.value);
    }
    rows.finish(g)
}

/// The first stage of the coarse pass, a row at a time: each free cell's state (in the set,
/// an anchor or not) and bucket (`floor(4 * height)`). A row can be done as soon as its
/// heights, its ridge cells and the constructed points on its four sides are final, so the
/// fused 8-connected scans do it one row behind their last scan, on rows still in cache
/// ([`CoarseRows::finish`] then removes the cells).
pub(crate) struct CoarseRows {
    st: Vec<u8>,
    bucket: Vec<u16>,
}

impl CoarseRows {
    pub(crate) fn new(g: &Grid) -> CoarseRows {
        // Every byte is written: the image cells row by row, the ring here.
        let mut st = crate::pool::take_stale::<u8>(g.labels.len());
        crate::grid::fill_ring(&mut st, g.pw, g.ph, 0);
        // Written for the image's cells; the ring's are stale, and never used (its cells
        // are not free).
        let bucket = crate::pool::take_stale::<u16>(g.labels.len());
        CoarseRows { st, bucket }
    }

    /// The image row starting at padded index `r`; `east` and `south` are the constructed
    /// points (all `false` without SKEL-3).
    #[inline(always)]
    pub(crate) fn row(
        &mut self,
        g: &Grid,
        r: usize,
        cells: &[bool],
        east: &[bool],
        south: &[bool],
        value: &[f64],
    ) {
        let (w, pw) = (g.w, g.pw);
        // A free cell is an anchor when it is a ridge cell or either cell of a constructed
        // point: east of it or of its west neighbour, south of it or of its north one.
        let (lab, cl) = (&g.labels[r..r + w], &cells[r..r + w]);
        let (e, e1) = (&east[r..r + w], &east[r - 1..r - 1 + w]);
        let (so, s1) = (&south[r..r + w], &south[r - pw..r - pw + w]);
        let out = &mut self.st[r..r + w];
        for i in 0..w {
            let anchor = cl[i] | e[i] | e1[i] | so[i] | s1[i];
            out[i] = if lab[i] == 0 { IN | ((anchor as u8) * ANCHOR) } else { 0 };
        }
        let v = &value[r..r + w];
        let bk = &mut self.bucket[r..r + w];
        for i in 0..w {
            bk[i] = bucket_of(v[i]);
        }
    }

    /// Remove the cells, lowest bucket first (following in order only the cells where that
    /// order matters, [`crate::coarse`]); the state bytes of the cells (a cell is kept when
    /// its [`IN`] bit is set).
    pub(crate) fn finish(self, g: &Grid) -> Vec<u8> {
        let CoarseRows { mut st, bucket } = self;
        crate::coarse::remove(g, &mut st, &bucket, simple());
        crate::pool::give(bucket);
        st
    }
}

/// The coarse pass's bucket of a height: `floor(4 * height)`, saturated at `u16::MAX`.
#[inline(always)]
fn bucket_of(v: f64) -> u16 {
    // `min` and `max` return the other argument for a NaN, so the float is a number in
    // [0, 65535]. SAFETY: it truncates to an `i32` (the checked `as` does not vectorise).
    unsafe { (4.0 * v).min(u16::MAX as f64).max(0.0).to_int_unchecked::<i32>() as u16 }
}

/// How many visits ahead [`HalfGrid::thin`] fetches a point's rows.
const AHEAD: usize = 16;

/// Hint the cache to fetch the three rows (of width `pw`) of cell `p`'s neighbourhood.
#[inline(always)]
fn prefetch_rows(st: &[u8], p: usize, pw: usize) {
    for y in [p.wrapping_sub(pw), p, p + pw] {
        crate::hint::prefetch(st, y);
    }
}

/// The indices of the bytes of `s` with a bit of `bit` set, ascending; read eight bytes at
/// a time, skipping empty words (the sets looked for are sparse).
pub(crate) fn set_bytes(s: &[u8], bit: u8) -> impl Iterator<Item = usize> + '_ {
    debug_assert!(bit.is_power_of_two());
    let shift = bit.trailing_zeros();
    (0..s.len().div_ceil(8)).flat_map(move |k| {
        // A whole word read as one (a copy of a varying length was a call to `memcpy`).
        let b = match s.get(8 * k..8 * k + 8) {
            Some(c) => <[u8; 8]>::try_from(c).expect("eight bytes"),
            None => {
                let mut b = [0u8; 8];
                b[..s.len() - 8 * k].copy_from_slice(&s[8 * k..]);
                b
            }
        };
        // The bit of each byte moved to its lowest place, then the eight gathered into one
        // byte by a multiply (byte i's to bit i; no two partial products overlap).
        let low = (u64::from_le_bytes(b) >> shift) & 0x0101_0101_0101_0101;
        let mut m = (low.wrapping_mul(0x0102_0408_1020_4080) >> 56) as u8;
        std::iter::from_fn(move || {
            (m != 0).then(|| {
                let i = m.trailing_zeros() as usize;
                m &= m - 1;
                8 * k + i
            })
        })
    })
}

/// [`HalfGrid::cells_of`] for point `x` of a half-grid of width `half_w` (for callers that
/// keep only the width, as the skeletal graph does).
#[inline(always)]
pub(crate) fn point_cells(g: &Grid, half_w: usize, x: usize) -> ([usize; 4], usize) {
    let mut out = [0usize; 4];
    let mut k = 0;
    for_each_point_cell(g, half_w, x, |c| {
        out[k] = c;
        k += 1;
    });
    (out, k)
}

/// Call `f` on each cell of [`point_cells`], in the same order. For callers that go on to
/// each cell's contacts: handing the cells over in an array written a slot at a time and
/// then read whole stalled on the stores (the store-to-load forwarding fails).
#[inline(always)]
pub(crate) fn for_each_point_cell(g: &Grid, half_w: usize, x: usize, mut f: impl FnMut(usize)) {
    let (hx, hy) = (x % half_w, x / half_w);
    let p = (hy / 2) * g.pw + hx / 2;
    let (pw, cand) = (g.pw, [p, p + 1, p + g.pw, p + g.pw + 1]);
    // Whole arrays, then one loop (one copy of `f`): the same cells in the same order.
    let (cand, k) = match (hx % 2, hy % 2) {
        (0, 0) => (cand, 1),
        (1, 0) => (cand, 2),
        (0, 1) => ([p, p + pw, 0, 0], 2),
        _ => (cand, 4),
    };
    for &c in &cand[..k] {
        if g.labels[c] == 0 {
            f(c);
        }
    }
}

impl Drop for HalfGrid {
    fn drop(&mut self) {
        crate::pool::give(std::mem::take(&mut self.state));
    }
}

impl HalfGrid {
    /// An empty half-grid over the padded network.
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_labels(&[0], 1, 1).unwrap();
    /// assert_eq!(utak_skeleton::ridge::HalfGrid::new(&g).state.len(), 9 * 9);
    /// ```
    pub fn new(g: &Grid) -> HalfGrid {
        let w = 2 * g.pw - 1;
        let h = 2 * g.ph - 1;
        HalfGrid { w, h, state: crate::pool::take(w * h, 0u8), cells: None }
    }

    /// Mark free points and anchors on a half-grid just made (it only sets bits): `keep`
    /// are the cells taken as free (the free cells, or what [`coarse`] kept of them),
    /// `cells` the ridge cells, `pts` the constructed ridge points (if any).
    pub fn mark(&mut self, g: &Grid, keep: &[bool], cells: &[bool], pts: Option<&RidgePoints>) {
        self.cells = None;
        for (py, row) in Rows::interior(g).iter() {
            for &p in row {
                self.mark_cell(g, p as usize, py, |p| keep[p], cells, pts);
            }
        }
    }

    /// [`HalfGrid::mark`] with the kept cells those of the coarse pass's state bytes
    /// (`band[p] & IN`). Only a kept cell and its west neighbour can carry points (the
    /// cell itself, the side midpoints east and south of it and the centre south-east of
    /// it need the cell; the centre south-east of its west neighbour needs only it and the
    /// cell below that neighbour), so only those are visited, found eight bytes at a time,
    /// and they are kept for [`HalfGrid::thin`] and [`HalfGrid::points_in`], which then
    /// skip the rest of the half-grid too (the band is a tenth of the image or less).
    pub(crate) fn mark_band(&mut self, g: &Grid, band: &[u8], cells: &[bool], pts: Option<&RidgePoints>) {
        let f = |p: usize| band[p] & IN != 0;
        let pw = g.pw;
        let mut rows = Rows { cells: Vec::new(), start: vec![0] };
        for py in 0..g.ph {
            // Kept cells are free image cells, at least PAD from the array's edges, so
            // their west neighbours are off its outer ring too.
            for px in set_bytes(&band[py * pw..(py + 1) * pw], IN) {
                debug_assert!(px >= crate::grid::PAD && py >= crate::grid::PAD);
                let q = py * pw + px;
                if !f(q - 1) {
                    rows.cells.push(q as u32 - 1);
                }
                rows.cells.push(q as u32);
            }
            rows.start.push(rows.cells.len() as u32);
        }
        for (py, row) in rows.iter() {
            for &p in row {
                self.mark_cell(g, p as usize, py, f, cells, pts);
            }
        }
        self.cells = Some(rows);
    }

    /// The points at, east of, south of and south-east of padded cell `p` (see
    /// [`HalfGrid::mark`]).
    #[inline(always)]
    fn mark_cell(&mut self, g: &Grid, p: usize, py: usize, f: impl Fn(usize) -> bool, cells: &[bool], pts: Option<&RidgePoints>) {
        let pw = g.pw;
        let base = 2 * py * self.w + 2 * (p - py * pw);
        // Without branches (which of the four points are in varies from cell to cell along
        // the band): each point's bits are or-ed in, nothing where it is out.
        let (here, east, south) = (f(p), f(p + 1), f(p + pw));
        let (e, s) = pts.map_or((false, false), |r| (r.east[p], r.south[p]));
        let bits = |inside: bool, anchor: bool| (inside as u8) * (IN | ((anchor as u8) * ANCHOR));
        self.state[base] |= bits(here, cells[p]);
        self.state[base + 1] |= bits(here & east, e);
        self.state[base + self.w] |= bits(here & south, s);
        self.state[base + self.w + 1] |= bits((here & f(p + pw + 1)) | (east & south), false);
    }


    /// The neighbourhood mask of point `x` (bit `k` set when neighbour [`RING`]`[k]` is in).
    #[inline]
    pub fn mask(&self, x: usize) -> u8 {
        self.look(x, false).0
    }

    /// From the same loads: the neighbourhood mask of point `x`, and which neighbours would
    /// need a second look if `x` went (in the set, looked at, not queued; anchors only in
    /// thinning's second phase).
    #[inline(always)]
    fn look(&self, x: usize, phase2: bool) -> (u8, u8) {
        let (mut m, mut again) = (0u8, 0u8);
        let skip = if phase2 { 0 } else { ANCHOR };
        for (k, &y) in self.neighbours(x).iter().enumerate() {
            let t = self.state[y];
            m |= (t & IN) << k;
            again |= ((t & (IN | DONE | QUEUED | skip) == IN | DONE) as u8) << k;
        }
        (m, again)
    }

    #[inline]
    fn neighbours(&self, x: usize) -> [usize; 8] {
        let w = self.w;
        [x + 1, x + 1 - w, x - w, x - 1 - w, x - 1, x - 1 + w, x + w, x + 1 + w]
    }

    /// Four times the quench value at point `x`: the height of a cell, the sum of the two
    /// heights at a side midpoint, the sum of the four corner heights at a centre.
    #[inline]
    pub fn key4(&self, g: &Grid, h: &Heights, x: usize) -> f64 {
        let (hx, hy) = (x % self.w, x / self.w);
        let p = (hy / 2) * g.pw + hx / 2;
        let v = &h.value;
        match (hx % 2, hy % 2) {
            (0, 0) => 4.0 * v[p],
            (1, 0) => 2.0 * (v[p] + v[p + 1]),
            (0, 1) => 2.0 * (v[p] + v[p + g.pw]),
            _ => v[p] + v[p + 1] + v[p + g.pw] + v[p + g.pw + 1],
        }
    }

    /// Thin the free points down to the skeleton, as the module documentation describes.
    pub fn thin(&mut self, g: &Grid, h: &Heights) {
        let table = simple();
        let (points, anchors) = self.keyed_points(g, h);
        let (order, start) = bucket_order(&points);
        drop(points);
        let mut queue: Vec<u32> = Vec::new();
        for b in 0..start.len() - 1 {
            for k in start[b] as usize..start[b + 1] as usize {
                // A bucket's points are spread over the half-grid: fetch the rows round a
                // point some visits ahead, so that its neighbours are in cache when visited.
                if let Some(&y) = order.get(k + AHEAD) {
                    prefetch_rows(&self.state, y as usize, self.w);
                }
                self.visit(order[k] as usize, table, false, &mut queue);
            }
            self.drain(table, false, &mut queue);
        }
        drop(order);
        for &x in &bucket_order(&anchors).0 {
            self.visit(x as usize, table, true, &mut queue);
            self.drain(table, true, &mut queue);
        }
    }

    /// The points of the band as `(bucket, point)` in raster order of the half-grid, the
    /// free points and the anchors apart; the bucket is `floor(key4)`, saturated at
    /// `u16::MAX` (the order of removal among points more than 16383 cells high is then by
    /// raster position only).
    #[allow(clippy::type_complexity)]
    fn keyed_points(&self, g: &Grid, h: &Heights) -> (Vec<(u16, u32)>, Vec<(u16, u32)>) {
        match &self.cells {
            Some(rows) => self.keyed_points_of(g, h, rows),
            None => self.keyed_points_of(g, h, &Rows::interior(g)),
        }
    }

    /// [`HalfGrid::keyed_points`] of the points of `rows`' cells (the points of the others
    /// must be out).
    #[allow(clippy::type_complexity)]
    fn keyed_points_of(&self, g: &Grid, h: &Heights, rows: &Rows) -> (Vec<(u16, u32)>, Vec<(u16, u32)>) {
        let (mut points, mut anchors) = (Vec::new(), Vec::new());
        // The points of the half-grid row below the cells' row, appended after it.
        let (mut points_below, mut anchors_below) = (Vec::new(), Vec::new());
        let v = &h.value;
        let q = |k: f64| k.min(u16::MAX as f64) as u16;
        for (py, row) in rows.iter() {
            points.append(&mut points_below);
            anchors.append(&mut anchors_below);
            for &p in row {
                let p = p as usize;
                let x = 2 * py * self.w + 2 * (p - py * g.pw);
                // Only a kept cell has points of the band at or right/below it.
                if self.state[x] & IN == 0
                    && self.state[x + 1] & IN == 0
                    && self.state[x + self.w] & IN == 0
                    && self.state[x + self.w + 1] & IN == 0
                {
                    continue;
                }
                let (a, b, c, d) = (v[p], v[p + 1], v[p + g.pw], v[p + g.pw + 1]);
                let keys = [
                    (x, q(4.0 * a)),
                    (x + 1, q(2.0 * (a + b))),
                    (x + self.w, q(2.0 * (a + c))),
                    (x + self.w + 1, q(a + b + c + d)),
                ];
                for (i, (y, k)) in keys.into_iter().enumerate() {
                    let s = self.state[y];
                    if s & IN != 0 {
                        let to = match (s & ANCHOR != 0, i < 2) {
                            (true, true) => &mut anchors,
                            (true, false) => &mut anchors_below,
                            (false, true) => &mut points,
                            (false, false) => &mut points_below,
                        };
                        to.push((k, y as u32));
                    }
                }
            }
        }
        points.append(&mut points_below);
        anchors.append(&mut anchors_below);
        (points, anchors)
    }

    fn drain(&mut self, table: &[bool; 256], phase2: bool, queue: &mut Vec<u32>) {
        let mut head = 0;
        while head < queue.len() {
            let x = queue[head] as usize;
            head += 1;
            self.state[x] &= !QUEUED;
            self.visit(x, table, phase2, queue);
        }
        queue.clear();
    }

    #[inline(always)]
    fn visit(&mut self, x: usize, table: &[bool; 256], phase2: bool, queue: &mut Vec<u32>) {
        let s = self.state[x];
        if s & IN == 0 {
            return;
        }
        self.state[x] = s | DONE;
        // The second-look mask is nearly always empty, so its loop below is one
        // well-predicted branch, where a loop over the neighbours in the set ran a varying
        // number of times.
        let (m, mut again) = self.look(x, phase2);
        let nb = self.neighbours(x);
        if !table[m as usize] {
            return;
        }
        if s & ANCHOR != 0 && (!phase2 || m.count_ones() < 2) {
            return;
        }
        self.state[x] &= !IN;
        while again != 0 {
            let y = nb[again.trailing_zeros() as usize];
            again &= again - 1;
            self.state[y] |= QUEUED;
            queue.push(y as u32);
        }
    }

    /// The points in the set, ascending. The half-grid is mostly empty after thinning, so it
    /// is read eight bytes at a time and empty words are skipped.
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_labels(&[0; 4], 2, 2).unwrap();
    /// let mut hg = utak_skeleton::ridge::HalfGrid::new(&g);
    /// hg.state[17] = utak_skeleton::ridge::IN;
    /// assert_eq!(hg.points_in(), vec![17]);
    /// ```
    pub fn points_in(&self) -> Vec<u32> {
        let Some(rows) = &self.cells else {
            return set_bytes(&self.state, IN).map(|x| x as u32).collect();
        };
        // The points of a cell row lie on two half-grid rows: the upper row's (the cell and
        // its east midpoint) for every cell of the row, then the lower row's.
        let pw = self.w.div_ceil(2); // the half-grid is 2 pw - 1 wide
        // Every point looked at is written to the next free slot, which only advances when
        // the point is in (without a branch: which points are in varies along the band).
        let mut out = vec![0u32; 4 * rows.cells.len()];
        let mut n = 0;
        for (py, row) in rows.iter() {
            for below in [0, self.w] {
                for &p in row {
                    let x = 2 * py * self.w + 2 * (p as usize - py * pw) + below;
                    for y in [x, x + 1] {
                        out[n] = y as u32;
                        n += (self.state[y] & IN) as usize;
                    }
                }
            }
        }
        out.truncate(n);
        out
    }

    /// Image coordinates `(x, y)` of half-grid point `x` (cell centres at integers).
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_labels(&[0; 4], 2, 2).unwrap();
    /// let hg = utak_skeleton::ridge::HalfGrid::new(&g);
    /// assert_eq!(hg.position(5 * hg.w + 4), (0.0, 0.5));
    /// ```
    pub fn position(&self, x: usize) -> (f64, f64) {
        let pad = crate::grid::PAD as f64;
        ((x % self.w) as f64 / 2.0 - pad, (x / self.w) as f64 / 2.0 - pad)
    }

    /// The padded cells whose contacts a point carries: the cell itself, the two cells of a
    /// side midpoint, or the free corners of a centre.
    pub fn cells_of(&self, g: &Grid, x: usize) -> ([usize; 4], usize) {
        point_cells(g, self.w, x)
    }

    /// The union of the contacts of a point's cells, sorted, into `out`.
    pub fn contacts_of(&self, g: &Grid, c: &Contacts, x: usize, out: &mut Vec<u32>) {
        out.clear();
        let (cells, k) = self.cells_of(g, x);
        for &p in &cells[..k] {
            out.extend_from_slice(c.get(p));
        }
        out.sort_unstable();
        out.dedup();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Connectivity;

    /// The set bytes are found eight at a time: the same as looking at each.
    #[test]
    fn set_bytes_finds_each_set_byte() {
        let mut x = 12345u64;
        for len in 0..70 {
            let s: Vec<u8> = (0..len)
                .map(|_| {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    (x % 256) as u8 & (IN | ANCHOR | DONE)
                })
                .collect();
            for bit in [IN, ANCHOR, DONE] {
                let want: Vec<usize> = (0..len).filter(|&i| s[i] & bit != 0).collect();
                assert_eq!(set_bytes(&s, bit).collect::<Vec<_>>(), want, "length {len}, bit {bit}");
            }
        }
    }

    /// Marking only the band's cells (and their west neighbours) sets the same points as
    /// marking every cell, and thinning and listing the points then look only there: the
    /// same keyed points, the same thinned half-grid, the same points in.
    #[test]
    fn the_band_marks_and_thins_as_the_whole_half_grid_does() {
        for seed in 0..1500 {
            let (img, w, h) = crate::reference::image(seed);
            let g = Grid::from_labels(&img, w, h).unwrap();
            for conn in [Connectivity::C8, Connectivity::C16] {
                let (hts, _, r, p) = RidgePoints::scans(&g, conn);
                let band = coarse_state(&g, &hts, &r, Some(&p));
                let keep: Vec<bool> = band.iter().map(|&s| s & IN != 0).collect();
                let mut whole = HalfGrid::new(&g);
                whole.mark(&g, &keep, &r, Some(&p));
                let mut sparse = HalfGrid::new(&g);
                sparse.mark_band(&g, &band, &r, Some(&p));
                assert_eq!(whole.state, sparse.state, "seed {seed}");
                assert_eq!(whole.keyed_points(&g, &hts), sparse.keyed_points(&g, &hts), "seed {seed}");
                whole.thin(&g, &hts);
                sparse.thin(&g, &hts);
                assert_eq!(whole.state, sparse.state, "seed {seed}");
                let brute: Vec<u32> = (0..whole.state.len()).filter(|&x| whole.state[x] & IN != 0).map(|x| x as u32).collect();
                assert_eq!(whole.points_in(), brute, "seed {seed}");
                assert_eq!(sparse.points_in(), brute, "seed {seed}");
            }
        }
    }
}
