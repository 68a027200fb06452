//! Integration tests: contact_oracle.
//!
//! The achieved amounts of `slide`, `pushto` and `turn` are compared with an independent
//! computation of the first contact (SPEC §2), over thousands of seeded random worlds and
//! actions, concave objects included. The oracle shares no code with the implementation:
//!
//! - Utak's point (slide, and his own contact in pushto): the instants where his segment
//!   crosses a grid line are enumerated; at each crossing the point lies on the closed area
//!   of the 2 (or 4, at a grid corner) squares around it, so the first crossing that touches
//!   an occupied square other than his own is the contact.
//! - A moving polygon (pushto, turn), with an obstacle (an occupied square; in the Cartesian
//!   modes another object's polygon or the outside of the verge): for polygons in general
//!   position the overlap of the open interiors can only start or stop at an instant where a
//!   vertex of one crosses an edge of the other. All such instants are solved for (a line
//!   crossing for translations, a circle crossing for rotations), and the overlap is tested
//!   with exact predicates (proper edge crossing, vertex strictly inside) at the midpoint of
//!   each interval between them: the first interval with an overlap starts the contact.
//!   This is checked against plain fine sampling in `event_oracle_agrees_with_sampling`.
//!
//! The implementation counts an overlap only when it is deeper than `geom::TOL` (and grows
//! Utak's closed squares by `TOL`); so its contact may differ from the oracle's by that
//! tolerance divided by the approach rate `|V . n|` at the contact (`V` the velocity of the
//! contact point, `n` the normal of the edge touched). Every comparison allows exactly that
//! (rates are floored at 0.01) plus 1e-9 of rounding, and no more.
//!
//! The random worlds are in general position: vertices are random floats and random
//! rotations, so no vertex lies exactly on a grid line, and grazing windows shorter than
//! 1e-9 (which the tolerance rule may legitimately miss) have probability about 1e-9 per pair.

use crate::digital_oracle::*;
use utak_tabletop::geom::{direction, P2, TOL};
use utak_tabletop::world::ObjectSpec;
use utak_tabletop::{Config, Grasp, Mode, Response, Tabletop};

const RATE_FLOOR: f64 = 0.01;

/// A first contact and how late the implementation may legitimately report it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hit {
    pub t: f64,
    pub late: f64,
    pub early: f64,
}

fn earlier(a: Option<Hit>, b: Option<Hit>) -> Option<Hit> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if y.t < x.t { y } else { x }),
        (x, y) => x.or(y),
    }
}

/// The first `t > 0` (within `d`) at which point `p + t u` lies in the closed area of a
/// square for which `blocks(i, j)` holds, his own square `own` never counting.
pub(crate) fn point_contact(p: P2, u: P2, d: f64, own: (i64, i64), blocks: &dyn Fn(i64, i64) -> bool) -> Option<Hit> {
    // (t, crossed x-line k?, crossed y-line k?)
    let mut ev: Vec<(f64, Option<i64>, Option<i64>)> = Vec::new();
    for (pc, uc, is_x) in [(p.x, u.x, true), (p.y, u.y, false)] {
        if uc == 0.0 {
            continue;
        }
        let end = pc + uc * d;
        let (lo, hi) = (pc.min(end).floor() as i64, pc.max(end).ceil() as i64);
        for k in lo..=hi {
            let t = (k as f64 - pc) / uc;
            if t > 0.0 && t <= d {
                ev.push(if is_x { (t, Some(k), None) } else { (t, None, Some(k)) });
            }
        }
    }
    ev.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Merge crossings at the same instant (the point passes a grid corner).
    let mut merged: Vec<(f64, Option<i64>, Option<i64>)> = Vec::new();
    for e in ev {
        match merged.last_mut() {
            Some(m) if (e.0 - m.0).abs() < 1e-12 => {
                m.1 = m.1.or(e.1);
                m.2 = m.2.or(e.2);
            }
            _ => merged.push(e),
        }
    }
    let rate_x = u.x.abs().max(RATE_FLOOR);
    let rate_y = u.y.abs().max(RATE_FLOOR);
    // The columns (rows) whose closed area holds coordinate c: two when c is on a grid line.
    // Along a motion, a coordinate stays on a grid line only when it does not change.
    let cells = |c: f64, still: bool| -> Vec<i64> {
        if still && c.fract() == 0.0 {
            vec![c as i64 - 1, c as i64]
        } else {
            vec![c.floor() as i64]
        }
    };
    let touches = |xs: &[i64], ys: &[i64]| xs.iter().any(|&i| ys.iter().any(|&j| (i, j) != own && blocks(i, j)));
    // The open interval before the first crossing.
    let t1 = merged.first().map_or(d, |e| e.0);
    let q = p + u * (0.5 * t1);
    if touches(&cells(q.x, u.x == 0.0), &cells(q.y, u.y == 0.0)) {
        return Some(Hit { t: 0.0, late: 0.0, early: 0.0 });
    }
    for (t, kx, ky) in merged {
        let q = p + u * t;
        let xs = match kx {
            Some(k) => vec![k - 1, k],
            None => cells(q.x, u.x == 0.0),
        };
        let ys = match ky {
            Some(k) => vec![k - 1, k],
            None => cells(q.y, u.y == 0.0),
        };
        if touches(&xs, &ys) {
            // The implementation grows closed squares by TOL: it may stop earlier.
            let mut early: f64 = 0.0;
            if kx.is_some() {
                early = early.max(TOL / rate_x);
            }
            if ky.is_some() {
                early = early.max(TOL / rate_y);
            }
            return Some(Hit { t, late: 0.0, early: 2.0 * early });
        }
    }
    None
}

