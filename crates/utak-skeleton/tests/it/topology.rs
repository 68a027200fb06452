//! The skeletal graph of a free region has its components and holes (V.2.5, SPEC §5).
use crate::common::*;
use utak_skeleton::grid::Connectivity;
use utak_skeleton::{Algorithm, Options, Skeleton};

#[test]
fn components_and_cycles_match_the_free_region() {
    for seed in 0..cases(1500) as u64 {
        let im = random_shape(seed, 28);
        for (conn, alg) in [
            (Connectivity::C8, Algorithm::Skel3),
            (Connectivity::C8, Algorithm::Skel1),
            (Connectivity::C16, Algorithm::Skel3),
            (Connectivity::Euclidean, Algorithm::Skel2),
        ] {
            if seed % 4 != 0 && alg != Algorithm::Skel3 {
                continue;
            }
            let o = Options { connectivity: conn, algorithm: alg, parallel: false };
            let sk = Skeleton::compute_labels(&im.labels, im.w, im.h, o).unwrap();
            let holes = sk.holes();
            assert_eq!(sk.graph.components(), sk.free_components(), "seed {seed} {conn:?} {alg:?}");
            assert_eq!(sk.graph.cycles(), holes, "seed {seed} {conn:?} {alg:?}");
            let pg = &sk.pathgraph();
            assert_eq!(pg.edges.len() + sk.free_components(), pg.vertices.len() + holes, "pathgraph, seed {seed}");
            let total: f64 = pg.length.iter().sum();
            let fine: f64 = sk.graph.length.iter().sum();
            assert!((total - fine).abs() < 1e-6, "every crest lies on exactly one chain");
        }
    }
}

#[test]
fn holes_count_isolated_obstacles() {
    // Three separate obstacles (one a diagonal pair, which is two 4-components) in a room.
    let mut im = Image::new(15, 9);
    im.set(3, 3, 1);
    im.set(7, 4, 2);
    im.set(8, 5, 2);
    im.set(11, 2, 3);
    im.set(11, 3, 3);
    let sk = Skeleton::compute_labels(&im.labels, 15, 9, Options::default()).unwrap();
    assert_eq!(sk.holes(), 4);
    assert_eq!(sk.graph.cycles(), 4);
}

#[test]
fn pruning_keeps_topology_and_only_removes_branches() {
    for seed in 0..cases(300) as u64 {
        let im = random_shape(seed, 28);
        let sk = Skeleton::compute_labels(&im.labels, im.w, im.h, Options::default()).unwrap();
        for bay in [1.0, 2.0, 4.0] {
            let (g, pg) = utak_skeleton::prune::prune(&sk, bay);
            assert_eq!(g.components(), sk.graph.components(), "seed {seed}");
            assert_eq!(g.cycles(), sk.graph.cycles(), "seed {seed}");
            assert!(pg.edges.len() <= sk.pathgraph().edges.len());
            // Every kept vertex was a vertex of the unpruned graph, at the same place.
            for p in &g.pos {
                assert!(sk.graph.pos.contains(p));
            }
            // Pruning inside the computation (no sides for the raw pathgraph) is the same.
            let grid = utak_skeleton::grid::Grid::from_labels(&im.labels, im.w, im.h).unwrap();
            let inside = Skeleton::compute_pruned(grid, Options::default(), bay);
            assert_eq!(inside.graph.pos, g.pos, "seed {seed} bay {bay}");
            assert_eq!(inside.graph.edges, g.edges, "seed {seed} bay {bay}");
            assert_eq!(inside.pathgraph().edges, pg.edges, "seed {seed} bay {bay}");
            assert_eq!(inside.pathgraph().chain, pg.chain, "seed {seed} bay {bay}");
            assert_eq!((&inside.pathgraph().left, &inside.pathgraph().right), (&pg.left, &pg.right), "seed {seed} bay {bay}");
        }
    }
}

/// V.2.7: a slightly rotated rectangle digitises into a staircase whose steps each grow a
/// little branch; pruning with a bay of four cells removes them (on the 8-connected network the branch of a one-cell step runs along a flat side of the octagonal distance ball, so its two contacts are about three cells apart).
#[test]
fn pruning_removes_digitisation_steps_of_a_rotated_room() {
    let im = rotated_room();
    let sk = Skeleton::compute_labels(&im.labels, im.w, im.h, Options::default()).unwrap();
    let before = ends(sk.pathgraph());
    let (_, pg) = utak_skeleton::prune::prune(&sk, 4.0);
    let after = ends(&pg);
    assert!(before > 8, "the staircase should grow branches ({before})");
    assert!((4..=6).contains(&after), "{before} ends before, {after} after");
}

mod shrinking {
    //! The same property with proptest's own image strategy, so a failure shrinks to a
    //! small image.
    use crate::common::cases;
    use proptest::prelude::*;
    use utak_skeleton::grid::Connectivity;
    use utak_skeleton::{Algorithm, Options, Skeleton};

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(cases(300) as u32))]
        #[test]
        fn skeletal_graph_has_the_topology_of_the_free_region(
            w in 1usize..20,
            h in 1usize..20,
            density in 0u8..6,
            cells in prop::collection::vec(0u8..10, 400),
            conn in prop::sample::select(vec![Connectivity::C8, Connectivity::C16, Connectivity::Euclidean]),
            alg in prop::sample::select(vec![Algorithm::Skel2, Algorithm::Skel3]),
        ) {
            let labels: Vec<i32> = cells[..w * h]
                .iter()
                .map(|&c| if c < density { 1 + (c % 3) as i32 } else { 0 })
                .collect();
            let o = Options { connectivity: conn, algorithm: alg, parallel: false };
            let sk = Skeleton::compute_labels(&labels, w, h, o).unwrap();
            prop_assert_eq!(sk.graph.components(), sk.free_components());
            prop_assert_eq!(sk.graph.cycles(), sk.holes());
        }
    }
}
