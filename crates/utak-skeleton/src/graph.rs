//! The skeletal graph (V.2.5): ridge points, junction cells and junction sets as vertices,
//! crests as edges.
use crate::contact::Contacts;
use crate::grid::Grid;
use crate::junction::junction_sets;
use crate::ridge::{HalfGrid, ANCHOR, IN};
use crate::skel1::Heights;

/// A ridge cell: a network cell of the skeleton.
pub const RIDGE_CELL: u8 = 0;
/// A constructed ridge point between two HV-adjacent cells (SKEL-3).
pub const RIDGE_POINT: u8 = 1;
/// A point kept only to preserve the topology of the free region.
pub const CONNECTOR: u8 = 2;
/// A junction set: a group of ridge points filling whole csquares.
pub const JUNCTION_SET: u8 = 3;

/// The skeletal graph. Vertex `v` stands for the half-grid points
/// `points[point_start[v]..point_start[v + 1]]`.
///
/// ```
/// use utak_skeleton::{Skeleton, Options};
/// let sk = Skeleton::compute_labels(&[0; 15], 5, 3, Options::default()).unwrap();
/// let g = &sk.graph;
/// assert_eq!(g.edges.len() + 1, g.pos.len()); // a tree: the free region has no hole
/// ```
#[derive(Clone, Debug, Default)]
pub struct SkeletalGraph {
    /// Position `(x, y)` of each vertex (cell centres at integers).
    pub pos: Vec<[f64; 2]>,
    /// Quench value (height) at each vertex.
    pub quench: Vec<f64>,
    /// Kind of each vertex ([`RIDGE_CELL`], [`RIDGE_POINT`], [`CONNECTOR`], [`JUNCTION_SET`]).
    pub kind: Vec<u8>,
    /// CSR offsets into `points`.
    pub point_start: Vec<u32>,
    /// Half-grid points of the vertices.
    pub points: Vec<u32>,
    /// Crests: pairs of vertices.
    pub edges: Vec<[u32; 2]>,
    /// Euclidean length of each crest.
    pub length: Vec<f64>,
}

impl SkeletalGraph {
    /// Build from a thinned half-grid.
    pub fn from_half_grid(hg: &HalfGrid, g: &Grid, h: &Heights) -> SkeletalGraph {
        let set = hg.points_in();
        let group = junction_sets(&set, hg.w);
        // Vertex of each point: a junction set's first point comes before its other points
        // (the group's representative is its lowest index), so numbering in order of the
        // points numbers the vertices in order of their first points.
        let mut node_of = vec![u32::MAX; set.len()];
        let mut nv = 0u32;
        for i in 0..set.len() {
            let rep = if group[i] == u32::MAX { i } else { group[i] as usize };
            if node_of[rep] == u32::MAX {
                node_of[rep] = nv;
                nv += 1;
            }
            node_of[i] = node_of[rep];
        }
        drop(group);
        // The points of each vertex in CSR form, ascending within a vertex.
        let nv = nv as usize;
        let mut gr = SkeletalGraph { point_start: vec![0; nv + 1], ..SkeletalGraph::default() };
        for &v in &node_of {
            gr.point_start[v as usize + 1] += 1;
        }
        crate::csr::offsets_from_counts(&mut gr.point_start);
        let mut fill = gr.point_start.clone();
        gr.points = vec![0; set.len()];
        for (i, &v) in node_of.iter().enumerate() {
            gr.points[fill[v as usize] as usize] = set[i];
            fill[v as usize] += 1;
        }
        drop(fill);
        gr.pos.reserve_exact(nv);
        gr.quench.reserve_exact(nv);
        gr.kind.reserve_exact(nv);
        let pad = crate::grid::PAD as f64;
        for v in 0..nv {
            let m = &gr.points[gr.point_start[v] as usize..gr.point_start[v + 1] as usize];
            if let &[x] = m {
                // A lone point, nearly every vertex: the same position, quench and kind as
                // below, chosen without branching on the point's parity (cell, midpoint or
                // centre), which changes from point to point along a crest. A point in the
                // set lies on the image, so its cell's south-east neighbour is on the grid.
                let x = x as usize;
                let (hx, hy) = (x % hg.w, x / hg.w);
                let p = (hy / 2) * g.pw + hx / 2;
                let val = &h.value;
                let (a, b, c, d) = (val[p], val[p + 1], val[p + g.pw], val[p + g.pw + 1]);
                // `HalfGrid::key4`'s four sums, in its order of operations.
                let key4 = [4.0 * a, 2.0 * (a + b), 2.0 * (a + c), a + b + c + d][(hx & 1) | (hy & 1) << 1];
                let ridge = if (hx | hy) & 1 == 0 { RIDGE_CELL } else { RIDGE_POINT };
                gr.pos.push([hx as f64 / 2.0 - pad, hy as f64 / 2.0 - pad]);
                gr.quench.push(0.0f64.max(key4 / 4.0));
                gr.kind.push(if hg.state[x] & ANCHOR == 0 { CONNECTOR } else { ridge });
                continue;
            }
            let k = m.len() as f64;
            let (mut sx, mut sy, mut q) = (0.0, 0.0, 0.0f64);
            for &x in m {
                let (px, py) = hg.position(x as usize);
                sx += px;
                sy += py;
                q = q.max(hg.key4(g, h, x as usize) / 4.0);
            }
            // A junction set: its centroid, and its highest quench.
            gr.pos.push([sx / k, sy / k]);
            gr.quench.push(q);
            gr.kind.push(JUNCTION_SET);
        }
        let w = hg.w as u32;
        let has = |y: u32| hg.state[y as usize] & IN != 0;
        // Most crests join two lone points half a cell apart, along or across: their two
        // lengths are the library's `hypot` of those offsets, computed once here (the same
        // function on the same arguments, so the same floats; a call each was 2% of the job
        // on small images). Junction sets' centroids take the call.
        let (along, across) = (0.5f64.hypot(0.0), 0.5f64.hypot(0.5));
        let length = |dx: f64, dy: f64| match (dx.abs(), dy.abs()) {
            (0.5, 0.0) | (0.0, 0.5) => along,
            (0.5, 0.5) => across,
            _ => dx.hypot(dy),
        };
        // The points below a point are found from a cursor at the first point at or after
        // its south-west neighbour: its south-west, south and south-east neighbours, those in
        // the set, follow from there in this order, so their places come from which are in
        // (a scan ahead of the cursor for each was a loop of varying length, mispredicted).
        let mut j0 = 0;
        for (i, &x) in set.iter().enumerate() {
            let mut link = |j: usize| {
                let (a, b) = (node_of[i], node_of[j]);
                if a != b {
                    let (pa, pb) = (gr.pos[a as usize], gr.pos[b as usize]);
                    gr.edges.push([a, b]);
                    gr.length.push(length(pa[0] - pb[0], pa[1] - pb[1]));
                }
            };
            while j0 < set.len() && set[j0] < x + w - 1 {
                j0 += 1;
            }
            let (east, west) = (has(x + 1), has(x - 1));
            let (sw, s, se) = (has(x + w - 1), has(x + w), has(x + w + 1));
            let js = j0 + sw as usize;
            if east {
                link(i + 1);
            }
            if s {
                link(js);
            }
            // Only without the south neighbour: the south-east one is then where it would be.
            if se && !east && !s {
                link(js);
            }
            if sw && !west && !s {
                link(j0);
            }
        }
        gr
    }