/// An obstacle for a moving polygon: the interior of a ring, or the outside of the verge.
#[derive(Clone, Copy)]
pub(crate) enum Region<'a> {
    Inside(&'a [P2]),
    Outside(&'a [P2]),
    /// An axis-aligned square, its overlap tested by clipped area (robust also when edges
    /// lie along each other, as in grid-aligned worlds).
    Boxed(&'a [P2]),
    /// A convex piece (a triangle of a Cartesian shape), overlap by clipped area.
    Convex(&'a [P2]),
}

impl Region<'_> {
    fn ring(&self) -> &[P2] {
        match self {
            Region::Inside(r) | Region::Outside(r) | Region::Boxed(r) | Region::Convex(r) => r,
        }
    }
    /// Overlap of the open interiors at a generic configuration.
    fn overlaps(&self, moving: &[P2]) -> bool {
        match *self {
            Region::Inside(q) => interiors_overlap_generic(moving, q),
            Region::Boxed(q) | Region::Convex(q) => overlaps_convex(moving, q),
            Region::Outside(v) => {
                let (na, nb) = (moving.len(), v.len());
                for i in 0..na {
                    for j in 0..nb {
                        if cross_properly(moving[i], moving[(i + 1) % na], v[j], v[(j + 1) % nb]) {
                            return true;
                        }
                    }
                }
                moving.iter().any(|&p| !inside(v, p)) || v.iter().any(|&q| inside(moving, q))
            }
        }
    }
}

/// A rigid motion of the held object, by a parameter `t >= 0` (distance or angle).
#[derive(Clone, Copy, Debug)]
pub(crate) enum Motion {
    Translate(P2),
    /// About the centre, clockwise when `cw`.
    Rotate(P2, bool),
}

impl Motion {
    fn pose(&self, poly: &[P2], t: f64) -> Vec<P2> {
        match *self {
            Motion::Translate(u) => poly.iter().map(|&v| v + u * t).collect(),
            Motion::Rotate(c, cw) => {
                let a = if cw { t } else { -t };
                poly.iter().map(|&v| c + (v - c).rotated_cw(a)).collect()
            }
        }
    }
    /// Velocity (per unit of the parameter) of the moving point now at `x`.
    fn velocity(&self, x: P2) -> P2 {
        match *self {
            Motion::Translate(u) => u,
            Motion::Rotate(c, cw) => {
                let r = x - c;
                // Clockwise (compass) rotation: d/dpsi of r rotated_cw(psi) at 0 is (r.y, -r.x).
                let v = P2::new(r.y, -r.x);
                if cw {
                    v
                } else {
                    -v
                }
            }
        }
    }
}

fn edge_normal(a: P2, b: P2) -> P2 {
    let e = b - a;
    let l = e.norm();
    P2::new(-e.y / l, e.x / l)
}

/// Points of the closed segment ab at distance r from c, via the foot of the perpendicular.
fn circle_hits(c: P2, r: f64, a: P2, b: P2) -> Vec<P2> {
    let e = b - a;
    let l = e.norm();
    if l == 0.0 {
        return vec![];
    }
    let dir = e * (1.0 / l);
    let s_foot = (c - a).dot(dir);
    let foot = a + dir * s_foot;
    let h2 = (c - foot).dot(c - foot);
    if r * r < h2 {
        return vec![];
    }
    let half = (r * r - h2).sqrt();
    [s_foot - half, s_foot + half]
        .into_iter()
        .filter(|&s| s >= -1e-9 && s <= l + 1e-9)
        .map(|s| a + dir * s.clamp(0.0, l))
        .collect()
}

/// Compass bearing of a vector (clockwise from north).
fn bearing(v: P2) -> f64 {
    v.x.atan2(v.y)
}

/// Turn angle in `[0, 2 pi)` taking direction `from` onto `to` in the motion's sense.
fn turn_angle(from: P2, to: P2, cw: bool) -> f64 {
    let d = bearing(to) - bearing(from);
    (if cw { d } else { -d }).rem_euclid(std::f64::consts::TAU)
}

/// The instants in `[0, tmax]` at which a vertex of `poly` (moving) crosses an edge of
/// `ring` (fixed) or a vertex of `ring` crosses an edge of `poly`, each with the approach
/// rate `|V . n|` and speed `|V|` there.
fn events(poly: &[P2], ring: &[P2], m: Motion, tmax: f64) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::new();
    let (np, nr) = (poly.len(), ring.len());
    match m {
        Motion::Translate(u) => {
            // Vertex v + t u on fixed edge ab; fixed vertex q on moving edge: q - t u on ab.
            let mut solve = |v: P2, w: P2, a: P2, b: P2| {
                let e = b - a;
                let den = w.cross(e);
                if den.abs() < 1e-15 {
                    return;
                }
                let t = (a - v).cross(e) / den;
                let s = (v + w * t - a).dot(e) / e.dot(e);
                if (-1e-9..=1.0 + 1e-9).contains(&s) && t >= 0.0 && t <= tmax {
                    let n = edge_normal(a, b);
                    out.push((t, w.dot(n).abs(), 1.0));
                }
            };
            for &v in poly {
                for k in 0..nr {
                    solve(v, u, ring[k], ring[(k + 1) % nr]);
                }
            }
            for &q in ring {
                for k in 0..np {
                    solve(q, -u, poly[k], poly[(k + 1) % np]);
                }
            }
        }
        Motion::Rotate(c, cw) => {
            for &v in poly {
                let r = (v - c).norm();
                for k in 0..nr {
                    let (a, b) = (ring[k], ring[(k + 1) % nr]);
                    for x in circle_hits(c, r, a, b) {
                        let t = turn_angle(v - c, x - c, cw);
                        if t <= tmax {
                            let vel = m.velocity(x);
                            out.push((t, vel.dot(edge_normal(a, b)).abs(), vel.norm()));
                        }
                    }
                }
            }
            for &q in ring {
                let r = (q - c).norm();
                for k in 0..np {
                    let (a, b) = (poly[k], poly[(k + 1) % np]);
                    for x in circle_hits(c, r, a, b) {
                        let t = turn_angle(x - c, q - c, cw);
                        if t <= tmax {
                            // In the moving frame: the polygon's point x meets q.
                            let vel = m.velocity(x);
                            out.push((t, vel.dot(edge_normal(a, b)).abs(), vel.norm()));
                        }
                    }
                }
            }
        }
    }
    out
}

/// The first `t` in `[0, tmax]` at which `poly` under motion `m` overlaps the obstacle.
pub(crate) fn body_contact(poly: &[P2], m: Motion, ob: Region, tmax: f64) -> Option<Hit> {
    let mut ev = events(poly, ob.ring(), m, tmax);
    ev.push((0.0, 1.0, 1.0));
    ev.push((tmax, 1.0, 1.0));
    ev.sort_by(|a, b| a.0.total_cmp(&b.0));
    for k in 0..ev.len() - 1 {
        let (t0, t1) = (ev[k].0, ev[k + 1].0);
        if t1 <= t0 {
            continue;
        }
        let mid = 0.5 * (t0 + t1);
        if ob.overlaps(&m.pose(poly, mid)) {
            if t0 == 0.0 {
                return Some(Hit { t: 0.0, late: 0.0, early: 0.0 });
            }
            // The slowest approach among the events at t0 bounds the tolerance's effect. A
            // grazing event (a vertex's circle tangent to an edge, rate ~ 0) is also
            // ill-conditioned: its angle is only known to about sqrt(machine epsilon), either
            // way, in the implementation as in this oracle.
            let (mut late, mut early): (f64, f64) = (0.0, 0.0);
            for e in ev.iter().filter(|e| (e.0 - t0).abs() <= 1e-12) {
                late = late.max(3.0 * TOL / e.1.max(RATE_FLOOR * e.2).max(1e-300));
                if e.1 < RATE_FLOOR * e.2 {
                    early = early.max(1e-7);
                }
            }
            return Some(Hit { t: t0, late, early });
        }
    }
    None
}

/// Occupancy by the oracle's own digitisation of the state: 0 empty, 1 verge, k+2 object k;
/// squares off the TABLE are verge.
pub(crate) struct Occ {
    w: i64,
    h: i64,
    tab: Vec<usize>,
    /// For huge TABLEs in a room: the verge is the outer ring, objects' squares listed here.
    sparse: Option<std::collections::HashMap<(i64, i64), usize>>,
}

impl Occ {
    pub(crate) fn of(t: &Tabletop) -> Occ {
        let tab = oracle_table(t);
        let tab = tab
            .into_iter()
            .enumerate()
            .map(|(s, c)| c.unwrap_or_else(|| panic!("oracle: square {s} claimed twice")))
            .collect();
        Occ { w: t.width() as i64, h: t.height() as i64, tab, sparse: None }
    }
    /// The oracle's occupancy of a room-shaped world (verge half a square in: the outer ring
    /// of squares) without visiting every square: each object's squares by clipping.
    pub(crate) fn of_room(t: &Tabletop) -> Occ {
        let (w, h) = (t.width(), t.height());
        let mut map = std::collections::HashMap::new();
        for (k, b) in t.bodies().iter().enumerate() {
            for (i, j) in oracle_squares(b.current(), w, h, TOL) {
                assert!(map.insert((i as i64, j as i64), k + 2).is_none(), "oracle: square ({i}, {j}) claimed twice");
            }
        }
        Occ { w: w as i64, h: h as i64, tab: Vec::new(), sparse: Some(map) }
    }
    pub(crate) fn code(&self, i: i64, j: i64) -> usize {
        if (i <= 0 || j <= 0 || i >= self.w - 1 || j >= self.h - 1)
            && (self.sparse.is_some() || i < 0 || j < 0 || i >= self.w || j >= self.h)
        {
            return 1;
        }
        match &self.sparse {
            Some(m) => m.get(&(i, j)).copied().unwrap_or(0),
            None => self.tab[(j * self.w + i) as usize],
        }
    }
}

/// Oracle contact of held body `k` under motion `m` with the occupied squares (its own
/// squares erased), within `tmax`, the candidate squares being those meeting `region`.
fn body_contact_digital(t: &Tabletop, occ: &Occ, k: usize, m: Motion, tmax: f64) -> Option<Hit> {
    body_contact_squares(t, occ, k, m, tmax, false)
}

/// As [`body_contact_digital`]; `boxed` tests overlaps by clipped area (aligned worlds).
fn body_contact_squares(t: &Tabletop, occ: &Occ, k: usize, m: Motion, tmax: f64, boxed: bool) -> Option<Hit> {
    let poly = t.bodies()[k].current();
    let (mut x0, mut y0, mut x1, mut y1) = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    let mut grow = |p: P2| {
        x0 = x0.min(p.x);
        y0 = y0.min(p.y);
        x1 = x1.max(p.x);
        y1 = y1.max(p.y);
    };
    match m {
        Motion::Translate(u) => {
            for &p in poly {
                grow(p);
                grow(p + u * tmax);
            }
        }
        Motion::Rotate(c, _) => {
            let r = poly.iter().map(|&v| (v - c).norm()).fold(0.0, f64::max);
            grow(c + P2::new(r, r));
            grow(c - P2::new(r, r));
        }
    }
    let mut best = None;
    for j in (y0.floor() as i64 - 1)..=(y1.ceil() as i64) {
        for i in (x0.floor() as i64 - 1)..=(x1.ceil() as i64) {
            let c = occ.code(i, j);
            if c == 0 || c == k + 2 {
                continue;
            }
            let sq = square_ring(i, j, 0.0);
            let region = if boxed { Region::Boxed(&sq) } else { Region::Inside(&sq) };
            best = earlier(best, body_contact(poly, m, region, tmax));
        }
    }
    best
}

/// Oracle contact of body `k` under `m` with the Cartesian obstacles: every other object's
/// polygon and the outside of the verge.
fn body_contact_exact(t: &Tabletop, k: usize, m: Motion, tmax: f64) -> Option<Hit> {
    let poly = t.bodies()[k].current();
    let mut best = body_contact(poly, m, Region::Outside(t.verge()), tmax);
    for (n, b) in t.bodies().iter().enumerate() {
        if n != k {
            best = earlier(best, body_contact(poly, m, Region::Inside(b.current()), tmax));
        }
    }
    best
}

/// The first `t >= 0` at which `p + t u` comes within `r` of the closed segment ab.
/// With `strict`, only an open stretch of time (longer than 1e-9) strictly closer than `r`
/// counts, so a disk that starts at distance `r` and moves away or along never meets it.
fn disk_segment(p: P2, u: P2, r: f64, a: P2, b: P2, strict: bool) -> Option<f64> {
    let enters = |lo: f64, hi: f64| if strict { hi > lo.max(0.0) + 1e-9 } else { hi >= lo.max(0.0) };
    // Moving exactly parallel to a side at the clamped distance is "along it": within 1e-12
    // (rounding of the two distance computations) it does not count as closer.
    let margin = if strict { 1e-12 } else { 0.0 };
    let lin = |c0: f64, c1: f64, lo: f64, hi: f64| -> (f64, f64) {
        if c1 == 0.0 {
            if c0 >= lo + margin && c0 <= hi - margin {
                (f64::NEG_INFINITY, f64::INFINITY)
            } else {
                (1.0, 0.0)
            }
        } else {
            let (x, y) = ((lo - c0) / c1, (hi - c0) / c1);
            (x.min(y), x.max(y))
        }
    };
    let e = b - a;
    let l = e.norm();
    let dir = e * (1.0 / l);
    let n = P2::new(-dir.y, dir.x);
    let f = p - a;
    let (s_lo, s_hi) = lin(f.dot(dir), u.dot(dir), 0.0, l);
    let (h_lo, h_hi) = lin(f.dot(n), u.dot(n), -r, r);
    let mut best = f64::INFINITY;
    let (lo, hi) = (s_lo.max(h_lo), s_hi.min(h_hi));
    if enters(lo, hi) {
        best = best.min(lo.max(0.0));
    }
    for v in [a, b] {
        let g = p - v;
        let bq = g.dot(u);
        let disc = bq * bq - (g.dot(g) - r * r);
        if disc >= 0.0 {
            let (t1, t2) = (-bq - disc.sqrt(), -bq + disc.sqrt());
            if enters(t1, t2) {
                best = best.min(t1.max(0.0));
            }
        }
    }
    best.is_finite().then_some(best)
}

/// First `t` within `d` at which Utak's disk of radius `r` comes closer than its radius to
/// the boundary of any Cartesian obstacle (objects other than `skip`, the verge). Toward a
/// shape he starts closer to than `r`, the radius is his starting distance from that shape
/// (SPEC: he can always move away or along it). With `r = 0`, the first boundary crossing of
/// his point (closed).
fn disk_contact(t: &Tabletop, p: P2, u: P2, d: f64, r: f64, skip: Option<usize>) -> Option<f64> {
    let mut rings: Vec<&[P2]> = vec![t.verge()];
    for (k, b) in t.bodies().iter().enumerate() {
        if Some(k) != skip {
            rings.push(b.current());
        }
    }
    let mut best = f64::INFINITY;
    for ring in rings {
        let n = ring.len();
        let start = (0..n).map(|k| utak_tabletop::geom::point_segment_distance(p, ring[k], ring[(k + 1) % n])).fold(f64::INFINITY, f64::min);
        let rr = r.min(start);
        for k in 0..n {
            if let Some(s) = disk_segment(p, u, rr, ring[k], ring[(k + 1) % n], r > 0.0) {
                best = best.min(s);
            }
        }
    }
    (best <= d).then_some(best)
}

/// Distance from `p` to the nearest Cartesian obstacle (0 inside one).
fn obstacle_distance(t: &Tabletop, p: P2, skip: Option<usize>) -> f64 {
    let seg = |ring: &[P2]| {
        let n = ring.len();
        (0..n).map(|k| utak_tabletop::geom::point_segment_distance(p, ring[k], ring[(k + 1) % n])).fold(f64::INFINITY, f64::min)
    };
    let mut best = if inside(t.verge(), p) { seg(t.verge()) } else { 0.0 };
    for (k, b) in t.bodies().iter().enumerate() {
        if Some(k) != skip {
            best = best.min(if inside(b.current(), p) { 0.0 } else { seg(b.current()) });
        }
    }
    best
}

/// The achieved amount for a contact at `t` (or none) of a motion of `d` with back-off `back`.
fn achieved(d: f64, t: Option<f64>, back: f64) -> f64 {
    match t {
        Some(t) if t <= d => (t - back).max(0.0),
        _ => d,
    }
}

/// Assert that the implementation's achieved amount `got` for intended magnitude `d` is the
/// oracle's, allowing the contact to move by the hit's tolerance window only.
fn assert_achieved(what: &str, d: f64, hit: Option<Hit>, back: f64, got: f64, response: Response) {
    // 1e-9 more either way: a contact within rounding of the intended distance may fall on
    // either side of it (achieved jumps from d - back to d there).
    let (lo, hi) = match hit {
        None => (d, d),
        Some(h) => (achieved(d, Some(h.t - h.early - 1e-9), back), achieved(d, Some(h.t + h.late + 1e-9), back)),
    };
    assert!(
        got >= lo - 1e-9 && got <= hi + 1e-9,
        "{what}: achieved {got}, oracle {lo}..{hi} (contact {hit:?}, intended {d}, response {response:?})"
    );
    match hit {
        Some(h) if h.t + h.late < d - 1e-9 => assert_eq!(response, Response::Hit, "{what}: oracle contact at {}", h.t),
        None => assert_eq!(response, Response::Ok, "{what}: oracle finds no contact"),
        Some(h) if h.t - h.early > d + 1e-9 => assert_eq!(response, Response::Ok, "{what}"),
        _ => {}
    }
}

/// A random compass direction: a compass word a quarter of the time, else any angle.
fn random_dir(rng: &mut Rng) -> f64 {
    if rng.chance(0.25) {
        rng.below(8) as f64 * std::f64::consts::FRAC_PI_4
    } else {
        rng.range(0.0, std::f64::consts::TAU)
    }
}

/// A random world with Utak in a free square next to a movable object, so that a grasp is
/// possible. `None` when the world has no movable object with a free neighbour.
pub(crate) fn world_near_object(rng: &mut Rng, w: usize, h: usize, cfg: &Config) -> Option<Tabletop> {
    let n = 3 + rng.below(5);
    let (verge, objects): (Vec<P2>, Vec<ObjectSpec>) = random_world(rng, w, h, n);
    let probe = build(verge.clone(), objects.clone(), w, h, free_point(rng, &verge, &objects, w, h), cfg.clone());
    let occ = Occ::of(&probe);
    let mut spots = Vec::new();
    for j in 0..h as i64 {
        for i in 0..w as i64 {
            if occ.code(i, j) != 0 {
                continue;
            }
            let near = utak_tabletop::actions::NEIGHBOURS.iter().any(|&(di, dj)| {
                let c = occ.code(i + di, j + dj);
                c >= 2 && probe.bodies()[c - 2].movable
            });
            if near {
                spots.push((i, j));
            }
        }
    }
    if spots.is_empty() {
        return None;
    }
    let (i, j) = spots[rng.below(spots.len())];
    let p = P2::new(i as f64 + rng.range(0.05, 0.95), j as f64 + rng.range(0.05, 0.95));
    Some(build(verge, objects, w, h, p, cfg.clone()))
}

/// Slides of free Utak in random worlds: achieved = first contact with the closed occupied
/// squares (his own aside) minus epsilon, or the whole distance.
#[test]
fn slide_matches_grid_crossing_oracle() {
    let mut rng = Rng::new(21);
    let mut hits = 0;
    let cases = 800 * deep();
    for case in 0..cases {
        let (w, h) = (14 + rng.below(12), 14 + rng.below(12));
        let n = 2 + rng.below(6);
        let (verge, objects) = random_world(&mut rng, w, h, n);
        let p = free_point(&mut rng, &verge, &objects, w, h);
        let mut t = build(verge, objects, w, h, p, Config::default());
        for step in 0..6 {
            let occ = Occ::of(&t);
            let d = rng.range(-12.0, 12.0);
            let dir = random_dir(&mut rng);
            let u = direction(dir) * d.signum();
            let p = t.utak();
            let own = (p.x.floor() as i64, p.y.floor() as i64);
            let hit = point_contact(p, u, d.abs() + 1e-6, own, &|i, j| occ.code(i, j) != 0);
            let r = t.slide(d, dir).unwrap();
            hits += (r.response == Response::Hit) as usize;
            assert_achieved(&format!("case {case} step {step}: slide({d}, {dir}) from {p:?}"), d.abs(), hit, 0.01, r.achieved.abs(), r.response);
            let moved = t.utak() - p;
            assert!((moved - u * r.achieved.abs()).norm() < 1e-9, "case {case}: Utak moved {moved:?}");
        }
    }
    // The random worlds must exercise contacts, not only free runs.
    assert!(hits > cases, "only {hits} of {} slides hit something", cases * 6);
}

/// Pushto and turn of held objects (concave ones included) in random worlds, in the digital
/// mode: the object's first contact with the open interiors of the occupied squares, and
/// Utak's own point contact, against the event oracle.
#[test]
fn pushto_and_turn_match_event_oracle_digital() {
    run_held_motions(Mode::Digital, 31, 500 * deep());
}

/// The same in the exact mode: contacts with the Cartesian polygons of the other objects and
/// the outside of the verge; Utak is a disk of diameter `min_gap`.
#[test]
fn pushto_and_turn_match_event_oracle_exact() {
    run_held_motions(Mode::Exact, 32, 300 * deep());
}

/// Other back-off distances: a large one (0.3, often more than the contact distance, so
/// achieved clamps to 0) and a tiny one (1e-5, near the tolerance scale).
#[test]
fn pushto_and_turn_match_event_oracle_other_epsilons() {
    run_held_motions_cfg(Config { epsilon: 0.3, ..Config::default() }, 33, 150 * deep());
    run_held_motions_cfg(Config { epsilon: 1e-5, ..Config::default() }, 34, 150 * deep());
    run_held_motions_cfg(Config { mode: Mode::Exact, epsilon: 0.05, min_gap: 0.0, ..Config::default() }, 35, 150 * deep());
}

fn run_held_motions(mode: Mode, seed: u64, cases: usize) {
    run_held_motions_cfg(Config { mode, ..Config::default() }, seed, cases)
}

fn run_held_motions_cfg(cfg: Config, seed: u64, cases: usize) {
    let mode = cfg.mode;
    let mut rng = Rng::new(seed);
    let (mut pushes, mut turns, mut hits, mut done) = (0, 0, 0, 0);
    for case in 0..cases {
        let (w, h) = (16 + rng.below(10), 16 + rng.below(10));
        let Some(mut t) = world_near_object(&mut rng, w, h, &cfg) else { continue };
        let g = t.hold(Grasp::Any).unwrap();
        assert_eq!(g.response, Response::Ok, "case {case}: a movable object is adjacent");
        let k = t.holding().unwrap();
        done += 1;
        for step in 0..8 {
            let what = format!("case {case} step {step} ({})", mode.name());
            let p = t.utak();
            let r_gap = 0.5 * cfg.min_gap;
            if rng.chance(0.5) {
                let d = rng.range(-6.0, 6.0);
                let dir = random_dir(&mut rng);
                let u = direction(dir) * d.signum();
                let dd = d.abs() + 1e-6;
                let m = Motion::Translate(u);
                let (obj, pt) = if mode == Mode::Exact {
                    let pt = disk_contact(&t, p, u, dd, r_gap, Some(k)).map(|s| Hit { t: s, late: 1e-9, early: 1e-9 });
                    (body_contact_exact(&t, k, m, dd), pt)
                } else {
                    let occ = Occ::of(&t);
                    let own = (p.x.floor() as i64, p.y.floor() as i64);
                    let pt = point_contact(p, u, dd, own, &|i, j| {
                        let c = occ.code(i, j);
                        c != 0 && c != k + 2
                    });
                    (body_contact_digital(&t, &occ, k, m, dd), pt)
                };
                let hit = earlier(obj, pt);
                let before = t.bodies()[k].current().to_vec();
                let r = t.pushto(d, dir).unwrap();
                pushes += 1;
                hits += (r.response == Response::Hit) as usize;
                assert_achieved(&format!("{what}: pushto({d}, {dir})"), d.abs(), hit, cfg.epsilon, r.achieved.abs(), r.response);
                let v = u * r.achieved.abs();
                for (a, b) in before.iter().zip(t.bodies()[k].current()) {
                    assert!((*b - *a - v).norm() < 1e-9, "{what}: object did not move rigidly with Utak");
                }
            } else {
                // Some turns of more than a revolution (checked over one: contacts repeat).
                let span = if rng.chance(0.1) { 3.0 * std::f64::consts::PI } else { std::f64::consts::PI };
                let phi = rng.range(-span, span);
                let m = Motion::Rotate(p, phi >= 0.0);
                let hit = if mode == Mode::Exact {
                    body_contact_exact(&t, k, m, phi.abs())
                } else {
                    let occ = Occ::of(&t);
                    body_contact_digital(&t, &occ, k, m, phi.abs())
                };
                let r_max = t.bodies()[k].current().iter().map(|&v| (v - p).norm()).fold(0.0, f64::max);
                let h0 = t.heading();
                let r = t.turn(phi).unwrap();
                turns += 1;
                hits += (r.response == Response::Hit) as usize;
                assert_achieved(&format!("{what}: turn({phi})"), phi.abs(), hit, cfg.epsilon / r_max, r.achieved.abs(), r.response);
                let dh = (t.heading() - h0 - r.achieved).rem_euclid(std::f64::consts::TAU);
                assert!(!(1e-9..=std::f64::consts::TAU - 1e-9).contains(&dh), "{what}: heading turned with the object");
                assert!((t.utak() - p).norm() == 0.0, "{what}: Utak is the pivot");
            }
            if mode == Mode::Digital {
                t.check_invariants().unwrap_or_else(|e| panic!("{what}: {e}"));
            }
        }
    }
    assert!(done > cases / 2, "only {done} of {cases} worlds had a graspable object");
    assert!(hits > (pushes + turns) / 5, "only {hits} of {pushes} pushes and {turns} turns hit something");
}

/// Slides in the exact mode: Utak's disk (diameter `min_gap`) against the Cartesian polygons.
#[test]
fn exact_slide_matches_disk_oracle() {
    let mut rng = Rng::new(41);
    let cfg = Config { mode: Mode::Exact, ..Config::default() };
    let r_gap = 0.5 * cfg.min_gap;
    let mut compared = 0;
    for case in 0..400 * deep() {
        let (w, h) = (14 + rng.below(12), 14 + rng.below(12));
        let n = 2 + rng.below(6);
        let (verge, objects) = random_world(&mut rng, w, h, n);
        let p = free_point(&mut rng, &verge, &objects, w, h);
        let mut t = build(verge, objects, w, h, p, cfg.clone());
        for step in 0..6 {
            let p = t.utak();
            let d = rng.range(-12.0, 12.0);
            let dir = random_dir(&mut rng);
            let u = direction(dir) * d.signum();
            let hit = disk_contact(&t, p, u, d.abs() + 1e-6, r_gap, None).map(|s| Hit { t: s, late: 1e-9, early: 1e-9 });
            let r = t.slide(d, dir).unwrap();
            compared += 1;
            assert_achieved(&format!("case {case} step {step}: exact slide({d}, {dir}) from {p:?}"), d.abs(), hit, cfg.epsilon, r.achieved.abs(), r.response);
        }
    }
    assert!(compared > 1000 * deep());
}

/// The focus method (cure 2): its contact is never beyond the exact point contact with the
/// Cartesian shapes, and where it stops Utak is within one last-level cell diagonal
/// (`sqrt 2 * 2^-levels`) of an obstacle.
#[test]
fn focus_contact_is_before_exact_and_near_an_obstacle() {
    let mut rng = Rng::new(51);
    let mut found = 0;
    for case in 0..400 * deep() {
        // Any depth the bindings accept (up to 30 levels: cells of 2^-30, near TOL).
        let levels = if rng.chance(0.7) { 3 + rng.below(6) as u32 } else { 1 + rng.below(30) as u32 };
        let cfg = Config { mode: Mode::Focus, focus_levels: levels, ..Config::default() };
        let (w, h) = (14 + rng.below(12), 14 + rng.below(12));
        let n = 2 + rng.below(6);
        let (verge, objects) = random_world(&mut rng, w, h, n);
        let p = free_point(&mut rng, &verge, &objects, w, h);
        let t = build(verge, objects, w, h, p, cfg);
        for _ in 0..4 {
            let d = rng.range(0.5, 15.0);
            let u = direction(random_dir(&mut rng));
            let exact = disk_contact(&t, p, u, d, 0.0, None);
            let focus = t.focus_contact(p, u, d, None);
            let cell = 0.5f64.powi(levels as i32);
            match (focus, exact) {
                (Some(f), e) => {
                    found += 1;
                    if let Some(e) = e {
                        assert!(f <= e + 1e-9, "case {case}: focus {f} beyond the exact contact {e}");
                    }
                    let dist = obstacle_distance(&t, p + u * f, None);
                    assert!(
                        dist <= std::f64::consts::SQRT_2 * cell + 1e-9,
                        "case {case}: at the focus contact {f} Utak is {dist} from every obstacle (cell {cell})"
                    );
                }
                (None, Some(e)) => panic!("case {case}: no focus contact, exact contact at {e} from {p:?} along {u:?}"),
                (None, None) => {}
            }
        }
    }
    assert!(found > 100);
}

/// A slide in the focus mode halts epsilon before the focus method's contact (negative
/// distances move backwards), and is never longer than the same slide's point contact with
/// the Cartesian shapes allows.
#[test]
fn focus_mode_slide_is_its_focus_contact_minus_epsilon() {
    let mut rng = Rng::new(52);
    for case in 0..300 * deep() {
        let cfg = Config { mode: Mode::Focus, focus_levels: 2 + rng.below(8) as u32, ..Config::default() };
        let (w, h) = (14 + rng.below(12), 14 + rng.below(12));
        let n = 2 + rng.below(6);
        let (verge, objects) = random_world(&mut rng, w, h, n);
        let p = free_point(&mut rng, &verge, &objects, w, h);
        let mut t = build(verge, objects, w, h, p, cfg);
        for step in 0..5 {
            let p = t.utak();
            let d = rng.range(-12.0, 12.0);
            let dir = random_dir(&mut rng);
            let u = direction(dir) * d.signum();
            let f = t.focus_contact(p, u, d.abs(), None);
            let exact = disk_contact(&t, p, u, d.abs(), 0.0, None);
            let r = t.slide(d, dir).unwrap();
            let want = match f {
                Some(f) => (f - 0.01).max(0.0),
                None => d.abs(),
            };
            assert!((r.achieved.abs() - want).abs() < 1e-12, "case {case} step {step}: slide({d}, {dir}) achieved {}, focus contact {f:?}", r.achieved);
            assert!(r.achieved == 0.0 || r.achieved.signum() == d.signum());
            if let Some(e) = exact {
                assert!(r.achieved.abs() <= e + 1e-9, "case {case} step {step}: slid {} past the shapes' contact {e}", r.achieved);
            }
        }
    }
}

/// The event oracle itself against plain sampling: where fine sampling first finds an
/// overlap, the oracle's contact is no later (sampling can only be late), and it is no
/// earlier than the sampling's last overlap-free instant before it.
#[test]
fn event_oracle_agrees_with_sampling() {
    let mut rng = Rng::new(61);
    let (mut checked, mut close) = (0, 0);
    for _ in 0..400 * deep() {
        let shape = {
            let s = rng.range(1.0, 3.0);
            random_shape(&mut rng, s)
        };
        let poly = place(&shape, rng.range(0.0, 6.3), P2::new(10.0, 10.0));
        let m = if rng.chance(0.5) {
            Motion::Translate(direction(rng.range(0.0, 6.3)))
        } else {
            Motion::Rotate(P2::new(10.0 + rng.range(-2.0, 2.0), 10.0 + rng.range(-2.0, 2.0)), rng.chance(0.5))
        };
        let tmax = match m {
            Motion::Translate(_) => 12.0,
            Motion::Rotate(..) => std::f64::consts::PI,
        };
        // The obstacle goes where the motion is likely to meet it: ahead of a translation,
        // within reach of a rotation.
        let at = match m {
            Motion::Translate(u) => P2::new(10.0, 10.0) + u * rng.range(3.0, 9.0) + P2::new(-u.y, u.x) * rng.range(-2.5, 2.5),
            Motion::Rotate(c, _) => c + direction(rng.range(0.0, 6.3)) * rng.range(1.0, 5.0),
        };
        let obstacle = {
            let s = rng.range(0.5, 2.0);
            let sh = random_shape(&mut rng, s);
            place(&sh, rng.range(0.0, 6.3), at)
        };
        if interiors_overlap_generic(&poly, &obstacle) {
            continue;
        }
        let oracle = body_contact(&poly, m, Region::Inside(&obstacle), tmax).map(|h| h.t);
        let n = 10000;
        let sampled = (1..=n).map(|s| tmax * s as f64 / n as f64).find(|&s| interiors_overlap_generic(&m.pose(&poly, s), &obstacle));
        if let Some(s) = sampled {
            checked += 1;
            let o = oracle.unwrap_or_else(|| panic!("sampling finds an overlap at {s}, the oracle none"));
            assert!(o <= s + 1e-12, "oracle {o} later than a sampled overlap at {s}");
            if s - o <= tmax / n as f64 + 1e-12 {
                close += 1;
            }
        }
    }
    assert!(checked > 50);
    // Sampling misses only windows shorter than its step; almost every contact agrees.
    assert!(close * 100 >= checked * 95, "{close} of {checked} within one sampling step");
}

/// A grid-aligned world: rectangles, L- and U-shapes with integer or half-integer vertices,
/// turned by multiples of 90 degrees, and Utak at a quarter-square position next to a movable
/// one (possibly on a grid line). Edges lie on grid lines and along each other, the
/// non-generic configurations the random worlds avoid.
fn aligned_world(rng: &mut Rng, cfg: &Config) -> Option<Tabletop> {
    let (w, h) = (18usize, 18usize);
    let verge = room(w, h);
    let vsq = oracle_verge(&verge, w, h);
    let mut taken = std::collections::BTreeSet::new();
    let mut objects = Vec::new();
    for _ in 0..30 {
        if objects.len() >= 5 {
            break;
        }
        let shape = match rng.below(4) {
            0 => shapes::rect((1 + rng.below(3)) as f64, (1 + rng.below(3)) as f64),
            1 => shapes::l_shape().iter().map(|&p| p * 0.5).collect(),
            2 => shapes::u_shape(),
            _ => shapes::unit_square(),
        };
        let q = if rng.chance(0.5) { 1.0 } else { 0.5 };
        let at = P2::new((rng.range(2.0, 14.0) / q).round() * q, (rng.range(2.0, 14.0) / q).round() * q);
        let rot = rng.below(4) as f64 * std::f64::consts::FRAC_PI_2;
        let poly: Vec<P2> = shape
            .iter()
            .map(|&p| {
                let v = p.rotated_cw(rot);
                P2::new(v.x.snap_half(), v.y.snap_half()) + at
            })
            .collect();
        if poly.iter().any(|p| p.x < 1.0 || p.y < 1.0 || p.x > 17.0 || p.y > 17.0) {
            continue;
        }
        let sq = oracle_squares(&poly, w, h, TOL);
        if sq.is_empty() || sq.iter().any(|s| taken.contains(s) || vsq.contains(s)) {
            continue;
        }
        taken.extend(sq.iter().copied());
        let k = objects.len();
        objects.push(ObjectSpec { name: format!("a{k}"), colour: (b'C' + k as u8) as char, movable: rng.chance(0.8), polygon: poly });
    }
    let mut occ = vsq.clone();
    occ.extend(taken.iter().copied());
    let mut spots = Vec::new();
    for (k, o) in objects.iter().enumerate() {
        if !o.movable {
            continue;
        }
        for (i, j) in oracle_squares(&o.polygon, w, h, TOL) {
            for (di, dj) in utak_tabletop::actions::NEIGHBOURS {
                let (a, b) = (i as i64 + di, j as i64 + dj);
                if a >= 0 && b >= 0 && !occ.contains(&(a as usize, b as usize)) {
                    spots.push((a, b, k));
                }
            }
        }
    }
    if spots.is_empty() {
        return None;
    }
    let (i, j, _) = spots[rng.below(spots.len())];
    // A quarter position in the square; grid-line positions only where no closed occupied
    // square holds them (the world would be refused).
    for _ in 0..10 {
        let p = P2::new(i as f64 + rng.below(4) as f64 * 0.25, j as f64 + rng.below(4) as f64 * 0.25);
        let xs: Vec<i64> = if p.x.fract() == 0.0 { vec![p.x as i64 - 1, p.x as i64] } else { vec![p.x as i64] };
        let ys: Vec<i64> = if p.y.fract() == 0.0 { vec![p.y as i64 - 1, p.y as i64] } else { vec![p.y as i64] };
        if xs.iter().all(|&a| ys.iter().all(|&b| a >= 0 && b >= 0 && !occ.contains(&(a as usize, b as usize)))) {
            return Some(build(verge, objects, w, h, p, cfg.clone()));
        }
    }
    None
}

trait HalfRound {
    fn snap_half(self) -> f64;
}
impl HalfRound for f64 {
    /// Snap to the nearest multiple of 0.5 (removes the rounding of 90-degree rotations).
    fn snap_half(self) -> f64 {
        (self * 2.0).round() / 2.0
    }
}

/// Grid-aligned worlds, compass pushes by quarter squares and turns by multiples of 45
/// degrees: objects slide along walls they touch, meet edges flush, turn into aligned
/// positions. The oracle tests overlaps by clipped area, which is robust there.
#[test]
fn aligned_worlds_pushto_turn_slide_match_oracle() {
    let mut rng = Rng::new(71);
    let cfg = Config::default();
    let (mut acts, mut hits, mut worlds) = (0, 0, 0);
    for case in 0..400 * deep() {
        let Some(mut t) = aligned_world(&mut rng, &cfg) else { continue };
        worlds += 1;
        if t.hold(Grasp::Any).unwrap().response != Response::Ok {
            continue;
        }
        let k = t.holding().unwrap();
        for step in 0..8 {
            let what = format!("aligned case {case} step {step}");
            let occ = Occ::of(&t);
            let p = t.utak();
            if rng.chance(0.55) {
                let d = (rng.range(-5.0, 5.0) * 4.0).round() / 4.0;
                if d == 0.0 {
                    continue;
                }
                let dir = rng.below(8) as f64 * std::f64::consts::FRAC_PI_4;
                let u = direction(dir) * d.signum();
                let dd = d.abs() + 1e-6;
                let own = (p.x.floor() as i64, p.y.floor() as i64);
                let pt = point_contact(p, u, dd, own, &|i, j| {
                    let c = occ.code(i, j);
                    c != 0 && c != k + 2
                });
                let hit = earlier(body_contact_squares(&t, &occ, k, Motion::Translate(u), dd, true), pt);
                let r = t.pushto(d, dir).unwrap();
                hits += (r.response == Response::Hit) as usize;
                assert_achieved(&format!("{what}: pushto({d}, {dir}) from {p:?}"), d.abs(), hit, cfg.epsilon, r.achieved.abs(), r.response);
            } else {
                let phi = (rng.below(9) as f64 - 4.0) * std::f64::consts::FRAC_PI_4;
                if phi == 0.0 {
                    continue;
                }
                let hit = body_contact_squares(&t, &occ, k, Motion::Rotate(p, phi > 0.0), phi.abs(), true);
                let r_max = t.bodies()[k].current().iter().map(|&v| (v - p).norm()).fold(0.0, f64::max);
                let r = t.turn(phi).unwrap();
                hits += (r.response == Response::Hit) as usize;
                assert_achieved(&format!("{what}: turn({phi}) about {p:?}"), phi.abs(), hit, cfg.epsilon / r_max, r.achieved.abs(), r.response);
            }
            acts += 1;
            t.check_invariants().unwrap_or_else(|e| panic!("{what}: {e}"));
        }
        // Let go and slide along grid lines and diagonals from where he is.
        t.letgo();
        for step in 0..4 {
            let occ = Occ::of(&t);
            let p = t.utak();
            let d = (rng.range(-8.0, 8.0) * 4.0).round() / 4.0;
            let dir = rng.below(8) as f64 * std::f64::consts::FRAC_PI_4;
            let u = direction(dir) * d.signum();
            let own = (p.x.floor() as i64, p.y.floor() as i64);
            let hit = point_contact(p, u, d.abs() + 1e-6, own, &|i, j| occ.code(i, j) != 0);
            let r = t.slide(d, dir).unwrap();
            assert_achieved(&format!("aligned case {case} slide {step}: slide({d}, {dir}) from {p:?}"), d.abs(), hit, cfg.epsilon, r.achieved.abs(), r.response);
        }
    }
    assert!(worlds > 200 && acts > 1000 && hits > acts / 5, "worlds {worlds}, actions {acts}, hits {hits}");
}

/// Long motions on a large TABLE: slides of up to 400 squares and pushes of long objects,
/// which the implementation scans in chunks; the oracle has no chunks.
#[test]
fn long_motions_on_a_large_table_match_oracle() {
    let mut rng = Rng::new(81);
    let (w, h) = (300usize, 300usize);
    for case in 0..6 * deep() {
        let (verge, objects) = random_world(&mut rng, w, h, 80);
        let p = free_point(&mut rng, &verge, &objects, w, h);
        let mut t = build(verge, objects, w, h, p, Config::default());
        let occ = Occ::of(&t);
        for step in 0..40 {
            let p = t.utak();
            let d = rng.range(-400.0, 400.0);
            let dir = random_dir(&mut rng);
            let u = direction(dir) * d.signum();
            let own = (p.x.floor() as i64, p.y.floor() as i64);
            let hit = point_contact(p, u, d.abs() + 1e-6, own, &|i, j| occ.code(i, j) != 0);
            let r = t.slide(d, dir).unwrap();
            assert_achieved(&format!("large case {case} step {step}: slide({d}, {dir}) from {p:?}"), d.abs(), hit, 0.01, r.achieved.abs(), r.response);
        }
    }
    // A long stick (the 1 x 14 of figure III.11, and a 1 x 60 one: many turn chunks, far
    // ends sweeping 6 squares per degree) in a cluttered room, pushed and turned far: small
    // obstacles must never be tunnelled through.
    for case in 0..24 * deep() {
        let (len, size) = if case % 3 == 2 { (60.0, 150usize) } else { (14.0, 60usize) };
        let (w, h) = (size, size);
        let (verge, mut objects) = random_world(&mut rng, w, h, size * 25 / 60);
        // In general position: no vertex on a grid line (the generic overlap predicate
        // needs that).
        let c = size as f64 / 2.0;
        let stick = place(&shapes::rect(1.0, len), rng.range(0.0, 6.3), P2::new(c + rng.range(-1.0, 1.0), c + rng.range(-1.0, 1.0)));
        if stick.iter().any(|p| p.x < 1.0 || p.y < 1.0 || p.x > w as f64 - 1.0 || p.y > h as f64 - 1.0) {
            continue;
        }
        let sq = oracle_squares(&stick, w, h, TOL);
        objects.retain(|o| oracle_squares(&o.polygon, w, h, TOL).iter().all(|s| !sq.contains(s) && !near(s, &sq)));
        let n = objects.len();
        objects.push(ObjectSpec { name: "stick".into(), colour: 'S', movable: true, polygon: stick });
        let mut t = None;
        'find: for &(i, j) in &sq {
            for (di, dj) in utak_tabletop::actions::NEIGHBOURS {
                let (a, b) = (i as i64 + di, j as i64 + dj);
                let probe = P2::new(a as f64 + 0.5, b as f64 + 0.5);
                let spec = utak_tabletop::world::WorldSpec { width: w, height: h, verge: verge.clone(), objects: objects.clone(), utak: probe, heading: 0.0 };
                if let Ok(mut tt) = Tabletop::new(&spec, Config::default()) {
                    if tt.hold(Grasp::Colour(b'S')).unwrap().response == Response::Ok {
                        t = Some(tt);
                        break 'find;
                    }
                }
            }
        }
        let Some(mut t) = t else { continue };
        for step in 0..10 {
            let occ = Occ::of(&t);
            let what = format!("stick case {case} step {step}");
            held_step(&mut t, &occ, n, step % 2 == 0, 30.0, &mut rng, &what);
            t.check_invariants().unwrap();
        }
    }
}

