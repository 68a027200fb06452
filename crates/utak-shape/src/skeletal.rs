//! What SHAPE needs from a skeleton of free space (V.2), and the thesis's skeleton seen that
//! way: SKEL-3 of `utak-skeleton`, its superfluous branches pruned (V.2.7).
//!
//! Path-finding uses three things: the quench (height) of every cell, to climb fall-lines;
//! which cells are skeletal, to search; and the contact cells of a cell, to tell the objects
//! on its left and right. [`Skeletal`] asks exactly that, so any skeleton can drive SHAPE.
//!
//! [`ThesisSkeleton`] is SKEL-3 on the 8-connected network (heights `a + b√2`, contacts of
//! SKEL-2, constructed ridge points, ridge-following) with the branches that only describe
//! digitisation steps removed by V.2.7's two rules at bay size [`ThesisSkeleton::BAY`]: on the
//! 8-connected network a one-cell step of a slanted wall grows a branch whose contacts are
//! about three cells apart, so `bay = 4` removes those and keeps every corner, corridor and
//! passage between objects. Unpruned, a cluttered screen's pathgraph is ~100x larger and every
//! query walks it.

use crate::screen::Screen;
use utak_skeleton::graph::SkeletalGraph;
use utak_skeleton::pathgraph::PathGraph;

/// A skeleton of the free cells of a screen, as SHAPE uses it.
pub trait Skeletal: Send + Sync {
    /// Screen size `(w, h)`.
    fn dims(&self) -> (usize, usize);
    /// The quench function (height) of a free cell, in cells; 0 on obstacles.
    fn quench(&self, idx: usize) -> f64;
    /// Whether a cell is on the skeleton.
    fn is_skeletal(&self, idx: usize) -> bool;
    /// The skeletal cells, row-major (by default asked of [`Skeletal::is_skeletal`] one by
    /// one).
    fn skeletal_mask(&self) -> Vec<bool> {
        let (w, h) = self.dims();
        (0..w * h).map(|c| self.is_skeletal(c)).collect()
    }
    /// Push the contact cells of a cell (screen coordinates; off the screen is the frame),
    /// possibly some more than once.
    fn contacts(&self, idx: usize, out: &mut Vec<(i64, i64)>);
}

/// The thesis's skeleton (SKEL-3 on the 8-connected network, V.2.4-V.2.5, without its
/// digitisation steps and pruned as in V.2.7) from `utak-skeleton`, seen as cells: a cell is
/// skeletal when a vertex of the skeletal graph (a ridge cell at its centre, a constructed
/// ridge point on one of its edges, a connector or a junction set) rounds to it.
///
/// ```
/// use utak_shape::{screen::{Screen, Window}, skeletal::{ThesisSkeleton, Skeletal}};
/// let scr = Screen::from_polygons(&[], Window::bounds(0.0, 0.0, 9.0, 5.0, 1.0)).unwrap();
/// let sk = ThesisSkeleton::new(&scr).unwrap();
/// assert!(sk.is_skeletal(scr.index(4, 2)));      // the ridge along the room's middle
/// assert!(!sk.is_skeletal(scr.index(4, 0)));
/// assert_eq!(sk.quench(scr.index(4, 2)), 3.0);
/// ```
#[derive(Clone, Debug)]
pub struct ThesisSkeleton {
    /// The skeleton itself: heights, contacts, ridge points, and the graph and pathgraph,
    /// without step points and pruned at [`ThesisSkeleton::bay`]
    /// ([`utak_skeleton::Skeleton::compute_without_steps`]; with no bay, the full skeleton).
    pub skeleton: utak_skeleton::Skeleton,
    /// The bay size it was pruned with (`None`: not pruned).
    pub bay: Option<f64>,
    mask: Vec<bool>,
    w: usize,
    h: usize,
}

impl ThesisSkeleton {
    /// The bay size of V.2.7's pruning used by default: removes the branches of one-cell
    /// digitisation steps (contacts about three cells apart) and nothing wider.
    pub const BAY: f64 = 4.0;

