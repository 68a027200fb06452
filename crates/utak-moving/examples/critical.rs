//! The planner's yes/no answers round two critical widths (BENCHMARKS.md, "Object moving"):
//! the 8/6/2 L through a door in a 1-thick wall (critical 3.375-3.383 in exact mode) and a
//! 12x2 brick round a right-angle corner of equal legs (critical (12 + 4) / (2 sqrt 2)).
//!
//! `cargo run --release -p utak-moving --example critical [seconds per plan]`
#[path = "../tests/it/common.rs"]
mod common;
use common::*;
use utak_moving::{plan_move, Goal, Options};
use utak_tabletop::geom::P2;
use utak_tabletop::world::WorldSpec;
use utak_tabletop::{Config, Mode, Tabletop};

fn answer(w: &WorldSpec, mode: Mode, k: usize, goal: &Goal, secs: f64) -> String {
    let t = Tabletop::new(w, Config { mode, ..Config::default() }).unwrap();
    let t0 = std::time::Instant::now();
    let o = Options { timeout: Some(secs), ..Options::default() };
    match plan_move(&t, k, goal, &o) {
        Ok(p) => format!("yes ({} actions, {:.2} s, lattice {})", p.steps.len(), t0.elapsed().as_secs_f64(), p.step),
        Err(e) => format!("no ({:.2} s: {})", t0.elapsed().as_secs_f64(), e.to_string().split(';').next().unwrap_or("")),
    }
}

fn main() {
    let secs: f64 = std::env::args().nth(1).map_or(20.0, |s| s.parse().unwrap());
    for mode in [Mode::Exact, Mode::Digital] {
        for door in [3.30, 3.43, 3.6, 4.0, 4.5, 5.0] {
            let y0 = 20.0;
            let mut w = two_rooms(48.0, 24.0, (y0, y0 + door), P2::new(9.5, 9.5));
            w.objects.push(object("L", 'A', true, poly(&[(10.0, 10.0), (18.0, 10.0), (18.0, 12.0), (12.0, 12.0), (12.0, 16.0), (10.0, 16.0)])));
            let goal = Goal::Region(rect(25.0, 0.5, 47.5, 47.5));
            println!("{mode:?} L 8/6/2, door {door:.2}: {}", answer(&w, mode, 2, &goal, secs));
        }
        let crit = 16.0 / (2.0 * 2f64.sqrt());
        for c in [crit - 0.05, crit + 0.05, crit + 0.5, 7.0, 8.0] {
            let (x1, top) = (44.0, 46.0);
            let mut w = WorldSpec::room(48, 48, P2::new(1.5, 2.0 + c / 2.0));
            w.verge = poly(&[(0.5, 2.0), (x1, 2.0), (x1, top), (x1 - c, top), (x1 - c, 2.0 + c), (0.5, 2.0 + c)]);
            let y = 2.0 + (c - 2.0) / 2.0;
            w.objects.push(object("brick", 'A', true, rect(4.0, y, 16.0, y + 2.0)));
            let goal = Goal::Region(rect(x1 - c, top - 14.0, x1, top));
            println!("{mode:?} brick 12x2, corner {c:.3}: {}", answer(&w, mode, 0, &goal, secs));
        }
    }
}
