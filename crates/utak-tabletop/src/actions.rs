//! The five motor outputs of UTAK (III.2.2, A.1): slide, hold, letgo, pushto, turn.
//!
//! Every action answers with its achieved amount beside the intended one and a response
//! (`OK`, `HIT!`, `NIL`); a refused action changes nothing.

use crate::digital::digitize;
use crate::geom::{direction, reduce_angle, P2, TOL};
use crate::sweep::Ignore;
use crate::tabletop::{Action, ActionResult, Mode, Response, Tabletop, EMPTY, VERGE};

/// An argument an action cannot take (NaN or infinite amounts).
#[derive(Clone, Debug, PartialEq)]
pub struct ActionError {
    /// The action (`"slide"`, `"pushto"`, `"turn"`, `"hold"`).
    pub action: &'static str,
    /// The argument at fault.
    pub argument: &'static str,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for ActionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: argument {}: {}", self.action, self.argument, self.message)
    }
}
impl std::error::Error for ActionError {}

fn finite(action: &'static str, argument: &'static str, v: f64) -> Result<(), ActionError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ActionError { action, argument, message: format!("{v} is not a finite number") })
    }
}

/// Which object `hold` should grasp when several are adjacent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Grasp {
    /// The first candidate in the order N NE E SE S SW W NW.
    Any,
    /// The candidate in (or, with `strict_grasp`, nearest to) this direction.
    Direction(f64),
    /// The first candidate of this colour.
    Colour(u8),
}

/// Offsets of the 8 adjacent squares in the order N NE E SE S SW W NW.
pub const NEIGHBOURS: [(i64, i64); 8] = [(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)];

/// The halted amount: `d` if the contact is beyond it, else the contact minus the back-off.
fn halted(d: f64, contact: Option<f64>, back: f64) -> (f64, Response) {
    match contact {
        Some(t) if t <= d => ((t - back).max(0.0), Response::Hit),
        _ => (d, Response::Ok),
    }
}

impl Tabletop {
    /// `slide(d, dir)`: free Utak moves `d` along compass direction `dir` (radians clockwise
    /// from north; negative `d` moves backwards) and halts `epsilon` before the first contact.
    ///
    /// ```
    /// use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop, Response};
    /// let mut t = Tabletop::new(&WorldSpec::room(10, 10, P2::new(2.5, 2.5)), Config::default()).unwrap();
    /// let r = t.slide(20.0, 0.0).unwrap();       // north, into the verge at y = 9
    /// assert_eq!(r.response, Response::Hit);
    /// assert!((r.achieved - (9.0 - 2.5 - 0.01)).abs() < 1e-9);
    /// ```
    pub fn slide(&mut self, d: f64, dir: f64) -> Result<ActionResult, ActionError> {
        finite("slide", "distance", d)?;
        finite("slide", "direction", dir)?;
        if self.holding.is_some() {
            return Ok(ActionResult::nil(Action::Slide, d, dir));
        }
        let u = direction(dir) * d.signum();
        let dist = d.abs();
        let contact = self.point_contact(self.utak, u, dist, EMPTY);
        let (a, response) = halted(dist, contact, self.cfg.epsilon);
        let (a, response) = self.sound_point_halt(self.utak, u, a, response);
        self.utak = self.utak + u * a;
        Ok(ActionResult { action: Action::Slide, intended: d, achieved: a.copysign(d), direction: dir, response, object: None })
    }

    pub(crate) fn point_contact(&self, p: P2, u: P2, d: f64, held: u16) -> Option<f64> {
        match self.cfg.mode {
            Mode::Digital | Mode::Thesis1979 => {
                self.point_contact_digital(p, u, d, Ignore { code: held, own: crate::digital::square_of(p) })
            }
            Mode::Exact => self.point_contact_exact(p, u, d, self.holding),
            Mode::Focus => self.focus_contact(p, u, d, self.holding),
        }
    }

