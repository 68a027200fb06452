//! The pathgraph (V.3): the skeleton reduced to its choice points.
//!
//! The skeletal cells are first thinned to lines one cell wide (sequential removal of simple
//! points in raster order, keeping line ends, so the topology is kept). Cells with other than
//! two skeletal neighbours are the vertices (junctions and ends); the chains of two-neighbour
//! cells between them are the edges, each with its length, its least clearance and its
//! homotopy letters; a vertex left with exactly two chains is no choice point and its chains
//! are merged. A query splits the chains its two ends climbed onto and searches only
//! this small graph, keeping up to `cap` labels of distinct words per vertex
//! ([`crate::pathfind`] explains why that finds the `k` best classes).

use crate::cellindex::{CellIndex, CellMap};
use crate::homotopy::{Cuts, Words};
use crate::screen::Screen;
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::sync::Arc;

pub(crate) const STEPS: [(i64, i64); 8] = [(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)];

/// An edge of the pathgraph: a chain of cells between two vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// Vertex at the start.
    pub a: u32,
    /// Vertex at the end.
    pub b: u32,
    /// The cells strictly between the two vertex cells, in order from `a`.
    pub cells: Vec<u32>,
    /// Length in cells from `a`'s cell to `b`'s.
    pub len: f64,
    /// Least clearance of the chain's cells (including its ends), world units.
    pub clear: f64,
    /// Homotopy letters crossed going from `a` to `b`, reduced.
    pub word: Vec<i32>,
}

/// An extra edge between two skeletal cells (a passage found by re-projection), with the
/// cells climbed to reach it spliced in at a marker.
#[derive(Clone, Debug, PartialEq)]
pub struct Extra {
    /// Skeletal cell at one end.
    pub a: usize,
    /// Skeletal cell at the other.
    pub b: usize,
    /// Length in cells.
    pub len: f64,
    /// Least clearance along it (world units).
    pub clear: f64,
    /// Homotopy letters from `a` to `b`.
    pub word: Vec<i32>,
    /// Which passage it is.
    pub index: usize,
}

impl Extra {
    fn marker(&self, forward: bool) -> u32 {
        u32::MAX - (2 * self.index as u32 + (!forward) as u32)
    }
}

/// Whether a route cell is a passage marker (`u32::MAX - (2 * passage + backwards)`, far past
/// any screen's cells), and which passage and way.
pub fn marker(c: usize) -> Option<(usize, bool)> {
    if c >= (u32::MAX - (1 << 20)) as usize && c <= u32::MAX as usize {
        let m = u32::MAX as usize - c;
        Some((m / 2, m % 2 == 0))
    } else {
        None
    }
}

/// The pathgraph of a screen.
#[derive(Clone, Debug, Default)]
pub struct PathGraph {
    /// The cell of each vertex.
    pub vertex: Vec<u32>,
    /// The chains.
    pub chains: Vec<Chain>,
    /// Chains at each vertex: `(chain, true)` when the vertex is its `a` end.
    pub at: Vec<Vec<(u32, bool)>>,
    /// Where each skeletal cell lies: a vertex, or `(chain, index in its cells)`.
    pub place: CellMap<Place>,
    /// Chains with a dead end (a vertex of degree 1): never on a route between other
    /// places, so the search walks them only when a route's end lies on one.
    pub spur: Vec<bool>,
}

impl PathGraph {
    /// Independent cycles: chains + connected components - vertices.
    ///
    /// ```
    /// assert_eq!(utak_shape::pathgraph::PathGraph::default().cycles(), 0);
    /// ```
    pub fn cycles(&self) -> usize {
        let n = self.vertex.len();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(p: &mut [usize], mut a: usize) -> usize {
            while p[a] != a {
                p[a] = p[p[a]];
                a = p[a];
            }
            a
        }
        let mut comps = n;
        for ch in &self.chains {
            let (x, y) = (find(&mut parent, ch.a as usize), find(&mut parent, ch.b as usize));
            if x != y {
                parent[x] = y;
                comps -= 1;
            }
        }
        self.chains.len() + comps - n
    }
}

/// Where a skeletal cell lies in the pathgraph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    /// It is this vertex.
    Vertex(u32),
    /// It is cell `usize` of this chain.
    Chain(u32, u32),
}

