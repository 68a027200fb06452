//! Rope-tightening (V.3.2): pulling a path taut without changing the way it winds between the
//! obstacles.
//!
//! Two methods, both of which only ever move the path across obstacle-free ground, so the
//! result never crosses an obstacle and stays in the route's homotopy class:
//!
//! - [`tighten_exact`], on the Cartesian obstacles: repeatedly replace a bend `a b c` by the
//!   shortest way from `a` to `c` that keeps on the same side every bit of material inside the
//!   triangle `a b c` — the convex hull of that material seen from `b`'s side. Since the path
//!   never enters material, material meets the triangle only through the side `ac`, so the
//!   hull of the obstacle vertices within the triangle bounds all of it. At a fixed point every
//!   bend wraps an obstacle vertex and no material lies across it: the path is locally
//!   shortest, which in a homotopy class among polygons means shortest (the taut string).
//! - [`relax_thesis`], on the screen: the thesis's relaxation. Where the radius of curvature
//!   (from five neighbouring path points) has a local minimum, move the point one cell towards
//!   the centre of curvature, keeping its path neighbours, unless an obstacle cell is in the
//!   way; repeat until nothing moves. That digital rope is then pulled straight between
//!   anchor cells ([`taut_thesis`]): segments that pass only allowed cells and cross the holes'
//!   cuts as the rope did. Its bends are at cell centres next to obstacles, so it is a little
//!   longer than the Cartesian taut string.

use crate::cartesian::{Obstacles, Ring};
use crate::cartesian::orient;
use utak_tabletop::geom::P2;

/// Euclidean length by `sqrt` of the dot product (`hypot`'s care for overflow is not needed
/// at TABLE scale, and it is several times slower).
#[inline(always)]
fn len(v: P2) -> f64 {
    (v.x * v.x + v.y * v.y).sqrt()
}

fn polyline_length(p: &[P2]) -> f64 {
    p.windows(2).map(|w| len(w[1] - w[0])).sum()
}

/// Pull a collision-free polyline taut among Cartesian obstacles, keeping its homotopy class.
///
/// ```
/// use utak_shape::{cartesian::{Obstacles, Ring}, rope::tighten_exact, P2};
/// let sq = Ring::new(vec![P2::new(2.0, 2.0), P2::new(4.0, 2.0), P2::new(4.0, 4.0), P2::new(2.0, 4.0)], false, 1);
/// let obs = Obstacles::new(vec![sq]);
/// // A slack path over the square's top is pulled onto its two top corners.
/// let slack = [P2::new(0.0, 3.0), P2::new(1.0, 6.0), P2::new(5.0, 6.0), P2::new(6.0, 3.0)];
/// let taut = tighten_exact(&slack, &obs);
/// assert_eq!(taut, vec![P2::new(0.0, 3.0), P2::new(2.0, 4.0), P2::new(4.0, 4.0), P2::new(6.0, 3.0)]);
/// ```
pub fn tighten_exact(points: &[P2], obs: &Obstacles) -> Vec<P2> {
    let mut p: Vec<P2> = Vec::with_capacity(points.len());
    for &q in points {
        if p.last() != Some(&q) {
            p.push(q);
        }
    }
    // Each pass streams the rope through a stack: the bend (top of stack, next point, the one
    // after) is relaxed and its taut chain pushed, so a pass costs O(n), not O(n^2) splices.
    for _pass in 0..10_000 {
        let mut changed = false;
        let mut out: Vec<P2> = Vec::with_capacity(p.len());
        out.push(p[0]);
        let n = p.len();
        for i in 1..n {
            let b = p[i];
            if i + 1 == n {
                if out.last() != Some(&b) {
                    out.push(b);
                }
                break;
            }
            let a = *out.last().unwrap();
            if a == b {
                changed = true;
                continue;
            }
            match relax_bend(a, b, p[i + 1], obs) {
                None => out.push(b),
                Some(chain) => {
                    changed = true;
                    for q in chain {
                        if out.last() != Some(&q) {
                            out.push(q);
                        }
                    }
                }
            }
        }
        p = out;
        if !changed {
            break;
        }
    }
    // A rope from a point back to the same point is still two points.
    if p.len() == 1 && points.len() > 1 {
        p.push(p[0]);
    }
    p
}

