//! Loading large polygons: the simple-polygon check (a Shamos-Hoey sweep), the digital
//! representation, the triangulation and the whole `Tabletop::new`, for a star with long
//! spikes, a comb with many teeth and a circle of 10^4 and 10^5 vertices on a 2048 x 2048
//! TABLE; and the O(n^2) all-pairs check it replaced, at 10^4.
//! Run: `cargo bench -p utak-tabletop --bench polygons`.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use utak_tabletop::geom::P2;
use utak_tabletop::world::{ObjectSpec, WorldSpec};
use utak_tabletop::{digital, simple, triangulate, Config, Tabletop};

fn star(n: usize) -> Vec<P2> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            let r = if k % 2 == 0 { 1000.0 } else { 20.0 };
            P2::new(1024.0 + r * a.cos(), 1024.0 + r * a.sin())
        })
        .collect()
}

fn comb(n: usize) -> Vec<P2> {
    let teeth = (n - 2) / 4;
    let dx = 2000.0 / teeth as f64;
    let mut v = vec![P2::new(10.0, 10.0)];
    for t in 0..teeth {
        let x = 10.0 + t as f64 * dx;
        let top = 780.0 + 750.0 * ((t * 7919) % 1000) as f64 / 1000.0;
        v.extend([P2::new(x, 30.0), P2::new(x, top), P2::new(x + dx / 2.0, top), P2::new(x + dx / 2.0, 30.0)]);
    }
    v.extend([P2::new(2010.0, 30.0), P2::new(2010.0, 10.0)]);
    v
}

fn circle(n: usize) -> Vec<P2> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            P2::new(1024.0 + 1000.0 * a.cos(), 1024.0 + 1000.0 * a.sin())
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("polygons");
    g.sample_size(10);
    for n in [10_000, 100_000] {
        for (name, poly) in [("star", star(n)), ("comb", comb(n)), ("circle", circle(n))] {
            g.bench_function(format!("simple_polygon_fault/{name} {n}"), |b| b.iter(|| black_box(simple::simple_polygon_fault(&poly))));
            g.bench_function(format!("digitize/{name} {n}"), |b| {
                b.iter(|| {
                    let mut k = 0usize;
                    digital::digitize(&[&poly[..]], 2048, 2048, |_, _| k += 1);
                    black_box(k)
                })
            });
            g.bench_function(format!("triangulate/{name} {n}"), |b| b.iter(|| black_box(triangulate::triangle_indices(&poly))));
            let mut w = WorldSpec::room(2048, 2048, P2::new(1.5, 2040.5));
            w.objects.push(ObjectSpec { name: "big".into(), colour: 'A', movable: false, polygon: poly.clone() });
            g.bench_function(format!("Tabletop::new/{name} {n}"), |b| b.iter(|| black_box(Tabletop::new(&w, Config::default()).unwrap())));
        }
    }
    let poly = circle(10_000);
    g.bench_function("all pairs (the old check)/circle 10000", |b| b.iter(|| black_box(simple::simple_polygon_fault_brute(&poly))));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
