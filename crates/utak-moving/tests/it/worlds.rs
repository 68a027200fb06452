//! The thesis's object-moving tasks on the predefined worlds (built here as their files
//! describe them), a pose goal, a start while holding, and bad requests.

use utak_moving::{plan_move, replay, Goal, MoveError, Options, Step};
use utak_tabletop::geom::P2;
use utak_tabletop::world::WorldSpec;
use utak_tabletop::{Config, Grasp, Mode, Response, Tabletop};

use crate::common::*;

/// Plan, then replay action by action: every answer OK, the invariants kept, the goal met.
fn solve(w: &WorldSpec, mode: Mode, k: usize, goal: &Goal) -> utak_moving::MovePlan {
    let t = Tabletop::new(w, Config { mode, ..Config::default() }).unwrap();
    let plan = plan_move(&t, k, goal, &Options::default()).unwrap_or_else(|e| panic!("{mode:?}: {e}"));
    let mut run = t.clone();
    for s in &plan.steps {
        assert_eq!(s.apply(&mut run), Response::Ok, "{mode:?}: {s:?}");
        run.check_invariants().unwrap();
    }
    assert_eq!(plan.steps.last(), Some(&Step::Letgo));
    if let Goal::Region(_) = goal {
        assert!(goal.holds_polygon(run.bodies()[k].current()));
    }
    assert_eq!(plan.grasps, plan.steps.iter().filter(|s| matches!(s, Step::Hold(_))).count());
    plan
}

fn world3() -> WorldSpec {
    let mut w = WorldSpec::room(40, 40, P2::new(12.5, 12.5));
    w.verge = rect(0.5, 0.5, 39.5, 39.5);
    w.objects.push(object("square", 'A', true, rect(16.0, 16.0, 20.0, 20.0)));
    w
}

fn world4() -> WorldSpec {
    let mut w = WorldSpec::room(48, 32, P2::new(8.5, 15.5));
    w.verge = rect(0.5, 0.5, 47.5, 31.5);
    w.objects.push(object("wall-south", 'W', false, rect(24.0, 0.5, 25.0, 12.0)));
    w.objects.push(object("wall-north", 'W', false, rect(24.0, 20.0, 25.0, 31.5)));
    w.objects.push(object("square", 'A', true, rect(12.0, 14.0, 16.0, 18.0)));
    w
}

fn world5() -> WorldSpec {
    let mut w = world4();
    w.objects[0].polygon = rect(24.0, 0.5, 25.0, 14.0);
    w.objects[1].polygon = rect(24.0, 18.0, 25.0, 31.5);
    w.objects[2] = object("brick", 'A', true, rect(10.0, 15.0, 16.0, 17.0));
    w
}

fn world6() -> WorldSpec {
    let mut w = WorldSpec::room(40, 40, P2::new(4.5, 4.5));
    w.verge = poly(&[(0.5, 2.5), (36.5, 2.5), (36.5, 38.5), (30.5, 38.5), (30.5, 8.5), (0.5, 8.5)]);
    w.objects.push(object("brick", 'A', true, rect(6.0, 4.0, 14.0, 6.0)));
    w
}

#[test]
fn thesis_tasks_in_both_modes() {
    let east = |w: f64, h: f64| Goal::Region(rect(25.0, 0.5, w - 0.5, h - 0.5));
    let cases: Vec<(&str, WorldSpec, usize, Goal)> = vec![
        ("square into the NE corner", world3(), 0, Goal::Region(rect(30.0, 30.0, 39.5, 39.5))),
        ("square into the next room", world4(), 2, east(48.0, 32.0)),
        ("brick through the door", world5(), 2, east(48.0, 32.0)),
        ("brick around the corner", world6(), 0, Goal::Region(rect(30.5, 20.0, 36.5, 38.5))),
        ("L into the next room", world7(), 2, east(48.0, 48.0)),
    ];
    for (what, w, k, goal) in &cases {
        for mode in [Mode::Digital, Mode::Exact, Mode::Thesis1979] {
            let p = solve(w, mode, *k, goal);
            eprintln!("{what} ({mode:?}): {} actions, {} grasps, length {:.1}", p.steps.len(), p.grasps, p.length);
        }
    }
}

#[test]
fn a_pose_is_reached_exactly() {
    let w = world3();
    let goal = Goal::Pose { x: 28.25, y: 9.5, theta: -0.7 };
    let t = Tabletop::new(&w, Config::default()).unwrap();
    let p = solve(&w, Mode::Digital, 0, &goal);
    let b = &replay(&t, &p.steps).unwrap().bodies()[0].clone();
    assert!((b.theta() + 0.7).abs() < 1e-9, "theta {}", b.theta());
    assert!(((b.centre() + b.offset()) - P2::new(28.25, 9.5)).norm() < 1e-9);
}

#[test]
fn planning_starts_from_a_held_object() {
    let w = world4();
    let mut t = Tabletop::new(&w, Config::default()).unwrap();
    for s in [Step::Slide(3.0, std::f64::consts::FRAC_PI_2)] {
        assert_eq!(s.apply(&mut t), Response::Ok);
    }
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    let goal = Goal::Region(rect(25.0, 0.5, 47.5, 31.5));
    let p = plan_move(&t, 2, &goal, &Options::default()).unwrap();
    assert!(!matches!(p.steps[0], Step::Slide(..) | Step::Hold(_)), "no walk or grasp before carrying: {:?}", p.steps[0]);
    let after = replay(&t, &p.steps).unwrap();
    assert!(goal.holds_polygon(after.bodies()[2].current()));
}

#[test]
fn bad_requests_name_their_fault() {
    let t = Tabletop::new(&world4(), Config::default()).unwrap();
    let o = Options::default();
    let r = Goal::Region(rect(30.0, 2.0, 40.0, 10.0));
    let field = |e: MoveError| match e {
        MoveError::Input { field, message } => format!("{field}: {message}"),
        MoveError::NoPlan(m) => format!("noplan: {m}"),
    };
    assert!(field(plan_move(&t, 7, &r, &o).unwrap_err()).starts_with("object: there is no object number 7"));
    assert!(field(plan_move(&t, 0, &r, &o).unwrap_err()).contains("\"wall-south\" is fixed"));
    let off = Goal::Region(rect(30.0, 2.0, 60.0, 10.0));
    assert!(field(plan_move(&t, 2, &off, &o).unwrap_err()).contains("off the 48 x 32 TABLE"));
    let bow = Goal::Region(poly(&[(30.0, 2.0), (40.0, 10.0), (40.0, 2.0), (30.0, 10.0)]));
    assert!(field(plan_move(&t, 2, &bow, &o).unwrap_err()).starts_with("goal: the region is not a simple polygon"));
    let tiny = Goal::Region(rect(30.0, 2.0, 33.0, 5.0));
    assert!(field(plan_move(&t, 2, &tiny, &o).unwrap_err()).contains("cannot hold \"square\""));
    let walled = Goal::Pose { x: 24.5, y: 5.0, theta: 0.0 };
    assert!(field(plan_move(&t, 2, &walled, &o).unwrap_err()).contains("cannot stand at"));
    let nan = Goal::Pose { x: f64::NAN, y: 5.0, theta: 0.0 };
    assert!(field(plan_move(&t, 2, &nan, &o).unwrap_err()).contains("not finite"));
}
