//! Skeletal path-finding (V.3): start and destination climb their fall-lines onto the
//! skeleton, the skeleton is searched, and the k best topologically distinct routes come back
//! tightened and described.
//!
//! The search runs on the skeletal cells (8-connected, a diagonal step needing one free cell
//! beside it) and keeps, at each cell, up to `k` labels with distinct homotopy words
//! ([`crate::homotopy`]). A route's prefix to any cell is among the `k` best words there (the
//! free group is cancellative: `k` better prefixes with one shared suffix would give `k`
//! better routes), so the first `k` labels to reach the destination are the `k` shortest
//! skeletal routes of distinct classes. Routes that revisit a skeletal cell (winding round an
//! obstacle) are skipped, with `k + 2` spare labels per cell to make room for the simple ones.
//! The skeleton ranks classes by skeletal length, not by taut length, so `k + 3` classes
//! (`Query::candidates`) are tightened and the `k` shortest kept. Routes are then tightened ([`crate::rope`]) and
//! sorted by tightened length.
//!
//! A circle of radius `r` (V.4.1.1) may use only cells every point of which is at least `r`
//! from every obstacle cell, by a conservative bound on the quench ([`FeatureMap::cell_clearance`]);
//! its route is relaxed on those cells by the thesis's method, so its centre path keeps its
//! clearance.

use crate::describe::{self, Step};
use crate::distance::FeatureMap;
use crate::homotopy::Cuts;
use crate::passage::Passage;
use crate::pathgraph::{Extra, PathGraph};
use crate::rope;
use crate::screen::{Screen, VERGE};
use crate::skeletal::{Skeletal, ThesisSkeleton};
use crate::{fault, Result};
use rustc_hash::FxHashMap as HashMap;
use std::collections::VecDeque;
use std::sync::Arc;
use utak_tabletop::geom::P2;

/// How a route is tightened.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tighten {
    /// Not at all: the rope laid along the skeletal cells.
    None,
    /// The thesis's relaxation on the screen, pulled straight ([`rope::taut_thesis`]).
    Thesis,
    /// The taut string on the Cartesian obstacles ([`rope::tighten_exact`]).
    Exact,
}

/// A path-finding problem.
///
/// ```
/// use utak_shape::{pathfind::{Query, Tighten}, P2};
/// let q = Query::new(P2::new(1.0, 1.0), P2::new(9.0, 9.0)).k(3).radius(0.5).tighten(Tighten::Thesis);
/// assert_eq!((q.k, q.radius), (3, 0.5));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Query {
    /// Start, world coordinates.
    pub start: P2,
    /// Destination, world coordinates.
    pub goal: P2,
    /// How many topologically distinct routes.
    pub k: usize,
    /// Radius of the circle to move (0: a point).
    pub radius: f64,
    /// Tightening method.
    pub tighten: Tighten,
    /// How many distinct skeletal classes to tighten before keeping the best `k` (0: `k + 3`).
    /// The skeleton's ranking of classes is not the tightened one, so looking a little
    /// further finds the true shortest path more often.
    pub candidates: usize,
    /// Whether to describe each route found ([`Route::steps`], figure V.12); `true` by
    /// default. The description looks up the objects on both sides of every cell of the
    /// route, about a third of a query's time: a caller that shows only some descriptions, or
    /// none, asks for none here and calls [`Planner::describe`] for those it shows.
    pub describe: bool,
}

impl Query {
    /// One route for a point, tightened exactly.
    pub fn new(start: P2, goal: P2) -> Query {
        Query { start, goal, k: 1, radius: 0.0, tighten: Tighten::Exact, candidates: 0, describe: true }
    }
    /// Ask for `k` routes.
    pub fn k(mut self, k: usize) -> Query {
        self.k = k;
        self
    }
    /// Move a circle of this radius.
    pub fn radius(mut self, r: f64) -> Query {
        self.radius = r;
        self
    }
    /// Tighten this many classes before keeping the best `k` (at least `k`).
    pub fn candidates(mut self, n: usize) -> Query {
        self.candidates = n;
        self
    }
    /// Choose the tightening.
    pub fn tighten(mut self, t: Tighten) -> Query {
        self.tighten = t;
        self
    }
    /// Describe the routes found, or leave their [`Route::steps`] empty (see
    /// [`Query::describe`]).
    pub fn describe(mut self, yes: bool) -> Query {
        self.describe = yes;
        self
    }
}

/// One route.
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    /// Screen cells from the start's to the destination's.
    pub cells: Vec<(usize, usize)>,
    /// The rope as laid out: start, the cells' centres, destination (world).
    pub laid: Vec<P2>,
    /// The tightened path (world).
    pub points: Vec<P2>,
    /// Length of the tightened path.
    pub length: f64,
    /// Length of the rope as laid out.
    pub skeletal_length: f64,
    /// Least distance from the tightened path to any obstacle (world).
    pub clearance: f64,
    /// Least Euclidean distance from the route's cell centres to an obstacle cell centre (world):
    /// about half the narrowest passage's width.
    pub width: f64,
    /// The homotopy word (signed hole numbers, reduced).
    pub word: Vec<i32>,
    /// The description in the world's terms; empty when the query asked for none
    /// ([`Query::describe`], [`Planner::describe`]).
    pub steps: Vec<Step>,
}

impl Route {
    /// The description as one line (figure V.12).
    pub fn description(&self) -> String {
        describe::text(&self.steps)
    }
}


