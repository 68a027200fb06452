//! Re-projection where two objects touch (IV.4.5).
use crate::common::*;
use utak_shape::pathfind::{Planner, Query};
use utak_shape::P2;

/// Two blocks 0.4 apart share a column of cells on the unit screen:
///
/// ```text
///   aaaa|bbbb      the gap (|) is narrower than a cell
///   aaaa|bbbb
/// ```
/// Re-projected 9 times finer the gap opens, and the route runs straight through it.
#[test]
fn gap_narrower_than_a_cell_is_found_by_reprojection() {
    let a = vec![P2::new(2.0, 0.0), P2::new(5.3, 0.0), P2::new(5.3, 10.0), P2::new(2.0, 10.0)];
    let b = vec![P2::new(5.7, 0.0), P2::new(9.0, 0.0), P2::new(9.0, 10.0), P2::new(5.7, 10.0)];
    let objs = vec![("a".to_string(), a), ("b".to_string(), b)];
    let scr = utak_shape::screen::Screen::from_polygons(&objs, utak_shape::screen::Window::bounds(0.0, -6.0, 11.0, 16.0, 1.0)).unwrap();
    let q = Query::new(P2::new(5.5, -4.0), P2::new(5.5, 14.0)).k(3);
    let coarse = Planner::new(scr.clone()).unwrap().find(&q).unwrap();
    let planner = Planner::new(scr.clone()).unwrap().with_passages(9);

    let fine = planner.find(&q).unwrap();
    for r in &fine {

        for w in r.points.windows(2) {
            assert!(scr.cartesian.segment_free(w[0], w[1]));
        }
    }
    assert!(coarse[0].length > 20.0);
    assert!((fine[0].length - 18.0).abs() < 1e-9, "{}", fine[0].length);
    let _ = clutter;
}
