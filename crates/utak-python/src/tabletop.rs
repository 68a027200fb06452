//! Bindings for TABLETOP: the simulator state and its five actions.
use numpy::{PyArray2, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use utak_tabletop::geom::P2;
use utak_tabletop::world::{ObjectSpec, WorldError, WorldSpec};
use utak_tabletop::{ActionResult, Config, Grasp, Mode, Tabletop};

/// A direction: radians clockwise from north, or a compass word.
#[derive(FromPyObject)]
pub(crate) enum Dir {
    Radians(f64),
    Word(String),
}

/// Radians for a compass word `N NE E SE S SW W NW` (any case).
pub(crate) fn compass(word: &str) -> Option<f64> {
    const WORDS: [&str; 8] = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"];
    let up = word.trim().to_ascii_uppercase();
    WORDS
        .iter()
        .position(|w| *w == up)
        .map(|k| k as f64 * std::f64::consts::FRAC_PI_4)
}

impl Dir {
    pub(crate) fn radians(&self, action: &str) -> PyResult<f64> {
        match self {
            Dir::Radians(r) => Ok(*r),
            Dir::Word(w) => compass(w).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "{action}: direction {w:?} is not a compass word (N NE E SE S SW W NW) or a number of radians"
                ))
            }),
        }
    }
}

/// The answer to an action (Utak's proprioception).
#[pyclass(name = "ActionResult", module = "utak._core", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyActionResult {
    inner: ActionResult,
    object: Option<String>,
}

#[pymethods]
impl PyActionResult {
    /// `"slide"`, `"hold"`, `"letgo"`, `"pushto"` or `"turn"`.
    #[getter]
    fn action(&self) -> &'static str {
        use utak_tabletop::Action::*;
        match self.inner.action {
            Slide => "slide",
            Hold => "hold",
            Letgo => "letgo",
            Pushto => "pushto",
            Turn => "turn",
        }
    }
    /// Intended distance or angle.
    #[getter]
    fn intended(&self) -> f64 {
        self.inner.intended
    }
    /// Achieved distance or angle.
    #[getter]
    fn achieved(&self) -> f64 {
        self.inner.achieved
    }
    /// Direction of a slide or pushto; Utak's new heading after a turn; the bearing of the
    /// grasped square after a hold.
    #[getter]
    fn direction(&self) -> f64 {
        self.inner.direction
    }
    /// `"OK"`, `"HIT!"` or `"NIL"`.
    #[getter]
    fn response(&self) -> &'static str {
        self.inner.response.as_str()
    }
    /// Name of the object grasped, pushed or turned, if any.
    #[getter]
    fn object(&self) -> Option<String> {
        self.object.clone()
    }
    fn __repr__(&self) -> String {
        format!(
            "ActionResult({}, intended={}, achieved={}, response={:?})",
            self.action(),
            self.inner.intended,
            self.inner.achieved,
            self.response()
        )
    }
}

/// The simulated world: TABLE, objects and Utak (wrapped by `utak.Tabletop`).
#[pyclass(name = "Tabletop", module = "utak._core", subclass)]
#[derive(Clone)]
pub struct PyTabletop {
    pub(crate) inner: Tabletop,
}

fn points(v: Vec<(f64, f64)>) -> Vec<P2> {
    v.into_iter().map(|(x, y)| P2::new(x, y)).collect()
}

type ObjectTuple = (String, String, bool, Vec<(f64, f64)>);

/// A world from the plain fields the Python layer passes; a colour that is not one letter is
/// refused here (the core checks the rest).
fn world_spec(
    size: (usize, usize),
    verge: Vec<(f64, f64)>,
    objects: Vec<ObjectTuple>,
    utak: (f64, f64),
    heading: f64,
) -> Result<WorldSpec, WorldError> {
    let mut objs = Vec::with_capacity(objects.len());
    for (name, colour, movable, polygon) in objects {
        let mut cs = colour.chars();
        let c = match (cs.next(), cs.next()) {
            (Some(c), None) => c,
            _ => {
                return Err(WorldError {
                    object: Some(name),
                    field: "colour".into(),
                    message: format!("{colour:?} must be one letter A-Z other than B"),
                })
            }
        };
        objs.push(ObjectSpec {
            name,
            colour: c,
            movable,
            polygon: points(polygon),
        });
    }
    Ok(WorldSpec {
        width: size.0,
        height: size.1,
        verge: points(verge),
        objects: objs,
        utak: P2::new(utak.0, utak.1),
        heading,
    })
}

impl PyTabletop {
    fn result(&self, r: ActionResult) -> PyActionResult {
        PyActionResult {
            object: r.object.map(|k| self.inner.bodies()[k].name.clone()),
            inner: r,
        }
    }
}

