//! Bindings for SHAPE: the screen, skeletal path-finding, the A* baseline, the exact oracle,
//! findspace, shortest distance and nearest-neighbourhood regions.
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::sync::{Arc, OnceLock};
use utak_shape::astar::{self, Heuristic};
use utak_shape::describe::Step;
use utak_shape::pathfind::{Planner, Query, Route, Tighten};
use utak_shape::screen::{Screen, Window};
use utak_shape::{findspace, shortest, visibility, voronoi, P2};

fn err<E: std::fmt::Display>(e: E) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn ring(a: &PyReadonlyArray2<'_, f64>, what: &str) -> PyResult<Vec<P2>> {
    let v = a.as_array();
    if v.ncols() != 2 {
        return Err(PyValueError::new_err(format!(
            "{what}: expected an (n, 2) array of points, got {} columns",
            v.ncols()
        )));
    }
    Ok(v.rows().into_iter().map(|r| P2::new(r[0], r[1])).collect())
}

fn points_array<'py>(py: Python<'py>, pts: &[P2]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = pts.iter().flat_map(|p| [p.x, p.y]).collect();
    PyArray1::from_vec(py, flat).reshape([pts.len(), 2])
}

fn grid<'py, T: numpy::Element>(
    py: Python<'py>,
    v: Vec<T>,
    w: usize,
    h: usize,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    PyArray1::from_vec(py, v).reshape([h, w])
}

/// A screen (IV.4.5) with its path-finding planner, built on first use.
#[pyclass(name = "ShapeScreen", module = "utak._core", frozen)]
pub struct PyScreen {
    screen: Arc<Screen>,
    planner: OnceLock<Result<Planner, String>>,
    /// The obstacle mask A* searches, made on its first search (not on every one).
    blocked: OnceLock<Vec<bool>>,
    refine: usize,
}

impl PyScreen {
    fn planner(&self, py: Python<'_>) -> PyResult<&Planner> {
        let p = self.planner.get_or_init(|| {
            // Built holding the GIL: a second thread waiting on the OnceLock must not hold it
            // while this one waits to take it back.
            let _ = py;
            let scr = self.screen.clone();
            let p = Planner::new(scr).map_err(|e| e.to_string());
            p.map(|p| {
                if self.refine > 0 {
                    p.with_passages(self.refine)
                } else {
                    p
                }
            })
        });
        p.as_ref().map_err(|e| PyValueError::new_err(e.clone()))
    }
}

/// One route. Its description is made on first use (a third of a query's time, which a
/// caller that only follows the path need not pay), by the screen's planner, kept alive here.
#[pyclass(name = "ShapeRoute", module = "utak._core", frozen)]
pub struct PyRoute {
    inner: Route,
    screen: Py<PyScreen>,
    steps: OnceLock<Vec<Step>>,
}

impl PyRoute {
    fn steps(&self, py: Python<'_>) -> PyResult<&[Step]> {
        if let Some(s) = self.steps.get() {
            return Ok(s);
        }
        let p = self.screen.get().planner(py)?;
        let steps = py.detach(|| p.describe(&self.inner));
        Ok(self.steps.get_or_init(|| steps))
    }
}

