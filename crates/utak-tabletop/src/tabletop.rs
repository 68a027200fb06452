//! The TABLETOP state: the TABLE array, the objects, Utak, and the options of the simulation.

use crate::body::Body;
use crate::digital::{digitize, square_of};
use crate::geom::{simple_polygon_fault, P2, TOL};
use crate::triangulate::triangles;
use crate::world::{WorldError, WorldSpec};

/// How contacts are computed (SPEC §2 "Collision modes").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    /// The thesis's TABLETOP: obstacles are the occupied squares; turns are exact.
    Digital,
    /// As `Digital`, but turns as the thesis implemented them: 10 degree steps, then
    /// bisection to 2 degrees (can jump over a small obstacle, figure III.11).
    Thesis1979,
    /// Cure 1 of III.3: contacts between the Cartesian shapes; the TABLE is only the broad
    /// phase. Utak is a disk of diameter `min_gap`.
    Exact,
    /// As `Exact`, but slides by the focus method (cure 2): re-projection through ever
    /// smaller windows.
    Focus,
}

impl Mode {
    /// Parse `"digital" | "thesis1979" | "exact" | "focus"`.
    pub fn parse(s: &str) -> Option<Mode> {
        match s.to_ascii_lowercase().as_str() {
            "digital" => Some(Mode::Digital),
            "thesis1979" => Some(Mode::Thesis1979),
            "exact" => Some(Mode::Exact),
            "focus" => Some(Mode::Focus),
            _ => None,
        }
    }
    /// The mode's name as [`Mode::parse`] reads it.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Digital => "digital",
            Mode::Thesis1979 => "thesis1979",
            Mode::Exact => "exact",
            Mode::Focus => "focus",
        }
    }
    /// Whether contacts are Cartesian.
    pub fn is_cartesian(self) -> bool {
        matches!(self, Mode::Exact | Mode::Focus)
    }
}

/// Options of a simulation.
///
/// ```
/// let c = utak_tabletop::Config { epsilon: 0.05, ..Default::default() };
/// assert_eq!(c.min_gap, 0.02);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Contact computation.
    pub mode: Mode,
    /// Back-off distance of every halted motion, in `(0, 1)`. Any such value is sound: a halt
    /// that would leave Utak within [`crate::geom::TOL`] of an occupied square (at grazing
    /// incidence, or with `epsilon` below `TOL`) backs off further (see `docs/tabletop.md`).
    pub epsilon: f64,
    /// In the Cartesian modes, a gap narrower than this stops Utak.
    pub min_gap: f64,
    /// The grasp rule of figure III.13 (20 nearest squares empty, object in the ring of 24).
    pub strict_grasp: bool,
    /// Levels of the focus method (cell size `2^-levels` at the last), at most
    /// [`MAX_FOCUS_LEVELS`].
    pub focus_levels: u32,
}

/// The most levels the focus method may take: its last cells, `2^-30` (9.3e-10), are already
/// finer than coordinates are meaningful ([`crate::geom::TOL`]); much finer ones outrun the
/// floats (62 levels overflow the window arithmetic).
pub const MAX_FOCUS_LEVELS: u32 = 30;

impl Default for Config {
    fn default() -> Self {
        Config { mode: Mode::Digital, epsilon: 0.01, min_gap: 0.02, strict_grasp: false, focus_levels: 7 }
    }
}

/// The answer to an action: `OK`, `HIT!` or `NIL` (SPEC §2 "Actions").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Response {
    /// Achieved what was intended.
    Ok,
    /// Halted early by an obstruction.
    Hit,
    /// Not possible in this state; nothing changed.
    Nil,
}

impl Response {
    /// `"OK"`, `"HIT!"` or `"NIL"`, as TABLETOP types it.
    pub fn as_str(self) -> &'static str {
        match self {
            Response::Ok => "OK",
            Response::Hit => "HIT!",
            Response::Nil => "NIL",
        }
    }
}

/// Which of the five motor outputs an [`ActionResult`] answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Action {
    /// `slide(d, dir)`.
    Slide,
    /// `hold()`.
    Hold,
    /// `letgo()`.
    Letgo,
    /// `pushto(d, dir)`.
    Pushto,
    /// `turn(phi)`.
    Turn,
}

