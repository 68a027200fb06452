//! The exact Euclidean shortest path among polygons (V.1, Shakey's visibility graph): the
//! oracle that skeletal routes are measured against.
//!
//! The shortest path bends only at obstacle vertices whose material wedge is convex (less
//! than a half-turn), so the graph joins the start, the goal and those vertices wherever the
//! segment between them avoids every material's interior; Dijkstra finds the shortest way.

use crate::cartesian::Obstacles;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use utak_tabletop::geom::{orient, P2};

/// The shortest path from `s` to `g` avoiding the obstacles' interiors, with its length.
///
/// ```
/// use utak_shape::{cartesian::{Obstacles, Ring}, visibility::shortest_path, P2};
/// let sq = Ring::new(vec![P2::new(2.0, 1.0), P2::new(4.0, 1.0), P2::new(4.0, 5.0), P2::new(2.0, 5.0)], false, 1);
/// let (path, len) = shortest_path(&Obstacles::new(vec![sq]), P2::new(0.0, 4.0), P2::new(6.0, 4.0)).unwrap();
/// assert_eq!(path, vec![P2::new(0.0, 4.0), P2::new(2.0, 5.0), P2::new(4.0, 5.0), P2::new(6.0, 4.0)]);
/// assert!((len - (2.0 * 5f64.sqrt() + 2.0)).abs() < 1e-12);
/// ```
pub fn shortest_path(obs: &Obstacles, s: P2, g: P2) -> Option<(Vec<P2>, f64)> {
    if obs.in_material(s) || obs.in_material(g) {
        return None;
    }
    let mut nodes = vec![s, g];
    for r in &obs.rings {
        let n = r.pts.len();
        for k in 0..n {
            let (p, v, q) = (r.pts[(k + n - 1) % n], r.pts[k], r.pts[(k + 1) % n]);
            // Counter-clockwise ring: a left turn at v is convex for inside material.
            let left = orient(p, v, q) > 0.0;
            if left != r.outside {
                nodes.push(v);
            }
        }
    }
    let n = nodes.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut prev = vec![usize::MAX; n];
    let mut done = vec![false; n];
    let mut heap = BinaryHeap::new();
    dist[0] = 0.0;
    heap.push(Reverse((0f64.to_bits(), 0usize)));
    while let Some(Reverse((_, u))) = heap.pop() {
        if done[u] {
            continue;
        }
        done[u] = true;
        if u == 1 {
            break;
        }
        for v in 1..n {
            if done[v] {
                continue;
            }
            let nd = dist[u] + (nodes[v] - nodes[u]).norm();
            if nd < dist[v] && obs.segment_free(nodes[u], nodes[v]) {
                dist[v] = nd;
                prev[v] = u;
                heap.push(Reverse((nd.to_bits(), v)));
            }
        }
    }
    if !done[1] {
        return None;
    }
    let mut path = vec![g];
    let mut u = 1;
    while u != 0 {
        u = prev[u];
        path.push(nodes[u]);
    }
    path.reverse();
    Some((path, dist[1]))
}
