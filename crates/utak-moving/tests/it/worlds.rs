use utak_moving::{plan_move, replay, Goal, Options};
use utak_tabletop::{Config, Mode, Response, Tabletop};

use crate::common::*;

fn solve(w: &utak_tabletop::world::WorldSpec, mode: Mode, k: usize, goal: Goal) -> utak_moving::MovePlan {
    let t = Tabletop::new(w, Config { mode, ..Config::default() }).unwrap();
    let t0 = std::time::Instant::now();
    let plan = plan_move(&t, k, &goal, &Options::default()).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{} steps, {} grasps, length {:.2}, {} expanded, {:?}", plan.steps.len(), plan.grasps, plan.length, plan.expanded, t0.elapsed());
    let after = replay(&t, &plan.steps).expect("replays");
    assert!(goal.holds_polygon(after.bodies()[k].current()) || matches!(goal, Goal::Pose { .. }));
    let mut run = t.clone();
    for s in &plan.steps {
        assert_eq!(s.apply(&mut run), Response::Ok);
        run.check_invariants().unwrap();
    }
    plan
}

#[test]
fn the_l_into_the_next_room() {
    let w = world7();
    solve(&w, Mode::Digital, 2, Goal::Region(rect(25.0, 0.5, 47.5, 47.5)));
}
