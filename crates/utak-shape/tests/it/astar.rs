//! A* against Dijkstra on the same network, and the bucket of figure V.2.
use crate::common::*;
use std::collections::BinaryHeap;
use utak_shape::astar::{search, Heuristic};

fn dijkstra(blocked: &[bool], w: usize, h: usize, s: (usize, usize), t: (usize, usize)) -> f64 {
    let free = |i: i64, j: i64| i >= 0 && j >= 0 && (i as usize) < w && (j as usize) < h && !blocked[j as usize * w + i as usize];
    let mut d = vec![f64::INFINITY; w * h];
    let mut heap = BinaryHeap::new();
    d[s.1 * w + s.0] = 0.0;
    heap.push(std::cmp::Reverse((0u64, s.1 * w + s.0)));
    while let Some(std::cmp::Reverse((bits, c))) = heap.pop() {
        let dc = f64::from_bits(bits);
        if dc > d[c] {
            continue;
        }
        let (i, j) = ((c % w) as i64, (c / w) as i64);
        for di in -1..=1i64 {
            for dj in -1..=1i64 {
                if (di, dj) == (0, 0) || !free(i + di, j + dj) || (di != 0 && dj != 0 && !free(i + di, j) && !free(i, j + dj)) {
                    continue;
                }
                let m = (j + dj) as usize * w + (i + di) as usize;
                let nd = dc + if di != 0 && dj != 0 { std::f64::consts::SQRT_2 } else { 1.0 };
                if nd < d[m] {
                    d[m] = nd;
                    heap.push(std::cmp::Reverse((nd.to_bits(), m)));
                }
            }
        }
    }
    d[t.1 * w + t.0]
}

#[test]
fn astar_lengths_equal_dijkstra_on_random_screens() {
    for seed in 0..10u64 {
        let scr = screen(&clutter(seed, 10, 50.0), 50.0, 1.0);
        let blocked = scr.blocked();
        let mut rng = Rng(seed);
        for _ in 0..4 {
            let s = scr.cell_of(free_point(&mut rng, &scr, 50.0, 1.5)).unwrap();
            let t = scr.cell_of(free_point(&mut rng, &scr, 50.0, 1.5)).unwrap();
            let want = dijkstra(&blocked, 50, 50, s, t);
            for hh in [Heuristic::Euclidean, Heuristic::Octile] {
                let r = search(&blocked, 50, 50, s, t, hh, false);
                assert!((r.length - want).abs() < 1e-9, "seed {seed}: A* {} vs Dijkstra {want}", r.length);
                let cells = r.cells.unwrap();
                assert_eq!((cells[0], *cells.last().unwrap()), (s, t));
                assert!(cells.iter().all(|&(i, j)| !blocked[j * 50 + i]));
            }
        }
    }
}

/// Figure V.2: a bucket (a U open away from the goal) in front of the start. A* fills the
/// bucket before it overflows, so it expands many more nodes than the path has cells.
///
/// ```text
///   #.......#
///   #...S...#      D far above
///   #########
/// ```
#[test]
fn bucket_phenomenon_expands_the_whole_bucket() {
    let (w, h) = (60usize, 60usize);
    let mut blocked = vec![false; w * h];
    for i in 15..45 {
        blocked[40 * w + i] = true; // the bucket's bottom faces the goal
    }
    for j in 10..=40 {
        blocked[j * w + 15] = true;
        blocked[j * w + 44] = true;
    }
    let r = search(&blocked, w, h, (30, 20), (30, 55), Heuristic::Euclidean, true);
    let cells = r.cells.unwrap().len();
    let inside = (16..44).count() * (11..40).count();
    assert!(r.expanded > inside / 2, "expanded {} of a bucket of {inside}", r.expanded);
    assert!(r.expanded > 5 * cells, "expanded {} for a path of {cells}", r.expanded);
}

/// The search's arrays are kept between searches on a thread: searches on screens of
/// different sizes, one after another (a small one after a large one sees the large one's
/// stale cells), each give Dijkstra's length and the same answer as a first search would.
#[test]
fn searches_one_after_another_on_screens_of_any_size_forget_the_ones_before() {
    let sizes = [60.0, 20.0, 45.0, 20.0, 60.0];
    let mut first = Vec::new();
    for round in 0..2 {
        for (k, &size) in sizes.iter().enumerate() {
            let scr = screen(&clutter(k as u64, 8, size), size, 1.0);
            let (w, h) = (scr.width(), scr.height());
            let blocked = scr.blocked();
            let mut rng = Rng(k as u64 + 100);
            let s = scr.cell_of(free_point(&mut rng, &scr, size, 1.5)).unwrap();
            let t = scr.cell_of(free_point(&mut rng, &scr, size, 1.5)).unwrap();
            let r = search(&blocked, w, h, s, t, Heuristic::Octile, true);
            assert!((r.length - dijkstra(&blocked, w, h, s, t)).abs() < 1e-9, "screen {k}, round {round}");
            if round == 0 {
                first.push(r);
            } else {
                assert_eq!(r, first[k], "screen {k}: the same search gives the same answer");
            }
        }
    }
}
