//! Rooms: free space cut at its doorways, for tasks that speak of "the next room" or "the
//! north-east corner" (SPEC §8).
//!
//! A room is a region of free space whose openings to the rest are at most `door_max` squares
//! wide. The *core* of free space is the set of free squares farther than `door_max / 2` from
//! every occupied square (chessboard distance, the edge of the grid counting as occupied); a
//! doorway no wider than `door_max` has no core square, so it cuts the core in two. Each core
//! component of at least `min_core` squares is a room's heart, and every free square joins the
//! heart it reaches first through free space (4-connected, ties to the earlier room), so
//! pockets, doorways and corridors belong to the nearest room.
//!
//! The same function judges tasks on the true TABLE (`utak.tasks`) and resolves them in Utak's
//! world model (`utak.ppa.Controller`), so the controller and the judge mean the same thing.
//!
//! ```
//! use utak_ppa::rooms::rooms;
//! // Two 12x12 rooms side by side, a wall at column 12 with a 3-square doorway.
//! let (w, h) = (25, 12);
//! let mut occ = vec![false; w * h];
//! for j in 0..h { if !(5..8).contains(&j) { occ[j * w + 12] = true; } }
//! let r = rooms(&occ, w, h, 8, 4);
//! assert_eq!(r.count, 2);
//! assert_ne!(r.labels[6 * w + 2], r.labels[6 * w + 22]);
//! assert_eq!(r.labels[6 * w + 12] >= 0, true); // the doorway belongs to a room
//! ```
use std::collections::VecDeque;

/// Room labels of a grid: `labels[j * w + i]` is the room of free square `(i, j)`, or -1 for
/// an occupied square or a free one no room reaches.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rooms {
    pub labels: Vec<i32>,
    pub count: usize,
}

/// Chessboard distance from each square to the nearest occupied square or the grid's edge
/// (an occupied square has 0; a free square on the edge has 1).
pub fn chessboard(occupied: &[bool], w: usize, h: usize) -> Vec<u32> {
    assert_eq!(occupied.len(), w * h, "occupied must have w * h squares");
    let mut d = vec![u32::MAX; w * h];
    let mut q = VecDeque::new();
    for j in 0..h {
        for i in 0..w {
            let k = j * w + i;
            if occupied[k] {
                d[k] = 0;
                q.push_back(k);
            } else if i == 0 || j == 0 || i + 1 == w || j + 1 == h {
                d[k] = 1;
                q.push_back(k);
            }
        }
    }
    while let Some(k) = q.pop_front() {
        let (i, j) = ((k % w) as i64, (k / w) as i64);
        for dj in -1..=1i64 {
            for di in -1..=1i64 {
                let (a, b) = (i + di, j + dj);
                if a < 0 || b < 0 || a >= w as i64 || b >= h as i64 {
                    continue;
                }
                let n = b as usize * w + a as usize;
                if d[n] > d[k] + 1 {
                    d[n] = d[k] + 1;
                    q.push_back(n);
                }
            }
        }
    }
    d
}

/// Label the rooms of `occupied` (row-major, `w` by `h`; see the module docs).
pub fn rooms(occupied: &[bool], w: usize, h: usize, door_max: u32, min_core: usize) -> Rooms {
    let d = chessboard(occupied, w, h);
    let core: Vec<bool> = d.iter().map(|&v| v > door_max / 2).collect();
    let mut labels = vec![-1i32; w * h];
    let mut count = 0usize;
    let mut comp = vec![-1i64; w * h];
    let mut q = VecDeque::new();
    let mut members = Vec::new();
    let mut seeds: Vec<usize> = Vec::new();
    for start in 0..w * h {
        if !core[start] || comp[start] >= 0 {
            continue;
        }
        comp[start] = start as i64;
        members.clear();
        q.push_back(start);
        while let Some(k) = q.pop_front() {
            members.push(k);
            for n in neighbours4(k, w, h) {
                if core[n] && comp[n] < 0 {
                    comp[n] = start as i64;
                    q.push_back(n);
                }
            }
        }
        if members.len() >= min_core {
            for &k in &members {
                labels[k] = count as i32;
            }
            seeds.extend(members.iter().copied());
            count += 1;
        }
    }
    // Grow every heart at once through free space, in waves, so a square joins the nearest.
    let mut frontier: VecDeque<usize> = seeds.into_iter().collect();
    while let Some(k) = frontier.pop_front() {
        for n in neighbours4(k, w, h) {
            if !occupied[n] && labels[n] < 0 {
                labels[n] = labels[k];
                frontier.push_back(n);
            }
        }
    }
    Rooms { labels, count }
}

