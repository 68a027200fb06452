//! The compiled module `utak._core`: thin PyO3 bindings over the core crates.
//!
//! One file per topic, each with a `register` function; nothing here computes anything.
use pyo3::prelude::*;

mod budget;
mod moving;
mod ppa;
mod senses;
mod shape;
mod skeleton;
mod tabletop;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    budget::register(m)?;
    tabletop::register(m)?;
    senses::register(m)?;
    skeleton::register(m)?;
    shape::register(m)?;
    moving::register(m)?;
    ppa::register(m)?;
    Ok(())
}