fn err<E: std::fmt::Display>(e: E) -> PyErr {
    PyValueError::new_err(e.to_string())
}

#[pymethods]
impl PyTabletop {
    /// Build from plain fields (use `utak.Tabletop(world)`).
    #[new]
    #[pyo3(signature = (size, verge, objects, utak, heading, mode="digital", epsilon=0.01, min_gap=0.02, strict_grasp=false, focus_levels=7))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        size: (usize, usize),
        verge: Vec<(f64, f64)>,
        objects: Vec<ObjectTuple>,
        utak: (f64, f64),
        heading: f64,
        mode: &str,
        epsilon: f64,
        min_gap: f64,
        strict_grasp: bool,
        focus_levels: u32,
    ) -> PyResult<Self> {
        let mode = Mode::parse(mode).ok_or_else(|| {
            PyValueError::new_err(format!(
                "mode {mode:?} is not one of 'digital', 'thesis1979', 'exact', 'focus'"
            ))
        })?;
        tabletop_budget(size)?;
        let spec = world_spec(size, verge, objects, utak, heading)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let cfg = Config {
            mode,
            epsilon,
            min_gap,
            strict_grasp,
            focus_levels,
        };
        Tabletop::new(&spec, cfg)
            .map(|inner| PyTabletop { inner })
            .map_err(|e| match (&e.object, e.field.as_str()) {
                // The options are the Tabletop's arguments, not fields of the world.
                (None, f @ ("epsilon" | "min_gap" | "focus_levels")) => {
                    PyValueError::new_err(format!("Tabletop argument {f}: {}", e.message))
                }
                _ => err(e),
            })
    }

    /// Slide free Utak `distance` along `direction` (radians clockwise from north or a compass
    /// word); negative distance moves backwards.
    fn slide(&mut self, distance: f64, direction: Dir) -> PyResult<PyActionResult> {
        let d = direction.radians("slide")?;
        let r = self.inner.slide(distance, d).map_err(err)?;
        Ok(self.result(r))
    }

    /// Grasp an adjacent movable object; `which` is a direction (compass word or radians) or a
    /// colour letter.
    #[pyo3(signature = (which=None))]
    fn hold(&mut self, which: Option<Dir>) -> PyResult<PyActionResult> {
        let g = match which {
            None => Grasp::Any,
            Some(Dir::Radians(r)) => Grasp::Direction(r),
            Some(Dir::Word(w)) => match compass(&w) {
                Some(r) => Grasp::Direction(r),
                None if w.len() == 1 && w.as_bytes()[0].is_ascii_uppercase() => {
                    Grasp::Colour(w.as_bytes()[0])
                }
                None => {
                    return Err(PyValueError::new_err(format!(
                        "hold: {w:?} is neither a compass word nor a colour letter A-Z"
                    )))
                }
            },
        };
        let r = self.inner.hold(g).map_err(err)?;
        Ok(self.result(r))
    }

    /// Release the held object.
    fn letgo(&mut self) -> PyActionResult {
        let r = self.inner.letgo();
        self.result(r)
    }

    /// Translate the sum object (Utak and what he holds).
    fn pushto(&mut self, distance: f64, direction: Dir) -> PyResult<PyActionResult> {
        let d = direction.radians("pushto")?;
        let r = self.inner.pushto(distance, d).map_err(err)?;
        Ok(self.result(r))
    }

    /// Rotate the sum object about Utak by `radians` (positive clockwise).
    fn turn(&mut self, radians: f64) -> PyResult<PyActionResult> {
        let r = self.inner.turn(radians).map_err(err)?;
        Ok(self.result(r))
    }

    /// Rotate the sum object by `degrees` (positive clockwise).
    fn turnd(&mut self, degrees: f64) -> PyResult<PyActionResult> {
        self.turn(degrees.to_radians())
    }

    /// The TABLE as uint8 codes, shape (H, W): `table[j, i]` is square (i, j); the colour
    /// letter, `ord('.')` empty, `ord('B')` verge, `ord('*')` Utak.
    #[getter]
    fn table<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<u8>> {
        let (w, h) = (self.inner.width(), self.inner.height());
        let arr = PyArray2::<u8>::zeros(py, [h, w], false);
        {
            let mut rw = arr.readwrite();
            self.inner
                .fill_table(rw.as_slice_mut().expect("fresh array is contiguous"));
        }
        arr
    }

    /// (W, H).
    #[getter]
    fn size(&self) -> (usize, usize) {
        (self.inner.width(), self.inner.height())
    }
    /// Utak's position (x, y).
    #[getter]
    fn position(&self) -> (f64, f64) {
        let p = self.inner.utak();
        (p.x, p.y)
    }
    /// Utak's heading, radians clockwise from north.
    #[getter]
    fn heading(&self) -> f64 {
        self.inner.heading()
    }
    /// Name of the held object, or None.
    #[getter]
    fn holding(&self) -> Option<String> {
        self.inner
            .holding()
            .map(|k| self.inner.bodies()[k].name.clone())
    }
    /// Collision mode.
    #[getter]
    fn mode(&self) -> &'static str {
        self.inner.config().mode.name()
    }
    /// Back-off distance of halted motions.
    #[getter]
    fn epsilon(&self) -> f64 {
        self.inner.config().epsilon
    }
    /// The OVERLAY colour under Utak ('.' unless his square is inside an object's).
    #[getter]
    fn overlay(&self) -> String {
        (self.inner.overlay() as char).to_string()
    }
    /// Utak's square (i, j).
    #[getter]
    fn utak_square(&self) -> (i64, i64) {
        self.inner.utak_square()
    }

    /// Names of the objects, in world order.
    fn object_names(&self) -> Vec<String> {
        self.inner.bodies().iter().map(|b| b.name.clone()).collect()
    }

    /// (name, colour, movable) of object `k`.
    fn object_info(&self, k: usize) -> PyResult<(String, String, bool)> {
        let b = self
            .inner
            .bodies()
            .get(k)
            .ok_or_else(|| PyValueError::new_err(format!("no object #{k}")))?;
        Ok((b.name.clone(), (b.colour as char).to_string(), b.movable))
    }

    /// Current polygon of object `k` as float64 (n, 2).
    fn object_polygon<'py>(
        &self,
        py: Python<'py>,
        k: usize,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let b = self
            .inner
            .bodies()
            .get(k)
            .ok_or_else(|| PyValueError::new_err(format!("no object #{k}")))?;
        let rows: Vec<Vec<f64>> = b.current().iter().map(|p| vec![p.x, p.y]).collect();
        PyArray2::from_vec2(py, &rows).map_err(err)
    }

    /// Base polygon of object `k` (counter-clockwise) as float64 (n, 2).
    fn object_base<'py>(&self, py: Python<'py>, k: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let b = self
            .inner
            .bodies()
            .get(k)
            .ok_or_else(|| PyValueError::new_err(format!("no object #{k}")))?;
        let rows: Vec<Vec<f64>> = b.base().iter().map(|p| vec![p.x, p.y]).collect();
        PyArray2::from_vec2(py, &rows).map_err(err)
    }

    /// Total rotation of object `k` from its base (radians clockwise).
    fn object_theta(&self, k: usize) -> PyResult<f64> {
        let b = self
            .inner
            .bodies()
            .get(k)
            .ok_or_else(|| PyValueError::new_err(format!("no object #{k}")))?;
        Ok(b.theta())
    }

    /// Squares (i, j) of object `k`'s digital representation.
    fn object_squares(&self, k: usize) -> PyResult<Vec<(usize, usize)>> {
        let b = self
            .inner
            .bodies()
            .get(k)
            .ok_or_else(|| PyValueError::new_err(format!("no object #{k}")))?;
        Ok(b.squares(self.inner.width()))
    }

    /// The verge polygon (counter-clockwise) as a list of (x, y).
    fn verge(&self) -> Vec<(f64, f64)> {
        self.inner.verge().iter().map(|p| (p.x, p.y)).collect()
    }

    /// The TABLE as text, north up.
    fn render_ascii(&self) -> String {
        self.inner.render_ascii()
    }

    /// A 64-bit fingerprint of the whole state (bit-exact).
    fn fingerprint(&self) -> u64 {
        self.inner.fingerprint()
    }

    /// Raise ValueError (naming the object or Utak and the field) unless the state is one
    /// TABLETOP can be in: finite poses and positions, every object's vertices on the TABLE,
    /// the TABLE showing the objects' digital representations, no overlap (digital
    /// representations in the digital modes, the overlay aside; Cartesian interiors in the
    /// Cartesian ones), no movable object on the verge, Utak free, only a movable object held.
    fn check_invariants(&self) -> PyResult<()> {
        self.inner.check_invariants().map_err(PyValueError::new_err)
    }

    /// The focus method's contact distance for Utak sliding from where he is (None: none
    /// within `distance`).
    fn focus_contact(&self, distance: f64, direction: Dir) -> PyResult<Option<f64>> {
        let d = direction.radians("focus_contact")?;
        if !distance.is_finite() {
            return Err(PyValueError::new_err(
                "focus_contact: distance must be finite",
            ));
        }
        let u = utak_tabletop::geom::direction(d) * distance.signum();
        Ok(self
            .inner
            .focus_contact(self.inner.utak(), u, distance.abs(), self.inner.holding()))
    }

    /// The movable state `(position, heading, holding index, [(theta, dx, dy), ...])`.
    #[allow(clippy::type_complexity)]
    fn poses(&self) -> ((f64, f64), f64, Option<usize>, Vec<(f64, f64, f64)>) {
        let (p, h, k, poses) = self.inner.poses();
        (
            (p.x, p.y),
            h,
            k,
            poses.into_iter().map(|(t, o)| (t, o.x, o.y)).collect(),
        )
    }

    /// Restore a state saved by `poses()`; refused (ValueError naming the object or Utak and
    /// the field at fault, nothing changed) unless it is a state of this world by the rules a
    /// world is loaded by, in the mode in force: finite numbers, movable objects on the TABLE
    /// and off the verge, no overlap, Utak free, only a movable object held, fixed objects
    /// where they are.
    fn restore(
        &mut self,
        position: (f64, f64),
        heading: f64,
        holding: Option<i64>,
        poses: Vec<(f64, f64, f64)>,
    ) -> PyResult<()> {
        let n = self.inner.bodies().len();
        let holding = match holding {
            Some(k) if k < 0 || k as u64 >= n as u64 => {
                return Err(PyValueError::new_err(format!(
                    "restore: field holding: {k} names no object (there are {n})"
                )))
            }
            k => k.map(|k| k as usize),
        };
        let poses: Vec<(f64, P2)> = poses
            .into_iter()
            .map(|(t, x, y)| (t, P2::new(x, y)))
            .collect();
        self.inner
            .restore(P2::new(position.0, position.1), heading, holding, &poses)
            .map_err(|e| PyValueError::new_err(format!("restore: {e}")))
    }

    /// An independent copy of the whole state.
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }
}