/// A route's screen cells `(i, j)` in runs, split where passages are spliced in.
type Runs = Vec<Vec<(i64, i64)>>;
/// The passages spliced between runs: (passage, whether forwards).
type Splices = Vec<(usize, bool)>;

/// A candidate route laid and tightened ([`Planner::draft`]), not yet measured.
struct Draft {
    runs: Runs,
    splices: Splices,
    laid: Vec<P2>,
    points: Vec<P2>,
    length: f64,
}

const STEPS: [(i64, i64); 8] = [(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)];

/// A screen prepared for path-finding: its skeleton, holes and search graph, built once.
pub struct Planner {
    /// The screen.
    pub screen: Arc<Screen>,
    /// Its exact distance and feature transform.
    pub features: FeatureMap,
    skel: Box<dyn Skeletal>,
    /// Its holes and cuts.
    pub cuts: Cuts,
    on: Vec<bool>,
    /// The pathgraph searched.
    pub pathgraph: PathGraph,
    /// Passages found by re-projection where objects touch ([`crate::passage`]).
    pub passages: Vec<Passage>,
    extras: Vec<Extra>,
    climbs: Vec<Option<(Vec<usize>, Vec<usize>)>>,
}

impl Planner {
    /// Prepare a screen with the thesis's skeleton: SKEL-3 without step points, pruned at bay
    /// size 4 ([`ThesisSkeleton`]). The skeleton and the exact distance transform (for clearances)
    /// with the holes' cuts are computed side by side on two threads; the result does not
    /// depend on which finishes first.
    ///
    /// ```
    /// use utak_shape::{screen::{Screen, Window}, pathfind::Planner};
    /// let scr = Screen::from_polygons(&[], Window::bounds(0.0, 0.0, 9.0, 5.0, 1.0)).unwrap();
    /// let p = Planner::new(scr).unwrap();
    /// assert!(p.is_node(p.screen.index(4, 2)));
    /// ```
    pub fn new(screen: impl Into<Arc<Screen>>) -> Result<Planner> {
        let screen = screen.into();
        let t0 = std::time::Instant::now();
        let since = |t: std::time::Instant| t.elapsed().as_secs_f64();
        // The skeleton on the calling thread, so that its arrays come from (and go back to,
        // when the planner is dropped there) that thread's buffer pool: a second screen of
        // the same size planned from the same thread faults in no fresh pages. The distance
        // transform and the cuts on a pool of one thread beside it (not the global pool,
        // whose threads would then compete with the skeleton for the cores).
        let side = rayon::ThreadPoolBuilder::new().num_threads(1).build().map_err(|e| crate::ShapeError(format!("planner: no thread for the distance transform: {e}")))?;
        let mut other = None;
        let (sk, t_sk) = side.in_place_scope(|s| {
            s.spawn(|_| {
                let f = FeatureMap::new(&screen.blocked(), screen.width(), screen.height());
                let t_f = since(t0);
                other = Some((f, t_f, Cuts::new(&screen), since(t0)));
            });
            // The second thread's work ends well before the skeleton's: its core maps the
            // skeleton's fresh pages meanwhile (`utak_skeleton::prefault`).
            let sk = utak_skeleton::prefault::prefaulted(|| {
                utak_skeleton::prefault::skeleton_ahead(screen.width(), screen.height());
                ThesisSkeleton::new(&screen)
            });
            (sk, since(t0))
        });
        let (features, t_f, cuts, t_c) = other.expect("the scope waits for its task");
        if std::env::var_os("UTAK_SHAPE_TIMING").is_some() {
            eprintln!(
                "planner: skeleton {t_sk:.3}s | features {t_f:.3}s, cuts {:.3}s | both {:.3}s",
                t_c - t_f,
                since(t0)
            );
        }
        Ok(Planner::build(screen, features, cuts, Box::new(sk?)))
    }
    /// Prepare a screen with any skeleton.
    pub fn with_skeleton(screen: impl Into<Arc<Screen>>, skel: Box<dyn Skeletal>) -> Result<Planner> {
        let screen = screen.into();
        if skel.dims() != (screen.width(), screen.height()) {
            return fault(format!("skeleton is {:?} cells but the screen is {:?}", skel.dims(), (screen.width(), screen.height())));
        }
        let features = FeatureMap::new(&screen.blocked(), screen.width(), screen.height());
        let cuts = Cuts::new(&screen);
        Ok(Planner::build(screen, features, cuts, skel))
    }
    fn build(screen: Arc<Screen>, features: FeatureMap, cuts: Cuts, skel: Box<dyn Skeletal>) -> Planner {
        let timing = std::env::var_os("UTAK_SHAPE_TIMING").is_some();
        let t0 = std::time::Instant::now();
        let lap = |what: &str| {
            if timing {
                eprintln!("planner: {what} at {:.2} ms", 1e3 * t0.elapsed().as_secs_f64());
            }
        };
        let mut on = skel.skeletal_mask();
        // Only free cells are searched (the thesis's skeleton has no others).
        let mut cells = crate::pathgraph::cells_on(&on);
        cells.retain(|&c| {
            on[c] = screen.is_free(c);
            on[c]
        });
        fill_pinholes(&screen, &mut on, &cells);
        lap("mask");
        bridge(&screen, &mut on);
        lap("bridge");
        crate::pathgraph::thin(&screen, &mut on);
        lap("thin");
        bridge(&screen, &mut on);
        lap("bridge again");
        let cs = screen.window.cell_size();
        let mut pathgraph = PathGraph::build(&screen, &cuts, &on, &|c| features.cell_clearance(c) * cs);
        if pathgraph.cycles() > cuts.holes.len() {
            // A false hole wider than a pinhole (none seen yet): fill and thin again. The
            // pathgraph's cycles are counted for free; the fill costs passes over the screen.
            fill_false_holes(&screen, &mut on);
            crate::pathgraph::thin(&screen, &mut on);
            bridge(&screen, &mut on);
            pathgraph = PathGraph::build(&screen, &cuts, &on, &|c| features.cell_clearance(c) * cs);
            lap("false holes filled");
        }
        lap("pathgraph");
        Planner { screen, features, skel, cuts, on, pathgraph, passages: Vec::new(), extras: Vec::new(), climbs: Vec::new() }
    }
    /// Re-project every place where two objects touch on the screen `factor` times finer
    /// (IV.4.5) and let routes use the passages found there, their fine paths spliced in.
    ///
    /// ```
    /// use utak_shape::{screen::{Screen, Window}, pathfind::{Planner, Query}, P2};
    /// // Two blocks 0.4 apart: on the unit screen they share a column of cells.
    /// let a = vec![P2::new(2.0, 0.0), P2::new(5.3, 0.0), P2::new(5.3, 10.0), P2::new(2.0, 10.0)];
    /// let b = vec![P2::new(5.7, 0.0), P2::new(9.0, 0.0), P2::new(9.0, 10.0), P2::new(5.7, 10.0)];
    /// let scr = Screen::from_polygons(&[("a".into(), a), ("b".into(), b)], Window::bounds(0.0, -6.0, 11.0, 16.0, 1.0)).unwrap();
    /// let q = Query::new(P2::new(5.5, -4.0), P2::new(5.5, 14.0)).k(3);
    /// let coarse = Planner::new(scr.clone()).unwrap().find(&q).unwrap();
    /// let fine = Planner::new(scr).unwrap().with_passages(9).find(&q).unwrap();
    /// assert!(coarse[0].length > 20.0);                 // round the blocks
    /// assert!((fine[0].length - 18.0).abs() < 1e-9);    // straight through the gap
    /// ```
    pub fn with_passages(mut self, factor: usize) -> Planner {
        self.passages = crate::passage::passages(&self.screen, factor);
        let cs = self.screen.window.cell_size();
        let mut extras = Vec::new();
        let mut climbs = vec![None; self.passages.len()];
        for (index, p) in self.passages.iter().enumerate() {
            let w = self.screen.width();
            let (Some(ca), Some(cb)) = (self.climb(self.screen.index(p.from.0, p.from.1), 0.0), self.climb(self.screen.index(p.to.0, p.to.1), 0.0)) else {
                continue;
            };
            let mut len = p.length / cs;
            let mut clear = p.clearance;
            for chain in [&ca, &cb] {
                for s in chain.windows(2) {
                    len += if s[0] % w != s[1] % w && s[0] / w != s[1] / w { std::f64::consts::SQRT_2 } else { 1.0 };
                }
                for &c in chain.iter() {
                    clear = clear.min(self.features.cell_clearance(c) * cs);
                }
            }
            let mut word = Vec::new();
            let mut push = |x: i32| {
                if word.last() == Some(&-x) {
                    word.pop();
                } else {
                    word.push(x);
                }
            };
            let xy = |c: usize| (c % w, c / w);
            for s in ca.windows(2).rev() {
                if let Some(x) = self.cuts.crossing(xy(s[1]), xy(s[0])) {
                    push(x);
                }
            }
            push(self.cuts.holes.len() as i32 + 1 + index as i32);
            for s in cb.windows(2) {
                if let Some(x) = self.cuts.crossing(xy(s[0]), xy(s[1])) {
                    push(x);
                }
            }
            extras.push(Extra { a: *ca.last().unwrap(), b: *cb.last().unwrap(), len, clear, word, index });
            climbs[index] = Some((ca, cb));
        }
        self.extras = extras;
        self.climbs = climbs;
        self
    }
    /// The skeleton used.
    pub fn skeleton(&self) -> &dyn Skeletal {
        self.skel.as_ref()
    }
    /// Whether a cell is in the search graph (skeletal, or a bridge between skeleton pieces).
    pub fn is_node(&self, idx: usize) -> bool {
        self.on[idx]
    }
    /// Number of skeletal cells in the search graph.
    pub fn skeletal_cells(&self) -> usize {
        self.on.iter().filter(|&&b| b).count()
    }
    /// The cell one step from `(i, j)`, if it is free and the step is allowed.
    fn step(&self, i: i64, j: i64, di: i64, dj: i64) -> Option<usize> {
        let s = &self.screen;
        if !s.free_at(i + di, j + dj) {
            return None;
        }
        if di != 0 && dj != 0 && !s.free_at(i + di, j) && !s.free_at(i, j + dj) {
            return None;
        }
        Some(s.index((i + di) as usize, (j + dj) as usize))
    }
    /// Whether a circle of world radius `r` fits anywhere in cell `idx`.
    fn fits(&self, idx: usize, r: f64) -> bool {
        self.screen.is_free(idx) && (r <= 0.0 || self.features.cell_clearance(idx) * self.screen.window.cell_size() >= r)
    }

