//! The digital representation: the projection of Cartesian shapes onto the TABLE (III.1.1).
//!
//! The digital representation of a closed polygon `P` is every square whose open interior
//! meets `P` (SPEC §2). Because `P` is the closure of its interior, that is every square whose
//! open interior meets the open interior of `P`: the squares the polygon covers with positive
//! area. Coordinates are meaningful to [`TOL`], so a polygon must reach more than `TOL` into a
//! square's interior to claim it; the contact computations of the actions use the same rule,
//! so a shape that halts at a contact never claims the square it touched.
//!
//! The thesis decomposes concave shapes by hand into convex parts; here a scanline sweep
//! does it for any set of rings under the even-odd rule (so a polygon with holes, like the
//! frame outside the verge, works too).

use crate::geom::{P2, TOL};
use std::cell::RefCell;

/// Visit every square `(i, j)` of the `w x h` TABLE in the digital representation of the
/// region bounded by `rings` (even-odd rule), each once, row by row.
///
/// ```
/// use utak_tabletop::{digital::digitize, geom::P2};
/// let unit = [P2::new(2.0, 3.0), P2::new(3.0, 3.0), P2::new(3.0, 4.0), P2::new(2.0, 4.0)];
/// let mut squares = vec![];
/// digitize(&[&unit[..]], 10, 10, |i, j| squares.push((i, j)));
/// assert_eq!(squares, vec![(2, 3)]);          // aligned: one square
/// let moved: Vec<P2> = unit.iter().map(|&p| p + P2::new(0.1, 0.1)).collect();
/// squares.clear();
/// digitize(&[&moved[..]], 10, 10, |i, j| squares.push((i, j)));
/// assert_eq!(squares.len(), 4);               // moved diagonally: four
/// ```
pub fn digitize(rings: &[&[P2]], w: usize, h: usize, visit: impl FnMut(usize, usize)) {
    // The buffers are kept per thread between calls (the actions digitize a moved object at
    // every step); a nested call (from `visit`) gets fresh ones.
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut s) => {
            digitize_with(&mut s, rings, w, h, visit);
            s.trim();
        }
        Err(_) => digitize_with(&mut Scratch::default(), rings, w, h, visit),
    })
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// The working buffers of [`digitize`].
#[derive(Default)]
struct Scratch {
    edges: Vec<(P2, P2)>,
    verticals: Vec<(f64, f64, f64)>,
    flats: Vec<(f64, f64, f64)>,
    v_on: Vec<usize>,
    v_off: Vec<usize>,
    active: Vec<Active>,
    row: RowBufs,
}

impl Scratch {
    /// Let go of buffers a very large region grew (kept ones stay small).
    fn trim(&mut self) {
        const KEEP: usize = 1 << 14;
        fn cap<T>(v: &mut Vec<T>) {
            if v.capacity() > KEEP {
                *v = Vec::new();
            }
        }
        cap(&mut self.edges);
        cap(&mut self.verticals);
        cap(&mut self.flats);
        cap(&mut self.v_on);
        cap(&mut self.v_off);
        cap(&mut self.active);
        let r = &mut self.row;
        cap(&mut r.diff);
        cap(&mut r.flip);
        cap(&mut r.mark);
        cap(&mut r.events);
        cap(&mut r.v_flip);
        cap(&mut r.v_mark);
        cap(&mut r.v_x);
        cap(&mut r.v_at);
    }
}

