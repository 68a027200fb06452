//! Heights against a brute-force Dijkstra on the same network.
use crate::common::*;
use utak_skeleton::grid::{Connectivity, Grid};
use utak_skeleton::{Options, Skeleton};

#[test]
fn heights_equal_dijkstra_on_random_shapes() {
    for seed in 0..cases(400) as u64 {
        let im = random_shape(seed, 24);
        for conn in [Connectivity::C8, Connectivity::C16] {
            let g = Grid::from_labels(&im.labels, im.w, im.h).unwrap();
            let oracle = dijkstra(&g, conn);
            let o = Options { connectivity: conn, ..Options::default() };
            let sk = Skeleton::compute(g.clone(), o);
            for p in g.interior() {
                assert_eq!(Some(sk.heights.exact(p)), oracle[p], "seed {seed} {conn:?} cell {:?}", g.coords(p));
                assert!((sk.heights.value[p] - oracle[p].unwrap().value()).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn euclidean_heights_are_exact_squared_distances() {
    for seed in 0..cases(150) as u64 {
        let im = random_shape(seed, 16);
        let g = Grid::from_labels(&im.labels, im.w, im.h).unwrap();
        let o = Options { connectivity: Connectivity::Euclidean, ..Options::default() };
        let sk = Skeleton::compute(g.clone(), o);
        for p in g.interior().filter(|&p| g.is_free(p)) {
            let (d, _) = nearest(&g, Connectivity::Euclidean, p);
            assert_eq!(sk.heights.exact(p), d, "seed {seed}");
        }
    }
}
