//! Scanning what a motion sweeps: the squares (or Cartesian pieces) a slide's segment, a
//! pushto's parallelograms or a turn's doughnut slices pass over, in order along the motion,
//! with the first contact among them (III.1.1).
//!
//! Every scan cuts the motion into short chunks and stops after the first chunk in which a
//! contact is found, so its cost grows with the distance actually travelled.

use crate::contact;
use crate::geom::{arc_aabb, Aabb, P2, TOL};
use crate::tabletop::{Tabletop, EMPTY};

/// Length of one chunk of a translation, in TABLE units.
const STEP: f64 = 1.0;

/// Which obstacles a motion meets.
#[derive(Clone, Copy)]
pub(crate) struct Ignore {
    /// The owner code of the held object (its squares are erased for the motion), or EMPTY.
    pub code: u16,
    /// Utak's own square (never counts for his point).
    pub own: (i64, i64),
}

/// Visit the squares whose closed box meets `b`.
#[inline]
fn squares_in(b: Aabb, mut f: impl FnMut(i64, i64)) {
    let (i0, i1) = ((b.x0.ceil() as i64) - 1, b.x1.floor() as i64);
    let (j0, j1) = ((b.y0.ceil() as i64) - 1, b.y1.floor() as i64);
    for j in j0..=j1 {
        for i in i0..=i1 {
            f(i, j);
        }
    }
}

#[inline]
fn square_piece(i: i64, j: i64) -> [P2; 4] {
    let (x, y) = (i as f64, j as f64);
    [P2::new(x, y), P2::new(x + 1.0, y), P2::new(x + 1.0, y + 1.0), P2::new(x, y + 1.0)]
}

impl Tabletop {
    #[inline]
    fn blocks(&self, i: i64, j: i64, ign: Ignore) -> bool {
        let c = self.code(i, j);
        c != EMPTY && c != ign.code
    }

    /// First contact of Utak's point moving from `p` along unit `u` with the closed occupied
    /// squares, within `d`.
    pub(crate) fn point_contact_digital(&self, p: P2, u: P2, d: f64, ign: Ignore) -> Option<f64> {
        let mut best = f64::INFINITY;
        let mut t0 = 0.0;
        while t0 <= d {
            let t1 = (t0 + STEP).min(d);
            let b = Aabb::of(&[p + u * t0, p + u * t1]).inflated(2.0 * TOL);
            squares_in(b, |i, j| {
                if (i, j) != ign.own && self.blocks(i, j, ign) {
                    let bx = [i as f64, j as f64, i as f64 + 1.0, j as f64 + 1.0];
                    if let Some(t) = contact::point_box(p, u, bx) {
                        best = best.min(t);
                    }
                }
            });
            if best <= t1 || t1 >= d {
                break;
            }
            t0 = t1;
        }
        (best <= d).then_some(best)
    }

    /// First contact of body `k` translating along unit `u` with the open occupied squares,
    /// within `d`.
    pub(crate) fn body_translate_digital(&self, k: usize, u: P2, d: f64, ign: Ignore) -> Option<f64> {
        let body = &self.bodies[k];
        let tris: Vec<[P2; 3]> = body.triangles().collect();
        let boxes: Vec<Aabb> = tris.iter().map(|t| Aabb::of(t)).collect();
        let whole = body.aabb();
        let mut best = f64::INFINITY;
        let mut t0 = 0.0;
        loop {
            let t1 = (t0 + STEP).min(d);
            let sweep = |b: Aabb| {
                Aabb { x0: b.x0 + (u.x * t0).min(u.x * t1), x1: b.x1 + (u.x * t0).max(u.x * t1),
                       y0: b.y0 + (u.y * t0).min(u.y * t1), y1: b.y1 + (u.y * t0).max(u.y * t1) }
            };
            squares_in(sweep(whole), |i, j| {
                if !self.blocks(i, j, ign) {
                    return;
                }
                let sq = square_piece(i, j);
                let sb = Aabb::of(&sq);
                for (tri, tb) in tris.iter().zip(&boxes) {
                    if sweep(*tb).meets(sb) {
                        if let Some(t) = contact::translate(tri, &sq, u) {
                            best = best.min(t);
                        }
                    }
                }
            });
            if best <= t1 || t1 >= d {
                break;
            }
            t0 = t1;
        }
        (best <= d).then_some(best)
    }