fn digitize_with(scratch: &mut Scratch, rings: &[&[P2]], w: usize, h: usize, mut visit: impl FnMut(usize, usize)) {
    // Slanted edges with a.y < b.y; vertical ones as (y0, y1, x); horizontal ones as
    // (y, x0, x1).
    let Scratch { edges, verticals, flats, v_on, v_off, active, row: bufs } = scratch;
    edges.clear();
    verticals.clear();
    flats.clear();
    active.clear();
    let (mut ymin, mut ymax) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut xmin, mut xmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for ring in rings {
        let n = ring.len();
        for k in 0..n {
            let (a, b) = (ring[k], ring[(k + 1) % n]);
            ymin = ymin.min(a.y);
            ymax = ymax.max(a.y);
            xmin = xmin.min(a.x);
            xmax = xmax.max(a.x);
            if a.y == b.y {
                flats.push((a.y, a.x.min(b.x), a.x.max(b.x)));
            } else if a.x == b.x {
                verticals.push((a.y.min(b.y), a.y.max(b.y), a.x));
            } else {
                edges.push(if a.y < b.y { (a, b) } else { (b, a) });
            }
        }
    }
    if (edges.is_empty() && verticals.is_empty()) || w == 0 || h == 0 {
        return;
    }
    edges.sort_unstable_by(|e, f| e.0.y.total_cmp(&f.0.y));
    flats.sort_unstable_by(|e, f| e.0.total_cmp(&f.0));
    v_on.clear();
    v_on.extend(0..verticals.len());
    v_on.sort_unstable_by(|&a, &b| verticals[a].0.total_cmp(&verticals[b].0));
    v_off.clear();
    v_off.extend_from_slice(v_on);
    v_off.sort_unstable_by(|&a, &b| verticals[a].1.total_cmp(&verticals[b].1));
    let j0 = (ymin + TOL).floor().max(0.0) as usize;
    let j1 = ((ymax - TOL).ceil() as i64).min(h as i64);
    // Columns a claimed square or an event can have: the rings' x-extent on the TABLE, and
    // up to the TABLE's east edge when a ring reaches beyond it (the region may run on).
    let lo = (floor_i(xmin) - 1).clamp(0, w as i64) as u32;
    let hi = (ceil_i(xmax) + 2).clamp(0, w as i64) as u32;
    let mut row = Row::new(w, lo.min(hi), hi, verticals.len(), std::mem::take(bufs));
    let (mut next, mut next_flat, mut next_on, mut next_off) = (0, 0, 0, 0);
    for j in j0..j1.max(0) as usize {
        let (ya, yb, ym) = (j as f64 + TOL, (j + 1) as f64 - TOL, j as f64 + 0.5);
        // Slanted edges whose open y-range meets (ya, yb), vertical ones crossing y = ym.
        while next < edges.len() && edges[next].0.y < yb {
            let (a, b) = edges[next];
            active.push(Active { ax: a.x, ay: a.y, bx: b.x, by: b.y, slope: (b.x - a.x) / (b.y - a.y) });
            next += 1;
        }
        while next_on < v_on.len() && verticals[v_on[next_on]].0 <= ym {
            row.vertical_on(v_on[next_on], verticals[v_on[next_on]].2);
            next_on += 1;
        }
        while next_off < v_off.len() && verticals[v_off[next_off]].1 <= ym {
            row.vertical_off(v_off[next_off], verticals[v_off[next_off]].2);
            next_off += 1;
        }
        // Horizontal edges strictly inside the strip.
        while next_flat < flats.len() && flats[next_flat].0 <= ya {
            next_flat += 1;
        }
        let row_flats = flats[next_flat..].iter().take_while(|f| f.0 < yb);
        if active.is_empty() && row.verticals() == 0 && row_flats.clone().next().is_none() {
            continue;
        }
        row.begin(active.len());
        for &(_, x0, x1) in row_flats {
            row.cover(x0, x1);
        }
        // One pass: drop the edges that ended below the strip (their order does not
        // matter), scan the others.
        let mut k = 0;
        while k < active.len() {
            let e = active[k];
            if e.by <= ya {
                active.swap_remove(k);
                continue;
            }
            k += 1;
            if e.ay <= ya && e.by >= yb {
                // Through the whole strip (most edges of most rows).
                let (x0, x1) = (e.at(ya), e.at(yb));
                if x0 != x1 && row.steep(x0.min(x1), x0.max(x1)) {
                    continue;
                }
                row.cover(x0.min(x1), x0.max(x1));
                if x0 == x1 {
                    // As good as vertical: its extent claims nothing by itself.
                    row.cross_vertical(x0);
                } else {
                    // Where the crossing lies matters only to squares the edge's extent
                    // claims anyway, so the mean of its ends is as good as x(ym).
                    row.cross(0.5 * (x0 + x1));
                }
                continue;
            }
            let (x0, x1) = (e.at(ya.max(e.ay)), e.at(yb.min(e.by)));
            row.cover(x0.min(x1), x0.max(x1));
            if e.ay <= ym && ym < e.by {
                let xm = e.at(ym);
                if x0 == x1 {
                    row.cross_vertical(xm);
                } else {
                    row.cross(xm);
                }
            }
        }
        row.emit(|i| visit(i, j));
    }
    *bufs = row.bufs;
}

