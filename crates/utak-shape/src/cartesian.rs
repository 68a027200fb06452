//! The Cartesian representation of obstacles (the world model's points and lines), used to
//! check and tighten paths exactly where the screen only approximates.
//!
//! A [`Ring`] is a simple polygon whose material is its inside (an object) or its outside (the
//! verge, the window's edge). Paths may touch material but never enter its interior; points
//! within [`EPS`] of a boundary count as on it.

use utak_tabletop::geom::{point_in_ring, Aabb, P2};

/// Tolerance of the Cartesian tests, in world units.
pub const EPS: f64 = 1e-9;

/// A simple polygon (counter-clockwise) with material inside or outside.
#[derive(Clone, Debug, PartialEq)]
pub struct Ring {
    /// Vertices, counter-clockwise.
    pub pts: Vec<P2>,
    /// Material is outside the polygon (the verge) rather than inside.
    pub outside: bool,
    /// Object id (0 = the verge).
    pub id: u32,
    /// Bounding box of the vertices.
    pub bbox: Aabb,
}

impl Ring {
    /// A ring from counter-clockwise vertices.
    pub fn new(pts: Vec<P2>, outside: bool, id: u32) -> Ring {
        let bbox = Aabb::of(&pts);
        Ring { pts, outside, id, bbox }
    }
    fn edges(&self) -> impl Iterator<Item = (P2, P2)> + '_ {
        let n = self.pts.len();
        (0..n).map(move |k| (self.pts[k], self.pts[(k + 1) % n]))
    }
    /// Distance from `p` to the ring's boundary.
    pub fn boundary_distance(&self, p: P2) -> f64 {
        self.edges().map(|(a, b)| point_segment_distance(p, a, b)).fold(f64::INFINITY, f64::min)
    }
    /// Whether `p` is in the material's interior, farther than [`EPS`] from the boundary.
    pub fn in_material(&self, p: P2) -> bool {
        let inside_box = p.x > self.bbox.x0 && p.x < self.bbox.x1 && p.y > self.bbox.y0 && p.y < self.bbox.y1;
        let inside = inside_box && point_in_ring(&self.pts, p);
        inside != self.outside && self.boundary_distance(p) > EPS
    }
}

/// A set of Cartesian obstacles.
///
/// ```
/// use utak_shape::cartesian::{Obstacles, Ring};
/// use utak_shape::P2;
/// let sq = Ring::new(vec![P2::new(1.0, 1.0), P2::new(2.0, 1.0), P2::new(2.0, 2.0), P2::new(1.0, 2.0)], false, 1);
/// let obs = Obstacles::new(vec![sq]);
/// assert!(!obs.segment_free(P2::new(0.0, 1.5), P2::new(3.0, 1.5)));
/// assert!(obs.segment_free(P2::new(0.0, 2.0), P2::new(3.0, 2.0)));    // along the top edge
/// assert!((obs.distance(P2::new(3.0, 1.5)) - 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Obstacles {
    /// The rings.
    pub rings: Vec<Ring>,
}

