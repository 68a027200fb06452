//! The screen (IV.4.5): the Cartesian world model projected through a rectangular window
//! onto a digital array, each cell free or marked with the names of the objects on it.
//!
//! A cell `(i, j)` of a window covers screen coordinates `[i, i+1] x [j, j+1]`; it is marked
//! with an object when its open interior meets the object's closed polygon (the TABLETOP
//! rule of SPEC §2, [`utak_tabletop::digital`]). A cell may carry several names. Everything
//! outside the window, and outside the verge when there is one, is the verge: object id 0,
//! named `"verge"`. Arrays are stored row by row from the window's south row (`j = 0`).

use crate::cartesian::{Obstacles, Ring};
use crate::{fault, Result};
use rustc_hash::FxHashMap as HashMap;
use utak_tabletop::digital::digitize;
use utak_tabletop::geom::{ccw, direction, simple_polygon_fault, P2};

/// The largest screen, in cells, that a window may ask for.
pub const MAX_CELLS: usize = 1 << 28;

/// A rectangular window onto the world: any position, size, rotation and resolution.
///
/// `origin` is the world point at the window's south-west corner (cell `(0, 0)`'s corner);
/// `rotation` is the compass bearing (radians clockwise from north) of the window's `+j`
/// axis, so `0` gives a window aligned with the TABLE; `resolution` is cells per world unit.
///
/// ```
/// use utak_shape::screen::Window;
/// use utak_shape::P2;
/// let w = Window::bounds(0.0, 0.0, 8.0, 4.0, 2.0);
/// assert_eq!((w.cols, w.rows), (16, 8));
/// assert_eq!(w.to_world(P2::new(16.0, 8.0)), P2::new(8.0, 4.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    /// World position of the window's south-west corner.
    pub origin: P2,
    /// Bearing of the window's `+j` axis (radians clockwise from north).
    pub rotation: f64,
    /// Cells per world unit.
    pub resolution: f64,
    /// Columns of the screen.
    pub cols: usize,
    /// Rows of the screen.
    pub rows: usize,
}

impl Window {
    /// A window of `width x height` world units at `origin`, turned by `rotation`.
    pub fn new(origin: P2, width: f64, height: f64, rotation: f64, resolution: f64) -> Window {
        let n = |len: f64| ((len * resolution) - 1e-9).ceil().max(0.0) as usize;
        Window { origin, rotation, resolution, cols: n(width), rows: n(height) }
    }
    /// The axis-aligned window `[x0, x1] x [y0, y1]`.
    pub fn bounds(x0: f64, y0: f64, x1: f64, y1: f64, resolution: f64) -> Window {
        Window::new(P2::new(x0, y0), x1 - x0, y1 - y0, 0.0, resolution)
    }
    /// World length of one cell side.
    pub fn cell_size(&self) -> f64 {
        1.0 / self.resolution
    }
    fn axes(&self) -> (P2, P2) {
        let up = direction(self.rotation);
        (P2::new(up.y, -up.x), up)
    }
    /// Screen coordinates (in cells) of a world point.
    pub fn to_screen(&self, p: P2) -> P2 {
        let (ex, ey) = self.axes();
        let d = p - self.origin;
        P2::new(d.dot(ex) * self.resolution, d.dot(ey) * self.resolution)
    }
    /// World point of screen coordinates (in cells).
    pub fn to_world(&self, s: P2) -> P2 {
        self.to_world_fn()(s)
    }
    /// [`Window::to_world`] for many points: the axes' sine and cosine taken once.
    ///
    /// ```
    /// use utak_shape::{screen::Window, P2};
    /// let w = Window::new(P2::new(1.0, 2.0), 8.0, 4.0, 0.3, 2.0);
    /// let f = w.to_world_fn();
    /// assert_eq!(f(P2::new(3.0, 5.0)), w.to_world(P2::new(3.0, 5.0)));
    /// ```
    pub fn to_world_fn(&self) -> impl Fn(P2) -> P2 + Copy {
        let ((ex, ey), origin, resolution) = (self.axes(), self.origin, self.resolution);
        move |s: P2| origin + (ex * s.x + ey * s.y) * (1.0 / resolution)
    }
    /// World corners of the window, counter-clockwise from the origin.
    pub fn corners(&self) -> [P2; 4] {
        let (c, r) = (self.cols as f64, self.rows as f64);
        [P2::new(0.0, 0.0), P2::new(c, 0.0), P2::new(c, r), P2::new(0.0, r)].map(|s| self.to_world(s))
    }
    fn fault(&self) -> Option<String> {
        let finite = self.origin.is_finite() && self.rotation.is_finite() && self.resolution.is_finite();
        if !finite {
            return Some("window: origin, rotation and resolution must be finite numbers".into());
        }
        if self.resolution <= 0.0 {
            return Some(format!("window: resolution {} must be positive", self.resolution));
        }
        if self.cols == 0 || self.rows == 0 {
            return Some("window: width and height must be positive".into());
        }
        if self.cols.saturating_mul(self.rows) > MAX_CELLS {
            return Some(format!("window: {} x {} cells is more than the limit {MAX_CELLS}", self.cols, self.rows));
        }
        None
    }
}

