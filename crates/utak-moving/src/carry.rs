//! The carry search: the sum object (Utak and the held object) moves through its
//! configuration space `(x, y, theta)` by pushes of one lattice step in the eight compass
//! directions and turns of one angle step about Utak, and changes grasp by letting go,
//! walking and holding again. A weighted A* over that lattice, lazy in its checks: a state's
//! incoming motion is tested (with the simulator's own contact computations, [`Probe`]) only
//! when the state is taken from the queue, so the plan found is one TABLETOP accepts.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::f64::consts::FRAC_PI_4;
use std::time::Instant;

use rustc_hash::FxHashMap;
use utak_tabletop::geom::P2;
use utak_tabletop::probe::Probe;

use crate::goal::{DistanceMap, Goal, Ord64};
use crate::grasp::{hold_direction, GraspPoint};
use crate::plan::Step;
use crate::walk::{advance, bearing, walk};

/// One resolution of the lattice.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Level {
    /// Translation step.
    pub step: f64,
    /// Angle steps in a full turn.
    pub turns: u32,
}

impl Level {
    pub(crate) fn dtheta(&self) -> f64 {
        std::f64::consts::TAU / self.turns as f64
    }
}

/// The object's pose at the start of planning and the things the search reads.
pub(crate) struct Frame {
    /// Rotation and offset of the body at the start.
    pub theta0: f64,
    pub off0: P2,
    /// The body's centre (its base's vertex mean).
    pub centre: P2,
}

impl Frame {
    /// Rotation and offset of the body when held at grasp `g` (a point of the start pose)
    /// with Utak at `u`, turned `alpha` clockwise from the start.
    pub(crate) fn pose(&self, g: P2, u: P2, alpha: f64) -> (f64, P2) {
        let reference = u + (self.centre + self.off0 - g).rotated_cw(alpha);
        (self.theta0 + alpha, reference - self.centre)
    }
    /// Where the object's reference point is then.
    pub(crate) fn reference(&self, g: P2, u: P2, alpha: f64) -> P2 {
        u + (self.centre + self.off0 - g).rotated_cw(alpha)
    }
}

/// How a state was reached.
#[derive(Clone, Debug)]
enum Edge {
    /// A first grasp, after a walk (its steps are the start's).
    Start(usize),
    Push(u8),
    Turn(i8),
    /// Let go, walk, hold: the walk's steps and hold direction once checked.
    Regrasp(Option<(Vec<Step>, f64)>),
}

#[derive(Clone, Debug)]
struct Node {
    grasp: usize,
    u: P2,
    turns: i32,
    g: f64,
    parent: u32,
    edge: Edge,
}

/// A way to begin: walk, then hold at grasp `grasp`.
#[derive(Clone, Debug)]
pub(crate) struct Start {
    pub grasp: usize,
    /// The walk to the grasp point.
    pub steps: Vec<Step>,
    /// Its length.
    pub cost: f64,
    /// The hold's direction (None when Utak already holds the object there).
    pub hold: Option<f64>,
}

/// What the search found: the object's motion and the final pose closing steps.
pub(crate) struct Found {
    pub steps: Vec<Step>,
    pub length: f64,
    pub grasps: usize,
    pub walk: f64,
}

pub(crate) struct Search<'a> {
    pub probe: &'a mut Probe,
    pub frame: Frame,
    pub grasps: &'a [GraspPoint],
    pub starts: &'a [Start],
    pub goal: &'a Goal,
    pub map: &'a DistanceMap,
    pub weight: f64,
    pub regrasp_cost: f64,
    pub max_expansions: usize,
    pub deadline: Option<Instant>,
    pub expanded: usize,
}

/// The eight push directions: (dx, dy) in lattice steps, direction index n at n * 45 degrees.
const PUSHES: [(i32, i32); 8] = [(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)];

/// Why a search ended without a plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Exhausted {
    /// Every reachable lattice state was tried.
    Space,
    /// The expansion budget or the deadline ran out.
    Budget,
}

