//! Time the L of world 7 into the next room under a few option sets (development aid).
#[path = "../tests/it/common.rs"]
mod common;
use common::*;
use utak_moving::{plan_move, Goal, Options};
use utak_tabletop::{Config, Mode, Tabletop};

fn main() {
    let w = world7();
    for mode in [Mode::Digital, Mode::Exact] {
        let t = Tabletop::new(&w, Config { mode, ..Config::default() }).unwrap();
        for (regrasp, weight, g) in [(true, 2.0, 4), (true, 2.0, 6), (true, 2.0, 8), (true, 3.0, 6), (true, 3.0, 8), (false, 3.0, 8)] {
            let o = Options { regrasp, weight, max_grasps: g, ..Options::default() };
            let t0 = std::time::Instant::now();
            let r = plan_move(&t, 2, &Goal::Region(rect(25.0, 0.5, 47.5, 47.5)), &o);
            match r {
                Ok(p) => println!("{mode:?} regrasp {regrasp} w {weight} g {g}: {} steps, len {:.1}, {} exp, step {} {:?}", p.steps.len(), p.length, p.expanded, p.step, t0.elapsed()),
                Err(e) => println!("{mode:?} regrasp {regrasp} w {weight} g {g}: {e} {:?}", t0.elapsed()),
            }
        }
    }
}
