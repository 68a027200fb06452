//! Utak's walks between grasps: a shortest way over free squares (centre to centre, as his
//! point may go without touching a closed occupied square), pulled straight where one slide
//! does it, each slide checked with the simulator's own contact.

use std::collections::VecDeque;

use utak_tabletop::geom::{direction, P2};
use utak_tabletop::probe::Probe;

use crate::plan::Step;

/// The compass direction (radians clockwise from north) of `v`, in `[0, 2 pi)`.
pub(crate) fn bearing(v: P2) -> f64 {
    v.x.atan2(v.y).rem_euclid(std::f64::consts::TAU)
}

/// Where a slide (or a pushto) of `d` along `dir` from `p` ends, computed as TABLETOP does.
pub(crate) fn advance(p: P2, d: f64, dir: f64) -> P2 {
    p + direction(dir) * d
}

/// Utak's walk from `from` to `to` with the world as the probe holds it (object at rest):
/// the slides and where they end (bit for bit as TABLETOP moves him), or None.
pub(crate) fn walk(p: &Probe, from: P2, to: P2) -> Option<(Vec<Step>, P2, f64)> {
    let t = p.view();
    let (w, h) = (t.width() as i64, t.height() as i64);
    let sq = |q: P2| (q.x.floor() as i64, q.y.floor() as i64);
    let (s0, s1) = (sq(from), sq(to));
    let free = |i: i64, j: i64| i >= 0 && j >= 0 && i < w && j < h && (!t.occupied(i, j) || (i, j) == s0);
    if !free(s1.0, s1.1) {
        return None;
    }
    let idx = |i: i64, j: i64| (j * w + i) as usize;
    let mut prev = vec![u32::MAX; (w * h) as usize];
    prev[idx(s0.0, s0.1)] = idx(s0.0, s0.1) as u32;
    let mut queue = VecDeque::from([s0]);
    while let Some((i, j)) = queue.pop_front() {
        if (i, j) == s1 {
            break;
        }
        for (di, dj) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
            let (a, b) = (i + di, j + dj);
            // A diagonal step passes the corner shared by four squares: all must be free.
            if !free(a, b) || (di != 0 && dj != 0 && !(free(i + di, j) && free(i, j + dj))) {
                continue;
            }
            if prev[idx(a, b)] == u32::MAX {
                prev[idx(a, b)] = idx(i, j) as u32;
                queue.push_back((a, b));
            }
        }
    }
    if prev[idx(s1.0, s1.1)] == u32::MAX {
        return None;
    }
    let mut squares = vec![idx(s1.0, s1.1)];
    while *squares.last().unwrap() != idx(s0.0, s0.1) {
        squares.push(prev[*squares.last().unwrap()] as usize);
    }
    squares.reverse();
    let centre = |s: usize| P2::new((s as i64 % w) as f64 + 0.5, (s as i64 / w) as f64 + 0.5);
    let mut points = vec![from];
    points.extend(squares.iter().map(|&s| centre(s)));
    points.push(to);
    pull_straight(&points, |a, d, dir| p.slide_clear(a, d, dir))
}

/// Follow `points` by straight moves, each as far along the list as one clear move reaches
/// (the list's own legs are expected to be clear; if one is not, there is no walk).
pub(crate) fn pull_straight(points: &[P2], clear: impl Fn(P2, f64, f64) -> bool) -> Option<(Vec<Step>, P2, f64)> {
    let mut steps = Vec::new();
    let mut at = points[0];
    let mut i = 0;
    let mut length = 0.0;
    while i + 1 < points.len() {
        let mut moved = false;
        for j in (i + 1..points.len()).rev() {
            let v = points[j] - at;
            let d = v.norm();
            if d < 1e-12 {
                i = j;
                moved = true;
                break;
            }
            let dir = bearing(v);
            if clear(at, d, dir) {
                steps.push(Step::Slide(d, dir));
                at = advance(at, d, dir);
                length += d;
                i = j;
                moved = true;
                break;
            }
        }
        if !moved {
            return None;
        }
    }
    Some((steps, at, length))
}
