//! One perceive step (IV.4.2-IV.4.3) over the squares of Utak's frame: where he is, what the
//! world model predicted he would see, what he saw, and the accommodation of the one to the
//! other.
//!
//! The perceiver takes only what a body gives: graylevels with their fields' geometry
//! relative to Utak, touch, and the achieved amounts of his actions. It never sees a TABLE.

use crate::cells::{Cells, FREE, FULL, UNKNOWN};
use crate::evidence::Evidence;
use crate::fields::{graylevel, validate, Field};

/// How unresolved squares are believed (the thesis's alternatives, compared in BENCHMARKS.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// IV.4.3: keep the believed shape; where a field's graylevel differs from the predicted
    /// one, change the fewest squares of the field, the least confident first, continuing the
    /// neighbouring shape (segments move as far as their evidence allows).
    Segments,
    /// IV.4.4: the consistent labelling alone; each unresolved square takes the label its
    /// best evidence bound favours.
    Labelling,
}

/// Where Utak may be: a box of positions in his frame (his start square is `[0, 1)^2`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Whereabouts {
    /// West edge.
    pub xlo: f64,
    /// East edge.
    pub xhi: f64,
    /// South edge.
    pub ylo: f64,
    /// North edge.
    pub yhi: f64,
}

impl Whereabouts {
    fn centre(&self) -> (f64, f64) {
        ((self.xlo + self.xhi) / 2.0, (self.ylo + self.yhi) / 2.0)
    }
}

/// What one perceive step found.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The square Utak concluded he is in.
    pub square: (i32, i32),
    /// How many squares he might have been in before looking.
    pub candidates: u32,
    /// Whether the impression fitted several of them equally well.
    pub ambiguous: bool,
    /// The graylevels the world model predicted, field by field.
    pub predicted: Vec<u8>,
    /// Fields whose graylevel differed from the prediction.
    pub differences: Vec<usize>,
    /// Squares whose belief changed.
    pub changed: Vec<(i32, i32)>,
    /// Contradictions between this impression and earlier evidence (earlier retired).
    pub contradictions: u32,
}

/// The evidence, belief and whereabouts of one world model.
///
/// ```
/// use utak_ppa::perceiver::{Method, Perceiver};
/// let mut p = Perceiver::new(Method::Segments, (0.0, 0.0));
/// // an impression of one free fovea square north of Utak and Utak himself
/// let r = p.perceive(&[0, 7], &[[0, 1, 1], [0, 0, 1]], None).unwrap();
/// assert_eq!(r.square, (0, 0));
/// assert!(!p.believed(0, 1));
/// ```
#[derive(Clone, Debug)]
pub struct Perceiver {
    /// How unresolved squares are believed.
    pub method: Method,
    /// Per-square records.
    pub cells: Cells,
    /// The constraints and what they imply.
    pub evidence: Evidence,
    /// The floor's containing rectangle `(i0, j0, i1, j1)`: squares not yet seen are believed
    /// free inside it and verge outside (HYPO).
    pub floor: (i32, i32, i32, i32),
    /// Where Utak may be.
    pub whereabouts: Whereabouts,
    /// The square he believes he is in.
    pub square: (i32, i32),
    /// Impressions taken so far.
    pub stamp: u32,
    /// Assumed motion noise: (fraction of the amount, radians of direction).
    pub noise: (f64, f64),
    /// Other world models that fit every impression as well (other squares Utak may be in).
    pub rivals: Vec<Perceiver>,
    /// Graylevel differences from the belief summed over the impressions so far: among
    /// hypotheses that no known square contradicts, the one that has explained the most.
    pub misfit_total: u64,
    /// The direction of a slide that halted on contact, until the next impression says
    /// what it touched.
    pub halted: Option<f64>,
}

/// The most a halted motion backs off from its contact (TABLETOP's epsilon, default 0.01).
pub const MAX_BACKOFF: f64 = 0.05;

/// A hypothesis's candidate square: ((contradicted, misfit so far, distance), hypothesis,
/// square, this impression's misfit).
type Candidate = ((u32, u64, i64), usize, (i32, i32), u32);

