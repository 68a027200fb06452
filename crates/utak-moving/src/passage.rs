//! A sound refusal before any search: every object holds a disc (its inscribed disc), and
//! wherever the object goes that disc goes too. If the disc cannot pass from the object to
//! the goal, nor can the object. The same lattice of clearances names the narrowest passage
//! on the disc's widest way, for the message of a refusal.

use std::collections::BinaryHeap;

use utak_tabletop::digital::digitize;
use utak_tabletop::geom::{point_in_ring, point_segment_distance, P2};
use utak_tabletop::Tabletop;

use crate::goal::{Goal, Ord64};
use crate::MoveError;

/// Spacing of the clearance lattice.
const S: f64 = 0.1;

/// The narrowest place on the widest way the object's disc can take to the goal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Passage {
    /// About how wide the passage is there (twice the clearance of the lattice point).
    pub width: f64,
    /// Where.
    pub at: P2,
}

fn ring_distance(ring: &[P2], p: P2) -> f64 {
    (0..ring.len()).map(|i| point_segment_distance(p, ring[i], ring[(i + 1) % ring.len()])).fold(f64::INFINITY, f64::min)
}

/// The largest disc found inside a simple polygon: centre and radius (a lower bound of the
/// true inscribed radius, within about 1% of it).
///
/// ```
/// use utak_tabletop::geom::P2;
/// let l = [P2::new(0.0, 0.0), P2::new(8.0, 0.0), P2::new(8.0, 2.0), P2::new(2.0, 2.0), P2::new(2.0, 6.0), P2::new(0.0, 6.0)];
/// let (_, r) = utak_moving::inscribed_disc(&l);
/// // In the corner: as far from the outer sides as from the inner corner (2, 2).
/// let exact = 2.0 * 2f64.sqrt() / (1.0 + 2f64.sqrt());
/// assert!(r <= exact + 1e-12 && r > 0.99 * exact);
/// ```
pub fn inscribed_disc(poly: &[P2]) -> (P2, f64) {
    let (mut x0, mut y0, mut x1, mut y1) = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in poly {
        (x0, y0, x1, y1) = (x0.min(p.x), y0.min(p.y), x1.max(p.x), y1.max(p.y));
    }
    let mut best = (P2::new((x0 + x1) / 2.0, (y0 + y1) / 2.0), 0.0);
    let eval = |q: P2, best: &mut (P2, f64)| {
        if point_in_ring(poly, q) {
            let d = ring_distance(poly, q);
            if d > best.1 {
                *best = (q, d);
            }
        }
    };
    let n = 48;
    let (dx, dy) = ((x1 - x0) / n as f64, (y1 - y0) / n as f64);
    for a in 0..=n {
        for b in 0..=n {
            eval(P2::new(x0 + a as f64 * dx, y0 + b as f64 * dy), &mut best);
        }
    }
    // Refine round the best point, halving the step each round.
    let (mut sx, mut sy) = (dx, dy);
    for _ in 0..12 {
        let c = best.0;
        for a in -2..=2 {
            for b in -2..=2 {
                eval(P2::new(c.x + a as f64 * sx * 0.5, c.y + b as f64 * sy * 0.5), &mut best);
            }
        }
        sx *= 0.5;
        sy *= 0.5;
    }
    best
}

/// Clearances of the lattice points `((a + 1/2) S, (b + 1/2) S)`: the distance to the nearest
/// obstacle as the world's mode sees obstacles (occupied squares in the digital modes, the
/// Cartesian shapes in the others), capped at `cap`.
struct Clearance {
    nx: usize,
    ny: usize,
    c: Vec<f64>,
}

impl Clearance {
    fn new(t: &Tabletop, k: usize, cap: f64) -> Clearance {
        let (w, h) = (t.width() as f64, t.height() as f64);
        let (nx, ny) = ((w / S) as usize, (h / S) as usize);
        let mut c = vec![0.0; nx * ny];
        let reach = cap.ceil() as i64 + 1;
        let cartesian = t.config().mode.is_cartesian();
        let others: Vec<&[P2]> = t.bodies().iter().enumerate().filter(|&(m, _)| m != k).map(|(_, b)| b.current()).collect();
        // The obstacles' squares, padded by `reach` squares of verge (off the TABLE is verge).
        let (tw, th) = (t.width() as i64, t.height() as i64);
        let pw = tw + 2 * reach;
        let mut occ = vec![true; (pw * (th + 2 * reach)) as usize];
        for j in 0..th {
            for i in 0..tw {
                occ[((j + reach) * pw + i + reach) as usize] = t.occupied(i, j) && t.object_at(i, j) != Some(k);
            }
        }
        for b in 0..ny {
            for a in 0..nx {
                let q = P2::new((a as f64 + 0.5) * S, (b as f64 + 0.5) * S);
                let mut d = cap.min(q.x).min(q.y).min(w - q.x).min(h - q.y);
                if cartesian {
                    let verge = t.verge();
                    d = if point_in_ring(verge, q) { d.min(ring_distance(verge, q)) } else { 0.0 };
                    for poly in &others {
                        if d == 0.0 {
                            break;
                        }
                        d = if point_in_ring(poly, q) { 0.0 } else { d.min(ring_distance(poly, q)) };
                    }
                } else {
                    let (qi, qj) = (q.x.floor() as i64, q.y.floor() as i64);
                    for j in qj - reach..=qj + reach {
                        for i in qi - reach..=qi + reach {
                            if occ[((j + reach) * pw + i + reach) as usize] {
                                let ex = (i as f64 - q.x).max(q.x - (i + 1) as f64).max(0.0);
                                let ey = (j as f64 - q.y).max(q.y - (j + 1) as f64).max(0.0);
                                d = d.min((ex * ex + ey * ey).sqrt());
                            }
                        }
                    }
                }
                c[b * nx + a] = d;
            }
        }
        Clearance { nx, ny, c }
    }

