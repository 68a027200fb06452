//! Telling routes apart by topology (V.1: "two paths are topologically distinct if neither can
//! be continuously deformed into the other").
//!
//! Obstacle cells are grouped into 8-connected components (cells touching at a corner block a
//! diagonal step, so they are one obstacle). A component that touches the screen's edge is part
//! of the boundary; every other one is a *hole*. From each hole's top cell a *cut* runs up its
//! column through free cells to the next obstacle cell. Each cut ends on an obstacle that is
//! higher than the hole, so holes, cuts and boundary form a tree and the free cells minus the
//! cuts are simply connected: two cell paths with the same ends are homotopic exactly when the
//! reduced words of their signed cut crossings are equal (the crossings spell an element of
//! the free group on the holes).
//!
//! A step between columns `c - 1` and `c` crosses a cut in column `c` when its end in column `c`
//! is one of the cut's cells (the cut sits just west of the column's centre line).

use crate::screen::Screen;
use rustc_hash::FxHashMap as HashMap;

/// One hole: an obstacle component that does not touch the screen's edge.
#[derive(Clone, Debug, PartialEq)]
pub struct Hole {
    /// Its top cell (highest row, then lowest column).
    pub top: (usize, usize),
    /// Number of cells.
    pub cells: usize,
    /// Ids of the objects on its cells, ascending.
    pub objects: Vec<u32>,
}

/// The holes of a screen and their cuts.
///
/// ```
/// use utak_shape::{screen::{Screen, Window}, homotopy::Cuts, P2};
/// let sq = vec![P2::new(3.0, 3.0), P2::new(5.0, 3.0), P2::new(5.0, 5.0), P2::new(3.0, 5.0)];
/// let scr = Screen::from_polygons(&[("sq".into(), sq)], Window::bounds(0.0, 0.0, 8.0, 8.0, 1.0)).unwrap();
/// let cuts = Cuts::new(&scr);
/// assert_eq!(cuts.holes.len(), 1);
/// assert_eq!(cuts.crossing((2, 6), (3, 6)), Some(1));   // eastward over the cut above the square
/// assert_eq!(cuts.crossing((3, 6), (2, 6)), Some(-1));
/// assert_eq!(cuts.crossing((2, 1), (3, 1)), None);      // below it: no cut
/// ```
#[derive(Clone, Debug)]
pub struct Cuts {
    /// The holes; hole `k` crosses as letter `k + 1`.
    pub holes: Vec<Hole>,
    cols: Vec<Vec<(u32, u32, u32)>>,
    /// Component of every cell: 0 free, 1 the boundary, `k + 2` hole `k`.
    pub component: Vec<u32>,
}

impl Cuts {
    /// Find the holes and cuts of a screen.
    pub fn new(scr: &Screen) -> Cuts {
        let (w, h) = (scr.width(), scr.height());
        let mut comp = vec![0u32; w * h];
        let mut holes = Vec::new();
        let mut stack = Vec::new();
        let mut raw: Vec<(bool, Hole)> = Vec::new();
        let mut tmp = vec![u32::MAX; w * h];
        for start in 0..w * h {
            if scr.is_free(start) || tmp[start] != u32::MAX {
                continue;
            }
            let id = raw.len() as u32;
            tmp[start] = id;
            stack.push(start);
            let mut edge = false;
            let mut hole = Hole { top: (start % w, start / w), cells: 0, objects: vec![] };
            while let Some(c) = stack.pop() {
                let (i, j) = (c % w, c / w);
                hole.cells += 1;
                if j > hole.top.1 || (j == hole.top.1 && i < hole.top.0) {
                    hole.top = (i, j);
                }
                for &o in scr.labels(c) {
                    if !hole.objects.contains(&o) {
                        hole.objects.push(o);
                    }
                }
                if i == 0 || j == 0 || i == w - 1 || j == h - 1 {
                    edge = true;
                }
                for dj in -1i64..=1 {
                    for di in -1i64..=1 {
                        let (a, b) = (i as i64 + di, j as i64 + dj);
                        if a < 0 || b < 0 || a >= w as i64 || b >= h as i64 {
                            continue;
                        }
                        let n = b as usize * w + a as usize;
                        if !scr.is_free(n) && tmp[n] == u32::MAX {
                            tmp[n] = id;
                            stack.push(n);
                        }
                    }
                }
            }
            hole.objects.sort_unstable();
            raw.push((edge, hole));
        }
        let mut map = vec![1u32; raw.len()];
        for (k, (edge, hole)) in raw.into_iter().enumerate() {
            if !edge {
                map[k] = holes.len() as u32 + 2;
                holes.push(hole);
            }
        }
        for c in 0..w * h {
            if tmp[c] != u32::MAX {
                comp[c] = map[tmp[c] as usize];
            }
        }
        let mut cols: Vec<Vec<(u32, u32, u32)>> = vec![Vec::new(); w];
        for (k, hole) in holes.iter().enumerate() {
            let (i, top) = hole.top;
            let mut j = top + 1;
            while j < h && scr.is_free(j * w + i) {
                j += 1;
            }
            if j > top + 1 {
                cols[i].push((top as u32 + 1, j as u32, k as u32));
            }
        }
        Cuts { holes, cols, component: comp }
    }
    /// The signed letter (`+(k + 1)` eastward, `-(k + 1)` westward over hole `k`'s cut) of a
    /// step between 8-adjacent cells, if it crosses a cut.
    pub fn crossing(&self, from: (usize, usize), to: (usize, usize)) -> Option<i32> {
        let (col, row, sign) = if to.0 == from.0 + 1 {
            (to.0, to.1, 1)
        } else if from.0 == to.0 + 1 {
            (from.0, from.1, -1)
        } else {
            return None;
        };
        self.cols[col]
            .iter()
            .find(|&&(j0, j1, _)| (row as u32) >= j0 && (row as u32) < j1)
            .map(|&(_, _, k)| sign * (k as i32 + 1))
    }
}

/// Reduced words in the free group on the holes, interned as nodes of a trie so that a word
/// is one `u32` and appending a letter is one step.
///
/// ```
/// use utak_shape::homotopy::Words;
/// let mut w = Words::new();
/// let a = w.push(Words::EMPTY, 3);
/// let ab = w.push(a, -1);
/// assert_eq!(w.push(ab, 1), a);                 // b b^-1 cancels
/// assert_eq!(w.letters(ab), vec![3, -1]);
/// ```
#[derive(Clone, Debug, Default)]
pub struct Words {
    parent: Vec<u32>,
    letter: Vec<i32>,
    child: HashMap<(u32, i32), u32>,
}

impl Words {
    /// The empty word.
    pub const EMPTY: u32 = 0;
    /// A trie holding only the empty word.
    pub fn new() -> Words {
        Words { parent: vec![0], letter: vec![0], child: HashMap::default() }
    }
    /// The reduced word `w x`.
    pub fn push(&mut self, w: u32, x: i32) -> u32 {
        if w != Self::EMPTY && self.letter[w as usize] == -x {
            return self.parent[w as usize];
        }
        if let Some(&c) = self.child.get(&(w, x)) {
            return c;
        }
        let id = self.parent.len() as u32;
        self.parent.push(w);
        self.letter.push(x);
        self.child.insert((w, x), id);
        id
    }
    /// The letters of a word, first to last.
    pub fn letters(&self, mut w: u32) -> Vec<i32> {
        let mut out = Vec::new();
        while w != Self::EMPTY {
            out.push(self.letter[w as usize]);
            w = self.parent[w as usize];
        }
        out.reverse();
        out
    }
}
