//! Pruning superfluous branches (V.2.7).
//!
//! A branch is a pathgraph edge from a junction (degree >= 3) to an end (degree 1) whose
//! quench goes to zero at the end (the end's quench is at most one cell). It is removed when
//! either rule of V.2.7 holds for the contact points of its vertices (the junction
//! excluded):
//!
//! 1. they stay within `bay` of each other: the branch only describes a bay (a digitisation
//!    step, or a notch narrower than `bay`);
//! 2. one contact point is common to the whole branch and the distance from it to the other
//!    contacts never grows towards the end: the branch comes from a small step in the
//!    digitisation of a slightly inclined straight line.
//!
//! Removal repeats until no branch qualifies. Only branches ending in an end vertex go, so
//! the components and cycles of the graph are kept.
use crate::graph::SkeletalGraph;
use crate::pathgraph::PathGraph;
use crate::Skeleton;

/// The skeletal graph and pathgraph of `sk` with superfluous branches removed.
///
/// ```
/// use utak_skeleton::{Skeleton, Options, prune::prune};
/// // A room with a one-cell notch in its north wall: the notch's little branch goes.
/// let mut img = vec![0; 21 * 11];
/// for i in 0..21 { img[i] = 1; }
/// img[10] = 0;
/// let sk = Skeleton::compute_labels(&img, 21, 11, Options::default()).unwrap();
/// let (g, pg) = prune(&sk, 2.0);
/// assert!(pg.edges.len() < sk.pathgraph.edges.len());
/// assert_eq!(g.cycles(), sk.graph.cycles());
/// ```
pub fn prune(sk: &Skeleton, bay: f64) -> (SkeletalGraph, PathGraph) {
    let mut gr = sk.graph.clone();
    let mut pg = sk.pathgraph.clone();
    let bay2 = bay * bay;
    let mut sets: Vec<Vec<u32>> = Vec::new();
    loop {
        let mut pdeg = vec![0u32; pg.vertices.len()];
        for e in &pg.edges {
            pdeg[e[0] as usize] += 1;
            pdeg[e[1] as usize] += 1;
        }
        let mut remove = vec![false; gr.len()];
        let mut any = false;
        for k in 0..pg.edges.len() {
            let [a, b] = pg.edges[k];
            let (da, db) = (pdeg[a as usize], pdeg[b as usize]);
            let mut chain: Vec<u32> = pg.chain_of(k).to_vec();
            if da == 1 && db >= 3 {
                chain.reverse();
            } else if !(db == 1 && da >= 3) {
                continue;
            }
            let tip = *chain.last().expect("a chain has two ends") as usize;
            if gr.quench[tip] > 1.0 + 1e-9 {
                continue;
            }
            sets.clear();
            for &v in &chain[1..] {
                let mut s = Vec::new();
                gr.contacts_of(v as usize, sk.half_w, &sk.grid, &sk.contacts, &mut s);
                sets.push(s);
            }
            let coords = |c: u32| sk.grid.coords(c as usize);
            let d2 = |a: u32, b: u32| {
                let ((ax, ay), (bx, by)) = (coords(a), coords(b));
                ((ax - bx).pow(2) + (ay - by).pow(2)) as f64
            };
            let mut all: Vec<u32> = sets.iter().flatten().copied().collect();
            all.sort_unstable();
            all.dedup();
            let rule1 = all.iter().all(|&x| all.iter().all(|&y| d2(x, y) <= bay2 + 1e-9));
            let rule2 = sets[0].iter().any(|&c| {
                if !sets.iter().all(|s| s.binary_search(&c).is_ok()) {
                    return false;
                }
                let spread: Vec<f64> =
                    sets.iter().map(|s| s.iter().map(|&o| d2(c, o)).fold(0.0, f64::max)).collect();
                spread.windows(2).all(|w| w[1] <= w[0])
            });
            if rule1 || rule2 {
                for &v in &chain[1..] {
                    remove[v as usize] = true;
                }
                any = true;
            }
        }
        if !any {
            return (gr, pg);
        }
        gr = without(&gr, &remove);
        pg = PathGraph::build(&gr, sk.half_w, &sk.grid, &sk.contacts);
    }
}

/// The graph without the marked vertices (and their crests), renumbered in order.
fn without(gr: &SkeletalGraph, remove: &[bool]) -> SkeletalGraph {
    let mut id = vec![u32::MAX; gr.len()];
    let mut out = SkeletalGraph::default();
    out.point_start.push(0);
    for v in 0..gr.len() {
        if remove[v] {
            continue;
        }
        id[v] = out.pos.len() as u32;
        out.pos.push(gr.pos[v]);
        out.quench.push(gr.quench[v]);
        out.kind.push(gr.kind[v]);
        out.points.extend_from_slice(gr.points_of(v));
        out.point_start.push(out.points.len() as u32);
    }
    for (k, e) in gr.edges.iter().enumerate() {
        let (a, b) = (id[e[0] as usize], id[e[1] as usize]);
        if a != u32::MAX && b != u32::MAX {
            out.edges.push([a, b]);
            out.length.push(gr.length[k]);
        }
    }
    out
}