/// What an action did: the intended and achieved amounts (distance or angle) and the response.
/// This is Utak's proprioception (figure III.15: `(ROLL 5.0 NE)` answered `(4.24264 0.785398)`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActionResult {
    /// The action.
    pub action: Action,
    /// Intended distance or angle (signed).
    pub intended: f64,
    /// Achieved distance or angle (same sign as intended, never larger in magnitude).
    pub achieved: f64,
    /// Direction of a slide or pushto (radians clockwise from north, as given).
    pub direction: f64,
    /// `OK`, `HIT!` or `NIL`.
    pub response: Response,
    /// The object grasped, pushed or turned (index into the objects), if any.
    pub object: Option<usize>,
}

impl ActionResult {
    pub(crate) fn nil(action: Action, intended: f64, direction: f64) -> Self {
        ActionResult { action, intended, achieved: 0.0, direction, response: Response::Nil, object: None }
    }
}

/// Owner code of an empty square.
pub(crate) const EMPTY: u16 = 0;
/// Owner code of a verge square.
pub(crate) const VERGE: u16 = 1;

/// The whole simulated world.
#[derive(Clone, Debug)]
pub struct Tabletop {
    pub(crate) w: usize,
    pub(crate) h: usize,
    /// Per square: 0 empty, 1 verge, `k + 2` object `k`.
    pub(crate) owner: Vec<u16>,
    pub(crate) verge: Vec<P2>,
    /// Triangles of the frame between the TABLE's outside and the verge (exact modes).
    pub(crate) verge_pieces: Vec<[P2; 3]>,
    pub(crate) bodies: Vec<Body>,
    pub(crate) utak: P2,
    pub(crate) heading: f64,
    pub(crate) holding: Option<usize>,
    pub(crate) cfg: Config,
}