/// The mask cells one search step from mask cell `c` (a diagonal step needs a free cell
/// beside it). The mask's cells are free, so only the sides of a diagonal are looked up on
/// the screen.
pub(crate) fn neighbours(scr: &Screen, on: &[bool], c: usize, out: &mut Vec<usize>) {
    out.clear();
    let (w, h) = (scr.width() as i64, scr.height() as i64);
    let (i, j) = scr.coords(c);
    let (i, j) = (i as i64, j as i64);
    if i > 0 && j > 0 && i + 1 < w && j + 1 < h {
        // Away from the screen's edge: the same steps by offsets, without bounds tests.
        for (di, dj) in STEPS {
            let m = (c as i64 + dj * w + di) as usize;
            if on[m] && (di == 0 || dj == 0 || scr.is_free((c as i64 + di) as usize) || scr.is_free((c as i64 + dj * w) as usize)) {
                out.push(m);
            }
        }
        return;
    }
    for (di, dj) in STEPS {
        let (x, y) = (i + di, j + dj);
        if x < 0 || y < 0 || x >= w || y >= h {
            continue;
        }
        let m = (y * w + x) as usize;
        if on[m] && (di == 0 || dj == 0 || scr.free_at(x, j) || scr.free_at(i, y)) {
            out.push(m);
        }
    }
}

fn crossing_len(scr: &Screen, a: usize, b: usize) -> f64 {
    let ((ai, aj), (bi, bj)) = (scr.coords(a), scr.coords(b));
    if ai != bi && aj != bj {
        std::f64::consts::SQRT_2
    } else {
        1.0
    }
}

/// The cells set in a mask, ascending. A skeletal mask is nearly all `false`, so it is read
/// eight cells at a time.
///
/// ```
/// let mut on = vec![false; 100];
/// on[3] = true;
/// on[97] = true;
/// assert_eq!(utak_shape::pathgraph::cells_on(&on), vec![3, 97]);
/// ```
pub fn cells_on(on: &[bool]) -> Vec<usize> {
    // SAFETY: a `bool` is one byte holding 0 or 1, so the mask reads as bytes.
    let bytes: &[u8] = unsafe { std::slice::from_raw_parts(on.as_ptr().cast::<u8>(), on.len()) };
    let mut out = Vec::new();
    let chunks = bytes.chunks_exact(8);
    let tail = on.len() - chunks.remainder().len();
    for (k, c) in chunks.enumerate() {
        // Eight cells in a word, each byte 0 or 1: its set bits are the cells on.
        let mut word = u64::from_le_bytes(c.try_into().expect("eight bytes"));
        while word != 0 {
            out.push(8 * k + word.trailing_zeros() as usize / 8);
            word &= word - 1;
        }
    }
    out.extend((tail..on.len()).filter(|&c| on[c]));
    out
}

/// Thin a skeletal mask to lines one cell wide, keeping its topology and its line ends.
///
/// Border cells are peeled from the north, south, east and west in turn (a cell goes when
/// its neighbour on that side is not skeletal, it is a simple point by Yokoi's
/// 8-connectivity number, and it is not a line end), so a band thins to its middle. Cells
/// of the mask that are not free are dropped first (a skeleton's cells are free).
pub fn thin(scr: &Screen, on: &mut [bool]) {
    let (w, h) = (scr.width(), scr.height());
    let mut cells = cells_on(on);
    cells.retain(|&c| {
        on[c] = scr.is_free(c);
        on[c]
    });
    // Neighbours counter-clockwise from east: bit 0 = E, 1 = NE, 2 = N, ... (`j + 1` is N).
    let ring = [(1i64, 0i64), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)];
    let (wi, one) = (w as isize, 1isize);
    let offsets = [one, wi + 1, wi, wi - 1, -1, -wi - 1, -wi, -wi + 1];
    let ring_of = |on: &[bool], c: usize| -> u8 {
        let (i, j) = scr.coords(c);
        let mut m = 0u8;
        if i > 0 && j > 0 && i + 1 < w && j + 1 < h {
            for (k, &d) in offsets.iter().enumerate() {
                m |= (on[(c as isize + d) as usize] as u8) << k;
            }
        } else {
            for (k, &(di, dj)) in ring.iter().enumerate() {
                let (x, y) = (i as i64 + di, j as i64 + dj);
                let inside = x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h;
                m |= ((inside && on[y as usize * w + x as usize]) as u8) << k;
            }
        }
        m
    };
    let table = &REMOVABLE;
    // The cells removed in each of the last four peels. A cell whose neighbourhood none of
    // them touched answers a side's test as it did the last time that side was peeled (not
    // removable, or it would be gone), so after the first round only their neighbours are
    // tested again, in ascending order as before: the same cells go.
    let mut recent: std::collections::VecDeque<Vec<usize>> = std::collections::VecDeque::new();
    let mut first = true;
    loop {
        let mut removed = false;
        for side in [2usize, 6, 0, 4] {
            let removable = |on: &[bool], c: usize| {
                let m = ring_of(on, c);
                m & (1 << side) == 0 && table[m as usize]
            };
            if !first {
                cells.clear();
                for &c in recent.iter().flatten() {
                    let (i, j) = scr.coords(c);
                    for (di, dj) in ring {
                        let (x, y) = (i as i64 + di, j as i64 + dj);
                        if x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h && on[y as usize * w + x as usize] {
                            cells.push(y as usize * w + x as usize);
                        }
                    }
                }
                cells.sort_unstable();
                cells.dedup();
            }
            let gone: Vec<usize> = cells.iter().copied().filter(|&c| on[c] && removable(on, c)).collect();
            // Remove one by one, re-checking, so that two cells of a two-wide band do not both go.
            let mut out = Vec::new();
            for c in gone {
                if removable(on, c) {
                    on[c] = false;
                    out.push(c);
                }
            }
            removed |= !out.is_empty();
            recent.push_back(out);
            if recent.len() > 4 {
                recent.pop_front();
            }
        }
        first = false;
        if !removed {
            break;
        }
    }
}

