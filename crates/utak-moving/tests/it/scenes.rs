//! Seeded random scenes per kind (two rooms and a doorway, a corridor with a right-angle
//! corner, clutter), in the digital and exact modes: every scene with a way solved by a plan
//! that replays with every action OK and ends in the goal; every scene made impossible (a
//! door narrower than the object) refused with NoPlan.

use utak_moving::{plan_move, replay, Goal, MoveError, Options};
use utak_tabletop::geom::P2;
use utak_tabletop::scenes::SplitMix;
use utak_tabletop::world::WorldSpec;
use utak_tabletop::{Config, Mode, Tabletop};

use crate::common::*;

/// Scenes per kind and mode: a few by default, 50 with `UTAK_DEEP=1`.
fn count() -> u64 {
    if std::env::var("UTAK_DEEP").is_ok() { 50 } else { 6 }
}

const MODES: [Mode; 2] = [Mode::Digital, Mode::Exact];

/// A movable object of one of three kinds, with its lower-left corner at (x, y), and its width.
fn shape(rng: &mut SplitMix, x: f64, y: f64) -> (Vec<P2>, f64, &'static str) {
    match rng.next_u64() % 3 {
        0 => {
            let s = 2.0 + (rng.next_u64() % 3) as f64;
            (rect(x, y, x + s, y + s), s, "square")
        }
        1 => {
            let l = 5.0 + (rng.next_u64() % 4) as f64;
            (rect(x, y, x + l, y + 2.0), 2.0, "brick")
        }
        _ => {
            let (a, b) = (5.0 + (rng.next_u64() % 2) as f64, 4.0 + (rng.next_u64() % 3) as f64);
            (poly(&[(x, y), (x + a, y), (x + a, y + 2.0), (x + 2.0, y + 2.0), (x + 2.0, y + b), (x, y + b)]), 2.0, "L")
        }
    }
}

/// Two rooms with a door `door` wide; the object in the west room; goal: the east room.
fn doorway(seed: u64, door_for: impl Fn(f64, &str, &mut SplitMix) -> f64) -> (WorldSpec, Goal, String) {
    let mut rng = SplitMix(seed);
    let size = 40.0 + (rng.next_u64() % 17) as f64;
    let wall = (size / 2.0).floor();
    let (x, y) = (4.0 + (rng.next_u64() % 4) as f64, 4.0 + (rng.next_u64() % 8) as f64);
    let (polygon, width, kind) = shape(&mut rng, x, y);
    let door = door_for(width, kind, &mut rng);
    let y0 = (8.0 + rng.range(0.0, size - 20.0)).floor();
    let mut w = two_rooms(size, wall, (y0, y0 + door), P2::new(2.5, 2.5));
    w.objects.push(object("thing", 'A', true, polygon));
    let goal = Goal::Region(rect(wall + 1.0, 0.5, size - 0.5, size - 0.5));
    (w, goal, format!("seed {seed}: {kind} through a {door:.2} door in a {size} room"))
}

fn solves(w: &WorldSpec, mode: Mode, goal: &Goal, what: &str) {
    let t = Tabletop::new(w, Config { mode, ..Config::default() }).unwrap_or_else(|e| panic!("{what}: {e:?}"));
    let k = t.bodies().len() - 1;
    let plan = plan_move(&t, k, goal, &Options::default()).unwrap_or_else(|e| panic!("{what} ({mode:?}): {e}"));
    let after = replay(&t, &plan.steps).unwrap_or_else(|n| panic!("{what}: action {n} not OK"));
    assert!(goal.holds_polygon(after.bodies()[k].current()), "{what}: the object is not in the goal");
    after.check_invariants().unwrap();
}

#[test]
fn doorways_wide_enough_are_passed() {
    for seed in 0..count() {
        let (w, goal, what) = doorway(seed, |width, kind, rng| match kind {
            "L" => 4.0 + (rng.next_u64() % 3) as f64,
            _ => width + 1.0 + (rng.next_u64() % (width as u64)) as f64,
        });
        for mode in MODES {
            solves(&w, mode, &goal, &what);
        }
    }
}

