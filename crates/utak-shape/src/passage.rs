//! Re-projection where two objects touch on the screen (IV.4.5).
//!
//! Where cells of different objects meet (a cell carrying two names, or two 8-adjacent
//! cells with no name in common), the screen cannot say whether Utak can pass between them.
//! Each such place (an 8-connected cluster of touching cells, no more than
//! [`MAX_CLUSTER`] cells across) gets a small window, two cells wider on every side, that is
//! projected again `factor` times finer. The free cells of the coarse window fall into
//! pieces that the touching objects separate; wherever the fine screen joins two pieces, the
//! fine shortest path between their cells nearest the touch is a [`Passage`], which
//! path-finding splices in as an extra edge ([`crate::pathfind::Planner::with_passages`]).

use crate::astar::{search, Heuristic};
use crate::screen::{Screen, Window};
use utak_tabletop::geom::P2;

/// Touch clusters wider or taller than this many cells are long contacts (a wall against the
/// verge), not passages, and are not re-projected.
pub const MAX_CLUSTER: usize = 16;

/// A passage found at finer resolution between two objects that touch on the screen.
#[derive(Clone, Debug, PartialEq)]
pub struct Passage {
    /// Ids of the objects that touch there.
    pub objects: Vec<u32>,
    /// Coarse free cell on one side.
    pub from: (usize, usize),
    /// Coarse free cell on the other side.
    pub to: (usize, usize),
    /// The fine path, world coordinates, from `from`'s centre to `to`'s.
    pub points: Vec<P2>,
    /// Its length (world units).
    pub length: f64,
    /// Least clearance along it (world units), by the fine screen's cells.
    pub clearance: f64,
}

fn touching(scr: &Screen, i: usize, j: usize) -> bool {
    let c = scr.index(i, j);
    if scr.is_free(c) {
        return false;
    }
    let mine = scr.labels(c);
    if mine.len() >= 2 {
        return true;
    }
    for dj in -1i64..=1 {
        for di in -1i64..=1 {
            let (a, b) = (i as i64 + di, j as i64 + dj);
            if (di, dj) == (0, 0) || a < 0 || b < 0 || a as usize >= scr.width() || b as usize >= scr.height() {
                continue;
            }
            let other = scr.labels(scr.index(a as usize, b as usize));
            if !other.is_empty() && other.iter().all(|o| !mine.contains(o)) {
                return true;
            }
        }
    }
    false
}

/// Find the passages of a screen, re-projecting `factor` times finer (odd, so coarse cell
/// centres are fine cell centres).
///
/// ```
/// use utak_shape::{screen::{Screen, Window}, passage::passages, P2};
/// // Two blocks 0.4 apart: on the unit screen they share a column of cells.
/// let a = vec![P2::new(2.0, 0.0), P2::new(5.3, 0.0), P2::new(5.3, 10.0), P2::new(2.0, 10.0)];
/// let b = vec![P2::new(5.7, 0.0), P2::new(9.0, 0.0), P2::new(9.0, 10.0), P2::new(5.7, 10.0)];
/// let scr = Screen::from_polygons(&[("a".into(), a), ("b".into(), b)], Window::bounds(0.0, -6.0, 11.0, 16.0, 1.0)).unwrap();
/// let found = passages(&scr, 9);
/// assert!(!found.is_empty());
/// assert!(found.iter().all(|p| p.points.iter().all(|q| q.x > 5.3 && q.x < 5.7 || q.y < 0.0 || q.y > 10.0)));
/// ```
pub fn passages(scr: &Screen, factor: usize) -> Vec<Passage> {
    let factor = if factor % 2 == 0 { factor + 1 } else { factor.max(3) };
    let (w, h) = (scr.width(), scr.height());
    let mut touch = vec![false; w * h];
    for j in 0..h {
        for i in 0..w {
            touch[j * w + i] = touching(scr, i, j);
        }
    }
    let mut seen = vec![false; w * h];
    let mut out = Vec::new();
    for start in 0..w * h {
        if !touch[start] || seen[start] {
            continue;
        }
        let mut stack = vec![start];
        seen[start] = true;
        let (mut i0, mut i1, mut j0, mut j1) = (usize::MAX, 0, usize::MAX, 0);
        let mut objects: Vec<u32> = Vec::new();
        while let Some(c) = stack.pop() {
            let (i, j) = (c % w, c / w);
            (i0, i1, j0, j1) = (i0.min(i), i1.max(i), j0.min(j), j1.max(j));
            for &o in scr.labels(c) {
                if !objects.contains(&o) {
                    objects.push(o);
                }
            }
            for dj in -1i64..=1 {
                for di in -1i64..=1 {
                    let (a, b) = (i as i64 + di, j as i64 + dj);
                    if a >= 0 && b >= 0 && (a as usize) < w && (b as usize) < h {
                        let m = b as usize * w + a as usize;
                        if touch[m] && !seen[m] {
                            seen[m] = true;
                            stack.push(m);
                        }
                    }
                }
            }
        }
        if i1 - i0 + 1 > MAX_CLUSTER || j1 - j0 + 1 > MAX_CLUSTER {
            continue;
        }
        objects.sort_unstable();
        let (bi0, bj0) = (i0.saturating_sub(2), j0.saturating_sub(2));
        let (bi1, bj1) = ((i1 + 2).min(w - 1), (j1 + 2).min(h - 1));
        out.extend(reproject(scr, (bi0, bj0, bi1, bj1), ((i0 + i1) as f64 / 2.0, (j0 + j1) as f64 / 2.0), factor, &objects));
    }
    out
}