/// How many rival world models are kept beside the best one.
pub const MAX_RIVALS: usize = 8;

const NEIGHBOURS: [(i32, i32); 8] = [
    (0, 1),
    (1, 1),
    (1, 0),
    (1, -1),
    (0, -1),
    (-1, -1),
    (-1, 0),
    (-1, 1),
];

impl Perceiver {
    /// The default world model: an empty 36x36 room centred on Utak, his position somewhere
    /// in his start square. `noise` is what he assumes about his own motions.
    pub fn new(method: Method, noise: (f64, f64)) -> Self {
        Perceiver {
            method,
            cells: Cells::new(),
            evidence: Evidence::default(),
            floor: (-18, -18, 18, 18),
            whereabouts: Whereabouts {
                xlo: 0.0,
                xhi: 1.0,
                ylo: 0.0,
                yhi: 1.0,
            },
            square: (0, 0),
            stamp: 0,
            noise,
            rivals: Vec::new(),
            misfit_total: 0,
            halted: None,
        }
    }

    /// The model's belief about square `(i, j)`: occupied?
    #[inline]
    pub fn believed(&self, i: i32, j: i32) -> bool {
        match self.cells.index(i, j) {
            Some(k) if self.cells.seen[k] => self.cells.belief[k],
            _ => self.hypothesis(i, j),
        }
    }

    /// What an unseen square is believed to be: free inside the floor's rectangle.
    #[inline]
    pub fn hypothesis(&self, i: i32, j: i32) -> bool {
        let (a, b, c, d) = self.floor;
        !(i >= a && i < c && j >= b && j < d)
    }

    /// Utak moved by `distance` in `direction` (radians, 0 north, clockwise): the box of his
    /// possible positions moves with him and widens by the assumed noise.
    pub fn moved(&mut self, distance: f64, direction: f64) {
        if !(distance.is_finite() && direction.is_finite()) {
            return;
        }
        let (dx, dy) = (distance * direction.sin(), distance * direction.cos());
        let slack = self.noise.0 * distance.abs() + distance.abs() * self.noise.1.sin().abs();
        for r in &mut self.rivals {
            r.moved(distance, direction);
        }
        let w = &mut self.whereabouts;
        w.xlo += dx - slack;
        w.xhi += dx + slack;
        w.ylo += dy - slack;
        w.yhi += dy + slack;
    }

    /// A slide in `direction` halted on contact (HIT!): at the next impression, the square he
    /// touched pins his position across that face to within [`MAX_BACKOFF`].
    pub fn halt(&mut self, direction: f64) {
        if direction.is_finite() {
            self.halted = Some(direction);
            for r in &mut self.rivals {
                r.halt(direction);
            }
        }
    }

    /// Pin the whereabouts to the face Utak halted against, if the neighbours say which.
    fn touch_face(&mut self, square: (i32, i32)) {
        let Some(t) = self.halted.take() else { return };
        let (sx, sy) = (t.sin(), t.cos());
        let full = |a: i32, b: i32| {
            self.cells
                .index(square.0 + a, square.1 + b)
                .is_some_and(|k| self.cells.known[k] == FULL)
        };
        let ex = if sx > 1e-9 {
            1
        } else if sx < -1e-9 {
            -1
        } else {
            0
        };
        let ey = if sy > 1e-9 {
            1
        } else if sy < -1e-9 {
            -1
        } else {
            0
        };
        let x_face = ex != 0 && full(ex, 0);
        let y_face = ey != 0 && full(0, ey);
        let corner = ex != 0 && ey != 0 && !x_face && !y_face && full(ex, ey);
        let w = &mut self.whereabouts;
        let (x0, y0) = (square.0 as f64, square.1 as f64);
        if (x_face && !y_face) || corner {
            let face = if ex > 0 { x0 + 1.0 } else { x0 };
            let (lo, hi) = if ex > 0 {
                (face - MAX_BACKOFF * sx.abs(), face)
            } else {
                (face, face + MAX_BACKOFF * sx.abs())
            };
            (w.xlo, w.xhi) = (w.xlo.max(lo), w.xhi.min(hi));
            if w.xlo >= w.xhi {
                (w.xlo, w.xhi) = (lo, hi.max(lo + 1e-9));
            }
        }
        if (y_face && !x_face) || corner {
            let face = if ey > 0 { y0 + 1.0 } else { y0 };
            let (lo, hi) = if ey > 0 {
                (face - MAX_BACKOFF * sy.abs(), face)
            } else {
                (face, face + MAX_BACKOFF * sy.abs())
            };
            (w.ylo, w.yhi) = (w.ylo.max(lo), w.yhi.min(hi));
            if w.ylo >= w.yhi {
                (w.ylo, w.yhi) = (lo, hi.max(lo + 1e-9));
            }
        }
    }

