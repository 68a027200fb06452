//! The stages as they were before the December 2026 speed work, kept verbatim (tests only)
//! so that the faster stages can be pinned to them bit for bit on thousands of images.
#![allow(dead_code, missing_docs, clippy::all)]
use crate::arith::Exact;
use crate::grid::{Connectivity, Grid};
use crate::contact::{neighbourly_cells, neighbourly_sets};
use crate::ridge::{simple_table, IN, ANCHOR};
use crate::skel1::{links, offsets, Heights};
use crate::skel3::RidgePoints;
use crate::graph::{SkeletalGraph, CONNECTOR, JUNCTION_SET, RIDGE_CELL, RIDGE_POINT};
use crate::junction::{junction_sets, Ahead};
use crate::ridge::HalfGrid;
const DONE: u8 = 4;
const QUEUED: u8 = 8;

pub(crate) fn heights_old(
    g: &Grid,
    conn: Connectivity,
    mut final_at: impl FnMut(&[Exact], usize),
) -> Heights {
    assert!(conn != Connectivity::Euclidean, "Euclidean heights come from crate::euclid");
    let n = g.labels.len();
    let mut exact = vec![Exact::ZERO; n];
    let mut value = vec![0.0f64; n];
    let (up, lo) = links(conn);
    let up = offsets(g, &up);
    let lo = offsets(g, &lo);
    for p in g.interior() {
        if g.labels[p] == 0 {
            value[p] = f64::INFINITY;
        }
    }
    // The float-only relaxation keeps its exactness argument for images whose sides add
    // up to less than 2^15 (see `relax8`).
    let fast = conn == Connectivity::C8 && g.w + g.h < (1 << 15);
    let pad = crate::grid::PAD;
    let row = |j: usize| (j + pad) * g.pw + pad;
    if fast {
        // Two rows at once, the second two cells behind the first: the two dependency
        // chains (each cell waits for its west or east neighbour) then overlap.
        let mut j = 0;
        while j < g.h {
            let (r0, r1, two) = (row(j), row(j + 1), j + 1 < g.h);
            for k in 0..g.w + 2 {
                if k < g.w && g.labels[r0 + k] == 0 {
                    relax8(&mut exact, &mut value, r0 + k, &up);
                }
                if two && k >= 2 && g.labels[r1 + k - 2] == 0 {
                    relax8(&mut exact, &mut value, r1 + k - 2, &up);
                }
            }
            j += 2;
        }
        let mut j = g.h as isize - 1;
        while j >= 0 {
            let (r0, two) = (row(j as usize), j >= 1);
            let r1 = if two { row(j as usize - 1) } else { 0 };
            for k in (0..g.w + 2).rev() {
                if k >= 2 && g.labels[r0 + k - 2] == 0 {
                    relax8(&mut exact, &mut value, r0 + k - 2, &lo);
                    final_at(&exact, r0 + k - 2);
                }
                if two && k < g.w && g.labels[r1 + k] == 0 {
                    relax8(&mut exact, &mut value, r1 + k, &lo);
                    final_at(&exact, r1 + k);
                }
            }
            j -= 2;
        }
    } else {
        for j in 0..g.h {
            for p in row(j)..row(j) + g.w {
                if g.labels[p] == 0 {
                    relax(&mut exact, &mut value, p, &up);
                }
            }
        }
        for j in (0..g.h).rev() {
            for p in (row(j)..row(j) + g.w).rev() {
                if g.labels[p] == 0 {
                    relax(&mut exact, &mut value, p, &lo);
                    final_at(&exact, p);
                }
            }
        }
    }
    for p in g.interior() {
        if g.labels[p] == 0 {
            value[p] = exact[p].value();
        }
    }
    Heights::whole(exact, value)
}