/// A slanted edge met by the scanline, `ay < by`.
#[derive(Clone, Copy)]
struct Active {
    ax: f64,
    ay: f64,
    bx: f64,
    by: f64,
    slope: f64,
}

impl Active {
    /// x on the edge at height `y` in `[ay, by]` (its ends exactly at its ends).
    #[inline]
    fn at(&self, y: f64) -> f64 {
        if y <= self.ay {
            self.ax
        } else if y >= self.by {
            self.bx
        } else {
            self.ax + (y - self.ay) * self.slope
        }
    }
}

/// Floor of a finite `x` as an integer (saturating far off the TABLE).
#[inline]
fn floor_i(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x {
        t - 1
    } else {
        t
    }
}

/// Ceiling of a finite `x` as an integer.
#[inline]
fn ceil_i(x: f64) -> i64 {
    -floor_i(-x)
}

/// One row of the scanline: the x-set of the polygon within the row's strip
/// `ya < y < yb` (`ya = j + TOL`, `yb = j + 1 - TOL`) is the x-extent of its boundary in the
/// strip together with its interior on the middle line `y = j + 0.5`:
///
/// - every edge covers its x-range over the strip ([`Row::cover`]);
/// - on the middle line, a square is inside when an odd number of crossings lie left of its
///   shrunk interior ([`Row::cross`]), and claimed when a vertical edge runs through it
///   ([`Row::cross_vertical`]; a slanted edge through it claims it by its extent).
///
/// A square `i` is claimed when its interior shrunk by `TOL`, `(i + TOL, i + 1 - TOL)`,
/// meets that set. (If the shrunk square meets the polygon but no edge's extent, its column
/// is either wholly inside the polygon or crossed by a vertical edge through the middle.)
/// Work is proportional to the slanted edges crossing the row: events are bucketed per
/// column when they are dense, sorted when they are sparse. Vertical edges stay in the
/// buckets from the row they start in to the row they end in (a comb's teeth cost nothing
/// per row).
struct Row {
    w: usize,
    /// Dense mode: one bucket per column from `base`; sparse mode: the events.
    dense: bool,
    base: u32,
    bufs: RowBufs,
}

/// A row's buffers (kept between calls of [`digitize`]).
#[derive(Default)]
struct RowBufs {
    /// Dense buckets: cover count changes, parity flips, single claimed columns.
    diff: Vec<i32>,
    flip: Vec<u8>,
    mark: Vec<u8>,
    /// Sparse events `(column << 2) | kind` (kind 0: cover starts, 1: cover ends (one past
    /// its last square), 2: the parity flips for this column and those after it, 3: this
    /// column only).
    events: Vec<u64>,
    /// The vertical edges crossing the middle line: their parity flips and claimed
    /// columns per column, and their `x` (with where each one is in that list).
    v_flip: Vec<u8>,
    v_mark: Vec<u32>,
    v_x: Vec<(f64, usize)>,
    v_at: Vec<usize>,
}

impl Row {
    /// A row of a `w`-wide TABLE whose claimed squares lie in columns `lo..hi`, for a region
    /// with `verticals` vertical edges, in the buffers `bufs`.
    fn new(w: usize, lo: u32, hi: u32, verticals: usize, mut bufs: RowBufs) -> Row {
        let span = (hi.max(lo) - lo) as usize + 1;
        fn fresh<T: Clone>(v: &mut Vec<T>, n: usize, x: T) {
            v.clear();
            v.resize(n, x);
        }
        fresh(&mut bufs.diff, span, 0);
        fresh(&mut bufs.flip, span, 0);
        fresh(&mut bufs.mark, span, 0);
        fresh(&mut bufs.v_flip, span, 0);
        fresh(&mut bufs.v_mark, span, 0);
        fresh(&mut bufs.v_at, verticals, usize::MAX);
        bufs.v_x.clear();
        bufs.events.clear();
        Row { w, dense: false, base: lo, bufs }
    }

    /// How many vertical edges cross the middle line.
    fn verticals(&self) -> usize {
        self.bufs.v_x.len()
    }

    /// Bucket of a column (within the span by construction, the rings' x-extent; clamped
    /// all the same).
    #[inline]
    fn bucket(&self, col: u32) -> usize {
        (col.saturating_sub(self.base) as usize).min(self.bufs.diff.len() - 1)
    }

