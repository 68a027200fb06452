//! Junction sets (V.2.5, figure V.10): groups of ridge points filling whole csquares.
//!
//! After thinning, a solid 2x2 block of half-grid points can remain where branches meet
//! (four arms leaving a block's corners each keep their corner). Linked point to point, such
//! a block would be a spurious little cycle; the thesis groups it into one vertex, a
//! junction set. Blocks sharing a point are grouped together (their union is contractible,
//! so grouping preserves the topology).

/// Union-find with path halving.
struct Dsu(Vec<u32>);

impl Dsu {
    fn find(&mut self, mut a: u32) -> u32 {
        while self.0[a as usize] != a {
            let p = self.0[self.0[a as usize] as usize];
            self.0[a as usize] = p;
            a = p;
        }
        a
    }
    fn union(&mut self, a: u32, b: u32) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
            self.0[hi as usize] = lo;
        }
    }
}

/// Lookups in a sorted set of half-grid points whose keys only move forward: the cursor
/// moves to the first point at or after a key ([`Ahead::seek`]), and points a few places
/// past it are then found by a short scan ([`Ahead::at`]). Over a raster walk of the set
/// this replaces a binary search per lookup (tens of cache misses on a million points) by
/// amortised constant work.
pub(crate) struct Ahead<'a> {
    set: &'a [u32],
    j: usize,
}

impl<'a> Ahead<'a> {
    pub(crate) fn new(set: &'a [u32]) -> Ahead<'a> {
        Ahead { set, j: 0 }
    }

    /// Move the cursor to the first point `>= y` (keys must not decrease between calls).
    #[inline]
    pub(crate) fn seek(&mut self, y: u32) {
        while self.j < self.set.len() && self.set[self.j] < y {
            self.j += 1;
        }
    }

    /// The index of point `y` in the set, if there; `y` at or after the cursor's key.
    #[inline]
    pub(crate) fn at(&self, y: u32) -> Option<usize> {
        let mut k = self.j;
        while k < self.set.len() && self.set[k] < y {
            k += 1;
        }
        (k < self.set.len() && self.set[k] == y).then_some(k)
    }
}

/// For each point of `set` (sorted half-grid indices on a grid of width `w`), the index in
/// `set` of the first point of its junction set, or `u32::MAX` when it is in no 2x2 block.
///
/// ```
/// use utak_skeleton::junction::junction_sets;
/// // A 2x2 block on a grid of width 10, plus one lone point.
/// let set = [11, 12, 21, 22, 40];
/// assert_eq!(junction_sets(&set, 10), vec![0, 0, 0, 0, u32::MAX]);
/// ```
pub fn junction_sets(set: &[u32], w: usize) -> Vec<u32> {
    let mut dsu = Dsu((0..set.len() as u32).collect());
    let mut in_block = vec![false; set.len()];
    let mut below = Ahead::new(set);
    let w = w as u32;
    for (i, &x) in set.iter().enumerate() {
        if set.get(i + 1) != Some(&(x + 1)) {
            continue;
        }
        below.seek(x + w);
        if let (Some(b), Some(c)) = (below.at(x + w), below.at(x + w + 1)) {
            for j in [i as u32, i as u32 + 1, b as u32, c as u32] {
                in_block[j as usize] = true;
                dsu.union(i as u32, j);
            }
        }
    }
    (0..set.len())
        .map(|i| if in_block[i] { dsu.find(i as u32) } else { u32::MAX })
        .collect()
}