    /// Candidate objects for a grasp, in order, with the bearing of their square.
    fn grasp_candidates(&self) -> Vec<(usize, f64)> {
        let (ui, uj) = self.utak_square();
        let movable = |i: i64, j: i64| self.object_at(i, j).filter(|&k| self.bodies[k].movable);
        let mut out = Vec::new();
        if !self.cfg.strict_grasp {
            for (n, &(di, dj)) in NEIGHBOURS.iter().enumerate() {
                if let Some(k) = movable(ui + di, uj + dj) {
                    out.push((k, n as f64 * std::f64::consts::FRAC_PI_4));
                }
            }
            return out;
        }
        // Figure III.13: the 20 nearest squares empty, the object in the ring of 24 next.
        let mut ring = Vec::new();
        for dj in -3i64..=3 {
            for di in -3i64..=3 {
                let r2 = di * di + dj * dj;
                if [1, 2, 4, 5].contains(&r2) && self.code(ui + di, uj + dj) != EMPTY {
                    return vec![];
                }
                if [8, 9, 10, 13].contains(&r2) {
                    if let Some(k) = movable(ui + di, uj + dj) {
                        let bearing = (di as f64).atan2(dj as f64).rem_euclid(std::f64::consts::TAU);
                        ring.push((bearing, r2, k));
                    }
                }
            }
        }
        ring.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        ring.into_iter().map(|(b, _, k)| (k, b)).collect()
    }

    /// `hold()`: grasp an adjacent movable object (one of Utak's 8 neighbouring squares, or
    /// with `strict_grasp` the rule of figure III.13). From then Utak and the object are one
    /// rigid sum object.
    pub fn hold(&mut self, which: Grasp) -> Result<ActionResult, ActionError> {
        if let Grasp::Direction(d) = which {
            finite("hold", "direction", d)?;
        }
        let mut r = ActionResult::nil(Action::Hold, 0.0, 0.0);
        if self.holding.is_some() {
            return Ok(r);
        }
        let cands = self.grasp_candidates();
        let pick = match which {
            Grasp::Any => cands.first().copied(),
            Grasp::Colour(c) => cands.iter().find(|(k, _)| self.bodies[*k].colour == c).copied(),
            Grasp::Direction(d) => {
                let gap = |b: f64| {
                    let x = (b - d).rem_euclid(std::f64::consts::TAU);
                    x.min(std::f64::consts::TAU - x)
                };
                // The neighbour whose compass sector holds the direction (strict: the nearest).
                let best = cands.iter().copied().min_by(|a, b| gap(a.1).total_cmp(&gap(b.1)));
                best.filter(|c| self.cfg.strict_grasp || gap(c.1) <= std::f64::consts::PI / 8.0 + 1e-12)
            }
        };
        if let Some((k, bearing)) = pick {
            self.holding = Some(k);
            r.response = Response::Ok;
            r.object = Some(k);
            r.direction = bearing;
        }
        Ok(r)
    }

    /// `letgo()`: release the held object. Utak's own square never obstructs his slides, which
    /// is the OVERLAY procedure of III.1.2.1: he can slide out of an object's square.
    pub fn letgo(&mut self) -> ActionResult {
        let mut r = ActionResult::nil(Action::Letgo, 0.0, 0.0);
        if let Some(k) = self.holding.take() {
            r.response = Response::Ok;
            r.object = Some(k);
        }
        r
    }

