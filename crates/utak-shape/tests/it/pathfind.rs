//! Skeletal routes against the visibility-graph oracle.
use crate::common::*;
use utak_shape::pathfind::{Planner, Query};
use utak_shape::visibility::shortest_path;

fn best_of_k_routes(thesis: bool) {
    let mut hits = 0;
    for seed in 0..12u64 {
        let size = 60.0;
        let objs = clutter(seed, 14, size);
        let scr = screen(&objs, size, 2.0);
        let planner = if thesis { Planner::thesis(scr.clone()).unwrap() } else { Planner::new(scr.clone()) };
        let mut rng = Rng(seed + 1000);
        for _ in 0..3 {
            let (s, g) = (free_point(&mut rng, &scr, size, 1.0), free_point(&mut rng, &scr, size, 1.0));
            let (_, exact) = shortest_path(&scr.cartesian, s, g).expect("room is connected");
            let routes = planner.find(&Query::new(s, g).k(4)).unwrap();
            if routes.is_empty() {
                let q = Query::new(s, g);
                let (a, b) = planner.debug_attach(&q);
                let comp = planner.debug_components();
                let mut sizes = std::collections::BTreeMap::new();
                for &c in &comp { *sizes.entry(c).or_insert(0) += 1; }
                eprintln!("attach {:?} {:?} comps {:?} s {:?} g {:?}", a, b, sizes, s, g);
                let w = scr.width();
                let sk = planner.skeleton();
                for j in (0..scr.height()).rev() {
                    let row: String = (0..w).map(|i| { let k = scr.index(i, j); if !scr.is_free(k) { '#' } else if sk.is_skeletal(k) { 'o' } else { '.' } }).collect();
                    eprintln!("{row}");
                }
            }
            assert!(!routes.is_empty(), "seed {seed}: no route");
            for r in &routes {
                for w in r.laid.windows(2) {
                    assert!(scr.cartesian.segment_free(w[0], w[1]), "seed {seed}: laid rope crosses an obstacle at {:?}", w);
                }
                for w in r.points.windows(2) {
                    if !scr.cartesian.segment_free(w[0], w[1]) {
                        let t = utak_shape::rope::tighten_exact(&r.laid, &scr.cartesian);
                        eprintln!("laid {:?}\npoints {:?}\nbad {:?}", r.laid, r.points, w);
                        let _ = t;
                    }
                    assert!(scr.cartesian.segment_free(w[0], w[1]), "seed {seed}: route crosses an obstacle");
                }
                assert!(r.length >= exact - 1e-7, "seed {seed}: route {} shorter than exact {exact}", r.length);
            }
            if routes[0].length <= exact * 1.01 {
                hits += 1;
            } else {
                eprintln!("seed {seed}: best {} vs exact {exact}", routes[0].length);
            }
        }
    }
    assert!(hits >= 30, "only {hits} of 36 queries found the exact shortest path's class");
}

#[test]
fn best_of_k_routes_matches_the_exact_shortest_path_feature_skeleton() {
    best_of_k_routes(false);
}

#[test]
fn best_of_k_routes_matches_the_exact_shortest_path_thesis_skeleton() {
    best_of_k_routes(true);
}