/// The digital array seen through a [`Window`], with the Cartesian shapes it came from.
///
/// ```
/// use utak_shape::screen::{Screen, Window};
/// use utak_shape::P2;
/// let sq = |x: f64, y: f64| vec![P2::new(x, y), P2::new(x + 1.0, y), P2::new(x + 1.0, y + 1.0), P2::new(x, y + 1.0)];
/// let scr = Screen::from_polygons(&[("a".into(), sq(2.0, 2.0)), ("b".into(), sq(2.5, 2.0))],
///                                 Window::bounds(0.0, 0.0, 6.0, 6.0, 1.0)).unwrap();
/// assert_eq!(scr.names_at(2, 2), vec!["a", "b"]);     // both objects on one cell
/// assert!(scr.is_free(scr.index(0, 0)));
/// ```
#[derive(Clone, Debug)]
pub struct Screen {
    /// The window.
    pub window: Window,
    cells: Vec<u32>,
    sets: Vec<Vec<u32>>,
    /// Object names by id; id 0 is `"verge"`.
    pub names: Vec<String>,
    /// The Cartesian obstacles in world coordinates (objects, verge, window edge).
    pub cartesian: Obstacles,
    source: Source,
}

/// What a screen was projected from: the verge, if any, and the named polygons.
type Source = (Option<Vec<P2>>, Vec<(String, Vec<P2>)>);

/// The id of the verge (and of everything outside the window).
pub const VERGE: u32 = 0;

impl Screen {
    /// Project named polygons (obstacles) through `window`; outside the window is obstacle.
    pub fn from_polygons(objects: &[(String, Vec<P2>)], window: Window) -> Result<Screen> {
        Screen::build(None, objects, window)
    }
    /// Project a world: its verge (outside it, or on its boundary, is verge) and objects.
    pub fn from_world(verge: &[P2], objects: &[(String, Vec<P2>)], window: Window) -> Result<Screen> {
        Screen::build(Some(verge), objects, window)
    }

    fn build(verge: Option<&[P2]>, objects: &[(String, Vec<P2>)], window: Window) -> Result<Screen> {
        if let Some(f) = window.fault() {
            return fault(f);
        }
        let mut names = vec!["verge".to_string()];
        for (k, (name, poly)) in objects.iter().enumerate() {
            if name.is_empty() {
                return fault(format!("object {k}: name is empty"));
            }
            if names.contains(name) {
                return fault(format!("object {name:?}: the name is used twice (or is the reserved \"verge\")"));
            }
            if let Some(f) = simple_polygon_fault(poly) {
                return fault(format!("object {name:?}: polygon {f}"));
            }
            names.push(name.clone());
        }
        if let Some(v) = verge {
            if let Some(f) = simple_polygon_fault(v) {
                return fault(format!("verge: polygon {f}"));
            }
        }
        let (w, h) = (window.cols, window.rows);
        let source = (verge.map(|v| v.to_vec()), objects.to_vec());
        let mut scr = Screen { window, cells: vec![0; w * h], sets: vec![vec![]], names, cartesian: Obstacles::default(), source };
        let mut cache: HashMap<(u32, u32), u32> = HashMap::default();
        let mut mark = |scr: &mut Screen, ring_sets: &[&[P2]], id: u32| {
            let (cells, sets) = (&mut scr.cells, &mut scr.sets);
            digitize(ring_sets, w, h, |i, j| {
                let c = &mut cells[j * w + i];
                *c = *cache.entry((*c, id)).or_insert_with(|| {
                    let mut s = sets[*c as usize].clone();
                    if !s.contains(&id) {
                        s.push(id);
                        s.sort_unstable();
                    }
                    if let Some(k) = sets.iter().position(|t| *t == s) {
                        return k as u32;
                    }
                    sets.push(s);
                    (sets.len() - 1) as u32
                });
            });
        };
        let frame = [P2::new(-2.0, -2.0), P2::new(w as f64 + 2.0, -2.0), P2::new(w as f64 + 2.0, h as f64 + 2.0), P2::new(-2.0, h as f64 + 2.0)];
        let mut rings = vec![Ring::new(window.corners().to_vec(), true, VERGE)];
        if let Some(v) = verge {
            let vs: Vec<P2> = v.iter().map(|&p| window.to_screen(p)).collect();
            mark(&mut scr, &[&frame[..], &vs[..]], VERGE);
            rings.push(Ring::new(ccw(v), true, VERGE));
        }
        for (k, (_, poly)) in objects.iter().enumerate() {
            let ps: Vec<P2> = poly.iter().map(|&p| window.to_screen(p)).collect();
            mark(&mut scr, &[&ps[..]], k as u32 + 1);
            rings.push(Ring::new(ccw(poly), false, k as u32 + 1));
        }
        scr.cartesian = Obstacles::new(rings);
        Ok(scr)
    }

