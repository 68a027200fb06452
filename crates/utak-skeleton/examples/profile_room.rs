//! Runs the whole skeleton job on the benchmark room repeatedly, for profilers
//! (`perf record`, `valgrind --tool=callgrind`): `cargo run --release -p utak-skeleton
//! --example profile_room -- 1024 20`.
mod common;
use common::room;
use utak_skeleton::{grid::Grid, Options, Skeleton};

fn main() {
    let a: Vec<usize> = std::env::args().skip(1).map(|s| s.parse().expect("a number")).collect();
    let n = a.first().copied().unwrap_or(1024);
    let reps = a.get(1).copied().unwrap_or(10);
    let img = room(n);
    let mut best = f64::INFINITY;
    let mut edges = 0;
    for _ in 0..reps {
        let t = std::time::Instant::now();
        // From the labels each time, as a caller does (the padded grid is part of the job).
        let grid = Grid::from_labels(&img, n, n).unwrap();
        let sk = Skeleton::compute(grid, Options::default());
        edges += sk.pathgraph().edges.len();
        drop(sk);
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!("{n}x{n}: best {:.1} ns/cell ({edges} edges)", best * 1e9 / (n * n) as f64);
}
