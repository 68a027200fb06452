//! The digital skeleton of free space (Rowat 1979, chapter V.2).
//!
//! A standalone library: give it a labelled image (0 free, `k > 0` a cell of object `k`;
//! outside the image counts as obstacle), get back the exact distance ("height") of every
//! free cell to the nearest obstacle on the chosen network, the contact points, the ridge
//! cells and constructed ridge points of SKEL-1, SKEL-2 or SKEL-3, the skeletal graph built
//! by ridge-following, and the pathgraph (V.3).
//!
//! ```
//! use utak_skeleton::{Skeleton, Options};
//! // A 9x5 room: the skeleton is a horizontal ridge with four corner branches.
//! let sk = Skeleton::compute_labels(&[0; 45], 9, 5, Options::default()).unwrap();
//! assert_eq!(sk.graph.components(), 1);
//! assert_eq!(sk.graph.cycles(), 0);
//! assert_eq!(sk.height(4, 2), 3.0);
//! ```
#![warn(missing_docs)]

pub mod arith;
mod coarse;
pub mod contact;
mod csr;
pub mod csquare;
pub mod euclid;
pub mod graph;
pub mod grid;
pub mod hint;
pub mod junction;
pub mod parallel;
pub mod pathgraph;
pub mod pool;
pub mod prefault;
pub mod prune;
pub mod ridge;
mod rowchain;
pub mod skel1;
pub mod skel2;
pub mod skel3;
pub mod steps;
#[cfg(test)]
mod reference;

use contact::Contacts;
use graph::SkeletalGraph;
use grid::{Connectivity, Grid};
use pathgraph::PathGraph;
use ridge::HalfGrid;
use skel1::Heights;
use skel3::RidgePoints;

/// Which of the thesis's three algorithms defines the ridge (V.2.3, V.2.4).
///
/// ```
/// use utak_skeleton::Algorithm;
/// assert_eq!(Algorithm::parse("skel3"), Some(Algorithm::Skel3));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// Cells on no other cell's fall-line (Montanari).
    Skel1,
    /// Cells with more than one contact point.
    Skel2,
    /// SKEL-2's cells plus constructed ridge points between cells.
    Skel3,
}

impl Algorithm {
    /// Parse `"skel1"`, `"skel2"` or `"skel3"`.
    ///
    /// ```
    /// assert_eq!(utak_skeleton::Algorithm::parse("skel4"), None);
    /// ```
    pub fn parse(s: &str) -> Option<Algorithm> {
        match s {
            "skel1" => Some(Algorithm::Skel1),
            "skel2" => Some(Algorithm::Skel2),
            "skel3" => Some(Algorithm::Skel3),
            _ => None,
        }
    }
}

/// Options of [`Skeleton::compute`].
///
/// ```
/// let o = utak_skeleton::Options::default();
/// assert!(!o.parallel);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    /// The network and metric.
    pub connectivity: Connectivity,
    /// The ridge definition.
    pub algorithm: Algorithm,
    /// Use the data-parallel variant (V.2.6); the result is identical. The thesis's parallel
    /// algorithm, not a faster path: it does far more work than the serial raster scans
    /// (about 20x slower on two cores, BENCHMARKS.md).
    pub parallel: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options { connectivity: Connectivity::C8, algorithm: Algorithm::Skel3, parallel: false }
    }
}

/// The skeleton of the free space of an image.
///
/// ```
/// use utak_skeleton::{Skeleton, Options, Algorithm};
/// // An even-width corridor: SKEL-3 finds a ridge between the two rows, SKEL-2 none.
/// let o = Options { algorithm: Algorithm::Skel2, ..Options::default() };
/// let sk2 = Skeleton::compute_labels(&[0; 40], 20, 2, o).unwrap();
/// assert_eq!(sk2.ridge_cells().iter().filter(|&&r| r).count(), 4); // only the 4 corners
/// let sk3 = Skeleton::compute_labels(&[0; 40], 20, 2, Options::default()).unwrap();
/// assert!(sk3.ridge_point_positions().len() > 20);
/// ```
#[derive(Clone, Debug)]
pub struct Skeleton {
    /// The padded network.
    pub grid: Grid,
    /// The options used.
    pub options: Options,
    /// Heights of the padded cells.
    pub heights: Heights,
    /// Contact points of the padded cells.
    pub contacts: Contacts,
    /// Ridge cells (padded mask).
    pub ridge: Vec<bool>,
    /// Constructed ridge points (SKEL-3 only).
    pub points: Option<RidgePoints>,
    /// Width of the half-grid the graph's points index.
    pub half_w: usize,
    /// The skeletal graph.
    pub graph: SkeletalGraph,
    /// The pathgraph, built on first use ([`Skeleton::pathgraph`]).
    pathgraph: std::sync::OnceLock<PathGraph>,
}