    /// The same world projected through another window (the focus method of IV.4.5: a
    /// small window over a passage at a finer resolution).
    pub fn reproject(&self, window: Window) -> Result<Screen> {
        Screen::build(self.source.0.as_deref(), &self.source.1, window)
    }
    /// Columns.
    pub fn width(&self) -> usize {
        self.window.cols
    }
    /// Rows.
    pub fn height(&self) -> usize {
        self.window.rows
    }
    /// Index of cell `(i, j)` in the row-major arrays.
    pub fn index(&self, i: usize, j: usize) -> usize {
        j * self.window.cols + i
    }
    /// Column and row of cell `idx` (`idx = j * width + i`), by 32-bit divisions: a screen
    /// has at most [`MAX_CELLS`] cells, and the per-cell steps of planning divide often.
    ///
    /// ```
    /// use utak_shape::screen::{Screen, Window};
    /// let scr = Screen::from_polygons(&[], Window::bounds(0.0, 0.0, 7.0, 3.0, 1.0)).unwrap();
    /// assert_eq!(scr.coords(scr.index(5, 2)), (5, 2));
    /// ```
    #[inline]
    pub fn coords(&self, idx: usize) -> (usize, usize) {
        let (c, w) = (idx as u32, self.width() as u32);
        debug_assert!(idx < 1 << 32 && w > 0);
        ((c % w) as usize, (c / w) as usize)
    }
    /// Whether a cell carries no object.
    pub fn is_free(&self, idx: usize) -> bool {
        self.cells[idx] == 0
    }
    /// Whether cell `(i, j)` (possibly off the screen) is free.
    pub fn free_at(&self, i: i64, j: i64) -> bool {
        i >= 0 && j >= 0 && (i as usize) < self.width() && (j as usize) < self.height() && self.is_free(self.index(i as usize, j as usize))
    }
    /// The ids of the objects on a cell, ascending (empty when free).
    pub fn labels(&self, idx: usize) -> &[u32] {
        &self.sets[self.cells[idx] as usize]
    }
    /// The ids on cell `(i, j)`; off the screen that is the verge.
    pub fn labels_at(&self, i: i64, j: i64) -> &[u32] {
        const V: [u32; 1] = [VERGE];
        if i < 0 || j < 0 || i as usize >= self.width() || j as usize >= self.height() {
            return &V;
        }
        self.labels(self.index(i as usize, j as usize))
    }
    /// The names of the objects on cell `(i, j)`.
    pub fn names_at(&self, i: usize, j: usize) -> Vec<&str> {
        self.labels(self.index(i, j)).iter().map(|&k| self.names[k as usize].as_str()).collect()
    }
    /// The label-set index of every cell (0 = free) and the sets themselves.
    pub fn label_sets(&self) -> (&[u32], &[Vec<u32>]) {
        (&self.cells, &self.sets)
    }
    /// Obstacle mask, row-major.
    pub fn blocked(&self) -> Vec<bool> {
        self.cells.iter().map(|&c| c != 0).collect()
    }
    /// World position of a cell's centre.
    pub fn centre(&self, i: i64, j: i64) -> P2 {
        self.centre_fn()(i, j)
    }
    /// [`Screen::centre`] for many cells (the window's axes computed once).
    pub fn centre_fn(&self) -> impl Fn(i64, i64) -> P2 + Copy {
        let to_world = self.window.to_world_fn();
        move |i, j| to_world(P2::new(i as f64 + 0.5, j as f64 + 0.5))
    }
    /// The cell containing a world point (half-open cells), if it is on the screen.
    pub fn cell_of(&self, p: P2) -> Option<(usize, usize)> {
        let s = self.window.to_screen(p);
        let (i, j) = (s.x.floor(), s.y.floor());
        if !s.is_finite() || i < 0.0 || j < 0.0 || i >= self.width() as f64 || j >= self.height() as f64 {
            return None;
        }
        Some((i as usize, j as usize))
    }
}