/// For each ring of eight neighbours (bit `k` = neighbour `k` counter-clockwise from east):
/// whether the centre is a simple point (Yokoi's 8-connectivity number is 1) and not a line
/// end (more than one neighbour).
static REMOVABLE: [bool; 256] = {
    const fn off(m: usize, k: usize) -> bool {
        (m >> (k % 8)) & 1 == 0
    }
    let mut t = [false; 256];
    let mut m = 0;
    while m < 256 {
        let mut n8 = 0i32;
        let mut k = 0;
        while k < 8 {
            n8 += off(m, k) as i32 - (off(m, k) && off(m, k + 1) && off(m, k + 2)) as i32;
            k += 2;
        }
        t[m] = n8 == 1 && (m as u32).count_ones() > 1;
        m += 1;
    }
    t
};

impl PathGraph {
    /// Build from a one-cell-wide skeletal mask (of free cells, as [`thin`] leaves it).
    /// `clear(cell)` is a cell's clearance.
    pub fn build(scr: &Screen, cuts: &Cuts, on: &[bool], clear: &dyn Fn(usize) -> f64) -> PathGraph {
        let mut pg = PathGraph::default();
        let mut nb = Vec::new();
        let on_cells = cells_on(on);
        let index = Arc::new(CellIndex::from_cells(on.len(), on_cells.iter().map(|&c| c as u32).collect()));
        let mut vid: CellMap<u32> = CellMap::new(index.clone());
        for &c in &on_cells {
            neighbours(scr, on, c, &mut nb);
            if nb.len() != 2 {
                vid.insert(c, pg.vertex.len() as u32);
                pg.vertex.push(c as u32);
            }
        }
        pg.at = vec![Vec::new(); pg.vertex.len()];
        let mut visited: CellMap<()> = CellMap::new(index.clone());
        let letter = |a: usize, b: usize| {
            cuts.crossing(scr.coords(a), scr.coords(b))
        };
        let push_word = |word: &mut Vec<i32>, x: Option<i32>| {
            if let Some(x) = x {
                if word.last() == Some(&-x) {
                    word.pop();
                } else {
                    word.push(x);
                }
            }
        };
        // Walk every chain from each vertex; then the loops that have no vertex at all.
        let mut starts: Vec<usize> = pg.vertex.iter().map(|&c| c as usize).collect();
        let mut k = 0;
        // Orphans are looked for in ascending order; the cells before the cursor stay taken.
        let mut cursor = 0;
        loop {
            if k == starts.len() {
                while cursor < on_cells.len() && (vid.contains(on_cells[cursor]) || visited.contains(on_cells[cursor])) {
                    cursor += 1;
                }
                let orphan = on_cells.get(cursor).copied();
                match orphan {
                    Some(c) => {
                        vid.insert(c, pg.vertex.len() as u32);
                        pg.vertex.push(c as u32);
                        pg.at.push(Vec::new());
                        starts.push(c);
                    }
                    None => break,
                }
            }
            let v = starts[k];
            k += 1;
            neighbours(scr, on, v, &mut nb);
            let first: Vec<usize> = nb.clone();
            for n in first {
                if let Some(&u) = vid.get(n) {
                    // Two adjacent vertices: a chain of no cells, registered once. A diagonal
                    // pair with a skeletal cell beside both is already joined through it: the
                    // diagonal would close a triangle round no hole (an L of three cells at a
                    // junction), a spurious cycle that only enlarges the search.
                    let (vi, vj, ni, nj) = (v % scr.width(), v / scr.width(), n % scr.width(), n / scr.width());
                    if vi != ni && vj != nj && (on[scr.index(vi, nj)] || on[scr.index(ni, vj)]) {
                        continue;
                    }
                    // Likewise a square of four skeletal cells (two crests crossing) would close
                    // a cycle of four round no cell: each such square drops its upper side
                    // (the upper side of one square is never that of another), so a block of
                    // them is joined by its columns and its lowest row.
                    if vj == nj && vj > 0 && on[scr.index(vi, vj - 1)] && on[scr.index(ni, vj - 1)] {
                        continue;
                    }
                    if (v as u32) < n as u32 {
                        let (a, b) = (vid[v], u);
                        let mut word = Vec::new();
                        push_word(&mut word, letter(v, n));
                        pg.add(Chain { a, b, cells: vec![], len: crossing_len(scr, v, n), clear: clear(v).min(clear(n)), word });
                    }
                    continue;
                }
                if visited.contains(n) {
                    continue;
                }
                let (mut prev, mut cur) = (v, n);
                let mut cells = Vec::new();
                let mut len = crossing_len(scr, v, n);
                let mut cl = clear(v).min(clear(n));
                let mut word = Vec::new();
                push_word(&mut word, letter(v, n));
                let end = loop {
                    visited.insert(cur, ());
                    cells.push(cur as u32);
                    cl = cl.min(clear(cur));
                    neighbours(scr, on, cur, &mut nb);
                    let next = nb.iter().copied().find(|&m| m != prev && (vid.contains(m) || !visited.contains(m)));
                    let Some(next) = next else { break None };
                    len += crossing_len(scr, cur, next);
                    push_word(&mut word, letter(cur, next));
                    if vid.contains(next) {
                        cl = cl.min(clear(next));
                        break Some(next);
                    }
                    (prev, cur) = (cur, next);
                };
                match end {
                    Some(e) => {
                        let (a, b) = (vid[v], vid[e]);
                        pg.add(Chain { a, b, cells, len, clear: cl, word });
                    }
                    None => {
                        // A dead end through a cell the thinning left with two neighbours:
                        // make its last cell a vertex.
                        let last = cells.pop().unwrap() as usize;
                        let u = pg.vertex.len() as u32;
                        vid.insert(last, u);
                        pg.vertex.push(last as u32);
                        pg.at.push(Vec::new());
                        let w2 = word.clone();
                        pg.add(Chain { a: vid[v], b: u, cells, len, clear: cl, word: w2 });
                    }
                }
            }
        }
        pg.contract();
        pg.place = CellMap::new(index);
        for (v, &c) in pg.vertex.iter().enumerate() {
            pg.place.insert(c as usize, Place::Vertex(v as u32));
        }
        pg.spur = pg.chains.iter().map(|ch| ch.a != ch.b && (pg.at[ch.a as usize].len() == 1 || pg.at[ch.b as usize].len() == 1)).collect();
        for (k, ch) in pg.chains.iter().enumerate() {
            for (m, &c) in ch.cells.iter().enumerate() {
                pg.place.insert_new(c as usize, Place::Chain(k as u32, m as u32));
            }
        }
        pg
    }

