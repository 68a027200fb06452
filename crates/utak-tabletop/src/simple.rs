//! Whether a ring is a simple polygon, in `O(n log n)`: a Shamos–Hoey sweep with exact
//! orientation predicates.
//!
//! A ring is simple when it has at least 3 finite vertices, no two consecutive vertices
//! coincide, its area is not zero, adjacent edges meet only at their shared vertex (they do
//! not fold back onto each other) and no two other edges meet at all (closed segments: a
//! vertex lying on another edge, or a vertex repeated, is a fault, and so are collinear
//! overlaps).
//!
//! The sweep ([`simple_polygon_fault`]):
//!
//! 1. the `O(n)` checks (count, finite numbers, consecutive repeats, area, fold-backs of
//!    adjacent edges);
//! 2. the vertices sorted lexicographically (`x`, then `y`): a repeated vertex is found there,
//!    so afterwards two edges share an endpoint only when they are adjacent;
//! 3. a vertical line sweeps the vertices in that order (an infinitesimally tilted line, so a
//!    vertical edge's lower end is its left end). At each vertex the edges that end there are
//!    taken out of the ordered set of edges the line crosses and those that start there are
//!    put in; each edge put in is tested against its new neighbours above and below, and the
//!    two edges that become neighbours when one is taken out are tested against each other.
//!    The first intersection of two non-adjacent edges is found, at the latest, when the
//!    sweep reaches it.
//!
//! The order of the set is decided by exact orientation tests: of two edges crossed by the
//! sweep line, the one that starts later is above the other when its left end is to the left
//! of the other's direction; two edges leaving one vertex are ordered by their directions.
//! A left end lying exactly on an earlier edge is an intersection, found by that very
//! comparison. Orientation is computed in floating point with Shewchuk's error bound and,
//! when that cannot decide the sign, exactly (products split with a fused multiply-add,
//! summed as a floating-point expansion), so collinear and touching cases are decided right
//! for any finite coordinates whose products neither overflow nor underflow (beyond that,
//! the points are scaled by a power of two first: never a panic, exact but for extreme
//! spreads of magnitude).
//!
//! [`simple_polygon_fault_brute`] is the `O(n^2)` all-pairs check with the same predicates,
//! kept as the test oracle.
//!
//! ```
//! use utak_tabletop::{geom::P2, simple::simple_polygon_fault};
//! let square = [P2::new(0.0, 0.0), P2::new(1.0, 0.0), P2::new(1.0, 1.0), P2::new(0.0, 1.0)];
//! assert_eq!(simple_polygon_fault(&square), None);
//! let bowtie = [P2::new(0.0, 0.0), P2::new(2.0, 2.0), P2::new(2.0, 0.0), P2::new(0.0, 1.0)];
//! assert!(simple_polygon_fault(&bowtie).unwrap().contains("self-intersects"));
//! // A vertex touching another edge is a fault too.
//! let touch = [P2::new(0.0, 0.0), P2::new(4.0, 0.0), P2::new(2.0, 2.0), P2::new(2.0, 0.0), P2::new(0.0, 2.0)];
//! assert!(simple_polygon_fault(&touch).is_some());
//! ```

use crate::geom::{signed_area2, P2};
use std::cell::Cell;
use std::cmp::Ordering;
use std::collections::BTreeSet;
use std::ops::Bound::{Excluded, Unbounded};