    /// Find up to `q.k` topologically distinct routes, best (shortest tightened) first. An
    /// empty list means the destination cannot be reached.
    pub fn find(&self, q: &Query) -> Result<Vec<Route>> {
        if q.k == 0 || q.k > 64 {
            return fault(format!("k = {} routes: ask for between 1 and 64", q.k));
        }
        if !q.radius.is_finite() || q.radius < 0.0 {
            return fault(format!("radius {} must be a finite number >= 0", q.radius));
        }
        let s = self.attach(q.start, "start", q.radius)?;
        let g = self.attach(q.goal, "goal", q.radius)?;
        let r = q.radius;
        let (Some(sc), Some(gc)) = (self.climb(s, r), self.climb(g, r)) else { return Ok(vec![]) };
        let (sn, gn) = (*sc.last().unwrap(), *gc.last().unwrap());
        let cs = self.screen.window.cell_size();
        let clear = |c: usize| self.features.cell_clearance(c) * cs;
        if q.candidates > 64 {
            return fault(format!("candidates = {}: ask for at most 64", q.candidates));
        }
        let want = if q.candidates == 0 { q.k + 3 } else { q.candidates.max(q.k) };
        let paths = self.pathgraph.search(&self.screen, &self.cuts, sn, gn, want, r, &clear, 2 * want + 2, &self.extras);
        // Every candidate is tightened to rank it; only the `k` kept are measured.
        let mut drafts: Vec<Draft> = paths
            .iter()
            .map(|mid| {
                let mut cells = Vec::with_capacity(sc.len() + mid.len() + gc.len());
                cells.extend_from_slice(&sc);
                cells.extend_from_slice(mid.get(1..).unwrap_or_default());
                cells.extend(gc.iter().rev().skip(1));
                self.draft(&cells, q)
            })
            .collect();
        drafts.sort_by(|a, b| a.length.total_cmp(&b.length));
        drafts.truncate(q.k);
        let mut routes: Vec<Route> = drafts.into_iter().map(|d| self.complete(d)).collect();
        for r in &mut routes {
            self.finish(r, q.describe);
        }
        Ok(routes)
    }