impl Tabletop {
    /// Build a world, or say what is wrong with it (nothing is half-loaded).
    ///
    /// ```
    /// use utak_tabletop::{world::{WorldSpec, ObjectSpec}, geom::P2, Config, Tabletop};
    /// let mut w = WorldSpec::room(10, 10, P2::new(2.5, 2.5));
    /// w.objects.push(ObjectSpec { name: "box".into(), colour: 'B', movable: true,
    ///     polygon: vec![P2::new(5.0, 5.0), P2::new(6.0, 5.0), P2::new(6.0, 6.0)] });
    /// let e = Tabletop::new(&w, Config::default()).unwrap_err();
    /// assert_eq!(e.field, "colour");
    /// ```
    pub fn new(spec: &WorldSpec, cfg: Config) -> Result<Tabletop, WorldError> {
        let (w, h) = (spec.width, spec.height);
        if w == 0 || h == 0 || w > 16384 || h > 16384 || w * h > 1 << 26 {
            return Err(WorldError::new(
                None,
                "size",
                format!("{w} x {h}: each side must be 1..=16384, and at most 2^26 squares in all"),
            ));
        }
        if !(cfg.epsilon.is_finite() && cfg.epsilon > 0.0 && cfg.epsilon < 1.0) {
            return Err(WorldError::new(None, "epsilon", format!("{} must be in (0, 1)", cfg.epsilon)));
        }
        if !(cfg.min_gap.is_finite() && cfg.min_gap >= 0.0 && cfg.min_gap < 1.0) {
            return Err(WorldError::new(None, "min_gap", format!("{} must be in [0, 1)", cfg.min_gap)));
        }
        if cfg.focus_levels > MAX_FOCUS_LEVELS {
            return Err(WorldError::new(
                None,
                "focus_levels",
                format!("{} must be at most {MAX_FOCUS_LEVELS}", cfg.focus_levels),
            ));
        }
        let inside_table = |ring: &[P2]| {
            ring.iter().position(|p| !(p.x >= 0.0 && p.x <= w as f64 && p.y >= 0.0 && p.y <= h as f64))
        };
        if let Some(f) = simple_polygon_fault(&spec.verge) {
            return Err(WorldError::new(None, "verge", format!("polygon {f}")));
        }
        if let Some(k) = inside_table(&spec.verge) {
            return Err(WorldError::new(None, "verge", format!("vertex {k} lies off the {w} x {h} TABLE")));
        }
        let verge = crate::geom::ccw(&spec.verge);
        let frame = [
            P2::new(-2.0, -2.0),
            P2::new(w as f64 + 2.0, -2.0),
            P2::new(w as f64 + 2.0, h as f64 + 2.0),
            P2::new(-2.0, h as f64 + 2.0),
        ];
        let mut owner = vec![EMPTY; w * h];
        digitize(&[&frame[..], &verge[..]], w, h, |i, j| owner[j * w + i] = VERGE);
        let mut bodies: Vec<Body> = Vec::with_capacity(spec.objects.len());
        for (k, o) in spec.objects.iter().enumerate() {
            let name = Some(o.name.as_str());
            if o.name.is_empty() {
                return Err(WorldError::new(Some(&format!("#{k}")), "name", "must not be empty"));
            }
            if spec.objects[..k].iter().any(|p| p.name == o.name) {
                return Err(WorldError::new(name, "name", "is used by an earlier object"));
            }
            if !o.colour.is_ascii_uppercase() || o.colour == 'B' {
                return Err(WorldError::new(
                    name,
                    "colour",
                    format!("{:?} must be one letter A-Z other than B (the verge's)", o.colour),
                ));
            }
            if let Some(f) = simple_polygon_fault(&o.polygon) {
                return Err(WorldError::new(name, "polygon", format!("polygon {f}")));
            }
            if let Some(v) = inside_table(&o.polygon) {
                return Err(WorldError::new(name, "polygon", format!("vertex {v} lies off the {w} x {h} TABLE")));
            }
            if bodies.len() >= (u16::MAX - 2) as usize {
                return Err(WorldError::new(name, "objects", "too many objects"));
            }
            let mut b = Body::new(&o.name, o.colour as u8, o.movable, o.polygon.clone());
            let code = k as u16 + 2;
            let mut fault = None;
            let (mut inner, mut any) = (0usize, 0usize);
            let mut squares = Vec::new();
            digitize(&[b.current()], w, h, |i, j| {
                let s = j * w + i;
                any += 1;
                match owner[s] {
                    EMPTY => {
                        owner[s] = code;
                        squares.push(s as u32);
                        inner += 1;
                    }
                    VERGE if !o.movable => {}
                    VERGE => fault = fault.take().or(Some(format!("shares square ({i}, {j}) with the verge"))),
                    c => {
                        fault = fault.take().or(Some(format!(
                            "shares square ({i}, {j}) with object {:?}",
                            spec.objects[(c - 2) as usize].name
                        )))
                    }
                }
            });
            if let Some(f) = fault {
                return Err(WorldError::new(name, "polygon", f));
            }
            if any == 0 {
                // Its vertices are on the TABLE, so it reaches no square's interior by more
                // than TOL anywhere: a sliver the TABLE cannot show (SPEC §2: degenerate).
                return Err(WorldError::new(
                    name,
                    "polygon",
                    format!(
                        "polygon is degenerate: it is nowhere more than {TOL:e} thick (area {:e}), so it covers no square",
                        crate::geom::signed_area2(&o.polygon).abs() / 2.0
                    ),
                ));
            }
            if inner == 0 {
                return Err(WorldError::new(name, "polygon", "lies outside the verge (all its squares are verge)"));
            }
            b.squares = squares;
            bodies.push(b);
        }
        let mut t = Tabletop {
            w,
            h,
            owner,
            verge_pieces: triangles(&frame, &[&verge[..]]),
            verge,
            bodies,
            utak: spec.utak,
            heading: spec.heading,
            holding: None,
            cfg,
        };
        if !(spec.heading.is_finite()) {
            return Err(WorldError::new(None, "utak.heading", format!("{} is not a finite number", spec.heading)));
        }
        let p = spec.utak;
        if !(p.is_finite() && p.x >= 0.0 && p.y >= 0.0 && p.x < w as f64 && p.y < h as f64) {
            return Err(WorldError::new(None, "utak.position", format!("({}, {}) is not on the TABLE", p.x, p.y)));
        }
        for (i, j) in t.closed_squares_at(p) {
            let c = t.code(i, j);
            if c != EMPTY {
                return Err(WorldError::new(
                    None,
                    "utak.position",
                    format!("({}, {}) is in or on square ({i}, {j}) of {}", p.x, p.y, t.code_name(c)),
                ));
            }
        }
        t.heading = spec.heading;
        Ok(t)
    }

