//! Rope-tightening: never through an obstacle, never longer, exact in its class.
use crate::common::*;
use proptest::prelude::*;
use utak_shape::pathfind::{Planner, Query, Tighten};
use utak_shape::rope::{length, tighten_exact};
use utak_shape::visibility::shortest_path;
use utak_shape::P2;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// A straight segment that is already free cannot be shortened; any free slack path over
    /// an empty triangle collapses onto it.
    #[test]
    fn slack_over_free_ground_collapses_to_the_straight_line(seed in 0u64..10_000) {
        let objs = clutter(seed, 6, 40.0);
        let scr = screen(&objs, 40.0, 1.0);
        let mut rng = Rng(seed);
        let a = free_point(&mut rng, &scr, 40.0, 0.5);
        let c = free_point(&mut rng, &scr, 40.0, 0.5);
        let b = free_point(&mut rng, &scr, 40.0, 0.5);
        prop_assume!(scr.cartesian.segment_free(a, b) && scr.cartesian.segment_free(b, c));
        let t = tighten_exact(&[a, b, c], &scr.cartesian);
        for w in t.windows(2) {
            prop_assert!(scr.cartesian.segment_free(w[0], w[1]));
        }
        prop_assert!(length(&t) <= (b - a).norm() + (c - b).norm() + 1e-9);
        if let Some((_, exact)) = shortest_path(&scr.cartesian, a, c) {
            prop_assert!(length(&t) >= exact - 1e-9);
        }
    }
}

#[test]
fn thesis_relaxation_shortens_and_stays_free() {
    for seed in 0..6u64 {
        let objs = clutter(seed, 10, 50.0);
        let scr = screen(&objs, 50.0, 1.0);
        let planner = Planner::new(scr.clone()).unwrap();
        let mut rng = Rng(seed + 3);
        let (s, g) = (free_point(&mut rng, &scr, 50.0, 1.5), free_point(&mut rng, &scr, 50.0, 1.5));
        let none = planner.find(&Query::new(s, g).tighten(Tighten::None)).unwrap();
        let thesis = planner.find(&Query::new(s, g).tighten(Tighten::Thesis)).unwrap();
        let exact = planner.find(&Query::new(s, g)).unwrap();
        let (_, vg) = shortest_path(&scr.cartesian, s, g).unwrap();
        let (n, t, e) = (none[0].length, thesis[0].length, exact[0].length);
        assert!(t <= n + 1e-9 && e <= t + 1e-9, "seed {seed}: none {n} thesis {t} exact {e}");
        assert!(e >= vg - 1e-9);
        for w in thesis[0].points.windows(2) {
            assert!(scr.cartesian.segment_free(w[0], w[1]), "seed {seed}: thesis rope crosses");
        }
    }
}

/// Figure V.13: a zig-zag of corridors. The skeletal path is far longer than the taut one,
/// which runs straight from corner to corner.
#[test]
fn zigzag_corridors_tighten_onto_their_corners() {
    let bar = |x: f64, y0: f64, y1: f64| vec![P2::new(x, y0), P2::new(x + 2.0, y0), P2::new(x + 2.0, y1), P2::new(x, y1)];
    // The bars run past the window's edge: flush with it they would leave a gap of zero
    // width that the Cartesian test (touching is not crossing) lets a path through.
    let objs = vec![("w1".to_string(), bar(8.0, -1.0, 30.0)), ("w2".to_string(), bar(18.0, 10.0, 41.0)), ("w3".to_string(), bar(28.0, -1.0, 30.0))];
    let scr = screen(&objs, 40.0, 1.0);
    let (s, g) = (P2::new(3.0, 3.0), P2::new(37.0, 37.0));
    let r = &Planner::new(scr.clone()).unwrap().find(&Query::new(s, g)).unwrap()[0];
    let (_, vg) = shortest_path(&scr.cartesian, s, g).unwrap();
    assert!((r.length - vg).abs() < 1e-9, "taut {} vs exact {vg}: {:?}\nlaid {:?}", r.length, r.points, r.laid);
    assert!(r.skeletal_length > r.length + 5.0);
    assert!(r.points.contains(&P2::new(10.0, 30.0)) && r.points.contains(&P2::new(18.0, 10.0)), "{:?}", r.points);
    assert_eq!(r.steps.iter().filter(|s| matches!(s, utak_shape::describe::Step::Turn { .. })).count(), r.points.len() - 2);
}

/// The exact tightening first straightens the laid rope inside free discs (each cell's
/// clearance round its centre); that changes nothing it ends with. On cluttered rooms seen
/// through turned windows at several resolutions, every route's taut string is, point for
/// point, the tightening of its whole laid rope.
#[test]
fn straightening_in_free_discs_first_ends_on_the_same_taut_string() {
    use utak_shape::screen::{Screen, Window};
    let mut routes = 0;
    for seed in 0..8u64 {
        let size = 50.0;
        let objs = clutter(seed, 12, size);
        let (turn, res): (f64, f64) = ([0.0, 0.3, -0.7, 1.1][seed as usize % 4], [1.0, 2.0, 0.7][seed as usize % 3]);
        // A window round the room's centre, turned, a little larger than the room.
        let c = P2::new(size / 2.0, size / 2.0);
        let e = P2::new(turn.cos(), -turn.sin()) * (0.55 * size);
        let n = P2::new(turn.sin(), turn.cos()) * (0.55 * size);
        let win = Window::new(c - e - n, 1.1 * size, 1.1 * size, turn, res);
        let scr = Screen::from_polygons(&objs, win).unwrap();
        let planner = Planner::new(scr.clone()).unwrap();
        let mut rng = Rng(seed + 77);
        for _ in 0..4 {
            let (s, g) = (free_point(&mut rng, &scr, size, 1.0), free_point(&mut rng, &scr, size, 1.0));
            for r in planner.find(&Query::new(s, g).k(3).describe(false)).unwrap() {
                assert_eq!(r.points, tighten_exact(&r.laid, &scr.cartesian), "seed {seed}");
                routes += 1;
            }
        }
    }
    assert!(routes >= 60, "only {routes} routes");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Straightened inside discs that hold no material (radius: the Cartesian distance to
    /// the nearest obstacle), a free slack path stays free and tightens as before.
    #[test]
    fn straightening_inside_free_discs_keeps_paths_free_and_their_class(seed in 0u64..10_000) {
        use utak_shape::rope::straighten_in_discs;
        let objs = clutter(seed, 6, 40.0);
        let scr = screen(&objs, 40.0, 1.0);
        let mut rng = Rng(seed);
        // A free random walk of short steps.
        let mut p = vec![free_point(&mut rng, &scr, 40.0, 0.5)];
        while p.len() < 60 {
            let last = *p.last().unwrap();
            let q = last + P2::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
            if scr.cartesian.distance(q) > 0.1 && scr.cartesian.segment_free(last, q) {
                p.push(q);
            }
        }
        let straight = straighten_in_discs(&p, |s| scr.cartesian.distance(p[s]));
        prop_assert!(straight.len() < p.len());
        prop_assert_eq!((straight[0], *straight.last().unwrap()), (p[0], *p.last().unwrap()));
        for w in straight.windows(2) {
            prop_assert!(scr.cartesian.segment_free(w[0], w[1]));
        }
        prop_assert_eq!(tighten_exact(&straight, &scr.cartesian), tighten_exact(&p, &scr.cartesian));
    }
}