    #[doc(hidden)]
    pub fn attach(&self, p: P2, what: &str, r: f64) -> Result<usize> {
        let scr = &self.screen;
        if !p.is_finite() {
            return fault(format!("{what} ({}, {}) must be finite numbers", p.x, p.y));
        }
        let Some((i, j)) = scr.cell_of(p) else {
            return fault(format!("{what} ({}, {}) is outside the window", p.x, p.y));
        };
        if let Some(ring) = scr.cartesian.material_at(p) {
            return fault(format!("{what} ({}, {}) lies inside {}", p.x, p.y, scr.names[ring.id as usize]));
        }
        if r > 0.0 && scr.cartesian.distance(p) < r {
            return fault(format!("{what} ({}, {}): a circle of radius {r} there overlaps an obstacle", p.x, p.y));
        }
        for d in 0..=3i64 {
            for dj in -d..=d {
                for di in -d..=d {
                    if di.abs().max(dj.abs()) != d {
                        continue;
                    }
                    let (a, b) = (i as i64 + di, j as i64 + dj);
                    if !scr.free_at(a, b) {
                        continue;
                    }
                    let idx = scr.index(a as usize, b as usize);
                    let c = scr.centre(a, b);
                    if self.fits(idx, r) && scr.cartesian.segment_free(p, c) && (r <= 0.0 || scr.cartesian.segment_distance(p, c) >= r) {
                        return Ok(idx);
                    }
                }
            }
        }
        fault(format!("{what} ({}, {}): no usable free cell of the screen within 3 cells; use a finer resolution", p.x, p.y))
    }

    /// Climb the fall-line from cell `c` to the skeleton (V.3); cells in order.
    #[doc(hidden)]
    pub fn climb(&self, c: usize, r: f64) -> Option<Vec<usize>> {
        let w = self.screen.width();
        let mut chain = vec![c];
        let mut cur = c;
        loop {
            if self.on[cur] && self.fits(cur, r) {
                return Some(chain);
            }
            let (i, j) = ((cur % w) as i64, (cur / w) as i64);
            let mut best: Option<(f64, usize)> = None;
            for (di, dj) in STEPS {
                if let Some(m) = self.step(i, j, di, dj) {
                    let qm = self.skel.quench(m);
                    if self.fits(m, r) && qm > self.skel.quench(cur) && best.is_none_or(|b| qm > b.0) {
                        best = Some((qm, m));
                    }
                }
            }
            match best {
                Some((_, m)) => {
                    chain.push(m);
                    cur = m;
                }
                None => break,
            }
        }
        // A local maximum off the skeleton: walk to the nearest skeletal cell instead.
        let mut prev: HashMap<usize, usize> = HashMap::default();
        let mut queue = VecDeque::from([cur]);
        prev.insert(cur, cur);
        while let Some(x) = queue.pop_front() {
            if self.on[x] && self.fits(x, r) {
                let mut tail = vec![x];
                let mut y = x;
                while y != cur {
                    y = prev[&y];
                    tail.push(y);
                }
                tail.pop();
                tail.reverse();
                chain.extend(tail);
                return Some(chain);
            }
            let (i, j) = ((x % w) as i64, (x / w) as i64);
            for (di, dj) in STEPS {
                if let Some(m) = self.step(i, j, di, dj) {
                    if self.fits(m, r) && !prev.contains_key(&m) {
                        prev.insert(m, x);
                        queue.push_back(m);
                    }
                }
            }
        }
        None
    }