    /// Number of vertices.
    ///
    /// ```
    /// assert_eq!(utak_skeleton::graph::SkeletalGraph::default().len(), 0);
    /// ```
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// Whether the graph has no vertex.
    ///
    /// ```
    /// assert!(utak_skeleton::graph::SkeletalGraph::default().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// The half-grid points of vertex `v`.
    pub fn points_of(&self, v: usize) -> &[u32] {
        &self.points[self.point_start[v] as usize..self.point_start[v + 1] as usize]
    }

    /// The contacts (padded cell indices, sorted) of vertex `v` into `out`.
    pub fn contacts_of(
        &self,
        v: usize,
        hg_w: usize,
        g: &Grid,
        c: &Contacts,
        out: &mut Vec<u32>,
    ) {
        out.clear();
        self.for_each_contact(v, hg_w, g, c, |q| out.push(q));
        out.sort_unstable();
        out.dedup();
    }

    /// Call `f` on each contact of vertex `v`, in no particular order and possibly more than
    /// once (a contact shared by two of its cells): for callers that only classify contacts,
    /// this spares [`SkeletalGraph::contacts_of`]'s sort.
    #[inline]
    pub fn for_each_contact(
        &self,
        v: usize,
        hg_w: usize,
        g: &Grid,
        c: &Contacts,
        mut f: impl FnMut(u32),
    ) {
        for &x in self.points_of(v) {
            crate::ridge::for_each_point_cell(g, hg_w, x as usize, |q| c.get(q).iter().for_each(|&k| f(k)));
        }
    }

    /// Vertex degrees.
    ///
    /// ```
    /// assert!(utak_skeleton::graph::SkeletalGraph::default().degrees().is_empty());
    /// ```
    pub fn degrees(&self) -> Vec<u32> {
        let mut d = vec![0u32; self.len()];
        for e in &self.edges {
            d[e[0] as usize] += 1;
            d[e[1] as usize] += 1;
        }
        d
    }

    /// Number of connected components (union-find over the crests).
    ///
    /// ```
    /// assert_eq!(utak_skeleton::graph::SkeletalGraph::default().components(), 0);
    /// ```
    pub fn components(&self) -> usize {
        let mut parent: Vec<usize> = (0..self.len()).collect();
        fn find(p: &mut [usize], mut a: usize) -> usize {
            while p[a] != a {
                p[a] = p[p[a]];
                a = p[a];
            }
            a
        }
        let mut n = self.len();
        for e in &self.edges {
            let (a, b) = (find(&mut parent, e[0] as usize), find(&mut parent, e[1] as usize));
            if a != b {
                parent[a] = b;
                n -= 1;
            }
        }
        n
    }

    /// Number of independent cycles: edges - vertices + components.
    ///
    /// ```
    /// assert_eq!(utak_skeleton::graph::SkeletalGraph::default().cycles(), 0);
    /// ```
    pub fn cycles(&self) -> usize {
        self.edges.len() + self.components() - self.len()
    }
}

#[cfg(test)]
mod tests {
    /// Every crest's length is `hypot` of its ends' offsets, bit for bit (most are taken
    /// from two values computed once).
    #[test]
    fn crest_lengths_are_hypot_of_the_offsets() {
        let mut crests = 0;
        for seed in 0..400 {
            let (img, w, h) = crate::reference::image(seed);
            let sk = crate::Skeleton::compute_labels(&img, w, h, crate::Options::default()).unwrap();
            let gr = &sk.graph;
            for (e, &[a, b]) in gr.edges.iter().enumerate() {
                let (pa, pb) = (gr.pos[a as usize], gr.pos[b as usize]);
                let want = (pa[0] - pb[0]).hypot(pa[1] - pb[1]);
                assert_eq!(gr.length[e].to_bits(), want.to_bits(), "seed {seed}, crest {e}");
                crests += 1;
            }
        }
        assert!(crests > 10_000, "only {crests} crests");
    }
}
