//! Runs the whole skeleton job on the benchmark room repeatedly, for profilers
//! (`perf record`, `valgrind --tool=callgrind`): `cargo run --release -p utak-skeleton
//! --example profile_room -- 1024 20`.
use utak_skeleton::{grid::Grid, Options, Skeleton};

fn room(n: usize) -> Vec<i32> {
    let mut img = vec![0i32; n * n];
    let mut s = 1u64;
    let mut next = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 33) as usize
    };
    for k in 0..12 {
        let (y, x) = (next() % (n - n / 8), next() % (n - n / 8));
        for j in y..y + n / 16 {
            for i in x..x + n / 10 {
                img[j * n + i] = k + 1;
            }
        }
    }
    img
}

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
        edges += sk.pathgraph.edges.len();
        drop(sk);
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!("{n}x{n}: best {:.1} ns/cell ({edges} edges)", best * 1e9 / (n * n) as f64);
}