/// `a + b` as a sum `s + e` that is exact (Knuth's two-sum).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `a * b` as a sum `p + e` that is exact (barring overflow and underflow).
#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// The sign of the orientation of `c` relative to the directed line `a -> b`, exactly:
/// `Greater` when `c` is to the left (counter-clockwise), `Less` to the right, `Equal` when
/// the three points are collinear.
///
/// ```
/// use utak_tabletop::{geom::P2, simple::orient_exact};
/// use std::cmp::Ordering;
/// let (a, b) = (P2::new(0.1, 0.1), P2::new(0.3, 0.3));
/// assert_eq!(orient_exact(a, b, P2::new(0.7, 0.7)), Ordering::Equal);
/// assert_eq!(orient_exact(a, b, P2::new(0.0, 1.0)), Ordering::Greater);
/// ```
pub fn orient_exact(a: P2, b: P2, c: P2) -> Ordering {
    // Shewchuk's filter (orient2d, stage A).
    let detleft = (a.x - c.x) * (b.y - c.y);
    let detright = (a.y - c.y) * (b.x - c.x);
    let det = detleft - detright;
    let detsum = detleft.abs() + detright.abs();
    const EPS: f64 = f64::EPSILON * 0.5;
    const BOUND: f64 = (3.0 + 16.0 * EPS) * EPS;
    if det.abs() > BOUND * detsum {
        return det.partial_cmp(&0.0).unwrap_or(Ordering::Equal);
    }
    // Exactly, when no product overflows or underflows; else with the points scaled by a
    // power of two (which changes no sign) into a safe range.
    let m = [a.x, a.y, b.x, b.y, c.x, c.y].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !m.is_finite() || m == 0.0 {
        return Ordering::Equal;
    }
    if (2f64.powi(-400)..=2f64.powi(400)).contains(&m) {
        if let Some(o) = orient_expansion(a, b, c) {
            return o;
        }
    }
    // Scale by 2^shift (in steps, so every factor is a finite power of two).
    let mut shift = 300 - m.log2().ceil() as i32;
    let (mut a, mut b, mut c) = (a, b, c);
    while shift != 0 {
        let step = shift.clamp(-500, 500);
        let k = 2f64.powi(step);
        (a, b, c) = (a * k, b * k, c * k);
        shift -= step;
    }
    orient_expansion(a, b, c).unwrap_or(Ordering::Equal)
}

/// The sign of `(b-a) x (c-a)` summed exactly as a floating-point expansion; `None` if a
/// product overflowed.
fn orient_expansion(a: P2, b: P2, c: P2) -> Option<Ordering> {
    // (b-a) x (c-a) = bx cy - bx ay - ax cy - by cx + by ax + ay cx.
    let terms = [
        two_product(b.x, c.y),
        two_product(-b.x, a.y),
        two_product(-a.x, c.y),
        two_product(-b.y, c.x),
        two_product(b.y, a.x),
        two_product(a.y, c.x),
    ];
    // Grow a non-overlapping expansion (components by increasing magnitude).
    let mut e = [0.0f64; 12];
    let mut m = 0;
    for (p, q) in terms {
        for v in [q, p] {
            let mut acc = v;
            for comp in e.iter_mut().take(m) {
                let (s, err) = two_sum(acc, *comp);
                *comp = err;
                acc = s;
            }
            e[m] = acc;
            m += 1;
        }
    }
    if e.iter().any(|v| !v.is_finite()) {
        return None;
    }
    // The sign of an expansion is that of its largest nonzero component.
    Some(e[..m].iter().rev().find(|&&v| v != 0.0).map_or(Ordering::Equal, |v| v.partial_cmp(&0.0).unwrap_or(Ordering::Equal)))
}

/// Lexicographic order of points: by `x`, then by `y` (the sweep's order).
#[inline]
pub fn lex(p: P2, q: P2) -> Ordering {
    p.x.partial_cmp(&q.x).unwrap_or(Ordering::Equal).then(p.y.partial_cmp(&q.y).unwrap_or(Ordering::Equal))
}

/// Whether `r`, collinear with segment `pq`, lies on the closed segment.
#[inline]
fn within(p: P2, q: P2, r: P2) -> bool {
    r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
}

/// Whether the closed segments `ab` and `cd` share a point (exact).
///
/// ```
/// use utak_tabletop::{geom::P2, simple::segments_meet_exact};
/// let p = |x, y| P2::new(x, y);
/// assert!(segments_meet_exact(p(0.0, 0.0), p(2.0, 0.0), p(1.0, 0.0), p(1.0, 5.0)));
/// assert!(!segments_meet_exact(p(0.0, 0.0), p(2.0, 0.0), p(1.0, 1e-300), p(1.0, 5.0)));
/// ```
pub fn segments_meet_exact(a: P2, b: P2, c: P2, d: P2) -> bool {
    use Ordering::*;
    let d1 = orient_exact(c, d, a);
    let d2 = orient_exact(c, d, b);
    let d3 = orient_exact(a, b, c);
    let d4 = orient_exact(a, b, d);
    let opposite = |s: Ordering, t: Ordering| (s == Greater && t == Less) || (s == Less && t == Greater);
    if opposite(d1, d2) && opposite(d3, d4) {
        return true;
    }
    (d1 == Equal && within(c, d, a))
        || (d2 == Equal && within(c, d, b))
        || (d3 == Equal && within(a, b, c))
        || (d4 == Equal && within(a, b, d))
}

