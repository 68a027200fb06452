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
            // `bq^2 - (|f|^2 - r^2)` for a unit `u`, without the cancellation of `bq^2` and
            // `|f|^2` (which loses a small disk far from the start: `r^2` below its rounding).
            let m = u.cross(f);
            let disc = r * r - m * m;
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

/// The first `t` in `[0, d]` at which the point `p + t u` (`u` a unit vector) meets the
/// closed region of the simple polygon `ring` (with `outside`, the closure of the region
/// outside it: the verge's obstacle), or `None`: the point contact of the Cartesian modes
/// (a disk of radius 0).
///
/// The ring is taken whole, never cut into triangles: a path through a vertex, or from a
/// vertex along an inner diagonal of a triangulation, is no measure-zero miss here. The
/// cases, [`TOL`] deciding what rounding blurs:
///
/// - a start farther than `TOL` from the ring: `0` inside the region, else the first time the
///   path comes within `TOL` of the ring (a touch, a graze past a vertex, a path along a side
///   all count, so a slide onto a vertex finds its contact);
/// - a start on the ring (within `TOL`): the stretch of path that stays on the ring from the
///   start (moving away, along a side, past a convex vertex) is no contact; the contact is
///   where the path then enters the region (at once when it leaves the ring inward, as from a
///   vertex into the polygon or at a reflex vertex after a side), or where it next touches
///   the ring.
///
/// Contacts up to `d + TOL` count (a slide that ends on the ring in exact arithmetic may
/// compute a contact a rounding beyond its end); they are answered clamped to `d`.
///
/// ```
/// use utak_tabletop::{contact::point_ring, geom::P2};
/// let sq = [P2::new(10.0, 10.0), P2::new(14.0, 10.0), P2::new(14.0, 14.0), P2::new(10.0, 14.0)];
/// let ne = P2::new(std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2);
/// // Onto the corner along the side's line: the contact is the corner.
/// assert_eq!(point_ring(P2::new(10.0, 5.0), P2::new(0.0, 1.0), 5.0, &sq, false), Some(5.0));
/// // From the corner along the diagonal, into the square: at once.
/// assert_eq!(point_ring(P2::new(10.0, 10.0), ne, 3.0, &sq, false), Some(0.0));
/// // From the corner along a side, or away: no contact.
/// assert_eq!(point_ring(P2::new(10.0, 10.0), P2::new(1.0, 0.0), 9.0, &sq, false), None);
/// assert_eq!(point_ring(P2::new(10.0, 10.0), -ne, 3.0, &sq, false), None);
/// ```
pub fn point_ring(p: P2, u: P2, d: f64, ring: &[P2], outside: bool) -> Option<f64> {
    let n = ring.len();
    if n < 3 || d.is_nan() || d < 0.0 {
        return None;
    }
    // Events along the path up to `far` (a little beyond `d`, so that the stretch after the
    // start's stretch on the ring can be classified away from the ring).
    let far = d + 1.0;
    let q = p + u * far;
    let (bx0, bx1) = (p.x.min(q.x) - TOL, p.x.max(q.x) + TOL);
    let (by0, by1) = (p.y.min(q.y) - TOL, p.y.max(q.y) + TOL);
    let region = |x: P2| crate::geom::point_in_ring(ring, x) != outside;
    let mut start_dist = f64::INFINITY;
    let mut events: Vec<(f64, f64)> = Vec::new();
    for k in 0..n {
        let (a, b) = (ring[k], ring[(k + 1) % n]);
        if a.x.max(b.x) < bx0 || a.x.min(b.x) > bx1 || a.y.max(b.y) < by0 || a.y.min(b.y) > by1 {
            continue;
        }
        start_dist = start_dist.min(crate::geom::point_segment_distance(p, a, b));
        // Offsets of a and b across the path's line, and their places along it.
        let (da, db) = (u.cross(a - p), u.cross(b - p));
        let (ta, tb) = (u.dot(a - p), u.dot(b - p));
        let (lo, hi) = if da.abs() <= TOL && db.abs() <= TOL {
            (ta.min(tb), ta.max(tb)) // along the side
        } else if da.min(db) <= TOL && da.max(db) >= -TOL {
            let t = if da.abs() <= TOL {
                ta
            } else if db.abs() <= TOL {
                tb
            } else {
                ta + (tb - ta) * (da / (da - db))
            };
            (t, t) // across the side, or past its end within TOL
        } else {
            continue;
        };
        if hi >= -TOL && lo <= far {
            events.push((lo.max(0.0), hi.max(0.0)));
        }
    }
    let found = |t: f64| (t <= d + TOL).then_some(t.min(d));
    if start_dist > TOL {
        if region(p) {
            return Some(0.0);
        }
        let first = events.iter().map(|e| e.0).fold(f64::INFINITY, f64::min);
        return found(first);
    }
    // On the ring: follow the stretch that stays on it from the start.
    events.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut end = 0.0f64;
    let mut next = None;
    for &(lo, hi) in &events {
        if lo <= end + TOL {
            end = end.max(hi);
        } else {
            next = Some(lo);
            break;
        }
    }
    if end > d + TOL {
        return None;
    }
    // Between the stretch's end and the next event the path is wholly in or out.
    let mid = 0.5 * (end + next.unwrap_or(far).min(far));
    if region(p + u * mid) {
        return found(end);
    }
    next.and_then(found)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn ring(v: &[(f64, f64)]) -> Vec<P2> {
        v.iter().map(|&(x, y)| P2::new(x, y)).collect()
    }

    fn unit(x: f64, y: f64) -> P2 {
        let l = x.hypot(y);
        P2::new(x / l, y / l)
    }

    #[test]
    fn point_ring_touches_and_grazes() {
        let sq = ring(&[(10.0, 10.0), (14.0, 10.0), (14.0, 14.0), (10.0, 14.0)]);
        // Grazing the corner (10, 14) diagonally from outside: a touch at the corner.
        let c = point_ring(P2::new(8.0, 12.0), unit(1.0, 1.0), 9.0, &sq, false).unwrap();
        assert!((c - 2.0 * std::f64::consts::SQRT_2).abs() < 1e-12);
        // Within TOL of the corner it is still a touch; 1e-6 off it is not.
        assert!(point_ring(P2::new(8.0, 12.0 + 5e-10), unit(1.0, 1.0), 9.0, &sq, false).is_some());
        assert_eq!(point_ring(P2::new(8.0, 12.0 + 1e-6), unit(1.0, 1.0), 9.0, &sq, false), None);
        // Along a side's line from outside: the side's first vertex.
        assert_eq!(point_ring(P2::new(5.0, 14.0), unit(1.0, 0.0), 9.0, &sq, false), Some(5.0));
        // Parallel to a side, 1e-6 away: never.
        assert_eq!(point_ring(P2::new(5.0, 14.0 + 1e-6), unit(1.0, 0.0), 20.0, &sq, false), None);
        // A contact beyond the end: none; at the end: the end.
        assert_eq!(point_ring(P2::new(5.0, 12.0), unit(1.0, 0.0), 4.9, &sq, false), None);
        assert_eq!(point_ring(P2::new(5.0, 12.0), unit(1.0, 0.0), 5.0, &sq, false), Some(5.0));
        // Inside: at once.
        assert_eq!(point_ring(P2::new(12.0, 12.0), unit(0.3, 1.0), 1.0, &sq, false), Some(0.0));
    }

    #[test]
    fn point_ring_from_the_boundary() {
        // A side with a vertex in its middle (collinear sides), and the verge's outside.
        let sq = ring(&[(10.0, 10.0), (12.0, 10.0), (14.0, 10.0), (14.0, 14.0), (10.0, 14.0)]);
        let e = unit(1.0, 0.0);
        assert_eq!(point_ring(P2::new(10.0, 10.0), e, 9.0, &sq, false), None, "along the side, past its middle vertex");
        assert_eq!(point_ring(P2::new(12.0, 10.0), unit(0.0, 1.0), 9.0, &sq, false), Some(0.0), "in from the middle vertex");
        assert_eq!(point_ring(P2::new(12.0, 10.0), unit(0.0, -1.0), 9.0, &sq, false), None, "away from it");
        assert_eq!(point_ring(P2::new(14.0, 14.0), unit(-1.0, -1.0), 1.0, &sq, false), Some(0.0), "the diagonal from a corner");
        // On the ring, leaving it and coming back later (a concave U): the second touch.
        let u = ring(&[(0.0, 0.0), (6.0, 0.0), (6.0, 4.0), (4.0, 4.0), (4.0, 2.0), (2.0, 2.0), (2.0, 4.0), (0.0, 4.0)]);
        let c = point_ring(P2::new(2.0, 3.0), e, 9.0, &u, false).unwrap();
        assert!((c - 2.0).abs() < 1e-12, "across the U's notch: {c}");
        assert_eq!(point_ring(P2::new(2.0, 3.0), unit(-1.0, 0.0), 9.0, &u, false), Some(0.0), "into the U's arm");
        // The verge's outside (a room [0.5, 19.5]^2): through its corner, out.
        let room = ring(&[(0.5, 0.5), (19.5, 0.5), (19.5, 19.5), (0.5, 19.5)]);
        let c = point_ring(P2::new(10.5, 10.5), unit(-1.0, -1.0), 30.0, &room, true).unwrap();
        assert!((c - 10.0 * std::f64::consts::SQRT_2).abs() < 1e-9, "{c}");
        assert_eq!(point_ring(P2::new(0.5, 0.5), unit(1.0, 0.0), 30.0, &room, true), Some(19.0), "along the wall to the far corner");
        assert_eq!(point_ring(P2::new(0.5, 0.5), unit(1.0, 1.0), 3.0, &room, true), None, "from the corner into the room");
        assert_eq!(point_ring(P2::new(0.5, 0.5), unit(-1.0, 0.2), 3.0, &room, true), Some(0.0), "from the corner out");
    }

    /// A disk of small radius passing far from its start within the radius of a vertex: the
    /// vertex's disk is found (the quadratic's discriminant without cancellation).
    #[test]
    fn disk_translate_small_radius_far_away() {
        let r = 1e-6;
        // A spike pointing down at the path: only its tip's disk is met.
        let tri = [P2::new(1000.0, 0.0), P2::new(1000.01, 1.0), P2::new(999.99, 1.0)];
        let t = disk_translate(P2::new(0.0, -0.5 * r), P2::new(1.0, 0.0), r, &tri).unwrap();
        let want = 1000.0 - (0.75f64).sqrt() * r;
        assert!((t - want).abs() < 1e-9, "contact {t}, want {want}");
    }

    /// Independent oracle: sample the path finely, classify by a crossing-number test and the
    /// distance to the ring.
    fn sampled_first_inside(p: P2, u: P2, d: f64, ring: &[P2]) -> Option<f64> {
        let n = 20000;
        (1..=n).map(|k| d * k as f64 / n as f64).find(|&t| {
            let x = p + u * t;
            let dist = (0..ring.len()).map(|k| crate::geom::point_segment_distance(x, ring[k], ring[(k + 1) % ring.len()])).fold(f64::INFINITY, f64::min);
            crate::geom::point_in_ring(ring, x) && dist > 1e-6
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, failure_persistence: None, ..ProptestConfig::default() })]

        /// From a vertex of a random star polygon (often on an inner diagonal of its
        /// triangulation) in any direction, and from outside aimed at or through a vertex:
        /// the contact is never after the first sampled point deep inside.
        #[test]
        fn point_ring_never_misses_the_inside(
            radii in prop::collection::vec(0.4f64..2.0, 3..9),
            from in 0usize..9, to in 0usize..9, aim in 0.0f64..std::f64::consts::TAU,
            far in 0.0f64..3.0, start_at_vertex in any::<bool>(),
        ) {
            let n = radii.len();
            let star: Vec<P2> = (0..n).map(|k| {
                let a = k as f64 * std::f64::consts::TAU / n as f64;
                P2::new(5.0 + radii[k] * a.cos(), 5.0 + radii[k] * a.sin())
            }).collect();
            let (p, u, d) = if start_at_vertex {
                let p = star[from % n];
                let q = star[to % n];
                // Toward another vertex (through the inside or along a diagonal), or anywhere.
                let u = if from % n != to % n && far < 2.0 { unit(q.x - p.x, q.y - p.y) } else { P2::new(aim.sin(), aim.cos()) };
                (p, u, 6.0)
            } else {
                let p = P2::new(5.0 + 4.0 * aim.sin(), 5.0 + 4.0 * aim.cos());
                let v = star[to % n];
                let dist = (v - p).norm();
                (p, unit(v.x - p.x, v.y - p.y), dist * (1.0 + far))
            };
            let got = point_ring(p, u, d, &star, false);
            if let Some(s) = sampled_first_inside(p, u, d, &star) {
                prop_assert!(got.is_some_and(|g| g <= s + 1e-9), "contact {got:?}, inside at {s} (from {p:?} along {u:?})");
            }
        }
    }
}