/// One pushto (a random distance up to `max_d`) or turn of held body `k`, its achieved amount
/// checked against the oracle's first contact (the object's and, for a push, Utak's own).
fn held_step(t: &mut Tabletop, occ: &Occ, k: usize, push: bool, max_d: f64, rng: &mut Rng, what: &str) {
    let p = t.utak();
    if push {
        let d = rng.range(-max_d, max_d);
        let dir = random_dir(rng);
        let u = direction(dir) * d.signum();
        let own = (p.x.floor() as i64, p.y.floor() as i64);
        let pt = point_contact(p, u, d.abs() + 1e-6, own, &|i, j| {
            let c = occ.code(i, j);
            c != 0 && c != k + 2
        });
        let hit = earlier(body_contact_digital(t, occ, k, Motion::Translate(u), d.abs() + 1e-6), pt);
        let r = t.pushto(d, dir).unwrap();
        assert_achieved(&format!("{what}: pushto({d}, {dir})"), d.abs(), hit, 0.01, r.achieved.abs(), r.response);
    } else {
        let phi = rng.range(-3.0, 3.0);
        let hit = body_contact_digital(t, occ, k, Motion::Rotate(p, phi >= 0.0), phi.abs());
        let r_max = t.bodies()[k].current().iter().map(|&v| (v - p).norm()).fold(0.0, f64::max);
        let r = t.turn(phi).unwrap();
        assert_achieved(&format!("{what}: turn({phi})"), phi.abs(), hit, 0.01 / r_max, r.achieved.abs(), r.response);
    }
}