    fn point(&self, s: usize) -> P2 {
        P2::new(((s % self.nx) as f64 + 0.5) * S, ((s / self.nx) as f64 + 0.5) * S)
    }

    fn nearest(&self, p: P2) -> usize {
        let a = ((p.x / S - 0.5).round().max(0.0) as usize).min(self.nx - 1);
        let b = ((p.y / S - 0.5).round().max(0.0) as usize).min(self.ny - 1);
        b * self.nx + a
    }

    /// The widest way from `from` to any of `to`: its narrowest clearance and where, by a
    /// bottleneck Dijkstra over the 8-connected lattice.
    fn widest(&self, from: usize, to: &[bool]) -> Option<(f64, usize)> {
        let n = self.c.len();
        let mut best = vec![f64::NEG_INFINITY; n];
        let mut via = vec![usize::MAX; n];
        best[from] = self.c[from];
        via[from] = from;
        let mut heap = BinaryHeap::from([(Ord64(self.c[from]), from)]);
        while let Some((Ord64(v), s)) = heap.pop() {
            if v < best[s] {
                continue;
            }
            if to[s] {
                // Walk back to the narrowest point.
                let mut at = s;
                let mut worst = s;
                while via[at] != at {
                    at = via[at];
                    if self.c[at] < self.c[worst] {
                        worst = at;
                    }
                }
                return Some((v, worst));
            }
            let (a, b) = ((s % self.nx) as i64, (s / self.nx) as i64);
            for (da, db) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
                let (x, y) = (a + da, b + db);
                if x < 0 || y < 0 || x >= self.nx as i64 || y >= self.ny as i64 {
                    continue;
                }
                let t = y as usize * self.nx + x as usize;
                let nv = v.min(self.c[t]);
                if nv > best[t] {
                    best[t] = nv;
                    via[t] = s;
                    heap.push((Ord64(nv), t));
                }
            }
        }
        None
    }
}

/// Where the disc must end: lattice points that could be nearest its centre at the goal.
fn goal_points(cl: &Clearance, t: &Tabletop, k: usize, goal: &Goal, r: f64, centre: P2) -> Vec<bool> {
    let slack = S * std::f64::consts::FRAC_1_SQRT_2 + 1e-9;
    let mut to = vec![false; cl.c.len()];
    match goal {
        Goal::Region(region) => {
            for (s, m) in to.iter_mut().enumerate() {
                let q = cl.point(s);
                let inside = if point_in_ring(region, q) { ring_distance(region, q) } else { -ring_distance(region, q) };
                *m = inside >= r - slack;
            }
        }
        Goal::Pose { x, y, theta } => {
            let b = &t.bodies()[k];
            let c = P2::new(*x, *y) + (centre - (b.centre() + b.offset())).rotated_cw(theta - b.theta());
            for (s, m) in to.iter_mut().enumerate() {
                *m = (cl.point(s) - c).norm() <= slack;
            }
        }
    }
    to
}

fn disc_of(t: &Tabletop, k: usize) -> (P2, f64) {
    inscribed_disc(t.bodies()[k].current())
}