impl Drop for Skeleton {
    fn drop(&mut self) {
        pool::give(std::mem::take(&mut self.ridge));
    }
}

impl Skeleton {
    /// Compute the skeleton of a labelled image of `w x h` cells in row order.
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options};
    /// assert!(Skeleton::compute_labels(&[0; 3], 2, 2, Options::default()).is_err());
    /// ```
    pub fn compute_labels(labels: &[i32], w: usize, h: usize, o: Options) -> Result<Skeleton, String> {
        Ok(Skeleton::compute(Grid::from_labels(labels, w, h)?, o))
    }

    /// Compute the skeleton of a padded grid.
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options, grid::Grid};
    /// let sk = Skeleton::compute(Grid::from_free(&[true; 4], 2, 2).unwrap(), Options::default());
    /// assert_eq!(sk.height(0, 0), 1.0);
    /// ```
    pub fn compute(grid: Grid, o: Options) -> Skeleton {
        Skeleton::compute_with(grid, o, None, false)
    }

    /// [`Skeleton::compute`] with the graph and pathgraph pruned at bay size `bay` (V.2.7):
    /// the same as [`prune::prune`] on the full skeleton, without ever finding the sides of
    /// the raw pathgraph's edges (on a cluttered image the raw graph is ten times the pruned
    /// one, and most of its edges are the branches that go).
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options, grid::Grid, prune::prune};
    /// let mut img = vec![0; 21 * 11];
    /// for i in 0..21 { img[i] = 1; }
    /// img[10] = 0; // a one-cell notch in the north wall
    /// let full = Skeleton::compute_labels(&img, 21, 11, Options::default()).unwrap();
    /// let pruned = Skeleton::compute_pruned(Grid::from_labels(&img, 21, 11).unwrap(), Options::default(), 2.0);
    /// let (_, pg) = prune(&full, 2.0);
    /// assert_eq!(pruned.pathgraph().edges, pg.edges);
    /// ```
    ///
    /// # Panics
    ///
    /// When `bay` is not a finite number `>= 0`.
    pub fn compute_pruned(grid: Grid, o: Options, bay: f64) -> Skeleton {
        assert!(bay.is_finite() && bay >= 0.0, "bay {bay} must be a finite number >= 0");
        Skeleton::compute_with(grid, o, Some(bay), false)
    }

    /// [`Skeleton::compute_pruned`] with the *step points* dropped before ridge-following:
    /// the ridge cells and constructed points whose contacts all belong to one object and lie
    /// within `bay` of each other ([`steps`]). They are not anchors of the thinning, so the
    /// branches they would grow (almost all of SKEL-3's on slanted edges) are never built;
    /// the rest is pruned by V.2.7's rules at the same bay. `ridge` and `points` hold the
    /// ridge points kept. The graph has the components and cycles of the free region, like
    /// every skeleton here; where a step point lies on a crest that stays (a gap narrower
    /// than `bay` between two faces of one object) the crest is made of connectors, which
    /// the thinning leaves along its highest cells. SHAPE's planner uses this skeleton: on
    /// its cluttered screens it is about a third faster than [`Skeleton::compute_pruned`],
    /// with the same routes (BENCHMARKS.md, "SHAPE").
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options, grid::Grid};
    /// // A room with a slanted wall: its digitisation steps grow no branches.
    /// let (w, h) = (40, 24);
    /// let img: Vec<i32> = (0..w * h).map(|k| ((k % w) * 2 + 10 < (k / w) * 5) as i32).collect();
    /// let grid = || Grid::from_labels(&img, w, h).unwrap();
    /// let lean = Skeleton::compute_without_steps(grid(), Options::default(), 4.0);
    /// let pruned = Skeleton::compute_pruned(grid(), Options::default(), 4.0);
    /// assert!(lean.graph.len() <= pruned.graph.len());
    /// assert_eq!(lean.graph.cycles(), pruned.graph.cycles());
    /// assert_eq!(lean.graph.components(), pruned.graph.components());
    /// ```
    ///
    /// # Panics
    ///
    /// When `bay` is not a finite number `>= 0`.
    pub fn compute_without_steps(grid: Grid, o: Options, bay: f64) -> Skeleton {
        assert!(bay.is_finite() && bay >= 0.0, "bay {bay} must be a finite number >= 0");
        Skeleton::compute_with(grid, o, Some(bay), true)
    }

    /// The skeleton, pruned at `bay` when given, without step points when `steps` (at that
    /// bay).
    fn compute_with(grid: Grid, o: Options, bay: Option<f64>, steps: bool) -> Skeleton {
        let serial = !o.parallel && o.connectivity != Connectivity::Euclidean;
        let step_bay = bay.filter(|_| steps);
        // SKEL-3's scans also do the coarse pass's first stage (its anchors are SKEL-3's),
        // and leave out the step points.
        let mut rows = None;
        let (heights, contacts, fused) = if serial && o.algorithm != Algorithm::Skel1 {
            let skel3 = o.algorithm == Algorithm::Skel3;
            let (h, c, r, p, b) = RidgePoints::scans_banded(&grid, o.connectivity, skel3, step_bay);
            rows = b;
            (h, c, Some((r, p)))
        } else if serial {
            let h = Heights::compute(&grid, o.connectivity);
            let c = Contacts::compute(&grid, &h, o.connectivity);
            (h, c, None)
        } else if o.parallel {
            let (h, c) = parallel::heights_and_contacts(&grid, o.connectivity);
            (h, c, None)
        } else {
            let (h, c) = euclid::heights_and_contacts(&grid);
            (h, c, None)
        };
        let from_scans = fused.is_some();
        let (mut ridge, mut points) = match (o.algorithm, fused) {
            (Algorithm::Skel1, _) => (skel1::skel1_points(&grid, &heights, o.connectivity), None),
            (Algorithm::Skel2, Some((r, _))) => (r, None),
            (Algorithm::Skel3, Some((r, p))) => (r, Some(p)),
            (Algorithm::Skel2, None) => (skel2::ridge_cells(&grid, &contacts), None),
            (Algorithm::Skel3, None) => {
                let r = skel2::ridge_cells(&grid, &contacts);
                let p = if o.parallel {
                    parallel::ridge_points(&grid, &contacts)
                } else {
                    RidgePoints::compute(&grid, &contacts)
                };
                (r, Some(p))
            }
        };
        // The fused scans left them out already.
        if let (Some(b), false) = (step_bay, from_scans) {
            steps::Steps::new(b).drop_steps(&grid, &contacts, &mut ridge, points.as_mut());
        }
        let mut hg = HalfGrid::new(&grid);
        let band = match rows {
            Some(rows) => rows.finish(&grid),
            None => ridge::coarse_state(&grid, &heights, &ridge, points.as_ref()),
        };
        hg.mark_band(&grid, &band, &ridge, points.as_ref());
        pool::give(band);
        hg.thin(&grid, &heights);
        let mut graph = SkeletalGraph::from_half_grid(&hg, &grid, &heights);
        let half_w = hg.w;
        drop(hg);
        if let Some(bay) = bay {
            let raw = PathGraph::chains_only(&graph, half_w, &grid, &contacts);
            let parts = prune::Parts { half_w, grid: &grid, contacts: &contacts };
            if let Some(g) = prune::prune_rounds(&graph, &raw, &parts, bay) {
                graph = g;
            }
        }
        Skeleton { grid, options: o, heights, contacts, ridge, points, half_w, graph, pathgraph: Default::default() }
    }

    /// The pathgraph (V.3): junctions and ends as vertices, chains as edges with their
    /// lengths and the objects on either side. Built from the skeletal graph on first use
    /// (a few percent of the job), so a caller that needs only the graph does not pay for it.
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options};
    /// let sk = Skeleton::compute_labels(&[0; 40], 20, 2, Options::default()).unwrap();
    /// assert!(!sk.pathgraph().edges.is_empty());
    /// ```
    pub fn pathgraph(&self) -> &PathGraph {
        self.pathgraph.get_or_init(|| PathGraph::build(&self.graph, self.half_w, &self.grid, &self.contacts))
    }

    /// Replace the skeletal graph and its pathgraph together (say by the pruned ones of
    /// [`prune::prune`]).
    ///
    /// ```
    /// use utak_skeleton::{prune, Skeleton, Options};
    /// let mut sk = Skeleton::compute_labels(&[0; 40], 20, 2, Options::default()).unwrap();
    /// let (g, pg) = prune::prune(&sk, 4.0);
    /// sk.set_graphs(g, pg);
    /// assert!(sk.pathgraph().edges.len() >= 1);
    /// ```
    pub fn set_graphs(&mut self, graph: SkeletalGraph, pathgraph: PathGraph) {
        self.graph = graph;
        self.pathgraph = pathgraph.into();
    }

    /// Height of image cell `(i, j)` (0 on obstacle cells).
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options};
    /// let sk = Skeleton::compute_labels(&[0, 1, 0], 3, 1, Options::default()).unwrap();
    /// assert_eq!(sk.height(1, 0), 0.0);
    /// ```
    pub fn height(&self, i: i64, j: i64) -> f64 {
        let p = self.grid.index(i, j);
        if self.options.connectivity == Connectivity::Euclidean {
            self.heights.exact(p).value_euclid()
        } else {
            self.heights.value[p]
        }
    }

    /// Ridge cells as a mask over the image, row order.
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options};
    /// let sk = Skeleton::compute_labels(&[0; 9], 3, 3, Options::default()).unwrap();
    /// assert!(sk.ridge_cells()[4]);
    /// ```
    pub fn ridge_cells(&self) -> Vec<bool> {
        self.grid.interior().map(|p| self.ridge[p]).collect()
    }

    /// All ridge points `(x, y)`: ridge cells at integer positions and constructed ridge
    /// points at half-integers, in raster order of the half-grid.
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options};
    /// let sk = Skeleton::compute_labels(&[0; 12], 6, 2, Options::default()).unwrap();
    /// assert!(sk.ridge_point_positions().contains(&[3.0, 0.5]));
    /// ```
    pub fn ridge_point_positions(&self) -> Vec<[f64; 2]> {
        let g = &self.grid;
        let mut out = Vec::new();
        for j in 0..g.h as i64 {
            for i in 0..g.w as i64 {
                let p = g.index(i, j);
                if self.ridge[p] {
                    out.push([i as f64, j as f64]);
                }
                if let Some(r) = &self.points {
                    if r.east[p] {
                        out.push([i as f64 + 0.5, j as f64]);
                    }
                }
            }
            if let Some(r) = &self.points {
                for i in 0..g.w as i64 {
                    if r.south[g.index(i, j)] {
                        out.push([i as f64, j as f64 + 0.5]);
                    }
                }
            }
        }
        out
    }

    /// Number of holes of the free region: 4-connected obstacle components not joined to
    /// the outside, counted from the Euler characteristic of the free cells' complex.
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options};
    /// let mut img = vec![0; 25];
    /// img[12] = 1;
    /// let sk = Skeleton::compute_labels(&img, 5, 5, Options::default()).unwrap();
    /// assert_eq!(sk.holes(), 1);
    /// ```
    pub fn holes(&self) -> usize {
        let g = &self.grid;
        let f = |p: usize| g.labels[p] == 0;
        let (mut v, mut e, mut fc) = (0i64, 0i64, 0i64);
        for p in g.interior() {
            if !f(p) {
                continue;
            }
            v += 1;
            let (r, d, rd, ld) = (p + 1, p + g.pw, p + g.pw + 1, p + g.pw - 1);
            e += f(r) as i64 + f(d) as i64 + f(rd) as i64 + f(ld) as i64;
        }
        for p in g.interior() {
            let c = [p, p + 1, p + g.pw, p + g.pw + 1].map(f);
            match c.iter().filter(|&&x| x).count() {
                // The two diagonals of a full csquare cross at its centre: one more vertex,
                // the two diagonals split into four edges, and four triangles.
                4 => {
                    v += 1;
                    e += 2;
                    fc += 4;
                }
                3 => fc += 1,
                _ => {}
            }
        }
        let chi = v - e + fc;
        (self.free_components() as i64 - chi) as usize
    }

    /// Number of 8-connected components of free cells.
    ///
    /// ```
    /// use utak_skeleton::{Skeleton, Options};
    /// let sk = Skeleton::compute_labels(&[0, 1, 0], 3, 1, Options::default()).unwrap();
    /// assert_eq!(sk.free_components(), 2);
    /// ```
    pub fn free_components(&self) -> usize {
        let g = &self.grid;
        let mut seen = vec![false; g.labels.len()];
        let mut n = 0;
        let mut stack = Vec::new();
        let offs: Vec<isize> = ridge::RING
            .iter()
            .map(|&(dx, dy)| dy as isize * g.pw as isize + dx as isize)
            .collect();
        for p in g.interior() {
            if g.labels[p] != 0 || seen[p] {
                continue;
            }
            n += 1;
            seen[p] = true;
            stack.push(p);
            while let Some(q) = stack.pop() {
                for &o in &offs {
                    let r = (q as isize + o) as usize;
                    if g.labels[r] == 0 && !seen[r] {
                        seen[r] = true;
                        stack.push(r);
                    }
                }
            }
        }
        n
    }
}