#[inline(always)]
fn relax8(exact: &mut [Exact], value: &mut [f64], p: usize, ls: &[(isize, Exact, f64)]) {
    debug_assert!(ls.len() == 4);
    let at = |off: isize| (p as isize + off) as usize;
    let (o0, o1, o2, o3) = (ls[0].0, ls[1].0, ls[2].0, ls[3].0);
    assert!(at(o0.min(o1).min(o2).min(o3)) < value.len() && at(o0.max(o1).max(o2).max(o3)) < value.len());
    // SAFETY: the four neighbours are in bounds (asserted just above; the padding ring
    // guarantees it for every image cell).
    let v = |off: isize| unsafe { *value.get_unchecked(at(off)) };
    let c = [v(o0) + ls[0].2, v(o1) + ls[1].2, v(o2) + ls[2].2, v(o3) + ls[3].2];
    // Selects rather than branches: which link wins is data-dependent and unpredictable.
    let mut bv = value[p];
    let mut best = 4usize;
    for (k, &cv) in c.iter().enumerate() {
        let take = cv < bv;
        bv = if take { cv } else { bv };
        best = if take { k } else { best };
    }
    if best != 4 {
        let (off, t, _) = ls[best];
        exact[p] = exact[at(off)].add(&t);
        value[p] = bv;
    }
}

#[inline]
fn relax(exact: &mut [Exact], value: &mut [f64], p: usize, ls: &[(isize, Exact, f64)]) {
    let mut be = exact[p];
    let mut bv = value[p];
    for &(off, t, tv) in ls {
        let q = (p as isize + off) as usize;
        let qv = value[q];
        if qv == f64::INFINITY {
            continue;
        }
        let cv = qv + tv;
        if cv < bv - 1e-7 {
            be = exact[q].add(&t);
            bv = be.value();
        } else if cv < bv + 1e-7 {
            let ce = exact[q].add(&t);
            if ce.cmp_exact(&be).is_lt() {
                be = ce;
                bv = be.value();
            }
        }
    }
    exact[p] = be;
    value[p] = bv;
}

const FLAG: u32 = 1 << 31;
const EMPTY: u32 = u32::MAX;

#[derive(Clone, Debug)]
pub(crate) struct RefContacts {
    ct: Vec<u32>,
    pool: Vec<u32>,
}

impl RefContacts {
    pub fn compute(g: &Grid, h: &Heights, conn: Connectivity) -> RefContacts {
        RefContacts::compute_with(g, h, conn, |_, _| {})
    }

    pub fn compute_with(
        g: &Grid,
        h: &Heights,
        conn: Connectivity,
        mut done: impl FnMut(&RefContacts, usize),
    ) -> RefContacts {
        let n = g.labels.len();
        let mut ct: Vec<u32> = (0..n as u32).collect();
        for p in g.interior() {
            if g.labels[p] == 0 {
                ct[p] = EMPTY;
            }
        }
        let mut c = RefContacts { ct, pool: Vec::new() };
        let exact = h.exact_whole();
        let (up, lo) = links(conn);
        let up = offsets(g, &up);
        let lo = offsets(g, &lo);
        let mut scratch = Vec::with_capacity(64);
        let mut parents = Vec::with_capacity(16);
        for j in (0..g.h).rev() {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in (row..row + g.w).rev() {
                if g.labels[p] == 0 {
                    c.pass(p, &lo, &exact, false, &mut parents, &mut scratch);
                }
            }
        }
        for j in 0..g.h {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in row..row + g.w {
                if g.labels[p] == 0 {
                    c.pass(p, &up, &exact, true, &mut parents, &mut scratch);
                    done(&c, p);
                }
            }
        }
        c
    }

    pub fn scans(
        g: &Grid,
        conn: Connectivity,
        mut done: impl FnMut(&RefContacts, usize),
    ) -> (Heights, RefContacts) {
        let n = g.labels.len();
        let mut ct: Vec<u32> = (0..n as u32).collect();
        for p in g.interior() {
            if g.labels[p] == 0 {
                ct[p] = EMPTY;
            }
        }
        let mut c = RefContacts { ct, pool: Vec::new() };
        let (up, lo) = links(conn);
        let up = offsets(g, &up);
        let lo = offsets(g, &lo);
        let mut scratch = Vec::with_capacity(64);
        let mut parents = Vec::with_capacity(16);
        let h = heights_old(g, conn, |exact, p| {
            c.pass(p, &lo, exact, false, &mut parents, &mut scratch);
        });
        for j in 0..g.h {
            let row = (j + crate::grid::PAD) * g.pw + crate::grid::PAD;
            for p in row..row + g.w {
                if g.labels[p] == 0 {
                    c.pass(p, &up, &h.exact_whole(), true, &mut parents, &mut scratch);
                    done(&c, p);
                }
            }
        }
        (h, c)
    }

