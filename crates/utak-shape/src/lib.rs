//! SHAPE: the spatial planner of P. F. Rowat's 1979 thesis (IV.4.5, V.1, V.3, V.4).
//!
//! The Cartesian world model is projected through a window onto a digital array, the
//! [`screen`]; free space on the screen gets a skeleton ([`skeletal`]), and problems are
//! solved on it: path-finding between two points ([`pathfind`]) with routes told apart by
//! their homotopy class ([`homotopy`]), tightened like a rope ([`rope`]) and described in the
//! world's terms ([`describe`]); re-projection of a passage where two objects touch
//! ([`passage`]); a circle of radius `r` ([`pathfind::Query::radius`]); [`findspace`], the
//! shortest distance between two shapes ([`shortest`]) and nearest-neighbourhood regions
//! ([`voronoi`]). The grid A* of V.1 is the baseline ([`astar`]); the visibility graph is the
//! exact oracle ([`visibility`]).
//!
//! ```
//! use utak_shape::{screen::{Screen, Window}, pathfind::{Planner, Query}};
//! use utak_tabletop::geom::P2;
//! let block = vec![P2::new(4.0, 2.0), P2::new(6.0, 2.0), P2::new(6.0, 8.0), P2::new(4.0, 8.0)];
//! let scr = Screen::from_polygons(&[("block".into(), block)], Window::bounds(0.0, 0.0, 10.0, 10.0, 1.0)).unwrap();
//! let planner = Planner::new(scr).unwrap();
//! let routes = planner.find(&Query::new(P2::new(1.5, 5.0), P2::new(8.5, 5.0)).k(2)).unwrap();
//! assert_eq!(routes.len(), 2);                       // north of the block, and south of it
//! let taut = 2.0 * 2.5f64.hypot(3.0) + 2.0;           // over two corners of the block
//! assert!((routes[0].length - taut).abs() < 1e-9);
//! ```
#![warn(missing_docs)]

pub mod astar;
pub mod cellindex;
pub mod cartesian;
pub mod describe;
pub mod distance;
pub mod findspace;
pub mod homotopy;
pub mod passage;
pub mod pathfind;
pub mod pathgraph;
pub mod rope;
pub mod screen;
pub mod shortest;
pub mod skeletal;
pub mod visibility;
pub mod voronoi;

pub use utak_tabletop::geom::P2;

/// A fault in the input of a SHAPE computation, named for the user.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeError(pub String);

impl std::fmt::Display for ShapeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ShapeError {}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, ShapeError>;

pub(crate) fn fault<T>(msg: impl Into<String>) -> Result<T> {
    Err(ShapeError(msg.into()))
}
