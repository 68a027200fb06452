//! The pathgraph (V.3): junctions and ends of the skeletal graph as vertices, the chains of
//! ridge points between them as edges.
//!
//! A vertex is a skeletal-graph vertex of degree other than two; a cycle without any such
//! vertex gets its lowest-numbered vertex as the one pathgraph vertex on it. Each edge
//! records its chain, its length, and the objects whose contact points lie on its left and
//! on its right (with `y` pointing the way rows increase and `x` the way columns do, left is
//! the side where the cross product of the chain's direction and the contact is positive).
use crate::contact::Contacts;
use crate::graph::SkeletalGraph;
use crate::grid::Grid;

/// The pathgraph of a skeletal graph.
///
/// ```
/// use utak_skeleton::{Skeleton, Options};
/// let mut img = vec![0; 49];
/// img[24] = 1; // one obstacle cell in the middle of a 7x7 room
/// let sk = Skeleton::compute_labels(&img, 7, 7, Options::default()).unwrap();
/// let pg = &sk.pathgraph();
/// assert_eq!(pg.edges.len() + 1 - pg.vertices.len(), 1); // one independent cycle
/// ```
#[derive(Clone, Debug, Default)]
pub struct PathGraph {
    /// Skeletal-graph vertex of each pathgraph vertex.
    pub vertices: Vec<u32>,
    /// Pathgraph edges as pairs of pathgraph vertices.
    pub edges: Vec<[u32; 2]>,
    /// Length of each edge (sum of its crests' lengths).
    pub length: Vec<f64>,
    /// CSR offsets into `chain`, one range per edge.
    pub chain_start: Vec<u32>,
    /// Skeletal-graph vertices along each edge, both ends included.
    pub chain: Vec<u32>,
    /// CSR offsets into `left`, one range per edge.
    pub left_start: Vec<u32>,
    /// Object labels on the left of each edge, sorted.
    pub left: Vec<i32>,
    /// CSR offsets into `right`.
    pub right_start: Vec<u32>,
    /// Object labels on the right of each edge, sorted.
    pub right: Vec<i32>,
}

/// Adjacency lists of a skeletal graph in CSR form: `(start, (neighbour, edge))`.
pub(crate) fn adjacency(gr: &SkeletalGraph) -> (Vec<u32>, Vec<(u32, u32)>) {
    let n = gr.len();
    let mut start = vec![0u32; n + 1];
    for e in &gr.edges {
        start[e[0] as usize + 1] += 1;
        start[e[1] as usize + 1] += 1;
    }
    crate::csr::offsets_from_counts(&mut start);
    let mut fill = start.clone();
    let mut adj = vec![(0u32, 0u32); start[n] as usize];
    for (k, e) in gr.edges.iter().enumerate() {
        adj[fill[e[0] as usize] as usize] = (e[1], k as u32);
        fill[e[0] as usize] += 1;
        adj[fill[e[1] as usize] as usize] = (e[0], k as u32);
        fill[e[1] as usize] += 1;
    }
    (start, adj)
}

impl PathGraph {
    /// Build the pathgraph of `gr` (whose points index a half-grid of width `half_w`).
    pub fn build(gr: &SkeletalGraph, half_w: usize, g: &Grid, c: &Contacts) -> PathGraph {
        PathGraph::build_with(gr, half_w, g, c, true)
    }

    /// The pathgraph's vertices, edges, lengths and chains without the objects on either
    /// side (every `left_of` and `right_of` empty): what pruning needs between its rounds,
    /// at a fraction of the cost on a large raw graph.
    pub(crate) fn chains_only(gr: &SkeletalGraph, half_w: usize, g: &Grid, c: &Contacts) -> PathGraph {
        PathGraph::build_with(gr, half_w, g, c, false)
    }