    /// The squares whose closed area (grown by [`TOL`]) contains `p`.
    pub(crate) fn closed_squares_at(&self, p: P2) -> Vec<(i64, i64)> {
        let mut out = Vec::with_capacity(4);
        for i in ((p.x - TOL).floor() as i64)..=((p.x + TOL).floor() as i64) {
            for j in ((p.y - TOL).floor() as i64)..=((p.y + TOL).floor() as i64) {
                out.push((i, j));
            }
        }
        out
    }

    /// Owner code of square `(i, j)`; squares off the TABLE are verge.
    #[inline]
    pub(crate) fn code(&self, i: i64, j: i64) -> u16 {
        if i < 0 || j < 0 || i >= self.w as i64 || j >= self.h as i64 {
            VERGE
        } else {
            self.owner[j as usize * self.w + i as usize]
        }
    }

    pub(crate) fn code_name(&self, c: u16) -> String {
        match c {
            EMPTY => "nothing".into(),
            VERGE => "the verge".into(),
            c => format!("object {:?}", self.bodies[(c - 2) as usize].name),
        }
    }

    /// TABLE width (columns).
    pub fn width(&self) -> usize {
        self.w
    }
    /// TABLE height (rows).
    pub fn height(&self) -> usize {
        self.h
    }
    /// The options in force.
    pub fn config(&self) -> &Config {
        &self.cfg
    }
    /// Change the options (the world stays as it is).
    pub fn set_config(&mut self, cfg: Config) {
        self.cfg = cfg;
    }
    /// Utak's position.
    pub fn utak(&self) -> P2 {
        self.utak
    }
    /// Utak's heading (radians clockwise from north).
    pub fn heading(&self) -> f64 {
        self.heading
    }
    /// The held object, if any.
    pub fn holding(&self) -> Option<usize> {
        self.holding
    }
    /// The objects.
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }
    /// The verge polygon (counter-clockwise).
    pub fn verge(&self) -> &[P2] {
        &self.verge
    }
    /// Utak's square (his digital representation).
    pub fn utak_square(&self) -> (i64, i64) {
        square_of(self.utak)
    }

    /// The colour letter shown on square `(i, j)`: `b'.'` empty, `b'B'` verge, the object's
    /// letter, or `b'*'` (the BUGMARK) on Utak's square. Off the TABLE: verge.
    pub fn colour_at(&self, i: i64, j: i64) -> u8 {
        if (i, j) == self.utak_square() {
            return b'*';
        }
        self.code_colour(self.code(i, j))
    }

    /// The colour under Utak: the OVERLAY variable of III.1.2.1 (`b'.'` unless his square is
    /// inside an object's digital representation).
    pub fn overlay(&self) -> u8 {
        let (i, j) = self.utak_square();
        self.code_colour(self.code(i, j))
    }

    pub(crate) fn code_colour(&self, c: u16) -> u8 {
        match c {
            EMPTY => b'.',
            VERGE => b'B',
            c => self.bodies[(c - 2) as usize].colour,
        }
    }

    /// Write the TABLE as colour letters, `out[j * width + i]` for square `(i, j)`.
    pub fn fill_table(&self, out: &mut [u8]) {
        for (o, &c) in out.iter_mut().zip(&self.owner) {
            *o = self.code_colour(c);
        }
        let (i, j) = self.utak_square();
        if i >= 0 && j >= 0 && (i as usize) < self.w && (j as usize) < self.h {
            out[j as usize * self.w + i as usize] = b'*';
        }
    }

    /// Whether square `(i, j)` is occupied by the verge or an object.
    pub fn occupied(&self, i: i64, j: i64) -> bool {
        self.code(i, j) != EMPTY
    }

    /// Index of the object with this owner code on square `(i, j)`, if an object is there.
    pub fn object_at(&self, i: i64, j: i64) -> Option<usize> {
        match self.code(i, j) {
            EMPTY | VERGE => None,
            c => Some((c - 2) as usize),
        }
    }

    /// The TABLE as text, north up (row `H-1` first), one line per row.
    pub fn render_ascii(&self) -> String {
        let mut buf = vec![0u8; self.w * self.h];
        self.fill_table(&mut buf);
        let mut s = String::with_capacity((self.w + 1) * self.h);
        for j in (0..self.h).rev() {
            s.push_str(std::str::from_utf8(&buf[j * self.w..(j + 1) * self.w]).unwrap());
            s.push('\n');
        }
        s
    }

    /// A 64-bit fingerprint of the whole state (bit-exact: positions, angles, the TABLE).
    /// Equal states give equal fingerprints on every platform (FNV-1a).
    pub fn fingerprint(&self) -> u64 {
        let mut hsh: u64 = 0xcbf29ce484222325;
        let mut eat = |v: u64| {
            for k in 0..8 {
                hsh ^= (v >> (8 * k)) & 0xff;
                hsh = hsh.wrapping_mul(0x100000001b3);
            }
        };
        eat(self.utak.x.to_bits());
        eat(self.utak.y.to_bits());
        eat(self.heading.to_bits());
        eat(self.holding.map_or(u64::MAX, |k| k as u64));
        for b in &self.bodies {
            eat(b.theta().to_bits());
            eat(b.offset().x.to_bits());
            eat(b.offset().y.to_bits());
        }
        for chunk in self.owner.chunks(4) {
            let mut v = 0u64;
            for (k, &c) in chunk.iter().enumerate() {
                v |= (c as u64) << (16 * k);
            }
            eat(v);
        }
        hsh
    }

    /// The movable state: Utak's position, heading, the held object, and every object's pose
    /// `(theta, offset)`. With [`Tabletop::restore`] this saves and restores a state exactly.
    pub fn poses(&self) -> (P2, f64, Option<usize>, Vec<(f64, P2)>) {
        (self.utak, self.heading, self.holding, self.bodies.iter().map(|b| (b.theta(), b.offset())).collect())
    }

    /// Restore a state saved by [`Tabletop::poses`] on a tabletop built from the same world.
    ///
    /// The state is validated as a world is at load, in the way of the mode in force (see
    /// [`Tabletop::check_invariants`]): finite numbers, every movable object's vertices on the
    /// TABLE, no overlap (digital representations in the digital modes, Cartesian interiors
    /// in the Cartesian ones), no movable object on the verge, Utak free, only a movable
    /// object held, fixed objects where they are. Refused, changing nothing, with an error
    /// naming the object (or Utak) and the field at fault.
    ///
    /// ```
    /// use utak_tabletop::{world::{WorldSpec, ObjectSpec}, geom::P2, Config, Tabletop};
    /// let mut w = WorldSpec::room(10, 10, P2::new(2.5, 2.5));
    /// w.objects.push(ObjectSpec { name: "box".into(), colour: 'A', movable: true,
    ///     polygon: vec![P2::new(5.0, 5.0), P2::new(6.0, 5.0), P2::new(6.0, 6.0), P2::new(5.0, 6.0)] });
    /// let mut t = Tabletop::new(&w, Config::default()).unwrap();
    /// let (p, h, k, mut poses) = t.poses();
    /// poses[0].1 = P2::new(-4.8, 0.0);          // the box onto the verge
    /// let e = t.restore(p, h, k, &poses).unwrap_err();
    /// assert!(e.starts_with("object \"box\", field pose: shares square"), "{e}");
    /// assert_eq!(t.bodies()[0].offset(), P2::new(0.0, 0.0));   // nothing changed
    /// ```
    pub fn restore(&mut self, utak: P2, heading: f64, holding: Option<usize>, poses: &[(f64, P2)]) -> Result<(), String> {
        if poses.len() != self.bodies.len() {
            return Err(format!("field poses: {} poses for {} objects", poses.len(), self.bodies.len()));
        }
        for (b, &(theta, off)) in self.bodies.iter().zip(poses) {
            if !(theta.is_finite() && off.is_finite()) {
                return Err(format!("object {:?}, field pose: ({theta}, ({}, {})) is not a finite pose", b.name, off.x, off.y));
            }
            if !b.movable && (theta, off) != (b.theta(), b.offset()) {
                return Err(format!(
                    "object {:?}, field pose: the object is fixed; its pose stays ({}, ({}, {}))",
                    b.name,
                    b.theta(),
                    b.offset().x,
                    b.offset().y
                ));
            }
        }
        let mut next = self.clone();
        next.utak = utak;
        next.heading = heading;
        next.holding = holding;
        next.scalar_fault()?;
        for (k, &(theta, off)) in poses.iter().enumerate() {
            if next.bodies[k].movable {
                next.bodies[k].set_pose(theta, off);
                if let Some(f) = next.off_table(next.bodies[k].current()) {
                    return Err(format!("object {:?}, field pose: {f}", next.bodies[k].name));
                }
            }
        }
        for k in 0..next.bodies.len() {
            if next.bodies[k].movable {
                let code = k as u16 + 2;
                for &s in &next.bodies[k].squares.clone() {
                    if next.owner[s as usize] == code {
                        next.owner[s as usize] = EMPTY;
                    }
                }
            }
        }
        for k in 0..next.bodies.len() {
            if next.bodies[k].movable {
                next.redraw(k);
            }
        }
        next.check_invariants()?;
        *self = next;
        Ok(())
    }

    /// Redraw body `k`'s digital representation after it moved.
    pub(crate) fn redraw(&mut self, k: usize) {
        if self.cfg.mode.is_cartesian() {
            return self.redraw_shared(k);
        }
        let code = k as u16 + 2;
        let mut squares = std::mem::take(&mut self.bodies[k].squares);
        for &s in &squares {
            if self.owner[s as usize] == code {
                self.owner[s as usize] = EMPTY;
            }
        }
        squares.clear();
        let (w, h) = (self.w, self.h);
        let owner = &mut self.owner;
        digitize(&[self.bodies[k].current()], w, h, |i, j| {
            let s = j * w + i;
            if owner[s] == EMPTY {
                owner[s] = code;
            }
            // Otherwise only a restore of impossible poses gets here; check_invariants says so.
            squares.push(s as u32);
        });
        self.bodies[k].squares = squares;
    }

    /// In the Cartesian modes digital representations may share squares. The TABLE shows on
    /// each square the verge, else the lowest-numbered object covering it, so what it shows
    /// depends on the state alone, never on the order of past moves.
    fn redraw_shared(&mut self, k: usize) {
        let old = std::mem::take(&mut self.bodies[k].squares);
        let (w, h) = (self.w, self.h);
        let mut new = Vec::with_capacity(old.len());
        digitize(&[self.bodies[k].current()], w, h, |i, j| new.push((j * w + i) as u32));
        self.bodies[k].squares = new;
        let mut region = self.bodies[k].aabb();
        for &s in &old {
            let (i, j) = ((s as usize % w) as f64, (s as usize / w) as f64);
            region = region.union(crate::geom::Aabb { x0: i, y0: j, x1: i + 1.0, y1: j + 1.0 });
        }
        let near: Vec<usize> = (0..self.bodies.len()).filter(|&m| self.bodies[m].aabb().inflated(1.0).meets(region)).collect();
        for &s in old.iter().chain(&self.bodies[k].squares) {
            if self.owner[s as usize] == VERGE {
                continue;
            }
            // Squares lists are in increasing order (digitize goes row by row).
            let first = near.iter().find(|&&m| self.bodies[m].squares.binary_search(&s).is_ok());
            self.owner[s as usize] = first.map_or(EMPTY, |&m| m as u16 + 2);
        }
    }
}

