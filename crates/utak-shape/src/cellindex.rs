//! The cells of a sparse mask numbered in raster order, with the number of any cell found in
//! constant time (a rank bitmap: one bit per cell, and the count of set bits before each
//! 64-cell word).
//!
//! The planner's skeletal mask holds a cell in about eighty; its steps (bridging, the
//! pathgraph's walk) keep per-cell state for those cells only, in arrays over their numbers,
//! instead of hash maps (a 4096² screen has 0.2 million skeletal cells: the maps' inserts and
//! probes were most of those steps) or arrays over the whole screen (whose fresh pages
//! cost more than the work).

/// The set cells of a mask, numbered `0..len()` in ascending order.
///
/// ```
/// use utak_shape::cellindex::CellIndex;
/// let mut on = vec![false; 200];
/// for c in [3, 64, 199] {
///     on[c] = true;
/// }
/// let ix = CellIndex::new(&on);
/// assert_eq!(ix.cells(), &[3, 64, 199]);
/// assert_eq!((ix.index(64), ix.index(65)), (Some(1), None));
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CellIndex {
    bits: Vec<u64>,
    before: Vec<u32>,
    cells: Vec<u32>,
}

impl CellIndex {
    /// Number the set cells of `on`.
    pub fn new(on: &[bool]) -> CellIndex {
        CellIndex::from_cells(on.len(), crate::pathgraph::cells_on(on).into_iter().map(|c| c as u32).collect())
    }

    /// Number `cells` (ascending, each below `n`) among `n` cells.
    ///
    /// # Panics
    ///
    /// When `cells` is not strictly ascending or holds a cell `>= n`.
    pub fn from_cells(n: usize, cells: Vec<u32>) -> CellIndex {
        assert!(cells.windows(2).all(|p| p[0] < p[1]), "cells must be strictly ascending");
        assert!(cells.last().is_none_or(|&c| (c as usize) < n), "a cell lies past the {n} cells");
        let words = n.div_ceil(64);
        let mut bits = vec![0u64; words];
        for &c in &cells {
            bits[c as usize / 64] |= 1 << (c % 64);
        }
        let mut before = Vec::with_capacity(words);
        let mut total = 0u32;
        for &b in &bits {
            before.push(total);
            total += b.count_ones();
        }
        CellIndex { bits, before, cells }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// The cells, ascending.
    pub fn cells(&self) -> &[u32] {
        &self.cells
    }

    /// The number of cell `c`, if it is one of them (`None` too for `c` past the mask).
    #[inline]
    pub fn index(&self, c: usize) -> Option<u32> {
        let word = *self.bits.get(c / 64)?;
        let bit = 1u64 << (c % 64);
        (word & bit != 0).then(|| self.before[c / 64] + (word & (bit - 1)).count_ones())
    }
}

/// A value for some cells of a [`CellIndex`], in an array over their numbers: a map whose
/// keys are the indexed cells.
///
/// ```
/// use std::sync::Arc;
/// use utak_shape::cellindex::{CellIndex, CellMap};
/// let ix = Arc::new(CellIndex::from_cells(100, vec![5, 50]));
/// let mut m = CellMap::new(ix);
/// m.insert(50, 'x');
/// assert_eq!((m.get(50), m.get(5), m.get(7)), (Some(&'x'), None, None));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CellMap<T> {
    index: std::sync::Arc<CellIndex>,
    values: Vec<Option<T>>,
}

impl<T> CellMap<T> {
    /// No values yet.
    pub fn new(index: std::sync::Arc<CellIndex>) -> CellMap<T> {
        let values = std::iter::repeat_with(|| None).take(index.len()).collect();
        CellMap { index, values }
    }
    /// The value of cell `c`, if it has one.
    #[inline]
    pub fn get(&self, c: usize) -> Option<&T> {
        self.values[self.index.index(c)? as usize].as_ref()
    }
    /// Whether cell `c` has a value.
    #[inline]
    pub fn contains(&self, c: usize) -> bool {
        self.get(c).is_some()
    }
    /// Set the value of cell `c`.
    ///
    /// # Panics
    ///
    /// When `c` is not an indexed cell.
    #[inline]
    pub fn insert(&mut self, c: usize, v: T) {
        let k = self.index.index(c).unwrap_or_else(|| panic!("cell {c} is not indexed"));
        self.values[k as usize] = Some(v);
    }
    /// Set the value of cell `c` unless it has one.
    ///
    /// # Panics
    ///
    /// When `c` is not an indexed cell.
    #[inline]
    pub fn insert_new(&mut self, c: usize, v: T) {
        let k = self.index.index(c).unwrap_or_else(|| panic!("cell {c} is not indexed"));
        self.values[k as usize].get_or_insert(v);
    }
}

impl<T> Default for CellMap<T> {
    fn default() -> CellMap<T> {
        CellMap { index: Default::default(), values: Vec::new() }
    }
}

impl<T> std::ops::Index<usize> for CellMap<T> {
    type Output = T;
    fn index(&self, c: usize) -> &T {
        self.get(c).unwrap_or_else(|| panic!("cell {c} has no value"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn numbers_are_ranks(on in proptest::collection::vec(proptest::bool::weighted(0.1), 0..700)) {
            let ix = CellIndex::new(&on);
            let mut k = 0;
            for (c, &b) in on.iter().enumerate() {
                prop_assert_eq!(ix.index(c), b.then_some(k));
                if b {
                    prop_assert_eq!(ix.cells()[k as usize] as usize, c);
                    k += 1;
                }
            }
            prop_assert_eq!(ix.len(), k as usize);
            prop_assert_eq!(ix.index(on.len() + 64), None);
        }
    }
}
