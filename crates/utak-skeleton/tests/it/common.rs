//! Shared shape catalogue and brute-force oracles.
use std::cmp::Ordering;
use std::collections::BinaryHeap;

use utak_skeleton::arith::Exact;
use utak_skeleton::grid::{Connectivity, Grid};

/// A small deterministic generator (splitmix64).
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
    pub fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A labelled image: `w`, `h`, labels in row order.
#[derive(Clone, Debug)]
pub struct Image {
    pub w: usize,
    pub h: usize,
    pub labels: Vec<i32>,
}

impl Image {
    pub fn new(w: usize, h: usize) -> Image {
        Image { w, h, labels: vec![0; w * h] }
    }
    pub fn set(&mut self, i: i64, j: i64, v: i32) {
        if i >= 0 && j >= 0 && (i as usize) < self.w && (j as usize) < self.h {
            self.labels[j as usize * self.w + i as usize] = v;
        }
    }
    pub fn get(&self, i: usize, j: usize) -> i32 {
        self.labels[j * self.w + i]
    }
    /// The image transformed by grid symmetry `s` (0..8): `s & 1` flips x, `s & 2` flips y,
    /// `s & 4` transposes first.
    pub fn transformed(&self, s: usize) -> Image {
        let (w, h) = if s & 4 != 0 { (self.h, self.w) } else { (self.w, self.h) };
        let mut out = Image::new(w, h);
        for j in 0..self.h {
            for i in 0..self.w {
                let (x, y) = map_point(s, self.w, self.h, i as f64, j as f64);
                out.labels[y as usize * w + x as usize] = self.get(i, j);
            }
        }
        out
    }
}

/// Where point `(x, y)` of a `w x h` image goes under symmetry `s` (see `transformed`).
pub fn map_point(s: usize, w: usize, h: usize, x: f64, y: f64) -> (f64, f64) {
    let (mut x, mut y, mut w, mut h) = (x, y, w as f64, h as f64);
    if s & 4 != 0 {
        (x, y) = (y, x);
        (w, h) = (h, w);
    }
    if s & 1 != 0 {
        x = w - 1.0 - x;
    }
    if s & 2 != 0 {
        y = h - 1.0 - y;
    }
    (x, y)
}

/// Random shapes of many kinds, seeded.
pub fn random_shape(seed: u64, max: usize) -> Image {
    let mut r = Rng(seed);
    let w = 3 + r.below(max as u64 - 2) as usize;
    let h = 3 + r.below(max as u64 - 2) as usize;
    let mut im = Image::new(w, h);
    match r.below(6) {
        0 => {
            // Archipelago of random rectangles with distinct labels.
            for k in 0..1 + r.below(6) {
                let (x, y) = (r.below(w as u64) as i64, r.below(h as u64) as i64);
                let (a, b) = (1 + r.below(4) as i64, 1 + r.below(4) as i64);
                for j in y..y + b {
                    for i in x..x + a {
                        im.set(i, j, 1 + k as i32);
                    }
                }
            }
        }
        1 => {
            // Rotated rectangles rasterised by cell centres.
            for k in 0..1 + r.below(3) {
                let (cx, cy) = (r.unit() * w as f64, r.unit() * h as f64);
                let (a, b) = (0.5 + r.unit() * 4.0, 0.5 + r.unit() * 2.0);
                let t = r.unit() * std::f64::consts::PI;
                let (c, s) = (t.cos(), t.sin());
                for j in 0..h {
                    for i in 0..w {
                        let (dx, dy) = (i as f64 - cx, j as f64 - cy);
                        if (dx * c + dy * s).abs() <= a && (-dx * s + dy * c).abs() <= b {
                            im.set(i as i64, j as i64, 1 + k as i32);
                        }
                    }
                }
            }
        }
        2 => {
            // A corridor of width 1..=4 (even or odd) bent once, walls all around.
            for v in im.labels.iter_mut() {
                *v = 1;
            }
            let wd = 1 + r.below(4) as i64;
            let y0 = r.below((h as i64 - wd).max(1) as u64) as i64;
            let x0 = r.below((w as i64 - wd).max(1) as u64) as i64;
            for j in y0..y0 + wd {
                for i in 0..w as i64 {
                    im.set(i, j, 0);
                }
            }
            for j in 0..h as i64 {
                for i in x0..x0 + wd {
                    im.set(i, j, 0);
                }
            }
        }
        3 => {
            // Random noise.
            let d = 0.05 + r.unit() * 0.4;
            for v in im.labels.iter_mut() {
                if r.unit() < d {
                    *v = 1 + (r.below(3) as i32);
                }
            }
        }
        4 => {
            // A maze: walls on odd lattice lines with random openings, some one-cell gaps.
            for j in 0..h as i64 {
                for i in 0..w as i64 {
                    if (i % 3 == 2 || j % 3 == 2) && r.unit() < 0.7 {
                        im.set(i, j, 1);
                    }
                }
            }
        }
        _ => {
            // A random star-shaped polygon rasterised, as an obstacle or as the room.
            let (cx, cy) = (w as f64 / 2.0, h as f64 / 2.0);
            let k = 3 + r.below(6) as usize;
            let rad: Vec<f64> = (0..k).map(|_| 0.3 + r.unit() * 0.7).collect();
            let room = r.below(2) == 0;
            for j in 0..h {
                for i in 0..w {
                    let (dx, dy) = ((i as f64 - cx) / cx, (j as f64 - cy) / cy);
                    let a = dy.atan2(dx).rem_euclid(std::f64::consts::TAU);
                    let t = a / std::f64::consts::TAU * k as f64;
                    let (i0, f) = (t.floor() as usize % k, t.fract());
                    let rr = rad[i0] * (1.0 - f) + rad[(i0 + 1) % k] * f;
                    let inside = dx.hypot(dy) <= rr;
                    if inside != room {
                        im.set(i as i64, j as i64, 1);
                    }
                }
            }
        }
    }
    im
}