/// Refuse a move the object's disc cannot make (or a goal that cannot hold the object).
pub(crate) fn check(t: &Tabletop, k: usize, goal: &Goal) -> Result<(), MoveError> {
    let b = &t.bodies()[k];
    let name = &b.name;
    let (centre, r) = disc_of(t, k);
    let area = |p: &[P2]| utak_tabletop::geom::signed_area2(p).abs() / 2.0;
    if let Goal::Region(region) = goal {
        if area(region) + 1e-9 < area(b.current()) {
            return Err(MoveError::NoPlan(format!(
                "the goal region (area {:.2}) cannot hold {name:?} (area {:.2})",
                area(region),
                area(b.current())
            )));
        }
    }
    if let Goal::Pose { x, y, theta } = *goal {
        if !t.config().mode.is_cartesian() {
            if let Some((i, j)) = pose_blocked(t, k, x, y, theta) {
                return Err(MoveError::NoPlan(format!(
                    "{name:?} cannot stand at ({x}, {y}, {theta}): it would claim square ({i}, {j}), which is taken"
                )));
            }
        }
    }
    let slack = S * std::f64::consts::FRAC_1_SQRT_2 + 1e-9;
    let cl = Clearance::new(t, k, r + 1.0);
    let to = goal_points(&cl, t, k, goal, r, centre);
    let fits: Vec<bool> = to.iter().zip(&cl.c).map(|(&m, &c)| m && c >= r - slack).collect();
    if !to.iter().any(|&m| m) {
        return Err(MoveError::NoPlan(format!(
            "the goal cannot hold {name:?}: no place in it is {:.2} from its edge (the radius of the largest disc inside {name:?})",
            r
        )));
    }
    if !fits.iter().any(|&m| m) {
        return Err(MoveError::NoPlan(format!(
            "the goal has no free place for {name:?}: nowhere in it is there a free disc of radius {r:.2} (the largest inside {name:?})"
        )));
    }
    match cl.widest(cl.nearest(centre), &fits) {
        Some((v, _)) if v >= r - slack => Ok(()),
        Some((_, at)) => {
            let p = cl.point(at);
            Err(MoveError::NoPlan(format!(
                "the narrowest passage on the way, near ({:.2}, {:.2}), is about {:.2} wide; {name:?} needs more than {:.2} (the largest disc inside it)",
                p.x,
                p.y,
                2.0 * cl.c[at],
                2.0 * r
            )))
        }
        None => Err(MoveError::NoPlan(format!("{name:?} is shut off from the goal: no way leads there"))),
    }
}

/// The first taken square the object would claim at pose `(x, y, theta)`, if any.
fn pose_blocked(t: &Tabletop, k: usize, x: f64, y: f64, theta: f64) -> Option<(usize, usize)> {
    let b = &t.bodies()[k];
    let r0 = b.centre() + b.offset();
    let poly: Vec<P2> = b.current().iter().map(|&v| P2::new(x, y) + (v - r0).rotated_cw(theta - b.theta())).collect();
    let (w, h) = (t.width() as f64, t.height() as f64);
    if poly.iter().any(|p| p.x < 0.0 || p.y < 0.0 || p.x > w || p.y > h) {
        return Some((x.max(0.0).min(w - 1.0) as usize, y.max(0.0).min(h - 1.0) as usize));
    }
    let mut hit = None;
    digitize(&[&poly[..]], t.width(), t.height(), |i, j| {
        if hit.is_none() && t.occupied(i as i64, j as i64) && t.object_at(i as i64, j as i64) != Some(k) {
            hit = Some((i, j));
        }
    });
    hit
}

/// The narrowest passage on the disc's widest way, in words (for refusals after a search).
pub(crate) fn describe(t: &Tabletop, k: usize, goal: &Goal) -> String {
    let (centre, r) = disc_of(t, k);
    let cl = Clearance::new(t, k, r + 4.0);
    let to = goal_points(&cl, t, k, goal, r, centre);
    let name = &t.bodies()[k].name;
    let hull = min_width(t.bodies()[k].current());
    match cl.widest(cl.nearest(centre), &to) {
        Some((_, at)) => {
            let p = cl.point(at);
            format!(
                "the narrowest passage on the way, near ({:.2}, {:.2}), is about {:.2} wide; {name:?} is {:.2} wide at its narrowest and its largest disc {:.2} across",
                p.x,
                p.y,
                2.0 * cl.c[at],
                hull,
                2.0 * r
            )
        }
        None => format!("{name:?} is shut off from the goal"),
    }
}

/// The width of a polygon's convex hull at its narrowest (attained along a hull edge).
fn min_width(poly: &[P2]) -> f64 {
    let hull = convex_hull(poly);
    let n = hull.len();
    (0..n)
        .map(|i| {
            let e = hull[(i + 1) % n] - hull[i];
            let len = e.norm();
            let nrm = P2::new(-e.y / len, e.x / len);
            let (lo, hi) = hull.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &p| (lo.min(p.dot(nrm)), hi.max(p.dot(nrm))));
            hi - lo
        })
        .fold(f64::INFINITY, f64::min)
}

/// Andrew's monotone chain (counter-clockwise, no collinear points).
fn convex_hull(points: &[P2]) -> Vec<P2> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let mut hull: Vec<P2> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        for &q in &p {
            while hull.len() >= start + 2 && utak_tabletop::geom::orient(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0 {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
        if pass == 0 {
            p.reverse();
        }
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_width_of_an_l() {
        let l = [P2::new(0.0, 0.0), P2::new(8.0, 0.0), P2::new(8.0, 2.0), P2::new(2.0, 2.0), P2::new(2.0, 6.0), P2::new(0.0, 6.0)];
        assert_eq!(convex_hull(&l).len(), 5);
        // Across the slanted hull edge from (8, 2) to (2, 6) it is 44 / sqrt(52) = 6.10; the
        // narrowest is 6, between the bottom and the top of the upright arm.
        assert!((min_width(&l) - 6.0).abs() < 1e-12);
        let tilted = [P2::new(0.0, 0.0), P2::new(3.0, 4.0), P2::new(-4.0, 3.0)];
        assert!((min_width(&tilted) - 3.5355339059327378).abs() < 1e-9); // 5 / sqrt 2
    }
}
