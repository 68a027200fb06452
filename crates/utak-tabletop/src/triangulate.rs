//! Cutting polygons into triangles (the thesis's hand decomposition into convex parts).

use crate::geom::{signed_area2, P2};
use crate::simple::{lex, orient_exact, Key};
use std::cell::Cell;
use std::cmp::Ordering;
use std::collections::BTreeSet;

/// Regions with more vertices than this are triangulated by [`monotone`], smaller ones by
/// ear clipping.
const EARCUT_MAX: usize = 512;

/// Triangles of the region bounded by `outer` with optional `holes`, as vertex triples in
/// counter-clockwise order; triangles of zero area are dropped (they have no interior).
///
/// ```
/// use utak_tabletop::{geom::P2, triangulate::triangles};
/// let l = [P2::new(0.0, 0.0), P2::new(2.0, 0.0), P2::new(2.0, 1.0), P2::new(1.0, 1.0),
///          P2::new(1.0, 2.0), P2::new(0.0, 2.0)];
/// let tris = triangles(&l, &[]);
/// let area: f64 = tris.iter().map(|t| utak_tabletop::geom::signed_area2(t) / 2.0).sum();
/// assert!((area - 3.0).abs() < 1e-12);
/// ```
pub fn triangles(outer: &[P2], holes: &[&[P2]]) -> Vec<[P2; 3]> {
    let (pts, idx) = triangulate(outer, holes);
    idx.iter().map(|t| [pts[t[0]], pts[t[1]], pts[t[2]]]).collect()
}

/// Triangles of a simple polygon as counter-clockwise index triples into `ring`, zero-area
/// triangles dropped. The indices survive any rigid motion of the polygon.
pub fn triangle_indices(ring: &[P2]) -> Vec<[usize; 3]> {
    triangulate(ring, &[]).1
}

fn triangulate(outer: &[P2], holes: &[&[P2]]) -> (Vec<P2>, Vec<[usize; 3]>) {
    let mut flat: Vec<f64> = Vec::new();
    let mut pts: Vec<P2> = Vec::new();
    let mut hole_idx = Vec::new();
    for (k, ring) in std::iter::once(outer).chain(holes.iter().copied()).enumerate() {
        if k > 0 {
            hole_idx.push(pts.len());
        }
        for &p in ring {
            flat.push(p.x);
            flat.push(p.y);
            pts.push(p);
        }
    }
    // Ear clipping (earcut) for the small shapes of ordinary worlds; it can take quadratic
    // time on large concave ones (a comb of 10^5 vertices: half a minute), so large regions
    // go through a monotone decomposition instead, O(n log n).
    let rings: Vec<&[P2]> = std::iter::once(outer).chain(holes.iter().copied()).collect();
    let idx = if pts.len() > EARCUT_MAX {
        monotone(&rings).map(|t| t.concat()).unwrap_or_else(|| earcutr::earcut(&flat, &hole_idx, 2).unwrap_or_default())
    } else {
        earcutr::earcut(&flat, &hole_idx, 2).unwrap_or_default()
    };
    let mut out = Vec::with_capacity(idx.len() / 3);
    for t in idx.chunks_exact(3) {
        let mut tri = [t[0], t[1], t[2]];
        let a = signed_area2(&[pts[t[0]], pts[t[1]], pts[t[2]]]);
        if a.abs() <= 1e-14 {
            continue;
        }
        if a < 0.0 {
            tri.swap(1, 2);
        }
        out.push(tri);
    }
    (pts, out)
}

/// How a vertex meets the sweep (left to right, lexicographic order), the region's interior
/// on the left of every directed edge.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Both neighbours later, convex: a piece of the region starts.
    Start,
    /// Both neighbours later, reflex: the region splits around it.
    Split,
    /// Both neighbours earlier, convex.
    End,
    /// Both neighbours earlier, reflex: two pieces merge.
    Merge,
    /// One neighbour earlier, one later.
    Regular,
}

