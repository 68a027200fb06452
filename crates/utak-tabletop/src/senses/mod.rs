//! UTAK's senses (III.2.2): the foveated retina, touch, and the impressions computed at every
//! halt.
//!
//! Proprioception is the achieved amount each action reports ([`crate::ActionResult`]).
//!
//! ```
//! use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop};
//! let t = Tabletop::new(&WorldSpec::room(20, 20, P2::new(10.5, 10.5)), Config::default()).unwrap();
//! let seen = t.retina();          // 160 graylevels
//! let felt = t.tactile();         // 8 colours, N NE E SE S SW W NW
//! assert_eq!(seen.levels.len(), 160);
//! assert_eq!(&felt, b"........");
//! ```

pub mod retina;
pub mod tactile;

pub use retina::{Field, RetinalImpression, Ring, RETINAL_FIELDS};
pub use tactile::TACTILE_DIRECTIONS;
