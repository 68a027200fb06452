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
    let at = |x: u32| set.binary_search(&x).ok().map(|i| i as u32);
    let mut dsu = Dsu((0..set.len() as u32).collect());
    let mut in_block = vec![false; set.len()];
    for (i, &x) in set.iter().enumerate() {
        let w = w as u32;
        if let (Some(a), Some(b), Some(c)) = (at(x + 1), at(x + w), at(x + w + 1)) {
            for j in [i as u32, a, b, c] {
                in_block[j as usize] = true;
                dsu.union(i as u32, j);
            }
        }
    }
    (0..set.len())
        .map(|i| if in_block[i] { dsu.find(i as u32) } else { u32::MAX })
        .collect()
}
