//! A rigid object's three Cartesian representations (III.1.2): base, rotated base, current.
//!
//! The current polygon is always one rotation and one translation of the base polygon, the
//! rotation computed afresh from the base at every turn, so no sequence of actions can deform
//! a shape ("the end view of a squashed cardboard box" of the thesis).

use crate::geom::{Aabb, P2};
use crate::triangulate::triangle_indices;

/// A polygonal object on the TABLE.
///
/// ```
/// use utak_tabletop::{body::Body, geom::P2};
/// let sq = vec![P2::new(0.0, 0.0), P2::new(1.0, 0.0), P2::new(1.0, 1.0), P2::new(0.0, 1.0)];
/// let mut b = Body::new("box", b'A', true, sq);
/// b.turn_about(P2::new(0.0, 0.0), std::f64::consts::PI);
/// assert!((b.current()[2].x + 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Debug)]
pub struct Body {
    /// The object's name.
    pub name: String,
    /// Its colour letter (`b'A'`..`b'Z'`).
    pub colour: u8,
    /// Whether Utak can move it.
    pub movable: bool,
    base: Vec<P2>,
    centre: P2,
    tris: Vec<[usize; 3]>,
    theta: f64,
    rotated: Vec<P2>,
    offset: P2,
    current: Vec<P2>,
    /// Indices `j * width + i` of the squares of its digital representation.
    pub(crate) squares: Vec<u32>,
}

impl Body {
    /// A body whose base representation is `polygon` (made counter-clockwise).
    pub fn new(name: &str, colour: u8, movable: bool, polygon: Vec<P2>) -> Body {
        let base = crate::geom::ccw(&polygon);
        let centre = base.iter().fold(P2::default(), |s, &p| s + p) * (1.0 / base.len() as f64);
        let tris = triangle_indices(&base);
        Body {
            name: name.to_string(),
            colour,
            movable,
            rotated: base.clone(),
            current: base.clone(),
            base,
            centre,
            tris,
            theta: 0.0,
            offset: P2::default(),
            squares: Vec::new(),
        }
    }

    /// The base representation, as given (counter-clockwise).
    pub fn base(&self) -> &[P2] {
        &self.base
    }

    /// The current Cartesian representation.
    pub fn current(&self) -> &[P2] {
        &self.current
    }

    /// Clockwise rotation from the base, radians, kept within `[-2 pi, 2 pi]` by turns (a
    /// restored pose keeps the angle it was given until the next turn).
    pub fn theta(&self) -> f64 {
        self.theta
    }

    /// The point the base turns about: the mean of the base's vertices. The body's reference
    /// point lies at `centre() + offset()`.
    pub fn centre(&self) -> P2 {
        self.centre
    }

    /// Translation applied to the rotated base.
    pub fn offset(&self) -> P2 {
        self.offset
    }

    /// Triangles of the current polygon (vertex triples, counter-clockwise).
    pub fn triangles(&self) -> impl Iterator<Item = [P2; 3]> + '_ {
        self.tris.iter().map(|t| [self.current[t[0]], self.current[t[1]], self.current[t[2]]])
    }

    /// Bounding box of the current polygon.
    pub fn aabb(&self) -> Aabb {
        Aabb::of(&self.current)
    }

    /// Squares of the digital representation, as `(i, j)` given the TABLE width.
    pub fn squares(&self, width: usize) -> Vec<(usize, usize)> {
        self.squares.iter().map(|&s| (s as usize % width, s as usize / width)).collect()
    }

    /// Translate by `v` (applied to the rotated base's offset; the shape never changes).
    pub fn translate(&mut self, v: P2) {
        self.offset = self.offset + v;
        self.refresh();
    }

    /// Turn clockwise by `psi` about `pivot`. The rotation from the base stays reduced to at
    /// most a revolution ([`crate::geom::reduce_angle`]), so however far the object has turned
    /// its angle keeps its precision (an unreduced `1e17` has an ulp of 16 radians).
    pub fn turn_about(&mut self, pivot: P2, psi: f64) {
        use crate::geom::reduce_angle;
        let psi = reduce_angle(psi);
        let moved_centre = pivot + (self.centre + self.offset - pivot).rotated_cw(psi);
        self.set_pose(reduce_angle(reduce_angle(self.theta) + psi), moved_centre - self.centre);
    }

    /// The current polygon if it were turned by `psi` about `pivot` (for sampling turns).
    pub fn turned_polygon(&self, pivot: P2, psi: f64) -> Vec<P2> {
        let (s, c) = psi.sin_cos();
        self.current.iter().map(|&p| pivot + (p - pivot).rotated_cw_sc(s, c)).collect()
    }

    /// Put the body at rotation `theta` and offset `offset` (as [`Body::theta`] and
    /// [`Body::offset`] report them): restoring a saved pose gives bit-identical polygons.
    pub fn set_pose(&mut self, theta: f64, offset: P2) {
        self.theta = theta;
        let (s, c) = theta.sin_cos();
        for (r, &b) in self.rotated.iter_mut().zip(&self.base) {
            *r = self.centre + (b - self.centre).rotated_cw_sc(s, c);
        }
        self.offset = offset;
        self.refresh();
    }

    fn refresh(&mut self) {
        for (c, &r) in self.current.iter_mut().zip(&self.rotated) {
            *c = r + self.offset;
        }
    }
}