#[pymethods]
impl PyRoute {
    /// Tightened path, (n, 2) world coordinates.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        points_array(py, &self.inner.points)
    }
    /// The rope as laid along the skeletal cells, (m, 2) world coordinates.
    #[getter]
    fn laid<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        points_array(py, &self.inner.laid)
    }
    /// Screen cells (i, j) of the route, (c, 2) int64.
    #[getter]
    fn cells<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let flat: Vec<i64> = self
            .inner
            .cells
            .iter()
            .flat_map(|&(i, j)| [i as i64, j as i64])
            .collect();
        PyArray1::from_vec(py, flat).reshape([self.inner.cells.len(), 2])
    }
    /// Tightened length.
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length
    }
    /// Length of the rope as laid.
    #[getter]
    fn skeletal_length(&self) -> f64 {
        self.inner.skeletal_length
    }
    /// Least distance from the tightened path to an obstacle.
    #[getter]
    fn clearance(&self) -> f64 {
        self.inner.clearance
    }
    /// Least quench along the route's cells (world units).
    #[getter]
    fn width(&self) -> f64 {
        self.inner.width
    }
    /// Homotopy word.
    #[getter]
    fn word(&self) -> Vec<i32> {
        self.inner.word.clone()
    }
    /// Description (figure V.12).
    #[getter]
    fn description(&self, py: Python<'_>) -> PyResult<String> {
        Ok(utak_shape::describe::text(self.steps(py)?))
    }
    /// Steps as tuples: ("move", left, right, distance) or ("turn", degrees).
    #[getter(steps)]
    fn steps_py<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.steps(py)?
            .iter()
            .map(|s| match s {
                Step::Move {
                    left,
                    right,
                    distance,
                } => ("move", left.clone(), right.clone(), *distance)
                    .into_pyobject(py)
                    .map(|t| t.into_any()),
                Step::Turn { degrees } => {
                    ("turn", *degrees).into_pyobject(py).map(|t| t.into_any())
                }
            })
            .collect()
    }
}

/// A start or goal the planners accept, as its cell: finite, in the window and outside
/// every obstacle (find_path, astar and exact_path refuse the same points alike).
fn endpoint(scr: &Screen, p: (f64, f64), what: &str) -> PyResult<(usize, usize)> {
    let q = P2::new(p.0, p.1);
    if !q.is_finite() {
        return Err(PyValueError::new_err(format!("{what} ({}, {}) must be finite numbers", p.0, p.1)));
    }
    let cell = scr
        .cell_of(q)
        .ok_or_else(|| PyValueError::new_err(format!("{what} ({}, {}) is outside the window", p.0, p.1)))?;
    if let Some(ring) = scr.cartesian.material_at(q) {
        return Err(PyValueError::new_err(format!(
            "{what} ({}, {}) lies inside {}",
            p.0, p.1, scr.names[ring.id as usize]
        )));
    }
    Ok(cell)
}

