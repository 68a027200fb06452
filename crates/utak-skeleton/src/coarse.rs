//! The removals of the coarse pass of ridge-following, followed only where they can differ
//! from the plain grassfire.
//!
//! The coarse pass ([`crate::ridge::coarse`]) visits the free cells that are not anchors in
//! order of key (bucket `floor(4 * height)`, then raster position) and removes each that is
//! simple at its visit; after each bucket it looks again at cells kept earlier whose
//! neighbourhood changed. Almost every cell is simply removed at its visit: its neighbours
//! lower in key are gone by then, those higher are there. So the whole order is not needed.
//!
//! The *predicted* neighbourhood of a cell at its visit takes every neighbour as there
//! exactly when it is an anchor, or a free cell later in key. A cell whose predicted
//! neighbourhood is simple, and none of whose earlier neighbours was ever kept at its own
//! visit, sees exactly its prediction when visited and is removed; nothing looks at it
//! again (only cells kept at their visit are looked at again). So only these need following
//! in order (the *followed* cells): the cells whose prediction is not simple (seeds), and,
//! as they are met, the later neighbours of any followed cell kept at its visit. A followed
//! cell's visit sees each neighbour as the full pass would: a followed one as followed so
//! far, any other as predicted (gone when earlier in key, there when later). The cells kept
//! are then exactly those of the full pass, bit for bit (pinned to it on thousands of
//! images in the tests). On the benchmark room of axis-aligned walls no cell needs
//! following; on SHAPE's 1024² screen of slanted polygons about one free cell in thirty.
use crate::grid::Grid;
use crate::ridge::{ANCHOR, DONE, IN, QUEUED};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A cell followed in order (see the module documentation).
const FOLLOWED: u8 = 16;

/// Offsets of the 8 neighbours in the order of [`crate::ridge::RING`] (bit `k` of a mask),
/// and whether each comes after the cell in raster order.
fn ring(pw: usize) -> ([isize; 8], [bool; 8]) {
    let pw = pw as isize;
    ([1, 1 - pw, -pw, -1 - pw, -1, pw - 1, pw, pw + 1], [true, false, false, false, false, true, true, true])
}

/// The coarse pass's removals on the state bytes `st` (free cells [`IN`], anchors also
/// [`ANCHOR`]) with each free cell's bucket; afterwards a cell is kept when its [`IN`] bit
/// is set, as after visiting every cell in order.
pub(crate) fn remove(g: &Grid, st: &mut [u8], bucket: &[u16], table: &[bool; 256]) {
    crate::hint::wide(|| remove_body(g, st, bucket, table))
}

/// [`remove`]'s work, inlined into the caller's instruction set.
#[inline(always)]
fn remove_body(g: &Grid, st: &mut [u8], bucket: &[u16], table: &[bool; 256]) {
    let (pw, w) = (g.pw, g.w);
    let pad = crate::grid::PAD;
    let mut seeds: Vec<(u16, u32)> = Vec::new();
    let mut masks = vec![0u8; w];
    for j in 0..g.h {
        let r = (j + pad) * pw + pad;
        predicted_masks(st, bucket, r, w, pw, &mut masks);
        // The seeds are rare: flag them for the whole row without branches (vectorised),
        // then look for them only in rows that have any.
        let mut any = false;
        for (m, &s) in masks.iter_mut().zip(&st[r..r + w]) {
            let seed = s == IN && !simple(*m);
            *m = seed as u8;
            any |= seed;
        }
        if any {
            for (i, &seed) in masks.iter().enumerate() {
                if seed != 0 {
                    seeds.push((bucket[r + i], (r + i) as u32));
                }
            }
        }
    }
    seeds.sort_unstable();
    for &(_, p) in &seeds {
        st[p as usize] |= FOLLOWED;
    }
    follow(st, bucket, pw, table, &seeds);
    // Every cell never followed went at its visit.
    for s in st.iter_mut() {
        *s &= if *s & (ANCHOR | FOLLOWED) == 0 { !IN } else { !0 };
    }
}

/// Whether a point with neighbourhood mask `m` is simple ([`crate::ridge::simple_table`])
/// by Yokoi's connectivity number for 8-connected foreground, which is 1 exactly then: the
/// number of HV neighbours out, less those also out with the next two neighbours round the
/// ring. In byte arithmetic, so that a row of masks is tested at once.
#[inline(always)]
fn simple(m: u8) -> bool {
    let out = !m;
    let run = out & out.rotate_right(1) & out.rotate_right(2);
    let hv = |x: u8| (x & 1) + (x >> 2 & 1) + (x >> 4 & 1) + (x >> 6 & 1);
    hv(out) == hv(run) + 1
}