    pub(crate) fn from_parts(single: Vec<u32>, multi: Vec<(usize, Vec<u32>)>) -> RefContacts {
        let mut c = RefContacts { ct: single, pool: Vec::new() };
        for (p, s) in multi {
            c.store(p, &s);
        }
        c
    }

    fn store(&mut self, p: usize, s: &[u32]) {
        match s.len() {
            0 => self.ct[p] = EMPTY,
            1 => self.ct[p] = s[0],
            _ => {
                self.ct[p] = FLAG | self.pool.len() as u32;
                self.pool.push(s.len() as u32);
                self.pool.extend_from_slice(s);
            }
        }
    }

    #[inline(always)]
    fn pass(
        &mut self,
        p: usize,
        ls: &[(isize, crate::arith::Exact, f64)],
        exact: &[crate::arith::Exact],
        keep: bool,
        parents: &mut Vec<usize>,
        scratch: &mut Vec<u32>,
    ) {
        let dp = exact[p];
        let mut first = if keep { self.ct[p] } else { EMPTY };
        let mut simple = first == EMPTY || first & FLAG == 0;
        if simple {
            for &(off, t, _) in ls {
                let q = (p as isize + off) as usize;
                if dp == exact[q].add(&t) {
                    let v = self.ct[q];
                    if v == EMPTY {
                        continue;
                    }
                    if v & FLAG != 0 || (first != EMPTY && v != first) {
                        simple = false;
                        break;
                    }
                    first = v;
                }
            }
        }
        if simple {
            self.ct[p] = first;
            return;
        }
        parents.clear();
        for &(off, t, _) in ls {
            let q = (p as isize + off) as usize;
            if dp == exact[q].add(&t) {
                parents.push(q);
            }
        }
        self.union_into(p, parents, keep, scratch);
    }

    fn union_into(&mut self, p: usize, parents: &[usize], keep: bool, scratch: &mut Vec<u32>) {
        let mut first = EMPTY;
        let mut multi = false;
        let own = if keep { Some(p) } else { None };
        for q in own.into_iter().chain(parents.iter().copied()) {
            let v = self.ct[q];
            if v == EMPTY {
                continue;
            }
            if v & FLAG != 0 || (first != EMPTY && v != first) {
                multi = true;
                break;
            }
            first = v;
        }
        if !multi {
            self.ct[p] = first;
            return;
        }
        scratch.clear();
        for q in own.into_iter().chain(parents.iter().copied()) {
            scratch.extend_from_slice(self.get(q));
        }
        scratch.sort_unstable();
        scratch.dedup();
        if keep && self.get(p).len() == scratch.len() {
            return;
        }
        let s = std::mem::take(scratch);
        self.store(p, &s);
        *scratch = s;
    }

    #[inline]
    pub fn get(&self, p: usize) -> &[u32] {
        let v = self.ct[p];
        if v == EMPTY {
            &[]
        } else if v & FLAG == 0 {
            std::slice::from_ref(&self.ct[p])
        } else {
            let o = (v & !FLAG) as usize;
            let len = self.pool[o] as usize;
            &self.pool[o + 1..o + 1 + len]
        }
    }

    #[inline]
    pub fn single(&self, p: usize) -> Option<u32> {
        let v = self.ct[p];
        (v & FLAG == 0).then_some(v)
    }

    #[inline]
    pub fn count(&self, p: usize) -> usize {
        let v = self.ct[p];
        if v == EMPTY {
            0
        } else if v & FLAG == 0 {
            1
        } else {
            self.pool[(v & !FLAG) as usize] as usize
        }
    }
}