    /// The graylevels the model predicts at square `at` for `fields` (Utak's square counts as
    /// occupied, as on the retina).
    pub fn predict(&self, at: (i32, i32), fields: &[Field]) -> Vec<u8> {
        fields
            .iter()
            .map(|f| {
                let k = f
                    .squares()
                    .filter(|&(a, b)| (a, b) == (0, 0) || self.believed(at.0 + a, at.1 + b))
                    .count() as u32;
                graylevel(k, f.n())
            })
            .collect()
    }

    fn candidates(&self) -> Vec<(i32, i32)> {
        let w = self.whereabouts;
        let span = |lo: f64, hi: f64| {
            let a = lo.floor() as i32;
            let b = ((hi - 1e-9).floor() as i32).max(a);
            a..=b
        };
        let mut out = Vec::new();
        for j in span(w.ylo, w.yhi) {
            for i in span(w.xlo, w.xhi) {
                out.push((i, j));
            }
        }
        out
    }

    /// How badly an impression fits the world model if Utak stands at `at`: first the
    /// squares of known state it contradicts, then the graylevel differences from the belief.
    fn misfit(&self, at: (i32, i32), seen: &[(Field, u32, u32, u8)]) -> (u32, u32) {
        let mut contradicted = 0;
        let mut differ = 0u32;
        if let Some(k) = self.cells.index(at.0, at.1) {
            if self.cells.known[k] == FULL {
                contradicted += 100;
            }
        }
        for &(f, lo, hi, _) in seen {
            if f.squares().any(|s| s == (0, 0)) {
                continue;
            }
            let (mut full, mut unknown, mut believed, mut unseen) = (0u32, 0u32, 0u32, 0u32);
            for (a, b) in f.squares() {
                let (i, j) = (at.0 + a, at.1 + b);
                match self.cells.index(i, j) {
                    Some(k) if self.cells.seen[k] => {
                        match self.cells.known[k] {
                            FULL => full += 1,
                            FREE => {}
                            _ => unknown += 1,
                        }
                        believed += self.cells.belief[k] as u32;
                    }
                    _ => {
                        unknown += 1;
                        unseen += 1;
                    }
                }
            }
            contradicted += full.saturating_sub(hi) + lo.saturating_sub(full + unknown);
            // unseen squares may be anything: only the believed ones can disagree
            differ += believed.saturating_sub(hi) + lo.saturating_sub(believed + unseen);
        }
        (contradicted, differ)
    }

