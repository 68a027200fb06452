//! Shared scenes: seeded random cluttered rooms.
use utak_shape::screen::{Screen, Window};
use utak_shape::P2;

/// The seeded generator the simulator's scenes use (SplitMix64).
pub use utak_tabletop::scenes::SplitMix as Rng;

/// `n` random convex polygons (5-7 sided, radius 2-6) in a `size x size` room, kept apart.
pub fn clutter(seed: u64, n: usize, size: f64) -> Vec<(String, Vec<P2>)> {
    let mut rng = Rng(seed);
    let mut out: Vec<(String, Vec<P2>)> = Vec::new();
    let mut centres: Vec<(P2, f64)> = Vec::new();
    let mut tries = 0;
    while out.len() < n && tries < 10_000 {
        tries += 1;
        let r = rng.range(0.06, 0.14) * size / 2.5;
        let c = P2::new(rng.range(r + 2.0, size - r - 2.0), rng.range(r + 2.0, size - r - 2.0));
        if centres.iter().any(|&(d, s)| (d - c).norm() < r + s + 2.5) {
            continue;
        }
        let k = 5 + (rng.next_u64() % 3) as usize;
        let phase = rng.range(0.0, 1.0);
        let poly: Vec<P2> = (0..k)
            .map(|m| {
                let a = std::f64::consts::TAU * (m as f64 + phase + 0.3 * rng.unit()) / k as f64;
                c + P2::new(a.cos(), a.sin()) * (r * rng.range(0.7, 1.0))
            })
            .collect();
        centres.push((c, r));
        out.push((format!("ob{}", out.len() + 1), poly));
    }
    out
}

pub fn screen(objs: &[(String, Vec<P2>)], size: f64, res: f64) -> Screen {
    Screen::from_polygons(objs, Window::bounds(0.0, 0.0, size, size, res)).unwrap()
}

/// A free point (Cartesian clearance at least `margin`).
pub fn free_point(rng: &mut Rng, scr: &Screen, size: f64, margin: f64) -> P2 {
    loop {
        let p = P2::new(rng.range(1.0, size - 1.0), rng.range(1.0, size - 1.0));
        if scr.cartesian.distance(p) >= margin {
            return p;
        }
    }
}