/// A TABLE of `size` squares, checked against the memory budget.
fn tabletop_budget(size: (usize, usize)) -> PyResult<()> {
    crate::budget::check(&table_what(size), table_bytes(size))
}

fn table_what(size: (usize, usize)) -> String {
    format!("a TABLE of {} x {} squares", size.0, size.1)
}

fn table_bytes(size: (usize, usize)) -> f64 {
    size.0 as f64 * size.1 as f64 * crate::budget::TABLETOP_PER_SQUARE
}

/// Check a world without building it: None when valid, else (object, field, message).
#[pyfunction]
fn validate_world(
    size: (usize, usize),
    verge: Vec<(f64, f64)>,
    objects: Vec<ObjectTuple>,
    utak: (f64, f64),
    heading: f64,
) -> Option<(Option<String>, String, String)> {
    if let Some(m) = crate::budget::refusal(&table_what(size), table_bytes(size)) {
        return Some((None, "size".into(), m));
    }
    let spec = match world_spec(size, verge, objects, utak, heading) {
        Ok(spec) => spec,
        Err(e) => return Some((e.object, e.field, e.message)),
    };
    Tabletop::new(&spec, Config::default())
        .err()
        .map(|e| (e.object, e.field, e.message))
}

/// A seeded cluttered room (`size` x `size`, `count` rectangles and L-shapes) as a
/// `utak-world/1` dict, for benchmarks and stress tests.
#[pyfunction]
fn scene_cluttered<'py>(
    py: Python<'py>,
    size: usize,
    count: usize,
    seed: u64,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    if !(16..=16384).contains(&size) {
        return Err(PyValueError::new_err(format!(
            "scene_cluttered: size {size} must be in 16..=16384"
        )));
    }
    let w = utak_tabletop::scenes::cluttered(size, count, seed);
    let d = pyo3::types::PyDict::new(py);
    let pts = |v: &[P2]| v.iter().map(|p| vec![p.x, p.y]).collect::<Vec<_>>();
    d.set_item("format", "utak-world/1")?;
    d.set_item(
        "name",
        format!("cluttered {size} x {size}, {count} objects, seed {seed}"),
    )?;
    d.set_item("size", vec![w.width, w.height])?;
    d.set_item("verge", pts(&w.verge))?;
    let objs = pyo3::types::PyList::empty(py);
    for o in &w.objects {
        let od = pyo3::types::PyDict::new(py);
        od.set_item("name", &o.name)?;
        od.set_item("colour", o.colour.to_string())?;
        od.set_item("movable", o.movable)?;
        od.set_item("polygon", pts(&o.polygon))?;
        objs.append(od)?;
    }
    d.set_item("objects", objs)?;
    let u = pyo3::types::PyDict::new(py);
    u.set_item("position", vec![w.utak.x, w.utak.y])?;
    u.set_item("heading", w.heading)?;
    d.set_item("utak", u)?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(scene_cluttered, m)?)?;
    m.add_function(wrap_pyfunction!(validate_world, m)?)?;
    m.add_class::<PyTabletop>()?;
    m.add_class::<PyActionResult>()?;
    Ok(())
}
