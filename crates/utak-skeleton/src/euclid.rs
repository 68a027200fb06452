//! The exact Euclidean metric: squared distances to the nearest obstacle cell centre, and all
//! the nearest obstacle cells as contacts.
use crate::arith::Exact;
use crate::contact::Contacts;
use crate::grid::Grid;
use crate::skel1::Heights;

/// Exact squared Euclidean distances and contact sets.
///
/// Column pass: the nearest obstacle above and below each cell in its column (both kept on a
/// tie). Row pass: for each cell, the minimum over columns of `dx^2 + g^2`, read off the
/// lower envelope of those parabolas (Felzenszwalb and Huttenlocher's linear-time
/// construction, in exact integer arithmetic), with every minimiser kept. An obstacle that is
/// not nearest in its own column is strictly farther than the one that is, so the
/// minimisers are exactly the nearest obstacle cells.
///
/// ```
/// use utak_skeleton::{grid::Grid, euclid::heights_and_contacts};
/// let g = Grid::from_labels(&[0; 9], 3, 3).unwrap();
/// let (h, c) = heights_and_contacts(&g);
/// assert_eq!(h.exact(g.index(1, 1)).a, 4);   // squared distance 2^2
/// assert_eq!(c.get(g.index(1, 1)).len(), 4); // one wall cell on each side
/// ```
pub fn heights_and_contacts(g: &Grid) -> (Heights, Contacts) {
    let (pw, ph) = (g.pw, g.ph);
    let n = g.labels.len();
    let big = i64::MAX / 4;
    let mut up = vec![big; n];
    let mut down = vec![big; n];
    for x in 0..pw {
        let mut last = big;
        for y in 0..ph {
            let p = y * pw + x;
            last = if g.labels[p] != 0 { 0 } else if last == big { big } else { last + 1 };
            up[p] = last;
        }
        let mut last = big;
        for y in (0..ph).rev() {
            let p = y * pw + x;
            last = if g.labels[p] != 0 { 0 } else if last == big { big } else { last + 1 };
            down[p] = last;
        }
    }
    let mut exact = vec![Exact::ZERO; n];
    let mut value = vec![0.0; n];
    let mut single: Vec<u32> = (0..n as u32).collect();
    let mut multi: Vec<(usize, Vec<u32>)> = Vec::new();
    let mut arg = Vec::new();
    let mut env = Envelope::default();
    for y in 0..ph {
        let row = y * pw;
        // Every column has an obstacle (the padding ring), so every g is finite.
        let g2: Vec<i64> = (0..pw).map(|x| up[row + x].min(down[row + x]).pow(2)).collect();
        env.build(&g2);
        let mut k = 0;
        for x in 0..pw {
            let p = row + x;
            if g.labels[p] != 0 {
                continue;
            }
            while !env.covers(k, x as i64) {
                k += 1;
            }
            // Every envelope parabola whose closed interval holds x is a minimiser there.
            arg.clear();
            let mut j = k;
            let best = env.eval(k, x as i64, &g2);
            while j < env.v.len() && env.covers(j, x as i64) {
                let i = env.v[j];
                debug_assert_eq!(env.eval(j, x as i64, &g2), best);
                let gi = up[row + i].min(down[row + i]);
                if up[row + i] == gi {
                    arg.push(((y - gi as usize) * pw + i) as u32);
                }
                if down[row + i] == gi && gi != 0 {
                    arg.push(((y + gi as usize) * pw + i) as u32);
                }
                j += 1;
            }
            arg.sort_unstable();
            arg.dedup();
            exact[p] = Exact::new(best as i32, 0, 0);
            value[p] = (best as f64).sqrt();
            if arg.len() == 1 {
                single[p] = arg[0];
            } else {
                multi.push((p, arg.clone()));
            }
        }
    }
    let contacts = Contacts::from_parts(single, multi);
    (Heights::whole(exact, value), contacts)
}

/// The lower envelope of the parabolas `f_i(x) = (x - i)^2 + g2[i]` (Felzenszwalb and
/// Huttenlocher), kept with every parabola that touches it, even at a single point, so that
/// all minimisers at an integer `x` can be read off. Interval bounds are exact rationals.
#[derive(Default)]
struct Envelope {
    /// Columns of the envelope's parabolas, left to right.
    v: Vec<usize>,
    /// Left bound of each parabola's interval as (numerator, denominator > 0); `None` is
    /// minus infinity.
    z: Vec<Option<(i64, i64)>>,
}

impl Envelope {
    fn build(&mut self, g2: &[i64]) {
        self.v.clear();
        self.z.clear();
        for q in 0..g2.len() {
            loop {
                let Some(&v) = self.v.last() else {
                    self.v.push(q);
                    self.z.push(None);
                    break;
                };
                let s = intersect(g2, v, q);
                let zk = *self.z.last().expect("one bound per parabola");
                // Drop the last parabola only when the new one is below it on all of its
                // interval except possibly one point: strictly left of its left bound.
                if zk.is_some_and(|zk| lt(s, zk)) {
                    self.v.pop();
                    self.z.pop();
                    continue;
                }
                self.v.push(q);
                self.z.push(Some(s));
                break;
            }
        }
    }

    /// Whether parabola `k`'s closed interval holds `x`.
    fn covers(&self, k: usize, x: i64) -> bool {
        let left = self.z[k].is_none_or(|(a, b)| a <= x * b);
        let right = self.z.get(k + 1).is_none_or(|z| z.is_none_or(|(a, b)| x * b <= a));
        left && right
    }

    fn eval(&self, k: usize, x: i64, g2: &[i64]) -> i64 {
        let i = self.v[k] as i64;
        (x - i) * (x - i) + g2[self.v[k]]
    }
}

/// Where parabolas `v < q` cross, as an exact fraction.
fn intersect(g2: &[i64], v: usize, q: usize) -> (i64, i64) {
    let (v, q) = (v as i64, q as i64);
    ((g2[q as usize] + q * q) - (g2[v as usize] + v * v), 2 * (q - v))
}

fn lt(a: (i64, i64), b: (i64, i64)) -> bool {
    (a.0 as i128) * (b.1 as i128) < (b.0 as i128) * (a.1 as i128)
}