    /// The parity column and the claimed column (if any) of a vertical edge at `x`.
    #[inline]
    fn vertical_columns(&self, x: f64) -> (Option<u32>, Option<u32>) {
        let k = ceil_i(x - TOL).max(0);
        let i = floor_i(x);
        let within = i >= 0 && i < self.w as i64 && x > i as f64 + TOL && x < (i + 1) as f64 - TOL;
        ((k < self.w as i64).then_some(k as u32), within.then_some(i as u32))
    }

    /// Vertical edge `id` at `x` starts crossing the middle line.
    fn vertical_on(&mut self, id: usize, x: f64) {
        let (k, i) = self.vertical_columns(x);
        if let Some(k) = k {
            let b = self.bucket(k);
            self.bufs.v_flip[b] ^= 1;
        }
        if let Some(i) = i {
            let b = self.bucket(i);
            self.bufs.v_mark[b] += 1;
        }
        self.bufs.v_at[id] = self.bufs.v_x.len();
        self.bufs.v_x.push((x, id));
    }

    /// Vertical edge `id` at `x` no longer crosses it.
    fn vertical_off(&mut self, id: usize, x: f64) {
        let (k, i) = self.vertical_columns(x);
        if let Some(k) = k {
            let b = self.bucket(k);
            self.bufs.v_flip[b] ^= 1;
        }
        if let Some(i) = i {
            let b = self.bucket(i);
            self.bufs.v_mark[b] -= 1;
        }
        let at = self.bufs.v_at[id];
        self.bufs.v_x.swap_remove(at);
        if at < self.bufs.v_x.len() {
            let moved = self.bufs.v_x[at].1;
            self.bufs.v_at[moved] = at;
        }
    }

    /// Start a row expecting about `m` boundary pieces: bucket per column when that costs
    /// no more than sorting them.
    fn begin(&mut self, m: usize) {
        self.dense = self.bufs.diff.len() <= 4 * (m + self.bufs.v_x.len()) + 16;
        if self.dense {
            self.bufs.diff.iter_mut().for_each(|v| *v = 0);
            self.bufs.flip.iter_mut().for_each(|v| *v = 0);
            self.bufs.mark.iter_mut().for_each(|v| *v = 0);
        } else {
            self.bufs.events.clear();
            for k in 0..self.bufs.v_x.len() {
                let x = self.bufs.v_x[k].0;
                self.cross_vertical(x);
            }
        }
    }

    #[inline]
    fn event(&mut self, col: u32, kind: u64) {
        if self.dense {
            let c = self.bucket(col);
            match kind {
                0 => self.bufs.diff[c] += 1,
                1 => self.bufs.diff[c] -= 1,
                2 => self.bufs.flip[c] ^= 1,
                _ => self.bufs.mark[c] = 1,
            }
        } else {
            self.bufs.events.push((col as u64) << 2 | kind);
        }
    }

    /// A slanted edge through the whole strip over `[a, b]` (`a < b`) when that lies within
    /// one column's shrunk interior and one more square (most edges of a crowded row): as
    /// [`Row::cover`] and [`Row::cross`] at the middle `(a + b) / 2`, with one floor instead
    /// of three. False (nothing done) otherwise.
    #[inline]
    fn steep(&mut self, a: f64, b: f64) -> bool {
        let i0 = floor_i(a + TOL);
        let (lo, hi) = (i0 as f64, (i0 + 1) as f64);
        if i0 < 0 || i0 + 1 >= self.w as i64 || b - TOL > hi {
            return false;
        }
        // Claims square i0 alone (when it reaches into it), or nothing.
        if b - TOL > lo {
            self.event(i0 as u32, 3);
        }
        // The crossing's parity column: ceil(m - TOL) is i0 or i0 + 1 here.
        let m = 0.5 * (a + b);
        self.event((i0 + i64::from(m - TOL > lo)) as u32, 2);
        true
    }

    /// Squares whose shrunk interior meets the open interval `(a, b)`.
    #[inline]
    fn cover(&mut self, a: f64, b: f64) {
        let i0 = floor_i(a + TOL).max(0);
        let i1 = (ceil_i(b - TOL) - 1).min(self.w as i64 - 1);
        if i0 <= i1 {
            self.event(i0 as u32, 0);
            self.event(i1 as u32 + 1, 1);
        }
    }

