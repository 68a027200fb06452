//! What SHAPE needs from a skeleton of free space (V.2), and a stand-in built from the
//! feature transform until the SKEL-3 skeleton of `utak-skeleton` is adopted.
//!
//! Path-finding uses three things: the quench (height) of every cell, to climb fall-lines;
//! which cells are skeletal, to search; and the contact cells of a cell, to tell the objects
//! on its left and right. [`Skeletal`] asks exactly that, so any skeleton can drive SHAPE.
//!
//! [`FeatureSkeleton`] marks a free cell skeletal when a 4-neighbour's contact is not
//! neighbourly to its own (the SKEL-3 idea of V.2.4 applied to exact Euclidean contacts). Each
//! contact cell is traced back to the Cartesian edge nearest its centre (among the rings of the
//! objects on it), and two contacts more than a diagonal apart are neighbourly when they lie on
//! one edge, or on one ring with only convex corners (seen from free space) between their
//! edges — so the steps of a digitised slanted edge, and the outside of a convex corner, make
//! no branch (the superfluous branches of V.2.7 never appear), while a concave corner, a
//! corridor or two different objects do, the last two only where the contacts also subtend a
//! wide angle (`jump >= ridge_ratio * height`). Both cells of such a pair are marked, so the
//! skeleton is a band up to two cells wide that stays connected across every ridge.

use crate::distance::FeatureMap;
use crate::screen::Screen;
use std::collections::HashMap;
use crate::cartesian::point_segment_distance;
use utak_tabletop::geom::orient;

/// A skeleton of the free cells of a screen, as SHAPE uses it.
pub trait Skeletal: Send + Sync {
    /// Screen size `(w, h)`.
    fn dims(&self) -> (usize, usize);
    /// The quench function (height) of a free cell, in cells; 0 on obstacles.
    fn quench(&self, idx: usize) -> f64;
    /// Whether a cell is on the skeleton.
    fn is_skeletal(&self, idx: usize) -> bool;
    /// Push the contact cells of a cell (screen coordinates; off the screen is the frame).
    fn contacts(&self, idx: usize, out: &mut Vec<(i64, i64)>);
}

/// The stand-in skeleton from contact discontinuities (see the module notes).
///
/// ```
/// use utak_shape::{screen::{Screen, Window}, skeletal::{FeatureSkeleton, Skeletal}};
/// let scr = Screen::from_polygons(&[], Window::bounds(0.0, 0.0, 9.0, 5.0, 1.0)).unwrap();
/// let sk = FeatureSkeleton::new(&scr, 0.35);
/// assert!(sk.is_skeletal(scr.index(4, 2)));      // the ridge along the room's middle
/// assert!(!sk.is_skeletal(scr.index(4, 0)));
/// ```
#[derive(Clone, Debug)]
pub struct FeatureSkeleton {
    /// The feature transform it was built from.
    pub fm: FeatureMap,
    skel: Vec<bool>,
}

