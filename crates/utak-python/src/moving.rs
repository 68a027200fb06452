//! Bindings for object moving (`utak-moving`): `plan_move` on a tabletop's core state.
use numpy::{PyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use utak_moving::{plan_move, Goal, MoveError, Options, Step};
use utak_tabletop::contact::{overlap, rotate, translate};
use utak_tabletop::geom::{Aabb, P2, TOL};
use utak_tabletop::triangulate::triangles;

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

/// The free-flying object's collision test, for planners compared with `plan_move` (OMPL,
/// Howden's sofa mover): object `k` alone (no Utak), posed at `(x, y, theta)` (the mean of its
/// vertices at `(x, y)`, turned `theta` radians clockwise from its base polygon, as
/// `ObjectView.pose` reads it), against every other object where it lies now and the frame
/// outside the verge. The exact modes' rule whatever the tabletop's mode: the Cartesian
/// pieces (triangles) and `utak_tabletop::contact::overlap`, so only interiors overlapping by
/// more than `TOL` collide; touching is free.
#[pyclass(name = "PoseCheck", module = "utak._core", frozen)]
pub struct PyPoseCheck {
    /// The object's triangles about its reference point, at rotation 0.
    tris: Vec<[P2; 3]>,
    /// The largest distance of a vertex from the reference point.
    radius: f64,
    /// Obstacle triangles with their boxes.
    pieces: Vec<([P2; 3], Aabb)>,
}

impl PyPoseCheck {
    fn posed(&self, x: f64, y: f64, theta: f64, out: &mut Vec<[P2; 3]>) {
        let (s, c) = theta.sin_cos();
        let p = P2::new(x, y);
        out.clear();
        out.extend(self.tris.iter().map(|t| t.map(|v| p + v.rotated_cw_sc(s, c))));
    }

    fn pose_free(&self, x: f64, y: f64, theta: f64, buf: &mut Vec<[P2; 3]>) -> bool {
        self.posed(x, y, theta, buf);
        buf.iter().all(|tri| {
            let tb = Aabb::of(tri);
            self.pieces.iter().all(|(piece, pb)| !tb.meets(*pb) || !overlap(tri, piece))
        })
    }

    /// A pure translation `(dx, dy)` (`dtheta == 0`) or a pure rotation `dtheta` about the
    /// reference point (`dx == dy == 0`), with the first-contact computations of the exact
    /// modes; a translation whose contact comes at its very end is blocked, as in `pushto`.
    fn move_free(&self, q: [f64; 3], d: [f64; 3], buf: &mut Vec<[P2; 3]>) -> Result<bool, String> {
        if !self.pose_free(q[0], q[1], q[2], buf) {
            return Ok(false);
        }
        if d[2] == 0.0 {
            let u = P2::new(d[0], d[1]);
            let swept = |b: Aabb| b.union(Aabb { x0: b.x0 + u.x, x1: b.x1 + u.x, y0: b.y0 + u.y, y1: b.y1 + u.y });
            Ok(buf.iter().all(|tri| {
                let tb = swept(Aabb::of(tri));
                self.pieces
                    .iter()
                    .all(|(piece, pb)| !tb.meets(*pb) || !translate(tri, piece, u).is_some_and(|t| t <= 1.0))
            }))
        } else if d[0] == 0.0 && d[1] == 0.0 {
            let pivot = P2::new(q[0], q[1]);
            let r = self.radius + TOL;
            let disk = Aabb { x0: pivot.x - r, x1: pivot.x + r, y0: pivot.y - r, y1: pivot.y + r };
            let (psi, cw) = (d[2].abs(), d[2] > 0.0);
            Ok(buf.iter().all(|tri| {
                self.pieces
                    .iter()
                    .all(|(piece, pb)| !disk.meets(*pb) || rotate(tri, pivot, piece, psi, cw).is_none())
            }))
        } else {
            Err(format!(
                "move ({}, {}, {}): a translation (dtheta 0) or a rotation (dx = dy = 0), not both",
                d[0], d[1], d[2]
            ))
        }
    }
}

fn rows3(a: &PyReadonlyArray2<'_, f64>, what: &str) -> PyResult<Vec<[f64; 3]>> {
    let v = a.as_array();
    if v.ncols() != 3 {
        return Err(PyValueError::new_err(format!("{what}: expected shape (n, 3), got {:?}", v.shape())));
    }
    Ok(v.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect())
}

#[pymethods]
impl PyPoseCheck {
    /// `PoseCheck(core, k)`: the test for object `k` of the tabletop core, among the other
    /// shapes where they lie now.
    #[new]
    fn new(core: &PyTabletop, k: usize) -> PyResult<Self> {
        let t = &core.inner;
        let Some(body) = t.bodies().get(k) else {
            return Err(PyValueError::new_err(format!(
                "object: there is no object number {k} (the world has {})",
                t.bodies().len()
            )));
        };
        let mut b = body.clone();
        b.set_pose(0.0, P2::default());
        let c = b.centre();
        let tris: Vec<[P2; 3]> = b.triangles().map(|t| t.map(|v| v - c)).collect();
        let radius = b.current().iter().map(|&v| (v - c).norm()).fold(0.0, f64::max);
        let mut pieces = Vec::new();
        for (m, o) in t.bodies().iter().enumerate() {
            if m != k {
                pieces.extend(o.triangles().map(|p| (p, Aabb::of(&p))));
            }
        }
        // The frame between the TABLE's outside (grown by 2) and the verge, as the exact modes
        // build it (`Tabletop::new`).
        let (w, h) = (t.width() as f64, t.height() as f64);
        let frame = [P2::new(-2.0, -2.0), P2::new(w + 2.0, -2.0), P2::new(w + 2.0, h + 2.0), P2::new(-2.0, h + 2.0)];
        pieces.extend(triangles(&frame, &[t.verge()]).into_iter().map(|p| (p, Aabb::of(&p))));
        Ok(PyPoseCheck { tris, radius, pieces })
    }

    /// The largest distance of the object's vertices from its reference point.
    #[getter]
    fn radius(&self) -> f64 {
        self.radius
    }

    /// Whether the object at `(x, y, theta)` overlaps nothing.
    fn free(&self, x: f64, y: f64, theta: f64) -> bool {
        self.pose_free(x, y, theta, &mut Vec::new())
    }

    /// `free` for each row `(x, y, theta)` of a float (n, 3) array: bool (n,).
    fn free_many<'py>(&self, py: Python<'py>, poses: PyReadonlyArray2<'py, f64>) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let q = rows3(&poses, "poses")?;
        let out: Vec<bool> = py.detach(|| {
            let mut buf = Vec::new();
            q.iter().map(|p| self.pose_free(p[0], p[1], p[2], &mut buf)).collect()
        });
        Ok(PyArray1::from_vec(py, out))
    }

    /// Whether each motion is free, exactly (first-contact computations, not samples): from
    /// row `(x, y, theta)` of `poses`, the row `(dx, dy, dtheta)` of `moves`, a translation
    /// (`dtheta == 0`) or a turn about the reference point (`dx == dy == 0`, `dtheta > 0`
    /// clockwise). bool (n,).
    fn moves_free<'py>(
        &self,
        py: Python<'py>,
        poses: PyReadonlyArray2<'py, f64>,
        moves: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let (q, d) = (rows3(&poses, "poses")?, rows3(&moves, "moves")?);
        if q.len() != d.len() {
            return Err(PyValueError::new_err(format!("{} poses for {} moves", q.len(), d.len())));
        }
        let out: Result<Vec<bool>, String> = py.detach(|| {
            let mut buf = Vec::new();
            q.iter().zip(&d).map(|(a, b)| self.move_free(*a, *b, &mut buf)).collect()
        });
        Ok(PyArray1::from_vec(py, out.map_err(PyValueError::new_err)?))
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(plan_move_core, m)?)?;
    m.add_class::<PyPoseCheck>()?;
    Ok(())
}
