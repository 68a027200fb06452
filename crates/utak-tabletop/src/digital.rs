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
pub fn digitize(rings: &[&[P2]], w: usize, h: usize, mut visit: impl FnMut(usize, usize)) {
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