    /// One perceive step: localise, predict, take the evidence, accommodate.
    ///
    /// `levels` and `fields` are the retinal impression (graylevels 0-7 and `[dx, dy, size]`
    /// rows); `tactile`, when given, the occupancy of the 8 neighbours N NE E SE S SW W NW.
    /// Bad input is refused with the fault named, and nothing changes.
    ///
    /// Where the impression fits several squares equally well (no known square contradicts
    /// it), each is kept as a rival world model (at most [`MAX_RIVALS`] beside this one) until
    /// later impressions contradict it; this model is always the best-fitting one.
    pub fn perceive(
        &mut self,
        levels: &[u8],
        fields: &[[i64; 3]],
        tactile: Option<[bool; 8]>,
    ) -> Result<Report, String> {
        let checked = validate(levels, fields)?;
        let mut seen: Vec<(Field, u32, u32, u8)> = checked
            .iter()
            .zip(levels)
            .map(|(&(f, lo, hi), &g)| (f, lo, hi, g))
            .collect();
        if let Some(t) = tactile {
            for (d, &(a, b)) in NEIGHBOURS.iter().enumerate() {
                let occ = t[d] as u32;
                seen.push((
                    Field {
                        dx: a,
                        dy: b,
                        size: 1,
                    },
                    occ,
                    occ,
                    7 * occ as u8,
                ));
            }
        }
        // every hypothesis's candidate squares, by fit
        let mut options: Vec<Candidate> = Vec::new();
        let rivals = std::mem::take(&mut self.rivals);
        for (h, p) in std::iter::once(&*self).chain(rivals.iter()).enumerate() {
            let centre = p.whereabouts.centre();
            for c in p.candidates() {
                let (x, y) = (c.0 as f64 + 0.5 - centre.0, c.1 as f64 + 0.5 - centre.1);
                let (a, b) = p.misfit(c, &seen);
                options.push((
                    (a, p.misfit_total + b as u64, ((x * x + y * y) * 1e6) as i64),
                    h,
                    c,
                    b,
                ));
            }
        }
        let candidates = options.iter().filter(|o| o.1 == 0).count() as u32;
        options.sort_unstable();
        let least = options[0].0 .0;
        options.retain(|o| o.0 .0 == least);
        options.truncate(MAX_RIVALS + 1);
        let ambiguous = options.len() > 1;
        let mut pool: Vec<Option<Perceiver>> = std::iter::once(None)
            .chain(rivals.into_iter().map(Some))
            .collect();
        let mut next: Vec<Perceiver> = Vec::new();
        let mut report = None;
        for (n, &(_, h, c, differ)) in options.iter().enumerate() {
            let last_use = !options[n + 1..].iter().any(|o| o.1 == h);
            let mut p = match (h, last_use) {
                (0, true) => std::mem::replace(self, Perceiver::new(self.method, self.noise)),
                (0, false) => self.clone(),
                (_, true) => pool[h].take().expect("each rival is taken once"),
                (_, false) => pool[h].clone().expect("still in the pool"),
            };
            p.misfit_total += differ as u64;
            let r = p.integrate(levels.len(), &seen, c, ambiguous, candidates);
            if n == 0 {
                report = Some(r);
            }
            next.push(p);
        }
        let mut it = next.into_iter();
        *self = it.next().expect("at least one option");
        self.rivals = it.collect();
        Ok(report.expect("at least one option"))
    }