    /// A route's cells as runs of screen cells `(i, j)`, split where a passage's fine path
    /// is spliced in, and the passages spliced (index, whether forwards).
    fn runs_of(&self, cells: &[usize]) -> (Runs, Splices) {
        let scr = &self.screen;
        let mut runs: Runs = vec![Vec::with_capacity(cells.len())];
        let mut splices: Splices = Vec::new();
        let at = |c: usize| {
            let (i, j) = scr.coords(c);
            (i as i64, j as i64)
        };
        for &c in cells {
            match crate::pathgraph::marker(c) {
                Some((p, fwd)) => {
                    // Down the climb to the passage, the fine path, up the climb beyond it.
                    let (ca, cb) = self.climbs[p].as_ref().expect("passage edges have climbs");
                    let (down, up) = if fwd { (ca, cb) } else { (cb, ca) };
                    runs.last_mut().unwrap().extend(down.iter().rev().skip(1).map(|&c| at(c)));
                    splices.push((p, fwd));
                    runs.push(up[..up.len() - 1].iter().map(|&c| at(c)).collect());
                }
                None => runs.last_mut().unwrap().push(at(c)),
            }
        }
        (runs, splices)
    }

    /// Lay and tighten a route from its cells.
    fn draft(&self, cells: &[usize], q: &Query) -> Draft {
        let scr = &self.screen;
        let n = cells.len();
        // Each point laid with its cell (`usize::MAX` for the start, the goal and passages'
        // points), whose clearance is the radius of a disc round its centre known to be free
        // (for the exact tightening's first straightening).
        let centre = scr.centre_fn();
        let corners = |xy: &[(i64, i64)], pts: &mut Vec<P2>, of: &mut Vec<usize>| {
            for (k, &(i, j)) in xy.iter().enumerate() {
                // Keep only the corners of the cell chain.
                if k > 0 && k + 1 < xy.len() {
                    let (a, b) = (xy[k - 1], xy[k + 1]);
                    if (i - a.0, j - a.1) == (b.0 - i, b.1 - j) {
                        continue;
                    }
                }
                pts.push(centre(i, j));
                of.push(scr.index(i as usize, j as usize));
            }
        };
        let lay = |runs: &[Vec<(i64, i64)>], splices: &[(usize, bool)]| {
            let (mut pts, mut of) = (Vec::with_capacity(n + 2), Vec::with_capacity(n + 2));
            pts.push(q.start);
            of.push(usize::MAX);
            for (k, run) in runs.iter().enumerate() {
                corners(run, &mut pts, &mut of);
                if let Some(&(p, fwd)) = splices.get(k) {
                    let fine = &self.passages[p].points;
                    if fwd {
                        pts.extend(fine.iter().copied());
                    } else {
                        pts.extend(fine.iter().rev().copied());
                    }
                    of.resize(pts.len(), usize::MAX);
                }
            }
            pts.push(q.goal);
            of.push(usize::MAX);
            (pts, of)
        };
        let (runs, splices) = self.runs_of(cells);
        let (laid, of) = lay(&runs, &splices);
        let cs = scr.window.cell_size();
        // A hair inside the bound, against the rounding of the centres' world coordinates.
        let free = |s: usize| if of[s] == usize::MAX { 0.0 } else { self.features.centre_clearance(of[s]) * cs * (1.0 - 1e-9) };
        let cell_ok = |i: i64, j: i64| scr.free_at(i, j) && self.fits(scr.index(i as usize, j as usize), q.radius);
        let points = match (q.tighten, q.radius > 0.0) {
            (Tighten::None, _) => laid.clone(),
            (Tighten::Exact, false) => rope::tighten_exact(&rope::straighten_in_discs(&laid, free), &scr.cartesian),
            _ => {
                let cross = |a: (i64, i64), b: (i64, i64)| self.cuts.crossing((a.0 as usize, a.1 as usize), (b.0 as usize, b.1 as usize));
                lay(&runs.iter().map(|r| rope::taut_thesis(r, &cell_ok, &cross)).collect::<Vec<_>>(), &splices).0
            }
        };
        let length = rope::length(&points);
        Draft { runs, splices, laid, points, length }
    }

    /// A drafted route's cells, width and homotopy word.
    fn complete(&self, d: Draft) -> Route {
        let Draft { runs, splices, laid, points, length } = d;
        let scr = &self.screen;
        let cs = scr.window.cell_size();
        let xy: Vec<(i64, i64)> = runs.concat();
        // Euclidean, like `clearance` and the Python `Screen.quench`: the skeleton's own height
        // is the 8-connected network's, which overestimates a diagonal gap.
        let nearest = xy.iter().map(|&(i, j)| self.features.sqd[scr.index(i as usize, j as usize)]).min();
        let width = nearest.map_or(f64::INFINITY, |d| (d as f64).sqrt()) * cs;
        let mut word = Vec::new();
        let holes = self.cuts.holes.len() as i32;
        for (k, run) in runs.iter().enumerate() {
            let mut letters: Vec<i32> = run
                .windows(2)
                .filter_map(|p| self.cuts.crossing((p[0].0 as usize, p[0].1 as usize), (p[1].0 as usize, p[1].1 as usize)))
                .collect();
            if let Some(&(p, fwd)) = splices.get(k) {
                let x = holes + 1 + p as i32;
                letters.push(if fwd { x } else { -x });
            }
            for x in letters {
                if word.last() == Some(&-x) {
                    word.pop();
                } else {
                    word.push(x);
                }
            }
        }
        Route {
            cells: xy.iter().map(|&(i, j)| (i as usize, j as usize)).collect(),
            skeletal_length: rope::length(&laid),
            laid,
            length,
            points,
            clearance: f64::NAN,
            width,
            word,
            steps: Vec::new(),
        }
    }

