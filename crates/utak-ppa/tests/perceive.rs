//! The perceiver against the truth: a walk through seeded cluttered rooms, the perceiver fed
//! only graylevels, field geometry, touch and achieved amounts.

use utak_ppa::perceiver::{Method, Perceiver};
use utak_tabletop::scenes::{cluttered, SplitMix};
use utak_tabletop::senses::RETINAL_FIELDS;
use utak_tabletop::{Config, Tabletop};

fn fields() -> Vec<[i64; 3]> {
    RETINAL_FIELDS
        .iter()
        .map(|f| [f.dx as i64, f.dy as i64, f.size as i64])
        .collect()
}

struct Run {
    /// squares seen in a 1x1 field: wrong beliefs
    exact_wrong: usize,
    exact_total: usize,
    /// IoU over squares a 1x1 or 2x2 field covered
    iou_fine: f64,
}

fn walk(seed: u64, method: Method, steps: usize) -> Run {
    let spec = cluttered(48, 7, seed);
    let mut t = Tabletop::new(&spec, Config::default()).unwrap();
    let start = t.utak_square();
    let mut p = Perceiver::new(method, (0.0, 0.0));
    let fs = fields();
    let mut rng = SplitMix(seed ^ 0xABCD);
    let mut fine = std::collections::BTreeSet::new();
    let mut exact = std::collections::BTreeSet::new();
    let (mut wrong, mut rivals_max) = (0, 0);
    for step in 0..steps {
        let felt = t.tactile().map(|c| c != b'.');
        let r = p.perceive(&t.retina().levels, &fs, Some(felt)).unwrap();
        let (ui, uj) = t.utak_square();
        let truth = ((ui - start.0) as i32, (uj - start.1) as i32);
        let mut held: Vec<(i32, i32)> = p.rivals.iter().map(|q| q.square).collect();
        held.push(r.square);
        assert!(
            held.contains(&truth),
            "seed {seed} step {step}: no hypothesis at {truth:?} ({held:?})"
        );
        wrong += (r.square != truth) as usize;
        rivals_max = rivals_max.max(p.rivals.len());
        for f in RETINAL_FIELDS.iter() {
            for (a, b) in (utak_ppa::fields::Field {
                dx: f.dx,
                dy: f.dy,
                size: f.size,
            })
            .squares()
            {
                let s = (r.square.0 + a, r.square.1 + b);
                if f.size <= 2 {
                    fine.insert(s);
                }
                if f.size == 1 {
                    exact.insert(s);
                }
            }
        }
        let dir = rng.range(0.0, std::f64::consts::TAU);
        let d = rng.range(1.0, 9.0);
        let a = t.slide(d, dir).unwrap();
        p.moved(a.achieved, a.direction);
        if a.response == utak_tabletop::Response::Hit {
            p.halt(a.direction);
        }
    }
    let truth = |s: (i32, i32)| {
        let (i, j) = (s.0 as i64 + start.0, s.1 as i64 + start.1);
        (i, j) != t.utak_square() && t.occupied(i, j)
    };
    let exact_wrong = exact
        .iter()
        .filter(|&&s| {
            p.believed(s.0, s.1) != truth(s)
                && s != (
                    t.utak_square().0 as i32 - start.0 as i32,
                    t.utak_square().1 as i32 - start.1 as i32,
                )
        })
        .count();
    let (mut inter, mut union) = (0, 0);
    for &s in &fine {
        let (b, tr) = (p.believed(s.0, s.1), truth(s));
        inter += (b && tr) as usize;
        union += (b || tr) as usize;
    }
    eprintln!("seed {seed}: primary wrong {wrong} of {steps} steps, at most {rivals_max} rivals, at the end {}", p.rivals.len());
    Run {
        exact_wrong,
        exact_total: exact.len(),
        iou_fine: inter as f64 / union.max(1) as f64,
    }
}

#[test]
fn walks_localise_and_map() {
    for method in [Method::Segments, Method::Labelling] {
        let mut worst: f64 = 1.0;
        for seed in 0..12 {
            let r = walk(seed, method, 150);
            assert_eq!(
                r.exact_wrong, 0,
                "{method:?} seed {seed}: {} of {} squares seen exactly are believed wrongly",
                r.exact_wrong, r.exact_total
            );
            worst = worst.min(r.iou_fine);
            eprintln!("{method:?} seed {seed}: fine IoU {:.3}", r.iou_fine);
        }
        assert!(worst >= 0.9, "{method:?}: worst IoU {worst}");
    }
}