    fn integrate(
        &mut self,
        nlevels: usize,
        seen: &[(Field, u32, u32, u8)],
        square: (i32, i32),
        ambiguous: bool,
        candidates: u32,
    ) -> Report {
        let field_list: Vec<Field> = seen.iter().map(|s| s.0).collect();
        let levels: Vec<u8> = seen[..nlevels].iter().map(|s| s.3).collect();
        let predicted = self.predict(square, &field_list[..nlevels]);
        // this model is committed to `square`: its box shrinks to what lies in it
        let w = &mut self.whereabouts;
        let (x0, y0) = (square.0 as f64, square.1 as f64);
        let nw = Whereabouts {
            xlo: w.xlo.max(x0),
            xhi: w.xhi.min(x0 + 1.0),
            ylo: w.ylo.max(y0),
            yhi: w.yhi.min(y0 + 1.0),
        };
        *w = if nw.xlo < nw.xhi && nw.ylo < nw.yhi {
            nw
        } else {
            Whereabouts {
                xlo: x0,
                xhi: x0 + 1.0,
                ylo: y0,
                yhi: y0 + 1.0,
            }
        };
        self.square = square;
        let stamp = self.stamp;
        self.stamp += 1;
        let (mut lo_i, mut lo_j, mut hi_i, mut hi_j) =
            (square.0, square.1, square.0 + 1, square.1 + 1);
        for f in &field_list {
            lo_i = lo_i.min(square.0 + f.dx);
            lo_j = lo_j.min(square.1 + f.dy);
            hi_i = hi_i.max(square.0 + f.dx + f.size as i32);
            hi_j = hi_j.max(square.1 + f.dy + f.size as i32);
        }
        self.cells.ensure(lo_i, lo_j, hi_i, hi_j);
        self.evidence.changed.clear();
        let mut fresh = Vec::new();
        for &(f, lo, hi, g) in seen {
            let (i, j) = (square.0 + f.dx, square.1 + f.dy);
            if f.squares().any(|s| s == (0, 0)) {
                continue;
            }
            self.evidence
                .add(&mut self.cells, i, j, f.size, lo, hi, g, stamp);
            for (a, b) in f.squares() {
                let k = self
                    .cells
                    .index(square.0 + a, square.1 + b)
                    .expect("ensured");
                let ev = &mut self.cells.evidence[k];
                if ev.1 == 0 || f.size as u8 <= ev.1 {
                    *ev = (g, f.size as u8);
                }
                if !self.cells.seen[k] {
                    self.cells.seen[k] = true;
                    // a square first seen takes its field's likelier half
                    self.cells.belief[k] = 2 * (lo + hi) >= 2 * f.n();
                    fresh.push(k);
                }
            }
        }
        // Utak's own square: free, for it is himself
        let me = self.cells.index(square.0, square.1).expect("ensured");
        self.evidence
            .add(&mut self.cells, square.0, square.1, 1, 0, 0, 0, stamp);
        if !self.cells.seen[me] {
            self.cells.seen[me] = true;
            fresh.push(me);
        }
        self.cells.evidence[me] = (0, 1);
        let contradictions = self.evidence.settle(&mut self.cells);
        self.touch_face(square);

        let before: Vec<(usize, bool)> = self
            .window(square)
            .map(|k| (k, self.cells.belief[k]))
            .collect();
        let mut touched: Vec<usize> = std::mem::take(&mut self.evidence.changed);
        touched.extend(fresh.iter().copied());
        match self.method {
            Method::Labelling => self.label(&touched, square),
            Method::Segments => self.accommodate(&touched, seen, square),
        }
        let mut changed: Vec<(i32, i32)> = before
            .iter()
            .filter(|&&(k, b)| self.cells.belief[k] != b && !fresh.contains(&k))
            .map(|&(k, _)| self.cells.square(k))
            .collect();
        changed.sort_unstable();
        let differences = (0..nlevels)
            .filter(|&k| predicted[k] != levels[k])
            .collect();
        Report {
            square,
            candidates,
            ambiguous,
            predicted,
            differences,
            changed,
            contradictions,
        }
    }

