//! The profiling examples' scene: a 1024-unit room with 30 seeded hexagonal obstacles.
use utak_shape::P2;

/// The 30 obstacles, named `ob0`..`ob29`.
pub fn room_obstacles() -> Vec<(String, Vec<P2>)> {
    let mut seed = 1u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut objs = Vec::new();
    for k in 0..30 {
        let (cx, cy, r) = (60.0 + 900.0 * rnd(), 60.0 + 900.0 * rnd(), 20.0 + 30.0 * rnd());
        let poly: Vec<P2> = (0..6)
            .map(|m| {
                let a = std::f64::consts::TAU * (m as f64 + 0.3 * rnd()) / 6.0;
                P2::new(cx + r * a.cos(), cy + r * a.sin())
            })
            .collect();
        objs.push((format!("ob{k}"), poly));
    }
    objs
}