#[pymethods]
impl PyScreen {
    /// Project named polygons (and optionally a verge) through a window.
    #[new]
    #[pyo3(signature = (names, polygons, origin, width, height, rotation, resolution, verge=None, skeleton="skel3", refine=0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        names: Vec<String>,
        polygons: Vec<PyReadonlyArray2<'_, f64>>,
        origin: (f64, f64),
        width: f64,
        height: f64,
        rotation: f64,
        resolution: f64,
        verge: Option<PyReadonlyArray2<'_, f64>>,
        skeleton: &str,
        refine: usize,
    ) -> PyResult<Self> {
        if refine > 101 {
            return Err(PyValueError::new_err(format!(
                "refine={refine}: re-project at most 101 times finer"
            )));
        }
        // SKEL-3 pruned at bay 4 is the one skeleton; the name is checked so that a script
        // asking for another (the former stand-in "feature") hears of it.
        if skeleton != "skel3" {
            return Err(PyValueError::new_err(format!(
                "skeleton={skeleton:?}: the planner's skeleton is \"skel3\" (the thesis's, pruned)"
            )));
        }
        if names.len() != polygons.len() {
            return Err(PyValueError::new_err(format!(
                "{} names but {} polygons",
                names.len(),
                polygons.len()
            )));
        }
        let mut objs = Vec::with_capacity(names.len());
        for (n, p) in names.into_iter().zip(polygons.iter()) {
            let r = ring(p, &format!("object {n:?}"))?;
            objs.push((n, r));
        }
        let verge = verge.map(|v| ring(&v, "verge")).transpose()?;
        for (what, x) in [
            ("width", width),
            ("height", height),
            ("resolution", resolution),
        ] {
            if !x.is_finite() || x <= 0.0 {
                return Err(PyValueError::new_err(format!(
                    "window: {what} {x} must be a positive number"
                )));
            }
        }
        crate::budget::check_cells(
            &format!("a screen of {:.0} x {:.0} cells and its skeleton", (width * resolution).ceil(), (height * resolution).ceil()),
            (width * resolution).ceil() * (height * resolution).ceil(),
            crate::budget::SKELETON_PER_CELL,
        )?;
        let win = Window::new(
            P2::new(origin.0, origin.1),
            width,
            height,
            rotation,
            resolution,
        );
        let screen = py
            .detach(move || match verge {
                Some(v) => Screen::from_world(&v, &objs, win),
                None => Screen::from_polygons(&objs, win),
            })
            .map_err(err)?;
        Ok(PyScreen {
            screen: Arc::new(screen),
            planner: OnceLock::new(),
            blocked: OnceLock::new(),
            refine,
        })
    }
    /// (W, H) in cells.
    #[getter]
    fn size(&self) -> (usize, usize) {
        (self.screen.width(), self.screen.height())
    }
    /// (origin_x, origin_y, rotation, resolution).
    #[getter]
    fn window(&self) -> (f64, f64, f64, f64) {
        let w = &self.screen.window;
        (w.origin.x, w.origin.y, w.rotation, w.resolution)
    }
    /// Object names by id (id 0 is "verge").
    #[getter]
    fn names(&self) -> Vec<String> {
        self.screen.names.clone()
    }
    /// (H, W) int32 label-set index of every cell (0 = free) and the sets (tuples of ids).
    #[allow(clippy::type_complexity)]
    fn label_sets<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyArray2<i32>>, Vec<Vec<u32>>)> {
        let (cells, sets) = self.screen.label_sets();
        let v: Vec<i32> = cells.iter().map(|&c| c as i32).collect();
        Ok((
            grid(py, v, self.screen.width(), self.screen.height())?,
            sets.to_vec(),
        ))
    }
    /// World points to screen coordinates (cells).
    fn to_screen<'py>(
        &self,
        py: Python<'py>,
        pts: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let p = ring(&pts, "points")?;
        points_array(
            py,
            &p.iter()
                .map(|&q| self.screen.window.to_screen(q))
                .collect::<Vec<_>>(),
        )
    }
    /// Screen coordinates (cells) to world points.
    fn to_world<'py>(
        &self,
        py: Python<'py>,
        pts: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let p = ring(&pts, "points")?;
        points_array(
            py,
            &p.iter()
                .map(|&q| self.screen.window.to_world(q))
                .collect::<Vec<_>>(),
        )
    }
    /// (H, W) bool: the skeletal cells the planner searches.
    fn skeleton<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<bool>>> {
        let p = self.planner(py)?;
        let v: Vec<bool> = (0..self.screen.width() * self.screen.height())
            .map(|c| p.is_node(c))
            .collect();
        grid(py, v, self.screen.width(), self.screen.height())
    }
    /// (H, W) float64: the quench (distance to the nearest obstacle cell centre), world units.
    fn quench<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let p = self.planner(py)?;
        let cs = self.screen.window.cell_size();
        let v: Vec<f64> = p
            .features
            .sqd
            .iter()
            .map(|&d| (d as f64).sqrt() * cs)
            .collect();
        grid(py, v, self.screen.width(), self.screen.height())
    }
    /// Number of holes (obstacle components not touching the window's edge).
    #[getter]
    fn holes(&self, py: Python<'_>) -> PyResult<usize> {
        Ok(self.planner(py)?.cuts.holes.len())
    }
    /// Skeletal path-finding (V.3).
    #[pyo3(signature = (start, goal, k=1, radius=0.0, tighten="exact", candidates=0))]
    #[allow(clippy::too_many_arguments)]
    fn find_path(
        slf: &Bound<'_, Self>,
        start: (f64, f64),
        goal: (f64, f64),
        k: usize,
        radius: f64,
        tighten: &str,
        candidates: usize,
    ) -> PyResult<Vec<PyRoute>> {
        let py = slf.py();
        let t = match tighten {
            "exact" => Tighten::Exact,
            "thesis" => Tighten::Thesis,
            "none" => Tighten::None,
            other => {
                return Err(PyValueError::new_err(format!(
                    "tighten={other:?}: choose \"exact\", \"thesis\" or \"none\""
                )))
            }
        };
        let p = slf.get().planner(py)?;
        let q = Query::new(P2::new(start.0, start.1), P2::new(goal.0, goal.1))
            .k(k)
            .radius(radius)
            .tighten(t)
            .candidates(candidates)
            .describe(false);
        let routes = py.detach(|| p.find(&q)).map_err(err)?;
        Ok(routes
            .into_iter()
            .map(|inner| PyRoute {
                inner,
                screen: slf.clone().unbind(),
                steps: OnceLock::new(),
            })
            .collect())
    }
    /// Grid A* on the 8-connected network (V.1): (cells (n, 2) or None, length in world
    /// units, nodes expanded, expansion order (e, 2)).
    #[pyo3(signature = (start, goal, heuristic="octile", record=false))]
    #[allow(clippy::type_complexity)]
    fn astar<'py>(
        &self,
        py: Python<'py>,
        start: (f64, f64),
        goal: (f64, f64),
        heuristic: &str,
        record: bool,
    ) -> PyResult<(
        Option<Bound<'py, PyArray2<i64>>>,
        f64,
        usize,
        Bound<'py, PyArray2<i64>>,
    )> {
        let h = match heuristic {
            "octile" => Heuristic::Octile,
            "euclidean" => Heuristic::Euclidean,
            other => {
                return Err(PyValueError::new_err(format!(
                    "heuristic={other:?}: choose \"octile\" or \"euclidean\""
                )))
            }
        };
        let scr = &self.screen;
        let (s, g) = (endpoint(scr, start, "start")?, endpoint(scr, goal, "goal")?);
        let blocked = self.blocked.get_or_init(|| scr.blocked());
        let r = py.detach(|| astar::search(blocked, scr.width(), scr.height(), s, g, h, record));
        let to_arr = |c: &[(usize, usize)]| {
            let flat: Vec<i64> = c.iter().flat_map(|&(i, j)| [i as i64, j as i64]).collect();
            PyArray1::from_vec(py, flat).reshape([c.len(), 2])
        };
        let cells = r.cells.as_deref().map(to_arr).transpose()?;
        Ok((
            cells,
            r.length * scr.window.cell_size(),
            r.expanded,
            to_arr(&r.order)?,
        ))
    }
    /// The exact shortest path among the Cartesian obstacles (visibility graph), or None.
    fn exact_path<'py>(
        &self,
        py: Python<'py>,
        start: (f64, f64),
        goal: (f64, f64),
    ) -> PyResult<Option<(Bound<'py, PyArray2<f64>>, f64)>> {
        endpoint(&self.screen, start, "start")?;
        endpoint(&self.screen, goal, "goal")?;
        let scr = self.screen.clone();
        let r = py.detach(move || {
            visibility::shortest_path(
                &scr.cartesian,
                P2::new(start.0, start.1),
                P2::new(goal.0, goal.1),
            )
        });
        r.map(|(p, l)| Ok((points_array(py, &p)?, l))).transpose()
    }
    /// Maximal empty circles (V.4.2), largest first: (x, y, radius) each.
    fn maximal_circles(&self, py: Python<'_>) -> PyResult<Vec<(f64, f64, f64)>> {
        let p = self.planner(py)?;
        Ok(findspace::maximal_circles(&self.screen, p.skeleton())
            .into_iter()
            .map(|s| (s.centre.x, s.centre.y, s.radius))
            .collect())
    }
    /// Passages found by re-projection (IV.4.5): (object names, points (n, 2), length, clearance).
    #[allow(clippy::type_complexity)]
    fn passages<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Vec<(Vec<String>, Bound<'py, PyArray2<f64>>, f64, f64)>> {
        let p = self.planner(py)?;
        p.passages
            .iter()
            .map(|q| {
                let names = q
                    .objects
                    .iter()
                    .map(|&o| self.screen.names[o as usize].clone())
                    .collect();
                Ok((names, points_array(py, &q.points)?, q.length, q.clearance))
            })
            .collect()
    }
    /// Which skeleton the planner uses: "skel3".
    #[getter]
    fn skeleton_kind(&self) -> &'static str {
        "skel3"
    }
    /// Cartesian distance from each world point to the nearest obstacle, (n,) float64.
    fn clearance<'py>(
        &self,
        py: Python<'py>,
        pts: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = ring(&pts, "points")?;
        Ok(PyArray1::from_vec(
            py,
            p.iter()
                .map(|&q| self.screen.cartesian.distance(q))
                .collect(),
        ))
    }
}

