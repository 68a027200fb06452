//! The thesis's skeleton as SHAPE plans on it: SKEL-3 pruned at bay 4 (V.2.7).
use crate::common::*;
use utak_shape::pathfind::Planner;
use utak_shape::skeletal::{Skeletal, ThesisSkeleton};

/// Pruning removes the digitisation branches of slanted edges and nothing that matters:
/// the graph keeps its components and cycles, and what is left is a small fraction.
#[test]
fn pruning_keeps_the_topology_and_drops_most_branches() {
    for seed in 0..8u64 {
        let objs = clutter(seed, 10, 60.0);
        let scr = screen(&objs, 60.0, 2.0);
        let raw = ThesisSkeleton::with_bay(&scr, None).unwrap();
        let sk = ThesisSkeleton::new(&scr).unwrap();
        assert_eq!(sk.graph().components(), raw.graph().components(), "seed {seed}");
        assert_eq!(sk.graph().cycles(), raw.graph().cycles(), "seed {seed}");
        let (a, b) = (sk.pathgraph().edges.len(), raw.pathgraph().edges.len());
        assert!(3 * a <= b, "seed {seed}: pruning left {a} of {b} pathgraph edges");
    }
}

/// The planner's pathgraph has one independent cycle per hole of the screen (its own holes:
/// obstacle cells touching at a corner are one), so no class of routes is missing or doubled.
/// Three resolutions over 300 rooms: among them are crests that bend round a free cell within
/// a cell (a pinhole of the mask: seed 7 at 2 cells a unit) and crests that cross in a square
/// of four skeletal cells (seeds 152, 207, 247, 282 at 1, 195 at 2).
#[test]
fn the_planners_pathgraph_has_one_cycle_per_hole() {
    for seed in 0..300u64 {
        for res in [1.0, 2.0, 3.0] {
            let objs = clutter(seed, 10, 60.0);
            let scr = screen(&objs, 60.0, res);
            let p = Planner::new(scr).unwrap();
            let pg = &p.pathgraph;
            // Every vertex is a choice point or an end (a lone loop's vertex aside).
            assert!(pg.at.iter().all(|a| a.len() != 2 || a[0].0 == a[1].0), "seed {seed} res {res}: a vertex of degree 2");
            assert_eq!(pg.cycles(), p.cuts.holes.len(), "seed {seed} res {res}");
        }
    }
}

/// Every skeletal cell is free, heights are the 8-connected network's, and a ridge cell
/// between two objects has contacts on both.
#[test]
fn skeletal_cells_are_free_with_contacts_on_their_objects() {
    let objs = clutter(3, 10, 60.0);
    let scr = screen(&objs, 60.0, 2.0);
    let sk = ThesisSkeleton::new(&scr).unwrap();
    let mut out = Vec::new();
    let mut two_sided = 0;
    for c in 0..scr.width() * scr.height() {
        if !sk.is_skeletal(c) {
            continue;
        }
        assert!(scr.is_free(c) && sk.quench(c) >= 1.0);
        out.clear();
        sk.contacts(c, &mut out);
        assert!(!out.is_empty());
        let mut ids: Vec<u32> = out.iter().flat_map(|&(i, j)| scr.labels_at(i, j).to_vec()).collect();
        ids.sort_unstable();
        ids.dedup();
        two_sided += (ids.len() >= 2) as usize;
    }
    assert!(two_sided > 100, "only {two_sided} skeletal cells see two objects");
}