    /// Measure a route that is kept (its clearance) and describe it when asked.
    fn finish(&self, r: &mut Route, describe: bool) {
        let scr = &self.screen;
        // A taut route mostly wraps a corner, where its clearance is 0: no need to go on.
        r.clearance = f64::INFINITY;
        for s in r.points.windows(2) {
            r.clearance = r.clearance.min(scr.cartesian.segment_distance(s[0], s[1]));
            if r.clearance == 0.0 {
                break;
            }
        }
        if describe {
            r.steps = self.describe(r);
        }
    }

    /// The description of a route this planner found (figure V.12): the objects on its left
    /// and right along the way, and its turns. What [`Planner::find`] puts in
    /// [`Route::steps`] unless the query said [`Query::describe`]`(false)`.
    ///
    /// ```
    /// use utak_shape::{pathfind::{Planner, Query}, screen::{Screen, Window}, P2};
    /// let wall = vec![P2::new(4.0, 2.0), P2::new(6.0, 2.0), P2::new(6.0, 8.0), P2::new(4.0, 8.0)];
    /// let scr = Screen::from_polygons(&[("ob1".into(), wall)], Window::bounds(0.0, 0.0, 10.0, 10.0, 1.0)).unwrap();
    /// let p = Planner::new(scr).unwrap();
    /// let q = Query::new(P2::new(1.5, 5.0), P2::new(8.5, 5.0));
    /// let quick = p.find(&q.clone().describe(false)).unwrap();
    /// assert!(quick[0].steps.is_empty());
    /// assert_eq!(p.describe(&quick[0]), p.find(&q).unwrap()[0].steps);
    /// ```
    pub fn describe(&self, r: &Route) -> Vec<Step> {
        let scr = &self.screen;
        let xy: Vec<(i64, i64)> = r.cells.iter().map(|&(i, j)| (i as i64, j as i64)).collect();
        let sides = self.sides(&xy);
        let centre = scr.centre_fn();
        let centres: Vec<P2> = xy.iter().map(|&(i, j)| centre(i, j)).collect();
        describe::describe(&sides, &centres, &r.points, 3, 1.0)
    }

    /// The nearest object on the left and on the right of each cell of a chain.
    fn sides(&self, xy: &[(i64, i64)]) -> Vec<(&str, &str)> {
        let scr = &self.screen;
        let n = xy.len();
        let mut out: Vec<(Option<u32>, Option<u32>)> = Vec::with_capacity(n);
        let mut contacts = Vec::new();
        for m in 0..n {
            let (a, b) = (xy[m.saturating_sub(2)], xy[(m + 2).min(n - 1)]);
            let d = ((b.0 - a.0) as f64, (b.1 - a.1) as f64);
            contacts.clear();
            let idx = scr.index(xy[m].0 as usize, xy[m].1 as usize);
            self.skel.contacts(idx, &mut contacts);
            // The nearest contact seen on each side (the first of equals; one seen twice
            // changes nothing), then its object: one lookup a side, not one a contact.
            let mut left: Option<(i64, (i64, i64))> = None;
            let mut right: Option<(i64, (i64, i64))> = None;
            for &c in &contacts {
                let v = (c.0 - xy[m].0, c.1 - xy[m].1);
                let side = d.0 * v.1 as f64 - d.1 * v.0 as f64;
                let dist = v.0 * v.0 + v.1 * v.1;
                let slot = if side > 0.0 { &mut left } else if side < 0.0 { &mut right } else { continue };
                if slot.is_none_or(|s| dist < s.0) {
                    *slot = Some((dist, c));
                }
            }
            let id = |s: Option<(i64, (i64, i64))>| s.map(|(_, (i, j))| scr.labels_at(i, j).first().copied().unwrap_or(VERGE));
            out.push((id(left), id(right)));
        }
        // Cells with nothing seen on a side take the nearest cell's answer along the chain.
        for side in 0..2 {
            let get = |o: &(Option<u32>, Option<u32>)| if side == 0 { o.0 } else { o.1 };
            let mut last = None;
            let mut fill = vec![None; n];
            for m in 0..n {
                last = get(&out[m]).or(last);
                fill[m] = last;
            }
            let mut next = None;
            for m in (0..n).rev() {
                next = get(&out[m]).or(next);
                if fill[m].is_none() {
                    fill[m] = next;
                }
            }
            for m in 0..n {
                if side == 0 {
                    out[m].0 = fill[m];
                } else {
                    out[m].1 = fill[m];
                }
            }
        }
        out.into_iter()
            .map(|(l, r)| (scr.names[l.unwrap_or(VERGE) as usize].as_str(), scr.names[r.unwrap_or(VERGE) as usize].as_str()))
            .collect()
    }
}

