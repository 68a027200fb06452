//! Object moving (Rowat 1979, V.4.1 and the paradigm problem of III.1): plans that make Utak
//! walk to an object, grasp it, and push and turn it through doorways and round corners to a
//! goal region or pose, regrasping where one grasp cannot do it.
//!
//! The planner searches the configuration space `(x, y, theta)` of the sum object (Utak and
//! the object) on a lattice ([`carry`](crate::carry)), testing every motion with TABLETOP's
//! own contact computations in the world's own mode (a [`Probe`]), lazily, as states leave
//! the queue. Coarse lattices are tried first and finer ones after. Before a plan is returned
//! it is replayed on a copy of the tabletop and every action must answer `OK`.
//!
//! ```
//! use utak_moving::{plan_move, Goal, Options};
//! use utak_tabletop::{world::{WorldSpec, ObjectSpec}, geom::P2, Config, Tabletop};
//! let mut w = WorldSpec::room(14, 14, P2::new(2.5, 2.5));
//! w.objects.push(ObjectSpec { name: "box".into(), colour: 'A', movable: true,
//!     polygon: vec![P2::new(5.0, 5.0), P2::new(7.0, 5.0), P2::new(7.0, 7.0), P2::new(5.0, 7.0)] });
//! let t = Tabletop::new(&w, Config::default()).unwrap();
//! let plan = plan_move(&t, 0, &Goal::Pose { x: 9.0, y: 8.0, theta: 0.3 }, &Options::default()).unwrap();
//! let after = utak_moving::replay(&t, &plan.steps).unwrap();
//! let b = &after.bodies()[0];
//! assert!((b.theta() - 0.3).abs() < 1e-9 && ((b.centre() + b.offset()) - P2::new(9.0, 8.0)).norm() < 1e-9);
//! ```
#![warn(missing_docs)]

mod carry;
mod goal;
mod grasp;
mod passage;
mod plan;
mod walk;

use std::time::{Duration, Instant};

use utak_tabletop::geom::{simple_polygon_fault, P2};
use utak_tabletop::probe::Probe;
use utak_tabletop::Tabletop;

pub use goal::Goal;
pub use passage::{inscribed_disc, Passage};
pub use plan::{replay, MovePlan, Step};

use carry::{Exhausted, Frame, Level, Search, Start};
use goal::DistanceMap;

/// How the planner searches.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// The lattices tried in turn: (translation step, angle steps in a full turn).
    pub levels: Vec<(f64, u32)>,
    /// States one lattice may expand before the next is tried.
    pub max_expansions: usize,
    /// Wall-clock limit for the whole search (None: the budgets alone bound it).
    pub timeout: Option<f64>,
    /// Weight of the heuristic (1 = A*; larger finds plans sooner, a little longer).
    pub weight: f64,
    /// Whether Utak may let go and grasp the object elsewhere on the way.
    pub regrasp: bool,
    /// The cost of a regrasp beyond its walk, in TABLE units.
    pub regrasp_cost: f64,
    /// How many grasp points round the object are considered.
    pub max_grasps: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            levels: vec![(0.5, 72), (0.25, 144), (0.125, 360)],
            max_expansions: 400_000,
            timeout: None,
            weight: 3.0,
            regrasp: true,
            regrasp_cost: 4.0,
            max_grasps: 8,
        }
    }
}

/// Why no plan was returned.
#[derive(Clone, Debug, PartialEq)]
pub enum MoveError {
    /// The request itself is wrong: which argument, and what is wrong with it.
    Input {
        /// The argument at fault (`"object"`, `"goal"`).
        field: &'static str,
        /// What is wrong.
        message: String,
    },
    /// No plan exists at the planner's resolution, or none was found within the budget.
    NoPlan(String),
}

impl std::fmt::Display for MoveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MoveError::Input { field, message } => write!(f, "{field}: {message}"),
            MoveError::NoPlan(m) => write!(f, "{m}"),
        }
    }
}
impl std::error::Error for MoveError {}

fn input(field: &'static str, message: impl Into<String>) -> MoveError {
    MoveError::Input { field, message: message.into() }
}

fn check_goal(t: &Tabletop, goal: &Goal) -> Result<(), MoveError> {
    let (w, h) = (t.width() as f64, t.height() as f64);
    let on_table = |p: P2| p.x >= 0.0 && p.y >= 0.0 && p.x <= w && p.y <= h;
    match goal {
        Goal::Region(r) => {
            if let Some(f) = simple_polygon_fault(r) {
                return Err(input("goal", format!("the region is not a simple polygon: {f}")));
            }
            if let Some(v) = r.iter().position(|&p| !on_table(p)) {
                return Err(input("goal", format!("vertex {v} of the region lies off the {w} x {h} TABLE")));
            }
        }
        Goal::Pose { x, y, theta } => {
            if !(x.is_finite() && y.is_finite() && theta.is_finite()) {
                return Err(input("goal", format!("the pose ({x}, {y}, {theta}) is not finite")));
            }
            if !on_table(P2::new(*x, *y)) {
                return Err(input("goal", format!("the pose's point ({x}, {y}) lies off the {w} x {h} TABLE")));
            }
        }
    }
    Ok(())
}