impl Obstacles {
    /// Obstacles from rings.
    pub fn new(rings: Vec<Ring>) -> Obstacles {
        Obstacles { rings }
    }
    /// Whether `p` lies in the interior of some material.
    pub fn in_material(&self, p: P2) -> bool {
        self.rings.iter().any(|r| r.in_material(p))
    }
    /// The ring whose material's interior holds `p`, if any.
    pub fn material_at(&self, p: P2) -> Option<&Ring> {
        self.rings.iter().find(|r| r.in_material(p))
    }
    /// Distance from `p` to the nearest material (0 inside material).
    pub fn distance(&self, p: P2) -> f64 {
        let mut d = f64::INFINITY;
        for r in &self.rings {
            if r.in_material(p) {
                return 0.0;
            }
            d = d.min(r.boundary_distance(p));
        }
        d
    }
    /// Distance from the closed segment `ab` to the nearest material (0 when it enters one).
    pub fn segment_distance(&self, a: P2, b: P2) -> f64 {
        if !self.segment_free(a, b) {
            return 0.0;
        }
        let sb = Aabb::of(&[a, b]);
        let mut d = f64::INFINITY;
        for r in &self.rings {
            // No point of a ring is nearer than its box: skip a ring whose box is already
            // as far as the nearest edge found (the verge's frame is always measured).
            if !r.outside {
                let gx = (r.bbox.x0 - sb.x1).max(sb.x0 - r.bbox.x1).max(0.0);
                let gy = (r.bbox.y0 - sb.y1).max(sb.y0 - r.bbox.y1).max(0.0);
                if gx.hypot(gy) >= d {
                    continue;
                }
            }
            for (c, e) in r.edges() {
                d = d.min(segment_segment_distance(a, b, c, e));
            }
        }
        d
    }
    /// Whether the closed segment `ab` avoids the interior of every material (touching is
    /// allowed).
    ///
    /// A segment that runs along a crack of no width — an edge where two materials (or an
    /// object and the verge) are flush — is not free: each material alone is only touched,
    /// but material lies on both sides of it.
    pub fn segment_free(&self, a: P2, b: P2) -> bool {
        let sb = Aabb::of(&[a, b]);
        let mut ts: Vec<f64> = Vec::new();
        // Where the segment lies on some material's boundary (pieces between touch points).
        let mut touched: Vec<f64> = Vec::new();
        for r in &self.rings {
            if !r.outside && !r.bbox.meets(sb) {
                continue;
            }
            ts.clear();
            ts.push(0.0);
            ts.push(1.0);
            let ab = b - a;
            for (c, d) in r.edges() {
                let (o1, o2) = (orient(c, d, a), orient(c, d, b));
                let (o3, o4) = (orient(a, b, c), orient(a, b, d));
                let scale = (d - c).norm() * ab.norm();
                let tiny = 1e-12 * scale.max(1e-300);
                if ((o1 > tiny && o2 < -tiny) || (o1 < -tiny && o2 > tiny)) && ((o3 > tiny && o4 < -tiny) || (o3 < -tiny && o4 > tiny)) {
                    return false;
                }
                // Every point where the edge touches the segment splits it for the midpoint test.
                let l2 = ab.dot(ab);
                if l2 > 0.0 {
                    for p in [c, d] {
                        if point_segment_distance(p, a, b) <= EPS {
                            ts.push(((p - a).dot(ab) / l2).clamp(0.0, 1.0));
                        }
                    }
                    let denom = ab.cross(d - c);
                    if denom.abs() > tiny {
                        let t = (c - a).cross(d - c) / denom;
                        let u = (c - a).cross(ab) / denom;
                        if (-1e-12..=1.0 + 1e-12).contains(&t) && (-1e-12..=1.0 + 1e-12).contains(&u) {
                            ts.push(t.clamp(0.0, 1.0));
                        }
                    }
                }
            }
            ts.sort_by(f64::total_cmp);
            for w in ts.windows(2) {
                if w[1] - w[0] > 1e-12 && r.in_material(a + ab * (0.5 * (w[0] + w[1]))) {
                    return false;
                }
            }
            if ts.len() == 2 && r.in_material(a) {
                return false;
            }
            if ts.len() > 2 {
                touched.extend_from_slice(&ts);
            }
        }
        touched.is_empty() || !self.runs_in_a_crack(a, b, &mut touched)
    }

    /// Whether some piece of `ab` between the parameters `ts` has material on both sides.
    fn runs_in_a_crack(&self, a: P2, b: P2, ts: &mut [f64]) -> bool {
        let ab = b - a;
        let len = ab.norm();
        if len == 0.0 {
            return false;
        }
        // Far enough to leave the boundary, near enough to stay inside the thinnest material.
        let side = P2::new(-ab.y, ab.x) * (1e-7 / len);
        ts.sort_by(f64::total_cmp);
        ts.windows(2).any(|w| {
            if w[1] - w[0] <= 1e-12 {
                return false;
            }
            let m = a + ab * (0.5 * (w[0] + w[1]));
            self.material_at(m + side).is_some() && self.material_at(m - side).is_some()
        })
    }
    /// Every vertex of every ring with its ring index.
    pub fn vertices(&self) -> impl Iterator<Item = (usize, P2)> + '_ {
        self.rings.iter().enumerate().flat_map(|(k, r)| r.pts.iter().map(move |&p| (k, p)))
    }
}

pub use utak_tabletop::geom::{orient, point_segment_distance};

/// Distance between closed segments `ab` and `cd`.
pub fn segment_segment_distance(a: P2, b: P2, c: P2, d: P2) -> f64 {
    if utak_tabletop::geom::segments_meet(a, b, c, d) {
        return 0.0;
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}
