//! Plane geometry shared by every part of TABLETOP: points, polygons, rigid motions.
//!
//! Conventions (SPEC §1): `x` grows east, `y` grows north; headings and directions are
//! radians clockwise from north, so direction `t` is the unit vector `(sin t, cos t)`.

use std::ops::{Add, Mul, Neg, Sub};

/// Geometric tolerance in TABLE units: penetrations and gaps smaller than this are rounding
/// residue, not contacts (coordinates are meaningful to `1e-9`).
pub const TOL: f64 = 1e-9;

/// A point or vector of the plane.
///
/// ```
/// use utak_tabletop::geom::P2;
/// let p = P2::new(1.0, 2.0) + P2::new(0.5, 0.5);
/// assert_eq!(p, P2::new(1.5, 2.5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct P2 {
    /// East coordinate.
    pub x: f64,
    /// North coordinate.
    pub y: f64,
}

impl P2 {
    /// A point from its coordinates.
    #[inline]
    pub const fn new(x: f64, y: f64) -> Self {
        P2 { x, y }
    }
    /// Dot product.
    #[inline]
    pub fn dot(self, o: P2) -> f64 {
        self.x * o.x + self.y * o.y
    }
    /// The z component of the cross product (positive when `o` is counter-clockwise of `self`).
    #[inline]
    pub fn cross(self, o: P2) -> f64 {
        self.x * o.y - self.y * o.x
    }
    /// Euclidean length.
    #[inline]
    pub fn norm(self) -> f64 {
        self.x.hypot(self.y)
    }
    /// Both coordinates finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
    /// This vector turned clockwise by `a` radians (the compass sense of SPEC §1).
    #[inline]
    pub fn rotated_cw(self, a: f64) -> P2 {
        let (s, c) = a.sin_cos();
        self.rotated_cw_sc(s, c)
    }
    /// Clockwise rotation with a precomputed `(sin a, cos a)`.
    #[inline]
    pub fn rotated_cw_sc(self, s: f64, c: f64) -> P2 {
        P2::new(self.x * c + self.y * s, -self.x * s + self.y * c)
    }
}

impl Add for P2 {
    type Output = P2;
    #[inline]
    fn add(self, o: P2) -> P2 {
        P2::new(self.x + o.x, self.y + o.y)
    }
}
impl Sub for P2 {
    type Output = P2;
    #[inline]
    fn sub(self, o: P2) -> P2 {
        P2::new(self.x - o.x, self.y - o.y)
    }
}
impl Mul<f64> for P2 {
    type Output = P2;
    #[inline]
    fn mul(self, k: f64) -> P2 {
        P2::new(self.x * k, self.y * k)
    }
}
impl Neg for P2 {
    type Output = P2;
    #[inline]
    fn neg(self) -> P2 {
        P2::new(-self.x, -self.y)
    }
}

/// An angle of more than a full revolution reduced to `[-pi, pi]`, the same rotation to
/// within an ulp of `pi`; angles of at most a revolution (`|x| <= 2 pi`) are returned as they
/// are, so the poses of ordinary sessions keep their bits. The reduction is the one `sin` and
/// `cos` make (by the true `pi`, exact for every float), not `x % TAU`: `f64::consts::TAU`
/// misses `2 pi` by 2.4e-16, which after `1e17 / 2 pi` revolutions is 4 radians.
///
/// ```
/// use utak_tabletop::geom::reduce_angle;
/// assert_eq!(reduce_angle(-0.3), -0.3);
/// let r = reduce_angle(1e17);
/// assert!(r.abs() <= std::f64::consts::PI);
/// assert!((r.sin() - 1e17f64.sin()).abs() < 1e-15 && (r.cos() - 1e17f64.cos()).abs() < 1e-15);
/// ```
pub fn reduce_angle(x: f64) -> f64 {
    if x.is_nan() || x.abs() <= std::f64::consts::TAU {
        return x;
    }
    let (s, c) = x.sin_cos();
    s.atan2(c)
}

/// The unit vector of compass direction `t` (radians clockwise from north).
///
/// Components within `1e-15` of 0 or 1 are snapped, and the diagonals made exact, so that
/// "east" given as `PI/2` moves exactly along a grid line and `5 PI / 4` exactly through grid
/// corners, as the compass words do.
///
/// ```
/// use utak_tabletop::geom::{direction, P2};
/// assert_eq!(direction(std::f64::consts::FRAC_PI_2), P2::new(1.0, 0.0));
/// ```
pub fn direction(t: f64) -> P2 {
    let (s, c) = t.sin_cos();
    let snap = |v: f64| {
        if v.abs() < 1e-15 {
            0.0
        } else if (v.abs() - 1.0).abs() < 1e-15 {
            v.signum()
        } else {
            v
        }
    };
    let (s, c) = (snap(s), snap(c));
    if s != 0.0 && (s.abs() - c.abs()).abs() < 1e-15 {
        // The diagonals exactly, so a diagonal motion through a grid corner stays on it.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        return P2::new(h.copysign(s), h.copysign(c));
    }
    P2::new(s, c)
}

