//! Actions per second in Rust: slide, pushto and turn on the L world of figure III.14 and on
//! a 1024 x 1024 TABLE with 200 objects. Run: `cargo bench -p utak-tabletop --bench actions`.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use utak_tabletop::geom::P2;
use utak_tabletop::world::{ObjectSpec, WorldSpec};
use utak_tabletop::{scenes, ActionResult, Config, Grasp, Mode, Tabletop};

fn l_world() -> WorldSpec {
    let mut w = WorldSpec::room(48, 48, P2::new(9.5, 9.5));
    let pts = [(10.0, 10.0), (16.0, 10.0), (16.0, 12.0), (12.0, 12.0), (12.0, 17.0), (10.0, 17.0)];
    w.objects.push(ObjectSpec { name: "L".into(), colour: 'A', movable: true, polygon: pts.iter().map(|&(x, y)| P2::new(x, y)).collect() });
    w
}

/// Time `act(t, amount)` with the amount's sign alternating, so the state stays bounded.
fn alternate(c: &mut Criterion, name: &str, start: &Tabletop, amount: f64, act: fn(&mut Tabletop, f64) -> ActionResult) {
    c.bench_function(name, |b| {
        let mut t = start.clone();
        let mut k = 0u32;
        b.iter(|| {
            k += 1;
            black_box(act(&mut t, if k % 2 == 0 { amount } else { -amount }))
        })
    });
}

fn bench(c: &mut Criterion) {
    for mode in [Mode::Digital, Mode::Exact] {
        let cfg = Config { mode, ..Config::default() };
        let m = mode.name();
        for (scene, world, slide) in [("L world", l_world(), 5.0), ("1024^2, 200 objects", scenes::cluttered(1024, 200, 1), 20.0)] {
            let free = Tabletop::new(&world, cfg.clone()).unwrap();
            alternate(c, &format!("{m}/slide {slide} ({scene})"), &free, slide, |t, d| t.slide(d, 3.7).unwrap());
            let mut held = free.clone();
            held.hold(Grasp::Any).unwrap();
            held.pushto(6.0, 0.0).unwrap();
            alternate(c, &format!("{m}/pushto 2 ({scene})"), &held, 2.0, |t, d| t.pushto(d, 1.2).unwrap());
            alternate(c, &format!("{m}/turn 30 deg ({scene})"), &held, 30f64.to_radians(), |t, a| t.turn(a).unwrap());
        }
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);
