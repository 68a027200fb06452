//! The one sequential link of a raster scan: along the row, `x[i] = min(cand[i], x[i-1] + 1)`.
//!
//! Done cell by cell this is a chain of dependent additions and minima, one per cell, whose
//! latency bounded the 8-connected scans. Here the row is cut into [`RUNS`] pieces that are
//! followed side by side, each from infinity (independent chains, which the processor
//! overlaps); then each piece after the first is mended from its true predecessor, cell by
//! cell, until a mended value is the stored one: from there on the stored values follow by
//! the same recurrence from the same value, so they are already right. The result is bit for
//! bit the plain loop's (the recurrence is monotone, and the mending recomputes it exactly);
//! mending is short wherever a cell's height does not come along the row.

/// Number of pieces followed side by side.
const RUNS: usize = 4;

/// Rows shorter than this are done by the plain loop.
const MIN_LEN: usize = 16 * RUNS;

/// The lesser of two heights (never NaN): one `minsd`, where `f64::min`'s NaN handling
/// costs three instructions on the scans' dependency chain.
#[inline(always)]
pub(crate) fn fmin(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// `out[i] = fmin(cand[i], out[i - 1] + 1.0)` with `out[-1] = before`, in order of `i`
/// (`REV = false`) or `out[i] = fmin(cand[i], out[i + 1] + 1.0)` with `out[n] = before`,
/// in reverse (`REV = true`); bit for bit the plain loop (the tests hold examples).
#[inline(always)]
pub(crate) fn chain<const REV: bool>(cand: &[f64], before: f64, out: &mut [f64]) {
    let n = cand.len();
    let out = &mut out[..n];
    // Position `t` of the scan in `REV`'s order.
    let at = |t: usize| if REV { n - 1 - t } else { t };
    if n < MIN_LEN {
        let mut x = before;
        for t in 0..n {
            x = fmin(cand[at(t)], x + 1.0);
            out[at(t)] = x;
        }
        return;
    }
    let len = n / RUNS;
    let mut x = [f64::INFINITY; RUNS];
    x[0] = before;
    for t in 0..len {
        for (k, xk) in x.iter_mut().enumerate() {
            let i = at(k * len + t);
            *xk = fmin(cand[i], *xk + 1.0);
            out[i] = *xk;
        }
    }
    // The last piece takes the cells left over.
    let mut last = x[RUNS - 1];
    for t in RUNS * len..n {
        last = fmin(cand[at(t)], last + 1.0);
        out[at(t)] = last;
    }
    for k in 1..RUNS {
        let mut t = k * len;
        let mut carry = out[at(t - 1)];
        while t < n {
            let v = fmin(cand[at(t)], carry + 1.0);
            if v.to_bits() == out[at(t)].to_bits() {
                break;
            }
            out[at(t)] = v;
            carry = v;
            t += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn plain<const REV: bool>(cand: &[f64], before: f64) -> Vec<f64> {
        let n = cand.len();
        let mut out = vec![0.0; n];
        let mut x = before;
        for t in 0..n {
            let i = if REV { n - 1 - t } else { t };
            x = fmin(cand[i], x + 1.0);
            out[i] = x;
        }
        out
    }

    fn check(cand: &[f64], before: f64) {
        let mut out = vec![-1.0; cand.len()];
        chain::<false>(cand, before, &mut out);
        assert_eq!(out, plain::<false>(cand, before));
        chain::<true>(cand, before, &mut out);
        assert_eq!(out, plain::<true>(cand, before));
    }

    #[test]
    fn doc_example() {
        let mut out = [0.0; 3];
        chain::<false>(&[5.0, 0.0, 9.0], 1.0, &mut out);
        assert_eq!(out, [2.0, 0.0, 1.0]);
        chain::<true>(&[5.0, 0.0, 9.0], 1.0, &mut out);
        assert_eq!(out, [1.0, 0.0, 2.0]);
    }

    #[test]
    fn one_free_run_mends_across_every_piece() {
        // Heights come only along the row: every piece is mended to its end.
        let cand = vec![f64::INFINITY; 200];
        check(&cand, 0.0);
        let mut wall = cand.clone();
        wall[0] = 0.0;
        check(&wall, 7.5);
    }

    proptest! {
        #[test]
        fn equals_the_plain_loop(
            cells in proptest::collection::vec((0u8..6, 0u32..400), 0..300),
            before in 0.0f64..50.0,
        ) {
            // Obstacles (0), heights from the row above (integers plus multiples of sqrt 2,
            // as in the scans) and cells with nothing from above.
            let cand: Vec<f64> = cells
                .iter()
                .map(|&(kind, v)| match kind {
                    0 => 0.0,
                    1 => f64::INFINITY,
                    _ => v as f64 * 0.25 + (v % 7) as f64 * std::f64::consts::SQRT_2,
                })
                .collect();
            check(&cand, before);
        }
    }
}
