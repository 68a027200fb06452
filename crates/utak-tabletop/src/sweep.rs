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
        for (g, piece) in &pieces {
            let rr = radius.iter().find(|(h, _)| h == g).map_or(r, |&(_, rr)| rr);
            if let Some(t) = contact::disk_translate(p, u, rr, piece) {
                best = best.min(t);
            }
        }
        (best <= d).then_some(best)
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
