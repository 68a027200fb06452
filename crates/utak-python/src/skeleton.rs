//! Bindings for the skeleton (V.2, V.3): `utak._core.skeleton_compute` and the
//! `SkeletonCore` it returns. The public Python front is `utak.skel`.
use std::sync::Arc;

use numpy::{
    PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use utak_skeleton::grid::{Connectivity, Grid};
use utak_skeleton::{Algorithm, Options, Skeleton};

/// A computed skeleton (immutable; pruning returns a new one).
#[pyclass(name = "SkeletonCore", module = "utak._core", frozen)]
pub struct PySkeleton {
    inner: Arc<Skeleton>,
}

fn array2<'py, T: numpy::Element + Copy>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    data: Vec<T>,
) -> Bound<'py, PyArray2<T>> {
    PyArray1::from_vec(py, data)
        .reshape([rows, cols])
        .expect("length matches the shape")
}

/// Compute a skeleton from int32 labels (H, W): 0 free, k > 0 object k; with
/// `without_steps` (a bay size), without its step points and pruned at that bay.
#[pyfunction]
#[pyo3(signature = (labels, connectivity, algorithm, parallel, without_steps=None))]
fn skeleton_compute(
    py: Python<'_>,
    labels: PyReadonlyArray2<'_, i32>,
    connectivity: &str,
    algorithm: &str,
    parallel: bool,
    without_steps: Option<f64>,
) -> PyResult<PySkeleton> {
    if let Some(b) = without_steps.filter(|b| !b.is_finite() || *b < 0.0) {
        return Err(PyValueError::new_err(format!(
            "without_steps: expected a bay size, a finite number >= 0, got {b}"
        )));
    }
    let conn = Connectivity::parse(connectivity).ok_or_else(|| {
        PyValueError::new_err(format!(
            "connectivity: expected 8, 16 or 'euclidean', got {connectivity:?}"
        ))
    })?;
    let alg = Algorithm::parse(algorithm).ok_or_else(|| {
        PyValueError::new_err(format!(
            "algorithm: expected 'skel1', 'skel2' or 'skel3', got {algorithm:?}"
        ))
    })?;
    if alg == Algorithm::Skel1 && conn == Connectivity::Euclidean {
        return Err(PyValueError::new_err(
            "algorithm: 'skel1' needs a network of links (connectivity 8 or 16), not 'euclidean'",
        ));
    }
    let shape = labels.shape();
    let (h, w) = (shape[0], shape[1]);
    crate::budget::check_cells(
        &format!("the skeleton of a {w} x {h} image"),
        w as f64 * h as f64,
        crate::budget::SKELETON_PER_CELL,
    )?;
    let grid = match labels.as_slice() {
        Ok(s) => Grid::from_labels(s, w, h),
        Err(_) => {
            let v: Vec<i32> = labels.as_array().iter().copied().collect();
            Grid::from_labels(&v, w, h)
        }
    }
    .map_err(|e| PyValueError::new_err(format!("image: {e}")))?;
    let o = Options {
        connectivity: conn,
        algorithm: alg,
        parallel,
    };
    let sk = py.detach(move || match without_steps {
        Some(b) => Skeleton::compute_without_steps(grid, o, b),
        None => Skeleton::compute(grid, o),
    });
    Ok(PySkeleton {
        inner: Arc::new(sk),
    })
}

#[pymethods]
impl PySkeleton {
    /// (H, W) of the image.
    #[getter]
    fn shape(&self) -> (usize, usize) {
        (self.inner.grid.h, self.inner.grid.w)
    }