impl FeatureSkeleton {
    /// Build from a screen; `ridge_ratio` (0.35 is a good default) trades spurs for reach.
    pub fn new(scr: &Screen, ridge_ratio: f64) -> FeatureSkeleton {
        let fm = FeatureMap::new(&scr.blocked(), scr.width(), scr.height());
        FeatureSkeleton::from_features(scr, fm, ridge_ratio)
    }
    /// Build from an existing feature transform of `scr`.
    pub fn from_features(scr: &Screen, fm: FeatureMap, ridge_ratio: f64) -> FeatureSkeleton {
        use rayon::prelude::*;
        let (w, h) = (fm.w, fm.h);
        let edges = ContactEdges::new(scr);
        // Whether the pair (cell, east neighbour) and the pair (cell, north neighbour) straddle
        // a ridge; rows in parallel, each thread with its own cache of contact edges.
        let mut east = vec![false; w * h];
        let mut north = vec![false; w * h];
        east.par_chunks_mut(w.max(1)).zip(north.par_chunks_mut(w.max(1))).enumerate().for_each_init(
            HashMap::new,
            |cache: &mut HashMap<(i64, i64), (usize, usize)>, (j, (er, nr))| {
                let mut edge_of = |c: (i64, i64)| *cache.entry(c).or_insert_with(|| edges.nearest(scr, c));
                for i in 0..w {
                    let a = j * w + i;
                    if fm.sqd[a] == 0 {
                        continue;
                    }
                    for (k, (ni, nj)) in [(i + 1, j), (i, j + 1)].into_iter().enumerate() {
                        if ni >= w || nj >= h {
                            continue;
                        }
                        let b = nj * w + ni;
                        if fm.sqd[b] == 0 {
                            continue;
                        }
                        let (ca, cb) = (fm.contact(a), fm.contact(b));
                        let (dx, dy) = (ca.0 - cb.0, ca.1 - cb.1);
                        let jump2 = (dx * dx + dy * dy) as f64;
                        if jump2 <= 2.0 {
                            continue;
                        }
                        let (ea, eb) = (edge_of(ca), edge_of(cb));
                        let height2 = fm.sqd[a].min(fm.sqd[b]) as f64;
                        let ridge = if ea.0 != eb.0 {
                            true
                        } else if ea.1 == eb.1 {
                            false
                        } else {
                            !edges.convex_between(ea.0, ea.1, eb.1) && jump2 >= ridge_ratio * ridge_ratio * height2
                        };
                        if ridge {
                            if k == 0 {
                                er[i] = true;
                            } else {
                                nr[i] = true;
                            }
                        }
                    }
                }
            },
        );
        let skel: Vec<bool> = (0..w * h)
            .into_par_iter()
            .map(|c| {
                let (i, j) = (c % w, c / w);
                east[c] || north[c] || (i > 0 && east[c - 1]) || (j > 0 && north[c - w])
            })
            .collect();
        FeatureSkeleton { fm, skel }
    }
    /// The skeletal mask, row-major.
    pub fn mask(&self) -> &[bool] {
        &self.skel
    }
}

impl Skeletal for FeatureSkeleton {
    fn dims(&self) -> (usize, usize) {
        (self.fm.w, self.fm.h)
    }
    fn quench(&self, idx: usize) -> f64 {
        self.fm.dist(idx)
    }
    fn is_skeletal(&self, idx: usize) -> bool {
        self.skel[idx]
    }
    fn contacts(&self, idx: usize, out: &mut Vec<(i64, i64)>) {
        let (w, h) = (self.fm.w as i64, self.fm.h as i64);
        let (i, j) = ((idx % self.fm.w) as i64, (idx / self.fm.w) as i64);
        // A band cell's own contact is on one side; its neighbours' reach the other.
        for (di, dj) in [(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)] {
            let (a, b) = (i + di, j + dj);
            if a >= 0 && b >= 0 && a < w && b < h {
                let k = (b * w + a) as usize;
                if self.fm.sqd[k] > 0 {
                    let c = self.fm.contact(k);
                    if !out.contains(&c) {
                        out.push(c);
                    }
                }
            }
        }
    }
}

/// The thesis's skeleton (SKEL-3 on the 8-connected network, V.2.4-V.2.5) from
/// `utak-skeleton`, seen as cells: a cell is skeletal when a vertex of the skeletal graph
/// (a ridge cell at its centre, or a constructed ridge point on one of its edges) rounds to it.
///
/// ```
/// use utak_shape::{screen::{Screen, Window}, skeletal::{ThesisSkeleton, Skeletal}};
/// let scr = Screen::from_polygons(&[], Window::bounds(0.0, 0.0, 9.0, 5.0, 1.0)).unwrap();
/// let sk = ThesisSkeleton::new(&scr).unwrap();
/// assert!(sk.is_skeletal(scr.index(4, 2)));
/// assert_eq!(sk.quench(scr.index(4, 2)), 3.0);
/// ```
#[derive(Clone, Debug)]
pub struct ThesisSkeleton {
    /// The skeleton itself.
    pub skeleton: utak_skeleton::Skeleton,
    mask: Vec<bool>,
    w: usize,
    h: usize,
}