    fn window(&self, at: (i32, i32)) -> impl Iterator<Item = usize> + '_ {
        (-15..17)
            .flat_map(move |b| (-15..17).filter_map(move |a| self.cells.index(at.0 + a, at.1 + b)))
    }

    fn label(&mut self, touched: &[usize], at: (i32, i32)) {
        let ks: Vec<usize> = self.window(at).chain(touched.iter().copied()).collect();
        for k in ks {
            if !self.cells.seen[k] {
                continue;
            }
            self.cells.belief[k] = match self.cells.known[k] {
                FULL => true,
                FREE => false,
                _ => {
                    let (full, free) = self.evidence.bounds(&self.cells, k);
                    full > free
                }
            };
        }
    }

    fn accommodate(&mut self, touched: &[usize], seen: &[(Field, u32, u32, u8)], at: (i32, i32)) {
        for &k in touched {
            match self.cells.known[k] {
                FULL => self.cells.belief[k] = true,
                FREE => self.cells.belief[k] = false,
                _ => {}
            }
        }
        // older fields whose squares changed, then this impression's, smallest first: the
        // newest evidence has the last word
        let mut older: Vec<u32> = touched
            .iter()
            .flat_map(|&k| self.cells.cons[k].iter().copied())
            .collect();
        older.sort_unstable();
        older.dedup();
        older.retain(|&id| self.evidence.cons[id as usize].stamp + 1 < self.stamp);
        let mut order: Vec<(u32, i32, i32, u32, u32)> = older
            .iter()
            .map(|&id| {
                let c = &self.evidence.cons[id as usize];
                (c.size, c.i, c.j, c.kmin, c.kmax)
            })
            .collect();
        order.sort_unstable();
        let mut now: Vec<(u32, i32, i32, u32, u32)> = seen
            .iter()
            .filter(|s| !s.0.squares().any(|q| q == (0, 0)))
            .map(|&(f, lo, hi, _)| (f.size, at.0 + f.dx, at.1 + f.dy, lo, hi))
            .collect();
        now.sort_unstable();
        order.extend(now);
        for (size, i, j, lo, hi) in order {
            self.fit(Field { dx: i, dy: j, size }, lo, hi);
        }
    }

    /// Make the believed count of a field lie in `[lo, hi]` by flipping the fewest squares
    /// that are not known (to the allowed count a straight boundary would give): the least confident first, then those whose 4-neighbours already
    /// carry the new label (the neighbouring boundary continues).
    fn fit(&mut self, f: Field, lo: u32, hi: u32) {
        let ks: Vec<usize> = f
            .squares()
            .filter_map(|(a, b)| self.cells.index(a, b))
            .collect();
        let mut count = ks.iter().filter(|&&k| self.cells.belief[k]).count() as u32;
        if count >= lo && count <= hi {
            return;
        }
        // a straight boundary across the field fills whole rows or columns: aim at the
        // allowed count nearest such a count, then nearest the present one
        let s = f.size;
        let target = (lo..=hi)
            .min_by_key(|&k| ((k % s).min(s - k % s), k.abs_diff(count)))
            .expect("lo <= hi");
        while count != target {
            let to = count < target;
            let mut best: Option<((u32, u32, usize), usize)> = None;
            for &k in &ks {
                if self.cells.known[k] != UNKNOWN || self.cells.belief[k] == to {
                    continue;
                }
                let (full, free) = self.evidence.bounds(&self.cells, k);
                let against = if to { free } else { full };
                let (i, j) = self.cells.square(k);
                let alike = [(0, 1), (1, 0), (0, -1), (-1, 0)]
                    .iter()
                    .filter(|&&(a, b)| self.believed(i + a, j + b) == to)
                    .count() as u32;
                let key = ((against * 1e6) as u32, 4 - alike, k);
                if best.is_none_or(|(b, _)| key < b) {
                    best = Some((key, k));
                }
            }
            let Some((_, k)) = best else { break };
            self.cells.belief[k] = to;
            count = if to { count + 1 } else { count - 1 };
        }
    }

    /// Squares believed occupied over the rectangle `(i0, j0, i1, j1)`, row-major from the
    /// south-west.
    pub fn occupancy(&self, r: (i32, i32, i32, i32)) -> Vec<bool> {
        let mut out = Vec::with_capacity(((r.2 - r.0) * (r.3 - r.1)).max(0) as usize);
        for j in r.1..r.3 {
            for i in r.0..r.2 {
                out.push(self.believed(i, j));
            }
        }
        out
    }

    /// Confidence in the belief of each square of `r`, in `[0, 1]` (see [`crate::evidence`]).
    pub fn confidence(&self, r: (i32, i32, i32, i32)) -> Vec<f32> {
        let mut out = Vec::with_capacity(((r.2 - r.0) * (r.3 - r.1)).max(0) as usize);
        for j in r.1..r.3 {
            for i in r.0..r.2 {
                out.push(match self.cells.index(i, j) {
                    Some(k) if self.cells.seen[k] => {
                        let (full, free) = self.evidence.bounds(&self.cells, k);
                        if self.cells.belief[k] {
                            full
                        } else {
                            free
                        }
                    }
                    _ => 0.0,
                });
            }
        }
        out
    }

    /// Forget what was seen of the squares `ks` (something there moved).
    pub fn withdraw(&mut self, squares: &[(i32, i32)]) {
        let ks: Vec<usize> = squares
            .iter()
            .filter_map(|&(i, j)| self.cells.index(i, j))
            .collect();
        self.evidence.withdraw(&mut self.cells, &ks);
        self.evidence.changed.clear();
        for r in &mut self.rivals {
            r.withdraw(squares);
        }
    }
}