    /// SKEL-3 of a screen without step points, pruned at [`ThesisSkeleton::BAY`]. Each
    /// obstacle cell is labelled with its first object, the verge as object 1.
    pub fn new(scr: &Screen) -> crate::Result<ThesisSkeleton> {
        ThesisSkeleton::with_bay(scr, Some(ThesisSkeleton::BAY))
    }

    /// SKEL-3 of a screen without its step points, pruned at bay size `bay` (`None`: the full
    /// skeleton, every branch kept).
    ///
    /// ```
    /// use utak_shape::{screen::{Screen, Window}, skeletal::ThesisSkeleton, P2};
    /// // A slightly rotated box: its staircase edges grow branches that pruning removes.
    /// let b = vec![P2::new(10.0, 8.0), P2::new(30.0, 10.0), P2::new(28.5, 25.0), P2::new(8.5, 23.0)];
    /// let scr = Screen::from_polygons(&[("box".into(), b)], Window::bounds(0.0, 0.0, 40.0, 34.0, 1.0)).unwrap();
    /// let raw = ThesisSkeleton::with_bay(&scr, None).unwrap();
    /// let pruned = ThesisSkeleton::new(&scr).unwrap();
    /// assert!(pruned.pathgraph().edges.len() < raw.pathgraph().edges.len());
    /// assert_eq!(pruned.graph().cycles(), 1);          // still one way round each side
    /// ```
    pub fn with_bay(scr: &Screen, bay: Option<f64>) -> crate::Result<ThesisSkeleton> {
        if let Some(b) = bay {
            if !b.is_finite() || b < 0.0 {
                return crate::fault(format!("bay {b} must be a finite number >= 0"));
            }
        }
        let (w, h) = (scr.width(), scr.height());
        let (cells, sets) = scr.label_sets();
        // One lookup per cell: each label set's first object + 1 (set 0 is the free cells').
        let first: Vec<i32> = sets.iter().enumerate().map(|(k, s)| if k == 0 { 0 } else { s[0] as i32 + 1 }).collect();
        let label = |k: usize| first[cells[k] as usize];
        let grid = utak_skeleton::grid::Grid::from_fn(w, h, label).map_err(crate::ShapeError)?;
        let o = utak_skeleton::Options::default();
        let sk = match bay {
            Some(b) => utak_skeleton::Skeleton::compute_without_steps(grid, o, b),
            None => utak_skeleton::Skeleton::compute(grid, o),
        };
        let mut mask = vec![false; w * h];
        // Each vertex marks the cell it rounds to: graph neighbours are at most about half a
        // cell apart, so their cells stay 8-adjacent and the mask stays connected (a loop
        // it may close round a free cell is the planner's to undo).
        for p in &sk.graph.pos {
            let (i, j) = (p[0].round(), p[1].round());
            if i >= 0.0 && j >= 0.0 && (i as usize) < w && (j as usize) < h {
                let c = j as usize * w + i as usize;
                mask[c] = scr.is_free(c);
            }
        }
        Ok(ThesisSkeleton { skeleton: sk, bay, mask, w, h })
    }

    /// The skeletal graph (pruned unless the bay size is `None`).
    pub fn graph(&self) -> &SkeletalGraph {
        &self.skeleton.graph
    }

    /// The pathgraph (pruned unless the bay size is `None`).
    pub fn pathgraph(&self) -> &PathGraph {
        self.skeleton.pathgraph()
    }

    /// The skeletal mask, row-major.
    pub fn mask(&self) -> &[bool] {
        &self.mask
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
    fn skeletal_mask(&self) -> Vec<bool> {
        self.mask.clone()
    }
    fn contacts(&self, idx: usize, out: &mut Vec<(i64, i64)>) {
        let g = &self.skeleton.grid;
        let (i, j) = ((idx % self.w) as i64, (idx / self.w) as i64);
        // A cell of a ridge has its contacts on one side; its 4-neighbours' reach the other.
        for (di, dj) in [(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)] {
            let p = g.index(i + di, j + dj);
            if !g.is_free(p) {
                continue;
            }
            out.extend(self.skeleton.contacts.get(p).iter().map(|&c| g.coords(c as usize)));
        }
    }
}
