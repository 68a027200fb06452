//! Evidence (IV.6): every graylevel bounds how many squares of its field are occupied, and the
//! bounds of all impressions together are labelled consistently (IV.4.4, Mackworth-style
//! filtering generalised to counts) into what is known for certain.
//!
//! Each retinal field seen is a *constraint* `kmin <= #occupied(squares) <= kmax`. A square
//! becomes known when a constraint is tight: all its unknown squares must be free (the known
//! occupied ones already reach `kmax`) or all occupied (they are needed to reach `kmin`).
//! Newer evidence wins: a constraint that contradicts what older ones imply retires the older
//! constraints it overlaps, and the knowledge is derived again from those that remain.
//!
//! Confidence is defined from the same bounds. Among the `u` unknown squares of a constraint
//! with `o` known occupied, between `kmin - o` and `kmax - o` are occupied, so (every
//! completion equally likely) a given one is occupied with probability at least
//! `(kmin - o) / u` and free with probability at least `1 - (kmax - o) / u`. A square's
//! confidence in a label is the best such bound over the constraints that cover it; known
//! squares have confidence 1, squares no field has covered 0.

use crate::cells::{Cells, FREE, FULL, UNKNOWN};
use crate::fields::Field;
use rustc_hash::FxHashMap;

/// One field's count bound, placed in Utak's frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Constraint {
    /// Column of the south-west square.
    pub i: i32,
    /// Row of the south-west square.
    pub j: i32,
    /// Side in squares.
    pub size: u32,
    /// Fewest occupied squares.
    pub kmin: u32,
    /// Most occupied squares.
    pub kmax: u32,
    /// Which impression gave it (0 the first).
    pub stamp: u32,
    /// Graylevel shown.
    pub level: u8,
    /// Squares known occupied / known free (kept up to date).
    pub full: u32,
    /// Squares known free.
    pub free: u32,
    /// Still in force.
    pub live: bool,
}

impl Constraint {
    fn n(&self) -> u32 {
        self.size * self.size
    }
    fn unknown(&self) -> u32 {
        self.n() - self.full - self.free
    }
    fn squares(&self) -> impl Iterator<Item = (i32, i32)> {
        Field {
            dx: self.i,
            dy: self.j,
            size: self.size,
        }
        .squares()
    }
    /// Whether what is known contradicts it.
    pub fn violated(&self) -> bool {
        self.full > self.kmax || self.full + self.unknown() < self.kmin
    }
}

/// The store of constraints and the knowledge they imply.
///
/// ```
/// use utak_ppa::{cells::{Cells, FULL}, evidence::Evidence};
/// let mut c = Cells::new();
/// c.ensure(0, 0, 4, 4);
/// let mut e = Evidence::default();
/// // a 2x2 field with all four occupied: every square known
/// e.add(&mut c, 0, 0, 2, 4, 4, 7, 0);
/// e.settle(&mut c);
/// assert_eq!(c.known[c.index(1, 1).unwrap()], FULL);
/// ```
#[derive(Clone, Debug, Default)]
pub struct Evidence {
    /// Every constraint ever added (retired ones have `live == false`).
    pub cons: Vec<Constraint>,
    placed: FxHashMap<(i32, i32, u32), u32>,
    queue: Vec<u32>,
    /// Constraints retired because newer evidence contradicted them.
    pub retired: u32,
    /// Squares whose `known` changed since the caller last took them.
    pub changed: Vec<usize>,
}

impl Evidence {
    /// Add one field's bound (squares must be inside `cells`). A field placed where the same
    /// field was seen before replaces the older bound if it differs and is skipped if equal.
    /// Returns whether it added anything.
    #[allow(clippy::too_many_arguments)]
    pub fn add(
        &mut self,
        cells: &mut Cells,
        i: i32,
        j: i32,
        size: u32,
        kmin: u32,
        kmax: u32,
        level: u8,
        stamp: u32,
    ) -> bool {
        if let Some(&old) = self.placed.get(&(i, j, size)) {
            let o = &self.cons[old as usize];
            if o.live && o.kmin == kmin && o.kmax == kmax {
                return false;
            }
            if o.live {
                self.retire(cells, old);
            }
        }
        let id = self.cons.len() as u32;
        let mut c = Constraint {
            i,
            j,
            size,
            kmin,
            kmax,
            stamp,
            level,
            full: 0,
            free: 0,
            live: true,
        };
        for (a, b) in c.squares() {
            let k = cells.index(a, b).expect("field inside the frame");
            match cells.known[k] {
                FULL => c.full += 1,
                FREE => c.free += 1,
                _ => {}
            }
            cells.cons[k].push(id);
        }
        self.cons.push(c);
        self.placed.insert((i, j, size), id);
        self.queue.push(id);
        true
    }

    fn retire(&mut self, cells: &mut Cells, id: u32) {
        let c = &mut self.cons[id as usize];
        if !c.live {
            return;
        }
        c.live = false;
        self.retired += 1;
        let c = *c;
        for (a, b) in c.squares() {
            if let Some(k) = cells.index(a, b) {
                cells.cons[k].retain(|&x| x != id);
            }
        }
    }

