//! TABLETOP: the simulated world of P. F. Rowat's 1979 thesis (chapter III).
//!
//! Polygonal objects lie on a TABLE of unit squares. Each has Cartesian representations
//! ([`body`]) and a digital representation ([`digital`]): the squares it covers. UTAK, a point
//! robot, slides, grasps, pushes and turns objects ([`actions`]); every motion halts `epsilon`
//! before its first contact, computed exactly ([`contact`], and the crate-private `sweep`).
//!
//! ```
//! use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop, Response};
//! let mut t = Tabletop::new(&WorldSpec::room(12, 12, P2::new(3.5, 3.5)), Config::default()).unwrap();
//! let r = t.slide(5.0, std::f64::consts::FRAC_PI_4).unwrap();   // NE
//! assert_eq!(r.response, Response::Ok);
//! assert!((t.utak().x - (3.5 + 5.0 / 2f64.sqrt())).abs() < 1e-12);
//! ```
#![warn(missing_docs)]

pub mod actions;
pub mod body;
pub mod contact;
pub mod digital;
pub mod geom;
pub mod probe;
pub mod scenes;
pub mod senses;
pub mod simple;
mod sweep;
pub mod tabletop;
pub mod triangulate;
pub mod world;

pub use actions::{ActionError, Grasp};
pub use tabletop::{Action, ActionResult, Config, Mode, Response, Tabletop};
