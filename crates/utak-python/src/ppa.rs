//! Bindings for the controller's cell loops (`utak-ppa`): `utak._core.PerceiverCore`, used by
//! `utak.ppa.WorldModel`. Everything it takes is what a body gives.
use numpy::{PyArray2, PyArray3, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use utak_ppa::perceiver::{Method, Perceiver};
use utak_ppa::regions::find_regions;
use utak_ppa::rooms::{rooms, visible_from};

type Rect = (i32, i32, i32, i32);
/// (x1, y1, x2, y2, dirn, len, exterior, [(g_full, n_full, g_free, n_free, count)])
type Seg = (
    i32,
    i32,
    i32,
    i32,
    char,
    u32,
    bool,
    Vec<(u8, u8, u8, u8, u32)>,
);
/// (turtle_turns, max_resegs, segments)
type Bord = (i32, u32, Vec<Seg>);
/// (id, full, squares, rect, touches_unseen, borders)
type Reg = (u32, bool, u32, Rect, bool, Vec<Bord>);
/// (square, candidates, ambiguous, predicted, differences, changed, contradictions)
type Answer = (
    (i32, i32),
    u32,
    bool,
    Vec<u8>,
    Vec<usize>,
    Vec<(i32, i32)>,
    u32,
);

/// The evidence, belief and whereabouts of one world model (see `utak.ppa.WorldModel`).
#[pyclass(name = "PerceiverCore", module = "utak._core")]
#[derive(Clone)]
pub struct PyPerceiver {
    inner: Perceiver,
}

fn check_rect(r: Rect) -> PyResult<Rect> {
    let (a, b, c, d) = r;
    if c < a || d < b || (c - a) as i64 * (d - b) as i64 > 1 << 24 {
        return Err(PyValueError::new_err(format!(
            "rect {r:?}: not a rectangle of at most 2^24 squares"
        )));
    }
    Ok(r)
}

#[pymethods]
impl PyPerceiver {
    #[new]
    #[pyo3(signature = (method = "segments", noise = (0.0, 0.0)))]
    fn new(method: &str, noise: (f64, f64)) -> PyResult<Self> {
        let m = match method {
            "segments" => Method::Segments,
            "labelling" => Method::Labelling,
            other => {
                return Err(PyValueError::new_err(format!(
                    "method {other:?}: expected 'segments' or 'labelling'"
                )))
            }
        };
        if !(noise.0.is_finite() && noise.1.is_finite() && noise.0 >= 0.0 && noise.1 >= 0.0) {
            return Err(PyValueError::new_err(format!(
                "noise {noise:?}: amounts must be finite and >= 0"
            )));
        }
        Ok(PyPerceiver {
            inner: Perceiver::new(m, noise),
        })
    }

    /// One perceive step; raises ValueError naming the fault (and changes nothing).
    #[pyo3(signature = (levels, fields, tactile = None))]
    fn perceive(
        &mut self,
        levels: Vec<u8>,
        fields: Vec<[i64; 3]>,
        tactile: Option<Vec<bool>>,
    ) -> PyResult<Answer> {
        let touch = match tactile {
            None => None,
            Some(t) => Some(<[bool; 8]>::try_from(t.as_slice()).map_err(|_| {
                PyValueError::new_err(format!("tactile: {} answers, expected 8", t.len()))
            })?),
        };
        let r = self
            .inner
            .perceive(&levels, &fields, touch)
            .map_err(PyValueError::new_err)?;
        Ok((
            r.square,
            r.candidates,
            r.ambiguous,
            r.predicted,
            r.differences,
            r.changed,
            r.contradictions,
        ))
    }

    /// Utak moved by `distance` in `direction` (radians clockwise from north).
    fn moved(&mut self, distance: f64, direction: f64) {
        self.inner.moved(distance, direction);
    }

    /// A slide in `direction` halted on contact: the next impression pins Utak to the face.
    fn halt(&mut self, direction: f64) {
        self.inner.halt(direction);
    }

    /// Forget what was seen of these squares (something there moved).
    fn withdraw(&mut self, squares: Vec<(i32, i32)>) {
        self.inner.withdraw(&squares);
    }

    /// The graylevels the model predicts at `square` for `fields`.
    fn predict(&self, square: (i32, i32), fields: Vec<[i64; 3]>) -> Vec<u8> {
        let fs: Vec<utak_ppa::fields::Field> = fields
            .iter()
            .map(|f| utak_ppa::fields::Field {
                dx: f[0] as i32,
                dy: f[1] as i32,
                size: f[2].clamp(1, 64) as u32,
            })
            .collect();
        self.inner.predict(square, &fs)
    }

    #[getter]
    fn floor(&self) -> Rect {
        self.inner.floor
    }

    #[setter]
    fn set_floor(&mut self, r: Rect) -> PyResult<()> {
        self.inner.floor = check_rect(r)?;
        Ok(())
    }

    #[getter]
    fn square(&self) -> (i32, i32) {
        self.inner.square
    }

    #[getter]
    fn whereabouts(&self) -> (f64, f64, f64, f64) {
        let w = self.inner.whereabouts;
        (w.xlo, w.xhi, w.ylo, w.yhi)
    }

    #[getter]
    fn rivals(&self) -> usize {
        self.inner.rivals.len()
    }

    #[getter]
    fn stamp(&self) -> u32 {
        self.inner.stamp
    }

    #[getter]
    fn retired(&self) -> u32 {
        self.inner.evidence.retired
    }

    /// The rectangle of the squares seen so far, or None.
    fn seen_rect(&self) -> Option<Rect> {
        self.inner.cells.seen_rect()
    }

    /// `(belief, confidence, seen, evidence)` over `rect`, each `[j, i]` from its south-west
    /// corner: bool, float32, bool and `(h, w, 2)` uint8 (graylevel, field side).
    #[allow(clippy::type_complexity)]
    fn grids<'py>(
        &self,
        py: Python<'py>,
        rect: Rect,
    ) -> PyResult<(
        Bound<'py, PyArray2<bool>>,
        Bound<'py, PyArray2<f32>>,
        Bound<'py, PyArray2<bool>>,
        Bound<'py, PyArray3<u8>>,
    )> {
        let r = check_rect(rect)?;
        let (w, h) = ((r.2 - r.0) as usize, (r.3 - r.1) as usize);
        let belief = self.inner.occupancy(r);
        let conf = self.inner.confidence(r);
        let c = &self.inner.cells;
        let mut seen = Vec::with_capacity(w * h);
        let mut ev = Vec::with_capacity(w * h * 2);
        for j in r.1..r.3 {
            for i in r.0..r.2 {
                let (s, e) = c
                    .index(i, j)
                    .map(|k| (c.seen[k], c.evidence[k]))
                    .unwrap_or((false, (0, 0)));
                seen.push(s);
                ev.extend([e.0, e.1]);
            }
        }
        let shape2 = |v: Vec<bool>| {
            PyArray2::from_vec2(
                py,
                &v.chunks(w.max(1)).map(|x| x.to_vec()).collect::<Vec<_>>(),
            )
        };
        let b = if w * h == 0 {
            PyArray2::zeros(py, [h, w], false)
        } else {
            shape2(belief)?
        };
        let s = if w * h == 0 {
            PyArray2::zeros(py, [h, w], false)
        } else {
            shape2(seen)?
        };
        let cf = PyArray2::<f32>::zeros(py, [h, w], false);
        unsafe { cf.as_slice_mut()?.copy_from_slice(&conf) };
        let e = PyArray3::<u8>::zeros(py, [h, w, 2], false);
        unsafe { e.as_slice_mut()?.copy_from_slice(&ev) };
        Ok((b, cf, s, e))
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }
}