fn reproject(scr: &Screen, b: (usize, usize, usize, usize), centre: (f64, f64), factor: usize, objects: &[u32]) -> Vec<Passage> {
    let (bi0, bj0, bi1, bj1) = b;
    let (bw, bh) = (bi1 - bi0 + 1, bj1 - bj0 + 1);
    // Pieces of coarse free cells inside the box (8-connected, a diagonal needing a free side).
    let free = |i: i64, j: i64| i >= bi0 as i64 && j >= bj0 as i64 && i <= bi1 as i64 && j <= bj1 as i64 && scr.free_at(i, j);
    let mut piece = vec![u32::MAX; bw * bh];
    let mut reps: Vec<(f64, (usize, usize))> = Vec::new();
    for jj in 0..bh {
        for ii in 0..bw {
            let (i, j) = ((bi0 + ii) as i64, (bj0 + jj) as i64);
            if !free(i, j) || piece[jj * bw + ii] != u32::MAX {
                continue;
            }
            let id = reps.len() as u32;
            let mut best = (f64::INFINITY, (0, 0));
            let mut stack = vec![(i, j)];
            piece[jj * bw + ii] = id;
            while let Some((x, y)) = stack.pop() {
                let d = (x as f64 - centre.0).hypot(y as f64 - centre.1);
                if d < best.0 {
                    best = (d, (x as usize, y as usize));
                }
                for dy in -1i64..=1 {
                    for dx in -1i64..=1 {
                        let (a, c) = (x + dx, y + dy);
                        if (dx, dy) == (0, 0) || !free(a, c) || (dx != 0 && dy != 0 && !free(x + dx, y) && !free(x, y + dy)) {
                            continue;
                        }
                        let k = (c as usize - bj0) * bw + (a as usize - bi0);
                        if piece[k] == u32::MAX {
                            piece[k] = id;
                            stack.push((a, c));
                        }
                    }
                }
            }
            reps.push(best);
        }
    }
    if reps.len() < 2 {
        return vec![];
    }
    let win = &scr.window;
    let fine_win = Window {
        origin: win.to_world(P2::new(bi0 as f64, bj0 as f64)),
        rotation: win.rotation,
        resolution: win.resolution * factor as f64,
        cols: bw * factor,
        rows: bh * factor,
    };
    let Ok(fine) = scr.reproject(fine_win) else { return vec![] };
    let blocked = fine.blocked();
    let fm = crate::distance::FeatureMap::new(&blocked, fine.width(), fine.height());
    let mut out = Vec::new();
    for a in 0..reps.len() {
        for b in a + 1..reps.len() {
            let (ca, cb) = (reps[a].1, reps[b].1);
            let fa = ((ca.0 - bi0) * factor + factor / 2, (ca.1 - bj0) * factor + factor / 2);
            let fb = ((cb.0 - bi0) * factor + factor / 2, (cb.1 - bj0) * factor + factor / 2);
            let r = search(&blocked, fine.width(), fine.height(), fa, fb, Heuristic::Octile, false);
            let Some(cells) = r.cells else { continue };
            let centre = fine.centre_fn();
            let points: Vec<P2> = cells.iter().map(|&(i, j)| centre(i as i64, j as i64)).collect();
            let clearance = cells.iter().map(|&(i, j)| fm.cell_clearance(j * fine.width() + i)).fold(f64::INFINITY, f64::min) * fine.window.cell_size();
            out.push(Passage { objects: objects.to_vec(), from: ca, to: cb, points, length: r.length * fine.window.cell_size(), clearance });
        }
    }
    out
}
