//! Grasp points: where Utak can stand to hold the object (a free square next to one of its
//! squares, at the square's centre), each checked by a real `hold` on the scratch world.

use std::f64::consts::FRAC_PI_4;

use utak_tabletop::actions::NEIGHBOURS;
use utak_tabletop::geom::P2;
use utak_tabletop::probe::Probe;

/// A place to hold the object from, in world coordinates for the object's pose at the start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct GraspPoint {
    /// Utak's position.
    pub at: P2,
    /// The largest distance from there to a vertex of the object (its radius about the grasp).
    pub radius: f64,
}

/// The direction in which `hold` picks object `k` from Utak's square, with the object as the
/// probe's world has it, or None.
pub(crate) fn hold_direction(p: &mut Probe, at: P2) -> Option<f64> {
    let k = p.object();
    let (i, j) = (at.x.floor() as i64, at.y.floor() as i64);
    let t = p.view();
    if t.occupied(i, j) {
        return None;
    }
    let n = NEIGHBOURS.iter().position(|&(di, dj)| t.object_at(i + di, j + dj) == Some(k))?;
    let dir = n as f64 * FRAC_PI_4;
    let pose = (t.bodies()[k].theta(), t.bodies()[k].offset());
    p.rest(pose.0, pose.1, at);
    let r = p.tabletop().hold(utak_tabletop::Grasp::Direction(dir)).ok()?;
    p.tabletop().letgo();
    (r.object == Some(k)).then_some(dir)
}

/// Up to `max` grasp points round the object at its start pose: first those in the object's
/// notches (a square with four or more of the object's squares round it: turns there pivot
/// on an inner corner), then the rest spread out by farthest-point sampling from `near`.
pub(crate) fn candidates(p: &mut Probe, near: P2, max: usize) -> Vec<GraspPoint> {
    let k = p.object();
    let t = p.view();
    let w = t.width();
    let mut cells: Vec<(i64, i64)> = Vec::new();
    for (i, j) in t.bodies()[k].squares(w) {
        for (di, dj) in NEIGHBOURS {
            let c = (i as i64 + di, j as i64 + dj);
            if !t.occupied(c.0, c.1) && !cells.contains(&c) {
                cells.push(c);
            }
        }
    }
    cells.sort_by_key(|&(i, j)| (j, i));
    let poly = t.bodies()[k].current().to_vec();
    let hugs = |c: (i64, i64)| NEIGHBOURS.iter().filter(|&&(di, dj)| t.object_at(c.0 + di, c.1 + dj) == Some(k)).count();
    let scored: Vec<((i64, i64), usize)> = cells.iter().map(|&c| (c, hugs(c))).collect();
    let mut ok: Vec<(P2, usize)> = Vec::new();
    for (c, h) in scored {
        let at = P2::new(c.0 as f64 + 0.5, c.1 as f64 + 0.5);
        if hold_direction(p, at).is_some() {
            ok.push((at, h));
        }
    }
    let mut chosen: Vec<P2> = ok.iter().filter(|c| c.1 >= 4).map(|c| c.0).take(max).collect();
    let rest: Vec<P2> = ok.iter().filter(|c| c.1 < 4).map(|c| c.0).collect();
    let mut far: Vec<f64> = rest.iter().map(|&q| chosen.iter().map(|&c| (q - c).norm()).fold(f64::INFINITY, f64::min)).collect();
    if chosen.is_empty() && !rest.is_empty() {
        // Begin with the point nearest Utak.
        let first = (0..rest.len()).min_by(|&a, &b| (rest[a] - near).norm().total_cmp(&(rest[b] - near).norm())).unwrap();
        chosen.push(rest[first]);
        far = rest.iter().map(|&q| (q - rest[first]).norm()).collect();
    }
    while chosen.len() < max {
        let Some(best) = (0..rest.len()).filter(|&a| far[a] > 0.0).max_by(|&a, &b| far[a].total_cmp(&far[b]).then(b.cmp(&a))) else {
            break;
        };
        chosen.push(rest[best]);
        for (a, f) in far.iter_mut().enumerate() {
            *f = f.min((rest[a] - rest[best]).norm());
        }
    }
    chosen
        .into_iter()
        .map(|at| GraspPoint { at, radius: poly.iter().map(|&v| (v - at).norm()).fold(0.0, f64::max) })
        .collect()
}