impl Search<'_> {
    fn alpha(&self, lv: Level, turns: i32) -> f64 {
        turns as f64 * lv.dtheta()
    }

    fn carry(&mut self, lv: Level, n: &Node) {
        let a = self.alpha(lv, n.turns);
        let (theta, off) = self.frame.pose(self.grasps[n.grasp].at, n.u, a);
        self.probe.carry(theta, off, n.u);
    }

    fn heuristic(&self, lv: Level, grasp: usize, u: P2, turns: i32) -> f64 {
        let a = self.alpha(lv, turns);
        let r = self.frame.reference(self.grasps[grasp].at, u, a);
        let mut h = self.map.at(r);
        if let Goal::Pose { theta, .. } = *self.goal {
            let err = angle_gap(self.frame.theta0 + a, theta);
            h += err * self.grasps[grasp].radius;
        }
        h
    }

    fn key(&self, lv: Level, grasp: usize, u: P2, turns: i32) -> (u32, i32, i32, u32) {
        let g = self.grasps[grasp].at;
        let q = |v: f64| (v / lv.step).round() as i32;
        (grasp as u32, q(u.x - g.x), q(u.y - g.y), turns.rem_euclid(lv.turns as i32) as u32)
    }

    /// Test the motion into `nodes[id]` from its parent; for a regrasp, find the walk and the
    /// hold (and raise the cost to the walk's length). False when TABLETOP would not allow it.
    fn verify(&mut self, lv: Level, nodes: &mut [Node], id: usize) -> bool {
        let n = nodes[id].clone();
        let p = nodes[n.parent as usize].clone();
        match n.edge {
            Edge::Start(_) => true,
            Edge::Push(d) => {
                self.carry(lv, &p);
                let (dx, dy) = PUSHES[d as usize];
                let len = lv.step * ((dx * dx + dy * dy) as f64).sqrt();
                self.probe.pushto_clear(len, d as f64 * FRAC_PI_4)
            }
            Edge::Turn(s) => {
                self.carry(lv, &p);
                self.probe.turn_clear(s as f64 * lv.dtheta())
            }
            Edge::Regrasp(Some(_)) => true,
            Edge::Regrasp(None) => {
                let a = self.alpha(lv, p.turns);
                let (theta, off) = self.frame.pose(self.grasps[p.grasp].at, p.u, a);
                self.probe.rest(theta, off, p.u);
                let Some((steps, end, len)) = walk(self.probe, p.u, n.u) else {
                    return false;
                };
                let Some(dir) = hold_direction(self.probe, end) else {
                    return false;
                };
                nodes[id].u = end;
                nodes[id].g = p.g + self.regrasp_cost + len;
                nodes[id].edge = Edge::Regrasp(Some((steps, dir)));
                true
            }
        }
    }

    /// Closing moves from a verified state to the goal, if it is reached or (for a pose) one
    /// turn and one push away.
    fn close(&mut self, lv: Level, n: &Node) -> Option<Vec<Step>> {
        self.carry(lv, n);
        match *self.goal {
            Goal::Region(_) => {
                let k = self.probe.object();
                self.goal.holds_polygon(self.probe.view().bodies()[k].current()).then(Vec::new)
            }
            Goal::Pose { x, y, theta } => {
                let g = self.grasps[n.grasp].at;
                let a = self.alpha(lv, n.turns);
                let here = self.frame.reference(g, n.u, a);
                let target = P2::new(x, y);
                let turn = wrap(theta - (self.frame.theta0 + a));
                if (here - target).norm() > lv.step || turn.abs() > lv.dtheta() {
                    return None;
                }
                let mut steps = Vec::new();
                if turn != 0.0 {
                    if !self.probe.turn_clear(turn) {
                        return None;
                    }
                    steps.push(Step::Turn(turn));
                    let (th, off) = self.frame.pose(g, n.u, a + turn);
                    self.probe.carry(th, off, n.u);
                }
                let v = target - self.frame.reference(g, n.u, a + turn);
                if v.norm() > 1e-12 {
                    let dir = bearing(v);
                    if !self.probe.pushto_clear(v.norm(), dir) {
                        return None;
                    }
                    steps.push(Step::Pushto(v.norm(), dir));
                }
                Some(steps)
            }
        }
    }

    /// Run the search at one resolution.
    pub(crate) fn run(&mut self, lv: Level, regrasp: bool) -> Result<Found, Exhausted> {
        let mut nodes: Vec<Node> = Vec::new();
        let mut open: BinaryHeap<(Reverse<Ord64>, Reverse<u32>)> = BinaryHeap::new();
        let mut closed: FxHashMap<(u32, i32, i32, u32), ()> = FxHashMap::default();
        let mut best_g: FxHashMap<(u32, i32, i32, u32), f64> = FxHashMap::default();
        for (s, st) in self.starts.iter().enumerate() {
            let u = self.grasps[st.grasp].at;
            nodes.push(Node { grasp: st.grasp, u, turns: 0, g: st.cost, parent: nodes.len() as u32, edge: Edge::Start(s) });
            let f = st.cost + self.weight * self.heuristic(lv, st.grasp, u, 0);
            open.push((Reverse(Ord64(f)), Reverse(nodes.len() as u32 - 1)));
        }
        let dt = lv.dtheta();
        let mut budget_hit = false;
        while let Some((_, Reverse(id))) = open.pop() {
            let id = id as usize;
            let key = self.key(lv, nodes[id].grasp, nodes[id].u, nodes[id].turns);
            if closed.contains_key(&key) {
                continue;
            }
            if self.expanded >= self.max_expansions || self.deadline.is_some_and(|d| Instant::now() >= d) {
                budget_hit = true;
                break;
            }
            let pre = nodes[id].g;
            if !self.verify(lv, &mut nodes, id) {
                continue;
            }
            if nodes[id].g > pre + 1e-12 {
                // A regrasp's walk was longer than its estimate: queue it again at its cost.
                let n = &nodes[id];
                let f = n.g + self.weight * self.heuristic(lv, n.grasp, n.u, n.turns);
                open.push((Reverse(Ord64(f)), Reverse(id as u32)));
                continue;
            }
            closed.insert(key, ());
            self.expanded += 1;
            let n = nodes[id].clone();
            if let Some(closing) = self.close(lv, &n) {
                return Ok(self.assemble(lv, &nodes, id, closing));
            }
            let mut push = |nodes: &mut Vec<Node>, open: &mut BinaryHeap<_>, me: &Self, m: Node| {
                let key = me.key(lv, m.grasp, m.u, m.turns);
                if closed.contains_key(&key) || best_g.get(&key).is_some_and(|&b| b <= m.g) {
                    return;
                }
                best_g.insert(key, m.g);
                let f = m.g + me.weight * me.heuristic(lv, m.grasp, m.u, m.turns);
                nodes.push(m);
                open.push((Reverse(Ord64(f)), Reverse(nodes.len() as u32 - 1)));
            };
            for (d, &(dx, dy)) in PUSHES.iter().enumerate() {
                let len = lv.step * ((dx * dx + dy * dy) as f64).sqrt();
                let u = advance(n.u, len, d as f64 * FRAC_PI_4);
                let m = Node { grasp: n.grasp, u, turns: n.turns, g: n.g + len, parent: id as u32, edge: Edge::Push(d as u8) };
                push(&mut nodes, &mut open, self, m);
            }
            let r = self.grasps[n.grasp].radius;
            for s in [1i8, -1] {
                let m = Node { grasp: n.grasp, u: n.u, turns: n.turns + s as i32, g: n.g + dt * r, parent: id as u32, edge: Edge::Turn(s) };
                push(&mut nodes, &mut open, self, m);
            }
            if regrasp {
                let a = self.alpha(lv, n.turns);
                for j in 0..self.grasps.len() {
                    if j == n.grasp {
                        continue;
                    }
                    let u = n.u + (self.grasps[j].at - self.grasps[n.grasp].at).rotated_cw(a);
                    let g = n.g + self.regrasp_cost + (u - n.u).norm();
                    let m = Node { grasp: j, u, turns: n.turns, g, parent: id as u32, edge: Edge::Regrasp(None) };
                    push(&mut nodes, &mut open, self, m);
                }
            }
        }
        Err(if budget_hit { Exhausted::Budget } else { Exhausted::Space })
    }

    /// The actions from the start to `nodes[goal]`, with pushes pulled straight.
    fn assemble(&mut self, lv: Level, nodes: &[Node], goal: usize, closing: Vec<Step>) -> Found {
        let mut chain = vec![goal];
        while nodes[*chain.last().unwrap()].parent as usize != *chain.last().unwrap() {
            chain.push(nodes[*chain.last().unwrap()].parent as usize);
        }
        chain.reverse();
        let mut steps = Vec::new();
        let mut length = 0.0;
        let mut walked = 0.0;
        let mut grasps = 1;
        let mut i = 0;
        while i < chain.len() {
            let n = &nodes[chain[i]];
            match &n.edge {
                Edge::Start(s) => {
                    let st = &self.starts[*s];
                    steps.extend(st.steps.iter().copied());
                    walked += st.cost;
                }
                Edge::Regrasp(Some((walk, dir))) => {
                    steps.push(Step::Letgo);
                    steps.extend(walk.iter().copied());
                    walked += walk.iter().map(|s| if let Step::Slide(d, _) = s { *d } else { 0.0 }).sum::<f64>();
                    steps.push(Step::Hold(*dir));
                    grasps += 1;
                }
                Edge::Regrasp(None) => unreachable!("an unverified regrasp on the found path"),
                Edge::Turn(s) => {
                    steps.push(Step::Turn(*s as f64 * lv.dtheta()));
                    length += lv.dtheta() * self.grasps[n.grasp].radius;
                }
                Edge::Push(_) => {
                    // The run of pushes from chain[i - 1] to chain[j - 1], pulled straight.
                    let from = chain[i - 1];
                    let mut j = i;
                    while j < chain.len() && matches!(nodes[chain[j]].edge, Edge::Push(_)) {
                        j += 1;
                    }
                    let points: Vec<P2> = (i - 1..j).map(|c| nodes[chain[c]].u).collect();
                    let base = nodes[from].clone();
                    let (grasp, turns) = (base.grasp, base.turns);
                    let a = self.alpha(lv, turns);
                    let g = self.grasps[grasp].at;
                    let frame = &self.frame;
                    let probe = std::cell::RefCell::new(&mut *self.probe);
                    let pulled = crate::walk::pull_straight(&points, |at, d, dir| {
                        let (th, off) = frame.pose(g, at, a);
                        let mut p = probe.borrow_mut();
                        p.carry(th, off, at);
                        p.pushto_clear(d, dir)
                    });
                    let (pushes, _, len) = pulled.expect("the lattice's own pushes are clear");
                    steps.extend(pushes.into_iter().map(|s| match s {
                        Step::Slide(d, dir) => Step::Pushto(d, dir),
                        other => other,
                    }));
                    length += len;
                    i = j;
                    continue;
                }
            }
            if let Edge::Start(s) = &n.edge {
                steps.extend(self.starts[*s].hold.map(Step::Hold));
            }
            i += 1;
        }
        for s in &closing {
            match *s {
                Step::Turn(a) => length += a.abs() * self.grasps[nodes[goal].grasp].radius,
                Step::Pushto(d, _) => length += d,
                _ => {}
            }
        }
        steps.extend(closing);
        steps.push(Step::Letgo);
        Found { steps, length, grasps, walk: walked }
    }
}

/// `a` wrapped into `(-pi, pi]`.
pub(crate) fn wrap(a: f64) -> f64 {
    let t = a.rem_euclid(std::f64::consts::TAU);
    if t > std::f64::consts::PI {
        t - std::f64::consts::TAU
    } else {
        t
    }
}

fn angle_gap(a: f64, b: f64) -> f64 {
    wrap(a - b).abs()
}
