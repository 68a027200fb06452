//! Bindings for UTAK's senses: `Tabletop.retina()`, `Tabletop.retina_at()`,
//! `Tabletop.tactile()` and the `RetinalImpression` they return (III.2.2).
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use utak_tabletop::senses::retina::{RetinalImpression, Window, FIELDS, RETINAL_FIELDS, WINDOW};

/// One retinal impression: 160 graylevels over the 32x32 window centred on Utak's square.
#[pyclass(name = "RetinalImpression", module = "utak._core", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyRetinalImpression {
    inner: RetinalImpression,
    /// Utak's square when the impression was taken.
    centre: (i64, i64),
}

#[pymethods]
impl PyRetinalImpression {
    /// Build from 160 graylevels (0-7) and the centre square (i, j).
    #[new]
    #[pyo3(signature = (levels, centre=(0, 0)))]
    fn new(levels: Vec<u8>, centre: (i64, i64)) -> PyResult<Self> {
        if levels.len() != FIELDS {
            return Err(PyValueError::new_err(format!(
                "RetinalImpression: {} graylevels given, a retina has {FIELDS}",
                levels.len()
            )));
        }
        if let Some(k) = levels.iter().position(|&g| g > 7) {
            return Err(PyValueError::new_err(format!(
                "RetinalImpression: graylevel {} of field {k} is not in 0..=7",
                levels[k]
            )));
        }
        let mut l = [0u8; FIELDS];
        l.copy_from_slice(&levels);
        Ok(PyRetinalImpression {
            inner: RetinalImpression { levels: l },
            centre,
        })
    }

    /// The impression of an occupancy window: bool (32, 32), `window[j, i]` true when the
    /// square at offset `(i - 15, j - 15)` from the centre is occupied (the centre square is
    /// taken as given). For predicted impressions (ACC-SUB, IV.4.3).
    #[staticmethod]
    #[pyo3(signature = (window, centre=(0, 0)))]
    fn from_window(window: PyReadonlyArray2<'_, bool>, centre: (i64, i64)) -> PyResult<Self> {
        let v = window.as_array();
        if v.shape() != [WINDOW, WINDOW] {
            return Err(PyValueError::new_err(format!(
                "RetinalImpression.from_window: window has shape {:?}, a retina sees (32, 32)",
                v.shape()
            )));
        }
        let mut rows: Window = [0; WINDOW];
        for (row, line) in rows.iter_mut().zip(v.rows()) {
            *row = line
                .iter()
                .enumerate()
                .fold(0u32, |acc, (a, &occ)| acc | (occ as u32) << a);
        }
        Ok(PyRetinalImpression {
            inner: RetinalImpression::from_window(&rows),
            centre,
        })
    }

    /// Graylevels of the 160 fields, uint8 (160,), in `fields` order.
    #[getter]
    fn levels<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u8>> {
        PyArray1::from_slice(py, &self.inner.levels)
    }

    /// The field table, int64 (160, 3): `[dx, dy, size]` per field, `(dx, dy)` the offset of
    /// its south-west square from Utak's square.
    #[getter]
    fn fields<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<i64>> {
        field_table(py)
    }

    /// Graylevel seen on each square of the window, uint8 (32, 32): `grid[j, i]` for the
    /// square at offset `(i - 15, j - 15)` from Utak's square (row 0 south).
    #[getter]
    fn grid<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<u8>> {
        let g = self.inner.grid();
        let arr = PyArray2::<u8>::zeros(py, [WINDOW, WINDOW], false);
        {
            let mut rw = arr.readwrite();
            let out = rw.as_slice_mut().expect("fresh array is contiguous");
            for (dst, row) in out.chunks_exact_mut(WINDOW).zip(g.iter()) {
                dst.copy_from_slice(row);
            }
        }
        arr
    }

    /// Utak's square (i, j) when the impression was taken.
    #[getter]
    fn centre(&self) -> (i64, i64) {
        self.centre
    }

    fn __len__(&self) -> usize {
        FIELDS
    }

    fn __hash__(&self) -> u64 {
        // FNV-1a over the levels and centre: deterministic across runs.
        let mut h: u64 = 0xcbf29ce484222325;
        let bytes = self
            .inner
            .levels
            .iter()
            .copied()
            .chain(self.centre.0.to_le_bytes())
            .chain(self.centre.1.to_le_bytes());
        for b in bytes {
            h ^= b as u64;
            h = h.wrapping_mul(0x100000001b3);
        }
        h
    }

    fn __repr__(&self) -> String {
        let fovea: String = self.inner.levels[..64]
            .iter()
            .map(|g| char::from(b'0' + g))
            .collect();
        format!(
            "RetinalImpression(centre={:?}, fovea={fovea:?}, ...)",
            self.centre
        )
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Vec<u8>, (i64, i64)))> {
        let me = slf.get();
        Ok((
            slf.get_type().into_any(),
            (me.inner.levels.to_vec(), me.centre),
        ))
    }
}

/// The field table as int64 (160, 3) rows `[dx, dy, size]`.
fn field_table(py: Python<'_>) -> Bound<'_, PyArray2<i64>> {
    let arr = PyArray2::<i64>::zeros(py, [FIELDS, 3], false);
    {
        let mut rw = arr.readwrite();
        let out = rw.as_slice_mut().expect("fresh array is contiguous");
        for (dst, f) in out.chunks_exact_mut(3).zip(RETINAL_FIELDS.iter()) {
            dst.copy_from_slice(&[f.dx as i64, f.dy as i64, f.size as i64]);
        }
    }
    arr
}

/// The retinal field table, int64 (160, 3): `[dx, dy, size]` per field.
#[pyfunction]
fn retinal_fields(py: Python<'_>) -> Bound<'_, PyArray2<i64>> {
    field_table(py)
}

#[pymethods]
impl crate::tabletop::PyTabletop {
    /// Utak's retinal impression (his own square counts as occupied; off the TABLE is verge).
    fn retina(&self) -> PyRetinalImpression {
        PyRetinalImpression {
            inner: self.inner.retina(),
            centre: self.inner.utak_square(),
        }
    }

    /// The retinal impression Utak would receive with his square at (i, j), the rest of the
    /// TABLE as it is now.
    fn retina_at(&self, i: i64, j: i64) -> PyRetinalImpression {
        PyRetinalImpression {
            inner: self.inner.retina_at(i, j),
            centre: (i, j),
        }
    }

    /// Utak's tactile impression: 8 one-letter colours, N NE E SE S SW W NW.
    fn tactile(&self) -> Vec<String> {
        self.inner
            .tactile()
            .iter()
            .map(|&c| char::from(c).to_string())
            .collect()
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRetinalImpression>()?;
    m.add_function(wrap_pyfunction!(retinal_fields, m)?)?;
    Ok(())
}
