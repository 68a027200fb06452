//! The data-parallel variant (V.2.6): wavefront expansion instead of raster scans.
//!
//! Heights: rounds of relaxation over the wavefront (the cells next to a cell that changed
//! in the previous round), each round computed in parallel from the previous round's values
//! and then applied; it stops when nothing changes, at the unique shortest distances.
//! Contacts: cells grouped by `floor(height)`; all parents of a cell lie in lower groups
//! (every link is at least 1 long), so each group's unions are computed in parallel once the
//! groups below are done. Constructed ridge points are a per-cell test, done in parallel by
//! rows. The results are identical to the serial ones, since each quantity is uniquely
//! defined.
use rayon::prelude::*;

use crate::arith::{floor_exact, Exact};
use crate::contact::{neighbourly_sets, Contacts};
use crate::grid::{Connectivity, Grid};
use crate::skel1::{links, offsets, Heights};
use crate::skel3::RidgePoints;

/// Heights and contacts by the parallel wavefront.
pub fn heights_and_contacts(g: &Grid, conn: Connectivity) -> (Heights, Contacts) {
    if conn == Connectivity::Euclidean {
        return crate::euclid::heights_and_contacts(g);
    }
    let n = g.labels.len();
    let (up, lo) = links(conn);
    let mut all = offsets(g, &up);
    all.extend(offsets(g, &lo));
    let mut exact = vec![Exact::ZERO; n];
    let mut value = vec![0.0f64; n];
    let mut mark = vec![false; n];
    let mut front: Vec<u32> = Vec::new();
    for p in g.interior() {
        if g.labels[p] == 0 {
            value[p] = f64::INFINITY;
            let near = all.iter().any(|&(o, _, _)| g.labels[(p as isize + o) as usize] != 0);
            if near {
                mark[p] = true;
                front.push(p as u32);
            }
        }
    }
    while !front.is_empty() {
        let changes: Vec<(u32, Exact)> = front
            .par_iter()
            .filter_map(|&p| {
                let p = p as usize;
                let mut best: Option<Exact> = (value[p] != f64::INFINITY).then_some(exact[p]);
                for &(o, t, _) in &all {
                    let q = (p as isize + o) as usize;
                    if value[q] == f64::INFINITY {
                        continue;
                    }
                    let c = exact[q].add(&t);
                    if best.is_none_or(|b| c.cmp_exact(&b).is_lt()) {
                        best = Some(c);
                    }
                }
                let b = best?;
                (value[p] == f64::INFINITY || b != exact[p]).then_some((p as u32, b))
            })
            .collect();
        for &p in &front {
            mark[p as usize] = false;
        }
        let mut next = Vec::new();
        for &(p, e) in &changes {
            exact[p as usize] = e;
            value[p as usize] = e.value();
        }
        for &(p, _) in &changes {
            for &(o, _, _) in &all {
                let q = (p as isize + o) as usize;
                if g.labels[q] == 0 && !mark[q] {
                    mark[q] = true;
                    next.push(q as u32);
                }
            }
        }
        next.sort_unstable();
        front = next;
    }
    let heights = Heights::whole(exact, value);
    let contacts = contacts_by_levels(g, &heights, &all);
    (heights, contacts)
}

fn contacts_by_levels(g: &Grid, h: &Heights, all: &[(isize, Exact, f64)]) -> Contacts {
    let n = g.labels.len();
    let mut levels: Vec<Vec<u32>> = Vec::new();
    for p in g.interior() {
        if g.labels[p] == 0 {
            let k = floor_exact(&h.exact(p)) as usize;
            if k >= levels.len() {
                levels.resize(k + 1, Vec::new());
            }
            levels[k].push(p as u32);
        }
    }
    let mut single: Vec<u32> = (0..n as u32).collect();
    let mut sets: Vec<Option<Vec<u32>>> = vec![None; n];
    for level in &levels {
        let out: Vec<(u32, Vec<u32>)> = level
            .par_iter()
            .map(|&p| {
                let p = p as usize;
                let mut s: Vec<u32> = Vec::new();
                for &(o, t, _) in all {
                    let q = (p as isize + o) as usize;
                    if h.exact(p) == h.exact(q).add(&t) {
                        match &sets[q] {
                            Some(v) => s.extend_from_slice(v),
                            None => s.push(single[q]),
                        }
                    }
                }
                s.sort_unstable();
                s.dedup();
                (p as u32, s)
            })
            .collect();
        for (p, s) in out {
            if s.len() == 1 {
                single[p as usize] = s[0];
            } else {
                sets[p as usize] = Some(s);
            }
        }
    }
    let multi: Vec<(usize, Vec<u32>)> =
        sets.into_iter().enumerate().filter_map(|(p, s)| s.map(|s| (p, s))).collect();
    Contacts::from_parts(single, multi)
}

/// Constructed ridge points, rows in parallel.
pub fn ridge_points(g: &Grid, c: &Contacts) -> RidgePoints {
    let n = g.labels.len();
    let pw = g.pw;
    let rows: Vec<(Vec<bool>, Vec<bool>)> = (0..g.ph)
        .into_par_iter()
        .map(|y| {
            let mut e = vec![false; pw];
            let mut s = vec![false; pw];
            if y >= crate::grid::PAD && y < g.ph - crate::grid::PAD {
                for x in crate::grid::PAD..pw - crate::grid::PAD {
                    let p = y * pw + x;
                    if g.labels[p] != 0 {
                        continue;
                    }
                    let cp = c.get(p);
                    e[x] = g.labels[p + 1] == 0 && !neighbourly_sets(cp, c.get(p + 1), pw);
                    s[x] = g.labels[p + pw] == 0 && !neighbourly_sets(cp, c.get(p + pw), pw);
                }
            }
            (e, s)
        })
        .collect();
    let mut east = Vec::with_capacity(n);
    let mut south = Vec::with_capacity(n);
    for (e, s) in rows {
        east.extend(e);
        south.extend(s);
    }
    RidgePoints { east, south }
}
