//! Touch (III.2.2): the colours of the 8 squares adjacent to Utak's, in the order
//! N NE E SE S SW W NW.

use crate::actions::NEIGHBOURS;
use crate::tabletop::Tabletop;

/// The compass words of the tactile receptors, in impression order.
pub const TACTILE_DIRECTIONS: [&str; 8] = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"];

impl Tabletop {
    /// Utak's tactile impression: the colour letter of each adjacent square (`b'.'` empty,
    /// `b'B'` verge, including off the TABLE, or an object's letter), in the order
    /// N NE E SE S SW W NW.
    ///
    /// ```
    /// use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop};
    /// let t = Tabletop::new(&WorldSpec::room(12, 12, P2::new(1.5, 5.5)), Config::default()).unwrap();
    /// assert_eq!(&t.tactile(), b".....BBB");   // the verge lies SW, W and NW
    /// ```
    pub fn tactile(&self) -> [u8; 8] {
        let (i, j) = self.utak_square();
        NEIGHBOURS.map(|(di, dj)| self.code_colour(self.code(i + di, j + dj)))
    }
}