/// Free cells reachable from `from` by allowed steps, as a closure over neighbours.
fn neighbours(scr: &Screen, c: usize, mut f: impl FnMut(usize)) {
    let (i, j) = scr.coords(c);
    let (i, j) = (i as i64, j as i64);
    for (di, dj) in STEPS {
        if !scr.free_at(i + di, j + dj) {
            continue;
        }
        if di != 0 && dj != 0 && !scr.free_at(i + di, j) && !scr.free_at(i, j + dj) {
            continue;
        }
        f(scr.index((i + di) as usize, (j + dj) as usize));
    }
}

/// Add to the mask each free cell whose four side neighbours are all in it: the cells of a
/// crest that bends round a free cell within about a cell close such a loop round nothing
/// (the free region has no hole there). Looked for next to the mask's cells only, `cells`
/// (ascending).
fn fill_pinholes(scr: &Screen, on: &mut [bool], cells: &[usize]) {
    let (w, h) = (scr.width(), scr.height());
    let mut holes = Vec::new();
    for &m in cells {
        // A pinhole has a mask cell to its west: look east of each mask cell.
        let (i, j) = (m % w + 1, m / w);
        if i + 1 >= w || j == 0 || j + 1 >= h {
            continue;
        }
        let c = m + 1;
        if !on[c] && scr.is_free(c) && on[c + 1] && on[c - w] && on[c + w] {
            holes.push(c);
        }
    }
    for c in holes {
        on[c] = true;
    }
}

/// Add to the mask every cell it encloses that no obstacle cell (nor the screen's edge) can
/// reach by side steps outside the mask: a hole of the mask round free cells only, which the
/// free region does not have.
fn fill_false_holes(scr: &Screen, on: &mut [bool]) {
    let (w, h) = (scr.width(), scr.height());
    let mut reached = vec![false; on.len()];
    let mut stack: Vec<usize> = Vec::new();
    for c in 0..on.len() {
        let (i, j) = (c % w, c / w);
        if !on[c] && (!scr.is_free(c) || i == 0 || j == 0 || i + 1 == w || j + 1 == h) {
            reached[c] = true;
            stack.push(c);
        }
    }
    while let Some(c) = stack.pop() {
        let (i, j) = (c % w, c / w);
        let side = [(i > 0).then(|| c - 1), (i + 1 < w).then(|| c + 1), (j > 0).then(|| c - w), (j + 1 < h).then(|| c + w)];
        for m in side.into_iter().flatten() {
            if !on[m] && !reached[m] {
                reached[m] = true;
                stack.push(m);
            }
        }
    }
    for c in 0..on.len() {
        if !reached[c] {
            on[c] = true;
        }
    }
}

/// Make the skeleton of every connected free region connected. Pieces are taken from the
/// smallest up; each is joined, by the shortest chain of free cells found by breadth-first
/// search, to the nearest cell of a larger piece (a spur the ridge test broke off near a
/// corner, or a piece of ridge past a gap). The largest piece of each free region finds no
/// larger one and stays as it is; the search then covers that region once.
fn bridge(scr: &Screen, on: &mut [bool]) {
    if one_piece(scr, on) {
        return;
    }
    // Maps over the mask's cells and the cells searched, not arrays over the screen: on a
    // 4096² screen three such arrays were 200 MB of fresh pages per call.
    let mut comp: HashMap<usize, u32> = HashMap::default();
    let mut members: Vec<Vec<usize>> = Vec::new();
    let mut stack = Vec::new();
    for s in crate::pathgraph::cells_on(on) {
        if comp.contains_key(&s) {
            continue;
        }
        let id = members.len() as u32;
        let mut cells = vec![s];
        comp.insert(s, id);
        stack.push(s);
        while let Some(c) = stack.pop() {
            neighbours(scr, c, |m| {
                if on[m] && !comp.contains_key(&m) {
                    comp.insert(m, id);
                    cells.push(m);
                    stack.push(m);
                }
            });
        }
        members.push(cells);
    }
    // Rank: size, then id; a piece joins any piece of higher rank.
    let rank: Vec<(usize, u32)> = members.iter().enumerate().map(|(k, m)| (m.len(), k as u32)).collect();
    let mut order: Vec<usize> = (0..members.len()).collect();
    order.sort_by_key(|&k| rank[k]);
    // Breadth-first search from each piece: the cell each searched cell was reached from.
    let mut prev: HashMap<usize, usize> = HashMap::default();
    for &k in order.iter().take(order.len().saturating_sub(1)) {
        prev.clear();
        let mut queue: VecDeque<usize> = VecDeque::new();
        for &c in &members[k] {
            prev.insert(c, c);
            queue.push_back(c);
        }
        let mut hit = None;
        while let Some(c) = queue.pop_front() {
            if on[c] && comp[&c] != k as u32 && rank[comp[&c] as usize] > rank[k] {
                hit = Some(c);
                break;
            }
            neighbours(scr, c, |m| {
                prev.entry(m).or_insert_with(|| {
                    queue.push_back(m);
                    c
                });
            });
        }
        if let Some(mut c) = hit {
            // The joined piece takes the rank of the piece it reached.
            let into = comp[&c];
            while prev[&c] != c {
                c = prev[&c];
                on[c] = true;
                comp.insert(c, into);
            }
            for &m in &members[k] {
                comp.insert(m, into);
            }
            let moved = std::mem::take(&mut members[k]);
            members[into as usize].extend(moved);
        }
    }
}