impl ThesisSkeleton {
    /// Compute SKEL-3 of a screen (each obstacle cell labelled with its first object, the
    /// verge as object 1).
    pub fn new(scr: &Screen) -> crate::Result<ThesisSkeleton> {
        let (w, h) = (scr.width(), scr.height());
        let (cells, sets) = scr.label_sets();
        let labels: Vec<i32> = cells.iter().map(|&c| if c == 0 { 0 } else { sets[c as usize][0] as i32 + 1 }).collect();
        let sk = utak_skeleton::Skeleton::compute_labels(&labels, w, h, utak_skeleton::Options::default()).map_err(crate::ShapeError)?;
        let mut mask = vec![false; w * h];
        // Each vertex marks the cell it rounds to: graph neighbours are at most half a cell
        // apart, so their cells stay 8-adjacent and the mask stays connected.
        for p in &sk.graph.pos {
            let (i, j) = (p[0].round(), p[1].round());
            if i >= 0.0 && j >= 0.0 && (i as usize) < w && (j as usize) < h {
                let c = j as usize * w + i as usize;
                mask[c] = scr.is_free(c);
            }
        }
        Ok(ThesisSkeleton { skeleton: sk, mask, w, h })
    }
}

impl Skeletal for ThesisSkeleton {
    fn dims(&self) -> (usize, usize) {
        (self.w, self.h)
    }
    fn quench(&self, idx: usize) -> f64 {
        self.skeleton.height((idx % self.w) as i64, (idx / self.w) as i64)
    }
    fn is_skeletal(&self, idx: usize) -> bool {
        self.mask[idx]
    }
    fn contacts(&self, idx: usize, out: &mut Vec<(i64, i64)>) {
        let g = &self.skeleton.grid;
        let (i, j) = ((idx % self.w) as i64, (idx / self.w) as i64);
        for (di, dj) in [(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)] {
            let p = g.index(i + di, j + dj);
            if !g.is_free(p) {
                continue;
            }
            for &c in self.skeleton.contacts.get(p) {
                let xy = g.coords(c as usize);
                if !out.contains(&xy) {
                    out.push(xy);
                }
            }
        }
    }
}

/// The Cartesian edges behind contact cells.
#[derive(Clone, Debug)]
struct ContactEdges {
    /// For each ring: its id and whether each vertex is a concave corner of free space.
    rings: Vec<(u32, Vec<bool>)>,
}

impl ContactEdges {
    fn new(scr: &Screen) -> ContactEdges {
        let rings = scr
            .cartesian
            .rings
            .iter()
            .map(|r| {
                let n = r.pts.len();
                let concave = (0..n)
                    .map(|k| {
                        let left = orient(r.pts[(k + n - 1) % n], r.pts[k], r.pts[(k + 1) % n]) > 0.0;
                        // Material inside: a reflex vertex; material outside: a convex one.
                        left == r.outside
                    })
                    .collect();
                (r.id, concave)
            })
            .collect();
        ContactEdges { rings }
    }
    /// `(ring, edge)` nearest the centre of contact cell `c` among the rings of its objects.
    fn nearest(&self, scr: &Screen, c: (i64, i64)) -> (usize, usize) {
        let ids = scr.labels_at(c.0, c.1);
        let p = scr.centre(c.0, c.1);
        let mut best = (f64::INFINITY, (usize::MAX, 0));
        for (k, (id, _)) in self.rings.iter().enumerate() {
            if !ids.contains(id) {
                continue;
            }
            let pts = &scr.cartesian.rings[k].pts;
            let n = pts.len();
            for e in 0..n {
                let d = point_segment_distance(p, pts[e], pts[(e + 1) % n]);
                if d < best.0 {
                    best = (d, (k, e));
                }
            }
        }
        if best.1 .0 == usize::MAX {
            // No ring for it (cannot happen for screens built by this crate): its own class.
            return (usize::MAX - c.0 as usize % 1024, 0);
        }
        best.1
    }
    /// Whether one of the two ways round ring `k` from edge `e` to edge `f` passes only
    /// vertices that are not concave corners of free space (at most 16 of them).
    fn convex_between(&self, k: usize, e: usize, f: usize) -> bool {
        let Some((_, concave)) = self.rings.get(k) else { return false };
        let n = concave.len();
        let way = |from: usize, to: usize| {
            let steps = (to + n - from) % n;
            steps <= 16 && (1..=steps).all(|s| !concave[(from + s) % n])
        };
        way(e, f) || way(f, e)
    }
}
