//! Retinal and tactile impressions per second in Rust: Utak in the L world of figure III.14,
//! at a TABLE corner (the window mostly off the TABLE), and on a 1024 x 1024 TABLE with 200
//! objects. Run: `cargo bench -p utak-tabletop --bench senses`.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use utak_tabletop::geom::P2;
use utak_tabletop::senses::retina::RetinalImpression;
use utak_tabletop::world::{ObjectSpec, WorldSpec};
use utak_tabletop::{scenes, Config, Tabletop};

fn l_world(utak: P2) -> WorldSpec {
    let mut w = WorldSpec::room(48, 48, utak);
    let pts = [(10.0, 10.0), (16.0, 10.0), (16.0, 12.0), (12.0, 12.0), (12.0, 17.0), (10.0, 17.0)];
    w.objects.push(ObjectSpec { name: "L".into(), colour: 'A', movable: true, polygon: pts.iter().map(|&(x, y)| P2::new(x, y)).collect() });
    w
}

fn bench(c: &mut Criterion) {
    let centre = Tabletop::new(&l_world(P2::new(9.5, 9.5)), Config::default()).unwrap();
    let corner = Tabletop::new(&l_world(P2::new(1.5, 1.5)), Config::default()).unwrap();
    let big = Tabletop::new(&scenes::cluttered(1024, 200, 1), Config::default()).unwrap();
    for (name, t) in [("L world", &centre), ("L world, Utak at the corner", &corner), ("1024^2, 200 objects", &big)] {
        c.bench_function(&format!("retina ({name})"), |b| b.iter(|| black_box(black_box(t).retina())));
    }
    // A walk of retina_at over the L world's squares: the window moves every call.
    c.bench_function("retina_at, walking the L world", |b| {
        let mut k = 0i64;
        b.iter(|| {
            k = (k + 7) % (48 * 48);
            black_box(centre.retina_at(k % 48, k / 48))
        })
    });
    let rows = centre.retinal_window(9, 9);
    c.bench_function("impression from a window (160 fields)", |b| b.iter(|| black_box(RetinalImpression::from_window(black_box(&rows)))));
    c.bench_function("tactile (L world)", |b| b.iter(|| black_box(black_box(&centre).tactile())));
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);