/// Shortest line between two polygons (V.4.3): (ax, ay, bx, by, distance, digital).
#[pyfunction]
fn shape_shortest_distance(
    a: PyReadonlyArray2<'_, f64>,
    b: PyReadonlyArray2<'_, f64>,
    resolution: f64,
) -> PyResult<(f64, f64, f64, f64, f64, f64)> {
    let (a, b) = (ring(&a, "first shape")?, ring(&b, "second shape")?);
    for (what, r) in [("first shape", &a), ("second shape", &b)] {
        if let Some(f) = utak_tabletop::geom::simple_polygon_fault(r) {
            return Err(PyValueError::new_err(format!("{what}: polygon {f}")));
        }
    }
    if !resolution.is_finite() || resolution <= 0.0 {
        return Err(PyValueError::new_err(format!(
            "resolution {resolution} must be a positive number"
        )));
    }
    let (lo, hi) = a.iter().chain(b.iter()).fold(
        (P2::new(f64::INFINITY, f64::INFINITY), P2::new(f64::NEG_INFINITY, f64::NEG_INFINITY)),
        |(lo, hi), p| (P2::new(lo.x.min(p.x), lo.y.min(p.y)), P2::new(hi.x.max(p.x), hi.y.max(p.y))),
    );
    crate::budget::check_cells(
        "the shortest-distance grid",
        ((hi.x - lo.x) * resolution + 3.0) * ((hi.y - lo.y) * resolution + 3.0),
        crate::budget::GRID_PER_CELL,
    )?;
    let g = shortest::shortest_distance(&a, &b, resolution).map_err(err)?;
    Ok((g.a.x, g.a.y, g.b.x, g.b.y, g.distance, g.digital))
}