/// The checks that need no sweep: vertex count, finite numbers, consecutive repeats, area,
/// adjacent edges folding back onto each other.
fn local_fault(ring: &[P2]) -> Option<String> {
    let n = ring.len();
    if n < 3 {
        return Some(format!("has {n} vertices, needs at least 3"));
    }
    if let Some(k) = ring.iter().position(|p| !p.is_finite()) {
        return Some(format!("vertex {k} is not a finite number"));
    }
    for k in 0..n {
        if ring[k] == ring[(k + 1) % n] {
            return Some(format!("vertices {k} and {} coincide", (k + 1) % n));
        }
    }
    if signed_area2(ring).abs() < 1e-12 {
        return Some("is degenerate (zero area)".to_string());
    }
    // Adjacent edges p-q and q-r fold back when collinear with p and r on the same side of q.
    for k in 0..n {
        let (p, q, r) = (ring[(k + n - 1) % n], ring[k], ring[(k + 1) % n]);
        if orient_exact(p, q, r) == Ordering::Equal && lex(p, q) == lex(r, q) {
            let (i, j) = if k == 0 { (0, n - 1) } else { (k - 1, k) };
            return Some(format!("edges {i} and {j} fold back onto each other"));
        }
    }
    None
}

/// One edge as the sweep sees it: left (lexicographically smaller) and right end, index.
/// Ordered (below / above on the sweep line) for edges the sweep line crosses at once; also
/// used by the monotone decomposition of [`crate::triangulate`].
#[derive(Clone, Copy)]
pub(crate) struct Key<'a> {
    pub(crate) l: P2,
    pub(crate) r: P2,
    pub(crate) edge: usize,
    /// Where a comparison that finds two edges meeting writes them.
    pub(crate) hit: &'a Cell<Option<(usize, usize)>>,
}

impl Key<'_> {
    /// Order of `self` against `o` when `self` starts later (or at the same vertex).
    fn later_vs(&self, o: &Key<'_>) -> Ordering {
        let side = if self.l == o.l {
            // Two edges leaving one vertex: by direction.
            orient_exact(o.l, o.r, self.r)
        } else {
            // `self.l` lies strictly between `o`'s ends in sweep order.
            orient_exact(o.l, o.r, self.l)
        };
        if side == Ordering::Equal {
            // `self.l` on `o` (or, leaving one vertex, collinear: a fold-back, already
            // refused): the edges meet. Record it; any consistent answer will do.
            if self.hit.get().is_none() {
                self.hit.set(Some((self.edge.min(o.edge), self.edge.max(o.edge))));
            }
            return self.edge.cmp(&o.edge);
        }
        side
    }
}

impl PartialEq for Key<'_> {
    fn eq(&self, o: &Self) -> bool {
        self.edge == o.edge
    }
}
impl Eq for Key<'_> {}
impl PartialOrd for Key<'_> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Key<'_> {
    /// Below (`Less`) or above (`Greater`) on the sweep line, for two edges it crosses.
    fn cmp(&self, o: &Self) -> Ordering {
        if self.edge == o.edge {
            return Ordering::Equal;
        }
        match lex(self.l, o.l) {
            Ordering::Less => o.later_vs(self).reverse(),
            _ => self.later_vs(o),
        }
    }
}

fn meet_message(i: usize, j: usize) -> String {
    format!("self-intersects (edges {i} and {j} meet)")
}

