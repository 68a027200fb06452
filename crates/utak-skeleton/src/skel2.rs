//! SKEL-2 (V.2.4): the skeleton points are the cells with more than one contact point.
use crate::contact::Contacts;
use crate::grid::Grid;

/// Step 4 of SKEL-2: a mask over padded cells, true on free cells with several contacts.
///
/// ```
/// use utak_skeleton::{grid::{Grid, Connectivity}, skel1::Heights, contact::Contacts, skel2};
/// // A corridor of even width 2: every cell has one contact, SKEL-2 finds nothing.
/// let g = Grid::from_labels(&[0; 20], 10, 2).unwrap();
/// let h = Heights::compute(&g, Connectivity::C8);
/// let c = Contacts::compute(&g, &h, Connectivity::C8);
/// let r = skel2::ridge_cells(&g, &c);
/// assert!(!r[g.index(5, 0)] && !r[g.index(5, 1)]);
/// ```
pub fn ridge_cells(g: &Grid, c: &Contacts) -> Vec<bool> {
    let mut out = vec![false; g.labels.len()];
    for p in g.interior() {
        out[p] = g.labels[p] == 0 && c.count(p) > 1;
    }
    out
}