    /// `pushto(d, dir)`: translate the sum object (Utak and the held object). Halts `epsilon`
    /// before the earlier of the object's contact (its closed polygon meeting the open
    /// interior of an occupied square) and Utak's own.
    pub fn pushto(&mut self, d: f64, dir: f64) -> Result<ActionResult, ActionError> {
        finite("pushto", "distance", d)?;
        finite("pushto", "direction", dir)?;
        let Some(k) = self.holding else {
            return Ok(ActionResult::nil(Action::Pushto, d, dir));
        };
        let u = direction(dir) * d.signum();
        let dist = d.abs();
        let (a, response) = halted(dist, self.sum_translate_contact(k, u, dist), self.cfg.epsilon);
        // (A shorter push keeps the object free: it meets no occupied square's interior before
        // its contact.)
        let (a, response) = self.sound_point_halt(self.utak, u, a, response);
        if a > 0.0 {
            let v = u * a;
            self.utak = self.utak + v;
            self.bodies[k].translate(v);
            self.redraw(k);
        }
        Ok(ActionResult { action: Action::Pushto, intended: d, achieved: a.copysign(d), direction: dir, response, object: Some(k) })
    }

    /// `turn(phi)`: rotate the sum object about Utak's position by `phi` radians (positive =
    /// clockwise); Utak's heading turns with it. Halts so that no point moves back more than
    /// `epsilon` from the contact.
    pub fn turn(&mut self, phi: f64) -> Result<ActionResult, ActionError> {
        finite("turn", "angle", phi)?;
        let Some(k) = self.holding else {
            return Ok(ActionResult::nil(Action::Turn, phi, 0.0));
        };
        let pivot = self.utak;
        let cw = phi >= 0.0;
        let (a, rotation, response) = self.sum_turn(k, phi.abs(), cw);
        if a > 0.0 {
            let signed = if cw { rotation } else { -rotation };
            self.bodies[k].turn_about(pivot, signed);
            // Reduced first, so a turn by 1e17 leaves the heading as precise as any other.
            self.heading = (reduce_angle(self.heading) + reduce_angle(signed)).rem_euclid(std::f64::consts::TAU);
            self.redraw(k);
        }
        Ok(ActionResult {
            action: Action::Turn,
            intended: phi,
            achieved: if cw { a } else { -a },
            direction: self.heading,
            response,
            object: Some(k),
        })
    }