    /// First contact angle of body `k` turning about `pivot` by up to `phi >= 0` (clockwise
    /// when `cw`) with the open occupied squares: the doughnut-slice scan.
    pub(crate) fn body_rotate_digital(&self, k: usize, pivot: P2, phi: f64, cw: bool, ign: Ignore) -> Option<f64> {
        self.rotate_scan(k, pivot, phi, cw, |tb, out| {
            squares_in(tb, |i, j| {
                if self.blocks(i, j, ign) {
                    out(&square_piece(i, j));
                }
            });
        })
    }

    /// The chunked doughnut-slice scan shared by the digital and Cartesian turns: for each
    /// chunk of angle, `pieces(swept box, visit)` offers the obstacles near the region one
    /// triangle sweeps.
    pub(crate) fn rotate_scan(
        &self,
        k: usize,
        pivot: P2,
        phi: f64,
        cw: bool,
        pieces: impl Fn(Aabb, &mut dyn FnMut(&[P2])),
    ) -> Option<f64> {
        let body = &self.bodies[k];
        let r_max = body.current().iter().map(|&v| (v - pivot).norm()).fold(0.0, f64::max);
        if r_max == 0.0 {
            return None;
        }
        let phi = phi.min(std::f64::consts::TAU);
        let chunk = (1.5 / r_max).clamp(std::f64::consts::PI / 32.0, std::f64::consts::FRAC_PI_4);
        let sense = if cw { 1.0 } else { -1.0 };
        let mut a0 = 0.0;
        while a0 < phi {
            let a1 = (a0 + chunk).min(phi);
            let span = a1 - a0;
            let mut best = f64::INFINITY;
            for tri in body.triangles() {
                let (s, c) = (sense * a0).sin_cos();
                let t: [P2; 3] = tri.map(|v| pivot + (v - pivot).rotated_cw_sc(s, c));
                let mut tb = Aabb::EMPTY;
                for &v in &t {
                    let arc = if cw {
                        arc_aabb(v, pivot, span)
                    } else {
                        // Counter-clockwise arc from v = clockwise arc from its far end.
                        arc_aabb(pivot + (v - pivot).rotated_cw(-span), pivot, span)
                    };
                    tb = tb.union(arc);
                }
                pieces(tb, &mut |piece: &[P2]| {
                    if let Some(a) = contact::rotate(&t, pivot, piece, span.min(best), cw) {
                        best = best.min(a);
                    }
                });
            }
            if best.is_finite() {
                return Some(a0 + best);
            }
            a0 = a1;
        }
        None
    }

    /// Obstacle pieces of the Cartesian modes whose box meets `b`: triangles of every object
    /// other than `skip` and of the frame outside the verge, each with the index of the shape
    /// it belongs to (objects by index, the verge frame as `bodies.len()`).
    pub(crate) fn cartesian_pieces(&self, b: Aabb, skip: Option<usize>, mut f: impl FnMut(usize, &[P2])) {
        for (m, body) in self.bodies.iter().enumerate() {
            if Some(m) == skip || !body.aabb().meets(b) {
                continue;
            }
            for tri in body.triangles() {
                if Aabb::of(&tri).meets(b) {
                    f(m, &tri);
                }
            }
        }
        for tri in &self.verge_pieces {
            if Aabb::of(tri).meets(b) {
                f(self.bodies.len(), tri);
            }
        }
    }

