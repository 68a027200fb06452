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
            let pg = &sk.pathgraph;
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
