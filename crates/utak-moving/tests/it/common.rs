#![allow(dead_code)] // shared by the tests and the examples; each uses part of it
//! Worlds for the object-moving tests, built by hand as the predefined world files are.

use utak_tabletop::geom::P2;
use utak_tabletop::world::{ObjectSpec, WorldSpec};

pub fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<P2> {
    vec![P2::new(x0, y0), P2::new(x1, y0), P2::new(x1, y1), P2::new(x0, y1)]
}

pub fn poly(v: &[(f64, f64)]) -> Vec<P2> {
    v.iter().map(|&(x, y)| P2::new(x, y)).collect()
}

pub fn object(name: &str, colour: char, movable: bool, polygon: Vec<P2>) -> ObjectSpec {
    ObjectSpec { name: name.into(), colour, movable, polygon }
}

/// A `size` square room with verge inset 0.5, split by a 1-thick wall at `x = wall` with a
/// door from `y = door.0` to `y = door.1`.
pub fn two_rooms(size: f64, wall: f64, door: (f64, f64), utak: P2) -> WorldSpec {
    let n = size as usize;
    let mut w = WorldSpec::room(n, n, utak);
    w.verge = rect(0.5, 0.5, size - 0.5, size - 0.5);
    w.objects.push(object("wall-south", 'W', false, rect(wall, 0.5, wall + 1.0, door.0)));
    w.objects.push(object("wall-north", 'W', false, rect(wall, door.1, wall + 1.0, size - 0.5)));
    w
}

/// World 7 (figure III.14): the L-shape and the doorway.
pub fn world7() -> WorldSpec {
    let mut w = two_rooms(48.0, 24.0, (21.0, 25.0), P2::new(9.5, 9.5));
    w.objects.push(object("L", 'A', true, poly(&[(10.0, 10.0), (16.0, 10.0), (16.0, 12.0), (12.0, 12.0), (12.0, 17.0), (10.0, 17.0)])));
    w
}
