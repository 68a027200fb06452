//! The exact Euclidean metric: squared distances to the nearest obstacle cell centre, and all
//! the nearest obstacle cells as contacts.
use crate::arith::Exact;
use crate::contact::Contacts;
use crate::grid::Grid;
use crate::skel1::Heights;

/// Exact squared Euclidean distances and contact sets.
///
/// Column pass: the nearest obstacle above and below each cell in its column (both kept on a
/// tie). Row pass: for each cell, the minimum over columns of `dx^2 + g^2`, with every
/// minimiser kept. An obstacle that is not nearest in its own column is strictly farther
/// than the one that is, so the minimisers are exactly the nearest obstacle cells.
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
    let mut sets: Vec<Vec<u32>> = vec![Vec::new(); n];
    for y in 0..ph {
        for x in 0..pw {
            let p = y * pw + x;
            if g.labels[p] != 0 {
                sets[p] = vec![p as u32];
                continue;
            }
            let mut best = big;
            let mut arg: Vec<u32> = Vec::new();
            // The nearest obstacle is within distance min(up, down) vertically, so columns
            // farther than that can be skipped.
            let col = up[p].min(down[p]);
            let lo = (x as i64 - col).max(0) as usize;
            let hi = ((x as i64 + col) as usize).min(pw - 1);
            for xx in lo..=hi {
                let q = y * pw + xx;
                let dx = xx as i64 - x as i64;
                for (gv, dir) in [(up[q], -1i64), (down[q], 1i64)] {
                    if gv >= big {
                        continue;
                    }
                    let d = dx * dx + gv * gv;
                    let cell = ((y as i64 + dir * gv) as usize * pw + xx) as u32;
                    if d < best {
                        best = d;
                        arg.clear();
                        arg.push(cell);
                    } else if d == best {
                        arg.push(cell);
                    }
                }
            }
            arg.sort_unstable();
            arg.dedup();
            exact[p] = Exact::new(best as i32, 0, 0);
            value[p] = (best as f64).sqrt();
            sets[p] = arg;
        }
    }
    let contacts = Contacts::from_sets(sets);
    (Heights { exact, value }, contacts)
}