fn near(s: &(usize, usize), set: &std::collections::BTreeSet<(usize, usize)>) -> bool {
    (-1i64..=1).any(|di| (-1i64..=1).any(|dj| set.contains(&((s.0 as i64 + di) as usize, (s.1 as i64 + dj) as usize))))
}

/// Mode `thesis1979` (10-degree steps, then bisection to 2 degrees): its final position is
/// valid, and when halted, a collision lies within 2 degrees beyond it (the bisection's
/// bracket); when not halted, the full angle was turned.
#[test]
fn thesis1979_turn_halts_within_two_degrees_of_a_collision() {
    let mut rng = Rng::new(91);
    let cfg = Config { mode: Mode::Thesis1979, ..Config::default() };
    let two = 2f64.to_radians();
    let mut halted = 0;
    for case in 0..400 * deep() {
        let (w, h) = (16 + rng.below(10), 16 + rng.below(10));
        let Some(mut t) = world_near_object(&mut rng, w, h, &cfg) else { continue };
        if t.hold(Grasp::Any).unwrap().response != Response::Ok {
            continue;
        }
        let k = t.holding().unwrap();
        for step in 0..4 {
            let phi = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
            let r = t.turn(phi).unwrap();
            t.check_invariants().unwrap_or_else(|e| panic!("case {case} step {step}: {e}"));
            let occ = Occ::of(&t);
            if r.response == Response::Hit {
                halted += 1;
                let m = Motion::Rotate(t.utak(), phi >= 0.0);
                let next = body_contact_digital(&t, &occ, k, m, two + 1e-9);
                assert!(next.is_some(), "case {case} step {step}: turn({phi}) halted at {} with no collision within 2 degrees", r.achieved);
            } else {
                assert_eq!(r.achieved, phi);
            }
        }
    }
    assert!(halted > 100, "only {halted} halted turns");
}

