//! World descriptions and their validation (SPEC §2 "Worlds").
//!
//! A [`WorldSpec`] is what a world file holds once parsed: the TABLE size, the verge, the
//! objects and Utak's start. [`crate::Tabletop::new`] validates it; a fault is reported as a
//! [`WorldError`] naming the object and the field, and nothing is half-loaded.

use crate::geom::P2;
use std::fmt;

/// One object of a world: a simple polygon with a colour, a name and mobility.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectSpec {
    /// Unique name (`"L"`, `"door-post"`).
    pub name: String,
    /// One letter `A`-`Z` other than `B` (the verge's).
    pub colour: char,
    /// Whether Utak can grasp and move it.
    pub movable: bool,
    /// Vertices in either orientation; normalised to counter-clockwise.
    pub polygon: Vec<P2>,
}

/// A whole world: TABLE size, verge polygon, objects, Utak's start.
///
/// ```
/// use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop};
/// let w = WorldSpec::room(10, 10, P2::new(2.5, 2.5));
/// let t = Tabletop::new(&w, Config::default()).unwrap();
/// assert_eq!(t.width(), 10);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct WorldSpec {
    /// TABLE width in squares (columns).
    pub width: usize,
    /// TABLE height in squares (rows).
    pub height: usize,
    /// The verge: a simple polygon bounding the tabletop.
    pub verge: Vec<P2>,
    /// Objects, fixed and movable.
    pub objects: Vec<ObjectSpec>,
    /// Utak's start position.
    pub utak: P2,
    /// Utak's start heading (radians clockwise from north).
    pub heading: f64,
}

impl WorldSpec {
    /// An empty rectangular room: the verge runs half a square inside the TABLE's edge, so
    /// the outermost ring of squares is verge.
    pub fn room(width: usize, height: usize, utak: P2) -> WorldSpec {
        let (w, h) = (width as f64, height as f64);
        WorldSpec {
            width,
            height,
            verge: vec![P2::new(0.5, 0.5), P2::new(w - 0.5, 0.5), P2::new(w - 0.5, h - 0.5), P2::new(0.5, h - 0.5)],
            objects: vec![],
            utak,
            heading: 0.0,
        }
    }
}

/// Why a world was refused: which object (if any), which field, what fault.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldError {
    /// The object at fault, by name, or `None` for the world itself.
    pub object: Option<String>,
    /// The field at fault (`"polygon"`, `"colour"`, `"size"`, `"utak.position"`...).
    pub field: String,
    /// What is wrong.
    pub message: String,
}

impl WorldError {
    pub(crate) fn new(object: Option<&str>, field: &str, message: impl Into<String>) -> Self {
        WorldError { object: object.map(str::to_string), field: field.to_string(), message: message.into() }
    }
}

impl fmt::Display for WorldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.object {
            Some(o) => write!(f, "object {o:?}, field {}: {}", self.field, self.message),
            None => write!(f, "world field {}: {}", self.field, self.message),
        }
    }
}

impl std::error::Error for WorldError {}
