//! Step points: ridge points that only describe a digitisation step (V.2.7, rule 1 on one
//! point).
//!
//! A *step point* is a ridge cell or constructed ridge point whose contact points (those of
//! its cell, or of both cells of a constructed point) all belong to one object and lie
//! within the bay size of each other. V.2.7's first rule removes a branch whose contacts stay
//! within the bay: when they are all on one object (a digitisation step of its edge), every
//! ridge point of the branch is a step point. On an image of slanted
//! edges nearly all of SKEL-3's ridge points are step points (on the cluttered 4096² screen
//! of BENCHMARKS.md, 99.5% of the ridge cells and 83% of the constructed points), so
//! ridge-following, the skeletal graph and pruning spend most of their time on branches that
//! are pruned in the end. [`crate::Skeleton::compute_without_steps`] drops them before
//! ridge-following instead: they are no anchors, the thinning removes them like any other
//! free point wherever the topology allows, and their branches are never built.
use crate::contact::Contacts;
use crate::grid::Grid;
use crate::skel3::RidgePoints;

/// The step test with its bay size and a buffer for the contacts' coordinates.
///
/// ```
/// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts, steps::Steps};
/// // The cell at (1, 1) touches object 2 to its west, object 1 to its east (and the outside
/// // below): its contacts are on several objects, so it is no step point.
/// let g = Grid::from_labels(&[1, 0, 1, 2, 0, 1], 3, 2).unwrap();
/// let h = Heights::compute(&g, Connectivity::C8);
/// let c = Contacts::compute(&g, &h, Connectivity::C8);
/// let mut s = Steps::new(4.0);
/// assert!(!s.is_step(&g, &c, &[g.index(1, 1)]));
/// ```
#[derive(Clone, Debug)]
pub struct Steps {
    bay2: f64,
    at: Vec<(i64, i64)>,
}

impl Steps {
    /// The test for bay size `bay` (a finite number `>= 0`).
    pub fn new(bay: f64) -> Steps {
        Steps { bay2: bay * bay, at: Vec::new() }
    }

    /// Whether the contacts of the padded free cells `cells` (one cell, or the two of a
    /// constructed point) all belong to one object and lie within the bay of each other.
    pub fn is_step(&mut self, g: &Grid, c: &Contacts, cells: &[usize]) -> bool {
        let Some(&first) = cells.iter().find_map(|&p| c.get(p).first()) else { return false };
        let object = g.labels[first as usize];
        self.at.clear();
        for &p in cells {
            for &q in c.get(p) {
                if g.labels[q as usize] != object {
                    return false;
                }
                self.at.push(g.coords(q as usize));
            }
        }
        let at = &self.at;
        // The sets are small (two to a few contacts): all pairs, each once.
        (0..at.len()).all(|i| {
            (i + 1..at.len()).all(|k| {
                let (dx, dy) = (at[i].0 - at[k].0, at[i].1 - at[k].1);
                ((dx * dx + dy * dy) as f64) <= self.bay2
            })
        })
    }

    /// Clear the step points among ridge cells `cells` and constructed points `pts`.
    ///
    /// ```
    /// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts, skel2, steps::Steps};
    /// // A one-cell notch in the north wall of a room: the cells below it are step points.
    /// let mut img = vec![0; 9 * 7];
    /// for i in 0..9 { img[i] = 1; }
    /// img[4] = 0;
    /// let g = Grid::from_labels(&img, 9, 7).unwrap();
    /// let h = Heights::compute(&g, Connectivity::C8);
    /// let c = Contacts::compute(&g, &h, Connectivity::C8);
    /// let mut cells = skel2::ridge_cells(&g, &c);
    /// let before = cells.iter().filter(|&&r| r).count();
    /// Steps::new(4.0).drop_steps(&g, &c, &mut cells, None);
    /// assert!(cells.iter().filter(|&&r| r).count() < before);
    /// ```
    pub fn drop_steps(&mut self, g: &Grid, c: &Contacts, cells: &mut [bool], pts: Option<&mut RidgePoints>) {
        for p in g.interior() {
            if cells[p] && self.is_step(g, c, &[p]) {
                cells[p] = false;
            }
        }
        if let Some(r) = pts {
            for p in g.interior() {
                if r.east[p] && self.is_step(g, c, &[p, p + 1]) {
                    r.east[p] = false;
                }
                if r.south[p] && self.is_step(g, c, &[p, p + g.pw]) {
                    r.south[p] = false;
                }
            }
        }
    }
}