    /// The boundary crosses the middle line at `x`: counted left of square `i`'s shrunk
    /// interior when `x <= i + TOL`.
    #[inline]
    fn cross(&mut self, x: f64) {
        let k = ceil_i(x - TOL).max(0);
        if k < self.w as i64 {
            self.event(k as u32, 2);
        }
    }

    /// A vertical edge crosses the middle line at `x`: as [`Row::cross`], and it claims the
    /// square whose shrunk interior it runs through (its extent is a single `x`, so
    /// [`Row::cover`] claims nothing for it).
    #[inline]
    fn cross_vertical(&mut self, x: f64) {
        let (k, i) = self.vertical_columns(x);
        if let Some(k) = k {
            self.event(k, 2);
        }
        if let Some(i) = i {
            self.event(i, 3);
        }
    }

    /// Visit the claimed squares in increasing order.
    fn emit(&mut self, mut visit: impl FnMut(usize)) {
        let w = self.w as u32;
        let (mut count, mut parity) = (0i32, 0u8);
        if self.dense {
            let base = self.base;
            for c in 0..self.bufs.diff.len() {
                count += self.bufs.diff[c];
                parity ^= self.bufs.flip[c] ^ self.bufs.v_flip[c];
                let col = base + c as u32;
                if col < w && (count > 0 || parity == 1 || self.bufs.mark[c] == 1 || self.bufs.v_mark[c] > 0) {
                    visit(col as usize);
                }
            }
            return;
        }
        // Sparse: sort the events, then walk the columns between them.
        self.bufs.events.sort_unstable();
        let m = self.bufs.events.len();
        let mut k = 0;
        while k < m {
            let col = (self.bufs.events[k] >> 2) as u32;
            let mut marked = false;
            while k < m && (self.bufs.events[k] >> 2) as u32 == col {
                match self.bufs.events[k] & 3 {
                    0 => count += 1,
                    1 => count -= 1,
                    2 => parity ^= 1,
                    _ => marked = true,
                }
                k += 1;
            }
            // Inside up to the TABLE's edge when the rest of the boundary lies beyond it.
            let until = if k < m { (self.bufs.events[k] >> 2) as u32 } else { w };
            if col < w && (marked || count > 0 || parity == 1) {
                visit(col as usize);
            }
            if count > 0 || parity == 1 {
                for c in col + 1..until.min(w) {
                    visit(c as usize);
                }
            }
        }
    }
}

/// The squares of a digital representation as a sorted list of `(i, j)`.
pub fn squares(rings: &[&[P2]], w: usize, h: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    digitize(rings, w, h, |i, j| out.push((i, j)));
    out
}