/// Whether a ring is a simple polygon: at least 3 vertices, no repeated consecutive vertices,
/// no two non-adjacent edges meeting, adjacent edges meeting only at their shared vertex, and
/// positive area. Returns a description of the first fault found. `O(n log n)`.
///
/// ```
/// use utak_tabletop::{geom::P2, simple::simple_polygon_fault};
/// // A comb: many teeth, simple.
/// let mut comb = vec![P2::new(0.0, 0.0)];
/// for t in 0..100 {
///     let x = t as f64;
///     comb.extend([P2::new(x, 1.0), P2::new(x, 5.0), P2::new(x + 0.5, 5.0), P2::new(x + 0.5, 1.0)]);
/// }
/// comb.push(P2::new(100.0, 1.0));
/// comb.push(P2::new(100.0, 0.0));
/// assert_eq!(simple_polygon_fault(&comb), None);
/// // Bend the first tooth across its neighbour: no longer simple.
/// comb[3] = P2::new(1.2, 5.0);
/// assert!(simple_polygon_fault(&comb).is_some());
/// ```
// The keys' cell only records a fault a comparison found; it plays no part in the order.
#[allow(clippy::mutable_key_type)]
pub fn simple_polygon_fault(ring: &[P2]) -> Option<String> {
    if let Some(f) = local_fault(ring) {
        return Some(f);
    }
    let n = ring.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_unstable_by(|&a, &b| lex(ring[a], ring[b]).then(a.cmp(&b)));
    for w in order.windows(2) {
        if ring[w[0]] == ring[w[1]] {
            let (a, b) = (w[0].min(w[1]), w[0].max(w[1]));
            return Some(format!("vertices {a} and {b} coincide (the boundary touches itself)"));
        }
    }
    let hit = Cell::new(None);
    let key = |e: usize| {
        let (a, b) = (ring[e], ring[(e + 1) % n]);
        let (l, r) = if lex(a, b) == Ordering::Less { (a, b) } else { (b, a) };
        Key { l, r, edge: e, hit: &hit }
    };
    let adjacent = |i: usize, j: usize| (i + 1) % n == j || (j + 1) % n == i;
    let meet = |a: &Key<'_>, b: &Key<'_>| {
        !adjacent(a.edge, b.edge) && segments_meet_exact(a.l, a.r, b.l, b.r)
    };
    let mut set: BTreeSet<Key<'_>> = BTreeSet::new();
    for &v in &order {
        let p = ring[v];
        let incident = [(v + n - 1) % n, v];
        // Edges ending here leave the sweep line first.
        for &e in &incident {
            let k = key(e);
            if k.r != p {
                continue;
            }
            let below = set.range(..k).next_back().copied();
            let above = set.range((Excluded(k), Unbounded)).next().copied();
            set.remove(&k);
            if let Some((i, j)) = hit.get() {
                return Some(meet_message(i, j));
            }
            if let (Some(b), Some(a)) = (below, above) {
                if meet(&b, &a) {
                    return Some(meet_message(b.edge.min(a.edge), b.edge.max(a.edge)));
                }
            }
        }
        for &e in &incident {
            let k = key(e);
            if k.l != p {
                continue;
            }
            set.insert(k);
            let below = set.range(..k).next_back().copied();
            let above = set.range((Excluded(k), Unbounded)).next().copied();
            if let Some((i, j)) = hit.get() {
                return Some(meet_message(i, j));
            }
            for o in [below, above].into_iter().flatten() {
                if meet(&k, &o) {
                    return Some(meet_message(k.edge.min(o.edge), k.edge.max(o.edge)));
                }
            }
        }
    }
    None
}

