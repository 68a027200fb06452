//! Equivariance under the 8 symmetries of the grid.
use crate::common::*;
use utak_skeleton::grid::Grid;
use utak_skeleton::{Algorithm, Options, Skeleton};

fn sorted(mut v: Vec<(f64, f64)>) -> Vec<(i64, i64)> {
    let mut out: Vec<(i64, i64)> = v.drain(..).map(|(x, y)| ((x * 2.0) as i64, (y * 2.0) as i64)).collect();
    out.sort_unstable();
    out
}

#[test]
fn heights_contacts_and_ridges_are_equivariant() {
    for seed in 0..cases(120) as u64 {
        let im = random_shape(seed, 16);
        for conn in CONNS {
            for alg in [Algorithm::Skel1, Algorithm::Skel2, Algorithm::Skel3] {
                if alg == Algorithm::Skel1 && conn == utak_skeleton::grid::Connectivity::Euclidean {
                    continue;
                }
                let o = Options { connectivity: conn, algorithm: alg, parallel: false };
                let base = Skeleton::compute_labels(&im.labels, im.w, im.h, o).unwrap();
                let ridge0: Vec<(f64, f64)> =
                    base.ridge_point_positions().iter().map(|p| (p[0], p[1])).collect();
                for s in 1..8 {
                    let t = im.transformed(s);
                    let sk = Skeleton::compute_labels(&t.labels, t.w, t.h, o).unwrap();
                    for j in 0..im.h {
                        for i in 0..im.w {
                            let (x, y) = map_point(s, im.w, im.h, i as f64, j as f64);
                            let p = base.grid.index(i as i64, j as i64);
                            let q = sk.grid.index(x as i64, y as i64);
                            assert_eq!(base.heights.exact(p), sk.heights.exact(q), "seed {seed} s {s}");
                            let mut a: Vec<(i64, i64)> = base
                                .contacts
                                .get(p)
                                .iter()
                                .map(|&c| {
                                    let (ci, cj) = base.grid.coords(c as usize);
                                    let (x, y) = map_point(s, im.w, im.h, ci as f64, cj as f64);
                                    (x as i64, y as i64)
                                })
                                .collect();
                            a.sort_unstable();
                            let mut b: Vec<(i64, i64)> =
                                sk.contacts.get(q).iter().map(|&c| sk.grid.coords(c as usize)).collect();
                            b.sort_unstable();
                            if base.grid.is_free(p) {
                                assert_eq!(a, b, "contacts, seed {seed} s {s}");
                            }
                        }
                    }
                    let want = sorted(ridge0.iter().map(|&(x, y)| map_point(s, im.w, im.h, x, y)).collect());
                    let got = sorted(sk.ridge_point_positions().iter().map(|p| (p[0], p[1])).collect());
                    assert_eq!(want, got, "ridge points, seed {seed} s {s} {conn:?} {alg:?}");
                    assert_eq!(base.graph.components(), sk.graph.components());
                    assert_eq!(base.graph.cycles(), sk.graph.cycles());
                }
            }
        }
    }
}

/// The skeletal graph's point set is *not* required to be equivariant: where the thinning
/// must choose between points of equal quench (connectors, thick ridges) it goes by raster
/// position. Its topology and its ridge points are (tested above). This test pins that the
/// choice is at least deterministic.
#[test]
fn skeletal_graph_is_deterministic() {
    for seed in 0..cases(40) as u64 {
        let im = random_shape(seed, 24);
        let a = Skeleton::compute(Grid::from_labels(&im.labels, im.w, im.h).unwrap(), Options::default());
        let b = Skeleton::compute(Grid::from_labels(&im.labels, im.w, im.h).unwrap(), Options::default());
        assert_eq!(a.graph.points, b.graph.points);
        assert_eq!(a.graph.edges, b.graph.edges);
    }
}
