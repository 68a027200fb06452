//! A planner's scratch tabletop: pose the held sum object anywhere and ask whether a pushto
//! or a turn from there would answer `OK`, with the very contact computations the actions
//! use, or put the object down anywhere and let Utak act on the scratch world.
//!
//! Planners that must only return plans TABLETOP accepts (object moving, `utak-moving`) test
//! their motions here, so that "clear" means exactly what the simulator will answer.

use crate::geom::{direction, P2};
use crate::tabletop::{Response, Tabletop};

/// A scratch copy of a [`Tabletop`] for planning the motions of one movable object.
///
/// ```
/// use utak_tabletop::{world::{WorldSpec, ObjectSpec}, geom::P2, probe::Probe, Config, Tabletop};
/// let mut w = WorldSpec::room(12, 12, P2::new(3.5, 5.5));
/// w.objects.push(ObjectSpec { name: "box".into(), colour: 'A', movable: true,
///     polygon: vec![P2::new(4.0, 5.0), P2::new(5.0, 5.0), P2::new(5.0, 6.0), P2::new(4.0, 6.0)] });
/// let t = Tabletop::new(&w, Config::default()).unwrap();
/// let mut p = Probe::new(&t, 0);
/// p.carry(0.0, P2::new(0.0, 0.0), P2::new(3.5, 5.5));      // held where it lies
/// assert!(p.pushto_clear(5.0, std::f64::consts::FRAC_PI_2));   // east: room enough
/// assert!(!p.pushto_clear(7.0, std::f64::consts::FRAC_PI_2));  // the verge at x = 11
/// ```
#[derive(Clone, Debug)]
pub struct Probe {
    t: Tabletop,
    k: usize,
}

impl Probe {
    /// A scratch copy of `t` for object `k` (which must exist).
    pub fn new(t: &Tabletop, k: usize) -> Probe {
        assert!(k < t.bodies.len(), "object index {k} out of range");
        let mut t = t.clone();
        t.holding = None;
        Probe { t, k }
    }

    /// The object's index.
    pub fn object(&self) -> usize {
        self.k
    }

    /// Pose the object at rotation `theta` and offset `offset` (as [`crate::body::Body`]
    /// reports them) held by Utak at `utak`. Nothing is redrawn: a held object's own squares
    /// never obstruct its motions, so only its Cartesian pose matters.
    pub fn carry(&mut self, theta: f64, offset: P2, utak: P2) {
        self.t.bodies[self.k].set_pose(theta, offset);
        self.t.utak = utak;
        self.t.holding = Some(self.k);
    }

    /// Put the object down at `(theta, offset)` (its digital representation redrawn) with Utak
    /// free at `utak`. The caller answers for the pose being one TABLETOP could reach.
    pub fn rest(&mut self, theta: f64, offset: P2, utak: P2) {
        self.t.holding = None;
        self.t.bodies[self.k].set_pose(theta, offset);
        self.t.redraw(self.k);
        self.t.utak = utak;
    }

    /// The scratch world, to run actions on (after [`Probe::rest`]: slides and holds).
    pub fn tabletop(&mut self) -> &mut Tabletop {
        &mut self.t
    }

    /// The scratch world, read-only.
    pub fn view(&self) -> &Tabletop {
        &self.t
    }

    /// Whether `slide(d, dir)` of free Utak from `from` would answer `OK` (after
    /// [`Probe::rest`], with the object where it was put down).
    pub fn slide_clear(&self, from: P2, d: f64, dir: f64) -> bool {
        let u = direction(dir) * d.signum();
        !matches!(self.t.point_contact(from, u, d.abs(), crate::tabletop::EMPTY), Some(c) if c <= d.abs())
    }

    /// Whether `pushto(d, dir)` of the carried sum object would answer `OK`.
    pub fn pushto_clear(&self, d: f64, dir: f64) -> bool {
        let u = direction(dir) * d.signum();
        !matches!(self.t.sum_translate_contact(self.k, u, d.abs()), Some(c) if c <= d.abs())
    }

    /// Whether `turn(phi)` of the carried sum object would answer `OK`.
    pub fn turn_clear(&self, phi: f64) -> bool {
        self.t.sum_turn_halt(self.k, phi.abs(), phi >= 0.0).1 == Response::Ok
    }
}