/// Straighten a polyline within free discs: each run of points that lies in the disc of
/// radius `radius(s)` round the run's first point `points[s]` (a disc known to hold no
/// material, such as a cell's clearance on the screen) becomes one segment. The disc is
/// convex and free, so the run and its chord wind the same way round every obstacle: the
/// result has the input's homotopy class, and [`tighten_exact`] pulls both onto the same
/// taut string, the shorter input in fewer bends. A radius of 0 (or less) says nothing is
/// known round that point; `radius` is asked only at the runs' first points.
///
/// ```
/// use utak_shape::{rope::straighten_in_discs, P2};
/// let stairs: Vec<P2> = (0..9).map(|k| P2::new(((k + 1) / 2) as f64, (k / 2) as f64)).collect();
/// // Nothing within 3 of the first point, nothing known round the others.
/// let out = straighten_in_discs(&stairs, |s| if s == 0 { 3.0 } else { 0.0 });
/// assert_eq!(out, vec![stairs[0], stairs[4], stairs[5], stairs[6], stairs[7], stairs[8]]);
/// ```
pub fn straighten_in_discs(points: &[P2], radius: impl Fn(usize) -> f64) -> Vec<P2> {
    let n = points.len();
    let mut out = Vec::with_capacity(n.min(64));
    let Some(&first) = points.first() else { return out };
    out.push(first);
    let mut s = 0;
    while s + 1 < n {
        let (c, r) = (points[s], radius(s));
        let inside = |q: P2| r > 0.0 && (q - c).dot(q - c) < r * r;
        let mut e = s + 1;
        if inside(points[e]) {
            while e + 1 < n && inside(points[e + 1]) {
                e += 1;
            }
        }
        out.push(points[e]);
        s = e;
    }
    out
}

/// The bend `a b c` replaced by its taut chain (without `a` and `c`), or `None` if `b` is
/// already taut.
fn relax_bend(a: P2, b: P2, c: P2, obs: &Obstacles) -> Option<Vec<P2>> {
    let area = orient(a, b, c);
    let scale = len(b - a).max(len(c - b)).max(1e-300);
    if area.abs() <= 1e-12 * scale * scale {
        return Some(vec![]);
    }
    let s = area.signum();
    let ax = c - a;
    let ac = len(ax);
    if ac == 0.0 {
        return Some(vec![]);
    }
    let ux = ax * (1.0 / ac);
    let uy = P2::new(-ux.y, ux.x) * -s; // towards b
    let local = |q: P2| P2::new((q - a).dot(ux), (q - a).dot(uy));
    let centroid = (a + b + c) * (1.0 / 3.0);
    let tol = 1e-12 * scale;
    let inside_closed = |q: P2| s * orient(a, b, q) >= -tol && s * orient(b, c, q) >= -tol && s * orient(c, a, q) >= -tol;
    let inside_open = |q: P2| s * orient(a, b, q) > tol && s * orient(b, c, q) > tol && s * orient(c, a, q) > tol;
    let bb = utak_tabletop::geom::Aabb { x0: a.x.min(b.x).min(c.x), y0: a.y.min(b.y).min(c.y), x1: a.x.max(b.x).max(c.x), y1: a.y.max(b.y).max(c.y) };
    let margin = 1e-9 * scale;
    let mut cand: Vec<(P2, P2)> = Vec::new();
    for r in &obs.rings {
        if !r.outside && !r.bbox.meets(bb) {
            continue;
        }
        let n = r.pts.len();
        for k in 0..n {
            let v = r.pts[k];
            // Most vertices of a ring near the bend lie outside its bounding box: four
            // comparisons spare them the orientation tests. The margin keeps every vertex
            // that `inside_closed`'s tolerance could take in (it is far larger).
            if v.x < bb.x0 - margin || v.x > bb.x1 + margin || v.y < bb.y0 - margin || v.y > bb.y1 + margin {
                continue;
            }
            let near = |q: P2| (v.x - q.x) * (v.x - q.x) + (v.y - q.y) * (v.y - q.y) <= 1e-18;
            if near(a) || near(c) || !inside_closed(v) {
                continue;
            }
            if inside_open(v) || enters(r, k, v, centroid, &inside_open) {
                let l = local(v);
                if l.y > 1e-12 * scale {
                    cand.push((l, v));
                }
            }
        }
    }
    if cand.is_empty() {
        return Some(vec![]);
    }
    let mut pts: Vec<(P2, P2)> = vec![(P2::new(0.0, 0.0), a), (P2::new(ac, 0.0), c)];
    pts.extend(cand);
    let chain = upper_chain(&mut pts, a, c);
    if chain.len() == 1 && chain[0] == b {
        return None;
    }
    let old = len(b - a) + len(c - b);
    let mut new = 0.0;
    let mut prev = a;
    for &q in chain.iter().chain(std::iter::once(&c)) {
        new += len(q - prev);
        prev = q;
    }
    if new >= old - 1e-12 * old {
        return None;
    }
    Some(chain)
}