/// Triangles of the region bounded by `rings` (the first the outer boundary, the others
/// holes; any orientation; simple and pairwise disjoint) as index triples into the rings'
/// vertices in order, in `O(n log n)`: the region is cut into x-monotone pieces by the
/// sweep of de Berg et al. (Computational Geometry, ch. 3; sweeping left to right in
/// lexicographic order, so vertical edges and equal `x` need no special case), and each
/// piece is triangulated with a stack. Orientation tests are exact. `None` when the input
/// turns out not to be such a region (the caller then falls back on ear clipping).
/// Triangles may be degenerate (zero area) where vertices are collinear.
// The keys' cell only records a fault a comparison found; it plays no part in the order.
#[allow(clippy::mutable_key_type)]
pub(crate) fn monotone(rings: &[&[P2]]) -> Option<Vec<[usize; 3]>> {
    let mut pts: Vec<P2> = Vec::new();
    let (mut next, mut prev) = (Vec::new(), Vec::new());
    for (r, ring) in rings.iter().enumerate() {
        let (base, m) = (pts.len(), ring.len());
        if m < 3 {
            return None;
        }
        // Interior on the left: the outer ring counter-clockwise, holes clockwise.
        let flip = (signed_area2(ring) > 0.0) != (r == 0);
        for k in 0..m {
            let (nx, pv) = (base + (k + 1) % m, base + (k + m - 1) % m);
            next.push(if flip { pv } else { nx });
            prev.push(if flip { nx } else { pv });
        }
        pts.extend_from_slice(ring);
    }
    let n = pts.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_unstable_by(|&a, &b| lex(pts[a], pts[b]));
    if order.windows(2).any(|w| pts[w[0]] == pts[w[1]]) {
        return None;
    }
    let later = |a: usize, v: usize| lex(pts[a], pts[v]) == Ordering::Greater;
    let kind: Vec<Kind> = (0..n)
        .map(|v| {
            let (p, q) = (prev[v], next[v]);
            let convex = orient_exact(pts[p], pts[v], pts[q]) == Ordering::Greater;
            match (later(p, v), later(q, v)) {
                (true, true) if convex => Kind::Start,
                (true, true) => Kind::Split,
                (false, false) if convex => Kind::End,
                (false, false) => Kind::Merge,
                _ => Kind::Regular,
            }
        })
        .collect();
    // The sweep: edges `e = (e -> next[e])` running left to right (the region above them).
    let hit = Cell::new(None);
    let key = |e: usize| Key { l: pts[e], r: pts[next[e]], edge: e, hit: &hit };
    let query = |v: usize| Key { l: pts[v], r: pts[v], edge: usize::MAX, hit: &hit };
    let mut set: BTreeSet<Key<'_>> = BTreeSet::new();
    let mut helper = vec![usize::MAX; n];
    let mut diagonals: Vec<(usize, usize)> = Vec::new();
    for &v in &order {
        let (p, q) = (prev[v], next[v]);
        // The edge directly below v.
        let below = |set: &BTreeSet<Key<'_>>| set.range(..query(v)).next_back().map(|k| k.edge);
        // The edge e ends at v.
        macro_rules! end_edge {
            ($e:expr) => {{
                let e = $e;
                if kind[helper[e]] == Kind::Merge {
                    diagonals.push((v, helper[e]));
                }
                set.remove(&key(e));
            }};
        }
        match kind[v] {
            Kind::Start => {
                set.insert(key(v));
                helper[v] = v;
            }
            Kind::End => end_edge!(p),
            Kind::Split => {
                let ej = below(&set)?;
                diagonals.push((v, helper[ej]));
                helper[ej] = v;
                set.insert(key(v));
                helper[v] = v;
            }
            Kind::Merge => {
                end_edge!(p);
                let ej = below(&set)?;
                if kind[helper[ej]] == Kind::Merge {
                    diagonals.push((v, helper[ej]));
                }
                helper[ej] = v;
            }
            Kind::Regular if later(q, v) => {
                // The boundary runs on to the right, the region above it.
                end_edge!(p);
                set.insert(key(v));
                helper[v] = v;
            }
            Kind::Regular => {
                let ej = below(&set)?;
                if kind[helper[ej]] == Kind::Merge {
                    diagonals.push((v, helper[ej]));
                }
                helper[ej] = v;
            }
        }
        if hit.get().is_some() {
            return None;
        }
    }
    // The pieces: faces of the boundary and the diagonals, walked with the region on the left.
    let mut nb: Vec<Vec<usize>> = (0..n).map(|v| vec![next[v], prev[v]]).collect();
    diagonals.sort_unstable_by_key(|&(a, b)| (a.min(b), a.max(b)));
    diagonals.dedup_by_key(|&mut (a, b)| (a.min(b), a.max(b)));
    for &(a, b) in &diagonals {
        nb[a].push(b);
        nb[b].push(a);
    }
    for (v, list) in nb.iter_mut().enumerate() {
        if list.len() > 2 {
            let c = pts[v];
            let upper = |w: P2| w.y > c.y || (w.y == c.y && w.x > c.x);
            // Counter-clockwise around v, from the direction east.
            list.sort_by(|&a, &b| {
                let (pa, pb) = (pts[a], pts[b]);
                upper(pb).cmp(&upper(pa)).then_with(|| orient_exact(c, pb, pa))
            });
        }
    }
    let mut seen: Vec<Vec<bool>> = nb.iter().map(|l| vec![false; l.len()]).collect();
    let mut out = Vec::with_capacity(n + 2 * rings.len());
    let mut face = Vec::new();
    for u0 in 0..n {
        for t0 in 0..nb[u0].len() {
            let w0 = nb[u0][t0];
            // Only half-edges with the region on their left: boundary edges forward, diagonals.
            if seen[u0][t0] || w0 == prev[u0] {
                continue;
            }
            face.clear();
            let (mut u, mut t) = (u0, t0);
            while !seen[u][t] {
                seen[u][t] = true;
                face.push(u);
                let w = nb[u][t];
                let s = nb[w].iter().position(|&x| x == u)?;
                let len = nb[w].len();
                (u, t) = (w, (s + len - 1) % len);
                if face.len() > n {
                    return None;
                }
            }
            if (u, t) != (u0, t0) {
                return None;
            }
            triangulate_monotone(&pts, &face, &mut out)?;
        }
    }
    Some(out)
}