/// Exact mode with Utak starting closer than his disk's radius to a shape (as after a
/// LETGO): the radius toward that shape shrinks to his distance from it, so he can move away
/// or along it, and is stopped at once moving into it. Blocks with an edge on a grid line,
/// Utak `delta` < 0.01 east of it, slides in random directions, against the disk oracle.
#[test]
fn exact_slide_from_closer_than_the_radius_matches_oracle() {
    let mut rng = Rng::new(42);
    let cfg = Config { mode: Mode::Exact, ..Config::default() };
    let (mut hits, mut oks) = (0, 0);
    for case in 0..1500 * deep() {
        let (w, h) = (16usize, 16usize);
        let k = 5 + rng.below(5) as i64;
        let (y0, y1) = (3 + rng.below(3) as i64, 9 + rng.below(4) as i64);
        let x0 = k - 1 - rng.below(3) as i64;
        let block = vec![P2::new(x0 as f64, y0 as f64), P2::new(k as f64, y0 as f64), P2::new(k as f64, y1 as f64), P2::new(x0 as f64, y1 as f64)];
        let mut objects = vec![ObjectSpec { name: "block".into(), colour: 'K', movable: rng.chance(0.5), polygon: block }];
        // A second obstacle somewhere to the east, in general position.
        let other = place(&random_convex(&mut rng, 1.2), rng.range(0.0, 6.3), P2::new(k as f64 + rng.range(2.5, 5.0), rng.range(3.0, 13.0)));
        objects.push(ObjectSpec { name: "other".into(), colour: 'O', movable: true, polygon: other });
        let delta = rng.range(0.0005, 0.0099);
        let y = rng.range(y0 as f64 - 0.9, y1 as f64 + 0.9);
        let p = P2::new(k as f64 + delta, y);
        let spec = utak_tabletop::world::WorldSpec { width: w, height: h, verge: room(w, h), objects, utak: p, heading: 0.0 };
        let Ok(t0) = Tabletop::new(&spec, cfg.clone()) else { continue };
        for step in 0..4 {
            let mut t = t0.clone();
            let d = rng.range(0.2, 8.0);
            let dir = random_dir(&mut rng);
            let u = direction(dir);
            let hit = disk_contact(&t, p, u, d + 1e-6, 0.01, None).map(|s| Hit { t: s, late: 1e-9, early: 1e-9 });
            let r = t.slide(d, dir).unwrap();
            if r.response == Response::Hit { hits += 1 } else { oks += 1 }
            assert_achieved(&format!("case {case} step {step}: exact slide({d}, {dir}) from {p:?}, block edge x = {k}"), d, hit, cfg.epsilon, r.achieved, r.response);
        }
    }
    assert!(hits > 500 && oks > 500, "hits {hits}, oks {oks}");
}

