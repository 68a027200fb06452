//! Csquares (V.2.5, figure V.9) and the combinatorial lemma of appendix A.2.
//!
//! A csquare is a unit square of the network with a cell at each corner; each corner and
//! the midpoint of each side may hold a ridge cell, so a csquare has 2^8 = 256
//! configurations, which fall into 51 classes under the square's 8 symmetries.
//!
//! Locations are numbered around the square, `0` the north-west corner (top-left in image
//! rows), then clockwise: `1` north side, `2` north-east corner, `3` east side, `4` south-east
//! corner, `5` south side, `6` south-west corner, `7` west side. A configuration is a byte
//! whose bit `k` tells whether location `k` holds a ridge cell.

/// Half-grid offsets `(dx, dy)` of the 8 locations from the csquare's north-west corner.
pub const LOCATIONS: [(i64, i64); 8] =
    [(0, 0), (1, 0), (2, 0), (2, 1), (2, 2), (1, 2), (0, 2), (0, 1)];

/// The 8 symmetries of the square acting on a point `(x, y)` of the 3x3 half-grid block
/// (coordinates 0..=2): `g` in 0..8, rotations by `g % 4` quarter turns, then a reflection
/// when `g >= 4`.
///
/// ```
/// use utak_skeleton::csquare::act;
/// assert_eq!(act(0, (2, 0)), (2, 0));
/// assert_eq!(act(4, act(4, (2, 1))), (2, 1)); // a reflection is an involution
/// ```
pub fn act(g: usize, (x, y): (i64, i64)) -> (i64, i64) {
    let (mut x, mut y) = (x, y);
    for _ in 0..g % 4 {
        (x, y) = (2 - y, x);
    }
    if g >= 4 {
        x = 2 - x;
    }
    (x, y)
}

/// The permutation of the 8 locations induced by symmetry `g`.
///
/// ```
/// use utak_skeleton::csquare::permutation;
/// assert_eq!(permutation(0), [0, 1, 2, 3, 4, 5, 6, 7]);
/// ```
pub fn permutation(g: usize) -> [usize; 8] {
    let mut out = [0; 8];
    for (k, &loc) in LOCATIONS.iter().enumerate() {
        let t = act(g, loc);
        out[k] = LOCATIONS.iter().position(|&l| l == t).expect("symmetry maps locations to locations");
    }
    out
}

/// Configuration `c` transformed by symmetry `g`.
///
/// ```
/// use utak_skeleton::csquare::transform;
/// assert_eq!(transform(0, 0b1010_0101), 0b1010_0101);
/// assert_eq!(transform(1, 0b0000_0001).count_ones(), 1);
/// ```
pub fn transform(g: usize, c: u8) -> u8 {
    let p = permutation(g);
    (0..8).filter(|&k| c >> k & 1 == 1).fold(0u8, |acc, k| acc | 1 << p[k])
}

/// The class of a configuration: its least image under the 8 symmetries.
///
/// ```
/// use utak_skeleton::csquare::class_of;
/// assert_eq!(class_of(0b0000_0100), 0b0000_0001); // every single corner is one class
/// ```
pub fn class_of(c: u8) -> u8 {
    (0..8).map(|g| transform(g, c)).min().expect("eight symmetries")
}

/// The representatives of all classes, ascending (appendix A.2 shows 51 of them).
///
/// ```
/// assert_eq!(utak_skeleton::csquare::classes().len(), 51);
/// ```
pub fn classes() -> Vec<u8> {
    let mut v: Vec<u8> = (0..=255u8).map(class_of).collect();
    v.sort_unstable();
    v.dedup();
    v
}

/// Burnside's count: the number of configurations fixed by each symmetry (A.2's psi).
///
/// ```
/// let psi = utak_skeleton::csquare::fixed_counts();
/// assert_eq!(psi.iter().sum::<usize>() / 8, 51);
/// ```
pub fn fixed_counts() -> [usize; 8] {
    let mut out = [0; 8];
    for (g, slot) in out.iter_mut().enumerate() {
        *slot = (0..=255u8).filter(|&c| transform(g, c) == c).count();
    }
    out
}