/// The square that contains a point, by half-open squares `[i, i+1) x [j, j+1)` (Utak's
/// digital representation).
pub fn square_of(p: P2) -> (i64, i64) {
    (p.x.floor() as i64, p.y.floor() as i64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The previous scanline (sub-slabs between vertex heights, all edges tested in each):
    /// quadratic for rows crossed by many edges, kept as an oracle for the new one.
    #[allow(clippy::all)]
    fn digitize_slabs(rings: &[&[P2]], w: usize, h: usize, mut visit: impl FnMut(usize, usize)) {
        let mut edges: Vec<(P2, P2)> = Vec::new();
        let (mut ymin, mut ymax) = (f64::INFINITY, f64::NEG_INFINITY);
        for ring in rings {
            let n = ring.len();
            for k in 0..n {
                let (a, b) = (ring[k], ring[(k + 1) % n]);
                ymin = ymin.min(a.y);
                ymax = ymax.max(a.y);
                if a.y != b.y {
                    // Store with a.y < b.y.
                    edges.push(if a.y < b.y { (a, b) } else { (b, a) });
                }
            }
        }
        if edges.is_empty() || w == 0 || h == 0 {
            return;
        }
        edges.sort_by(|e, f| e.0.y.total_cmp(&f.0.y));
        let j0 = (ymin + TOL).floor().max(0.0) as usize;
        let j1 = ((ymax - TOL).ceil() as i64).min(h as i64);
        let mut active: Vec<(P2, P2)> = Vec::new();
        let mut cuts: Vec<f64> = Vec::new();
        let mut xs: Vec<(f64, f64, f64)> = Vec::new();
        let mut spans: Vec<(i64, i64)> = Vec::new();
        let mut next = 0;
        for j in j0..j1.max(0) as usize {
            let (ya, yb) = (j as f64 + TOL, (j + 1) as f64 - TOL);
            // Active edges: those whose open y-range meets (ya, yb).
            while next < edges.len() && edges[next].0.y < yb {
                active.push(edges[next]);
                next += 1;
            }
            active.retain(|e| e.1.y > ya);
            if active.is_empty() {
                continue;
            }
            cuts.clear();
            cuts.push(ya);
            cuts.push(yb);
            for e in &active {
                for y in [e.0.y, e.1.y] {
                    if y > ya && y < yb {
                        cuts.push(y);
                    }
                }
            }
            cuts.sort_by(f64::total_cmp);
            cuts.dedup();
            spans.clear();
            for c in cuts.windows(2) {
                let (lo, hi) = (c[0], c[1]);
                let mid = 0.5 * (lo + hi);
                xs.clear();
                for e in &active {
                    if e.0.y < mid && e.1.y > mid {
                        let at = |y: f64| e.0.x + (e.1.x - e.0.x) * ((y - e.0.y) / (e.1.y - e.0.y));
                        xs.push((at(mid), at(lo.max(e.0.y)), at(hi.min(e.1.y))));
                    }
                }
                xs.sort_by(|a, b| a.0.total_cmp(&b.0));
                for pair in xs.chunks_exact(2) {
                    let a = pair[0].1.min(pair[0].2);
                    let b = pair[1].1.max(pair[1].2);
                    // Squares i whose interior shrunk by TOL meets the open interval (a, b).
                    let i0 = (a + TOL).floor() as i64;
                    let i1 = (b - TOL).ceil() as i64 - 1;
                    let (i0, i1) = (i0.max(0), i1.min(w as i64 - 1));
                    if i0 <= i1 {
                        spans.push((i0, i1));
                    }
                }
            }
            spans.sort_unstable();
            let mut last = -1i64;
            for &(a, b) in spans.iter() {
                for i in a.max(last + 1)..=b {
                    visit(i as usize, j);
                }
                last = last.max(b);
            }
        }
    }

    type Squares = Vec<(usize, usize)>;

    fn both(rings: &[&[P2]], w: usize, h: usize) -> (Squares, Squares) {
        let mut a = Vec::new();
        digitize(rings, w, h, |i, j| a.push((i, j)));
        let mut b = Vec::new();
        digitize_slabs(rings, w, h, |i, j| b.push((i, j)));
        (a, b)
    }

    /// A star-shaped ring about `(cx, cy)` from (angle, radius) pairs; `snap` rounds the
    /// coordinates to a grid of that many parts per unit, then `off` nudges them.
    fn star(cx: f64, cy: f64, spec: &[(f64, f64)], snap: f64, off: &[(f64, f64)]) -> Vec<P2> {
        let mut s = spec.to_vec();
        s.sort_by(|a, b| a.0.total_cmp(&b.0));
        s.iter()
            .zip(off.iter().cycle())
            .map(|(&(a, r), &(dx, dy))| {
                let p = P2::new(cx + r * a.cos(), cy + r * a.sin());
                let p = if snap > 0.0 { P2::new((p.x * snap).round() / snap, (p.y * snap).round() / snap) } else { p };
                P2::new(p.x + dx, p.y + dy)
            })
            .collect()
    }

    proptest! {
        // A fixed seed, as everywhere in the tests: the same 2000 cases every run.
        #![proptest_config(ProptestConfig { cases: 2000, rng_seed: proptest::test_runner::RngSeed::Fixed(1979), ..ProptestConfig::default() })]

        // Simple rings on a grid of quarter units (vertices and edges on grid lines), some
        // vertices nudged to reach half or twice TOL past a grid line, partly off the TABLE.
        // (Reaching exactly TOL past a line is decided by rounding, which the previous
        // scanline did less exactly at the edges' ends.)
        #[test]
        fn same_squares_as_the_slab_scanline(
            spec in prop::collection::vec((0.0..6.3f64, 0.2..7.0f64), 3..24),
            off in prop::collection::vec((0..4u8, 0..4u8), 1..5),
            c in (2..10i32, 2..10i32), w in 1usize..14, h in 1usize..14,
        ) {
            let o = [0.0, 2.0 * TOL, -0.5 * TOL, 0.5 * TOL];
            let off: Vec<(f64, f64)> = off.iter().map(|&(a, b)| (o[a as usize], o[b as usize])).collect();
            let ring = star(c.0 as f64, c.1 as f64, &spec, 4.0, &off);
            prop_assume!(crate::simple::simple_polygon_fault(&ring).is_none());
            let (a, b) = both(&[&ring[..]], w, h);
            prop_assert_eq!(a, b);
        }

        #[test]
        fn same_squares_for_real_rings(spec in prop::collection::vec((0.0..6.3f64, 0.2..9.0f64), 3..40), c in (0.0..12.0f64, 0.0..12.0f64), w in 1usize..14, h in 1usize..14) {
            let ring = star(c.0, c.1, &spec, 0.0, &[(0.0, 0.0)]);
            prop_assume!(crate::simple::simple_polygon_fault(&ring).is_none());
            let (a, b) = both(&[&ring[..]], w, h);
            prop_assert_eq!(a, b);
        }

        // Rectilinear polygons (vertical and horizontal edges only: combs, skylines, boxes
        // inside one row): a skyline of columns of random widths and heights on an
        // eighth-unit grid, upright or turned a quarter.
        #[test]
        fn same_squares_for_rectilinear_rings(
            cols in prop::collection::vec((1..12i32, 1..40i32), 1..12), o in (0..40i32, 0..40i32),
            turned in any::<bool>(), w in 1usize..14, h in 1usize..14,
        ) {
            let (ox, oy) = (o.0 as f64 / 8.0, o.1 as f64 / 8.0);
            let mut ring = vec![P2::new(ox, oy)];
            let mut x = ox;
            for &(cw, ch) in &cols {
                let top = oy + ch as f64 / 8.0;
                ring.push(P2::new(x, top));
                x += cw as f64 / 8.0;
                ring.push(P2::new(x, top));
            }
            ring.push(P2::new(x, oy));
            ring.dedup();
            if turned {
                ring = ring.iter().map(|p| P2::new(p.y, p.x)).collect();
            }
            prop_assume!(crate::simple::simple_polygon_fault(&ring).is_none());
            let (a, b) = both(&[&ring[..]], w, h);
            prop_assert_eq!(a, b);
        }

        // The verge as the TABLE sees it: a frame with the verge as its hole.
        #[test]
        fn same_squares_for_frame_and_verge(spec in prop::collection::vec((0.0..6.3f64, 1.0..6.0f64), 3..16), snap in 0..2u8) {
            let verge = star(6.0, 6.0, &spec, [0.0, 4.0][snap as usize], &[(0.0, 0.0)]);
            prop_assume!(crate::simple::simple_polygon_fault(&verge).is_none());
            let frame = [P2::new(-2.0, -2.0), P2::new(14.0, -2.0), P2::new(14.0, 14.0), P2::new(-2.0, 14.0)];
            let (a, b) = both(&[&frame[..], &verge[..]], 12, 12);
            prop_assert_eq!(a, b);
        }
    }

    #[test]
    fn boxes_inside_one_row() {
        for (x0, y0, x1, y1) in [(2.2, 3.1, 2.8, 3.3), (2.2, 3.6, 4.8, 3.9), (0.5, 0.25, 3.0, 0.75), (1.0, 1.0, 2.0, 1.5)] {
            let r = [P2::new(x0, y0), P2::new(x1, y0), P2::new(x1, y1), P2::new(x0, y1)];
            let (a, b) = both(&[&r[..]], 10, 10);
            assert_eq!(a, b, "{r:?}");
            assert!(!a.is_empty());
        }
    }

    #[test]
    fn frame_with_a_hole() {
        let frame = [P2::new(-2.0, -2.0), P2::new(12.0, -2.0), P2::new(12.0, 12.0), P2::new(-2.0, 12.0)];
        let verge = [P2::new(0.5, 0.5), P2::new(9.5, 0.5), P2::new(9.5, 9.5), P2::new(5.0, 5.0), P2::new(0.5, 9.5)];
        let (a, b) = both(&[&frame[..], &verge[..]], 10, 10);
        assert_eq!(a, b);
        // The outer ring and the notch are verge; the rest of the inside is not.
        assert!(a.contains(&(0, 0)) && a.contains(&(5, 5)) && a.contains(&(5, 8)) && !a.contains(&(2, 5)));
    }
}