    /// First contact of Utak's disk (radius `min_gap / 2`) moving from `p` along `u` with the
    /// Cartesian obstacles, within `d`. Toward a shape Utak starts closer to than the radius,
    /// the radius shrinks to his distance from that shape (the whole shape, not one of its
    /// triangles), so he can always move away or along it.
    ///
    /// A radius of at most [`TOL`] (`min_gap = 0`, or a start on a shape) is a point: its
    /// contact with that shape is [`contact::point_ring`]'s with the shape's whole ring (the
    /// closed shape; from its boundary, entering it), since a point can pass between the open
    /// interiors of the triangles a shape is cut into (through a vertex, along a diagonal).
    /// Contacts within `TOL` beyond `d` count, answered as `d`.
    pub(crate) fn point_contact_exact(&self, p: P2, u: P2, d: f64, skip: Option<usize>) -> Option<f64> {
        let r = 0.5 * self.cfg.min_gap;
        let b = Aabb::of(&[p, p + u * d]).inflated(r + TOL);
        let mut pieces: Vec<(usize, [P2; 3])> = Vec::new();
        self.cartesian_pieces(b, skip, |g, piece| pieces.push((g, [piece[0], piece[1], piece[2]])));
        let mut radius: Vec<(usize, f64)> = Vec::new();
        for (g, piece) in &pieces {
            let dist = contact::point_piece_distance(p, piece);
            match radius.iter_mut().find(|(h, _)| h == g) {
                Some((_, rr)) => *rr = rr.min(dist),
                None => radius.push((*g, r.min(dist))),
            }
        }
        let mut best = f64::INFINITY;
        for &(g, rr) in &radius {
            if rr <= TOL {
                if let Some(t) = self.ring_contact(g, p, u, d) {
                    best = best.min(t);
                }
            }
        }
        for (g, piece) in &pieces {
            let rr = radius.iter().find(|(h, _)| h == g).map_or(r, |&(_, rr)| rr);
            if rr > TOL {
                if let Some(t) = contact::disk_translate(p, u, rr, piece) {
                    best = best.min(t);
                }
            }
        }
        (best <= d + TOL).then_some(best.min(d))
    }

    /// The point contact ([`contact::point_ring`]) of a path from `p` along unit `u`, within
    /// `d`, with shape `g`: object `g`, or the outside of the verge for `g = bodies.len()`.
    pub(crate) fn ring_contact(&self, g: usize, p: P2, u: P2, d: f64) -> Option<f64> {
        match self.bodies.get(g) {
            Some(b) => contact::point_ring(p, u, d, b.current(), false),
            None => contact::point_ring(p, u, d, &self.verge, true),
        }
    }

    /// The point contact of a path from `p` along unit `u`, within `d`, with every Cartesian
    /// obstacle (objects other than `skip`, the outside of the verge): the first moment it
    /// meets a closed shape, from a shape's boundary the first it enters it.
    pub(crate) fn point_contact_rings(&self, p: P2, u: P2, d: f64, skip: Option<usize>) -> Option<f64> {
        let b = Aabb::of(&[p, p + u * d]).inflated(2.0 * TOL);
        let mut best = self.ring_contact(self.bodies.len(), p, u, d);
        for (m, body) in self.bodies.iter().enumerate() {
            if Some(m) != skip && body.aabb().meets(b) {
                if let Some(t) = self.ring_contact(m, p, u, d) {
                    best = Some(best.map_or(t, |s: f64| s.min(t)));
                }
            }
        }
        best
    }

    /// The Cartesian obstacle pieces whose box meets `b`, with their boxes: gathered once per
    /// motion, then filtered per triangle and chunk.
    fn gather_pieces(&self, b: Aabb, skip: Option<usize>) -> Vec<([P2; 3], Aabb)> {
        let mut out = Vec::new();
        self.cartesian_pieces(b, skip, |_, p| out.push(([p[0], p[1], p[2]], Aabb::of(p))));
        out
    }

    /// First contact of body `k` translating along `u` with the Cartesian obstacles.
    pub(crate) fn body_translate_exact(&self, k: usize, u: P2, d: f64) -> Option<f64> {
        let body = &self.bodies[k];
        let swept = |b: Aabb| b.union(Aabb { x0: b.x0 + u.x * d, x1: b.x1 + u.x * d, y0: b.y0 + u.y * d, y1: b.y1 + u.y * d });
        let pieces = self.gather_pieces(swept(body.aabb()), Some(k));
        let mut best = f64::INFINITY;
        for tri in body.triangles() {
            let tb = swept(Aabb::of(&tri));
            for (piece, pb) in &pieces {
                if tb.meets(*pb) {
                    if let Some(t) = contact::translate(&tri, piece, u) {
                        best = best.min(t);
                    }
                }
            }
        }
        (best <= d).then_some(best)
    }

