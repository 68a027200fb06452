//! Actions per second in Rust: slide, pushto and turn on the predefined-like L world and on
//! a 1024 x 1024 TABLE with 200 objects. Run: `cargo bench -p utak-tabletop --bench actions`.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use utak_tabletop::geom::P2;
use utak_tabletop::world::{ObjectSpec, WorldSpec};
use utak_tabletop::{scenes, Config, Grasp, Mode, Tabletop};

fn l_world() -> WorldSpec {
    let mut w = WorldSpec::room(48, 48, P2::new(9.5, 9.5));
    let pts = [(10.0, 10.0), (16.0, 10.0), (16.0, 12.0), (12.0, 12.0), (12.0, 17.0), (10.0, 17.0)];
    w.objects.push(ObjectSpec { name: "L".into(), colour: 'A', movable: true, polygon: pts.iter().map(|&(x, y)| P2::new(x, y)).collect() });
    w
}

fn bench(c: &mut Criterion) {
    for mode in [Mode::Digital, Mode::Exact] {
        let cfg = Config { mode, ..Config::default() };
        let base = Tabletop::new(&l_world(), cfg.clone()).unwrap();
        c.bench_function(&format!("{}/slide 5 (L world)", mode.name()), |b| {
            let mut t = base.clone();
            let mut k = 0u32;
            b.iter(|| {
                k += 1;
                // Back and forth so the state stays bounded.
                black_box(t.slide(if k % 2 == 0 { 5.0 } else { -5.0 }, 0.3).unwrap())
            })
        });
        let mut held = base.clone();
        held.hold(Grasp::Any).unwrap();
        held.pushto(6.0, 0.0).unwrap();
        c.bench_function(&format!("{}/pushto 2 (L world)", mode.name()), |b| {
            let mut t = held.clone();
            let mut k = 0u32;
            b.iter(|| {
                k += 1;
                black_box(t.pushto(if k % 2 == 0 { 2.0 } else { -2.0 }, 1.2).unwrap())
            })
        });
        c.bench_function(&format!("{}/turn 30 deg (L world)", mode.name()), |b| {
            let mut t = held.clone();
            let mut k = 0u32;
            b.iter(|| {
                k += 1;
                black_box(t.turn(if k % 2 == 0 { 0.5236 } else { -0.5236 }).unwrap())
            })
        });
        let big = Tabletop::new(&scenes::cluttered(1024, 200, 1), cfg).unwrap();
        c.bench_function(&format!("{}/slide 20 (1024^2, 200 objects)", mode.name()), |b| {
            let mut t = big.clone();
            let mut k = 0u32;
            b.iter(|| {
                k += 1;
                black_box(t.slide(if k % 2 == 0 { 20.0 } else { -20.0 }, 3.7).unwrap())
            })
        });
        let mut big_held = big.clone();
        big_held.hold(Grasp::Any).unwrap();
        c.bench_function(&format!("{}/pushto 2 (1024^2, 200 objects)", mode.name()), |b| {
            let mut t = big_held.clone();
            let mut k = 0u32;
            b.iter(|| {
                k += 1;
                black_box(t.pushto(if k % 2 == 0 { 2.0 } else { -2.0 }, 1.2).unwrap())
            })
        });
        c.bench_function(&format!("{}/turn 30 deg (1024^2, 200 objects)", mode.name()), |b| {
            let mut t = big_held.clone();
            let mut k = 0u32;
            b.iter(|| {
                k += 1;
                black_box(t.turn(if k % 2 == 0 { 0.5236 } else { -0.5236 }).unwrap())
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);
