//! Criterion benchmarks of the skeleton, whole and by stage, on the benchmark room of
//! `benchmarks/bench_skeleton.py` (an n x n room with 12 rectangular obstacles).
//!
//! Run: `cargo bench -p utak-skeleton --bench skeleton`
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use utak_skeleton::contact::Contacts;
use utak_skeleton::grid::{Connectivity, Grid};
use utak_skeleton::ridge::HalfGrid;
use utak_skeleton::skel1::Heights;
use utak_skeleton::skel3::RidgePoints;
use utak_skeleton::{skel2, Options, Skeleton};

#[path = "../examples/common/mod.rs"]
mod common;
use common::room;

/// The whole job, pathgraph included (it is built on first use), as the figures in
/// BENCHMARKS.md always measured it.
fn whole(sk: Skeleton) -> Skeleton {
    sk.pathgraph();
    sk
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("skeleton");
    g.sample_size(10);
    for n in [256usize, 1024] {
        let img = room(n);
        g.throughput(Throughput::Elements((n * n) as u64));
        let grid = Grid::from_labels(&img, n, n).unwrap();
        g.bench_with_input(BenchmarkId::new("full skel3", n), &n, |b, _| {
            b.iter(|| whole(Skeleton::compute(grid.clone(), Options::default())))
        });
        // What the whole job runs: heights, contacts and SKEL-3's ridge points in three
        // fused scans (the stages below are the separate, general ones).
        g.bench_with_input(BenchmarkId::new("fused scans", n), &n, |b, _| {
            b.iter(|| RidgePoints::scans(&grid, Connectivity::C8))
        });
        g.bench_with_input(BenchmarkId::new("heights", n), &n, |b, _| {
            b.iter(|| Heights::compute(&grid, Connectivity::C8))
        });
        let h = Heights::compute(&grid, Connectivity::C8);
        g.bench_with_input(BenchmarkId::new("contacts", n), &n, |b, _| {
            b.iter(|| Contacts::compute(&grid, &h, Connectivity::C8))
        });
        let ct = Contacts::compute(&grid, &h, Connectivity::C8);
        let r = skel2::ridge_cells(&grid, &ct);
        let p = RidgePoints::compute(&grid, &ct);
        g.bench_with_input(BenchmarkId::new("ridge points", n), &n, |b, _| {
            b.iter(|| RidgePoints::compute(&grid, &ct))
        });
        g.bench_with_input(BenchmarkId::new("ridge-following", n), &n, |b, _| {
            b.iter(|| {
                let band = utak_skeleton::ridge::coarse(&grid, &h, &r, Some(&p));
                let mut hg = HalfGrid::new(&grid);
                hg.mark(&grid, &band, &r, Some(&p));
                hg.thin(&grid, &h);
                hg
            })
        });
    }
    g.finish();
    // Pruned skeletons where walls are slanted: nearly every ridge point is a step point, so
    // leaving them out (SHAPE's skeleton) spares building and pruning their branches.
    let mut g = c.benchmark_group("pruned, slanted walls");
    g.sample_size(10);
    for n in [256usize, 1024] {
        let img = slanted(n);
        g.throughput(Throughput::Elements((n * n) as u64));
        let grid = Grid::from_labels(&img, n, n).unwrap();
        g.bench_with_input(BenchmarkId::new("compute_pruned", n), &n, |b, _| {
            b.iter(|| whole(Skeleton::compute_pruned(grid.clone(), Options::default(), 4.0)))
        });
        g.bench_with_input(BenchmarkId::new("compute_without_steps", n), &n, |b, _| {
            b.iter(|| whole(Skeleton::compute_without_steps(grid.clone(), Options::default(), 4.0)))
        });
    }
    g.finish();
}

/// An n x n room turned by 0.1 rad with 12 squares turned by 0.3 rad in it.
fn slanted(n: usize) -> Vec<i32> {
    let (c, s) = (0.1f64.cos(), 0.1f64.sin());
    let half = n as f64 / 2.0;
    let mut img: Vec<i32> = (0..n * n)
        .map(|k| {
            let (x, y) = ((k % n) as f64 - half, (k / n) as f64 - half);
            ((x * c + y * s).abs() > 0.45 * n as f64 || (y * c - x * s).abs() > 0.45 * n as f64) as i32
        })
        .collect();
    let (c3, s3) = (0.3f64.cos(), 0.3f64.sin());
    let r = n as f64 / 24.0;
    for k in 0..12 {
        let (cx, cy) = ((0.25 + 0.25 * (k % 3) as f64) * n as f64, (0.2 + 0.2 * (k / 3) as f64) * n as f64);
        for (p, v) in img.iter_mut().enumerate() {
            let (x, y) = ((p % n) as f64 - cx, (p / n) as f64 - cy);
            if (x * c3 + y * s3).abs() < r && (y * c3 - x * s3).abs() < r {
                *v = k + 2;
            }
        }
    }
    img
}

criterion_group!(benches, bench);
criterion_main!(benches);