/// Plan to move object `k` of `t` to `goal`, from the state `t` is in (Utak anywhere, free or
/// holding). The plan answers `OK` at every action when replayed on `t` in its own mode.
///
/// Errors: [`MoveError::Input`] for an object that is not there or not movable and for a goal
/// off the TABLE or not a simple polygon; [`MoveError::NoPlan`] when the object cannot reach
/// the goal (its inscribed disc cannot pass, the goal cannot hold it, or no lattice found a
/// way), naming the narrowest passage and what the object needs.
pub fn plan_move(t: &Tabletop, k: usize, goal: &Goal, opts: &Options) -> Result<MovePlan, MoveError> {
    let Some(body) = t.bodies().get(k) else {
        return Err(input("object", format!("there is no object number {k} (the world has {})", t.bodies().len())));
    };
    if !body.movable {
        return Err(input("object", format!("{:?} is fixed: Utak cannot move it", body.name)));
    }
    check_goal(t, goal)?;
    let name = body.name.clone();
    let deadline = opts.timeout.map(|s| Instant::now() + Duration::from_secs_f64(s.max(0.0)));
    passage::check(t, k, goal)?;

    let mut prefix = Vec::new();
    let mut state = t.clone();
    if state.holding().is_some_and(|h| h != k) {
        prefix.push(Step::Letgo);
        state.letgo();
    }
    let mut probe = Probe::new(&state, k);
    let body = &state.bodies()[k];
    let frame = Frame { theta0: body.theta(), off0: body.offset(), centre: body.centre() };
    let me = state.utak();
    let mut grasps = grasp::candidates(&mut probe, me, opts.max_grasps.max(1));
    let mut starts = Vec::new();
    if state.holding() == Some(k) {
        let radius = body.current().iter().map(|&v| (v - me).norm()).fold(0.0, f64::max);
        grasps.insert(0, grasp::GraspPoint { at: me, radius });
        starts.push(Start { grasp: 0, steps: vec![], cost: 0.0, hold: None });
    } else {
        for (j, g) in grasps.iter().enumerate() {
            probe.rest(frame.theta0, frame.off0, me);
            if let Some((steps, end, cost)) = walk::walk(&probe, me, g.at) {
                if let Some(dir) = grasp::hold_direction(&mut probe, end) {
                    starts.push(Start { grasp: j, steps, cost, hold: Some(dir) });
                }
            }
        }
        if starts.is_empty() {
            return Err(MoveError::NoPlan(format!("Utak cannot reach a place to grasp {name:?} from")));
        }
    }
    let map = distance_map(&state, k, goal);
    let mut search = Search {
        probe: &mut probe,
        frame,
        grasps: &grasps,
        starts: &starts,
        goal,
        map: &map,
        weight: opts.weight,
        regrasp_cost: opts.regrasp_cost,
        max_expansions: 0,
        deadline,
        expanded: 0,
    };
    let mut last = None;
    for &(step, turns) in &opts.levels {
        let lv = Level { step, turns };
        search.max_expansions = search.expanded + opts.max_expansions;
        match search.run(lv, opts.regrasp) {
            Ok(found) => {
                let mut steps = prefix.clone();
                steps.extend(found.steps);
                let merged = plan::merge(steps.clone());
                let steps = if replay(t, &merged).is_ok() { merged } else { steps };
                if let Err(n) = replay(t, &steps) {
                    return Err(MoveError::NoPlan(format!(
                        "internal: the plan found fails in TABLETOP at action {n} ({:?}); please report it",
                        steps[n]
                    )));
                }
                return Ok(MovePlan {
                    steps,
                    length: found.length,
                    grasps: found.grasps,
                    walk: found.walk,
                    expanded: search.expanded,
                    step,
                    dtheta: lv.dtheta(),
                });
            }
            Err(e) => last = Some((lv, e)),
        }
        if deadline.is_some_and(|d| Instant::now() >= d) {
            break;
        }
    }
    let why = match last {
        Some((lv, Exhausted::Space)) => format!(
            "no way for {name:?} to the goal exists on the finest lattice tried (steps of {} and {:.3} degrees)",
            lv.step,
            lv.dtheta().to_degrees()
        ),
        Some((_, Exhausted::Budget)) => format!("no plan for {name:?} found within the search budget ({} states) or time", search.expanded),
        None => format!("no lattice to search for {name:?}"),
    };
    Err(MoveError::NoPlan(format!("{why}; {}", passage::describe(t, k, goal))))
}

/// The search's distance map: from the goal's squares, over the squares not taken by
/// anything but the object itself.
fn distance_map(t: &Tabletop, k: usize, goal: &Goal) -> DistanceMap {
    let (w, h) = (t.width(), t.height());
    let mut occ = vec![false; w * h];
    for j in 0..h {
        for i in 0..w {
            occ[j * w + i] = t.occupied(i as i64, j as i64) && t.object_at(i as i64, j as i64) != Some(k);
        }
    }
    let mut sources = Vec::new();
    match goal {
        Goal::Region(r) => {
            for j in 0..h {
                for i in 0..w {
                    if utak_tabletop::geom::point_in_ring(r, P2::new(i as f64 + 0.5, j as f64 + 0.5)) {
                        sources.push((i, j));
                    }
                }
            }
            if sources.is_empty() {
                let m = r.iter().fold(P2::default(), |s, &p| s + p) * (1.0 / r.len() as f64);
                sources.push(((m.x.floor() as usize).min(w - 1), (m.y.floor() as usize).min(h - 1)));
            }
        }
        Goal::Pose { x, y, .. } => sources.push(((x.floor() as usize).min(w - 1), (y.floor() as usize).min(h - 1))),
    }
    DistanceMap::new(w, h, &occ, &sources)
}
