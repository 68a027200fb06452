//! Findspace, shortest distance and Voronoi regions against brute force.
use crate::common::*;
use utak_shape::findspace::maximal_circles;
use utak_shape::screen::Window;
use utak_shape::shortest::shortest_distance;
use utak_shape::skeletal::ThesisSkeleton;
use utak_shape::voronoi::regions;
use utak_shape::P2;

#[test]
fn the_largest_maximal_circle_is_the_largest_empty_circle() {
    for seed in 0..6u64 {
        let objs = clutter(seed, 9, 40.0);
        let scr = screen(&objs, 40.0, 2.0);
        // Brute force: the best clearance over a grid finer than the screen's cells.
        let mut best = 0.0f64;
        for a in 0..400 {
            for b in 0..400 {
                best = best.max(scr.cartesian.distance(P2::new(a as f64 * 0.1 + 0.05, b as f64 * 0.1 + 0.05)));
            }
        }
        for top in [maximal_circles(&scr, &ThesisSkeleton::new(&scr).unwrap())[0], maximal_circles(&scr, &ThesisSkeleton::with_bay(&scr, None).unwrap())[0]] {
            assert!(top.radius <= best + 0.08, "seed {seed}: {} beats brute force {best}", top.radius);
            assert!(top.radius >= best - 1e-6, "seed {seed}: found {} but there is room for {best}", top.radius);
            assert!((scr.cartesian.distance(top.centre) - top.radius).abs() < 1e-12);
        }
    }
}

#[test]
fn shortest_distance_equals_brute_force_over_all_edge_pairs() {
    let mut rng = Rng(5);
    for seed in 0..30u64 {
        let objs = clutter(seed, 2, 30.0);
        if objs.len() < 2 {
            continue;
        }
        let (a, b) = (&objs[0].1, &objs[1].1);
        let g = shortest_distance(a, b, 2.0 + 2.0 * rng.unit()).unwrap();
        let mut want = f64::INFINITY;
        for i in 0..a.len() {
            for j in 0..b.len() {
                want = want.min(utak_shape::cartesian::segment_segment_distance(a[i], a[(i + 1) % a.len()], b[j], b[(j + 1) % b.len()]));
            }
        }
        assert!((g.distance - want).abs() < 1e-9, "seed {seed}: {} vs {want}", g.distance);
        assert!(((g.a - g.b).norm() - want).abs() < 1e-9);
        assert!((g.digital - want).abs() < 2.0, "seed {seed}: digital {} vs {want}", g.digital);
    }
}

#[test]
fn voronoi_owner_is_the_nearest_point_cell() {
    let mut rng = Rng(11);
    let pts: Vec<P2> = (0..25).map(|_| P2::new(rng.range(0.0, 60.0), rng.range(0.0, 40.0))).collect();
    let r = regions(&pts, Window::bounds(0.0, 0.0, 60.0, 40.0, 1.0)).unwrap();
    let snapped: Vec<P2> = pts.iter().map(|p| P2::new(p.x.floor() + 0.5, p.y.floor() + 0.5)).collect();
    for j in 0..40 {
        for i in 0..60 {
            let c = P2::new(i as f64 + 0.5, j as f64 + 0.5);
            let d: Vec<f64> = snapped.iter().map(|&q| (q - c).norm()).collect();
            let best = d.iter().cloned().fold(f64::INFINITY, f64::min);
            let own = r.owner[j * 60 + i] as usize;
            assert!((d[own] - best).abs() < 1e-9, "cell ({i}, {j}) given to {own} at {} not {best}", d[own]);
        }
    }
}