    /// Heights, float64 (H, W), 0 on obstacle cells.
    fn height<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let sk = &self.inner;
        let v: Vec<f64> = sk
            .grid
            .interior()
            .map(|p| {
                if sk.options.connectivity == Connectivity::Euclidean {
                    sk.heights.exact(p).value_euclid()
                } else {
                    sk.heights.value[p]
                }
            })
            .collect();
        array2(py, sk.grid.h, sk.grid.w, v)
    }

    /// Exact heights, int32 (H, W, 3): coefficients (a, b, c) of a + b*sqrt2 + c*sqrt5; for
    /// the Euclidean metric a is the squared distance and b = c = 0.
    fn height_exact<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<i32>> {
        let sk = &self.inner;
        let mut v = Vec::with_capacity(sk.grid.w * sk.grid.h * 3);
        for p in sk.grid.interior() {
            let e = sk.heights.exact(p);
            v.extend_from_slice(&[e.a, e.b, e.c]);
        }
        PyArray1::from_vec(py, v)
            .reshape([sk.grid.h, sk.grid.w, 3])
            .expect("length matches the shape")
    }

    /// Ridge cells, bool (H, W).
    fn ridge_cells<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<bool>> {
        let sk = &self.inner;
        array2(py, sk.grid.h, sk.grid.w, sk.ridge_cells())
    }

    /// All ridge points, float64 (n, 2) of (x, y).
    fn ridge_points<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let pts = self.inner.ridge_point_positions();
        let n = pts.len();
        array2(py, n, 2, pts.into_iter().flatten().collect())
    }

    /// Contacts in CSR form: offsets int64 (H*W + 1,), points int64 (m, 2) of (x, y)
    /// (outside cells included), objects int32 (m,) (-1 outside).
    #[allow(clippy::type_complexity)]
    fn contacts<'py>(
        &self,
        py: Python<'py>,
    ) -> (
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray2<i64>>,
        Bound<'py, PyArray1<i32>>,
    ) {
        let sk = &self.inner;
        let g = &sk.grid;
        let mut off = vec![0i64];
        let mut pts = Vec::new();
        let mut obj = Vec::new();
        for p in g.interior() {
            if g.is_free(p) {
                for &c in sk.contacts.get(p) {
                    let (x, y) = g.coords(c as usize);
                    pts.extend_from_slice(&[x, y]);
                    obj.push(g.labels[c as usize]);
                }
            }
            off.push(obj.len() as i64);
        }
        let m = obj.len();
        (
            PyArray1::from_vec(py, off),
            array2(py, m, 2, pts),
            PyArray1::from_vec(py, obj),
        )
    }

    /// The skeletal graph: pos (n, 2), quench (n,), kind uint8 (n,), edges int64 (m, 2),
    /// length (m,).
    #[allow(clippy::type_complexity)]
    fn graph<'py>(
        &self,
        py: Python<'py>,
    ) -> (
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<u8>>,
        Bound<'py, PyArray2<i64>>,
        Bound<'py, PyArray1<f64>>,
    ) {
        let g = &self.inner.graph;
        let n = g.len();
        let m = g.edges.len();
        (
            array2(py, n, 2, g.pos.iter().flatten().copied().collect()),
            PyArray1::from_slice(py, &g.quench),
            PyArray1::from_slice(py, &g.kind),
            array2(
                py,
                m,
                2,
                g.edges.iter().flatten().map(|&x| x as i64).collect(),
            ),
            PyArray1::from_slice(py, &g.length),
        )
    }

    /// The pathgraph: vertices (k,) (skeletal-graph vertex ids), edges (e, 2), length (e,),
    /// chain_start (e + 1,), chain (c,), left_start (e + 1,), left, right_start, right,
    /// inter_object bool (e,).
    #[allow(clippy::type_complexity)]
    fn pathgraph<'py>(
        &self,
        py: Python<'py>,
    ) -> (
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray2<i64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray1<i32>>,
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray1<i32>>,
        Bound<'py, PyArray1<bool>>,
    ) {
        // Built on first use, without the GIL.
        let inner = self.inner.clone();
        py.detach(move || {
            inner.pathgraph();
        });
        let pg = self.inner.pathgraph();
        let e = pg.edges.len();
        let i64s = |v: &[u32]| v.iter().map(|&x| x as i64).collect::<Vec<i64>>();
        let mut inter = vec![false; e];
        for k in pg.inter_object_edges() {
            inter[k as usize] = true;
        }
        (
            PyArray1::from_vec(py, i64s(&pg.vertices)),
            array2(
                py,
                e,
                2,
                pg.edges.iter().flatten().map(|&x| x as i64).collect(),
            ),
            PyArray1::from_slice(py, &pg.length),
            PyArray1::from_vec(py, i64s(&pg.chain_start)),
            PyArray1::from_vec(py, i64s(&pg.chain)),
            PyArray1::from_vec(py, i64s(&pg.left_start)),
            PyArray1::from_slice(py, &pg.left),
            PyArray1::from_vec(py, i64s(&pg.right_start)),
            PyArray1::from_slice(py, &pg.right),
            PyArray1::from_vec(py, inter),
        )
    }

    /// A new skeleton whose graph and pathgraph have superfluous branches removed (V.2.7).
    fn prune(&self, py: Python<'_>, bay: f64) -> PyResult<PySkeleton> {
        if !bay.is_finite() || bay < 0.0 {
            return Err(PyValueError::new_err(format!(
                "bay: expected a finite number >= 0, got {bay}"
            )));
        }
        let base = self.inner.clone();
        let sk = py.detach(move || {
            let (graph, pathgraph) = utak_skeleton::prune::prune(&base, bay);
            let mut sk = (*base).clone();
            sk.set_graphs(graph, pathgraph);
            sk
        });
        Ok(PySkeleton {
            inner: Arc::new(sk),
        })
    }

    /// Number of holes of the free region.
    fn holes(&self) -> usize {
        self.inner.holes()
    }

    /// Number of 8-connected components of the free region.
    fn free_components(&self) -> usize {
        self.inner.free_components()
    }
}

/// Free the skeleton buffers this thread keeps for its next skeleton (`utak_skeleton::pool`).
#[pyfunction]
fn skeleton_release_buffers() {
    utak_skeleton::pool::release();
}

/// Bytes of skeleton buffers this thread keeps.
#[pyfunction]
fn skeleton_buffers_held() -> usize {
    utak_skeleton::pool::held()
}

/// Set the most bytes all threads keep together (0: keep none); returns the previous limit.
#[pyfunction]
fn skeleton_set_buffer_limit(nbytes: usize) -> usize {
    let old = utak_skeleton::pool::limit();
    utak_skeleton::pool::set_limit(nbytes);
    old
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySkeleton>()?;
    m.add_function(wrap_pyfunction!(skeleton_compute, m)?)?;
    m.add_function(wrap_pyfunction!(skeleton_release_buffers, m)?)?;
    m.add_function(wrap_pyfunction!(skeleton_buffers_held, m)?)?;
    m.add_function(wrap_pyfunction!(skeleton_set_buffer_limit, m)?)?;
    Ok(())
}
