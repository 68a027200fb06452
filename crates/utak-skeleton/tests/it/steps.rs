//! The skeleton without step points (`Skeleton::compute_without_steps`, SHAPE's skeleton):
//! exactly the non-step ridge points as anchors, the topology of the free region, the same
//! result by every route through the code.
use crate::common::*;
use utak_skeleton::grid::Grid;
use utak_skeleton::steps::Steps;
use utak_skeleton::{Algorithm, Options, Skeleton};

fn grid(im: &Image) -> Grid {
    Grid::from_labels(&im.labels, im.w, im.h).unwrap()
}

#[test]
fn without_steps_drops_exactly_the_step_points_and_keeps_the_topology() {
    let mut dropped = 0;
    for seed in 0..cases(400) as u64 {
        let im = random_shape(seed, 28);
        for conn in CONNS {
            let o = Options { connectivity: conn, algorithm: Algorithm::Skel3, parallel: false };
            let full = Skeleton::compute(grid(&im), o);
            for bay in [1.5, 4.0] {
                let lean = Skeleton::compute_without_steps(grid(&im), o, bay);
                // The fused scans leave out what a separate pass over the full ridge drops.
                let (mut ridge, mut pts) = (full.ridge.clone(), full.points.clone());
                Steps::new(bay).drop_steps(&full.grid, &full.contacts, &mut ridge, pts.as_mut());
                assert_eq!(lean.ridge, ridge, "seed {seed} {conn:?} bay {bay}");
                dropped += full.ridge.iter().filter(|&&r| r).count() - ridge.iter().filter(|&&r| r).count();
                let (a, b) = (lean.points.as_ref().unwrap(), pts.as_ref().unwrap());
                assert_eq!((&a.east, &a.south), (&b.east, &b.south), "seed {seed} {conn:?} bay {bay}");
                assert_eq!(lean.graph.components(), full.free_components(), "seed {seed} {conn:?} bay {bay}");
                assert_eq!(lean.graph.cycles(), full.holes(), "seed {seed} {conn:?} bay {bay}");
                // The parallel variant drops them after its own ridge tests: the same skeleton.
                if seed % 4 == 0 {
                    let par = Skeleton::compute_without_steps(grid(&im), Options { parallel: true, ..o }, bay);
                    assert_eq!(par.graph.pos, lean.graph.pos, "seed {seed} {conn:?} bay {bay}");
                    assert_eq!(par.graph.edges, lean.graph.edges, "seed {seed} {conn:?} bay {bay}");
                    assert_eq!(par.pathgraph().chain, lean.pathgraph().chain, "seed {seed} {conn:?} bay {bay}");
                }
            }
            // At bay 0 no ridge point is a step point (its contacts are at least two cells).
            let zero = Skeleton::compute_without_steps(grid(&im), o, 0.0);
            let pruned = Skeleton::compute_pruned(grid(&im), o, 0.0);
            assert_eq!(zero.graph.pos, pruned.graph.pos, "seed {seed} {conn:?}");
            assert_eq!(zero.graph.edges, pruned.graph.edges, "seed {seed} {conn:?}");
        }
    }
    assert!(dropped > 100, "the random shapes have step points ({dropped})");
}

/// The rotated room of V.2.7 (see `topology.rs`): without its step points it grows no more
/// branches than pruning leaves, and far fewer vertices are ever built.
#[test]
fn a_rotated_room_without_steps_has_no_step_branches() {
    let im = rotated_room();
    let full = Skeleton::compute(grid(&im), Options::default());
    let pruned = Skeleton::compute_pruned(grid(&im), Options::default(), 4.0);
    let lean = Skeleton::compute_without_steps(grid(&im), Options::default(), 4.0);
    assert!(ends(lean.pathgraph()) <= ends(pruned.pathgraph()), "{} ends, pruned {}", ends(lean.pathgraph()), ends(pruned.pathgraph()));
    assert!(ends(lean.pathgraph()) >= 4, "the four corners keep their branches");
    assert!(lean.graph.len() <= pruned.graph.len());
    assert_eq!(lean.graph.cycles(), 0);
    assert_eq!(lean.graph.components(), 1);
    assert!(full.graph.len() > 2 * lean.graph.len(), "{} vertices unpruned, {} without steps", full.graph.len(), lean.graph.len());
}