    /// The first contact of the sum object (held body `k` and Utak at his position)
    /// translating along unit `u`, within `dist`: the earlier of the body's and Utak's point's.
    pub(crate) fn sum_translate_contact(&self, k: usize, u: P2, dist: f64) -> Option<f64> {
        let code = k as u16 + 2;
        let (obj, pt) = match self.cfg.mode {
            Mode::Digital | Mode::Thesis1979 => {
                let ign = Ignore { code, own: self.utak_square() };
                (self.body_translate_digital(k, u, dist, ign), self.point_contact(self.utak, u, dist, code))
            }
            Mode::Exact | Mode::Focus => {
                (self.body_translate_exact(k, u, dist), self.point_contact_exact(self.utak, u, dist, Some(k)))
            }
        };
        match (obj, pt) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// Where a turn of the sum object by `amount >= 0` about Utak halts, in the mode's way.
    pub(crate) fn sum_turn_halt(&self, k: usize, amount: f64, cw: bool) -> (f64, Response) {
        let (a, _, response) = self.sum_turn(k, amount, cw);
        (a, response)
    }

    /// As [`Tabletop::sum_turn_halt`], with the rotation that puts the object there between
    /// the achieved angle and the response: the achieved angle itself, but in the `thesis1979`
    /// mode after whole revolutions the same position reduced by them.
    fn sum_turn(&self, k: usize, amount: f64, cw: bool) -> (f64, f64, Response) {
        let pivot = self.utak;
        if self.cfg.mode == Mode::Thesis1979 {
            return self.thesis1979_turn(k, pivot, amount, cw);
        }
        let contact = if self.cfg.mode.is_cartesian() {
            self.body_rotate_exact(k, pivot, amount, cw)
        } else {
            let ign = Ignore { code: k as u16 + 2, own: self.utak_square() };
            self.body_rotate_digital(k, pivot, amount, cw, ign)
        };
        let r_max = self.bodies[k].current().iter().map(|&v| (v - pivot).norm()).fold(0.0, f64::max);
        let (a, response) = halted(amount, contact.filter(|&c| c <= amount), self.cfg.epsilon / r_max.max(1e-12));
        (a, a, response)
    }

    /// The turn the thesis implemented (III.1.1, "the second method"): test positions every
    /// 10 degrees for obstructing squares, then bisect the last step to within 2 degrees.
    ///
    /// 10 degrees divide a revolution, so the test positions repeat after 36 steps: a turn of
    /// more than a revolution tests the first revolution's steps (which decide every whole
    /// step after them) and then only its last, partial step, reduced by the whole
    /// revolutions. That is the outcome stepping through the whole angle gives (in exact
    /// arithmetic), at the cost of one revolution, so `turn(1e300)` answers at once. It answers
    /// `(achieved, rotation, response)`: after whole revolutions a halt inside the last step is
    /// achieved `phi - (unachieved part)`, rounded as floats round (to `phi` itself when `phi`
    /// is huge), while the object is put exactly where the test found it free.
    fn thesis1979_turn(&self, k: usize, pivot: P2, phi: f64, cw: bool) -> (f64, f64, Response) {
        let step = 10f64.to_radians();
        let tol = 2f64.to_radians();
        let code = k as u16 + 2;
        let collides = |a: f64| {
            let poly = self.bodies[k].turned_polygon(pivot, if cw { a } else { -a });
            let mut hit = false;
            digitize(&[&poly[..]], self.w, self.h, |i, j| {
                let c = self.owner[j * self.w + i];
                hit |= c != EMPTY && c != code;
            });
            // Squares off the TABLE are verge.
            hit || poly.iter().any(|p| p.x < 0.0 || p.y < 0.0 || p.x > self.w as f64 || p.y > self.h as f64)
        };
        // Steps from the free position `good` up to `to`; where one is obstructed, the last
        // free position after bisecting it.
        let steps = |mut good: f64, to: f64| {
            while good < to {
                let next = (good + step).min(to);
                if collides(next) {
                    let mut bad = next;
                    while bad - good > tol {
                        let mid = 0.5 * (good + bad);
                        if collides(mid) {
                            bad = mid;
                        } else {
                            good = mid;
                        }
                    }
                    return Some(good);
                }
                good = next;
            }
            None
        };
        let tau = std::f64::consts::TAU;
        if phi <= tau {
            return match steps(0.0, phi) {
                Some(good) => (good, good, Response::Hit),
                None => (phi, phi, Response::Ok),
            };
        }
        if let Some(good) = steps(0.0, tau) {
            return (good, good, Response::Hit);
        }
        // Every whole step is free; the last step runs from the last whole step to `phi`.
        let r = reduce_angle(phi).rem_euclid(tau);
        let whole = ((r / step).floor() * step).min(r);
        match steps(whole, r) {
            Some(good) => (phi - (r - good), good, Response::Hit),
            None => (phi, r, Response::Ok),
        }
    }

    /// The focus method (cure 2 of III.3) for Utak's point: find the contact on the TABLE,
    /// then re-project the Cartesian shapes near it through a window of cells half the size,
    /// and again, `focus_levels` times. Cells that meet a shape only grow finer, so the
    /// contact moves forward monotonically and converges to the Cartesian one; a gap
    /// narrower than the last cells stops Utak.
    ///
    /// Utak's own cell never counts as a cell, at every level (as his own square on the
    /// TABLE). When it is occupied, the next level looks again inside it, so a shape sharing
    /// his square is found there; elsewhere a level only searches on from the previous level's
    /// contact. When his own cell of the last level (with `focus_levels = 0`, his square) is
    /// occupied, there is no finer level to look in it: there the contact is the Cartesian
    /// one of his point with the shapes ([`crate::contact::point_ring`]), so he never enters a
    /// shape inside his own cell, however small `epsilon` is.
    ///
    /// A contact within [`TOL`] beyond `d` counts, answered as `d` (a slide ending exactly
    /// on a cell's corner computes its contact there a rounding beyond its end).
    pub fn focus_contact(&self, p: P2, u: P2, d: f64, skip: Option<usize>) -> Option<f64> {
        let own_exit = |cell: f64| {
            let (i, j) = ((p.x / cell).floor(), (p.y / cell).floor());
            let mut t = f64::INFINITY;
            for (pc, uc, lo) in [(p.x, u.x, i * cell), (p.y, u.y, j * cell)] {
                if uc > 0.0 {
                    t = t.min((lo + cell - pc) / uc);
                } else if uc < 0.0 {
                    t = t.min((lo - pc) / uc);
                }
            }
            t
        };
        let (mut contact, mut own_occupied) = self.focus_scan(p, u, 0, 0.0, d, skip);
        for level in 1..=self.cfg.focus_levels {
            let mut found = None;
            let mut occupied = false;
            if own_occupied {
                let reach = own_exit(0.5f64.powi(level as i32 - 1)).min(d);
                (found, occupied) = self.focus_scan(p, u, level, 0.0, reach, skip);
            }
            if found.is_none() {
                if let Some(t) = contact {
                    found = self.focus_scan(p, u, level, t, d, skip).0;
                }
            }
            contact = found;
            own_occupied = occupied;
            if contact.is_none() && !own_occupied {
                return None;
            }
        }
        if own_occupied {
            let reach = own_exit(0.5f64.powi(self.cfg.focus_levels as i32)).min(d);
            if let Some(t) = self.point_contact_rings(p, u, reach, skip) {
                contact = Some(contact.map_or(t, |c| c.min(t)));
            }
        }
        contact.filter(|&t| t <= d + TOL).map(|t| t.min(d))
    }

    /// One level of the focus method: the first contact along the ray within `[from, to]`
    /// (`TOL` beyond `to` counting) with the closed cells of side `2^-level` that the shapes (other than `skip`) meet,
    /// Utak's own cell excepted, scanning 16x16-cell windows; and whether his own cell is
    /// occupied (when the scan starts at his position).
    fn focus_scan(&self, p: P2, u: P2, level: u32, from: f64, to: f64, skip: Option<usize>) -> (Option<f64>, bool) {
        const WIN: usize = 16;
        let cell = 0.5f64.powi(level as i32);
        let own = ((p.x / cell).floor(), (p.y / cell).floor());
        let reach = (WIN / 2 - 1) as f64 * cell;
        let mut grid = [false; WIN * WIN];
        let mut own_occupied = false;
        let mut t0 = from;
        loop {
            // A window of WIN x WIN cells with p(t0) in its middle; it holds every cell
            // within `reach` of p(t0), so contacts up to there are complete.
            let q = p + u * t0;
            let (ci, cj) = ((q.x / cell).floor() - (WIN / 2) as f64, (q.y / cell).floor() - (WIN / 2) as f64);
            let (ox, oy) = (ci * cell, cj * cell);
            grid.iter_mut().for_each(|g| *g = false);
            let to_win = |v: P2| P2::new((v.x - ox) / cell, (v.y - oy) / cell);
            let win = crate::geom::Aabb { x0: ox, y0: oy, x1: ox + WIN as f64 * cell, y1: oy + WIN as f64 * cell };
            let mut stamp = |ring: &[P2]| {
                let local: Vec<P2> = ring.iter().map(|&v| to_win(v)).collect();
                digitize(&[&local[..]], WIN, WIN, |i, j| grid[j * WIN + i] = true);
            };
            for (m, b) in self.bodies.iter().enumerate() {
                if Some(m) != skip && b.aabb().meets(win) {
                    stamp(b.current());
                }
            }
            for tri in &self.verge_pieces {
                if crate::geom::Aabb::of(tri).meets(win) {
                    stamp(tri);
                }
            }
            // Contacts are measured from Utak's start, not from p(t0): a cell the path only
            // touches at p(t0) (the previous level's contact on a cell's corner) is a contact;
            // only at the start itself is a touch while moving away none.
            let lp = to_win(p);
            let mut best = f64::INFINITY;
            for j in 0..WIN {
                for i in 0..WIN {
                    if !grid[j * WIN + i] {
                        continue;
                    }
                    if (ci + i as f64, cj + j as f64) == own {
                        own_occupied = true;
                        continue;
                    }
                    let bx = [i as f64, j as f64, i as f64 + 1.0, j as f64 + 1.0];
                    if let Some(s) = crate::contact::point_box(lp, u, bx) {
                        best = best.min(s * cell);
                    }
                }
            }
            if best <= t0 + reach {
                return ((best <= to + TOL).then_some(best), own_occupied);
            }
            if t0 + reach >= to + TOL {
                return (None, own_occupied);
            }
            t0 += reach;
        }
    }

    /// Whether the state is one TABLETOP can be in (the invariant after every action, SPEC
    /// §2), by the rules a world is loaded by:
    ///
    /// - Utak's position and heading and every object's pose and vertices are finite numbers,
    ///   Utak is on the TABLE and every object's vertices lie on it;
    /// - the held object, if any, exists and is movable;
    /// - the TABLE shows the verge's and the objects' digital representations, and every
    ///   object's recorded squares are its digital representation;
    /// - in the digital modes (`digital`, `thesis1979`): no two digital representations share
    ///   a square, except a fixed object's with the verge; no square in or on whose closed
    ///   area Utak lies is occupied, except by a movable object (the overlay case of
    ///   III.1.2.1: the object he holds or just let go);
    /// - in the Cartesian modes (`exact`, `focus`), where digital representations may share
    ///   squares (the TABLE is only the broad phase): no movable object's interior overlaps
    ///   another object or the outside of the verge by more than [`crate::geom::TOL`], and
    ///   Utak is neither inside an object nor outside the verge (deeper than `TOL`).
    ///
    /// The error names the object (or Utak) and the field, as a [`crate::world::WorldError`]
    /// does: `object "box", field pose: shares square (3, 4) with object "wall"`.
    pub fn check_invariants(&self) -> Result<(), String> {
        self.scalar_fault()?;
        for b in &self.bodies {
            let obj = |f: &str| format!("object {:?}, field pose: {f}", b.name);
            if !(b.theta().is_finite() && b.offset().is_finite()) {
                return Err(obj(&format!(
                    "({}, ({}, {})) is not a finite pose",
                    b.theta(),
                    b.offset().x,
                    b.offset().y
                )));
            }
            if let Some(f) = self.off_table(b.current()) {
                return Err(obj(&f));
            }
        }
        self.table_fault()?;
        if self.cfg.mode.is_cartesian() {
            self.cartesian_fault()?;
        }
        self.utak_fault()
    }

    /// Utak's position and heading finite and on the TABLE, the held object movable.
    pub(crate) fn scalar_fault(&self) -> Result<(), String> {
        let p = self.utak;
        if !(p.is_finite() && p.x >= 0.0 && p.y >= 0.0 && p.x < self.w as f64 && p.y < self.h as f64) {
            return Err(format!("field utak.position: ({}, {}) is not on the {} x {} TABLE", p.x, p.y, self.w, self.h));
        }
        if !self.heading.is_finite() {
            return Err(format!("field utak.heading: {} is not a finite number", self.heading));
        }
        match self.holding {
            Some(k) if k >= self.bodies.len() => {
                Err(format!("field holding: {k} names no object (there are {})", self.bodies.len()))
            }
            Some(k) if !self.bodies[k].movable => {
                Err(format!("field holding: object {:?} is fixed; only a movable object can be held", self.bodies[k].name))
            }
            _ => Ok(()),
        }
    }

    /// The first vertex that is not a finite point of the TABLE, described.
    pub(crate) fn off_table(&self, ring: &[P2]) -> Option<String> {
        let (w, h) = (self.w as f64, self.h as f64);
        ring.iter().position(|p| !(p.x >= 0.0 && p.x <= w && p.y >= 0.0 && p.y <= h)).map(|v| {
            format!("vertex {v} at ({}, {}) lies off the {} x {} TABLE", ring[v].x, ring[v].y, self.w, self.h)
        })
    }

    /// The TABLE against the digital representations computed afresh: in the digital modes
    /// no square shared (but a fixed object's with the verge), in every mode the TABLE
    /// showing the verge, else the lowest-numbered object on each square.
    pub(crate) fn table_fault(&self) -> Result<(), String> {
        let (w, h) = (self.w, self.h);
        let cartesian = self.cfg.mode.is_cartesian();
        let mut seen = vec![EMPTY; w * h];
        let (fw, fh) = (w as f64 + 2.0, h as f64 + 2.0);
        let frame = [P2::new(-2.0, -2.0), P2::new(fw, -2.0), P2::new(fw, fh), P2::new(-2.0, fh)];
        digitize(&[&frame[..], &self.verge[..]], w, h, |i, j| seen[j * w + i] = VERGE);
        let name = |c: u16| match c {
            VERGE => "the verge".to_string(),
            c => format!("object {:?}", self.bodies[(c - 2) as usize].name),
        };
        for (k, b) in self.bodies.iter().enumerate() {
            let code = k as u16 + 2;
            let mut fault = None;
            let mut squares = Vec::new();
            digitize(&[b.current()], w, h, |i, j| {
                let s = j * w + i;
                squares.push(s as u32);
                match seen[s] {
                    EMPTY => seen[s] = code,
                    VERGE if !b.movable || cartesian => {}
                    _ if cartesian => {}
                    c => {
                        if fault.is_none() {
                            fault = Some((c, i, j));
                        }
                    }
                }
            });
            if let Some((c, i, j)) = fault {
                // Name the object that moved: the movable one of the two.
                let other_movable = c >= 2 && self.bodies[(c - 2) as usize].movable;
                let (at, with) = if !b.movable && other_movable { (name(c), name(code)) } else { (name(code), name(c)) };
                return Err(format!("{at}, field pose: shares square ({i}, {j}) with {with}"));
            }
            // A fixed object's squares shared with the verge show as verge and are not its.
            if !b.movable {
                squares.retain(|&s| seen[s as usize] != VERGE);
            }
            if squares != b.squares {
                return Err(format!("object {:?}: its recorded squares are not its digital representation", b.name));
            }
        }
        if let Some(s) = (0..w * h).find(|&s| seen[s] != self.owner[s]) {
            return Err(format!(
                "the TABLE shows {} on square ({}, {}), the digital representations {}",
                self.code_name(self.owner[s]),
                s % w,
                s / w,
                self.code_name(seen[s])
            ));
        }
        Ok(())
    }

    /// The Cartesian modes: no movable object overlapping another object or the outside of
    /// the verge (open interiors, deeper than `TOL`), Utak not outside the verge.
    pub(crate) fn cartesian_fault(&self) -> Result<(), String> {
        for (k, b) in self.bodies.iter().enumerate() {
            if !b.movable {
                continue;
            }
            let mut fault: Option<usize> = None;
            for tri in b.triangles() {
                self.cartesian_pieces(crate::geom::Aabb::of(&tri), Some(k), |g, piece| {
                    // Pairs of movable objects once; fixed ones never move.
                    let skip = g < self.bodies.len() && self.bodies[g].movable && g < k;
                    if fault.is_none() && !skip && crate::contact::overlap(&tri, piece) {
                        fault = Some(g);
                    }
                });
                if fault.is_some() {
                    break;
                }
            }
            if let Some(g) = fault {
                let what = if g == self.bodies.len() {
                    "reaches outside the verge".to_string()
                } else {
                    format!("overlaps object {:?}", self.bodies[g].name)
                };
                return Err(format!("object {:?}, field pose: {what}", b.name));
            }
        }
        let p = self.utak;
        if self.verge_pieces.iter().any(|t| inside_deeper(t, p)) {
            return Err(format!("field utak.position: ({}, {}) lies outside the verge", p.x, p.y));
        }
        Ok(())
    }

    /// Utak free: in the digital modes not in or on an occupied square, except a movable
    /// object's (the overlay case: after a letgo he may even slide on inside its polygon, as
    /// far as his own square goes); in the Cartesian modes not inside an object.
    pub(crate) fn utak_fault(&self) -> Result<(), String> {
        let p = self.utak;
        if !self.cfg.mode.is_cartesian() {
            if let Some((i, j, c)) = self.digital_footing_fault(p) {
                return Err(format!(
                    "field utak.position: ({}, {}) is in or on square ({i}, {j}) of {}",
                    p.x,
                    p.y,
                    self.code_name(c)
                ));
            }
            return Ok(());
        }
        for b in &self.bodies {
            if b.aabb().inflated(TOL).meets(crate::geom::Aabb::of(&[p])) && inside_deeper(b.current(), p) {
                return Err(format!("field utak.position: ({}, {}) is inside object {:?}", p.x, p.y, b.name));
            }
        }
        Ok(())
    }
}

impl Tabletop {
    /// In the digital modes, the first occupied square (and its owner code) in or on whose
    /// closed area, grown by [`TOL`], Utak at `p` would lie, but a movable object's (the
    /// overlay case): where a world file may not put him.
    pub(crate) fn digital_footing_fault(&self, p: P2) -> Option<(i64, i64, u16)> {
        self.closed_squares_at(p).into_iter().find_map(|(i, j)| {
            let c = self.code(i, j);
            let overlay = c >= 2 && self.bodies[(c - 2) as usize].movable;
            (c != EMPTY && !overlay).then_some((i, j, c))
        })
    }

