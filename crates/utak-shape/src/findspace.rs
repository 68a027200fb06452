//! Finding empty space (V.4.2, Sussman's FINDSPACE): where on a cluttered table is there room
//! to put something down?
//!
//! The maximal empty circles sit at the local maxima of the quench function along the
//! skeleton. Each maximum found on the screen is then polished on the Cartesian obstacles:
//! a pattern search from the cell's centre climbs the exact clearance to its local maximum,
//! so centre and radius are exact where the screen's quench is digital.

use crate::screen::Screen;
use crate::skeletal::Skeletal;
use utak_tabletop::geom::P2;

/// A maximal empty circle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Space {
    /// Centre, world coordinates (polished from the skeletal cell's centre).
    pub centre: P2,
    /// Radius: the Cartesian distance from the centre to the nearest obstacle.
    pub radius: f64,
    /// The skeletal cell.
    pub cell: (usize, usize),
}

/// All maximal circles (local maxima of the quench on the skeleton), largest first.
///
/// A skeletal cell is a maximum when no free 8-neighbour has a larger quench, plateaus
/// keeping their first cell in row order.
///
/// ```
/// use utak_shape::{screen::{Screen, Window}, skeletal::ThesisSkeleton, findspace::maximal_circles};
/// let scr = Screen::from_polygons(&[], Window::bounds(0.0, 0.0, 11.0, 11.0, 1.0)).unwrap();
/// let sk = ThesisSkeleton::new(&scr).unwrap();
/// let best = maximal_circles(&scr, &sk)[0];
/// assert_eq!(best.cell, (5, 5));
/// assert!((best.radius - 5.5).abs() < 1e-9);
/// ```
pub fn maximal_circles(scr: &Screen, sk: &dyn Skeletal) -> Vec<Space> {
    let (w, h) = (scr.width(), scr.height());
    let mut out = Vec::new();
    for j in 0..h {
        for i in 0..w {
            let c = scr.index(i, j);
            if !scr.is_free(c) || !sk.is_skeletal(c) {
                continue;
            }
            let q = sk.quench(c);
            let mut top = true;
            'n: for dj in -1i64..=1 {
                for di in -1i64..=1 {
                    let (a, b) = (i as i64 + di, j as i64 + dj);
                    if (di, dj) == (0, 0) || !scr.free_at(a, b) {
                        continue;
                    }
                    let m = scr.index(a as usize, b as usize);
                    let qm = sk.quench(m);
                    if qm > q || (qm == q && m < c && sk.is_skeletal(m)) {
                        top = false;
                        break 'n;
                    }
                }
            }
            if top {
                let (centre, radius) = polish(scr, scr.centre(i as i64, j as i64));
                out.push(Space { centre, radius, cell: (i, j) });
            }
        }
    }
    out.sort_by(|a, b| b.radius.total_cmp(&a.radius).then(a.cell.1.cmp(&b.cell.1)).then(a.cell.0.cmp(&b.cell.0)));
    out
}

/// Pattern search for the local maximum of the Cartesian clearance near `p`.
fn polish(scr: &Screen, mut p: P2) -> (P2, f64) {
    let obs = &scr.cartesian;
    let mut best = obs.distance(p);
    let mut step = scr.window.cell_size();
    let stop = 1e-6 * step;
    while step > stop {
        let mut moved = false;
        for k in 0..8 {
            let a = k as f64 * std::f64::consts::FRAC_PI_4;
            let q = p + P2::new(a.sin(), a.cos()) * step;
            let d = obs.distance(q);
            if d > best {
                (p, best, moved) = (q, d, true);
                break;
            }
        }
        if !moved {
            step *= 0.5;
        }
    }
    (p, best)
}

/// The places where a circle of `radius` fits (the maximal circles at least that big),
/// largest first; when none fits, the thesis's "good candidates" are the maximal circles
/// themselves, which [`maximal_circles`] lists.
pub fn findspace(scr: &Screen, sk: &dyn Skeletal, radius: f64) -> Vec<Space> {
    maximal_circles(scr, sk).into_iter().filter(|s| s.radius >= radius).collect()
}
