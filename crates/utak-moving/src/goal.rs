//! Where the object must end: wholly inside a region, or at a pose; and the search's sense of
//! how far it still is (a distance map over the TABLE's squares from the goal).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use utak_tabletop::geom::{orient, point_in_ring, point_segment_distance, P2};

/// The goal of a move.
///
/// ```
/// use utak_moving::Goal;
/// use utak_tabletop::geom::P2;
/// let g = Goal::Region(vec![P2::new(0.0, 0.0), P2::new(4.0, 0.0), P2::new(4.0, 4.0), P2::new(0.0, 4.0)]);
/// let inside = [P2::new(1.0, 1.0), P2::new(2.0, 1.0), P2::new(2.0, 2.0)];
/// assert!(g.holds_polygon(&inside));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum Goal {
    /// The object must end wholly inside this simple polygon (its boundary included).
    Region(Vec<P2>),
    /// The object must end with its reference point (the mean of its base vertices) at
    /// `(x, y)` and its rotation from the base at `theta` (radians, clockwise).
    Pose {
        /// Reference point, x.
        x: f64,
        /// Reference point, y.
        y: f64,
        /// Rotation from the base polygon, clockwise.
        theta: f64,
    },
}

const ON: f64 = 1e-9;

impl Goal {
    /// Whether `poly` lies wholly inside the region (for a pose goal: never; poses are met
    /// by the search's closing moves, not by a containment test).
    pub fn holds_polygon(&self, poly: &[P2]) -> bool {
        match self {
            Goal::Region(r) => contains(r, poly),
            Goal::Pose { .. } => false,
        }
    }
}

fn on_boundary(ring: &[P2], p: P2) -> bool {
    (0..ring.len()).any(|i| point_segment_distance(p, ring[i], ring[(i + 1) % ring.len()]) <= ON)
}

fn proper_cross(a: P2, b: P2, c: P2, d: P2) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    let s = |v: f64| if v > ON { 1 } else if v < -ON { -1 } else { 0 };
    s(d1) * s(d2) < 0 && s(d3) * s(d4) < 0
}

/// Whether simple polygon `poly` lies in the closed simple polygon `region`.
pub(crate) fn contains(region: &[P2], poly: &[P2]) -> bool {
    let inside = |p: P2| point_in_ring(region, p) || on_boundary(region, p);
    if !poly.iter().all(|&p| inside(p)) {
        return false;
    }
    // A reflex corner of the region poking into the polygon, or edges crossing.
    if region.iter().any(|&q| point_in_ring(poly, q) && !on_boundary(poly, q)) {
        return false;
    }
    let (n, m) = (poly.len(), region.len());
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if !inside((a + b) * 0.5) {
            return false;
        }
        for j in 0..m {
            if proper_cross(a, b, region[j], region[(j + 1) % m]) {
                return false;
            }
        }
    }
    true
}

/// Distances over the TABLE's squares (8-connected, a diagonal step `sqrt 2`) from the goal's
/// squares, entering an occupied square at five times the cost, so that every square has a
/// finite value and the map still leads through doorways.
#[derive(Clone, Debug)]
pub(crate) struct DistanceMap {
    w: usize,
    h: usize,
    d: Vec<f64>,
}

impl DistanceMap {
    pub(crate) fn new(w: usize, h: usize, occupied: &[bool], sources: &[(usize, usize)]) -> DistanceMap {
        let mut d = vec![f64::INFINITY; w * h];
        let mut heap = BinaryHeap::new();
        for &(i, j) in sources {
            d[j * w + i] = 0.0;
            heap.push((Reverse(Ord64(0.0)), (j * w + i) as u32));
        }
        while let Some((Reverse(Ord64(dv)), s)) = heap.pop() {
            let s = s as usize;
            if dv > d[s] {
                continue;
            }
            let (i, j) = ((s % w) as i64, (s / w) as i64);
            for (di, dj) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
                let (a, b) = (i + di, j + dj);
                if a < 0 || b < 0 || a >= w as i64 || b >= h as i64 {
                    continue;
                }
                let t = b as usize * w + a as usize;
                let step = if di != 0 && dj != 0 { std::f64::consts::SQRT_2 } else { 1.0 };
                let nd = dv + step * if occupied[t] { 5.0 } else { 1.0 };
                if nd < d[t] {
                    d[t] = nd;
                    heap.push((Reverse(Ord64(nd)), t as u32));
                }
            }
        }
        DistanceMap { w, h, d }
    }

    /// The distance at point `p` (that of its square; off the TABLE, the nearest square's).
    pub(crate) fn at(&self, p: P2) -> f64 {
        let i = (p.x.floor().max(0.0) as usize).min(self.w - 1);
        let j = (p.y.floor().max(0.0) as usize).min(self.h - 1);
        self.d[j * self.w + i]
    }
}

/// An `f64` ordered by `total_cmp`, for heaps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Ord64(pub f64);
impl Eq for Ord64 {}
impl PartialOrd for Ord64 {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Ord64 {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sq(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<P2> {
        vec![P2::new(x0, y0), P2::new(x1, y0), P2::new(x1, y1), P2::new(x0, y1)]
    }

    #[test]
    fn containment_in_a_concave_region() {
        // An L-shaped region: the notch's corner must not poke into the polygon.
        let region = vec![P2::new(0.0, 0.0), P2::new(6.0, 0.0), P2::new(6.0, 2.0), P2::new(2.0, 2.0), P2::new(2.0, 6.0), P2::new(0.0, 6.0)];
        assert!(contains(&region, &sq(0.0, 0.0, 2.0, 2.0)));
        assert!(contains(&region, &sq(0.0, 0.0, 6.0, 2.0)));   // touching the boundary counts
        assert!(!contains(&region, &sq(1.0, 1.0, 3.0, 3.0)));  // crosses the notch
        assert!(!contains(&region, &sq(-0.5, 0.0, 1.0, 1.0)));
    }

    #[test]
    fn distance_map_goes_round_walls() {
        let (w, h) = (5, 3);
        let mut occ = vec![false; w * h];
        occ[w + 2] = true; // (2, 1)
        occ[2] = true; // (2, 0)
        let m = DistanceMap::new(w, h, &occ, &[(4, 0)]);
        // From (0, 0) the free way climbs to (2, 2) and down again: four diagonal steps,
        // cheaper than crossing the wall square (1 + 5 + 1).
        assert!((m.at(P2::new(0.5, 0.5)) - 4.0 * std::f64::consts::SQRT_2).abs() < 1e-12);
    }
}
