//! First-contact computations: the exact "distance to collision" and "angle to collision" of
//! III.1.1, for the convex pieces every shape is made of.
//!
//! The thesis scans the parallelograms swept by an object's leading edges (formula (A)) and
//! the doughnut slices swept when it turns (formulas (B)-(D) and the candidate collision
//! corners, figures III.2-III.10). Here the same first-contact instant is computed piece by
//! piece: every polygon is cut into triangles, every obstructing square is a convex piece,
//! and for each pair the contact is found exactly:
//!
//! - translation: the separating-axis theorem turns "the open interiors overlap at `t`" into
//!   an open interval of `t` (each axis gives two linear bounds; formula (A) is one of them);
//! - rotation: the overlap status can only change at an angle where a vertex of one piece
//!   lies on an edge of the other (the circle-line intersections of formulas (C) and (D)), so
//!   the candidate angles are enumerated and the first interval between them in which the
//!   pieces overlap starts the contact.
//!
//! Overlaps must be deeper than [`TOL`] to count, the same rule as the digital
//! representation.

use crate::geom::{P2, TOL};

/// The first `t > 0` at which point `p + t u` lies in the closed box `[x0, x1] x [y0, y1]`,
/// or `None`. A point that starts on the box's boundary and moves away never meets it.
///
/// The contact time is exact; [`TOL`] only decides the measure-zero cases that rounding
/// blurs: a path through the very corner of a box, a path along its side, a start on it.
///
/// ```
/// use utak_tabletop::{contact::point_box, geom::P2};
/// let t = point_box(P2::new(0.5, 0.5), P2::new(1.0, 0.0), [3.0, 0.0, 4.0, 1.0]).unwrap();
/// assert_eq!(t, 2.5);
/// ```
pub fn point_box(p: P2, u: P2, b: [f64; 4]) -> Option<f64> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for (pc, uc, a, z) in [(p.x, u.x, b[0], b[2]), (p.y, u.y, b[1], b[3])] {
        if uc == 0.0 {
            if pc < a - TOL || pc > z + TOL {
                return None;
            }
        } else {
            let (t1, t2) = ((a - pc) / uc, (z - pc) / uc);
            let (t1, t2) = if t1 < t2 { (t1, t2) } else { (t2, t1) };
            lo = lo.max(t1);
            hi = hi.min(t2);
        }
    }
    // Slab intervals that miss each other by less than TOL meet at a corner.
    if lo > hi + TOL || hi <= TOL {
        return None;
    }
    Some(lo.max(0.0))
}

/// Project a convex piece on an axis.
#[inline]
fn project(piece: &[P2], n: P2) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in piece {
        let d = v.dot(n);
        lo = lo.min(d);
        hi = hi.max(d);
    }
    (lo, hi)
}

/// Unit normals of a convex piece's edges (orientation does not matter).
#[inline]
fn for_each_axis(piece: &[P2], mut f: impl FnMut(P2) -> bool) -> bool {
    let n = piece.len();
    for k in 0..n {
        let e = piece[(k + 1) % n] - piece[k];
        let l = e.norm();
        if l > 0.0 && !f(P2::new(e.y / l, -e.x / l)) {
            return false;
        }
    }
    true
}

/// Whether the open interiors of two convex pieces overlap by more than [`TOL`].
///
/// ```
/// use utak_tabletop::{contact::overlap, geom::P2};
/// let a = [P2::new(0.0, 0.0), P2::new(1.0, 0.0), P2::new(0.0, 1.0)];
/// let b = [P2::new(1.0, 0.0), P2::new(2.0, 0.0), P2::new(1.0, 1.0)];
/// assert!(!overlap(&a, &b));                        // they share only a vertex
/// ```
pub fn overlap(a: &[P2], b: &[P2]) -> bool {
    let sep = |n: P2| {
        let (amin, amax) = project(a, n);
        let (bmin, bmax) = project(b, n);
        amax > bmin + TOL && amin < bmax - TOL
    };
    for_each_axis(a, sep) && for_each_axis(b, sep)
}