/// Triangulate an x-monotone polygon (vertex indices, counter-clockwise) with the stack
/// algorithm; `None` when it is not monotone.
fn triangulate_monotone(pts: &[P2], face: &[usize], out: &mut Vec<[usize; 3]>) -> Option<()> {
    let k = face.len();
    if k < 3 {
        return None;
    }
    if k == 3 {
        out.push([face[0], face[1], face[2]]);
        return Some(());
    }
    let cmp = |a: usize, b: usize| lex(pts[a], pts[b]);
    let lo = (0..k).min_by(|&a, &b| cmp(face[a], face[b]))?;
    let hi = (0..k).max_by(|&a, &b| cmp(face[a], face[b]))?;
    // Lower chain: from the leftmost vertex forward to the rightmost (region above it);
    // upper chain: from the rightmost forward back to the leftmost.
    let lower: Vec<usize> = (0..k).map(|i| face[(lo + i) % k]).take((hi + k - lo) % k + 1).collect();
    let mut upper: Vec<usize> = (0..k).map(|i| face[(hi + i) % k]).take((lo + k - hi) % k + 1).collect();
    upper.reverse();
    let increasing = |c: &[usize]| c.windows(2).all(|w| cmp(w[0], w[1]) == Ordering::Less);
    if !increasing(&lower) || !increasing(&upper) {
        return None;
    }
    // Merge the chains (without their shared ends' duplicates); true = upper chain.
    let mut u: Vec<(usize, bool)> = Vec::with_capacity(k);
    let (mut i, mut j) = (0, 1);
    while i < lower.len() || j + 1 < upper.len() {
        if j + 1 >= upper.len() || (i < lower.len() && cmp(lower[i], upper[j]) == Ordering::Less) {
            u.push((lower[i], false));
            i += 1;
        } else {
            u.push((upper[j], true));
            j += 1;
        }
    }
    if u.len() != k {
        return None;
    }
    let mut stack: Vec<(usize, bool)> = vec![u[0], u[1]];
    for &(v, side) in &u[2..k - 1] {
        let &(_, top_side) = stack.last()?;
        if side != top_side {
            for w in stack.windows(2) {
                out.push([v, w[0].0, w[1].0]);
            }
            let last = *stack.last()?;
            stack.clear();
            stack.push(last);
            stack.push((v, side));
        } else {
            let mut last = stack.pop()?;
            while let Some(&top) = stack.last() {
                let o = orient_exact(pts[top.0], pts[last.0], pts[v]);
                let inside = if side { o == Ordering::Less } else { o == Ordering::Greater };
                if !inside {
                    break;
                }
                out.push([v, last.0, top.0]);
                last = stack.pop()?;
            }
            stack.push(last);
            stack.push((v, side));
        }
    }
    let v = u[k - 1].0;
    for w in stack.windows(2) {
        out.push([v, w[0].0, w[1].0]);
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The triangles cover the region exactly: their areas add up to its area, each lies
    /// inside it, and (for small inputs) no two overlap.
    fn check(rings: &[&[P2]], tris: &[[usize; 3]]) {
        let pts: Vec<P2> = rings.iter().flat_map(|r| r.iter().copied()).collect();
        let region = signed_area2(rings[0]).abs() - rings[1..].iter().map(|r| signed_area2(r).abs()).sum::<f64>();
        let live: Vec<[P2; 3]> = tris
            .iter()
            .map(|t| [pts[t[0]], pts[t[1]], pts[t[2]]])
            .filter(|t| orient_exact(t[0], t[1], t[2]) != Ordering::Equal)
            .collect();
        let sum: f64 = live.iter().map(|t| signed_area2(t).abs()).sum();
        assert!((sum - region).abs() <= 1e-9 * region.max(1.0), "areas {sum} != {region}");
        let inside = |p: P2| {
            crate::geom::point_in_ring(rings[0], p) && rings[1..].iter().all(|h| !crate::geom::point_in_ring(h, p))
        };
        // Every triangle of small inputs, a sample of large ones (the test is O(n) each).
        let step = (live.len() / 300).max(1);
        for t in live.iter().step_by(step) {
            let c = (t[0] + t[1] + t[2]) * (1.0 / 3.0);
            assert!(inside(c), "triangle {t:?} outside the region");
        }
        if live.len() <= 80 {
            for (a, ta) in live.iter().enumerate() {
                for tb in &live[a + 1..] {
                    assert!(!crate::contact::overlap(ta, tb), "triangles {ta:?} and {tb:?} overlap");
                }
            }
        }
    }

    fn star(c: P2, spec: &[(f64, f64)], snap: f64) -> Vec<P2> {
        let mut s = spec.to_vec();
        s.sort_by(|a, b| a.0.total_cmp(&b.0));
        s.iter()
            .map(|&(a, r)| {
                let p = c + P2::new(a.cos(), a.sin()) * r;
                if snap > 0.0 { P2::new((p.x * snap).round() / snap, (p.y * snap).round() / snap) } else { p }
            })
            .collect()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(1500))]

        // Star-shaped polygons, on a coarse grid (collinear vertices, vertical and
        // horizontal edges, equal x everywhere) or not, in either orientation.
        #[test]
        fn monotone_triangulates_simple_polygons(
            spec in prop::collection::vec((0.0..6.3f64, 0.5..9.0f64), 3..30), snap in 0..3u8, cw in any::<bool>(),
        ) {
            let mut ring = star(P2::new(10.0, 10.0), &spec, [0.0, 1.0, 2.0][snap as usize]);
            if cw {
                ring.reverse();
            }
            prop_assume!(crate::simple::simple_polygon_fault(&ring).is_none());
            let tris = monotone(&[&ring[..]]).expect("a simple polygon");
            check(&[&ring[..]], &tris);
        }

        // A frame with a hole (as the verge's outside is cut), and combs.
        #[test]
        fn monotone_triangulates_frames_and_combs(
            spec in prop::collection::vec((0.0..6.3f64, 1.0..7.0f64), 3..20), snap in 0..2u8,
            teeth in prop::collection::vec(1..6i32, 1..10),
        ) {
            let hole = star(P2::new(10.0, 10.0), &spec, [0.0, 1.0][snap as usize]);
            prop_assume!(crate::simple::simple_polygon_fault(&hole).is_none());
            let frame = [P2::new(0.0, 0.0), P2::new(20.0, 0.0), P2::new(20.0, 20.0), P2::new(0.0, 20.0)];
            let tris = monotone(&[&frame[..], &hole[..]]).expect("a frame");
            check(&[&frame[..], &hole[..]], &tris);
            let mut comb = vec![P2::new(0.0, 0.0)];
            for (t, &h) in teeth.iter().enumerate() {
                let x = 2.0 * t as f64;
                comb.extend([P2::new(x, 1.0), P2::new(x, h as f64 + 1.0), P2::new(x + 1.0, h as f64 + 1.0), P2::new(x + 1.0, 1.0)]);
            }
            let m = 2.0 * teeth.len() as f64;
            comb.extend([P2::new(m, 1.0), P2::new(m, 0.0)]);
            let tris = monotone(&[&comb[..]]).expect("a comb");
            check(&[&comb[..]], &tris);
            // Turned a quarter: teeth along y, vertical sweep ties everywhere.
            let turned: Vec<P2> = comb.iter().map(|p| P2::new(-p.y, p.x)).collect();
            let tris = monotone(&[&turned[..]]).expect("a turned comb");
            check(&[&turned[..]], &tris);
        }
    }

    #[test]
    fn large_polygons_take_the_monotone_way() {
        let n = 100_000;
        let star: Vec<P2> = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                let r = if k % 2 == 0 { 1000.0 } else { 20.0 };
                P2::new(1024.0 + r * a.cos(), 1024.0 + r * a.sin())
            })
            .collect();
        let mut comb = vec![P2::new(0.0, 0.0)];
        for t in 0..n / 4 {
            let x = t as f64;
            comb.extend([P2::new(x, 1.0), P2::new(x, 5.0 + (t * 7919 % 1000) as f64), P2::new(x + 0.5, 5.0 + (t * 7919 % 1000) as f64), P2::new(x + 0.5, 1.0)]);
        }
        comb.extend([P2::new((n / 4) as f64, 1.0), P2::new((n / 4) as f64, 0.0)]);
        for ring in [star, comb] {
            let tris = triangle_indices(&ring);
            assert_eq!(tris.len(), ring.len() - 2);
            check(&[&ring[..]], &tris);
        }
    }
}