pub(crate) fn ridge_scans_old(
    g: &Grid,
    conn: crate::grid::Connectivity,
) -> (crate::skel1::Heights, RefContacts, Vec<bool>, RidgePoints) {
    let n = g.labels.len();
    let pw = g.pw;
    let mut cells = vec![false; n];
    let mut east = vec![false; n];
    let mut south = vec![false; n];
    let (h, c) = RefContacts::scans(g, conn, |c, p| {
        // The common case, one contact on each side, without building slices.
        let apart = |q: usize| match (c.single(q), c.single(p)) {
            (Some(a), Some(b)) => !neighbourly_cells(a, b, pw),
            _ => !neighbourly_sets(c.get(q), c.get(p), pw),
        };
        cells[p] = c.count(p) > 1;
        if g.labels[p - 1] == 0 && apart(p - 1) {
            east[p - 1] = true;
        }
        if g.labels[p - pw] == 0 && apart(p - pw) {
            south[p - pw] = true;
        }
    });
    (h, c, cells, RidgePoints { east, south })
}

pub(crate) fn coarse_old(g: &Grid, h: &Heights, cells: &[bool], pts: Option<&RidgePoints>) -> Vec<bool> {
    let table = simple_table();
    let n = g.labels.len();
    let pw = g.pw;
    let mut st = vec![0u8; n];
    let pad = crate::grid::PAD;
    let rows = || (0..g.h).map(|j| (j + pad) * pw + pad).map(|r| r..r + g.w);
    let mut bucket = vec![0u16; n];
    let mut counts = vec![0u32; 1 << 16];
    // One raster pass: a cell's anchor marks come from itself, its west and its north
    // neighbours, all seen by the time it is counted.
    for r in rows() {
        for p in r {
            if g.labels[p] != 0 {
                continue;
            }
            st[p] |= IN | if cells[p] { ANCHOR } else { 0 };
            if let Some(rp) = pts {
                if rp.east[p] {
                    st[p] |= ANCHOR;
                    st[p + 1] |= ANCHOR;
                }
                if rp.south[p] {
                    st[p] |= ANCHOR;
                    st[p + pw] |= ANCHOR;
                }
            }
            if st[p] & ANCHOR == 0 {
                let b = (4.0 * h.value[p]).min(u16::MAX as f64) as u16;
                bucket[p] = b;
                counts[b as usize] += 1;
            }
        }
    }
    let nb = counts.iter().rposition(|&c| c > 0).map_or(0, |b| b + 1);
    let mut start = vec![0u32; nb + 1];
    for b in 0..nb {
        start[b + 1] = start[b] + counts[b];
    }
    let mut fill = start.clone();
    let mut order = vec![0u32; start[nb] as usize];
    for r in rows() {
        for p in r {
            if st[p] & (IN | ANCHOR) == IN {
                let b = bucket[p] as usize;
                order[fill[b] as usize] = p as u32;
                fill[b] += 1;
            }
        }
    }
    drop(bucket);
    let mut queue: Vec<u32> = Vec::new();
    for b in 0..nb {
        for &p in &order[start[b] as usize..start[b + 1] as usize] {
            coarse_visit(&mut st, p as usize, pw, &table, &mut queue);
        }
        let mut head = 0;
        while head < queue.len() {
            let p = queue[head] as usize;
            head += 1;
            st[p] &= !QUEUED;
            coarse_visit(&mut st, p, pw, &table, &mut queue);
        }
        queue.clear();
    }
    st.iter().map(|&s| s & IN != 0).collect()
}

#[inline(always)]
fn coarse_visit(st: &mut [u8], p: usize, pw: usize, table: &[bool; 256], queue: &mut Vec<u32>) {
    let s = st[p];
    if s & IN == 0 {
        return;
    }
    st[p] = s | DONE;
    let nb = [p + 1, p + 1 - pw, p - pw, p - 1 - pw, p - 1, p - 1 + pw, p + pw, p + 1 + pw];
    let mut m = 0u8;
    for (k, &y) in nb.iter().enumerate() {
        m |= (st[y] & IN) << k;
    }
    if !table[m as usize] {
        return;
    }
    st[p] &= !IN;
    for y in nb {
        let t = st[y];
        if t & (IN | ANCHOR | DONE | QUEUED) == IN | DONE {
            st[y] = t | QUEUED;
            queue.push(y as u32);
        }
    }
}