    fn build_with(gr: &SkeletalGraph, half_w: usize, g: &Grid, c: &Contacts, with_sides: bool) -> PathGraph {
        let n = gr.len();
        let (start, adj) = adjacency(gr);
        let deg = |v: usize| start[v + 1] - start[v];
        let mut pv = vec![u32::MAX; n];
        let mut pg = PathGraph::default();
        for (v, slot) in pv.iter_mut().enumerate() {
            if deg(v) != 2 {
                *slot = pg.vertices.len() as u32;
                pg.vertices.push(v as u32);
            }
        }
        let mut used = vec![false; gr.edges.len()];
        pg.chain_start.push(0);
        pg.left_start.push(0);
        pg.right_start.push(0);
        let mut chain = Vec::new();
        let walk = |v0: usize, pv: &mut Vec<u32>, pg: &mut PathGraph, used: &mut Vec<bool>, chain: &mut Vec<u32>| {
            for a in start[v0]..start[v0 + 1] {
                let (mut next, mut e) = adj[a as usize];
                if used[e as usize] {
                    continue;
                }
                chain.clear();
                chain.push(v0 as u32);
                let mut len = 0.0;
                loop {
                    used[e as usize] = true;
                    len += gr.length[e as usize];
                    chain.push(next);
                    if pv[next as usize] != u32::MAX {
                        break;
                    }
                    let s = start[next as usize] as usize;
                    let (n0, e0) = adj[s];
                    let (n1, e1) = adj[s + 1];
                    if !used[e0 as usize] {
                        next = n0;
                        e = e0;
                    } else {
                        next = n1;
                        e = e1;
                    }
                    if used[e as usize] {
                        break;
                    }
                }
                let (a, b) = (pv[v0], pv[*chain.last().unwrap() as usize]);
                pg.edges.push([a, b]);
                pg.length.push(len);
                pg.chain.extend_from_slice(chain);
                pg.chain_start.push(pg.chain.len() as u32);
                if with_sides {
                    let (l, r) = sides(gr, chain, half_w, g, c);
                    pg.left.extend(l);
                    pg.right.extend(r);
                }
                pg.left_start.push(pg.left.len() as u32);
                pg.right_start.push(pg.right.len() as u32);
            }
        };
        for v in 0..n {
            if pv[v] != u32::MAX {
                walk(v, &mut pv, &mut pg, &mut used, &mut chain);
            }
        }
        for v in 0..n {
            let has_unused = (start[v]..start[v + 1]).any(|a| !used[adj[a as usize].1 as usize]);
            if has_unused {
                pv[v] = pg.vertices.len() as u32;
                pg.vertices.push(v as u32);
                walk(v, &mut pv, &mut pg, &mut used, &mut chain);
            }
        }
        pg
    }

    /// The skeletal-graph vertices along edge `k`.
    pub fn chain_of(&self, k: usize) -> &[u32] {
        &self.chain[self.chain_start[k] as usize..self.chain_start[k + 1] as usize]
    }

    /// Objects on the left of edge `k`.
    pub fn left_of(&self, k: usize) -> &[i32] {
        &self.left[self.left_start[k] as usize..self.left_start[k + 1] as usize]
    }

    /// Objects on the right of edge `k`.
    pub fn right_of(&self, k: usize) -> &[i32] {
        &self.right[self.right_start[k] as usize..self.right_start[k + 1] as usize]
    }

    /// Inter-object edges (V.2.7): those with objects on both sides and none in common.
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options};
    /// // Two objects side by side in a room; the passage between them is inter-object.
    /// let mut img = vec![0; 11 * 7];
    /// img[3 * 11 + 3] = 1;
    /// img[3 * 11 + 7] = 2;
    /// let sk = Skeleton::compute_labels(&img, 11, 7, Options::default()).unwrap();
    /// assert!(!sk.pathgraph().inter_object_edges().is_empty());
    /// ```
    pub fn inter_object_edges(&self) -> Vec<u32> {
        (0..self.edges.len())
            .filter(|&k| {
                let (l, r) = (self.left_of(k), self.right_of(k));
                !l.is_empty() && !r.is_empty() && !l.iter().any(|x| r.binary_search(x).is_ok())
            })
            .map(|k| k as u32)
            .collect()
    }
}

/// Object labels of contacts left and right of a chain, sampled at its interior vertices (at
/// both ends for a single crest).
fn sides(gr: &SkeletalGraph, chain: &[u32], half_w: usize, g: &Grid, c: &Contacts) -> (Vec<i32>, Vec<i32>) {
    let mut left = Vec::new();
    let mut right = Vec::new();
    // Neighbouring contacts mostly belong to the same object: skip a label equal to the
    // last one pushed, and sort out the rest at the end.
    let push = |v: &mut Vec<i32>, lab: i32| {
        if v.last() != Some(&lab) {
            v.push(lab);
        }
    };
    let k = chain.len();
    let range = if k > 2 { 1..k - 1 } else { 0..k };
    for i in range {
        let v = chain[i] as usize;
        let a = gr.pos[chain[i.saturating_sub(1)] as usize];
        let b = gr.pos[chain[(i + 1).min(k - 1)] as usize];
        let d = [b[0] - a[0], b[1] - a[1]];
        let p = gr.pos[v];
        gr.for_each_contact(v, half_w, g, c, |q| {
            let (qx, qy) = g.coords(q as usize);
            let cr = d[0] * (qy as f64 - p[1]) - d[1] * (qx as f64 - p[0]);
            let lab = g.labels[q as usize];
            if cr > 0.0 {
                push(&mut left, lab);
            } else if cr < 0.0 {
                push(&mut right, lab);
            }
        });
    }
    left.sort_unstable();
    left.dedup();
    right.sort_unstable();
    right.dedup();
    (left, right)
}