#[cfg(test)]
mod load_tests {
    use super::*;
    use crate::world::ObjectSpec;

    fn load(polygon: Vec<P2>, movable: bool) -> Result<Tabletop, WorldError> {
        let mut w = WorldSpec::room(20, 20, P2::new(2.5, 2.5));
        w.objects.push(ObjectSpec { name: "sliver".into(), colour: 'S', movable, polygon });
        Tabletop::new(&w, Config::default())
    }

    #[test]
    fn a_sliver_is_degenerate_not_outside_the_verge() {
        let tri = vec![P2::new(10.0, 10.0), P2::new(11.0, 10.0), P2::new(10.5, 10.000000000002)];
        for movable in [false, true] {
            let e = load(tri.clone(), movable).unwrap_err();
            assert_eq!((e.object.as_deref(), e.field.as_str()), (Some("sliver"), "polygon"));
            assert!(e.message.contains("degenerate") && e.message.contains("covers no square"), "{e}");
            assert!(!e.message.contains("verge"), "{e}");
        }
        // A thin but long sliver too.
        let e = load(vec![P2::new(3.0, 4.0), P2::new(15.0, 4.0), P2::new(15.0, 4.0 + 5e-10)], true).unwrap_err();
        assert!(e.message.contains("degenerate"), "{e}");
        // Outside the verge is still said so.
        let e = load(vec![P2::new(0.1, 10.0), P2::new(0.4, 10.0), P2::new(0.3, 12.0)], false).unwrap_err();
        assert!(e.message.contains("outside the verge"), "{e}");
    }
}