/// The first `t > 0` at which the open interior of `a + t u` overlaps that of `b` (both
/// convex), or `None` if it never does. Returns `Some(0.0)` if they overlap from the start.
///
/// ```
/// use utak_tabletop::{contact::translate, geom::P2};
/// let sq = |x: f64, y: f64| [P2::new(x, y), P2::new(x + 1.0, y), P2::new(x + 1.0, y + 1.0), P2::new(x, y + 1.0)];
/// let t = translate(&sq(0.0, 0.0), &sq(3.0, 0.0), P2::new(1.0, 0.0)).unwrap();
/// assert!((t - 2.0).abs() < 1e-8);
/// // sliding along a wall is no contact
/// assert_eq!(translate(&sq(0.0, 0.0), &sq(0.0, 1.0), P2::new(1.0, 0.0)), None);
/// ```
pub fn translate(a: &[P2], b: &[P2], u: P2) -> Option<f64> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    let mut bound = |n: P2| {
        let (amin, amax) = project(a, n);
        let (bmin, bmax) = project(b, n);
        let s = n.dot(u);
        // Gaps on either side of b along n (positive: separated). A gap within TOL of zero
        // is a touch (rounding residue), so a piece flush against another can slide along it
        // or move away; larger gaps give exact contact times.
        let touch = |g: f64| if g > -TOL { g.max(0.0) } else { g };
        let (g1, g2) = (touch(bmin - amax), touch(amin - bmax));
        // Overlap on this axis: t s > g1 and -t s > g2.
        if s == 0.0 {
            return g1 < 0.0 && g2 < 0.0;
        }
        let (b1, b2) = (g1 / s, -g2 / s);
        if s > 0.0 {
            lo = lo.max(b1);
            hi = hi.min(b2);
        } else {
            lo = lo.max(b2);
            hi = hi.min(b1);
        }
        lo < hi
    };
    if !(for_each_axis(a, &mut bound) && for_each_axis(b, &mut bound)) {
        return None;
    }
    // An overlap lasting under TOL is a graze past a corner that rounding opened up (two
    // bounds that are equal in exact arithmetic).
    let t = lo.max(0.0);
    (hi > t + TOL).then_some(t)
}

/// Points of the closed segment `q0 q1` at distance `r` from `c` (up to two).
fn circle_segment(c: P2, r: f64, q0: P2, q1: P2, out: &mut impl FnMut(P2)) {
    let d = q1 - q0;
    let f = q0 - c;
    let a = d.dot(d);
    if a == 0.0 {
        return;
    }
    let b = f.dot(d);
    let disc = b * b - a * (f.dot(f) - r * r);
    if disc < 0.0 {
        return;
    }
    let sq = disc.sqrt();
    for s in [(-b - sq) / a, (-b + sq) / a] {
        if (-1e-12..=1.0 + 1e-12).contains(&s) {
            out(q0 + d * s.clamp(0.0, 1.0));
        }
    }
}

/// Clockwise angle in `[0, 2 pi)` that turns direction `from` onto direction `to`.
#[inline]
fn cw_angle(from: P2, to: P2) -> f64 {
    to.cross(from).atan2(from.dot(to)).rem_euclid(std::f64::consts::TAU)
}

/// The first angle `psi` in `[0, psi_max]` at which convex piece `a`, turned clockwise about
/// `pivot` by `psi` (counter-clockwise when `clockwise` is false), overlaps convex piece `b`,
/// or `None`.
///
/// ```
/// use utak_tabletop::{contact::rotate, geom::P2};
/// // A 1x4 stick east of the pivot, turning clockwise into a square south of it.
/// let stick = [P2::new(0.0, 0.0), P2::new(4.0, 0.0), P2::new(4.0, 1.0), P2::new(0.0, 1.0)];
/// let block = [P2::new(3.0, -2.0), P2::new(4.0, -2.0), P2::new(4.0, -1.0), P2::new(3.0, -1.0)];
/// let psi = rotate(&stick, P2::new(0.0, 0.5), &block, 3.0, true).unwrap();
/// assert!(psi > 0.1 && psi < 1.0);
/// ```
pub fn rotate(a: &[P2], pivot: P2, b: &[P2], psi_max: f64, clockwise: bool) -> Option<f64> {
    debug_assert!(a.len() <= 8);
    // Angle that turns direction `from` onto `to` in the sense of the turn.
    let turn_angle = |from: P2, to: P2| if clockwise { cw_angle(from, to) } else { cw_angle(to, from) };
    let mut cands: Vec<f64> = Vec::with_capacity(64);
    cands.push(0.0);
    let (na, nb) = (a.len(), b.len());
    for &v in a {
        let r = v - pivot;
        let rho = r.norm();
        for k in 0..nb {
            circle_segment(pivot, rho, b[k], b[(k + 1) % nb], &mut |x| {
                let ang = turn_angle(r, x - pivot);
                if ang <= psi_max {
                    cands.push(ang);
                }
            });
        }
    }
    for &q in b {
        let rq = q - pivot;
        let rho = rq.norm();
        for k in 0..na {
            circle_segment(pivot, rho, a[k], a[(k + 1) % na], &mut |x| {
                let ang = turn_angle(x - pivot, rq);
                if ang <= psi_max {
                    cands.push(ang);
                }
            });
        }
    }
    cands.sort_by(f64::total_cmp);
    cands.dedup();
    if *cands.last().unwrap() < psi_max {
        cands.push(psi_max);
    }
    let mut turned = [P2::default(); 8];
    let sense = if clockwise { 1.0 } else { -1.0 };
    for w in cands.windows(2) {
        let mid = 0.5 * (w[0] + w[1]);
        let (s, c) = (sense * mid).sin_cos();
        for (k, &v) in a.iter().enumerate() {
            turned[k] = pivot + (v - pivot).rotated_cw_sc(s, c);
        }
        if overlap(&turned[..na], b) {
            return Some(w[0]);
        }
    }
    None
}

