//! Skeletal routes against the visibility-graph oracle.
use crate::common::*;
use utak_shape::pathfind::{Planner, Query, Route};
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

/// A route's width is the least Euclidean distance from its cells to an obstacle cell
/// (brute force over every obstacle cell, the frame included), not the 8-connected height.
#[test]
fn route_width_is_the_euclidean_distance_to_the_nearest_obstacle_cell() {
    for seed in 0..4u64 {
        let objs = clutter(seed, 6, 30.0);
        let scr = screen(&objs, 30.0, 1.0);
        let planner = Planner::new(scr.clone()).unwrap();
        let mut rng = Rng(seed + 50);
        let (s, g) = (free_point(&mut rng, &scr, 30.0, 1.0), free_point(&mut rng, &scr, 30.0, 1.0));
        let Some(r) = planner.find(&Query::new(s, g)).unwrap().into_iter().next() else { continue };
        let (w, h) = (scr.width() as i64, scr.height() as i64);
        let mut want = f64::INFINITY;
        for &(i, j) in &r.cells {
            for b in -1..=h {
                for a in -1..=w {
                    if !scr.free_at(a, b) {
                        want = want.min(((a - i as i64) as f64).hypot((b - j as i64) as f64));
                    }
                }
            }
        }
        assert!((r.width - want).abs() < 1e-9, "seed {seed}: width {} but nearest obstacle cell at {want}", r.width);
    }
}

/// A query that asks for no descriptions finds the same routes, with empty steps, and
/// describing them afterwards gives the steps a described query gives.
#[test]
fn routes_described_later_equal_routes_described_at_once() {
    for seed in 0..4u64 {
        let objs = clutter(seed, 10, 50.0);
        let scr = screen(&objs, 50.0, 1.0);
        let planner = Planner::new(scr.clone()).unwrap();
        let mut rng = Rng(seed + 77);
        for _ in 0..3 {
            let (s, g) = (free_point(&mut rng, &scr, 50.0, 1.0), free_point(&mut rng, &scr, 50.0, 1.0));
            let q = Query::new(s, g).k(3);
            let described = planner.find(&q).unwrap();
            let quick = planner.find(&q.clone().describe(false)).unwrap();
            assert_eq!(quick.len(), described.len());
            for (a, b) in quick.iter().zip(&described) {
                assert!(a.steps.is_empty() && !b.steps.is_empty(), "seed {seed}");
                assert_eq!(planner.describe(a), b.steps, "seed {seed}");
                assert_eq!(Route { steps: b.steps.clone(), ..a.clone() }, *b, "seed {seed}");
            }
        }
    }
}
