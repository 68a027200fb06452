//! Integration tests: Utak's slides through and onto vertices.
//!
//! A point has no area, so its contacts are measure-zero events wherever a path meets a
//! polygon's vertex: it may pass exactly through one, end exactly on one, start on one and
//! leave along a side or along an inner diagonal of the shape's triangulation, run along a
//! side. The soak (BENCHMARKS.md, "Soak run") found Utak ending inside objects in exactly
//! these cases (`exact` with `min_gap = 0`, `focus`). Here random slides, many aimed exactly
//! at vertices or through them, from random free points in random and grid-aligned worlds,
//! in every mode, must never leave Utak inside an object or outside the verge, by an
//! independent point-in-polygon test.

use crate::digital_oracle::{deep, free_point, random_world, room, Rng};
use proptest::prelude::*;
use utak_tabletop::geom::P2;
use utak_tabletop::world::{ObjectSpec, WorldSpec};
use utak_tabletop::{Config, Mode, Tabletop};

/// Depth of `p` inside the simple polygon `ring` (crossing number, then the distance to its
/// boundary), `0` outside or on it. Shares nothing with the crate's own tests.
fn depth(ring: &[P2], p: P2) -> f64 {
    let n = ring.len();
    let mut inside = false;
    let mut dist = f64::INFINITY;
    for k in 0..n {
        let (a, b) = (ring[k], ring[(k + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
        let e = b - a;
        let s = ((p - a).dot(e) / e.dot(e)).clamp(0.0, 1.0);
        dist = dist.min((a + e * s - p).norm());
    }
    if inside {
        dist
    } else {
        0.0
    }
}

/// A grid-aligned world on 20 x 20: rectangles with integer corners, diamonds (edges at 45
/// degrees through grid corners), L-shapes (a reflex vertex), all fixed in the digital modes
/// (where a movable object's polygon may hold Utak in his own square: the OVERLAY case).
fn aligned_objects(rng: &mut Rng, movable_ok: bool) -> Vec<ObjectSpec> {
    let mut out: Vec<ObjectSpec> = Vec::new();
    let mut boxes: Vec<[f64; 4]> = Vec::new();
    for _ in 0..40 {
        if out.len() >= 5 {
            break;
        }
        let (x, y) = (2.0 + rng.below(14) as f64, 2.0 + rng.below(14) as f64);
        let (w, h) = (1.0 + rng.below(3) as f64, 1.0 + rng.below(3) as f64);
        let poly: Vec<P2> = match rng.below(3) {
            0 => vec![P2::new(x, y), P2::new(x + w, y), P2::new(x + w, y + h), P2::new(x, y + h)],
            1 => {
                let s = w.min(h);
                vec![P2::new(x + s, y), P2::new(x + 2.0 * s, y + s), P2::new(x + s, y + 2.0 * s), P2::new(x, y + s)]
            }
            _ => vec![P2::new(x, y), P2::new(x + 2.0, y), P2::new(x + 2.0, y + 1.0), P2::new(x + 1.0, y + 1.0), P2::new(x + 1.0, y + 2.0), P2::new(x, y + 2.0)],
        };
        let bb = poly.iter().fold([f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY], |b, p| {
            [b[0].min(p.x), b[1].min(p.y), b[2].max(p.x), b[3].max(p.y)]
        });
        // A free square all round each object, so the worlds always load.
        if bb[2] > 18.0 || bb[3] > 18.0 || boxes.iter().any(|o| bb[0] <= o[2] + 1.0 && o[0] <= bb[2] + 1.0 && bb[1] <= o[3] + 1.0 && o[1] <= bb[3] + 1.0) {
            continue;
        }
        boxes.push(bb);
        let k = out.len();
        out.push(ObjectSpec { name: format!("a{k}"), colour: (b'C' + k as u8) as char, movable: movable_ok && rng.chance(0.7), polygon: poly });
    }
    out
}

/// The world, Utak's start and the tabletop for one case.
fn case_world(rng: &mut Rng, cfg: &Config, aligned: bool) -> Option<Tabletop> {
    let digital = !cfg.mode.is_cartesian();
    let (w, h) = (20usize, 20usize);
    let (verge, mut objects) = if aligned {
        (room(w, h), aligned_objects(rng, !digital))
    } else {
        let n = 3 + rng.below(5);
        random_world(rng, w, h, n)
    };
    if digital {
        objects.iter_mut().for_each(|o| o.movable = false);
    }
    for _ in 0..20 {
        let mut p = free_point(rng, &verge, &objects, w, h);
        if aligned && rng.chance(0.6) {
            // On quarter positions (grid lines and the diagonals through grid corners).
            p = P2::new((p.x * 4.0).round() / 4.0, (p.y * 4.0).round() / 4.0);
        }
        let spec = WorldSpec { width: w, height: h, verge: verge.clone(), objects: objects.clone(), utak: p, heading: 0.0 };
        if let Ok(t) = Tabletop::new(&spec, cfg.clone()) {
            return Some(t);
        }
    }
    None
}

/// A slide `(d, dir)` from where Utak stands: aimed exactly at a vertex (ending on it, or
/// through it), along a side's direction, a compass word, or anywhere.
fn random_slide(rng: &mut Rng, t: &Tabletop) -> (f64, f64) {
    let p = t.utak();
    let mut rings: Vec<&[P2]> = t.bodies().iter().map(|b| b.current()).collect();
    rings.push(t.verge());
    let ring = rings[rng.below(rings.len())];
    let k = rng.below(ring.len());
    let (v, next) = (ring[k], ring[(k + 1) % ring.len()]);
    let bearing = |a: P2| a.x.atan2(a.y);
    match rng.below(6) {
        0 | 1 => {
            let a = v - p;
            let d = a.norm();
            let over = if rng.chance(0.5) { 1.0 } else { 1.0 + rng.range(0.0, 2.0) };
            (d * over, bearing(a))
        }
        2 => {
            let e = next - v;
            (rng.range(0.2, 12.0), bearing(if rng.chance(0.5) { e } else { -e }))
        }
        3 => (rng.range(-12.0, 12.0), rng.below(8) as f64 * std::f64::consts::FRAC_PI_4),
        4 => {
            // From the vertex's square corner diagonals: exact through grid corners.
            (rng.range(0.1, 15.0), (2 * rng.below(4) + 1) as f64 * std::f64::consts::FRAC_PI_4)
        }
        _ => (rng.range(-12.0, 12.0), rng.range(0.0, std::f64::consts::TAU)),
    }
}

/// Utak inside an object or outside the verge (deeper than 1e-9), described.
fn fault(t: &Tabletop) -> Option<String> {
    let p = t.utak();
    for (k, b) in t.bodies().iter().enumerate() {
        let dd = depth(b.current(), p);
        if dd > 1e-9 {
            return Some(format!("Utak at {p:?} is {dd:e} inside object {k} {:?}", b.current()));
        }
    }
    let n = t.verge().len();
    let on_or_in = depth(t.verge(), p) > 0.0
        || (0..n).any(|k| utak_tabletop::geom::point_segment_distance(p, t.verge()[k], t.verge()[(k + 1) % n]) <= 1e-9);
    (!on_or_in).then(|| format!("Utak at {p:?} is outside the verge"))
}

fn mode_config(mode: u8, eps: u8, gap: u8, levels: u8) -> Config {
    let mode = [Mode::Digital, Mode::Thesis1979, Mode::Exact, Mode::Focus][mode as usize % 4];
    let epsilon = [0.01, 0.001, 0.0002, 0.05][eps as usize % 4];
    let min_gap = [0.0, 0.02, 0.0, 0.1][gap as usize % 4];
    let focus_levels = [7, 0, 1, 3, 10][levels as usize % 5];
    Config { mode, epsilon, min_gap, focus_levels, ..Config::default() }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 160 * deep() as u32,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x7e47_e0c5),
        ..ProptestConfig::default()
    })]

    /// Random slides (a third aimed exactly at a vertex, ending on it or passing through it)
    /// from random free points in random and grid-aligned worlds: Utak is never inside an
    /// object nor outside the verge after any of them, in any mode and with any epsilon,
    /// min_gap and focus depth.
    #[test]
    fn slides_never_end_inside_an_object(
        seed in any::<u64>(), mode in 0u8..4, eps in 0u8..4, gap in 0u8..4, levels in 0u8..5, aligned in any::<bool>(),
    ) {
        let cfg = mode_config(mode, eps, gap, levels);
        let mut rng = Rng::new(seed);
        let Some(mut t) = case_world(&mut rng, &cfg, aligned) else { return Ok(()) };
        for step in 0..60 {
            let (d, dir) = random_slide(&mut rng, &t);
            let before = t.utak();
            let r = t.slide(d, dir).unwrap();
            if let Some(f) = fault(&t) {
                prop_assert!(false, "{} (eps {}, min_gap {}, levels {}) step {step}: slide({d:?}, {dir:?}) from {before:?} -> {r:?}: {f}",
                    cfg.mode.name(), cfg.epsilon, cfg.min_gap, cfg.focus_levels);
            }
        }
    }
}
