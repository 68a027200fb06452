//! The memory budget: every allocation that grows with the input is estimated before it is
//! made and refused above a limit, so a large world raises `MemoryLimitError` instead of
//! aborting the interpreter when the allocator fails (Rust aborts on allocation failure).
//!
//! The limit is set from Python at import (`utak.limits`: `UTAK_MAX_MEMORY`, else half the
//! machine's memory or address-space limit); [`DEFAULT`] holds only until then.
use std::sync::atomic::{AtomicU64, Ordering};

use pyo3::prelude::*;

pyo3::create_exception!(
    utak,
    MemoryLimitError,
    pyo3::exceptions::PyMemoryError,
    "A computation was refused before it started: its estimated memory is above the limit \
     (utak.limits.max_memory(), set by UTAK_MAX_MEMORY or utak.limits.set_max_memory)."
);

/// The limit before `utak.limits` sets one: 8 GiB.
const DEFAULT: u64 = 8 << 30;

static LIMIT: AtomicU64 = AtomicU64::new(DEFAULT);

/// Bytes per TABLE square of a `Tabletop` (the owner codes and the digital bookkeeping).
pub(crate) const TABLETOP_PER_SQUARE: f64 = 8.0;
/// Bytes per cell of a screen or image and its skeleton, skeletal graph and pathgraph: the
/// peak measured on random-noise images (about 205 B/cell at 2048²), rounded up.
pub(crate) const SKELETON_PER_CELL: f64 = 256.0;
/// Bytes per expanded state of the object mover's search (the state, its parent and its
/// successors' keys), rounded up.
pub(crate) const SEARCH_PER_STATE: f64 = 512.0;
/// Bytes per cell of the controller's grid passes (rooms, regions, line of sight).
pub(crate) const GRID_PER_CELL: f64 = 32.0;

/// Refuse (MemoryLimitError) when `bytes` is above the limit; `what` names the thing.
pub(crate) fn check(what: &str, bytes: f64) -> PyResult<()> {
    refusal(what, bytes).map_or(Ok(()), |m| Err(MemoryLimitError::new_err(m)))
}

/// `cells` (a product of sides, computed in floating point so it cannot overflow) times
/// `per_cell` bytes, checked.
pub(crate) fn check_cells(what: &str, cells: f64, per_cell: f64) -> PyResult<()> {
    check(what, cells * per_cell)
}

/// The refusal's message when `bytes` is above the limit, else None.
pub(crate) fn refusal(what: &str, bytes: f64) -> Option<String> {
    let limit = LIMIT.load(Ordering::Relaxed);
    if bytes.is_finite() && bytes <= limit as f64 {
        return None;
    }
    Some(format!(
        "{what} needs about {}, above the memory limit of {} (set UTAK_MAX_MEMORY, e.g. UTAK_MAX_MEMORY={}, to allow more)",
        human(bytes),
        human(limit as f64),
        suggest(bytes)
    ))
}

fn human(bytes: f64) -> String {
    if !bytes.is_finite() {
        return "an unbounded amount".into();
    }
    let units = ["B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    let mut v = bytes;
    let mut k = 0;
    while v >= 1024.0 && k + 1 < units.len() {
        v /= 1024.0;
        k += 1;
    }
    format!("{v:.1} {}", units[k])
}

fn suggest(bytes: f64) -> String {
    let gib = (bytes / (1u64 << 30) as f64).ceil().max(1.0);
    if gib.is_finite() && gib < 1e9 {
        format!("{gib:.0}G")
    } else {
        "<bytes>".into()
    }
}

/// The memory limit in bytes.
#[pyfunction]
fn max_memory() -> u64 {
    LIMIT.load(Ordering::Relaxed)
}

/// Set the memory limit in bytes (at least 1 MiB); returns the previous one.
#[pyfunction]
fn set_max_memory(nbytes: u64) -> PyResult<u64> {
    if nbytes < 1 << 20 {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "memory limit {nbytes} bytes: at least 1 MiB (1048576) is needed"
        )));
    }
    Ok(LIMIT.swap(nbytes, Ordering::Relaxed))
}

/// Refuse with MemoryLimitError when `nbytes` is above the limit (for Python-side
/// allocations such as pictures); `what` names the thing in the message.
#[pyfunction]
fn check_memory(what: &str, nbytes: f64) -> PyResult<()> {
    check(what, nbytes)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("MemoryLimitError", m.py().get_type::<MemoryLimitError>())?;
    m.add_function(wrap_pyfunction!(max_memory, m)?)?;
    m.add_function(wrap_pyfunction!(set_max_memory, m)?)?;
    m.add_function(wrap_pyfunction!(check_memory, m)?)?;
    Ok(())
}
