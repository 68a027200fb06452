//! Nearest-neighbourhood regions (V.4.4): the skeleton of the space around a set of points
//! bounds their Voronoi regions (Dirichlet tessellation).
//!
//! Each point is projected onto its cell; every cell gets the point whose cell centre is
//! nearest (exact Euclidean contacts, no frame), and the cells where a 4-neighbour belongs to
//! another point are the skeleton: the region boundaries.

use crate::distance::FeatureMap;
use crate::screen::Window;
use crate::{fault, Result};
use std::collections::BTreeSet;
use utak_tabletop::geom::P2;

/// The nearest-neighbourhood regions of a point set on a window.
#[derive(Clone, Debug, PartialEq)]
pub struct Regions {
    /// Columns.
    pub w: usize,
    /// Rows.
    pub h: usize,
    /// The point owning each cell, row-major.
    pub owner: Vec<u32>,
    /// Cells with a 4-neighbour of another owner (the skeleton).
    pub boundary: Vec<bool>,
    /// Pairs of points whose regions share a boundary, ascending.
    pub adjacent: Vec<(u32, u32)>,
}

/// The regions of `points` over `window`.
///
/// ```
/// use utak_shape::{voronoi::regions, screen::Window, P2};
/// let r = regions(&[P2::new(2.5, 2.5), P2::new(7.5, 2.5)], Window::bounds(0.0, 0.0, 10.0, 5.0, 1.0)).unwrap();
/// assert_eq!(r.owner[0], 0);
/// assert_eq!(r.owner[9], 1);
/// assert_eq!(r.adjacent, vec![(0, 1)]);
/// ```
pub fn regions(points: &[P2], window: Window) -> Result<Regions> {
    if points.is_empty() {
        return fault("voronoi: needs at least one point");
    }
    let probe = crate::screen::Screen::from_polygons(&[], window)?;
    let (w, h) = (probe.width(), probe.height());
    let mut cell_point = vec![u32::MAX; w * h];
    for (k, &p) in points.iter().enumerate() {
        let Some((i, j)) = probe.cell_of(p) else {
            return fault(format!("voronoi: point {k} ({}, {}) is outside the window", p.x, p.y));
        };
        let c = j * w + i;
        if cell_point[c] != u32::MAX {
            return fault(format!("voronoi: points {} and {k} fall on one cell; use a finer resolution", cell_point[c]));
        }
        cell_point[c] = k as u32;
    }
    let blocked: Vec<bool> = cell_point.iter().map(|&p| p != u32::MAX).collect();
    let fm = FeatureMap::unframed(&blocked, w, h);
    let owner: Vec<u32> = (0..w * h)
        .map(|c| {
            let (i, j) = fm.contact(c);
            cell_point[j as usize * w + i as usize]
        })
        .collect();
    let mut boundary = vec![false; w * h];
    let mut adjacent = BTreeSet::new();
    for j in 0..h {
        for i in 0..w {
            let c = j * w + i;
            for (ni, nj) in [(i + 1, j), (i, j + 1)] {
                if ni < w && nj < h {
                    let m = nj * w + ni;
                    if owner[m] != owner[c] {
                        boundary[c] = true;
                        boundary[m] = true;
                        adjacent.insert((owner[c].min(owner[m]), owner[c].max(owner[m])));
                    }
                }
            }
        }
    }
    Ok(Regions { w, h, owner, boundary, adjacent: adjacent.into_iter().collect() })
}