/// Oracle contact of body `k` with the Cartesian obstacles cut into triangles (objects and
/// the frame outside the verge), overlaps by clipped area: robust in aligned worlds, where
/// shapes touch along whole edges. (Only the decomposition into triangles is borrowed from
/// the crate; the contact and overlap computations are the oracle's.)
fn body_contact_exact_area(t: &Tabletop, k: usize, m: Motion, tmax: f64) -> Option<Hit> {
    let poly = t.bodies()[k].current();
    let (w, h) = (t.width() as f64, t.height() as f64);
    let frame = [P2::new(-2.0, -2.0), P2::new(w + 2.0, -2.0), P2::new(w + 2.0, h + 2.0), P2::new(-2.0, h + 2.0)];
    let mut pieces = utak_tabletop::triangulate::triangles(&frame, &[t.verge()]);
    for (n, b) in t.bodies().iter().enumerate() {
        if n != k {
            pieces.extend(utak_tabletop::triangulate::triangles(b.current(), &[]));
        }
    }
    let mut best = None;
    for tri in &pieces {
        best = earlier(best, body_contact(poly, m, Region::Convex(tri), tmax));
    }
    best
}

/// Grid-aligned worlds in the exact mode: blocks touching edge to edge, pushes along the
/// walls they touch, turns into flush positions; Cartesian contacts by clipped area.
#[test]
fn aligned_worlds_exact_mode_match_oracle() {
    let mut rng = Rng::new(72);
    let cfg = Config { mode: Mode::Exact, ..Config::default() };
    let (mut acts, mut hits) = (0, 0);
    for case in 0..250 * deep() {
        let Some(mut t) = aligned_world(&mut rng, &cfg) else { continue };
        if t.hold(Grasp::Any).unwrap().response != Response::Ok {
            continue;
        }
        let k = t.holding().unwrap();
        for step in 0..8 {
            let what = format!("exact aligned case {case} step {step}");
            let p = t.utak();
            if obstacle_distance(&t, p, Some(k)) <= 0.01 + 1e-9 {
                break;
            }
            if rng.chance(0.55) {
                let d = (rng.range(-5.0, 5.0) * 4.0).round() / 4.0;
                if d == 0.0 {
                    continue;
                }
                let dir = rng.below(8) as f64 * std::f64::consts::FRAC_PI_4;
                let u = direction(dir) * d.signum();
                let dd = d.abs() + 1e-6;
                let pt = disk_contact(&t, p, u, dd, 0.01, Some(k)).map(|s| Hit { t: s, late: 1e-9, early: 1e-9 });
                let hit = earlier(body_contact_exact_area(&t, k, Motion::Translate(u), dd), pt);
                let r = t.pushto(d, dir).unwrap();
                hits += (r.response == Response::Hit) as usize;
                assert_achieved(&format!("{what}: pushto({d}, {dir}) from {p:?}"), d.abs(), hit, cfg.epsilon, r.achieved.abs(), r.response);
            } else {
                let phi = (rng.below(9) as f64 - 4.0) * std::f64::consts::FRAC_PI_4;
                if phi == 0.0 {
                    continue;
                }
                let hit = body_contact_exact_area(&t, k, Motion::Rotate(p, phi > 0.0), phi.abs());
                let r_max = t.bodies()[k].current().iter().map(|&v| (v - p).norm()).fold(0.0, f64::max);
                let r = t.turn(phi).unwrap();
                hits += (r.response == Response::Hit) as usize;
                assert_achieved(&format!("{what}: turn({phi}) about {p:?}"), phi.abs(), hit, cfg.epsilon / r_max, r.achieved.abs(), r.response);
            }
            acts += 1;
        }
    }
    assert!(acts > 800 && hits > acts / 5, "actions {acts}, hits {hits}");
}