/// The first `t > 0` at which point `p + t u` comes closer than `r` to the closed convex
/// piece `b`, or `None`. A point that starts at distance `r` and moves away never meets it.
///
/// ```
/// use utak_tabletop::{contact::disk_translate, geom::P2};
/// let sq = [P2::new(3.0, 0.0), P2::new(4.0, 0.0), P2::new(4.0, 1.0), P2::new(3.0, 1.0)];
/// let t = disk_translate(P2::new(0.0, 0.5), P2::new(1.0, 0.0), 0.25, &sq).unwrap();
/// assert!((t - 2.75).abs() < 1e-8);
/// ```
pub fn disk_translate(p: P2, u: P2, r: f64, b: &[P2]) -> Option<f64> {
    let n = b.len();
    let mut best = f64::INFINITY;
    let mut consider = |lo: f64, hi: f64| {
        let t = lo.max(0.0);
        if hi > t + TOL && t < best {
            best = t;
        }
    };
    // The piece itself and the rectangles along its edges: open convex regions.
    let cen = b.iter().fold(P2::default(), |s, &v| s + v) * (1.0 / n as f64);
    let clip = |planes: &[(P2, f64)]| {
        // Points x with n.x < h for every plane.
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        for &(nv, h) in planes {
            let s = nv.dot(u);
            let d = h - nv.dot(p);
            if s == 0.0 {
                if d <= 0.0 {
                    return (1.0, 0.0);
                }
            } else if s > 0.0 {
                hi = hi.min(d / s);
            } else {
                lo = lo.max(d / s);
            }
        }
        (lo, hi)
    };
    let mut planes: Vec<(P2, f64)> = Vec::with_capacity(n);
    for k in 0..n {
        let (v0, v1) = (b[k], b[(k + 1) % n]);
        let e = v1 - v0;
        let l = e.norm();
        if l == 0.0 {
            continue;
        }
        let mut nv = P2::new(e.y / l, -e.x / l);
        if nv.dot(cen - v0) > 0.0 {
            nv = -nv;
        }
        planes.push((nv, nv.dot(v0)));
        if r > 0.0 {
            let t = e * (1.0 / l);
            let rect = [(nv, nv.dot(v0) + r), (-nv, -nv.dot(v0)), (t, t.dot(v1)), (-t, -t.dot(v0))];
            let (lo, hi) = clip(&rect);
            consider(lo, hi);
        }
    }
    let (lo, hi) = clip(&planes);
    consider(lo, hi);
    if r > 0.0 {
        for &v in b {
            let f = p - v;
            let bq = f.dot(u);
            let disc = bq * bq - (f.dot(f) - r * r);
            if disc > 0.0 {
                let sq = disc.sqrt();
                consider(-bq - sq, -bq + sq);
            }
        }
    }
    best.is_finite().then_some(best)
}

/// Distance from `p` to the closed convex piece `b` (0 inside).
pub fn point_piece_distance(p: P2, b: &[P2]) -> f64 {
    let n = b.len();
    let mut inside = true;
    let mut sign = 0.0;
    let mut d = f64::INFINITY;
    for k in 0..n {
        let (v0, v1) = (b[k], b[(k + 1) % n]);
        let o = (v1 - v0).cross(p - v0);
        if o != 0.0 {
            if sign == 0.0 {
                sign = o.signum();
            } else if o.signum() != sign {
                inside = false;
            }
        }
        d = d.min(crate::geom::point_segment_distance(p, v0, v1));
    }
    if inside {
        0.0
    } else {
        d
    }
}