    /// Merge the two chains at every vertex with exactly two (left where a dropped diagonal
    /// or a dead end made one): such a vertex is no choice point, and the search's work grows
    /// with the vertices. The merged chain keeps the vertex's cell among its cells.
    fn contract(&mut self) {
        let reversed = |ch: &Chain| Chain {
            a: ch.b,
            b: ch.a,
            cells: ch.cells.iter().rev().copied().collect(),
            len: ch.len,
            clear: ch.clear,
            word: ch.word.iter().rev().map(|x| -x).collect(),
        };
        let mut dead_chain = vec![false; self.chains.len()];
        let mut dead_vertex = vec![false; self.vertex.len()];
        // By index: the body rewrites other vertices' entries of `self.at` and the chains.
        #[allow(clippy::needless_range_loop)]
        for v in 0..self.vertex.len() {
            if self.at[v].len() != 2 {
                continue;
            }
            let ((c1, v_is_a1), (c2, v_is_a2)) = (self.at[v][0], self.at[v][1]);
            if c1 == c2 {
                continue; // a loop through this one vertex
            }
            // x runs into v, y out of it.
            let x = if v_is_a1 { reversed(&self.chains[c1 as usize]) } else { self.chains[c1 as usize].clone() };
            let y = if v_is_a2 { self.chains[c2 as usize].clone() } else { reversed(&self.chains[c2 as usize]) };
            let mut word = x.word.clone();
            for &l in &y.word {
                if word.last() == Some(&-l) {
                    word.pop();
                } else {
                    word.push(l);
                }
            }
            let mut cells = x.cells.clone();
            cells.push(self.vertex[v]);
            cells.extend_from_slice(&y.cells);
            let merged = Chain { a: x.a, b: y.b, cells, len: x.len + y.len, clear: x.clear.min(y.clear), word };
            // The far ends now see c1 (c2 is gone); where both far ends are one vertex the
            // merged chain is a loop there and that vertex keeps both of its ends.
            for e in self.at[x.a as usize].iter_mut() {
                if e.0 == c1 {
                    *e = (c1, true);
                    break;
                }
            }
            for e in self.at[y.b as usize].iter_mut() {
                if e.0 == c2 {
                    *e = (c1, false);
                    break;
                }
            }
            self.chains[c1 as usize] = merged;
            dead_chain[c2 as usize] = true;
            dead_vertex[v] = true;
            self.at[v].clear();
        }
        let mut id = vec![u32::MAX; self.vertex.len()];
        let mut vertex = Vec::new();
        for (v, &c) in self.vertex.iter().enumerate() {
            if !dead_vertex[v] {
                id[v] = vertex.len() as u32;
                vertex.push(c);
            }
        }
        let old = std::mem::take(&mut self.chains);
        self.vertex = vertex;
        self.at = vec![Vec::new(); self.vertex.len()];
        for (k, mut ch) in old.into_iter().enumerate() {
            if dead_chain[k] {
                continue;
            }
            ch.a = id[ch.a as usize];
            ch.b = id[ch.b as usize];
            self.add(ch);
        }
    }