/// Seeded test images: rooms with rectangles, discs and noise, labels 1..k.
pub(crate) fn image(seed: u64) -> (Vec<i32>, usize, usize) {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    let w = 1 + (next() % 48) as usize;
    let h = 1 + (next() % 48) as usize;
    let mut img = vec![0i32; w * h];
    match next() % 4 {
        0 => {
            // Scattered cells of a few objects.
            let d = next() % 30;
            for v in img.iter_mut() {
                if next() % 100 < d {
                    *v = 1 + (next() % 3) as i32;
                }
            }
        }
        1 => {
            // Discs.
            for k in 0..1 + next() % 6 {
                let (cx, cy, r) = (next() % w as u64, next() % h as u64, 1 + next() % 8);
                for j in 0..h {
                    for i in 0..w {
                        let (dx, dy) = (i as i64 - cx as i64, j as i64 - cy as i64);
                        if dx * dx + dy * dy <= (r * r) as i64 {
                            img[j * w + i] = 1 + k as i32;
                        }
                    }
                }
            }
        }
        _ => {
            // Rectangles, some thin, some touching.
            for k in 0..1 + next() % 8 {
                let (x, y) = ((next() % w as u64) as usize, (next() % h as u64) as usize);
                let (rw, rh) = (1 + (next() % 12) as usize, 1 + (next() % 12) as usize);
                for j in y..(y + rh).min(h) {
                    for i in x..(x + rw).min(w) {
                        img[j * w + i] = 1 + k as i32;
                    }
                }
            }
        }
    }
    (img, w, h)
}

pub(crate) fn graph_old(hg: &HalfGrid, g: &Grid, h: &Heights) -> SkeletalGraph {
    let set = hg.points_in();
    let group = junction_sets(&set, hg.w);
    // Vertex of each point: a junction set's first point comes before its other points
    // (the group's representative is its lowest index), so numbering in order of the
    // points numbers the vertices in order of their first points.
    let mut node_of = vec![u32::MAX; set.len()];
    let mut nv = 0u32;
    for i in 0..set.len() {
        let rep = if group[i] == u32::MAX { i } else { group[i] as usize };
        if node_of[rep] == u32::MAX {
            node_of[rep] = nv;
            nv += 1;
        }
        node_of[i] = node_of[rep];
    }
    drop(group);
    // The points of each vertex in CSR form, ascending within a vertex.
    let nv = nv as usize;
    let mut gr = SkeletalGraph { point_start: vec![0; nv + 1], ..SkeletalGraph::default() };
    for &v in &node_of {
        gr.point_start[v as usize + 1] += 1;
    }
    crate::csr::offsets_from_counts(&mut gr.point_start);
    let mut fill = gr.point_start.clone();
    gr.points = vec![0; set.len()];
    for (i, &v) in node_of.iter().enumerate() {
        gr.points[fill[v as usize] as usize] = set[i];
        fill[v as usize] += 1;
    }
    drop(fill);
    gr.pos.reserve_exact(nv);
    gr.quench.reserve_exact(nv);
    gr.kind.reserve_exact(nv);
    for v in 0..nv {
        let m = &gr.points[gr.point_start[v] as usize..gr.point_start[v + 1] as usize];
        let k = m.len() as f64;
        let (mut sx, mut sy, mut q) = (0.0, 0.0, 0.0f64);
        for &x in m {
            let (px, py) = hg.position(x as usize);
            sx += px;
            sy += py;
            q = q.max(hg.key4(g, h, x as usize) / 4.0);
        }
        let kind = if m.len() > 1 {
            JUNCTION_SET
        } else {
            let x = m[0] as usize;
            let (hx, hy) = (x % hg.w, x / hg.w);
            if hg.state[x] & ANCHOR == 0 {
                CONNECTOR
            } else if hx % 2 == 0 && hy % 2 == 0 {
                RIDGE_CELL
            } else {
                RIDGE_POINT
            }
        };
        gr.pos.push([sx / k, sy / k]);
        gr.quench.push(q);
        gr.kind.push(kind);
    }
    let w = hg.w as u32;
    let has = |y: u32| hg.state[y as usize] & IN != 0;
    // Most crests join two lone points half a cell apart, along or across: their two
    // lengths are the library's `hypot` of those offsets, computed once here (the same
    // function on the same arguments, so the same floats; a call each was 2% of the job
    // on small images). Junction sets' centroids take the call.
    let (along, across) = (0.5f64.hypot(0.0), 0.5f64.hypot(0.5));
    let length = |dx: f64, dy: f64| match (dx.abs(), dy.abs()) {
        (0.5, 0.0) | (0.0, 0.5) => along,
        (0.5, 0.5) => across,
        _ => dx.hypot(dy),
    };
    let mut below = Ahead::new(&set);
    for (i, &x) in set.iter().enumerate() {
        let mut link = |j: usize| {
            let (a, b) = (node_of[i], node_of[j]);
            if a != b {
                let (pa, pb) = (gr.pos[a as usize], gr.pos[b as usize]);
                gr.edges.push([a, b]);
                gr.length.push(length(pa[0] - pb[0], pa[1] - pb[1]));
            }
        };
        if set.get(i + 1) == Some(&(x + 1)) {
            link(i + 1);
        }
        below.seek(x + w - 1);
        if let Some(j) = below.at(x + w) {
            link(j);
        }
        if !has(x + 1) && !has(x + w) {
            if let Some(j) = below.at(x + w + 1) {
                link(j);
            }
        }
        if !has(x - 1) && !has(x + w) {
            if let Some(j) = below.at(x + w - 1) {
                link(j);
            }
        }
    }
    gr
}