#[cfg(test)]
mod restore_tests {
    //! Restoring a state validates it as a world is validated at load, in every mode; and
    //! `check_invariants` checks what it claims.
    use super::*;
    use crate::world::ObjectSpec;

    const MODES: [Mode; 4] = [Mode::Digital, Mode::Thesis1979, Mode::Exact, Mode::Focus];

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<P2> {
        vec![P2::new(x0, y0), P2::new(x1, y0), P2::new(x1, y1), P2::new(x0, y1)]
    }

    /// A 12 x 12 room: a movable box, a fixed wall off the grid lines, Utak near the SW.
    fn world(mode: Mode) -> Tabletop {
        let mut w = WorldSpec::room(12, 12, P2::new(2.5, 2.5));
        w.objects.push(ObjectSpec { name: "box".into(), colour: 'A', movable: true, polygon: rect(5.0, 5.0, 6.0, 6.0) });
        w.objects.push(ObjectSpec { name: "wall".into(), colour: 'W', movable: false, polygon: rect(8.5, 2.0, 9.5, 10.0) });
        Tabletop::new(&w, Config { mode, ..Default::default() }).unwrap()
    }

    /// Restore with the box at `off`, expecting a refusal that mentions every one of `says`
    /// and changes nothing.
    fn refused(mode: Mode, utak: P2, holding: Option<usize>, poses: &[(f64, P2)], says: &[&str]) {
        let mut t = world(mode);
        let before = t.fingerprint();
        let e = t.restore(utak, 0.0, holding, poses).expect_err(&format!("{mode:?}: {poses:?} {utak:?} accepted"));
        for s in says {
            assert!(e.contains(s), "{mode:?}: {e:?} does not say {s:?}");
        }
        assert_eq!(t.fingerprint(), before, "{mode:?}: a refused restore changed the state");
        t.check_invariants().unwrap();
    }

