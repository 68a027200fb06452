//! The data-parallel variant gives the identical result (V.2.6).
use crate::common::*;
use utak_skeleton::{Algorithm, Options, Skeleton};

#[test]
fn parallel_equals_serial() {
    for seed in 0..cases(150) as u64 {
        let im = random_shape(seed, 30);
        for conn in CONNS {
            let o = Options { connectivity: conn, algorithm: Algorithm::Skel3, parallel: false };
            let a = Skeleton::compute_labels(&im.labels, im.w, im.h, o).unwrap();
            let b = Skeleton::compute_labels(&im.labels, im.w, im.h, Options { parallel: true, ..o }).unwrap();
            assert_eq!(a.heights.exact_all(), b.heights.exact_all(), "seed {seed}");
            for p in a.grid.interior() {
                assert_eq!(a.contacts.get(p), b.contacts.get(p), "seed {seed}");
            }
            assert_eq!(a.ridge, b.ridge);
            assert_eq!(a.ridge_point_positions(), b.ridge_point_positions());
            assert_eq!(a.graph.points, b.graph.points);
            assert_eq!(a.graph.edges, b.graph.edges);
            assert_eq!(a.pathgraph().chain, b.pathgraph().chain);
        }
    }
}