/// Whether the material of ring `r` at its vertex `k` (on the triangle's boundary) reaches into
/// the triangle: one of its edges points inside, or the side towards the centroid is material.
fn enters(r: &Ring, k: usize, v: P2, centroid: P2, inside_open: &dyn Fn(P2) -> bool) -> bool {
    let n = r.pts.len();
    let delta: f64 = 1e-6;
    for w in [r.pts[(k + n - 1) % n], r.pts[(k + 1) % n]] {
        let d = w - v;
        let l = len(d);
        if l > 0.0 && inside_open(v + d * (delta.min(0.5 * l) / l)) {
            return true;
        }
    }
    let d = centroid - v;
    let l = len(d);
    l > 0.0 && r.in_material(v + d * (delta.min(0.5 * l) / l))
}

/// The hull chain from point 0 (`a`, at the local origin) to point 1 (`c`, on the local
/// x-axis) over the side of positive y, without its ends.
fn upper_chain(pts: &mut [(P2, P2)], a: P2, c: P2) -> Vec<P2> {
    pts.sort_by(|p, q| p.0.x.total_cmp(&q.0.x).then(p.0.y.total_cmp(&q.0.y)));
    let cross = |o: P2, a: P2, b: P2| (a - o).cross(b - o);
    // Andrew's monotone chain, full hull, counter-clockwise.
    let mut hull: Vec<(P2, P2)> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(P2, P2)>> = if pass == 0 { Box::new(pts.iter()) } else { Box::new(pts.iter().rev()) };
        for &q in iter {
            while hull.len() >= start + 2 && cross(hull[hull.len() - 2].0, hull[hull.len() - 1].0, q.0) <= 0.0 {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    let ia = hull.iter().position(|q| q.1 == a);
    let ic = hull.iter().position(|q| q.1 == c);
    let (Some(ia), Some(ic)) = (ia, ic) else { return vec![] };
    // Counter-clockwise from c round the top back to a; reversed, that is a -> c.
    let n = hull.len();
    let mut out = Vec::new();
    let mut k = (ic + 1) % n;
    while k != ia {
        out.push(hull[k].1);
        k = (k + 1) % n;
    }
    out.reverse();
    out
}

/// The thesis's relaxation of an 8-connected cell chain (V.3.2); `allowed(i, j)` says which
/// cells the rope may occupy. Steps between diagonal cells need one free orthogonal cell.
///
/// ```
/// use utak_shape::rope::relax_thesis;
/// // A detour through (2, 3) in an empty room relaxes to a straight row.
/// let chain = vec![(0, 0), (1, 1), (2, 2), (3, 1), (4, 0)];
/// let out = relax_thesis(&chain, &|_, _| true);
/// assert!(out.len() <= 5 && out.iter().all(|c| c.1 <= 1));
/// ```
pub fn relax_thesis(chain: &[(i64, i64)], allowed: &dyn Fn(i64, i64) -> bool) -> Vec<(i64, i64)> {
    let mut p: Vec<(i64, i64)> = chain.to_vec();
    p.dedup();
    let step_ok = |a: (i64, i64), b: (i64, i64)| {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        if dx.abs() > 1 || dy.abs() > 1 {
            return false;
        }
        dx == 0 || dy == 0 || allowed(a.0 + dx, a.1) || allowed(a.0, a.1 + dy)
    };
    let dist = |a: (i64, i64), b: (i64, i64)| (((a.0 - b.0).pow(2) + (a.1 - b.1).pow(2)) as f64).sqrt();
    for _ in 0..100_000 {
        let n = p.len();
        if n < 3 {
            break;
        }
        let at = |k: isize| p[k.clamp(0, n as isize - 1) as usize];
        let radius: Vec<f64> = (0..n as isize)
            .map(|i| {
                let (a, b, c) = (at(i - 2), at(i), at(i + 2));
                let cr = ((b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)) as f64;
                if cr == 0.0 || i == 0 || i == n as isize - 1 {
                    f64::INFINITY
                } else {
                    dist(a, b) * dist(b, c) * dist(c, a) / (2.0 * cr.abs())
                }
            })
            .collect();
        let mut moved = false;
        let mut i = 1;
        while i + 1 < p.len() {
            let (a, b, c) = (p[i - 1], p[i], p[i + 1]);
            if step_ok(a, c) || a == c {
                p.remove(i);
                moved = true;
                continue;
            }
            let r = radius.get(i).copied().unwrap_or(f64::INFINITY);
            let rl = radius.get(i - 1).copied().unwrap_or(f64::INFINITY);
            let rr = radius.get(i + 1).copied().unwrap_or(f64::INFINITY);
            if r.is_finite() && r <= rl && r <= rr {
                let (a2, c2) = (p[i.saturating_sub(2)], p[(i + 2).min(p.len() - 1)]);
                let mx = (a2.0 + c2.0) as f64 / 2.0 - b.0 as f64;
                let my = (a2.1 + c2.1) as f64 / 2.0 - b.1 as f64;
                let sg = |v: f64| if v > 0.25 { 1 } else if v < -0.25 { -1 } else { 0 };
                let nb = (b.0 + sg(mx), b.1 + sg(my));
                // A move may keep the length (a digital path has many of one length) as long as
                // the point comes nearer the chord of its neighbours: that bounds the moves.
                let (old, new) = (dist(a, b) + dist(b, c), dist(a, nb) + dist(nb, c));
                let mid = ((a.0 + c.0) as f64 / 2.0, (a.1 + c.1) as f64 / 2.0);
                let off = |p: (i64, i64)| (p.0 as f64 - mid.0).powi(2) + (p.1 as f64 - mid.1).powi(2);
                if nb != b && allowed(nb.0, nb.1) && step_ok(a, nb) && step_ok(nb, c) && (new < old - 1e-12 || (new <= old + 1e-12 && off(nb) < off(b) - 1e-12)) {
                    p[i] = nb;
                    moved = true;
                    i += 2;
                    continue;
                }
            }
            i += 1;
        }
        if !moved {
            break;
        }
    }
    p
}

/// Length of a polyline.
pub fn length(points: &[P2]) -> f64 {
    polyline_length(points)
}

/// The cells a straight segment between two cell centres passes through, in order, as an
/// 8-connected chain (a diagonal step where it crosses a cell corner exactly); `None` if it
/// enters a cell that is not `allowed` or crosses a corner with neither side allowed.
fn segment_cells(a: (i64, i64), b: (i64, i64), allowed: &dyn Fn(i64, i64) -> bool) -> Option<Vec<(i64, i64)>> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (sx, sy) = (dx.signum(), dy.signum());
    let (nx, ny) = (dx.abs(), dy.abs());
    let mut out = vec![a];
    let (mut x, mut y) = a;
    // Integer DDA: the crossing with the next vertical line is at (2 ix + 1) / (2 nx), with
    // the next horizontal one at (2 iy + 1) / (2 ny); compare by cross-multiplying.
    let (mut ix, mut iy) = (0i64, 0i64);
    while ix < nx || iy < ny {
        let cmp = (2 * ix + 1) * ny - (2 * iy + 1) * nx;
        if cmp == 0 {
            if !allowed(x + sx, y) && !allowed(x, y + sy) {
                return None;
            }
            x += sx;
            y += sy;
            ix += 1;
            iy += 1;
        } else if cmp < 0 {
            x += sx;
            ix += 1;
        } else {
            y += sy;
            iy += 1;
        }
        if !allowed(x, y) {
            return None;
        }
        out.push((x, y));
    }
    Some(out)
}

fn reduce(word: &mut Vec<i32>, x: i32) {
    if word.last() == Some(&-x) {
        word.pop();
    } else {
        word.push(x);
    }
}

/// The thesis's rope, pulled straight: [`relax_thesis`], then from each anchor the line of
/// sight is walked along the chain to the last point whose straight segment passes only
/// allowed cells and crosses the holes' cuts as the chain between them does (so no obstacle
/// lies between the two: the same homotopy class), which becomes the next anchor. The anchors returned are cell centres joined by straight segments, the
/// "curve whose second derivative is zero everywhere except where it contacts an obstacle".
///
/// ```
/// use utak_shape::rope::taut_thesis;
/// // An L-shaped chain in an empty room pulls straight: just its two ends.
/// let mut chain: Vec<(i64, i64)> = (0..10).map(|i| (i, 0)).collect();
/// chain.extend((0..10).map(|j| (10, j)));
/// assert_eq!(taut_thesis(&chain, &|_, _| true, &|_, _| None), vec![(0, 0), (10, 9)]);
/// ```
pub fn taut_thesis(
    chain: &[(i64, i64)],
    allowed: &dyn Fn(i64, i64) -> bool,
    crossing: &dyn Fn((i64, i64), (i64, i64)) -> Option<i32>,
) -> Vec<(i64, i64)> {
    let p = relax_thesis(chain, allowed);
    if p.len() <= 2 {
        return p;
    }
    let mut out = vec![p[0]];
    let mut i = 0;
    while i + 1 < p.len() {
        let mut best = i + 1;
        let mut chain_word: Vec<i32> = Vec::new();
        if let Some(x) = crossing(p[i], p[i + 1]) {
            reduce(&mut chain_word, x);
        }
        // Every later point for 64 steps, then ever sparser (about 32 tries per doubling of
        // the reach), so an anchor looks along the whole chain at a cost of O(log n) segments.
        for j in i + 2..p.len() {
            if let Some(x) = crossing(p[j - 1], p[j]) {
                reduce(&mut chain_word, x);
            }
            let reach = j - i;
            if reach > 64 && reach % (reach / 32).max(1) != 0 && j + 1 != p.len() {
                continue;
            }
            // Walk the line of sight: stop at the first point out of sight (the rope bends
            // there), never jumping to a later point that a detour makes visible again.
            let Some(cells) = segment_cells(p[i], p[j], allowed) else { break };
            let mut w = Vec::new();
            for s in cells.windows(2) {
                if let Some(x) = crossing(s[0], s[1]) {
                    reduce(&mut w, x);
                }
            }
            if w != chain_word {
                break;
            }
            best = j;
        }
        out.push(p[best]);
        i = best;
    }
    // Then as a rope of anchors: drop an anchor while its neighbours see each other with the
    // same cut crossings as the two segments through it.
    let word_of = |a: (i64, i64), b: (i64, i64)| -> Option<Vec<i32>> {
        let cells = segment_cells(a, b, allowed)?;
        let mut w = Vec::new();
        for s in cells.windows(2) {
            if let Some(x) = crossing(s[0], s[1]) {
                reduce(&mut w, x);
            }
        }
        Some(w)
    };
    loop {
        let mut changed = false;
        let mut k = 1;
        while k + 1 < out.len() {
            let (a, b, c) = (out[k - 1], out[k], out[k + 1]);
            let (Some(mut w), Some(w2)) = (word_of(a, b), word_of(b, c)) else {
                k += 1;
                continue;
            };
            for x in w2 {
                reduce(&mut w, x);
            }
            if word_of(a, c).is_some_and(|d| d == w) {
                out.remove(k);
                changed = true;
            } else {
                k += 1;
            }
        }
        if !changed {
            break;
        }
    }
    out
}