/// Nearest-neighbourhood regions (V.4.4): (owner (H, W) uint32, boundary (H, W) bool, adjacent pairs).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn shape_voronoi<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'_, f64>,
    bounds: (f64, f64, f64, f64),
    resolution: f64,
) -> PyResult<(
    Bound<'py, PyArray2<u32>>,
    Bound<'py, PyArray2<bool>>,
    Vec<(u32, u32)>,
)> {
    let p = ring(&points, "points")?;
    if !resolution.is_finite() || resolution <= 0.0 {
        return Err(PyValueError::new_err(format!(
            "resolution {resolution} must be a positive number"
        )));
    }
    let (x0, y0, x1, y1) = bounds;
    if !(x1 > x0 && y1 > y0) {
        return Err(PyValueError::new_err(format!(
            "bounds {bounds:?} must have x1 > x0 and y1 > y0"
        )));
    }
    crate::budget::check_cells(
        "the nearest-neighbourhood grid",
        ((x1 - x0) * resolution).ceil() * ((y1 - y0) * resolution).ceil(),
        crate::budget::GRID_PER_CELL,
    )?;
    let r = py
        .detach(|| voronoi::regions(&p, Window::bounds(x0, y0, x1, y1, resolution)))
        .map_err(err)?;
    Ok((
        grid(py, r.owner, r.w, r.h)?,
        grid(py, r.boundary, r.w, r.h)?,
        r.adjacent,
    ))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyScreen>()?;
    m.add_class::<PyRoute>()?;
    m.add_function(wrap_pyfunction!(shape_shortest_distance, m)?)?;
    m.add_function(wrap_pyfunction!(shape_voronoi, m)?)?;
    Ok(())
}
