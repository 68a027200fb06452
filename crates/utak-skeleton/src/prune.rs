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
/// assert!(pg.edges.len() < sk.pathgraph().edges.len());
/// assert_eq!(g.cycles(), sk.graph.cycles());
/// ```
pub fn prune(sk: &Skeleton, bay: f64) -> (SkeletalGraph, PathGraph) {
    let parts = Parts { half_w: sk.half_w, grid: &sk.grid, contacts: &sk.contacts };
    match prune_rounds(&sk.graph, sk.pathgraph(), &parts, bay) {
        None => (sk.graph.clone(), sk.pathgraph().clone()),
        Some(g) => {
            let pg = PathGraph::build(&g, sk.half_w, &sk.grid, &sk.contacts);
            (g, pg)
        }
    }
}

/// What pruning reads besides the graph: the half-grid's width, the grid, the contacts.
pub(crate) struct Parts<'a> {
    pub(crate) half_w: usize,
    pub(crate) grid: &'a crate::grid::Grid,
    pub(crate) contacts: &'a crate::contact::Contacts,
}

/// The rounds of pruning on `graph` and its pathgraph `pg0` (whose sides are not read, so
/// it may come from [`PathGraph::chains_only`]): the pruned graph, or `None` when no branch
/// qualifies. The pathgraphs of later rounds carry chains only; the caller builds the final
/// one.
pub(crate) fn prune_rounds(graph: &SkeletalGraph, pg0: &PathGraph, parts: &Parts<'_>, bay: f64) -> Option<SkeletalGraph> {
    let bay2 = bay * bay;
    let (grid, contacts, half_w) = (parts.grid, parts.contacts, parts.half_w);
    // The first round reads the given graph; only a round that removes something makes a
    // new one (the unpruned graph of a cluttered image has millions of vertices).
    let mut owned: Option<(SkeletalGraph, PathGraph)> = None;
    // The contact sets of a branch's vertices, flat: set `i` is `flat[off[i]..off[i + 1]]`.
    let (mut flat, mut off, mut all, mut one) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    loop {
        let (gr, pg) = owned.as_ref().map_or((graph, pg0), |(g, p)| (g, p));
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
            let chain = pg.chain_of(k);
            // From the junction to the end: `at(i)` is the i-th vertex on that way.
            let from_b = if da == 1 && db >= 3 {
                true
            } else if db == 1 && da >= 3 {
                false
            } else {
                continue;
            };
            let at = |i: usize| if from_b { chain[chain.len() - 1 - i] } else { chain[i] } as usize;
            let tip = at(chain.len() - 1);
            if gr.quench[tip] > 1.0 + 1e-9 {
                continue;
            }
            flat.clear();
            off.clear();
            off.push(0);
            for i in 1..chain.len() {
                gr.contacts_of(at(i), half_w, grid, contacts, &mut one);
                flat.extend_from_slice(&one);
                off.push(flat.len());
            }
            let sets = (0..chain.len() - 1).map(|i| &flat[off[i]..off[i + 1]]);
            let coords = |c: u32| grid.coords(c as usize);
            let d2 = |a: u32, b: u32| {
                let ((ax, ay), (bx, by)) = (coords(a), coords(b));
                ((ax - bx).pow(2) + (ay - by).pow(2)) as f64
            };
            all.clear();
            all.extend_from_slice(&flat);
            all.sort_unstable();
            all.dedup();
            let rule1 = all.iter().all(|&x| all.iter().all(|&y| d2(x, y) <= bay2 + 1e-9));
            let rule2 = || {
                flat[off[0]..off[1]].iter().any(|&c| {
                    if !sets.clone().all(|s| s.binary_search(&c).is_ok()) {
                        return false;
                    }
                    let spread = sets.clone().map(|s| s.iter().map(|&o| d2(c, o)).fold(0.0, f64::max));
                    let mut last = f64::INFINITY;
                    spread.into_iter().all(|x| {
                        let ok = x <= last;
                        last = x;
                        ok
                    })
                })
            };
            if rule1 || rule2() {
                for i in 1..chain.len() {
                    remove[at(i)] = true;
                }
                any = true;
            }
        }
        if !any {
            return owned.map(|(g, _)| g);
        }
        let g2 = without(gr, &remove);
        let p2 = PathGraph::chains_only(&g2, half_w, grid, contacts);
        owned = Some((g2, p2));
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