/// The same check by testing every pair of edges, `O(n^2)`: the oracle the sweep is tested
/// against. Same predicates, same verdict (the fault it names may be another one).
pub fn simple_polygon_fault_brute(ring: &[P2]) -> Option<String> {
    if let Some(f) = local_fault(ring) {
        return Some(f);
    }
    let n = ring.len();
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        for j in i + 1..n {
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if adjacent {
                // Adjacent edges share one vertex; fold-backs were checked above.
                continue;
            }
            let (c, d) = (ring[j], ring[(j + 1) % n]);
            if segments_meet_exact(a, b, c, d) {
                return Some(meet_message(i, j));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn pts(v: &[(f64, f64)]) -> Vec<P2> {
        v.iter().map(|&(x, y)| P2::new(x, y)).collect()
    }

    /// Both checks agree on the verdict; returns it.
    fn agree(ring: &[P2]) -> bool {
        let fast = simple_polygon_fault(ring);
        let slow = simple_polygon_fault_brute(ring);
        assert_eq!(fast.is_none(), slow.is_none(), "ring {ring:?}: sweep {fast:?}, brute force {slow:?}");
        fast.is_none()
    }

    /// A star-shaped ring around `c`: vertices at sorted angles with the given radii.
    fn star_shaped(c: P2, spec: &[(f64, f64)]) -> Vec<P2> {
        let mut s: Vec<(f64, f64)> = spec.to_vec();
        s.sort_by(|a, b| a.0.total_cmp(&b.0));
        s.iter().map(|&(a, r)| c + P2::new(a.cos(), a.sin()) * r).collect()
    }

    fn grid_ring(max: i32, len: std::ops::Range<usize>) -> impl Strategy<Value = Vec<P2>> {
        prop::collection::vec((0..=max, 0..=max), len)
            .prop_map(|v| v.into_iter().map(|(x, y)| P2::new(x as f64, y as f64)).collect())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        // Rings on a small grid: crossings, shared vertices, collinear overlaps, vertices on
        // edges, vertical edges, repeated vertices, spikes, all common.
        #[test]
        fn sweep_agrees_on_grid_rings(ring in grid_ring(5, 3..12)) {
            agree(&ring);
        }

        // Star-shaped rings snapped to a half-unit grid: mostly simple, with the degenerate
        // cases snapping makes.
        #[test]
        fn sweep_agrees_on_snapped_stars(spec in prop::collection::vec((0.0..std::f64::consts::TAU, 0.5..8.0f64), 3..40)) {
            let ring: Vec<P2> = star_shaped(P2::new(10.0, 10.0), &spec)
                .into_iter()
                .map(|p| P2::new((p.x * 2.0).round() / 2.0, (p.y * 2.0).round() / 2.0))
                .collect();
            agree(&ring);
        }

        // Exact star-shaped rings (simple) with one vertex moved onto another vertex, onto
        // an edge's midpoint, or anywhere, or with a spike inserted.
        #[test]
        fn sweep_agrees_on_perturbed_stars(
            spec in prop::collection::vec((0..64i32, 1..16i32), 4..30),
            which in 0usize..1000, target in 0usize..1000, how in 0..4u8, x in 0..40i32, y in 0..40i32,
        ) {
            let spec: Vec<(f64, f64)> = spec.iter().map(|&(a, r)| (a as f64 * std::f64::consts::TAU / 64.0, r as f64)).collect();
            let mut ring: Vec<P2> = star_shaped(P2::new(20.0, 20.0), &spec)
                .into_iter()
                .map(|p| P2::new(p.x.round(), p.y.round()))
                .collect();
            let n = ring.len();
            let (k, t) = (which % n, target % n);
            match how {
                0 => ring[k] = ring[t],
                1 => ring[k] = (ring[t] + ring[(t + 1) % n]) * 0.5,
                2 => ring[k] = P2::new(x as f64, y as f64),
                _ => {
                    // A spike out to (x, y) and back to a point on the way (or the start).
                    let back = if t % 2 == 0 { ring[k] } else { (ring[k] + P2::new(x as f64, y as f64)) * 0.5 };
                    ring.splice(k + 1..k + 1, [P2::new(x as f64, y as f64), back]);
                }
            }
            agree(&ring);
        }

        // General position: random real coordinates.
        #[test]
        fn sweep_agrees_on_random_rings(v in prop::collection::vec((0.0..10.0f64, 0.0..10.0f64), 3..14)) {
            agree(&pts(&v));
        }

        // Combs with teeth of random heights, some bent onto a neighbour.
        #[test]
        fn sweep_agrees_on_combs(heights in prop::collection::vec(1..6i32, 1..12), bend in 0usize..100, by in -2..3i32) {
            let mut ring = vec![P2::new(0.0, 0.0)];
            for (t, &h) in heights.iter().enumerate() {
                let x = 2.0 * t as f64;
                ring.extend([P2::new(x, 1.0), P2::new(x, h as f64 + 1.0), P2::new(x + 1.0, h as f64 + 1.0), P2::new(x + 1.0, 1.0)]);
            }
            let m = 2.0 * heights.len() as f64;
            ring.extend([P2::new(m, 1.0), P2::new(m, 0.0)]);
            let k = 1 + bend % (ring.len() - 1);
            ring[k].x += by as f64;
            agree(&ring);
        }
    }

    #[test]
    fn degenerate_cases() {
        // Simple: a square with a vertex in the middle of its bottom edge (collinear vertices).
        assert!(agree(&pts(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)])));
        // A vertex touching the opposite edge from inside.
        assert!(!agree(&pts(&[(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (2.0, 0.0), (0.0, 4.0)])));
        // Repeated non-consecutive vertex (two triangles touching at a corner).
        assert!(!agree(&pts(&[(0.0, 0.0), (2.0, 0.0), (1.0, 1.0), (2.0, 2.0), (0.0, 2.0), (1.0, 1.0)])));
        // Fold-back: a spike going back along itself.
        assert!(!agree(&pts(&[(0.0, 0.0), (2.0, 0.0), (4.0, 0.0), (3.0, 0.0), (1.0, 2.0)])));
        // Collinear overlap of two non-adjacent vertical edges.
        assert!(!agree(&pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 3.0), (2.0, 3.0), (2.0, 0.0), (3.0, 0.0), (3.0, 4.0), (1.0, 4.0), (1.0, 2.0), (0.0, 2.0)])));
        // Vertical edges sharing an x but not touching.
        assert!(agree(&pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (2.0, 1.0), (2.0, 3.0), (1.0, 3.0), (1.0, 4.0), (0.0, 4.0)])));
        // A vertex 1e-17 inside an edge's line: f64 arithmetic would call it collinear.
        let tiny = pts(&[(0.0, 0.0), (3.0, 0.1), (3.0, 1.0), (1.5, 0.05 + 1e-16), (0.0, 1.0)]);
        agree(&tiny);
    }

    #[test]
    fn huge_and_tiny_coordinates_do_not_panic() {
        let huge = pts(&[(0.0, 1e300), (1e9, 0.0), (0.0, 0.0)]);
        let _ = simple_polygon_fault(&huge);
        let _ = simple_polygon_fault_brute(&huge);
        let p = |x: f64, y: f64| P2::new(x, y);
        assert_eq!(orient_exact(p(0.0, 0.0), p(1e300, 1e300), p(1.7e308, 1.7e308)), Ordering::Equal);
        assert_eq!(orient_exact(p(0.0, 0.0), p(1e300, 0.0), p(0.0, 1e300)), Ordering::Greater);
        assert_eq!(orient_exact(p(0.0, 0.0), p(1e-300, 0.0), p(0.0, -1e-300)), Ordering::Less);
        assert_eq!(orient_exact(p(0.0, 0.0), p(f64::MAX, 0.0), p(f64::MAX, f64::MAX)), Ordering::Greater);
        let sq = pts(&[(0.0, 0.0), (1e300, 0.0), (1e300, 1e300), (0.0, 1e300)]);
        assert!(simple_polygon_fault(&sq).is_none() || simple_polygon_fault(&sq).unwrap().contains("area"));
    }

    #[test]
    fn exact_orientation_beats_rounding() {
        // Points on the line y = x through non-representable decimals.
        let a = P2::new(0.1, 0.1);
        let b = P2::new(0.7, 0.7);
        for k in 0..100 {
            let t = k as f64 * 0.013;
            assert_eq!(orient_exact(a, b, P2::new(t, t)), Ordering::Equal);
        }
        // A point whose offset from the line is below f64 resolution of the naive formula.
        let c = P2::new(0.5, 0.5f64.next_up());
        assert_eq!(orient_exact(a, b, c), Ordering::Greater);
        let c = P2::new(0.5, 0.5f64.next_down());
        assert_eq!(orient_exact(a, b, c), Ordering::Less);
    }

    /// Big rings: a star with long spikes, a comb with many teeth, a circle. Simple, and
    /// refused after one vertex is moved onto another edge.
    #[test]
    fn big_rings() {
        let n = 20_000;
        let star: Vec<P2> = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                let r = if k % 2 == 0 { 1000.0 } else { 20.0 };
                P2::new(1024.0 + r * a.cos(), 1024.0 + r * a.sin())
            })
            .collect();
        assert_eq!(simple_polygon_fault(&star), None);
        let mut comb = vec![P2::new(0.0, 0.0)];
        for t in 0..n / 4 {
            let x = t as f64;
            let h = 5.0 + (t * 7919 % 1000) as f64;
            comb.extend([P2::new(x, 1.0), P2::new(x, h), P2::new(x + 0.5, h), P2::new(x + 0.5, 1.0)]);
        }
        comb.extend([P2::new((n / 4) as f64, 1.0), P2::new((n / 4) as f64, 0.0)]);
        assert_eq!(simple_polygon_fault(&comb), None);
        let circle: Vec<P2> = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                P2::new(1024.0 + 1000.0 * a.cos(), 1024.0 + 1000.0 * a.sin())
            })
            .collect();
        assert_eq!(simple_polygon_fault(&circle), None);
        // A tooth's top corner moved onto the next tooth's left side.
        let mut bent = comb.clone();
        let k = 4 * 100 + 3; // tooth 100, top right corner
        bent[k] = P2::new(101.0, bent[k].y.min(bent[k + 4].y) - 1.0);
        assert!(simple_polygon_fault(&bent).is_some());
        // A spike of the star crossing its neighbour.
        let mut crossed = star.clone();
        crossed[1000] = crossed[1004];
        crossed[1000].y += 0.5;
        assert!(simple_polygon_fault(&crossed).is_some());
    }
}