#[test]
fn doorways_narrower_than_the_object_are_refused() {
    for seed in 0..count() {
        let (w, goal, what) = doorway(1000 + seed, |width, _, rng| width - rng.range(0.2, 0.9));
        for mode in MODES {
            let t = Tabletop::new(&w, Config { mode, ..Config::default() }).unwrap();
            match plan_move(&t, 2, &goal, &Options::default()) {
                Err(MoveError::NoPlan(m)) => assert!(m.contains("passage"), "{what}: {m}"),
                other => panic!("{what} ({mode:?}): expected NoPlan, got {other:?}"),
            }
        }
    }
}

/// A corridor `c` wide that turns a right angle: east along the bottom, then north.
fn corner(seed: u64) -> (WorldSpec, Goal, String) {
    let mut rng = SplitMix(seed);
    let len = 5.0 + (rng.next_u64() % 4) as f64;
    let crit = (len + 2.0 * 2.0) / (2.0 * std::f64::consts::SQRT_2);
    let c = (crit + rng.range(1.5, 2.5)).ceil().max(3.0);
    let size = 40.0;
    let (x1, top) = (size - 4.0, size - 2.0);
    let verge = poly(&[(0.5, 2.0), (x1, 2.0), (x1, top), (x1 - c, top), (x1 - c, 2.0 + c), (0.5, 2.0 + c)]);
    let mut w = WorldSpec::room(size as usize, size as usize, P2::new(1.5, 2.0 + c / 2.0 + 0.5));
    w.verge = verge;
    let y = 2.0 + ((c - 2.0) / 2.0).floor();
    w.objects.push(object("brick", 'A', true, rect(3.0, y, 3.0 + len, y + 2.0)));
    let goal = Goal::Region(rect(x1 - c, top - len - 2.0, x1, top));
    (w, goal, format!("seed {seed}: a {len}x2 brick round a corner {c} wide (critical {crit:.2})"))
}

#[test]
fn bricks_go_round_corners() {
    for seed in 0..count() {
        let (w, goal, what) = corner(seed);
        for mode in MODES {
            solves(&w, mode, &goal, &what);
        }
    }
}

/// A room strewn with fixed boxes kept well apart; the object to the north-east corner.
fn clutter(seed: u64) -> (WorldSpec, Goal, String) {
    let mut rng = SplitMix(seed);
    let size = 40.0 + (rng.next_u64() % 17) as f64;
    let n = size as usize;
    let mut w = WorldSpec::room(n, n, P2::new(2.5, 2.5));
    w.verge = rect(0.5, 0.5, size - 0.5, size - 0.5);
    let (polygon, _, kind) = shape(&mut rng, 4.0, 4.0);
    w.objects.push(object("thing", 'A', true, polygon));
    let mut taken: Vec<[f64; 4]> = vec![[0.0, 0.0, 14.0, 14.0], [size - 14.0, size - 14.0, size, size]];
    let mut tries = 0;
    while w.objects.len() < 9 && tries < 400 {
        tries += 1;
        let (bw, bh) = (rng.range(1.0, 5.0).floor() + 1.0, rng.range(1.0, 5.0).floor() + 1.0);
        let (x0, y0) = (rng.range(2.0, size - 3.0 - bw).floor(), rng.range(2.0, size - 3.0 - bh).floor());
        // Ten squares of room round every box: wide lanes for any of the objects.
        let b = [x0 - 10.0, y0 - 10.0, x0 + bw + 10.0, y0 + bh + 10.0];
        if taken.iter().any(|t| b[0] < t[2] && t[0] < b[2] && b[1] < t[3] && t[1] < b[3]) {
            continue;
        }
        taken.push([x0, y0, x0 + bw, y0 + bh]);
        let name = format!("box{}", w.objects.len());
        w.objects.push(object(&name, 'C', false, rect(x0, y0, x0 + bw, y0 + bh)));
    }
    w.objects.rotate_left(1); // the movable object last
    let goal = Goal::Region(rect(size - 12.5, size - 12.5, size - 0.5, size - 0.5));
    let what = format!("seed {seed}: {kind} across a {size} room with {} boxes", w.objects.len() - 1);
    (w, goal, what)
}

#[test]
fn clutter_is_crossed() {
    for seed in 0..count() {
        let (w, goal, what) = clutter(seed);
        for mode in MODES {
            solves(&w, mode, &goal, &what);
        }
    }
}