/// The predicted neighbourhood masks of the cells of the row starting at padded index `r`
/// (`w` cells): bit `k` set when neighbour `k` is an anchor, or free and later in key. A
/// neighbour at a time over the whole row, without branches, so that it vectorises; a cell
/// that is not a free non-anchor gets some mask, never used.
#[inline(always)]
fn predicted_masks(st: &[u8], bucket: &[u16], r: usize, w: usize, pw: usize, out: &mut [u8]) {
    let (offs, after) = ring(pw);
    let out = &mut out[..w];
    out.fill(0);
    let b = &bucket[r..r + w];
    for k in 0..8 {
        let q = (r as isize + offs[k]) as usize;
        let (sq, bq) = (&st[q..q + w], &bucket[q..q + w]);
        let tie = after[k];
        for i in 0..w {
            // Later in key: a higher bucket, or the same one and later in raster order.
            let later = bq[i] > b[i] || (tie && bq[i] == b[i]);
            let there = sq[i] & ANCHOR != 0 || (sq[i] & IN != 0 && later);
            out[i] |= (there as u8) << k;
        }
    }
}

/// The visits of the followed cells in key order, starting from `seeds` (sorted), adding
/// the later neighbours of each cell kept at its visit; after each bucket, the second looks
/// of the full pass (only followed cells are ever looked at again).
fn follow(st: &mut [u8], bucket: &[u16], pw: usize, table: &[bool; 256], seeds: &[(u16, u32)]) {
    let (offs, _) = ring(pw);
    // Followed cells met on the way (seeds are taken from their sorted list).
    let mut met: BinaryHeap<Reverse<(u16, u32)>> = BinaryHeap::new();
    let mut queue: Vec<u32> = Vec::new();
    let mut next_seed = 0;
    let mut current: Option<u16> = None;
    loop {
        let seed = seeds.get(next_seed).copied();
        let heap = met.peek().map(|r| r.0);
        let next = match (seed, heap) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        if let Some(b) = current.filter(|&b| next.is_none_or(|n| n.0 != b)) {
            // The bucket is done: the second looks, at its end.
            let mut head = 0;
            while head < queue.len() {
                let p = queue[head] as usize;
                head += 1;
                st[p] &= !QUEUED;
                visit(st, bucket, &offs, table, p, (b, u32::MAX), &mut queue);
            }
            queue.clear();
        }
        let Some((b, p)) = next else { break };
        if seed == next {
            next_seed += 1;
        } else {
            met.pop();
        }
        current = Some(b);
        let p = p as usize;
        st[p] |= DONE;
        if !visit(st, bucket, &offs, table, p, (b, p as u32), &mut queue) {
            // Kept: its later neighbours no longer see what was predicted.
            for &o in &offs {
                let q = (p as isize + o) as usize;
                let key = (bucket[q], q as u32);
                if st[q] & (IN | ANCHOR | FOLLOWED) == IN && key > (b, p as u32) {
                    st[q] |= FOLLOWED;
                    met.push(Reverse(key));
                }
            }
        }
    }
}

/// Look at followed cell `p` at time `now` (a key: its own at its visit, `(bucket,
/// u32::MAX)` at the end of a bucket): remove it if simple, queueing its neighbours kept
/// at their visits for a second look. Whether it was removed (or was gone already).
#[inline(always)]
fn visit(
    st: &mut [u8],
    bucket: &[u16],
    offs: &[isize; 8],
    table: &[bool; 256],
    p: usize,
    now: (u16, u32),
    queue: &mut Vec<u32>,
) -> bool {
    if st[p] & IN == 0 {
        return true;
    }
    let mut m = 0u8;
    for (k, &o) in offs.iter().enumerate() {
        let q = (p as isize + o) as usize;
        let s = st[q];
        let there = if s & (ANCHOR | FOLLOWED) != 0 {
            s & IN != 0
        } else {
            s & IN != 0 && (bucket[q], q as u32) > now
        };
        m |= (there as u8) << k;
    }
    if !table[m as usize] {
        return false;
    }
    st[p] &= !IN;
    for &o in offs {
        let y = (p as isize + o) as usize;
        let t = st[y];
        if t & (IN | ANCHOR | DONE | QUEUED) == IN | DONE {
            st[y] = t | QUEUED;
            queue.push(y as u32);
        }
    }
    true
}

#[cfg(test)]
mod tests {
    /// Yokoi's number gives the simple points of the table, for all 256 neighbourhoods.
    #[test]
    fn yokoi_number_one_is_simple() {
        let table = crate::ridge::simple_table();
        for m in 0..=255u8 {
            assert_eq!(super::simple(m), table[m as usize], "mask {m:#010b}");
        }
    }
}