    fn poses(box_off: P2) -> Vec<(f64, P2)> {
        vec![(0.0, box_off), (0.0, P2::default())]
    }

    const U: P2 = P2::new(2.5, 2.5);

    #[test]
    fn non_finite_poses_are_refused() {
        for mode in MODES {
            refused(mode, U, None, &[(f64::NAN, P2::default()), (0.0, P2::default())], &["object \"box\"", "field pose", "finite"]);
            refused(mode, U, None, &poses(P2::new(f64::INFINITY, 0.0)), &["object \"box\"", "field pose", "finite"]);
            refused(mode, P2::new(f64::NAN, 2.5), None, &poses(P2::default()), &["utak.position"]);
            let mut t = world(mode);
            let e = t.restore(U, f64::NAN, None, &poses(P2::default())).unwrap_err();
            assert!(e.contains("utak.heading"), "{e}");
        }
    }

    #[test]
    fn objects_off_the_table_or_on_the_verge_are_refused() {
        for mode in MODES {
            refused(mode, U, None, &poses(P2::new(-20.0, 0.0)), &["object \"box\"", "field pose", "off the 12 x 12 TABLE"]);
            refused(mode, U, None, &poses(P2::new(0.0, 6.5)), &["object \"box\"", "field pose", "off the 12 x 12 TABLE"]);
            // Onto the verge ring (x in [0.3, 1.3]): on verge squares, and outside the verge polygon.
            let says: &[&str] = if mode.is_cartesian() { &["reaches outside the verge"] } else { &["shares square", "the verge"] };
            refused(mode, U, None, &poses(P2::new(-4.7, 0.0)), &[&["object \"box\"", "field pose"][..], says].concat());
        }
    }

