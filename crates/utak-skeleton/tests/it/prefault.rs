//! Prefaulting fresh pages on a helper thread changes no result.
use crate::common::*;
use utak_skeleton::{pool, prefault, Options, Skeleton};

#[test]
fn a_prefaulted_skeleton_is_the_same() {
    // Large enough that its arrays are over `prefault::MIN_BYTES`: 1200² labels are 5.8 MB.
    let (w, h) = (1200, 1200);
    let mut im = Image::new(w, h);
    let mut rng = Rng(5);
    for k in 0..40 {
        let (ci, cj, r) = (rng.below(w as u64) as i64, rng.below(h as u64) as i64, 10 + rng.below(60) as i64);
        for j in cj - r..=cj + r {
            for i in ci - r..=ci + r {
                if (i - ci).pow(2) + (j - cj).pow(2) <= r * r {
                    im.set(i, j, 1 + k % 3);
                }
            }
        }
    }
    let o = Options::default();
    let run = |pre: bool| {
        // Fresh buffers each time, so the helpers have pages to map.
        pool::release();
        let f = || Skeleton::compute_without_steps(utak_skeleton::grid::Grid::from_labels(&im.labels, w, h).unwrap(), o, 4.0);
        if pre { prefault::prefaulted(f) } else { f() }
    };
    let (a, b) = (run(false), run(true));
    assert_eq!(a.heights.exact_all(), b.heights.exact_all());
    for p in a.grid.interior() {
        assert_eq!(a.contacts.get(p), b.contacts.get(p));
    }
    assert_eq!(a.ridge, b.ridge);
    assert_eq!(a.graph.points, b.graph.points);
    assert_eq!(a.graph.edges, b.graph.edges);
    assert_eq!(a.pathgraph().chain, b.pathgraph().chain);
    assert!(a.graph.len() > 1000, "a skeleton worth comparing: {} vertices", a.graph.len());
}