/// Edge and region finding (IV.4.2.1): `class` is `(h, w)` uint8 (0 free, 1 occupied,
/// 2 unseen), `evidence` `(h, w, 2)` uint8; `origin` the frame offset of `[0, 0]`. Returns
/// `(labels, regions)`, labels -1 on unseen squares, lattice points in the frame.
#[pyfunction]
fn find_regions_core<'py>(
    py: Python<'py>,
    class: numpy::PyReadonlyArray2<'py, u8>,
    evidence: numpy::PyReadonlyArray3<'py, u8>,
    origin: (i32, i32),
) -> PyResult<(Bound<'py, PyArray2<i64>>, Vec<Reg>)> {
    let (h, w) = (class.shape()[0], class.shape()[1]);
    crate::budget::check_cells("the region finder's grid", w as f64 * h as f64, crate::budget::GRID_PER_CELL)?;
    if evidence.shape() != [h, w, 2] {
        return Err(PyValueError::new_err(format!(
            "evidence has shape {:?}, expected ({h}, {w}, 2)",
            evidence.shape()
        )));
    }
    let cls: Vec<u8> = class.as_array().iter().copied().collect();
    let e = evidence.as_array();
    let ev: Vec<(u8, u8)> = (0..h)
        .flat_map(|j| (0..w).map(move |i| (j, i)))
        .map(|(j, i)| (e[[j, i, 0]], e[[j, i, 1]]))
        .collect();
    let found = find_regions(w, h, &cls, &ev).map_err(PyValueError::new_err)?;
    let labels = PyArray2::<i64>::zeros(py, [h, w], false);
    unsafe {
        for (o, &l) in labels.as_slice_mut()?.iter_mut().zip(&found.labels) {
            *o = if l == u32::MAX { -1 } else { l as i64 };
        }
    }
    let (ox, oy) = origin;
    let regs = found
        .regions
        .iter()
        .map(|g| {
            let borders = g
                .borders
                .iter()
                .map(|b| {
                    let segs = b
                        .segments
                        .iter()
                        .map(|s| {
                            let evid = s
                                .evidence
                                .iter()
                                .map(|(ch, n)| {
                                    (
                                        ch.full_side.0,
                                        ch.full_side.1,
                                        ch.free_side.0,
                                        ch.free_side.1,
                                        *n,
                                    )
                                })
                                .collect();
                            (
                                s.pt1.0 + ox,
                                s.pt1.1 + oy,
                                s.pt2.0 + ox,
                                s.pt2.1 + oy,
                                s.dirn.letter(),
                                s.len,
                                s.exterior,
                                evid,
                            )
                        })
                        .collect();
                    (b.turtle_turns, b.max_resegs, segs)
                })
                .collect();
            let (a, b2, c2, d) = g.rect;
            (
                g.id,
                g.full,
                g.squares,
                (a + ox, b2 + oy, c2 + ox, d + oy),
                g.touches_unseen,
                borders,
            )
        })
        .collect();
    Ok((labels, regs))
}

