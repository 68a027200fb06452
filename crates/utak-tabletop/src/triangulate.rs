//! Cutting polygons into triangles (the thesis's hand decomposition into convex parts).

use crate::geom::{signed_area2, P2};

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
    let idx = earcutr::earcut(&flat, &hole_idx, 2).unwrap_or_default();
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