    /// A halt of Utak's point (moving from `p` along unit `u`, `a` of the way, answered
    /// `response`) made sound in the digital modes: where `p + a u` lies within [`TOL`] of an
    /// occupied square (`digital_footing_fault`), a position the contact's exact closed squares
    /// allow but no world file may give him (at grazing incidence the back-off `epsilon` along
    /// the motion is less than `TOL` across a square's side, and so is a tiny `epsilon`, or a
    /// full motion ending a hair short of a square), he backs off further, by
    /// `max(epsilon, TOL)`, then twice that, and so on, to the first position the load rule
    /// accepts (at worst his start), and the motion answers `HIT!`. Every other halt is the
    /// SPEC's number, unchanged.
    pub(crate) fn sound_point_halt(&self, p: P2, u: P2, a: f64, response: Response) -> (f64, Response) {
        if self.cfg.mode.is_cartesian() || a <= 0.0 || self.digital_footing_fault(p + u * a).is_none() {
            return (a, response);
        }
        let mut back = self.cfg.epsilon.max(TOL);
        loop {
            let b = a - back;
            if b <= 0.0 {
                return (0.0, Response::Hit);
            }
            if self.digital_footing_fault(p + u * b).is_none() {
                return (b, Response::Hit);
            }
            back *= 2.0;
        }
    }
}

/// Whether `p` lies inside the ring deeper than [`TOL`] (boundary and near-boundary points
/// do not count).
fn inside_deeper(ring: &[P2], p: P2) -> bool {
    let n = ring.len();
    crate::geom::point_in_ring(ring, p)
        && (0..n).all(|k| crate::geom::point_segment_distance(p, ring[k], ring[(k + 1) % n]) > TOL)
}