fn neighbours4(k: usize, w: usize, h: usize) -> impl Iterator<Item = usize> {
    let (i, j) = (k % w, k / w);
    let mut out = [usize::MAX; 4];
    if i > 0 {
        out[0] = k - 1;
    }
    if i + 1 < w {
        out[1] = k + 1;
    }
    if j > 0 {
        out[2] = k - w;
    }
    if j + 1 < h {
        out[3] = k + w;
    }
    out.into_iter().filter(|&n| n != usize::MAX)
}

/// Which squares can be seen from point `(x, y)` (grid coordinates, square `(i, j)` covering
/// `[i, i+1] x [j, j+1]`): a square is visible when the segment from the point to its centre
/// crosses no occupied square's interior other than its own. Used for "around the corner".
///
/// ```
/// use utak_ppa::rooms::visible_from;
/// let (w, h) = (5, 3);
/// let mut occ = vec![false; w * h];
/// occ[1 * w + 2] = true; // a post in the middle
/// let v = visible_from(&occ, w, h, (0.5, 1.5));
/// assert!(v[1 * w + 1] && !v[1 * w + 3] && v[0] && v[2 * w + 1]);
/// ```
pub fn visible_from(occupied: &[bool], w: usize, h: usize, from: (f64, f64)) -> Vec<bool> {
    let mut out = vec![false; w * h];
    for j in 0..h {
        for i in 0..w {
            let to = (i as f64 + 0.5, j as f64 + 0.5);
            out[j * w + i] = clear(occupied, w, h, from, to, (i, j));
        }
    }
    out
}

fn clear(
    occ: &[bool],
    w: usize,
    h: usize,
    a: (f64, f64),
    b: (f64, f64),
    own: (usize, usize),
) -> bool {
    let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
    let n = (len * 4.0).ceil().max(1.0) as usize;
    for s in 0..=n {
        let t = s as f64 / n as f64;
        let (x, y) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        if x < 0.0 || y < 0.0 {
            return false;
        }
        let (i, j) = (x.floor() as usize, y.floor() as usize);
        if i >= w || j >= h {
            return false;
        }
        if (i, j) != own && occ[j * w + i] {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doorway_wider_than_door_max_joins_the_rooms() {
        let (w, h) = (25, 20);
        let mut occ = vec![false; w * h];
        for j in 0..h {
            if !(5..15).contains(&j) {
                occ[j * w + 12] = true;
            }
        }
        assert_eq!(rooms(&occ, w, h, 8, 4).count, 1);
        assert_eq!(rooms(&occ, w, h, 10, 4).count, 2);
    }

    #[test]
    fn chessboard_matches_brute_force() {
        let (w, h) = (9, 7);
        let occ: Vec<bool> = (0..w * h).map(|k| (k * 7919) % 11 == 0).collect();
        let d = chessboard(&occ, w, h);
        for j in 0..h {
            for i in 0..w {
                let edge = (i.min(j).min(w - 1 - i).min(h - 1 - j) + 1) as u32;
                let mut best = edge;
                for b in 0..h {
                    for a in 0..w {
                        if occ[b * w + a] {
                            best = best.min(
                                (a as i64 - i as i64)
                                    .unsigned_abs()
                                    .max((b as i64 - j as i64).unsigned_abs())
                                    as u32,
                            );
                        }
                    }
                }
                assert_eq!(d[j * w + i], best, "square ({i}, {j})");
            }
        }
    }
}
