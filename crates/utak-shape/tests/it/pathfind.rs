//! Skeletal routes against the visibility-graph oracle.
use crate::common::*;
use utak_shape::pathfind::{Planner, Query};
use utak_shape::visibility::shortest_path;

#[test]
fn best_of_k_routes_matches_the_exact_shortest_path() {
    let mut hits = 0;
    for seed in 0..12u64 {
        let size = 60.0;
        let objs = clutter(seed, 14, size);
        let scr = screen(&objs, size, 2.0);
        let planner = Planner::new(scr.clone()).unwrap();
        let mut rng = Rng(seed + 1000);
        for _ in 0..3 {
            let (s, g) = (free_point(&mut rng, &scr, size, 1.0), free_point(&mut rng, &scr, size, 1.0));
            let (_, exact) = shortest_path(&scr.cartesian, s, g).expect("room is connected");
            let routes = planner.find(&Query::new(s, g).k(4)).unwrap();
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


/// A 10 x 10 room with one block: both ways round it are found from corner to corner.
#[test]
fn small_room_with_one_block_has_two_routes() {
    use utak_shape::P2;
    let block = vec![P2::new(4.0, 2.0), P2::new(6.0, 2.0), P2::new(6.0, 8.0), P2::new(4.0, 8.0)];
    let scr = screen(&[("ob1".into(), block)], 10.0, 1.0);
    let routes = Planner::new(scr.clone()).unwrap().find(&Query::new(P2::new(1.0, 1.0), P2::new(8.0, 8.0)).k(2)).unwrap();
    assert_eq!(routes.len(), 2);
}
