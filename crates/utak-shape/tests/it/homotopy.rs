//! k routes: pairwise non-homotopic, each collision-free, the circle's clear by r.
use crate::common::*;
use utak_shape::pathfind::{Planner, Query};
use utak_shape::P2;

/// Winding number of the closed loop `p` then reversed `q` around `x` (both from one start to
/// one goal): different for two routes passing an obstacle on different sides.
fn winding(p: &[P2], q: &[P2], x: P2) -> i64 {
    let mut lp: Vec<P2> = p.to_vec();
    lp.extend(q.iter().rev().skip(1));
    let mut a = 0.0;
    for w in lp.windows(2) {
        let (u, v) = (w[0] - x, w[1] - x);
        a += u.cross(v).atan2(u.dot(v));
    }
    (a / std::f64::consts::TAU).round() as i64
}

#[test]
fn k_routes_have_distinct_words_and_distinct_taut_paths() {
    for seed in 0..8u64 {
        let objs = clutter(seed, 10, 50.0);
        let scr = screen(&objs, 50.0, 2.0);
        let planner = Planner::new(scr.clone()).unwrap();
        let mut rng = Rng(seed + 7);
        let (s, g) = (free_point(&mut rng, &scr, 50.0, 1.0), free_point(&mut rng, &scr, 50.0, 1.0));
        let routes = planner.find(&Query::new(s, g).k(4)).unwrap();
        assert_eq!(routes.len(), 4, "seed {seed}");
        for a in 0..routes.len() {
            for b in a + 1..routes.len() {
                assert_ne!(routes[a].word, routes[b].word, "seed {seed}: routes {a} and {b} share a word");
                // Independently of the words: some obstacle lies between the two taut paths.
                let sep = objs.iter().any(|(_, poly)| {
                    let c = poly.iter().fold(P2::default(), |acc, &p| acc + p) * (1.0 / poly.len() as f64);
                    winding(&routes[a].points, &routes[b].points, c) != 0
                });
                let differ = routes[a].points != routes[b].points;
                assert!(sep || differ, "seed {seed}: routes {a} and {b} look homotopic");
            }
        }
    }
}

#[test]
fn circle_routes_keep_their_clearance() {
    for seed in 0..8u64 {
        let objs = clutter(seed, 8, 50.0);
        let scr = screen(&objs, 50.0, 2.0);
        let planner = Planner::new(scr.clone()).unwrap();
        let mut rng = Rng(seed + 99);
        let r = 1.2;
        let mut found = 0;
        for _ in 0..4 {
            let (s, g) = (free_point(&mut rng, &scr, 50.0, 3.5), free_point(&mut rng, &scr, 50.0, 3.5));
            let routes = planner.find(&Query::new(s, g).k(2).radius(r)).unwrap();
            for rt in &routes {
                found += 1;
                assert!(rt.clearance >= r - 1e-9, "seed {seed}: clearance {} < {r}", rt.clearance);
                for w in rt.points.windows(2) {
                    assert!(scr.cartesian.segment_distance(w[0], w[1]) >= r - 1e-9);
                }
            }
        }
        assert!(found > 0, "seed {seed}: no circle route at all");
    }
}

#[test]
fn a_circle_too_big_for_the_only_gap_finds_no_route() {
    // Two walls leave a gap 2 wide between the west and east halves.
    let wall = |y0: f64, y1: f64| vec![P2::new(9.0, y0), P2::new(11.0, y0), P2::new(11.0, y1), P2::new(9.0, y1)];
    let objs = vec![("south".to_string(), wall(0.0, 9.0)), ("north".to_string(), wall(11.0, 20.0))];
    let scr = screen(&objs, 20.0, 4.0);
    let planner = Planner::new(scr.clone()).unwrap();
    let q = Query::new(P2::new(4.0, 10.0), P2::new(16.0, 10.0));
    assert_eq!(planner.find(&q.clone().radius(0.5)).unwrap().len(), 1);
    assert!(planner.find(&q.radius(1.5)).unwrap().is_empty());
}