    fn set(&mut self, cells: &mut Cells, k: usize, state: u8) {
        debug_assert_eq!(cells.known[k], UNKNOWN);
        cells.known[k] = state;
        self.changed.push(k);
        for &id in &cells.cons[k] {
            let c = &mut self.cons[id as usize];
            if state == FULL {
                c.full += 1;
            } else {
                c.free += 1;
            }
            self.queue.push(id);
        }
    }

    /// Propagate until every constraint is either slack or settled; on a contradiction the
    /// older constraints of the contradicted field are retired and knowledge derived again.
    /// Returns the number of contradictions met.
    pub fn settle(&mut self, cells: &mut Cells) -> u32 {
        let mut contradictions = 0;
        loop {
            match self.propagate(cells) {
                Ok(()) => return contradictions,
                Err(id) => {
                    contradictions += 1;
                    let newest = self.cons[id as usize];
                    // retire every older constraint overlapping the contradicted one
                    let mut old: Vec<u32> = Vec::new();
                    for (a, b) in newest.squares() {
                        if let Some(k) = cells.index(a, b) {
                            old.extend(
                                cells.cons[k]
                                    .iter()
                                    .copied()
                                    .filter(|&x| self.cons[x as usize].stamp < newest.stamp),
                            );
                        }
                    }
                    if old.is_empty() {
                        // nothing older to blame: the field itself goes
                        self.retire(cells, id);
                    }
                    old.sort_unstable();
                    old.dedup();
                    for x in old {
                        self.retire(cells, x);
                    }
                    self.rebuild(cells);
                }
            }
        }
    }

    fn propagate(&mut self, cells: &mut Cells) -> Result<(), u32> {
        while let Some(id) = self.queue.pop() {
            let c = self.cons[id as usize];
            if !c.live || c.unknown() == 0 {
                if c.live && c.violated() {
                    return Err(id);
                }
                continue;
            }
            if c.violated() {
                return Err(id);
            }
            let fill = if c.full == c.kmax {
                FREE
            } else if c.full + c.unknown() == c.kmin {
                FULL
            } else {
                continue;
            };
            for (a, b) in c.squares() {
                let k = cells.index(a, b).expect("inside");
                if cells.known[k] == UNKNOWN {
                    self.set(cells, k, fill);
                }
            }
        }
        Ok(())
    }

    /// Forget all derived knowledge and derive it again from the live constraints.
    fn rebuild(&mut self, cells: &mut Cells) {
        for k in 0..cells.known.len() {
            if cells.known[k] != UNKNOWN {
                cells.known[k] = UNKNOWN;
                self.changed.push(k);
            }
        }
        self.queue.clear();
        for (id, c) in self.cons.iter_mut().enumerate() {
            c.full = 0;
            c.free = 0;
            if c.live {
                self.queue.push(id as u32);
            }
        }
    }

    /// The best lower bounds on the probability that square `k` is occupied and that it is
    /// free, from the constraints covering it (1 for what is known, 0 where nothing covers).
    ///
    /// ```
    /// use utak_ppa::{cells::Cells, evidence::Evidence};
    /// let mut c = Cells::new();
    /// c.ensure(0, 0, 4, 4);
    /// let mut e = Evidence::default();
    /// e.add(&mut c, 0, 0, 4, 0, 1, 0, 0);   // a peripheral 0: at most one of 16
    /// e.settle(&mut c);
    /// let (full, free) = e.bounds(&c, c.index(2, 2).unwrap());
    /// assert_eq!((full, free), (0.0, 15.0 / 16.0));
    /// ```
    pub fn bounds(&self, cells: &Cells, k: usize) -> (f32, f32) {
        match cells.known[k] {
            FULL => return (1.0, 0.0),
            FREE => return (0.0, 1.0),
            _ => {}
        }
        let (mut full, mut free) = (0f32, 0f32);
        for &id in &cells.cons[k] {
            let c = &self.cons[id as usize];
            let u = c.unknown() as f32;
            if u == 0.0 {
                continue;
            }
            full = full.max((c.kmin.saturating_sub(c.full)) as f32 / u);
            free = free.max(1.0 - (c.kmax.saturating_sub(c.full)) as f32 / u);
        }
        (full, free)
    }

    /// The live constraints covering square `k`.
    pub fn covering<'a>(
        &'a self,
        cells: &'a Cells,
        k: usize,
    ) -> impl Iterator<Item = &'a Constraint> + 'a {
        cells.cons[k].iter().map(move |&id| &self.cons[id as usize])
    }

    /// Retire every constraint touching the squares `ks` and forget what is known there and
    /// what followed from it (evidence about something that moved).
    pub fn withdraw(&mut self, cells: &mut Cells, ks: &[usize]) {
        for &k in ks {
            for id in cells.cons[k].clone() {
                self.retire(cells, id);
            }
        }
        self.rebuild(cells);
        self.settle(cells);
        for &k in ks {
            cells.seen[k] = false;
            cells.evidence[k] = (0, 0);
        }
    }
}