    /// First contact angle of body `k` turning with the Cartesian obstacles.
    pub(crate) fn body_rotate_exact(&self, k: usize, pivot: P2, phi: f64, cw: bool) -> Option<f64> {
        let r_max = self.bodies[k].current().iter().map(|&v| (v - pivot).norm()).fold(0.0, f64::max);
        let disk = Aabb { x0: pivot.x - r_max, x1: pivot.x + r_max, y0: pivot.y - r_max, y1: pivot.y + r_max };
        let pieces = self.gather_pieces(disk, Some(k));
        self.rotate_scan(k, pivot, phi, cw, |tb, out| {
            for (piece, pb) in &pieces {
                if tb.meets(*pb) {
                    out(piece);
                }
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::geom::{direction, P2};
    use crate::world::{ObjectSpec, WorldSpec};
    use crate::{Config, Mode, Response, Tabletop};
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    fn block(x0: f64, y0: f64, x1: f64, y1: f64) -> ObjectSpec {
        ObjectSpec {
            name: format!("b{x0}"),
            colour: 'A',
            movable: false,
            polygon: vec![P2::new(x0, y0), P2::new(x1, y0), P2::new(x1, y1), P2::new(x0, y1)],
        }
    }

    fn world(objects: Vec<ObjectSpec>, utak: P2, cfg: Config) -> Tabletop {
        let mut w = WorldSpec::room(20, 20, utak);
        w.objects = objects;
        Tabletop::new(&w, cfg).unwrap()
    }

    fn exact(min_gap: f64) -> Config {
        Config { mode: Mode::Exact, min_gap, ..Config::default() }
    }

    /// `min_gap = 0`: a slide through the verge's corner exactly (the frame's triangles meet
    /// along the diagonal from that corner) is stopped at the corner, on the TABLE.
    #[test]
    fn exact_point_stops_at_the_verge_corner() {
        let mut t = world(vec![], P2::new(10.5, 10.5), exact(0.0));
        let r = t.slide(30.0, 5.0 * FRAC_PI_4).unwrap();
        assert_eq!(r.response, Response::Hit, "{r:?}");
        assert!((r.achieved - (10.0 * std::f64::consts::SQRT_2 - 0.01)).abs() < 1e-9, "{r:?}");
        t.check_invariants().unwrap();
    }

    /// `min_gap = 0`: a slide onto a corner along a side's line finds the corner; from the
    /// corner (and from any point of a side) the point contact enters the square at once along
    /// the triangulation's diagonal, and moving along a side or away is free.
    #[test]
    fn exact_point_contacts_at_a_corner() {
        let sq = block(10.0, 10.0, 14.0, 14.0);
        let mut t = world(vec![sq], P2::new(10.0, 5.0), exact(0.0));
        let r = t.slide(5.0, 0.0).unwrap();
        assert_eq!((r.response, r.achieved), (Response::Hit, 5.0 - 0.01));
        for min_gap in [0.0, 0.02] {
            let t = world(vec![block(10.0, 10.0, 14.0, 14.0)], P2::new(3.5, 3.5), exact(min_gap));
            let c = P2::new(10.0, 10.0);
            let at = |p: P2, dir: f64, d: f64| t.point_contact_exact(p, direction(dir), d, None);
            assert_eq!(at(c, FRAC_PI_4, 3.0), Some(0.0), "min_gap {min_gap}: NE from the corner, into the square");
            assert_eq!(at(c, 0.3, 3.0), Some(0.0), "min_gap {min_gap}: into the square");
            assert_eq!(at(c, FRAC_PI_2, 3.0), None, "min_gap {min_gap}: along the south side");
            assert_eq!(at(c, 0.0, 3.0), None, "min_gap {min_gap}: along the west side");
            assert_eq!(at(c, 5.0 * FRAC_PI_4, 3.0), None, "min_gap {min_gap}: away");
            let s = P2::new(12.0, 10.0);
            assert_eq!(at(s, 0.0, 3.0), Some(0.0), "min_gap {min_gap}: from the side, in");
            assert_eq!(at(s, PI, 3.0), None, "min_gap {min_gap}: from the side, away");
            assert_eq!(at(s, 3.0 * FRAC_PI_2, 3.0), None, "min_gap {min_gap}: along the side, past the corner");
        }
    }

    /// An L (reflex vertex at (12, 12)): from its east arm's top side sliding west along it,
    /// the point reaches the reflex vertex and the path goes on into the L's upright.
    #[test]
    fn exact_point_stops_at_a_reflex_vertex() {
        let l = ObjectSpec {
            name: "L".into(),
            colour: 'L',
            movable: false,
            polygon: [(10.0, 10.0), (16.0, 10.0), (16.0, 12.0), (12.0, 12.0), (12.0, 16.0), (10.0, 16.0)]
                .iter()
                .map(|&(x, y)| P2::new(x, y))
                .collect(),
        };
        let t = world(vec![l], P2::new(3.5, 3.5), exact(0.0));
        let c = t.point_contact_exact(P2::new(15.0, 12.0), direction(3.0 * FRAC_PI_2), 10.0, None);
        assert!((c.unwrap() - 3.0).abs() < 1e-12, "{c:?}");
        // A diagonal through the reflex vertex from outside: the vertex.
        let c = t.point_contact_exact(P2::new(15.0, 15.0), direction(5.0 * FRAC_PI_4), 10.0, None);
        assert!((c.unwrap() - 3.0 * std::f64::consts::SQRT_2).abs() < 1e-12, "{c:?}");
    }

    /// The focus method counts Utak's own last-level cell: a shape inside it (here a block
    /// whose west side x = 5.996 is inside his 1/128 cell [5.9921875, 6)) stops him at the
    /// Cartesian contact, and with `focus_levels = 0` inside his own square, the verge too.
    #[test]
    fn focus_counts_utaks_own_cell() {
        let t = world(vec![block(5.996, 3.0, 9.0, 8.0)], P2::new(2.5, 5.5), Config { mode: Mode::Focus, ..Config::default() });
        let p = P2::new(5.994, 5.3);
        let c = t.focus_contact(p, direction(FRAC_PI_2), 3.0, None).unwrap();
        assert!((c - 0.002).abs() < 1e-12, "contact {c}");
        for levels in [0, 1, 3] {
            let cfg = Config { mode: Mode::Focus, focus_levels: levels, ..Config::default() };
            let t = world(vec![block(5.3, 3.0, 9.0, 8.0)], P2::new(2.5, 5.5), cfg);
            let c = t.focus_contact(P2::new(5.2, 5.5), direction(FRAC_PI_2), 3.0, None).unwrap();
            assert!(c <= 0.1 + 1e-12, "levels {levels}: contact {c} beyond the block's side");
            // Westward out of the room: the verge at x = 0.5 lies inside his square (0, 5).
            let c = t.focus_contact(P2::new(0.7, 5.5), direction(3.0 * FRAC_PI_2), 3.0, None).unwrap();
            assert!(c <= 0.2 + 1e-12, "levels {levels}: contact {c} beyond the verge");
        }
    }

    /// The focus method on a slide ending exactly on a corner (the floats land on (6, 4)):
    /// the contact is there, so the slide halts before the corner.
    #[test]
    fn focus_slide_onto_a_corner_is_a_contact() {
        for levels in [0, 1, 7] {
            let cfg = Config { mode: Mode::Focus, focus_levels: levels, ..Config::default() };
            let mut t = world(vec![block(6.0, 4.0, 14.0, 6.0)], P2::new(4.5, 4.5), cfg);
            let r = t.slide(1.5811388300841898, 1.892546881191539).unwrap();
            assert_eq!(r.response, Response::Hit, "levels {levels}: {r:?}");
            t.slide(3.6, FRAC_PI_4).unwrap();
            let p = t.utak();
            assert!(!(p.x > 6.0 && p.x < 14.0 && p.y > 4.0 && p.y < 6.0), "levels {levels}: Utak at {p:?} in the block");
        }
    }
}