/// The exact closed-form network distance of offset `(dx, dy)`.
pub fn metric(conn: Connectivity, dx: i64, dy: i64) -> Exact {
    let (u, v) = (dx.abs().max(dy.abs()) as i32, dx.abs().min(dy.abs()) as i32);
    match conn {
        Connectivity::C8 => Exact::new(u - v, v, 0),
        Connectivity::C16 => {
            if 2 * v <= u {
                Exact::new(u - 2 * v, 0, v)
            } else {
                Exact::new(0, 2 * v - u, u - v)
            }
        }
        Connectivity::Euclidean => Exact::new(u * u + v * v, 0, 0),
    }
}

#[derive(PartialEq, Eq)]
struct Item(Exact, usize);
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.cmp_exact(&self.0).then(o.1.cmp(&self.1))
    }
}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Multi-source Dijkstra from every obstacle cell over the whole padded network.
pub fn dijkstra(g: &Grid, conn: Connectivity) -> Vec<Option<Exact>> {
    let mut links: Vec<(i64, i64)> = Vec::new();
    for dy in -2i64..=2 {
        for dx in -2i64..=2 {
            let knight = dx.abs() + dy.abs() == 3;
            let near = dx.abs() <= 1 && dy.abs() <= 1 && (dx, dy) != (0, 0);
            if near || (knight && conn == Connectivity::C16) {
                links.push((dx, dy));
            }
        }
    }
    let n = g.labels.len();
    let mut dist: Vec<Option<Exact>> = vec![None; n];
    let mut heap = BinaryHeap::new();
    for (p, d) in dist.iter_mut().enumerate() {
        if g.labels[p] != 0 {
            *d = Some(Exact::ZERO);
            heap.push(Item(Exact::ZERO, p));
        }
    }
    while let Some(Item(d, p)) = heap.pop() {
        if dist[p] != Some(d) {
            continue;
        }
        let (x, y) = ((p % g.pw) as i64, (p / g.pw) as i64);
        for &(dx, dy) in &links {
            let (qx, qy) = (x + dx, y + dy);
            if qx < 0 || qy < 0 || qx >= g.pw as i64 || qy >= g.ph as i64 {
                continue;
            }
            let q = qy as usize * g.pw + qx as usize;
            let nd = d.add(&metric(conn, dx, dy));
            if dist[q].is_none_or(|o| nd.cmp_exact(&o).is_lt()) {
                dist[q] = Some(nd);
                heap.push(Item(nd, q));
            }
        }
    }
    dist
}

/// The nearest obstacle cells of every free padded cell, by exhaustive search.
pub fn nearest(g: &Grid, conn: Connectivity, p: usize) -> (Exact, Vec<u32>) {
    let (x, y) = ((p % g.pw) as i64, (p / g.pw) as i64);
    let mut best: Option<Exact> = None;
    let mut arg = Vec::new();
    for q in 0..g.labels.len() {
        if g.labels[q] == 0 {
            continue;
        }
        let (qx, qy) = ((q % g.pw) as i64, (q / g.pw) as i64);
        let d = metric(conn, qx - x, qy - y);
        match best.map(|b| d.cmp_exact(&b)) {
            None | Some(Ordering::Less) => {
                best = Some(d);
                arg = vec![q as u32];
            }
            Some(Ordering::Equal) => arg.push(q as u32),
            _ => {}
        }
    }
    (best.unwrap(), arg)
}

/// The room of V.2.7's pruning figure: a 60 x 40 image whose free space is a rectangle
/// turned by 0.08 rad, so that its walls digitise into staircases.
pub fn rotated_room() -> Image {
    let (w, h) = (60, 40);
    let t: f64 = 0.08;
    let (c, s) = (t.cos(), t.sin());
    let mut im = Image::new(w, h);
    for j in 0..h {
        for i in 0..w {
            let (dx, dy) = (i as f64 - 30.0, j as f64 - 20.0);
            if (dx * c + dy * s).abs() > 25.0 || (-dx * s + dy * c).abs() > 14.0 {
                im.set(i as i64, j as i64, 1);
            }
        }
    }
    im
}

/// Number of ends (vertices of degree 1) of a pathgraph.
pub fn ends(pg: &utak_skeleton::pathgraph::PathGraph) -> usize {
    let mut d = vec![0; pg.vertices.len()];
    for e in &pg.edges {
        d[e[0] as usize] += 1;
        d[e[1] as usize] += 1;
    }
    d.iter().filter(|&&x| x == 1).count()
}

pub const CONNS: [Connectivity; 3] = [Connectivity::C8, Connectivity::C16, Connectivity::Euclidean];

/// Number of cases for property tests (`UTAK_DEEP=1` for a deep run).
pub fn cases(default: usize) -> usize {
    if std::env::var("UTAK_DEEP").is_ok() {
        default * 20
    } else {
        default
    }
}
