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
//! obstacle) are skipped, with `k + 2` spare labels per cell to make room for the simple ones. Routes are then tightened ([`crate::rope`]) and
//! sorted by tightened length.
//!
//! A circle of radius `r` (V.4.1.1) may use only cells every point of which is at least `r`
//! from every obstacle cell, by a conservative bound on the quench ([`FeatureMap::cell_clearance`]);
//! its route is relaxed on those cells by the thesis's method, so its centre path keeps its
//! clearance.

use crate::describe::{self, Step};
use crate::distance::FeatureMap;
use crate::homotopy::{Cuts, Words};
use crate::passage::Passage;
use crate::rope;
use crate::screen::{Screen, VERGE};
use crate::skeletal::{FeatureSkeleton, Skeletal};
use crate::{fault, Result};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap, VecDeque};
use std::sync::Arc;
use utak_tabletop::geom::P2;

/// How a route is tightened.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tighten {
    /// Not at all: the rope laid along the skeletal cells.
    None,
    /// The thesis's relaxation on the screen ([`rope::relax_thesis`]).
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
}

impl Query {
    /// One route for a point, tightened exactly.
    pub fn new(start: P2, goal: P2) -> Query {
        Query { start, goal, k: 1, radius: 0.0, tighten: Tighten::Exact }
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
    /// Choose the tightening.
    pub fn tighten(mut self, t: Tighten) -> Query {
        self.tighten = t;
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
    /// Least quench along the route's cells (world): half the narrowest passage's width.
    pub width: f64,
    /// The homotopy word (signed hole numbers, reduced).
    pub word: Vec<i32>,
    /// The description in the world's terms.
    pub steps: Vec<Step>,
}

impl Route {
    /// The description as one line (figure V.12).
    pub fn description(&self) -> String {
        describe::text(&self.steps)
    }
}

#[derive(Clone, Copy, Debug)]
struct Edge {
    to: u32,
    len: f64,
    letter: i32,
    passage: u32,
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
    node: Vec<u32>,
    cell: Vec<u32>,
    adj_start: Vec<u32>,
    adj: Vec<Edge>,
    /// Passages found by re-projection where objects touch ([`crate::passage`]).
    pub passages: Vec<Passage>,
}

impl Planner {
    /// Prepare a screen with the stand-in skeleton ([`FeatureSkeleton`]).
    pub fn new(screen: impl Into<Arc<Screen>>) -> Planner {
        let screen = screen.into();
        let features = FeatureMap::new(&screen.blocked(), screen.width(), screen.height());
        let sk = FeatureSkeleton::from_features(&screen, features.clone(), 0.35);
        Planner::build(screen, features, Box::new(sk))
    }
    /// Prepare a screen with the thesis's SKEL-3 skeleton ([`crate::skeletal::ThesisSkeleton`]).
    pub fn thesis(screen: impl Into<Arc<Screen>>) -> Result<Planner> {
        let screen = screen.into();
        let sk = crate::skeletal::ThesisSkeleton::new(&screen)?;
        Planner::with_skeleton(screen, Box::new(sk))
    }
    /// Prepare a screen with any skeleton.
    pub fn with_skeleton(screen: impl Into<Arc<Screen>>, skel: Box<dyn Skeletal>) -> Result<Planner> {
        let screen = screen.into();
        if skel.dims() != (screen.width(), screen.height()) {
            return fault(format!("skeleton is {:?} cells but the screen is {:?}", skel.dims(), (screen.width(), screen.height())));
        }
        let features = FeatureMap::new(&screen.blocked(), screen.width(), screen.height());
        Ok(Planner::build(screen, features, skel))
    }
    fn build(screen: Arc<Screen>, features: FeatureMap, skel: Box<dyn Skeletal>) -> Planner {
        let cuts = Cuts::new(&screen);
        let (w, h) = (screen.width(), screen.height());
        let mut on: Vec<bool> = (0..w * h).map(|idx| screen.is_free(idx) && skel.is_skeletal(idx)).collect();
        bridge(&screen, &mut on);
        let mut node = vec![u32::MAX; w * h];
        let mut cell = Vec::new();
        for idx in 0..w * h {
            if on[idx] {
                node[idx] = cell.len() as u32;
                cell.push(idx as u32);
            }
        }
        let mut p = Planner { screen, features, skel, cuts, node, cell, adj_start: vec![0], adj: Vec::new(), passages: Vec::new() };
        for n in 0..p.cell.len() {
            let c = p.cell[n] as usize;
            let (i, j) = ((c % w) as i64, (c / w) as i64);
            for (di, dj) in STEPS {
                if let Some(m) = p.step(i, j, di, dj) {
                    if p.node[m] != u32::MAX {
                        let len = if di != 0 && dj != 0 { std::f64::consts::SQRT_2 } else { 1.0 };
                        let letter = p.cuts.crossing((i as usize, j as usize), (m % w, m / w)).unwrap_or(0);
                        p.adj.push(Edge { to: p.node[m], len, letter, passage: u32::MAX });
                    }
                }
            }
            p.adj_start.push(p.adj.len() as u32);
        }
        p
    }
    /// The skeleton used.
    pub fn skeleton(&self) -> &dyn Skeletal {
        self.skel.as_ref()
    }
    /// Whether a cell is in the search graph (skeletal, or a bridge between skeleton pieces).
    pub fn is_node(&self, idx: usize) -> bool {
        self.node[idx] != u32::MAX
    }
    /// Number of skeletal cells in the search graph.
    pub fn skeletal_cells(&self) -> usize {
        self.cell.len()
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
        let (sn, gn) = (self.node[*sc.last().unwrap()], self.node[*gc.last().unwrap()]);
        let paths = self.search(sn, gn, q.k, r);
        let mut routes = Vec::new();
        for nodes in paths {
            let mut cells: Vec<usize> = sc.clone();
            let mut k = 0;
            while k + 1 < nodes.len() {
                let (a, b) = (nodes[k], nodes[k + 1]);
                cells.push(self.cell[b as usize] as usize);
                let _ = a;
                k += 1;
            }
            cells.extend(gc.iter().rev().skip(1));
            routes.push(self.route(cells, q)?);
        }
        routes.sort_by(|a, b| a.length.total_cmp(&b.length));
        Ok(routes)
    }

    fn attach(&self, p: P2, what: &str, r: f64) -> Result<usize> {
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
    fn climb(&self, c: usize, r: f64) -> Option<Vec<usize>> {
        let w = self.screen.width();
        let mut chain = vec![c];
        let mut cur = c;
        loop {
            if self.node[cur] != u32::MAX && self.fits(cur, r) {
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
        let mut prev: HashMap<usize, usize> = HashMap::new();
        let mut queue = VecDeque::from([cur]);
        prev.insert(cur, cur);
        while let Some(x) = queue.pop_front() {
            if self.node[x] != u32::MAX && self.fits(x, r) {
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

    /// The k best skeletal node paths of distinct words from `s` to `t`.
    fn search(&self, s: u32, t: u32, k: usize, r: f64) -> Vec<Vec<u32>> {
        let w = self.screen.width();
        let xy = |n: u32| {
            let c = self.cell[n as usize] as usize;
            ((c % w) as f64, (c / w) as f64)
        };
        let (tx, ty) = xy(t);
        let h = |n: u32| {
            let (x, y) = xy(n);
            (x - tx).hypot(y - ty)
        };
        let mut words = Words::new();
        // Labels: (node, word, g, previous label).
        let mut labels: Vec<(u32, u32, f64, u32)> = vec![(s, Words::EMPTY, 0.0, u32::MAX)];
        let mut count: HashMap<u32, usize> = HashMap::new();
        let mut settled: std::collections::HashSet<(u32, u32)> = Default::default();
        let mut best: HashMap<(u32, u32), f64> = HashMap::new();
        let mut heap = BinaryHeap::new();
        heap.push(Reverse((h(s).to_bits(), 0u32)));
        let mut found = Vec::new();
        // Routes that wind round an obstacle (revisit a cell) are distinct classes too, but no
        // one wants them: they are skipped, and k + 2 spare labels per cell make room for the
        // simple routes behind them.
        let cap = 2 * k + 2;
        while let Some(Reverse((_, li))) = heap.pop() {
            let (n, wd, g, _) = labels[li as usize];
            if settled.contains(&(n, wd)) || count.get(&n).copied().unwrap_or(0) >= cap {
                continue;
            }
            settled.insert((n, wd));
            *count.entry(n).or_insert(0) += 1;
            if n == t && self.simple(&labels, li) {
                found.push(li);
                if found.len() == k {
                    break;
                }
            }
            for e in &self.adj[self.adj_start[n as usize] as usize..self.adj_start[n as usize + 1] as usize] {
                if !self.fits(self.cell[e.to as usize] as usize, r) {
                    continue;
                }
                let nw = if e.letter != 0 { words.push(wd, e.letter) } else { wd };
                let key = (e.to, nw);
                if settled.contains(&key) || count.get(&e.to).copied().unwrap_or(0) >= cap {
                    continue;
                }
                let ng = g + e.len;
                if best.get(&key).is_some_and(|&b| b <= ng) {
                    continue;
                }
                best.insert(key, ng);
                labels.push((e.to, nw, ng, li));
                heap.push(Reverse(((ng + h(e.to)).to_bits(), (labels.len() - 1) as u32)));
                let _ = e.passage;
            }
        }
        found
            .into_iter()
            .map(|mut li| {
                let mut path = Vec::new();
                while li != u32::MAX {
                    path.push(labels[li as usize].0);
                    li = labels[li as usize].3;
                }
                path.reverse();
                path
            })
            .collect()
    }

    /// Whether the label's path visits each skeletal cell once.
    fn simple(&self, labels: &[(u32, u32, f64, u32)], mut li: u32) -> bool {
        let mut seen = std::collections::HashSet::new();
        while li != u32::MAX {
            if !seen.insert(labels[li as usize].0) {
                return false;
            }
            li = labels[li as usize].3;
        }
        true
    }

    /// Assemble, tighten and describe a route from its cells.
    fn route(&self, cells: Vec<usize>, q: &Query) -> Result<Route> {
        let scr = &self.screen;
        let w = scr.width();
        let xy: Vec<(i64, i64)> = cells.iter().map(|&c| ((c % w) as i64, (c / w) as i64)).collect();
        let lay = |xy: &[(i64, i64)]| {
            let mut pts = vec![q.start];
            for (k, &(i, j)) in xy.iter().enumerate() {
                // Keep only the corners of the cell chain.
                if k > 0 && k + 1 < xy.len() {
                    let (a, b) = (xy[k - 1], xy[k + 1]);
                    if (i - a.0, j - a.1) == (b.0 - i, b.1 - j) {
                        continue;
                    }
                }
                pts.push(scr.centre(i, j));
            }
            pts.push(q.goal);
            pts
        };
        let laid = lay(&xy);
        let cell_ok = |i: i64, j: i64| scr.free_at(i, j) && self.fits(scr.index(i as usize, j as usize), q.radius);
        let points = match (q.tighten, q.radius > 0.0) {
            (Tighten::None, _) => laid.clone(),
            (Tighten::Exact, false) => rope::tighten_exact(&laid, &scr.cartesian),
            _ => lay(&rope::relax_thesis(&xy, &cell_ok)),
        };
        let mut clearance = f64::INFINITY;
        for seg in points.windows(2) {
            clearance = clearance.min(scr.cartesian.segment_distance(seg[0], seg[1]));
        }
        let width = cells.iter().map(|&c| self.skel.quench(c)).fold(f64::INFINITY, f64::min) * scr.window.cell_size();
        let mut word = Vec::new();
        for p in xy.windows(2) {
            if let Some(x) = self.cuts.crossing((p[0].0 as usize, p[0].1 as usize), (p[1].0 as usize, p[1].1 as usize)) {
                if word.last() == Some(&-x) {
                    word.pop();
                } else {
                    word.push(x);
                }
            }
        }
        let sides = self.sides(&xy);
        let centres: Vec<P2> = xy.iter().map(|&(i, j)| scr.centre(i, j)).collect();
        let steps = describe::describe(&sides, &centres, &points, 3, 1.0);
        Ok(Route {
            cells: xy.iter().map(|&(i, j)| (i as usize, j as usize)).collect(),
            skeletal_length: rope::length(&laid),
            laid,
            length: rope::length(&points),
            points,
            clearance,
            width,
            word,
            steps,
        })
    }

    /// The nearest object on the left and on the right of each cell of a chain.
    fn sides(&self, xy: &[(i64, i64)]) -> Vec<(String, String)> {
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
            let (mut left, mut right): (Option<(f64, u32)>, Option<(f64, u32)>) = (None, None);
            for &(ci, cj) in &contacts {
                let v = ((ci - xy[m].0) as f64, (cj - xy[m].1) as f64);
                let side = d.0 * v.1 - d.1 * v.0;
                let dist = v.0.hypot(v.1);
                let id = scr.labels_at(ci, cj).first().copied().unwrap_or(VERGE);
                let slot = if side > 0.0 { &mut left } else if side < 0.0 { &mut right } else { continue };
                if slot.is_none_or(|s| dist < s.0) {
                    *slot = Some((dist, id));
                }
            }
            out.push((left.map(|x| x.1), right.map(|x| x.1)));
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
            .map(|(l, r)| (scr.names[l.unwrap_or(VERGE) as usize].clone(), scr.names[r.unwrap_or(VERGE) as usize].clone()))
            .collect()
    }
}

/// Free cells reachable from `from` by allowed steps, as a closure over neighbours.
fn neighbours(scr: &Screen, c: usize, mut f: impl FnMut(usize)) {
    let w = scr.width();
    let (i, j) = ((c % w) as i64, (c / w) as i64);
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

/// Make the skeleton of every connected free region connected: in each region the largest
/// skeleton component is kept as the trunk and every other piece (a spur the ridge test broke
/// off near a corner, or a piece of ridge past a gap) is joined to it by the shortest chain
/// of free cells, found by breadth-first search from the piece.
fn bridge(scr: &Screen, on: &mut [bool]) {
    let n = on.len();
    let mut region = vec![u32::MAX; n];
    let mut stack = Vec::new();
    let mut nr = 0;
    for s in 0..n {
        if !scr.is_free(s) || region[s] != u32::MAX {
            continue;
        }
        region[s] = nr;
        stack.push(s);
        while let Some(c) = stack.pop() {
            neighbours(scr, c, |m| {
                if region[m] == u32::MAX {
                    region[m] = nr;
                    stack.push(m);
                }
            });
        }
        nr += 1;
    }
    let mut comp = vec![u32::MAX; n];
    let mut members: Vec<Vec<usize>> = Vec::new();
    for s in 0..n {
        if !on[s] || comp[s] != u32::MAX {
            continue;
        }
        let id = members.len() as u32;
        let mut cells = vec![s];
        comp[s] = id;
        stack.push(s);
        while let Some(c) = stack.pop() {
            neighbours(scr, c, |m| {
                if on[m] && comp[m] == u32::MAX {
                    comp[m] = id;
                    cells.push(m);
                    stack.push(m);
                }
            });
        }
        members.push(cells);
    }
    let mut trunk: HashMap<u32, u32> = HashMap::new();
    for (k, cells) in members.iter().enumerate() {
        let r = region[cells[0]];
        let t = trunk.entry(r).or_insert(k as u32);
        if members[*t as usize].len() < cells.len() {
            *t = k as u32;
        }
    }
    // Pieces joined to their trunk take its id, so later pieces may join through them.
    let mut joined: Vec<bool> = (0..members.len()).map(|k| trunk.get(&region[members[k][0]]) == Some(&(k as u32))).collect();
    let mut prev: HashMap<usize, usize> = HashMap::new();
    for k in 0..members.len() {
        if joined[k] {
            continue;
        }
        prev.clear();
        let mut queue: VecDeque<usize> = VecDeque::new();
        for &c in &members[k] {
            prev.insert(c, c);
            queue.push_back(c);
        }
        let mut hit = None;
        while let Some(c) = queue.pop_front() {
            if on[c] && comp[c] != k as u32 && joined[comp[c] as usize] {
                hit = Some(c);
                break;
            }
            neighbours(scr, c, |m| {
                if let std::collections::hash_map::Entry::Vacant(e) = prev.entry(m) {
                    e.insert(c);
                    queue.push_back(m);
                }
            });
        }
        if let Some(mut c) = hit {
            while prev[&c] != c {
                c = prev[&c];
                if !on[c] {
                    on[c] = true;
                    comp[c] = k as u32;
                }
            }
        }
        joined[k] = true;
    }
}

#[doc(hidden)]
impl Planner {
    /// Debugging aid: whether start and goal climbed, and their skeletal nodes.
    pub fn debug_attach(&self, q: &Query) -> (Option<usize>, Option<usize>) {
        let s = self.attach(q.start, "start", q.radius).unwrap();
        let g = self.attach(q.goal, "goal", q.radius).unwrap();
        (self.climb(s, q.radius).map(|c| *c.last().unwrap()), self.climb(g, q.radius).map(|c| *c.last().unwrap()))
    }
    /// Debugging aid: skeleton components (by BFS on the search graph) of every node.
    pub fn debug_components(&self) -> Vec<u32> {
        let n = self.cell.len();
        let mut comp = vec![u32::MAX; n];
        let mut c = 0;
        for s in 0..n {
            if comp[s] != u32::MAX { continue; }
            let mut st = vec![s];
            comp[s] = c;
            while let Some(x) = st.pop() {
                for e in &self.adj[self.adj_start[x] as usize..self.adj_start[x + 1] as usize] {
                    if comp[e.to as usize] == u32::MAX { comp[e.to as usize] = c; st.push(e.to as usize); }
                }
            }
            c += 1;
        }
        comp
    }
}