/// Whether the mask's cells are one piece by the search's steps (a screen's skeleton nearly
/// always is: then [`bridge`] has nothing to do, and finds that without maps).
fn one_piece(scr: &Screen, on: &[bool]) -> bool {
    let ix = crate::cellindex::CellIndex::new(on);
    let cells = ix.cells();
    if cells.is_empty() {
        return true;
    }
    let mut seen = vec![false; cells.len()];
    let mut stack = vec![0u32];
    seen[0] = true;
    let mut reached = 1;
    let mut nb = Vec::new();
    while let Some(k) = stack.pop() {
        crate::pathgraph::neighbours(scr, on, cells[k as usize] as usize, &mut nb);
        for &m in &nb {
            let n = ix.index(m).expect("a neighbour on the mask is numbered");
            if !seen[n as usize] {
                seen[n as usize] = true;
                reached += 1;
                stack.push(n);
            }
        }
    }
    reached == cells.len()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::screen::Window;

    /// A 12x9 room with one 2x2 block at cells (2..4, 3..5).
    fn room() -> Screen {
        let block = vec![P2::new(2.0, 3.0), P2::new(4.0, 3.0), P2::new(4.0, 5.0), P2::new(2.0, 5.0)];
        Screen::from_polygons(&[("block".into(), block)], Window::bounds(0.0, 0.0, 12.0, 9.0, 1.0)).unwrap()
    }

    /// The cells of the ring of cells round the rectangle `i0..=i1 x j0..=j1`.
    fn ring(scr: &Screen, on: &mut [bool], (i0, i1, j0, j1): (usize, usize, usize, usize)) {
        for j in j0..=j1 {
            for i in i0..=i1 {
                if i == i0 || i == i1 || j == j0 || j == j1 {
                    on[scr.index(i, j)] = true;
                }
            }
        }
    }

    #[test]
    fn false_holes_are_filled_and_holes_round_obstacles_kept() {
        let scr = room();
        assert!(!scr.is_free(scr.index(2, 3)) && scr.is_free(scr.index(8, 4)));
        let mut on = vec![false; scr.width() * scr.height()];
        ring(&scr, &mut on, (1, 4, 2, 5)); // round the block
        ring(&scr, &mut on, (6, 9, 2, 5)); // round four free cells
        let before = on.clone();
        fill_false_holes(&scr, &mut on);
        for j in 0..scr.height() {
            for i in 0..scr.width() {
                let c = scr.index(i, j);
                let inside_free_ring = (7..=8).contains(&i) && (3..=4).contains(&j);
                assert_eq!(on[c], before[c] || inside_free_ring, "cell ({i}, {j})");
            }
        }
    }

    #[test]
    fn bridge_joins_pieces_and_one_piece_sees_it() {
        let scr = room();
        let mut on = vec![false; scr.width() * scr.height()];
        for i in 6..10 {
            on[scr.index(i, 1)] = true; // one piece along row 1
            on[scr.index(i, 7)] = true; // and another along row 7
        }
        let before = on.clone();
        assert!(!one_piece(&scr, &on));
        bridge(&scr, &mut on);
        assert!(one_piece(&scr, &on));
        assert!((0..on.len()).all(|c| !before[c] || on[c]), "bridging only adds cells");
        assert!((0..on.len()).all(|c| !on[c] || scr.is_free(c)), "over free cells");
        let mut again = on.clone();
        bridge(&scr, &mut again);
        assert_eq!(again, on, "one piece: nothing to do");
    }

    #[test]
    fn a_diagonal_between_two_obstacle_cells_is_no_step() {
        // Cells (3, 5) and (4, 6): diagonal neighbours whose two side cells, (4, 5) and
        // (3, 6), are obstacles. The search may not squeeze through, so they are two pieces.
        let a = vec![P2::new(4.0, 5.0), P2::new(5.0, 5.0), P2::new(5.0, 6.0), P2::new(4.0, 6.0)];
        let b = vec![P2::new(3.0, 6.0), P2::new(4.0, 6.0), P2::new(4.0, 7.0), P2::new(3.0, 7.0)];
        let scr = Screen::from_polygons(&[("a".into(), a), ("b".into(), b)], Window::bounds(0.0, 0.0, 12.0, 9.0, 1.0)).unwrap();
        let mut on = vec![false; scr.width() * scr.height()];
        on[scr.index(3, 5)] = true;
        on[scr.index(4, 6)] = true;
        assert!(!scr.is_free(scr.index(4, 5)) && !scr.is_free(scr.index(3, 6)));
        assert!(!one_piece(&scr, &on));
        on[scr.index(4, 6)] = false;
        on[scr.index(4, 4)] = true; // (3, 5)-(4, 4): side cell (3, 4) is free
        assert!(one_piece(&scr, &on));
    }

    #[test]
    fn pinholes_are_filled() {
        let scr = room();
        let mut on = vec![false; scr.width() * scr.height()];
        ring(&scr, &mut on, (6, 8, 5, 7)); // round the free cell (7, 6)
        ring(&scr, &mut on, (1, 4, 2, 5)); // round the block: two obstacle cells wide, kept
        let before = on.clone();
        fill_pinholes(&scr, &mut on, &crate::pathgraph::cells_on(&before));
        let filled: Vec<usize> = (0..on.len()).filter(|&c| on[c] != before[c]).collect();
        assert_eq!(filled, vec![scr.index(7, 6)]);
    }
}