/// Far from the origin on a 4096 x 4096 TABLE (coordinates near 4000, where one unit in the
/// last place is 1e-12): slides, pushes and turns of random objects near the far corner
/// against the oracle (the TOL rule must still hold there).
#[test]
fn far_from_the_origin_on_a_4096_table() {
    let mut rng = Rng::new(101);
    let (w, h) = (4096usize, 4096usize);
    let mut compared = 0;
    for case in 0..8 * deep() {
        // A local random world, shifted to near (4000, 4000).
        let (_, local) = random_world(&mut rng, 30, 30, 10);
        // An integer shift keeps the objects' squares disjoint.
        let shift = P2::new(3970.0, 3960.0 + rng.below(20) as f64);
        let objects: Vec<ObjectSpec> = local
            .into_iter()
            .map(|mut o| {
                o.polygon = o.polygon.iter().map(|&p| p + shift).collect();
                o
            })
            .collect();
        let spec0 = utak_tabletop::world::WorldSpec { width: w, height: h, verge: room(w, h), objects: objects.clone(), utak: P2::new(10.5, 10.5), heading: 0.0 };
        let probe = Tabletop::new(&spec0, Config::default()).unwrap();
        let occ = Occ::of_room(&probe);
        // Utak next to a movable object.
        let mut spot = None;
        'find: for (k, b) in probe.bodies().iter().enumerate() {
            if !b.movable {
                continue;
            }
            for (i, j) in b.squares(w) {
                for (di, dj) in utak_tabletop::actions::NEIGHBOURS {
                    let (a, c) = (i as i64 + di, j as i64 + dj);
                    if occ.code(a, c) == 0 {
                        spot = Some((a, c, k));
                        break 'find;
                    }
                }
            }
        }
        let Some((a, c, _)) = spot else { continue };
        let p = P2::new(a as f64 + rng.range(0.05, 0.95), c as f64 + rng.range(0.05, 0.95));
        let spec = utak_tabletop::world::WorldSpec { utak: p, ..spec0 };
        let mut t = Tabletop::new(&spec, Config::default()).unwrap();
        for step in 0..30 {
            let what = format!("far case {case} step {step}");
            let occ = Occ::of_room(&t);
            let p = t.utak();
            let own = (p.x.floor() as i64, p.y.floor() as i64);
            if t.holding().is_none() {
                if step % 3 == 0 && t.hold(Grasp::Any).unwrap().response == Response::Ok {
                    continue;
                }
                let d = rng.range(-8.0, 8.0);
                let dir = random_dir(&mut rng);
                let u = direction(dir) * d.signum();
                let hit = point_contact(p, u, d.abs() + 1e-6, own, &|i, j| occ.code(i, j) != 0);
                let r = t.slide(d, dir).unwrap();
                assert_achieved(&format!("{what}: slide({d}, {dir}) from {p:?}"), d.abs(), hit, 0.01, r.achieved.abs(), r.response);
            } else {
                let k = t.holding().unwrap();
                let push = rng.chance(0.5);
                held_step(&mut t, &occ, k, push, 5.0, &mut rng, &what);
                if step % 7 == 0 {
                    t.letgo();
                }
            }
            compared += 1;
        }
    }
    assert!(compared > 150);
}