fn bool_grid(a: &numpy::PyReadonlyArray2<'_, bool>) -> PyResult<(usize, usize, Vec<bool>)> {
    let (h, w) = (a.shape()[0], a.shape()[1]);
    crate::budget::check_cells(&format!("a pass over a {w} x {h} grid"), w as f64 * h as f64, crate::budget::GRID_PER_CELL)?;
    Ok((w, h, a.as_array().iter().copied().collect()))
}

/// Room labels of an occupancy grid (`utak_ppa::rooms`): (labels (h, w) int32, count).
#[pyfunction]
#[pyo3(signature = (occupied, door_max = 8, min_core = 16))]
fn rooms_core<'py>(
    py: Python<'py>,
    occupied: numpy::PyReadonlyArray2<'py, bool>,
    door_max: u32,
    min_core: usize,
) -> PyResult<(Bound<'py, PyArray2<i32>>, usize)> {
    let (w, h, occ) = bool_grid(&occupied)?;
    let r = py.detach(|| rooms(&occ, w, h, door_max, min_core));
    let out = PyArray2::<i32>::zeros(py, [h, w], false);
    unsafe { out.as_slice_mut()?.copy_from_slice(&r.labels) };
    Ok((out, r.count))
}

/// Which squares are visible from a point (`utak_ppa::rooms::visible_from`), (h, w) bool.
#[pyfunction]
fn visible_core<'py>(
    py: Python<'py>,
    occupied: numpy::PyReadonlyArray2<'py, bool>,
    point: (f64, f64),
) -> PyResult<Bound<'py, PyArray2<bool>>> {
    if !(point.0.is_finite() && point.1.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "point {point:?}: not a finite point"
        )));
    }
    let (w, h, occ) = bool_grid(&occupied)?;
    let v = py.detach(|| visible_from(&occ, w, h, point));
    let out = PyArray2::<bool>::zeros(py, [h, w], false);
    unsafe { out.as_slice_mut()?.copy_from_slice(&v) };
    Ok(out)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyPerceiver>()?;
    m.add_function(wrap_pyfunction!(find_regions_core, m)?)?;
    m.add_function(wrap_pyfunction!(rooms_core, m)?)?;
    m.add_function(wrap_pyfunction!(visible_core, m)?)?;
    Ok(())
}
