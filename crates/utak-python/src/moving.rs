//! Bindings for object moving (`utak-moving`): `plan_move` on a tabletop's core state.
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use utak_moving::{plan_move, Goal, MoveError, Options, Step};
use utak_tabletop::geom::P2;

use crate::tabletop::PyTabletop;

type Action = (String, Vec<f64>);

fn action(s: &Step) -> Action {
    match *s {
        Step::Slide(d, dir) => ("slide".into(), vec![d, dir]),
        Step::Hold(dir) => ("hold".into(), vec![dir]),
        Step::Pushto(d, dir) => ("pushto".into(), vec![d, dir]),
        Step::Turn(a) => ("turn".into(), vec![a]),
        Step::Letgo => ("letgo".into(), vec![]),
    }
}

/// `(message, actions, length, grasps, walk, expanded, step, dtheta)`: a plan when the
/// message is None; otherwise why there is none (the Python layer raises `utak.shape.NoPlan`).
type Answer = (
    Option<String>,
    Vec<Action>,
    f64,
    usize,
    f64,
    usize,
    f64,
    f64,
);

/// `plan_move(core, object_index, region, pose, timeout, max_expansions, regrasp)`: exactly one
/// of `region` (a list of (x, y)) and `pose` ((x, y, theta)) is given.
#[pyfunction]
#[pyo3(signature = (core, k, region=None, pose=None, timeout=None, max_expansions=None, regrasp=true))]
#[allow(clippy::too_many_arguments)]
fn plan_move_core(
    py: Python<'_>,
    core: &PyTabletop,
    k: usize,
    region: Option<Vec<(f64, f64)>>,
    pose: Option<(f64, f64, f64)>,
    timeout: Option<f64>,
    max_expansions: Option<usize>,
    regrasp: bool,
) -> PyResult<Answer> {
    let goal = match (region, pose) {
        (Some(r), None) => Goal::Region(r.into_iter().map(|(x, y)| P2::new(x, y)).collect()),
        (None, Some((x, y, theta))) => Goal::Pose { x, y, theta },
        _ => return Err(PyValueError::new_err("goal: give a region or a pose")),
    };
    let mut opts = Options {
        timeout,
        regrasp,
        ..Options::default()
    };
    if let Some(m) = max_expansions {
        opts.max_expansions = m;
    }
    // The search keeps every state it reaches: a few hundred bytes each, rounded up.
    crate::budget::check_cells(
        &format!("an object-moving search of up to {} expansions", opts.max_expansions),
        opts.max_expansions as f64,
        crate::budget::SEARCH_PER_STATE,
    )?;
    crate::budget::check_cells(
        "the object mover's lattices over the TABLE",
        core.inner.width() as f64 * core.inner.height() as f64,
        crate::budget::GRID_PER_CELL,
    )?;
    let t = core.inner.clone();
    match py.detach(move || plan_move(&t, k, &goal, &opts)) {
        Ok(p) => Ok((
            None,
            p.steps.iter().map(action).collect(),
            p.length,
            p.grasps,
            p.walk,
            p.expanded,
            p.step,
            p.dtheta,
        )),
        Err(MoveError::NoPlan(m)) => Ok((Some(m), vec![], 0.0, 0, 0.0, 0, 0.0, 0.0)),
        Err(e @ MoveError::Input { .. }) => Err(PyValueError::new_err(e.to_string())),
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(plan_move_core, m)?)?;
    Ok(())
}
