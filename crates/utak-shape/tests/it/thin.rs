//! Thinning the planner's cell mask keeps its topology and leaves nothing removable.
use crate::common::*;
use proptest::prelude::*;
use utak_shape::pathgraph::thin;
use utak_shape::screen::Screen;

/// Components of the cells `inside(c)` (`eight`: 8-connected, else 4-connected), with the
/// cells off the screen as one more cell of the set when `outside_in`.
fn components(scr: &Screen, inside: &dyn Fn(usize) -> bool, eight: bool, outside_in: bool) -> usize {
    let (w, h) = (scr.width() as i64, scr.height() as i64);
    let mut seen = vec![false; (w * h) as usize];
    let mut n = 0;
    let mut touched_outside = false;
    for s in 0..(w * h) as usize {
        if seen[s] || !inside(s) {
            continue;
        }
        let mut stack = vec![s];
        seen[s] = true;
        let mut reaches_out = false;
        while let Some(c) = stack.pop() {
            let (i, j) = (c as i64 % w, c as i64 / w);
            for (di, dj) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
                if !eight && di != 0 && dj != 0 {
                    continue;
                }
                let (x, y) = (i + di, j + dj);
                if x < 0 || y < 0 || x >= w || y >= h {
                    reaches_out = true;
                    continue;
                }
                let m = (y * w + x) as usize;
                if !seen[m] && inside(m) {
                    seen[m] = true;
                    stack.push(m);
                }
            }
        }
        if outside_in && reaches_out {
            // Joined to the outside: the components touching it count once, with it.
            if touched_outside {
                continue;
            }
            touched_outside = true;
        }
        n += 1;
    }
    n + (outside_in && !touched_outside) as usize
}

/// `blobs` random discs of radius 1 to `r_max` over the screen, as a mask (of free cells
/// only when `free_only`).
fn blob_mask(scr: &Screen, rng: &mut crate::common::Rng, blobs: usize, r_max: f64, free_only: bool) -> Vec<bool> {
    let (w, h) = (scr.width(), scr.height());
    let mut on = vec![false; w * h];
    for _ in 0..blobs {
        let (ci, cj, r) = (rng.range(0.0, w as f64), rng.range(0.0, h as f64), rng.range(1.0, r_max));
        for (c, o) in on.iter_mut().enumerate() {
            let (i, j) = ((c % w) as f64 + 0.5, (c / w) as f64 + 0.5);
            *o |= (i - ci).hypot(j - cj) <= r && (!free_only || scr.is_free(c));
        }
    }
    on
}

/// The thinning as first written: every peel tests every cell left (the library retests only
/// the neighbours of cells just removed), by Yokoi's 8-connectivity number worked out here.
fn thin_every_cell(scr: &Screen, on: &mut [bool]) {
    let (w, h) = (scr.width() as i64, scr.height() as i64);
    for (c, o) in on.iter_mut().enumerate() {
        *o &= scr.is_free(c);
    }
    let ring = [(1i64, 0i64), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)];
    let removable = |on: &[bool], c: usize, side: usize| {
        let (i, j) = (c as i64 % w, c as i64 / w);
        let nb: Vec<bool> = ring
            .iter()
            .map(|&(di, dj)| {
                let (x, y) = (i + di, j + dj);
                x >= 0 && y >= 0 && x < w && y < h && on[(y * w + x) as usize]
            })
            .collect();
        let off = |k: usize| !nb[k % 8];
        let yokoi: i32 = (0..4).map(|q| off(2 * q) as i32 - (off(2 * q) && off(2 * q + 1) && off(2 * q + 2)) as i32).sum();
        !nb[side] && yokoi == 1 && nb.iter().filter(|&&b| b).count() > 1
    };
    loop {
        let mut removed = false;
        for side in [2usize, 6, 0, 4] {
            let gone: Vec<usize> = (0..on.len()).filter(|&c| on[c] && removable(on, c, side)).collect();
            for c in gone {
                if removable(on, c, side) {
                    on[c] = false;
                    removed = true;
                }
            }
        }
        if !removed {
            break;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]
    /// Thick masks (bands and blobs of free cells that take several rounds) thin to the very
    /// cells that peeling every cell each time leaves.
    #[test]
    fn thinning_retests_only_what_changed_and_removes_the_same_cells(seed in 0u64..1_000_000, blobs in 1usize..9) {
        let size = 32.0;
        let scr = screen(&clutter(seed, 4, size), size, 1.0);
        // Obstacle cells too: the thinning drops those first.
        let mut on = blob_mask(&scr, &mut Rng(seed ^ 0x51ed_270b), blobs, 9.0, false);
        let mut plain = on.clone();
        thin_every_cell(&scr, &mut plain);
        thin(&scr, &mut on);
        prop_assert_eq!(on, plain);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]
    #[test]
    fn thinning_keeps_topology_and_is_a_fixed_point(seed in 0u64..1_000_000, blobs in 1usize..6) {
        let size = 24.0;
        let scr = screen(&clutter(seed, 3, size), size, 1.0);
        let n = scr.width() * scr.height();
        // A mask of fat blobs (discs of free cells), so that there is something to thin.
        let mut on = blob_mask(&scr, &mut Rng(seed ^ 0x9e37_79b9), blobs, 5.0, true);
        let before = on.clone();
        thin(&scr, &mut on);
        prop_assert!((0..n).all(|c| !on[c] || before[c]), "thinning only removes cells");
        // Simple points only: the mask's 8-components and its complement's 4-components
        // (off the screen counts as complement) are as many as before.
        let (b, a) = (|c: usize| before[c], |c: usize| on[c]);
        prop_assert_eq!(components(&scr, &a, true, false), components(&scr, &b, true, false));
        prop_assert_eq!(components(&scr, &|c| !a(c), false, true), components(&scr, &|c| !b(c), false, true));
        let mut again = on.clone();
        thin(&scr, &mut again);
        prop_assert_eq!(&again, &on, "a thinned mask thins no further");
    }
}
