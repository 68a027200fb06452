//! The shortest distance between two shapes (V.4.3).
//!
//! Project both shapes onto a screen (with no verge: the space around them is unbounded), keep
//! the *inter-shape* skeleton (cells whose two
//! neighbouring contacts lie one on each shape) and take the point where the quench is least:
//! its two contacts are the ends of a shortest line. That digital answer is then refined on
//! the Cartesian edges near every inter-shape point within two cells of the least, so the
//! result is exact.

use crate::cartesian::{segment_segment_distance, Obstacles, Ring};
use crate::distance::FeatureMap;
use crate::screen::{Screen, Window};
use crate::{fault, Result};
use crate::cartesian::point_segment_distance;
use utak_tabletop::geom::{ccw, Aabb, P2};

/// A shortest line between two shapes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gap {
    /// Its end on the first shape.
    pub a: P2,
    /// Its end on the second shape.
    pub b: P2,
    /// Its length (0 when the shapes touch or overlap).
    pub distance: f64,
    /// The skeleton's digital estimate: the least centre distance of inter-shape contacts.
    pub digital: f64,
}

fn closest_on_segment(p: P2, a: P2, b: P2) -> P2 {
    let ab = b - a;
    let l2 = ab.dot(ab);
    let t = if l2 > 0.0 { ((p - a).dot(ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
    a + ab * t
}

/// Closest points of two disjoint segments (one end of the pair is a segment end).
fn closest_pair(a: P2, b: P2, c: P2, d: P2) -> (P2, P2) {
    let cands = [(a, closest_on_segment(a, c, d)), (b, closest_on_segment(b, c, d)), (closest_on_segment(c, a, b), c), (closest_on_segment(d, a, b), d)];
    *cands.iter().min_by(|x, y| (x.0 - x.1).norm().total_cmp(&(y.0 - y.1).norm())).unwrap()
}

/// The shortest line between polygons `a` and `b`, via a screen of `resolution` cells per unit.
///
/// ```
/// use utak_shape::{shortest::shortest_distance, P2};
/// let sq = |x: f64, y: f64| vec![P2::new(x, y), P2::new(x + 2.0, y), P2::new(x + 2.0, y + 2.0), P2::new(x, y + 2.0)];
/// let g = shortest_distance(&sq(0.0, 0.0), &sq(5.0, 1.0), 2.0).unwrap();
/// assert!((g.distance - 3.0).abs() < 1e-12);
/// assert_eq!(g.a.x, 2.0);
/// ```
pub fn shortest_distance(a: &[P2], b: &[P2], resolution: f64) -> Result<Gap> {
    let (ra, rb) = (Ring::new(ccw(a), false, 1), Ring::new(ccw(b), false, 2));
    let bb = Aabb::of(a).union(Aabb::of(b));
    let margin = 2.0 / resolution;
    let win = Window::bounds(bb.x0 - margin, bb.y0 - margin, bb.x1 + margin, bb.y1 + margin, resolution);
    let scr = Screen::from_polygons(&[("a".into(), a.to_vec()), ("b".into(), b.to_vec())], win)?;
    let ea: Vec<(P2, P2)> = edges(&ra).collect();
    let eb: Vec<(P2, P2)> = edges(&rb).collect();
    // Touching or overlapping shapes: distance 0 at a shared point.
    let both = Obstacles::new(vec![ra.clone()]);
    for &(p, q) in &eb {
        for &(c, d) in &ea {
            if utak_tabletop::geom::segments_meet(p, q, c, d) {
                let x = closest_pair(p, q, c, d).0;
                return Ok(Gap { a: x, b: x, distance: 0.0, digital: 0.0 });
            }
        }
    }
    if both.in_material(rb.pts[0]) {
        return Ok(Gap { a: rb.pts[0], b: rb.pts[0], distance: 0.0, digital: 0.0 });
    }
    if rb.in_material(ra.pts[0]) {
        return Ok(Gap { a: ra.pts[0], b: ra.pts[0], distance: 0.0, digital: 0.0 });
    }
    let (w, h) = (scr.width(), scr.height());
    let fm = FeatureMap::unframed(&scr.blocked(), w, h);
    let owner = |c: (i64, i64)| scr.labels_at(c.0, c.1).to_vec();
    // (distance, contact on a, contact on b) of every inter-shape pair.
    type Pair = (f64, (i64, i64), (i64, i64));
    let mut pairs: Vec<Pair> = Vec::new();
    for j in 0..h {
        for i in 0..w {
            let x = scr.index(i, j);
            if fm.sqd[x] == 0 {
                continue;
            }
            for (ni, nj) in [(i + 1, j), (i, j + 1)] {
                if ni >= w || nj >= h || fm.sqd[scr.index(ni, nj)] == 0 {
                    continue;
                }
                let (c1, c2) = (fm.contact(x), fm.contact(scr.index(ni, nj)));
                let (o1, o2) = (owner(c1), owner(c2));
                let (ca, cb) = if o1.contains(&1) && o2.contains(&2) {
                    (c1, c2)
                } else if o1.contains(&2) && o2.contains(&1) {
                    (c2, c1)
                } else {
                    continue;
                };
                let d = (((ca.0 - cb.0).pow(2) + (ca.1 - cb.1).pow(2)) as f64).sqrt();
                pairs.push((d, ca, cb));
            }
        }
    }
    if pairs.is_empty() {
        return fault("shortest distance: no inter-shape skeleton on the screen; use a finer resolution");
    }
    let least = pairs.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let reach = 2.5 * scr.window.cell_size();
    let near = |edges: &[(P2, P2)], cells: &[P2]| -> Vec<(P2, P2)> {
        edges.iter().copied().filter(|&(p, q)| cells.iter().any(|&c| point_segment_distance(c, p, q) <= reach)).collect()
    };
    let keep: Vec<_> = pairs.iter().filter(|p| p.0 <= least + 2.0).collect();
    let centre = scr.centre_fn();
    let ca: Vec<P2> = keep.iter().map(|p| centre(p.1 .0, p.1 .1)).collect();
    let cb: Vec<P2> = keep.iter().map(|p| centre(p.2 .0, p.2 .1)).collect();
    let (na, nb) = (near(&ea, &ca), near(&eb, &cb));
    let (na, nb) = (if na.is_empty() { ea.clone() } else { na }, if nb.is_empty() { eb.clone() } else { nb });
    let mut best = (f64::INFINITY, P2::default(), P2::default());
    for &(p, q) in &na {
        for &(c, d) in &nb {
            let dist = segment_segment_distance(p, q, c, d);
            if dist < best.0 {
                let (x, y) = closest_pair(p, q, c, d);
                best = (dist, x, y);
            }
        }
    }
    Ok(Gap { a: best.1, b: best.2, distance: best.0, digital: least * scr.window.cell_size() })
}

fn edges(r: &Ring) -> impl Iterator<Item = (P2, P2)> + '_ {
    let n = r.pts.len();
    (0..n).map(move |k| (r.pts[k], r.pts[(k + 1) % n]))
}