    #[test]
    fn overlapping_objects_are_refused() {
        for mode in MODES {
            // The box over the wall's west side.
            let says: &[&str] = if mode.is_cartesian() { &["overlaps object \"wall\""] } else { &["shares square", "with object \"wall\""] };
            refused(mode, U, None, &poses(P2::new(3.0, 0.0)), &[&["object \"box\"", "field pose"][..], says].concat());
        }
        // Squares shared with a Cartesian gap of 0.3: refused in the digital modes, a state
        // the Cartesian ones reach.
        for mode in MODES {
            let mut t = world(mode);
            let r = t.restore(U, 0.0, None, &poses(P2::new(2.2, 0.0)));
            assert_eq!(r.is_ok(), mode.is_cartesian(), "{mode:?}: {r:?}");
            t.check_invariants().unwrap();
        }
    }

    #[test]
    fn holding_only_a_movable_object() {
        for mode in MODES {
            refused(mode, U, Some(1), &poses(P2::default()), &["field holding", "\"wall\" is fixed"]);
            refused(mode, U, Some(2), &poses(P2::default()), &["field holding", "names no object"]);
        }
    }

    #[test]
    fn fixed_objects_stay() {
        for mode in MODES {
            let p = vec![(0.0, P2::default()), (0.0, P2::new(-1.0, 0.0))];
            refused(mode, U, None, &p, &["object \"wall\"", "field pose", "fixed"]);
        }
    }

    #[test]
    fn utak_must_be_free() {
        for mode in MODES {
            // Inside the fixed wall, on its boundary, in the verge, off the TABLE.
            refused(mode, P2::new(9.0, 5.5), None, &poses(P2::default()), &["utak.position", "wall"]);
            refused(mode, P2::new(0.2, 5.5), None, &poses(P2::default()), &["utak.position"]);
            refused(mode, P2::new(12.5, 5.5), None, &poses(P2::default()), &["utak.position", "not on the 12 x 12 TABLE"]);
            if !mode.is_cartesian() {
                refused(mode, P2::new(8.0, 5.5), None, &poses(P2::default()), &["utak.position", "in or on square (8, 5)", "wall"]);
            }
        }
        // Inside the movable box: the overlay case of the digital modes (his square in the
        // object he just let go, where he may slide on); never in the Cartesian ones.
        for mode in MODES {
            let mut t = world(mode);
            let r = t.restore(P2::new(5.5, 5.5), 0.0, None, &poses(P2::default()));
            if mode.is_cartesian() {
                assert!(r.unwrap_err().contains("is inside object \"box\""));
            } else {
                r.unwrap();
                t.check_invariants().unwrap();
            }
        }
    }

    #[test]
    fn saved_states_restore_exactly() {
        for mode in MODES {
            let mut t = world(mode);
            t.slide(2.0, std::f64::consts::FRAC_PI_2).unwrap();
            t.slide(3.0, 0.0).unwrap();
            assert_eq!(t.hold(crate::Grasp::Any).unwrap().response, Response::Ok, "{mode:?}");
            t.pushto(1.5, std::f64::consts::FRAC_PI_2).unwrap();
            t.turn(0.4).unwrap();
            t.check_invariants().unwrap();
            let (p, h, k, ps) = t.poses();
            let mut u = world(mode);
            u.restore(p, h, k, &ps).unwrap();
            assert_eq!(u.fingerprint(), t.fingerprint(), "{mode:?}");
            u.check_invariants().unwrap();
        }
    }

    #[test]
    fn check_invariants_sees_bad_states() {
        for mode in MODES {
            type Spoil<'a> = &'a dyn Fn(&mut Tabletop);
            let bad: [(&str, Spoil); 6] = [
                ("finite", &|t| {
                    t.bodies[0].set_pose(f64::NAN, P2::default());
                    t.redraw(0);
                }),
                ("off the 12 x 12 TABLE", &|t| {
                    t.bodies[0].set_pose(0.0, P2::new(-20.0, 0.0));
                    t.redraw(0);
                }),
                ("wall", &|t| {
                    t.bodies[0].set_pose(0.0, P2::new(3.0, 0.0));
                    t.redraw(0);
                }),
                ("field holding", &|t| t.holding = Some(1)),
                ("utak.position", &|t| t.utak = P2::new(9.0, 5.5)),
                ("utak.heading", &|t| t.heading = f64::INFINITY),
            ];
            for (says, spoil) in bad {
                let mut t = world(mode);
                spoil(&mut t);
                let e = t.check_invariants().expect_err(&format!("{mode:?}: {says}"));
                assert!(e.contains(says), "{mode:?}: {e:?} does not say {says:?}");
            }
        }
    }
}
