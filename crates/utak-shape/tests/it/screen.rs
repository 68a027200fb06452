//! The screen against a brute-force projection: a cell carries an object exactly when a
//! point of the cell's open interior lies inside the polygon.
use crate::common::*;
use proptest::prelude::*;
use utak_shape::screen::{Screen, Window};
use utak_shape::P2;
use utak_tabletop::geom::point_in_ring;

/// Brute force: sample the open cell densely (a grid of interior points) and test them.
fn covers(poly: &[P2], win: &Window, i: usize, j: usize) -> bool {
    let n = 24;
    (0..n).any(|a| {
        (0..n).any(|b| {
            let s = P2::new(i as f64 + (a as f64 + 0.5) / n as f64, j as f64 + (b as f64 + 0.5) / n as f64);
            point_in_ring(poly, win.to_world(s))
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn rotated_window_marks_cells_that_the_polygon_enters(seed in 0u64..1000, rot in -3.2f64..3.2, res in 0.6f64..2.5) {
        let objs = clutter(seed, 3, 30.0);
        let win = Window::new(P2::new(3.0, -2.0), 24.0, 26.0, rot, res);
        let scr = Screen::from_polygons(&objs, win).unwrap();
        for j in 0..scr.height() {
            for i in 0..scr.width() {
                let got = scr.names_at(i, j);
                for (name, poly) in &objs {
                    let want = covers(poly, &win, i, j);
                    // Sampling can miss a sliver the exact rule sees, never the reverse.
                    if want {
                        prop_assert!(got.contains(&name.as_str()), "cell ({i}, {j}) misses {name}");
                    }
                }
            }
        }
    }
}

#[test]
fn a_cell_carries_every_object_on_it_and_the_verge_lies_outside_it() {
    let sq = |x: f64| vec![P2::new(x, 1.0), P2::new(x + 1.0, 1.0), P2::new(x + 1.0, 2.0), P2::new(x, 2.0)];
    let verge = vec![P2::new(0.5, 0.5), P2::new(7.5, 0.5), P2::new(7.5, 5.5), P2::new(0.5, 5.5)];
    let scr = Screen::from_world(&verge, &[("a".into(), sq(2.0)), ("b".into(), sq(2.6))], Window::bounds(0.0, 0.0, 8.0, 6.0, 1.0)).unwrap();
    assert_eq!(scr.names_at(2, 1), vec!["a", "b"]);
    assert_eq!(scr.names_at(3, 1), vec!["b"]);
    assert_eq!(scr.names_at(0, 3), vec!["verge"]);
    assert_eq!(scr.names_at(7, 3), vec!["verge"]);
    assert!(scr.names_at(1, 3).is_empty());
}

#[test]
fn bad_input_is_refused_naming_the_fault() {
    let bow = vec![P2::new(0.0, 0.0), P2::new(2.0, 2.0), P2::new(2.0, 0.0), P2::new(0.0, 2.0)];
    let e = Screen::from_polygons(&[("bow".into(), bow)], Window::bounds(0.0, 0.0, 5.0, 5.0, 1.0)).unwrap_err();
    assert!(e.0.contains("\"bow\": polygon"), "{e}");
    let e = Screen::from_polygons(&[], Window::bounds(0.0, 0.0, 5.0, 5.0, -1.0)).unwrap_err();
    assert!(e.0.contains("resolution"), "{e}");
    let e = Screen::from_polygons(&[], Window::bounds(0.0, 0.0, 1e6, 1e6, 1.0)).unwrap_err();
    assert!(e.0.contains("limit"), "{e}");
}
