//! A move plan: Utak's actions, and the replay that makes it a plan (every action answers
//! `OK` in TABLETOP's own mode) before anyone sees it.

use utak_tabletop::{Grasp, Response, Tabletop};

/// One of Utak's actions, as the Python API spells them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Step {
    /// `slide(d, dir)`.
    Slide(f64, f64),
    /// `hold(dir)`: grasp the object in the neighbouring square that way.
    Hold(f64),
    /// `pushto(d, dir)`.
    Pushto(f64, f64),
    /// `turn(radians)`, clockwise positive.
    Turn(f64),
    /// `letgo()`.
    Letgo,
}

impl Step {
    /// Carry the action out on `t`; the response it answers.
    pub fn apply(&self, t: &mut Tabletop) -> Response {
        let r = match *self {
            Step::Slide(d, dir) => t.slide(d, dir),
            Step::Hold(dir) => t.hold(Grasp::Direction(dir)),
            Step::Pushto(d, dir) => t.pushto(d, dir),
            Step::Turn(a) => t.turn(a),
            Step::Letgo => Ok(t.letgo()),
        };
        r.map_or(Response::Nil, |r| r.response)
    }
}

/// A plan that moves one object to its goal, replayed in TABLETOP before it was returned.
///
/// ```
/// use utak_moving::{plan_move, Goal, Options};
/// use utak_tabletop::{world::{WorldSpec, ObjectSpec}, geom::P2, Config, Tabletop};
/// let mut w = WorldSpec::room(16, 16, P2::new(3.5, 3.5));
/// w.objects.push(ObjectSpec { name: "box".into(), colour: 'A', movable: true,
///     polygon: vec![P2::new(6.0, 6.0), P2::new(8.0, 6.0), P2::new(8.0, 8.0), P2::new(6.0, 8.0)] });
/// let t = Tabletop::new(&w, Config::default()).unwrap();
/// let corner = vec![P2::new(11.0, 11.0), P2::new(15.0, 11.0), P2::new(15.0, 15.0), P2::new(11.0, 15.0)];
/// let plan = plan_move(&t, 0, &Goal::Region(corner.clone()), &Options::default()).unwrap();
/// let mut run = t.clone();
/// assert!(plan.steps.iter().all(|s| s.apply(&mut run) == utak_tabletop::Response::Ok));
/// assert!(Goal::Region(corner).holds_polygon(run.bodies()[0].current()));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MovePlan {
    /// The actions, from Utak's state when planning began.
    pub steps: Vec<Step>,
    /// The object's motion: translation plus each rotation weighted by the object's radius
    /// about the grasp it turned on.
    pub length: f64,
    /// How many times Utak grasps the object.
    pub grasps: usize,
    /// How far Utak walks on his own (to the object and between grasps).
    pub walk: f64,
    /// States the search expanded, over all resolutions tried.
    pub expanded: usize,
    /// The finest translation step the search used (TABLE units).
    pub step: f64,
    /// The finest rotation step the search used (radians).
    pub dtheta: f64,
}

/// Replay `steps` on a copy of `t`; the copy after the last action, or the index of the first
/// action that did not answer `OK`.
pub fn replay(t: &Tabletop, steps: &[Step]) -> Result<Tabletop, usize> {
    let mut run = t.clone();
    for (n, s) in steps.iter().enumerate() {
        if s.apply(&mut run) != Response::Ok {
            return Err(n);
        }
    }
    Ok(run)
}

/// Merge neighbouring pushes along one direction and neighbouring turns of one sense.
pub(crate) fn merge(steps: Vec<Step>) -> Vec<Step> {
    let mut out: Vec<Step> = Vec::with_capacity(steps.len());
    for s in steps {
        match (out.last_mut(), s) {
            (Some(Step::Pushto(d0, a0)), Step::Pushto(d1, a1)) if *a0 == a1 => *d0 += d1,
            (Some(Step::Turn(a0)), Step::Turn(a1)) if (*a0 > 0.0) == (a1 > 0.0) => *a0 += a1,
            _ => out.push(s),
        }
    }
    out
}