    fn add(&mut self, ch: Chain) {
        let k = self.chains.len() as u32;
        self.at[ch.a as usize].push((k, true));
        self.at[ch.b as usize].push((k, false));
        self.chains.push(ch);
    }

    /// The `k` best routes of distinct homotopy words from skeletal cell `s` to skeletal
    /// cell `t`, as cell sequences, over chains whose clearance is at least `r`. `simple`
    /// routes only (no vertex twice); `cap` labels per vertex.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn search(&self, scr: &Screen, cuts: &Cuts, s: usize, t: usize, k: usize, r: f64, clear: &dyn Fn(usize) -> f64, cap: usize, extra: &[Extra]) -> Vec<Vec<usize>> {
        let w = scr.width();
        // Virtual edges: (from, to, cells between, len, clear, word). Vertices: the graph's,
        // then S = n, T = n + 1.
        let n = self.vertex.len() as u32;
        let (vs, vt) = (n, n + 1);
        type Virt = (u32, u32, Vec<u32>, f64, f64, Vec<i32>);
        let mut virt: Vec<Virt> = Vec::new();
        let word_of = |cells: &[u32]| {
            let mut word = Vec::new();
            for p in cells.windows(2) {
                let (a, b) = (p[0] as usize, p[1] as usize);
                if let Some(x) = cuts.crossing(scr.coords(a), scr.coords(b)) {
                    if word.last() == Some(&-x) {
                        word.pop();
                    } else {
                        word.push(x);
                    }
                }
            }
            word
        };
        let seg = |cells: &[u32]| -> (f64, f64) {
            let mut len = 0.0;
            let mut cl = f64::INFINITY;
            for c in cells {
                cl = cl.min(clear(*c as usize));
            }
            for p in cells.windows(2) {
                len += crossing_len(scr, p[0] as usize, p[1] as usize);
            }
            (len, cl)
        };
        // The virtual vertices placed on chains: (vertex, chain, place on it, outward).
        let mut on_chains: Vec<(u32, u32, usize, bool)> = Vec::new();
        let mut attach = |cell: usize, me: u32, outward: bool, virt: &mut Vec<Virt>| -> Option<u32> {
            match self.place.get(cell)? {
                Place::Vertex(v) => Some(*v),
                Place::Chain(c, m) => {
                    let ch = &self.chains[*c as usize];
                    let m = *m as usize;
                    on_chains.push((me, *c, m, outward));
                    let va = self.vertex[ch.a as usize];
                    let vb = self.vertex[ch.b as usize];
                    let mut to_a: Vec<u32> = ch.cells[..=m].iter().rev().copied().collect();
                    to_a.push(va);
                    let mut to_b: Vec<u32> = ch.cells[m..].to_vec();
                    to_b.push(vb);
                    for (path, end) in [(to_a, ch.a), (to_b, ch.b)] {
                        let (len, cl) = seg(&path);
                        let word = word_of(&path);
                        let inner = path[1..path.len() - 1].to_vec();
                        if outward {
                            virt.push((me, end, inner, len, cl, word));
                        } else {
                            let mut rev = inner.clone();
                            rev.reverse();
                            let rw: Vec<i32> = word.iter().rev().map(|x| -x).collect();
                            virt.push((end, me, rev, len, cl, rw));
                        }
                    }
                    Some(me)
                }
            }
        };
        let Some(sv) = attach(s, vs, true, &mut virt) else { return vec![] };
        let Some(tv) = attach(t, vt, false, &mut virt) else { return vec![] };
        // Extra edges (passages): each end is a virtual vertex joined both ways to its chain.
        let mut extra_cell: HashMap<u32, usize> = HashMap::default();
        for (e, x) in extra.iter().enumerate() {
            let (pa, pb) = (n + 2 + 2 * e as u32, n + 3 + 2 * e as u32);
            let mut ends = [pa, pb];
            for (m, &cell) in [x.a, x.b].iter().enumerate() {
                let me = ends[m];
                match attach(cell, me, true, &mut virt) {
                    Some(v) if v != me => ends[m] = v,
                    Some(_) => {
                        attach(cell, me, false, &mut virt);
                        extra_cell.insert(me, cell);
                    }
                    None => {}
                }
            }
            if x.clear < r {
                continue;
            }
            let back: Vec<i32> = x.word.iter().rev().map(|l| -l).collect();
            virt.push((ends[0], ends[1], vec![x.marker(true)], x.len, x.clear, x.word.clone()));
            virt.push((ends[1], ends[0], vec![x.marker(false)], x.len, x.clear, back));
        }
        // Two virtual vertices on one chain (the start, the goal, a passage's ends): the
        // direct way along it too. Without it a route between them would pass a chain end
        // twice, which a simple route may not: on a lone loop (one vertex) no route was left.
        for &(a, c1, m1, out_a) in &on_chains {
            for &(b, c2, m2, out_b) in &on_chains {
                if c1 != c2 || a == b || !out_a || out_b {
                    continue;
                }
                let ch = &self.chains[c1 as usize];
                let path: Vec<u32> = if m1 <= m2 { ch.cells[m1..=m2].to_vec() } else { ch.cells[m2..=m1].iter().rev().copied().collect() };
                let (len, cl) = seg(&path);
                let word = word_of(&path);
                let inner = if path.len() >= 2 { path[1..path.len() - 1].to_vec() } else { vec![] };
                virt.push((a, b, inner, len, cl, word));
            }
        }
        let cell_of = |v: u32| -> usize {
            if v == vs {
                s
            } else if v == vt {
                t
            } else if v >= n + 2 {
                extra_cell[&v]
            } else {
                self.vertex[v as usize] as usize
            }
        };
        // Vertices: the graph's, S, T, then two a passage.
        let nv = n as usize + 2 + 2 * extra.len();
        let (tx, ty) = ((t % w) as f64, (t / w) as f64);
        // The heuristic, each vertex's worked out once (NaN: not yet).
        let mut to_goal = vec![f64::NAN; nv];
        let mut h = |v: u32| {
            let x = &mut to_goal[v as usize];
            if x.is_nan() {
                let c = cell_of(v);
                *x = ((c % w) as f64 - tx).hypot((c / w) as f64 - ty);
            }
            *x
        };
        let mut virt_at: Vec<Vec<usize>> = vec![Vec::new(); nv];
        for (e, vv) in virt.iter().enumerate() {
            virt_at[vv.0 as usize].push(e);
        }
        // Labels: (vertex, word, g, previous label, edge used: chain*2+dir or virtual).
        #[derive(Clone, Copy)]
        enum Via {
            Start,
            Chain(u32, bool),
            Virt(usize),
        }
        let mut words = Words::new();
        let mut labels: Vec<(u32, u32, f64, u32, Via)> = vec![(sv, Words::EMPTY, 0.0, u32::MAX, Via::Start)];
        // Labels settled at each vertex; for each (vertex, word) the least `g` queued and
        // whether it is settled.
        let mut count = vec![0usize; nv];
        let mut state: HashMap<(u32, u32), (f64, bool)> = HashMap::default();
        let mut heap = BinaryHeap::new();
        heap.push(Reverse((h(sv).to_bits(), 0u32)));
        let mut found = Vec::new();
        let simple = |labels: &[(u32, u32, f64, u32, Via)], mut li: u32| {
            let mut seen = HashSet::default();
            while li != u32::MAX {
                if !seen.insert(labels[li as usize].0) {
                    return false;
                }
                li = labels[li as usize].3;
            }
            true
        };
        while let Some(Reverse((_, li))) = heap.pop() {
            let (v, wd, g, _, _) = labels[li as usize];
            if count[v as usize] >= cap {
                continue;
            }
            let st = state.entry((v, wd)).or_insert((f64::INFINITY, false));
            if st.1 {
                continue;
            }
            st.1 = true;
            count[v as usize] += 1;
            if v == tv {
                if simple(&labels, li) {
                    found.push(li);
                    if found.len() == k {
                        break;
                    }
                }
                continue;
            }
            // `word` is read backwards and negated when `back` (a chain walked from b to a).
            let mut relax = |to: u32, len: f64, cl: f64, word: &[i32], back: bool, via: Via, labels: &mut Vec<(u32, u32, f64, u32, Via)>, heap: &mut BinaryHeap<Reverse<(u64, u32)>>| {
                if cl < r {
                    return;
                }
                let mut nw = wd;
                if back {
                    for &x in word.iter().rev() {
                        nw = words.push(nw, -x);
                    }
                } else {
                    for &x in word {
                        nw = words.push(nw, x);
                    }
                }
                if count[to as usize] >= cap {
                    return;
                }
                let ng = g + len;
                let st = state.entry((to, nw)).or_insert((f64::INFINITY, false));
                if st.1 || st.0 <= ng {
                    return;
                }
                st.0 = ng;
                labels.push((to, nw, ng, li, via));
                heap.push(Reverse(((ng + h(to)).to_bits(), (labels.len() - 1) as u32)));
            };
            if v < n {
                for &(c, fwd) in &self.at[v as usize] {
                    let ch = &self.chains[c as usize];
                    if self.spur[c as usize] && ![ch.a, ch.b].iter().any(|&e| e == sv || e == tv) {
                        continue;
                    }
                    let to = if fwd { ch.b } else { ch.a };
                    relax(to, ch.len, ch.clear, &ch.word, !fwd, Via::Chain(c, fwd), &mut labels, &mut heap);
                }
            }
            for &e in &virt_at[v as usize] {
                let vv = &virt[e];
                relax(vv.1, vv.3, vv.4, &vv.5, false, Via::Virt(e), &mut labels, &mut heap);
            }
        }
        found
            .into_iter()
            .map(|mut li| {
                // Walked back from the goal: each label's vertex, then the cells of the edge
                // that led to it, backwards; reversed at the end.
                let mut cells: Vec<usize> = Vec::new();
                while li != u32::MAX {
                    let (v, _, _, prev, via) = labels[li as usize];
                    cells.push(cell_of(v));
                    match via {
                        Via::Start => {}
                        Via::Chain(c, fwd) => {
                            let ch = &self.chains[c as usize];
                            if fwd {
                                cells.extend(ch.cells.iter().rev().map(|&x| x as usize));
                            } else {
                                cells.extend(ch.cells.iter().map(|&x| x as usize));
                            }
                        }
                        Via::Virt(e) => cells.extend(virt[e].2.iter().rev().map(|&x| x as usize)),
                    }
                    li = prev;
                }
                cells.reverse();
                cells
            })
            .collect()
    }
}
