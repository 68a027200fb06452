//! The exact Euclidean distance and feature transform of a screen (Felzenszwalb and
//! Huttenlocher's separable lower envelope of parabolas).
//!
//! For every cell, the squared distance between its centre and the centre of the nearest
//! obstacle cell, and which cell that is (its *contact*). The screen is framed by one ring of
//! verge cells (`i = -1`, `i = w`, `j = -1`, `j = h`), so every free cell has a contact.
//! Ties go to the later site in scan order, so results are deterministic.

use rayon::prelude::*;

/// Distances and contacts of every cell of a `w x h` screen.
///
/// ```
/// use utak_shape::distance::FeatureMap;
/// // A 5 x 1 corridor: framed above and below, so every free cell is at distance 1.
/// let fm = FeatureMap::new(&[false; 5], 5, 1);
/// assert_eq!(fm.sqd[2], 1);
/// let (ci, cj) = fm.contact(2);
/// assert_eq!((ci, (cj - 0).abs()), (2, 1));
/// ```
#[derive(Clone, Debug)]
pub struct FeatureMap {
    /// Columns.
    pub w: usize,
    /// Rows.
    pub h: usize,
    /// Squared centre-to-centre distance to the nearest obstacle cell (0 on obstacles).
    pub sqd: Vec<u32>,
    feat: Vec<u32>,
}

impl FeatureMap {
    /// The transform of a row-major obstacle mask, framed by verge.
    pub fn new(blocked: &[bool], w: usize, h: usize) -> FeatureMap {
        FeatureMap::build(blocked, w, h, true)
    }
    /// The transform without the frame: contacts are only the mask's own obstacle cells,
    /// of which there must be at least one.
    pub fn unframed(blocked: &[bool], w: usize, h: usize) -> FeatureMap {
        assert!(blocked.iter().any(|&b| b), "an unframed transform needs an obstacle cell");
        FeatureMap::build(blocked, w, h, false)
    }
    fn build(blocked: &[bool], w: usize, h: usize, framed: bool) -> FeatureMap {
        assert_eq!(blocked.len(), w * h, "mask must hold w * h cells");
        let (pw, ph) = (w + 2, h + 2);
        // Column pass: nearest obstacle row in the same column, by two sweeps, a row at a
        // time (the frame's rows and columns are obstacle when framed). Without a frame a
        // column may hold no obstacle: its sentinel rows lie far outside, so the parabolas
        // they give never win where a real contact exists.
        const FAR: u32 = 1 << 20;
        let obstacle_row = |y: usize, out: &mut [bool]| {
            if y == 0 || y == ph - 1 {
                out.fill(framed);
            } else {
                out[0] = framed;
                out[pw - 1] = framed;
                out[1..pw - 1].copy_from_slice(&blocked[(y - 1) * w..y * w]);
            }
        };
        let mut obst = vec![false; pw];
        let mut near = vec![0u32; pw * ph];
        let mut last = vec![if framed { 0 } else { FAR }; pw];
        for (y, row) in near.chunks_exact_mut(pw).enumerate() {
            obstacle_row(y, &mut obst);
            for ((n, l), &o) in row.iter_mut().zip(last.iter_mut()).zip(&obst) {
                if o {
                    *l = y as u32;
                }
                *n = *l;
            }
        }
        let mut next = vec![if framed { (ph - 1) as u32 } else { 3 * FAR }; pw];
        for (y, row) in near.chunks_exact_mut(pw).enumerate().rev() {
            obstacle_row(y, &mut obst);
            for ((n, x), &o) in row.iter_mut().zip(next.iter_mut()).zip(&obst) {
                if o {
                    *x = y as u32;
                }
                // The nearer of the obstacles above and below; a tie keeps the one above.
                if (*x as i64 - y as i64).abs() < (y as i64 - *n as i64).abs() {
                    *n = *x;
                }
            }
        }
        // Row pass on the inner rows: lower envelope of the parabolas (x - q)^2 + g(q)^2,
        // each row's `g(q)^2 + q^2` worked out once; the scratch arrays kept per worker.
        let mut sqd = vec![0u32; w * h];
        let mut feat = vec![0u32; w * h];
        let scratch = || (vec![0usize; pw], vec![0f64; pw + 1], vec![0f64; pw]);
        sqd.par_chunks_mut(w.max(1)).zip(feat.par_chunks_mut(w.max(1))).enumerate().for_each_init(scratch, |(v, z, f), (j, (sq, ft))| {
            let y = j + 1;
            let near = &near[y * pw..(y + 1) * pw];
            for (q, (fq, &n)) in f.iter_mut().zip(near).enumerate() {
                let d = y as i64 - n as i64;
                *fq = (d * d) as f64 + (q * q) as f64;
            }
            let mut k = 0usize;
            v[0] = 0;
            z[0] = f64::NEG_INFINITY;
            z[1] = f64::INFINITY;
            for q in 1..pw {
                let fq = f[q];
                loop {
                    let p = v[k];
                    let s = (fq - f[p]) / (2.0 * (q as f64 - p as f64));
                    if s <= z[k] && k > 0 {
                        k -= 1;
                        continue;
                    }
                    if s <= z[k] {
                        // k == 0: the new parabola replaces the first.
                        v[0] = q;
                        z[1] = f64::INFINITY;
                        break;
                    }
                    k += 1;
                    v[k] = q;
                    z[k] = s;
                    z[k + 1] = f64::INFINITY;
                    break;
                }
            }
            k = 0;
            for x in 1..pw - 1 {
                while z[k + 1] < x as f64 {
                    k += 1;
                }
                let p = v[k];
                let dx = x as i64 - p as i64;
                let gy = y as i64 - near[p] as i64;
                sq[x - 1] = (dx * dx + gy * gy) as u32;
                ft[x - 1] = (near[p] as usize * pw + p) as u32;
            }
        });
        FeatureMap { w, h, sqd, feat }
    }
    /// The contact (nearest obstacle cell) of cell `idx`, in screen cells; `-1` and `w` / `h`
    /// are the frame.
    pub fn contact(&self, idx: usize) -> (i64, i64) {
        let pw = self.w + 2;
        let f = self.feat[idx] as usize;
        ((f % pw) as i64 - 1, (f / pw) as i64 - 1)
    }
    /// Centre-to-centre distance to the nearest obstacle cell, in cells.
    pub fn dist(&self, idx: usize) -> f64 {
        (self.sqd[idx] as f64).sqrt()
    }
    /// A lower bound on the distance from the cell's centre to any obstacle cell's square, in
    /// cells: the centre distance less one half-diagonal.
    pub fn centre_clearance(&self, idx: usize) -> f64 {
        (self.dist(idx) - std::f64::consts::FRAC_1_SQRT_2).max(0.0)
    }
    /// A lower bound on the distance from any point of the cell to any obstacle cell's
    /// square, in cells: the centre distance less two half-diagonals.
    pub fn cell_clearance(&self, idx: usize) -> f64 {
        (self.dist(idx) - std::f64::consts::SQRT_2).max(0.0)
    }
}