#[test]
fn stages_match_the_reference() {
    let deep = std::env::var("UTAK_DEEP").is_ok();
    let n = if deep { 40_000 } else { 3000 };
    for seed in 0..n {
        let (img, w, h) = image(seed);
        let g = Grid::from_labels(&img, w, h).unwrap();
        for conn in [Connectivity::C8, Connectivity::C16] {
            let (h0, c0, r0, p0) = ridge_scans_old(&g, conn);
            let (h1, c1, r1, p1) = RidgePoints::scans(&g, conn);
            assert_eq!(h0.exact_all(), h1.exact_all(), "seed {seed}");
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&h0.value), bits(&h1.value), "seed {seed}");
            let hc = Heights::compute(&g, conn);
            assert_eq!(h0.exact_all(), hc.exact_all(), "seed {seed}");
            assert_eq!(bits(&h0.value), bits(&hc.value), "seed {seed}");
            let ho = heights_old(&g, conn, |_, _| {});
            assert_eq!(bits(&ho.value), bits(&hc.value), "seed {seed}");
            for p in 0..g.labels.len() {
                assert_eq!(c0.get(p), c1.get(p), "seed {seed} cell {p}");
            }
            assert_eq!(r0, r1, "seed {seed}");
            assert_eq!(p0.east, p1.east, "seed {seed}");
            assert_eq!(p0.south, p1.south, "seed {seed}");
            assert_eq!(
                coarse_old(&g, &h0, &r0, Some(&p0)),
                crate::ridge::coarse(&g, &h1, &r1, Some(&p1)),
                "seed {seed}"
            );
            // The coarse pass's first stage done inside the scans gives the same band.
            if let (_, _, _, _, Some(rows)) = RidgePoints::scans_banded(&g, conn, true, None) {
                let banded: Vec<bool> = rows.finish(&g).iter().map(|&s| s & crate::ridge::IN != 0).collect();
                assert_eq!(banded, crate::ridge::coarse(&g, &h1, &r1, Some(&p1)), "seed {seed}");
            }
            // The skeletal graph from the thinned half-grid.
            let band = crate::ridge::coarse_state(&g, &h1, &r1, Some(&p1));
            let mut hg = crate::ridge::HalfGrid::new(&g);
            hg.mark_band(&g, &band, &r1, Some(&p1));
            hg.thin(&g, &h1);
            let (a, b) = (graph_old(&hg, &g, &h1), SkeletalGraph::from_half_grid(&hg, &g, &h1));
            let bits2 = |v: &[[f64; 2]]| v.iter().flat_map(|x| x.map(f64::to_bits)).collect::<Vec<_>>();
            assert_eq!(bits2(&a.pos), bits2(&b.pos), "seed {seed}");
            assert_eq!(bits(&a.quench), bits(&b.quench), "seed {seed}");
            assert_eq!(bits(&a.length), bits(&b.length), "seed {seed}");
            assert_eq!((a.kind, a.points, a.point_start, a.edges), (b.kind, b.points, b.point_start, b.edges), "seed {seed}");
        }
    }
}
