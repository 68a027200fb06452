//! The A* baseline of V.1: shortest paths on the screen's 8-connected network of free cells
//! (edges of length 1 and sqrt 2), with the count of nodes expanded that shows the "bucket
//! phenomenon" of figure V.2.
//!
//! A diagonal step is allowed when at least one of the two cells beside it is free: between
//! two obstacle cells that touch at a corner there is no passage on the screen (the same rule
//! as SHAPE's own search, so the two compare on one network). Ties in `f` go to the node
//! with the larger `g`, then the lower index: deterministic.
//!
//! As a baseline it is meant to be a fair one: a search touches only the cells it reaches.
//! Its per-cell arrays are kept between searches on the same thread and stamped with the
//! search they belong to (no fill of the whole screen per query, no fresh pages), as a
//! planner answering many queries on one map would keep them.

use std::cell::RefCell;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Per-cell state kept between searches: `g` and the step it came by are valid where
/// `seen` holds the current search's stamp; a cell is closed where `closed` does.
#[derive(Default)]
struct Scratch {
    stamp: u32,
    seen: Vec<u32>,
    closed: Vec<u32>,
    g: Vec<f64>,
    from: Vec<u8>,
}

impl Scratch {
    /// Ready for a search over `n` cells: a new stamp (arrays grown or, when the stamps
    /// wrap, cleared).
    fn begin(&mut self, n: usize) -> u32 {
        if self.seen.len() < n {
            // Zeroed afresh rather than grown: the allocator's zero pages are only mapped
            // where a search writes, so a first search costs what it reaches, not the screen.
            *self = Scratch { stamp: 0, seen: vec![0; n], closed: vec![0; n], g: vec![0.0; n], from: vec![0; n] };
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.seen.fill(0);
            self.closed.fill(0);
            self.stamp = 1;
        }
        self.stamp
    }
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// The heuristic `h`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Heuristic {
    /// Euclidean distance to the destination, as the thesis uses.
    Euclidean,
    /// Octile distance: exact on an empty 8-connected network, so it expands fewer nodes.
    Octile,
}

/// The answer of an A* search.
#[derive(Clone, Debug, PartialEq)]
pub struct AStar {
    /// The cells from start to destination, if the destination is reachable.
    pub cells: Option<Vec<(usize, usize)>>,
    /// Path length in cells (infinite when unreachable).
    pub length: f64,
    /// Nodes expanded (taken from the open list and closed).
    pub expanded: usize,
    /// The expanded cells in order, when asked for.
    pub order: Vec<(usize, usize)>,
}

const STEPS: [(i64, i64, f64); 8] = [
    (0, 1, 1.0),
    (1, 1, std::f64::consts::SQRT_2),
    (1, 0, 1.0),
    (1, -1, std::f64::consts::SQRT_2),
    (0, -1, 1.0),
    (-1, -1, std::f64::consts::SQRT_2),
    (-1, 0, 1.0),
    (-1, 1, std::f64::consts::SQRT_2),
];

/// A* from `start` to `goal` over the free cells of a row-major mask.
///
/// ```
/// use utak_shape::astar::{search, Heuristic};
/// // A wall across a 7 x 7 room except at its top row.
/// let mut blocked = vec![false; 49];
/// for j in 0..6 { blocked[j * 7 + 3] = true; }
/// let r = search(&blocked, 7, 7, (0, 0), (6, 0), Heuristic::Euclidean, false);
/// assert_eq!(r.cells.as_ref().unwrap().first(), Some(&(0, 0)));
/// assert!((r.length - (6.0 * 2f64.sqrt() + 6.0)).abs() < 1e-9);   // up to the gap and down
/// ```
pub fn search(blocked: &[bool], w: usize, h: usize, start: (usize, usize), goal: (usize, usize), heuristic: Heuristic, record: bool) -> AStar {
    let n = w * h;
    let free = |i: i64, j: i64| i >= 0 && j >= 0 && (i as usize) < w && (j as usize) < h && !blocked[j as usize * w + i as usize];
    let mut out = AStar { cells: None, length: f64::INFINITY, expanded: 0, order: vec![] };
    if !free(start.0 as i64, start.1 as i64) || !free(goal.0 as i64, goal.1 as i64) {
        return out;
    }
    let (gx, gy) = (goal.0 as f64, goal.1 as f64);
    let hfun = |i: usize, j: usize| {
        let (dx, dy) = ((i as f64 - gx).abs(), (j as f64 - gy).abs());
        match heuristic {
            Heuristic::Euclidean => dx.hypot(dy),
            Heuristic::Octile => dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy),
        }
    };
    SCRATCH.with(|sc| {
        let mut sc = sc.borrow_mut();
        let now = sc.begin(n);
        let Scratch { seen, closed, g, from, .. } = &mut *sc;
        run(free, hfun, w, start, goal, record, now, seen, closed, g, from, &mut out);
    });
    out
}

/// The search itself, on the scratch arrays of stamp `now`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn run(
    free: impl Fn(i64, i64) -> bool,
    hfun: impl Fn(usize, usize) -> f64,
    w: usize,
    start: (usize, usize),
    goal: (usize, usize),
    record: bool,
    now: u32,
    seen: &mut [u32],
    closed: &mut [u32],
    g: &mut [f64],
    from: &mut [u8],
    out: &mut AStar,
) {
    let g_of = |g: &[f64], seen: &[u32], m: usize| if seen[m] == now { g[m] } else { f64::INFINITY };
    let mut open = BinaryHeap::new();
    let s = start.1 * w + start.0;
    g[s] = 0.0;
    seen[s] = now;
    open.push(Reverse((hfun(start.0, start.1).to_bits(), Reverse(0f64.to_bits()), s as u32)));
    let t = goal.1 * w + goal.0;
    while let Some(Reverse((_, _, c))) = open.pop() {
        let c = c as usize;
        if closed[c] == now {
            continue;
        }
        closed[c] = now;
        out.expanded += 1;
        let (i, j) = ((c % w) as i64, (c / w) as i64);
        if record {
            out.order.push((i as usize, j as usize));
        }
        if c == t {
            break;
        }
        for (k, &(di, dj, len)) in STEPS.iter().enumerate() {
            let (a, b) = (i + di, j + dj);
            if !free(a, b) || (di != 0 && dj != 0 && !free(i + di, j) && !free(i, j + dj)) {
                continue;
            }
            let m = b as usize * w + a as usize;
            let ng = g[c] + len;
            if closed[m] != now && ng < g_of(g, seen, m) {
                g[m] = ng;
                seen[m] = now;
                from[m] = k as u8;
                let f = ng + hfun(a as usize, b as usize);
                open.push(Reverse((f.to_bits(), Reverse(ng.to_bits()), m as u32)));
            }
        }
    }
    if closed[t] == now {
        let mut cells = vec![goal];
        let mut c = t;
        while c != s {
            let (di, dj, _) = STEPS[from[c] as usize];
            let (i, j) = ((c % w) as i64 - di, (c / w) as i64 - dj);
            c = j as usize * w + i as usize;
            cells.push((i as usize, j as usize));
        }
        cells.reverse();
        out.length = g[t];
        out.cells = Some(cells);
    }
}