/// Twice the signed area of a ring (positive when counter-clockwise).
pub fn signed_area2(ring: &[P2]) -> f64 {
    let n = ring.len();
    let mut a = 0.0;
    for k in 0..n {
        a += ring[k].cross(ring[(k + 1) % n]);
    }
    a
}

/// Orientation of `c` relative to the directed line `a -> b`: positive when `c` is to the left.
#[inline]
pub fn orient(a: P2, b: P2, c: P2) -> f64 {
    (b - a).cross(c - a)
}

/// Whether closed segments `ab` and `cd` share a point.
pub fn segments_meet(a: P2, b: P2, c: P2, d: P2) -> bool {
    let d1 = orient(c, d, a);
    let d2 = orient(c, d, b);
    let d3 = orient(a, b, c);
    let d4 = orient(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: P2, q: P2, r: P2, o: f64| {
        o == 0.0
            && r.x >= p.x.min(q.x)
            && r.x <= p.x.max(q.x)
            && r.y >= p.y.min(q.y)
            && r.y <= p.y.max(q.y)
    };
    on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4)
}

/// Whether a ring is a simple polygon: at least 3 vertices, no repeated consecutive vertices,
/// no two non-adjacent edges meeting, adjacent edges meeting only at their shared vertex, and
/// positive area. Returns a description of the first fault found.
///
/// `O(n log n)` with exact predicates: see [`crate::simple`] (a Shamos-Hoey sweep).
pub fn simple_polygon_fault(ring: &[P2]) -> Option<String> {
    crate::simple::simple_polygon_fault(ring)
}

/// A ring in counter-clockwise order (reversed copy when it was clockwise).
pub fn ccw(ring: &[P2]) -> Vec<P2> {
    let mut r = ring.to_vec();
    if signed_area2(&r) < 0.0 {
        r.reverse();
    }
    r
}

/// Whether `p` lies strictly inside the ring (even-odd rule; boundary points may go either way).
pub fn point_in_ring(ring: &[P2], p: P2) -> bool {
    let n = ring.len();
    let mut inside = false;
    let mut j = n - 1;
    for i in 0..n {
        let (a, b) = (ring[i], ring[j]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if p.x < x {
                inside = !inside;
            }
        }
        j = i;
    }
    inside
}

/// Distance from `p` to the closed segment `ab`.
#[inline]
pub fn point_segment_distance(p: P2, a: P2, b: P2) -> f64 {
    let ab = b - a;
    let l2 = ab.dot(ab);
    let t = if l2 > 0.0 { ((p - a).dot(ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
    let d = a + ab * t - p;
    d.dot(d).sqrt()
}

/// An axis-aligned box `[x0, x1] x [y0, y1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// West edge.
    pub x0: f64,
    /// South edge.
    pub y0: f64,
    /// East edge.
    pub x1: f64,
    /// North edge.
    pub y1: f64,
}

impl Aabb {
    /// The empty box (the identity of `union`).
    pub const EMPTY: Aabb = Aabb { x0: f64::INFINITY, y0: f64::INFINITY, x1: f64::NEG_INFINITY, y1: f64::NEG_INFINITY };
    /// The bounding box of some points.
    #[inline]
    pub fn of(points: &[P2]) -> Aabb {
        let mut b = Aabb::EMPTY;
        for &p in points {
            b.add(p);
        }
        b
    }
    /// Grow to contain `p`.
    #[inline]
    pub fn add(&mut self, p: P2) {
        self.x0 = self.x0.min(p.x);
        self.y0 = self.y0.min(p.y);
        self.x1 = self.x1.max(p.x);
        self.y1 = self.y1.max(p.y);
    }
    /// The smallest box containing both.
    #[inline]
    pub fn union(self, o: Aabb) -> Aabb {
        Aabb { x0: self.x0.min(o.x0), y0: self.y0.min(o.y0), x1: self.x1.max(o.x1), y1: self.y1.max(o.y1) }
    }
    /// Whether the closed boxes share a point.
    #[inline]
    pub fn meets(self, o: Aabb) -> bool {
        self.x0 <= o.x1 && o.x0 <= self.x1 && self.y0 <= o.y1 && o.y0 <= self.y1
    }
    /// This box grown by `m` on every side.
    #[inline]
    pub fn inflated(self, m: f64) -> Aabb {
        Aabb { x0: self.x0 - m, y0: self.y0 - m, x1: self.x1 + m, y1: self.y1 + m }
    }
}

/// The bounding box of the arc traced by `v` turning clockwise about `c` through `[0, psi]`
/// (`0 <= psi <= 2 pi`): the endpoints plus every axis extreme the arc passes.
pub fn arc_aabb(v: P2, c: P2, psi: f64) -> Aabb {
    let r = v - c;
    let rad = r.norm();
    let mut b = Aabb::of(&[v, c + r.rotated_cw(psi)]);
    if rad == 0.0 {
        return b;
    }
    // Compass bearing of r (clockwise from north); the arc sweeps bearings [b0, b0 + psi].
    let b0 = r.x.atan2(r.y);
    let tau = std::f64::consts::TAU;
    for k in 0..4 {
        let axis = k as f64 * std::f64::consts::FRAC_PI_2; // N, E, S, W
        let d = (axis - b0).rem_euclid(tau);
        if d <= psi {
            b.add(c + direction(axis) * rad);
        }
    }
    b
}
