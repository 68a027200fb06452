//! Integration tests: digital_oracle.
//!
//! The digital representation (SPEC §2: every square whose open interior meets the closed
//! polygon, claimed only when the polygon reaches more than `geom::TOL` inside) is compared
//! with a brute-force computation that shares nothing with the scanline of `digital.rs`: each
//! candidate square is shrunk by `TOL`, the polygon is clipped against it (Sutherland-Hodgman;
//! correct for concave subjects against a convex window) and the square counts when what is
//! left has a positive area or a vertex clearly inside (a sliver's tip poking past `TOL`
//! covers almost no area). The verge's squares are those not wholly inside the verge polygon,
//! by area and by exact predicates.
//!
//! This file also holds the small kit the other oracle modules share (seeded RNG, clipping,
//! random shapes, exact predicates), so that every module draws from one catalogue.

use std::collections::BTreeSet;
use utak_tabletop::digital;
use utak_tabletop::geom::{P2, TOL};
use utak_tabletop::world::{ObjectSpec, WorldSpec};
use utak_tabletop::{Config, Tabletop};

// ---------------------------------------------------------------------------------------
// The shared kit.
// ---------------------------------------------------------------------------------------

/// Case-count multiplier: `UTAK_DEEP=n` runs `n` times as many random cases.
pub(crate) fn deep() -> usize {
    std::env::var("UTAK_DEEP").ok().and_then(|s| s.parse().ok()).unwrap_or(1).max(1)
}

/// SplitMix64: a tiny seeded generator, so every case is reproducible from its seed.
#[derive(Clone)]
pub(crate) struct Rng(u64);

impl Rng {
    pub(crate) fn new(seed: u64) -> Rng {
        Rng(seed ^ 0x005e_ed0f_7ab1_e70f)
    }
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e3779b97f4a7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58476d1ce4e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d049bb133111eb);
        z ^ (z >> 31)
    }
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub(crate) fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
    pub(crate) fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    pub(crate) fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

/// Polygon area (absolute), shoelace formula.
pub(crate) fn area(poly: &[P2]) -> f64 {
    let n = poly.len();
    let mut a = 0.0;
    for k in 0..n {
        a += poly[k].cross(poly[(k + 1) % n]);
    }
    (0.5 * a).abs()
}

/// Sutherland-Hodgman clip of `poly` against the box `[x0, x1] x [y0, y1]`; returns the area
/// of what is left. For a concave subject the result may contain zero-width bridges along the
/// box's sides, which add no area, so the area is exact up to rounding.
pub(crate) fn clip_area(poly: &[P2], x0: f64, y0: f64, x1: f64, y1: f64) -> f64 {
    // Work relative to the box's corner, so that the area of what is left (a polygon inside
    // the box) is summed from small coordinates: far from the origin the shoelace sum of
    // large cross products would carry rounding errors of 1e-12 and more.
    let o = P2::new(x0, y0);
    let (x0, y0, x1, y1) = (0.0, 0.0, x1 - o.x, y1 - o.y);
    let mut cur: Vec<P2> = poly.iter().map(|&p| p - o).collect();
    // Each plane as (inside test value f(p) >= 0).
    let planes: [&dyn Fn(P2) -> f64; 4] = [&|p| p.x - x0, &|p| x1 - p.x, &|p| p.y - y0, &|p| y1 - p.y];
    for f in planes {
        if cur.is_empty() {
            return 0.0;
        }
        let mut out = Vec::with_capacity(cur.len() + 4);
        let n = cur.len();
        for k in 0..n {
            let (a, b) = (cur[k], cur[(k + 1) % n]);
            let (fa, fb) = (f(a), f(b));
            if fa >= 0.0 {
                out.push(a);
            }
            if (fa >= 0.0) != (fb >= 0.0) {
                let s = fa / (fa - fb);
                out.push(a + (b - a) * s);
            }
        }
        cur = out;
    }
    if cur.len() < 3 {
        0.0
    } else {
        area(&cur)
    }
}

/// Whether `poly` overlaps the interior of the convex ring `convex` at all, robustly also
/// in flush configurations: by area, or by how deep a vertex of the clipped remainder lies
/// inside (a corner just cutting in leaves a tiny area but a clear depth; a polygon flush
/// along a side leaves rounding slivers of no depth and no area).
pub(crate) fn overlaps_convex(poly: &[P2], convex: &[P2]) -> bool {
    let o = convex[0];
    let mut win: Vec<P2> = convex.iter().map(|&p| p - o).collect();
    let n = win.len();
    let mut a2 = 0.0;
    for k in 0..n {
        a2 += win[k].cross(win[(k + 1) % n]);
    }
    if a2 < 0.0 {
        win.reverse();
    }
    let mut cur: Vec<P2> = poly.iter().map(|&p| p - o).collect();
    for k in 0..n {
        if cur.is_empty() {
            return false;
        }
        let (a, b) = (win[k], win[(k + 1) % n]);
        let f = |p: P2| (b - a).cross(p - a);
        let mut out = Vec::with_capacity(cur.len() + 4);
        let m = cur.len();
        for q in 0..m {
            let (x, y) = (cur[q], cur[(q + 1) % m]);
            let (fx, fy) = (f(x), f(y));
            if fx >= 0.0 {
                out.push(x);
            }
            if (fx >= 0.0) != (fy >= 0.0) {
                out.push(x + (y - x) * (fx / (fx - fy)));
            }
        }
        cur = out;
    }
    if cur.len() < 3 {
        return false;
    }
    if area(&cur) > 1e-12 {
        return true;
    }
    let depth = |p: P2| {
        (0..n)
            .map(|k| {
                let (a, b) = (win[k], win[(k + 1) % n]);
                (b - a).cross(p - a) / (b - a).norm()
            })
            .fold(f64::INFINITY, f64::min)
    };
    cur.iter().map(|&p| depth(p)).fold(0.0, f64::max) > 1e-12
}

/// Area below which a clipped remainder is rounding residue (coordinates are O(10..100), so
/// degenerate clip output carries areas of about 1e-15 at most).
pub(crate) const AREA_EPS: f64 = 1e-13;

/// The oracle's digital representation: squares of a `w x h` TABLE whose interior shrunk by
/// `shrink` keeps a positive area of `poly` after clipping.
pub(crate) fn oracle_squares(poly: &[P2], w: usize, h: usize, shrink: f64) -> BTreeSet<(usize, usize)> {
    let mut out = BTreeSet::new();
    let (mut bx0, mut by0, mut bx1, mut by1) = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in poly {
        bx0 = bx0.min(p.x);
        by0 = by0.min(p.y);
        bx1 = bx1.max(p.x);
        by1 = by1.max(p.y);
    }
    let i0 = (bx0.floor() as i64 - 1).max(0) as usize;
    let j0 = (by0.floor() as i64 - 1).max(0) as usize;
    let i1 = ((bx1.ceil() as i64 + 1).max(0) as usize).min(w);
    let j1 = ((by1.ceil() as i64 + 1).max(0) as usize).min(h);
    for j in j0..j1 {
        for i in i0..i1 {
            let (x, y) = (i as f64, j as f64);
            // Positive clipped area, or a vertex of the clipped remainder clearly inside (a
            // sliver's tip poking 1e-7 into a square leaves an area of 1e-14 only).
            let sq = [P2::new(x + shrink, y + shrink), P2::new(x + 1.0 - shrink, y + shrink), P2::new(x + 1.0 - shrink, y + 1.0 - shrink), P2::new(x + shrink, y + 1.0 - shrink)];
            if clip_area(poly, x + shrink, y + shrink, x + 1.0 - shrink, y + 1.0 - shrink) > AREA_EPS || overlaps_convex(poly, &sq) {
                out.insert((i, j));
            }
        }
    }
    out
}

/// The oracle's verge squares: those whose shrunk interior is not wholly inside the verge
/// polygon (SPEC §2: every square outside the verge or crossed by its boundary).
pub(crate) fn oracle_verge(verge: &[P2], w: usize, h: usize) -> BTreeSet<(usize, usize)> {
    let mut out = BTreeSet::new();
    let s = TOL;
    let full = (1.0 - 2.0 * s) * (1.0 - 2.0 * s);
    for j in 0..h {
        for i in 0..w {
            let (x, y) = (i as f64, j as f64);
            let inside_area = clip_area(verge, x + s, y + s, x + 1.0 - s, y + 1.0 - s);
            // Wholly inside the verge by exact predicates too: the four corners inside, no
            // verge vertex inside the square, no verge edge crossing its sides (a poke of the
            // verge 1e-7 into a square removes almost no area).
            let sq = [P2::new(x + s, y + s), P2::new(x + 1.0 - s, y + s), P2::new(x + 1.0 - s, y + 1.0 - s), P2::new(x + s, y + 1.0 - s)];
            let n = verge.len();
            let contained = sq.iter().all(|&c| inside(verge, c))
                && !verge.iter().any(|&v| v.x > sq[0].x && v.x < sq[2].x && v.y > sq[0].y && v.y < sq[2].y)
                && !(0..n).any(|k| (0..4).any(|m| cross_properly(verge[k], verge[(k + 1) % n], sq[m], sq[(m + 1) % 4])));
            if full - inside_area > 1e-12 || !contained {
                out.insert((i, j));
            }
        }
    }
    out
}

/// Rigid placement of a shape given about the origin: rotate clockwise by `theta`, then
/// translate to `c`.
pub(crate) fn place(shape: &[P2], theta: f64, c: P2) -> Vec<P2> {
    shape.iter().map(|&p| c + p.rotated_cw(theta)).collect()
}

/// A convex polygon: 3..=8 points on an ellipse at sorted random angles, about the origin.
pub(crate) fn random_convex(rng: &mut Rng, size: f64) -> Vec<P2> {
    let n = 3 + rng.below(6);
    let (a, b) = (rng.range(0.3, 1.0) * size, rng.range(0.3, 1.0) * size);
    let mut angs: Vec<f64> = (0..n).map(|_| rng.range(0.0, std::f64::consts::TAU)).collect();
    angs.sort_by(f64::total_cmp);
    // Keep the angles apart so the polygon is not degenerate.
    for k in 1..n {
        if angs[k] - angs[k - 1] < 0.15 {
            angs[k] = angs[k - 1] + 0.15;
        }
    }
    if angs[n - 1] - angs[0] > std::f64::consts::TAU - 0.15 {
        return random_convex(rng, size);
    }
    angs.iter().map(|&t| P2::new(a * t.cos(), b * t.sin())).collect()
}

/// A star-shaped (usually concave) polygon: 5..=10 vertices at sorted angles with random radii.
pub(crate) fn random_star(rng: &mut Rng, size: f64) -> Vec<P2> {
    let n = 5 + rng.below(6);
    let step = std::f64::consts::TAU / n as f64;
    (0..n)
        .map(|k| {
            let t = (k as f64 + rng.range(0.1, 0.9)) * step;
            let r = rng.range(0.35, 1.0) * size;
            P2::new(r * t.cos(), r * t.sin())
        })
        .collect()
}

/// The catalogue of named shapes (STYLE.md, Tests), each about its own origin.
pub(crate) mod shapes {
    use utak_tabletop::geom::P2;
    fn pts(v: &[(f64, f64)]) -> Vec<P2> {
        v.iter().map(|&(x, y)| P2::new(x, y)).collect()
    }
    pub(crate) fn triangle() -> Vec<P2> {
        pts(&[(0.0, 0.0), (3.0, 0.5), (1.0, 2.5)])
    }
    pub(crate) fn unit_square() -> Vec<P2> {
        pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])
    }
    pub(crate) fn rect(w: f64, h: f64) -> Vec<P2> {
        pts(&[(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)])
    }
    /// The L-shaped object of figure III.14.
    pub(crate) fn l_shape() -> Vec<P2> {
        pts(&[(0.0, 0.0), (6.0, 0.0), (6.0, 2.0), (2.0, 2.0), (2.0, 7.0), (0.0, 7.0)])
    }
    /// The 1 x 14 stick of figure III.11.
    pub(crate) fn stick() -> Vec<P2> {
        rect(1.0, 14.0)
    }
    /// A concave U (opening north).
    pub(crate) fn u_shape() -> Vec<P2> {
        pts(&[(0.0, 0.0), (4.0, 0.0), (4.0, 3.0), (3.0, 3.0), (3.0, 1.0), (1.0, 1.0), (1.0, 3.0), (0.0, 3.0)])
    }
    /// A thin sliver.
    pub(crate) fn sliver() -> Vec<P2> {
        pts(&[(0.0, 0.0), (4.0, 0.0), (4.0, 0.05)])
    }
}

/// A random shape from the catalogue, scaled, about its rough centre.
pub(crate) fn random_shape(rng: &mut Rng, size: f64) -> Vec<P2> {
    let s = match rng.below(9) {
        0 | 1 => return random_convex(rng, size),
        2 | 3 => return random_star(rng, size),
        4 => shapes::triangle(),
        5 => shapes::rect(rng.range(0.3, 3.0), rng.range(0.3, 3.0)),
        6 => shapes::l_shape(),
        7 => shapes::u_shape(),
        _ => shapes::sliver(),
    };
    let k = match rng.below(3) {
        0 => size / 3.5,
        1 => size / 2.0,
        _ => size / 5.0,
    }
    .max(0.2);
    let c = s.iter().fold(P2::default(), |a, &p| a + p) * (1.0 / s.len() as f64);
    s.iter().map(|&p| (p - c) * k).collect()
}

/// Whether `p` is strictly inside the simple polygon `poly` (crossing number; for points on
/// the boundary either answer may come, so callers use it only at generic points).
pub(crate) fn inside(poly: &[P2], p: P2) -> bool {
    let n = poly.len();
    let mut c = false;
    for k in 0..n {
        let (a, b) = (poly[k], poly[(k + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if x > p.x {
                c = !c;
            }
        }
    }
    c
}

fn orient(a: P2, b: P2, c: P2) -> f64 {
    (b - a).cross(c - a)
}

/// Whether two segments cross properly (at one interior point of both).
pub(crate) fn cross_properly(a: P2, b: P2, c: P2, d: P2) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
}

/// Whether the interiors of two simple polygons overlap, valid at *generic* configurations
/// (no vertex of one on the boundary of the other): then boundaries meet only in proper
/// crossings, so the interiors overlap iff edges cross or one holds a vertex of the other.
pub(crate) fn interiors_overlap_generic(a: &[P2], b: &[P2]) -> bool {
    let (na, nb) = (a.len(), b.len());
    for i in 0..na {
        for j in 0..nb {
            if cross_properly(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb]) {
                return true;
            }
        }
    }
    a.iter().any(|&p| inside(b, p)) || b.iter().any(|&p| inside(a, p))
}

/// The square `[i+s, i+1-s] x [j+s, j+1-s]` as a counter-clockwise ring.
pub(crate) fn square_ring(i: i64, j: i64, s: f64) -> [P2; 4] {
    let (x, y) = (i as f64, j as f64);
    [P2::new(x + s, y + s), P2::new(x + 1.0 - s, y + s), P2::new(x + 1.0 - s, y + 1.0 - s), P2::new(x + s, y + 1.0 - s)]
}

/// A room of `w x h` with the verge half a square in, as `WorldSpec::room` builds it.
pub(crate) fn room(w: usize, h: usize) -> Vec<P2> {
    let (wf, hf) = (w as f64, h as f64);
    vec![P2::new(0.5, 0.5), P2::new(wf - 0.5, 0.5), P2::new(wf - 0.5, hf - 0.5), P2::new(0.5, hf - 0.5)]
}

/// A random world on a `w x h` TABLE: a room or a random star-shaped verge, and up to
/// `count` random objects placed where the oracle's digital representations are disjoint
/// (and movable ones clear of the verge). Vertices are random floats, so polygons are in
/// general position with respect to the grid.
pub(crate) fn random_world(rng: &mut Rng, w: usize, h: usize, count: usize) -> (Vec<P2>, Vec<ObjectSpec>) {
    let verge = if rng.chance(0.7) {
        room(w, h)
    } else {
        let c = P2::new(w as f64 / 2.0, h as f64 / 2.0);
        let r = (w.min(h) as f64) / 2.0 - 0.6;
        let n = 7 + rng.below(6);
        let step = std::f64::consts::TAU / n as f64;
        (0..n)
            .map(|k| {
                let t = (k as f64 + rng.range(0.2, 0.8)) * step;
                let rr = rng.range(0.75, 1.0) * r;
                c + P2::new(rr * t.cos(), rr * t.sin())
            })
            .collect()
    };
    let vsq = oracle_verge(&verge, w, h);
    let mut taken: BTreeSet<(usize, usize)> = BTreeSet::new();
    let mut objects = Vec::new();
    let letters = b"ACDEFGHIJKLMNOPQRSTUVWXYZ";
    for _attempt in 0..count * 6 {
        if objects.len() >= count {
            break;
        }
        let shape = { let sz = rng.range(1.0, 4.0); random_shape(rng, sz) };
        let c = P2::new(rng.range(2.0, w as f64 - 2.0), rng.range(2.0, h as f64 - 2.0));
        let poly = place(&shape, rng.range(0.0, std::f64::consts::TAU), c);
        if poly.iter().any(|p| p.x < 0.6 || p.y < 0.6 || p.x > w as f64 - 0.6 || p.y > h as f64 - 0.6) {
            continue;
        }
        let movable = rng.chance(0.8);
        let sq = oracle_squares(&poly, w, h, TOL);
        if sq.is_empty() || sq.iter().any(|s| taken.contains(s)) || (movable && sq.iter().any(|s| vsq.contains(s))) {
            continue;
        }
        if sq.iter().all(|s| vsq.contains(s)) {
            continue;
        }
        taken.extend(sq.iter().copied());
        let k = objects.len();
        objects.push(ObjectSpec {
            name: format!("o{k}"),
            colour: letters[k % letters.len()] as char,
            movable,
            polygon: poly,
        });
    }
    (verge, objects)
}

/// Every occupied square of a state, by the oracle: verge squares plus the oracle's digital
/// representation of every body's current polygon. `None` where a square is claimed twice
/// (except a fixed object on the verge).
pub(crate) fn oracle_table(t: &Tabletop) -> Vec<Option<usize>> {
    let (w, h) = (t.width(), t.height());
    // 0 empty, 1 verge, k + 2 object k.
    let mut tab = vec![Some(0usize); w * h];
    for (i, j) in oracle_verge(t.verge(), w, h) {
        tab[j * w + i] = Some(1);
    }
    for (k, b) in t.bodies().iter().enumerate() {
        for (i, j) in oracle_squares(b.current(), w, h, TOL) {
            let s = j * w + i;
            tab[s] = match tab[s] {
                Some(0) => Some(k + 2),
                Some(1) if !b.movable => Some(1),
                _ => None,
            };
        }
    }
    tab
}

/// Build a tabletop and panic with the world error if it is refused.
pub(crate) fn build(verge: Vec<P2>, objects: Vec<ObjectSpec>, w: usize, h: usize, utak: P2, cfg: Config) -> Tabletop {
    let spec = WorldSpec { width: w, height: h, verge, objects, utak, heading: 0.0 };
    match Tabletop::new(&spec, cfg) {
        Ok(t) => t,
        Err(e) => panic!("world refused: {e}\nspec: {spec:?}"),
    }
}

// ---------------------------------------------------------------------------------------
// The tests.
// ---------------------------------------------------------------------------------------

fn impl_squares(poly: &[P2], w: usize, h: usize) -> BTreeSet<(usize, usize)> {
    let v = digital::squares(&[poly], w, h);
    let set: BTreeSet<_> = v.iter().copied().collect();
    assert_eq!(set.len(), v.len(), "digitize visited a square twice for {poly:?}");
    set
}

fn check_one(poly: &[P2], w: usize, h: usize, what: &str) {
    let got = impl_squares(poly, w, h);
    let want = oracle_squares(poly, w, h, TOL);
    assert_eq!(got, want, "{what}: digital representation differs from clipping oracle for {poly:?}");
}

/// Hand-checked aligned cases (SPEC §2): an aligned unit square is one square, moved a
/// little diagonally it is four; moved along one axis, two.
#[test]
fn aligned_unit_square_one_square_moved_diagonally_four() {
    let unit = shapes::unit_square();
    let at = |dx: f64, dy: f64| place(&unit, 0.0, P2::new(4.0 + dx, 5.0 + dy));
    assert_eq!(impl_squares(&at(0.0, 0.0), 12, 12), BTreeSet::from([(4, 5)]));
    assert_eq!(impl_squares(&at(0.3, 0.2), 12, 12), BTreeSet::from([(4, 5), (5, 5), (4, 6), (5, 6)]));
    assert_eq!(impl_squares(&at(0.5, 0.0), 12, 12), BTreeSet::from([(4, 5), (5, 5)]));
    // A move below the tolerance is no move: rounding residue does not claim a square.
    assert_eq!(impl_squares(&at(1e-10, -1e-10), 12, 12), BTreeSet::from([(4, 5)]));
    // A 3 x 2 aligned rectangle: six squares; half a square east: eight.
    let r = shapes::rect(3.0, 2.0);
    assert_eq!(impl_squares(&place(&r, 0.0, P2::new(2.0, 2.0)), 12, 12).len(), 6);
    assert_eq!(impl_squares(&place(&r, 0.0, P2::new(2.5, 2.0)), 12, 12).len(), 8);
}

/// A triangle whose hypotenuse runs exactly through grid corners: the squares it only
/// touches at a corner or along the diagonal are not claimed.
///
/// ```text
///   (0,3)
///    |\          squares (0,0) (1,0) (2,0) (0,1) (1,1) (0,2): 6 squares,
///    | \         the diagonal x + y = 3 passes through corners (1,2) and (2,1)
///    |__\ (3,0)
/// ```
#[test]
fn diagonal_through_grid_corners_claims_only_covered_squares() {
    let tri = vec![P2::new(1.0, 1.0), P2::new(4.0, 1.0), P2::new(1.0, 4.0)];
    let got = impl_squares(&tri, 8, 8);
    let want = BTreeSet::from([(1, 1), (2, 1), (3, 1), (1, 2), (2, 2), (1, 3)]);
    assert_eq!(got, want);
    check_one(&tri, 8, 8, "diagonal triangle");
}

/// Grid-aligned random polygons (integer and half-integer vertices): orthogonal ones and
/// integer triangles, where edges lie on grid lines or pass exactly through grid corners.
/// The tolerance rule and the spec's rule agree here, and the TOL-free oracle is exact.
#[test]
fn aligned_polygons_match_clipping_oracle() {
    let mut rng = Rng::new(11);
    let n = 1500 * deep();
    for case in 0..n {
        let q = if rng.chance(0.5) { 1.0 } else { 0.5 };
        let snap = |v: f64| (v / q).round() * q;
        let poly: Vec<P2> = match case % 3 {
            0 => {
                // Orthogonal: a random catalogue rectilinear shape, scaled by 1 or 2, rotated
                // by a multiple of 90 degrees, at a grid or half-grid offset.
                let s = match rng.below(4) {
                    0 => shapes::l_shape(),
                    1 => shapes::u_shape(),
                    2 => shapes::rect((1 + rng.below(4)) as f64, (1 + rng.below(4)) as f64),
                    _ => shapes::unit_square(),
                };
                let k = (1 + rng.below(2)) as f64;
                let rot = rng.below(4) as f64 * std::f64::consts::FRAC_PI_2;
                let c = P2::new(snap(rng.range(8.0, 12.0)), snap(rng.range(8.0, 12.0)));
                s.iter()
                    .map(|&p| {
                        let v = (p * k).rotated_cw(rot);
                        P2::new(snap(v.x), snap(v.y)) + c
                    })
                    .collect()
            }
            _ => {
                // Integer triangle / quadrilateral with vertices on the lattice.
                let m = 3 + (case % 2);
                let pts: Vec<P2> = (0..m)
                    .map(|_| P2::new(snap(rng.range(3.0, 17.0)), snap(rng.range(3.0, 17.0))))
                    .collect();
                let c = pts.iter().fold(P2::default(), |a, &p| a + p) * (1.0 / m as f64);
                let mut pts = pts;
                pts.sort_by(|a, b| (a.y - c.y).atan2(a.x - c.x).total_cmp(&(b.y - c.y).atan2(b.x - c.x)));
                pts
            }
        };
        if utak_tabletop::geom::simple_polygon_fault(&poly).is_some() {
            continue;
        }
        let got = impl_squares(&poly, 20, 20);
        // Aligned vertices: the TOL-free rule of the spec gives the same squares.
        let exact = oracle_squares(&poly, 20, 20, 0.0);
        assert_eq!(got, exact, "case {case}: aligned polygon {poly:?}");
    }
}

/// Thousands of random polygons in general position, convex and concave, rotated, of all
/// sizes (slivers included): the scanline equals the per-square clipping oracle.
#[test]
fn random_polygons_match_clipping_oracle() {
    let mut rng = Rng::new(12);
    let n = 20000 * deep();
    for case in 0..n {
        let shape = { let sz = rng.range(0.2, 6.0); random_shape(&mut rng, sz) };
        let c = P2::new(rng.range(6.0, 18.0), rng.range(6.0, 18.0));
        let poly = place(&shape, rng.range(0.0, std::f64::consts::TAU), c);
        check_one(&poly, 24, 24, &format!("case {case}"));
    }
}

/// Polygons reaching past the TABLE's edge: squares off the TABLE are never visited.
#[test]
fn polygons_over_the_table_edge_are_clipped_to_the_table() {
    let mut rng = Rng::new(13);
    for case in 0..500 * deep() {
        let shape = { let sz = rng.range(1.0, 5.0); random_shape(&mut rng, sz) };
        let c = P2::new(rng.range(-1.0, 9.0), rng.range(-1.0, 9.0));
        let poly = place(&shape, rng.range(0.0, 6.3), c);
        check_one(&poly, 8, 8, &format!("edge case {case}"));
    }
}

/// The TABLE built for random worlds (room or concave verge, random objects) equals the
/// oracle's table square by square: verge squares, each object's squares, and Utak's mark.
#[test]
fn tabletop_table_matches_oracle_in_random_worlds() {
    let mut rng = Rng::new(14);
    for case in 0..1000 * deep() {
        let (w, h) = (16 + rng.below(10), 16 + rng.below(10));
        let (verge, objects) = { let n = 2 + rng.below(6); random_world(&mut rng, w, h, n) };
        let p = free_point(&mut rng, &verge, &objects, w, h);
        let t = build(verge, objects, w, h, p, Config::default());
        let tab = oracle_table(&t);
        let mut buf = vec![0u8; w * h];
        t.fill_table(&mut buf);
        let ui = p.x.floor() as usize + w * p.y.floor() as usize;
        for s in 0..w * h {
            let want = match tab[s] {
                None => panic!("case {case}: the oracle finds square {s} claimed twice"),
                Some(_) if s == ui => b'*',
                Some(0) => b'.',
                Some(1) => b'B',
                Some(k) => t.bodies()[k - 2].colour,
            };
            assert_eq!(buf[s] as char, want as char, "case {case}: square ({}, {})", s % w, s / w);
        }
        for (k, b) in t.bodies().iter().enumerate() {
            let got: BTreeSet<_> = b.squares(w).into_iter().collect();
            let mut want = oracle_squares(b.current(), w, h, TOL);
            if !b.movable {
                // A fixed object's squares on the verge show as verge (SPEC §2).
                let v = oracle_verge(t.verge(), w, h);
                want.retain(|s| !v.contains(s));
            }
            assert_eq!(got, want, "case {case}: object {k} squares");
        }
        t.check_invariants().unwrap_or_else(|e| panic!("case {case}: {e}"));
    }
}

/// A random point in the open interior of a square the oracle finds free.
pub(crate) fn free_point(rng: &mut Rng, verge: &[P2], objects: &[ObjectSpec], w: usize, h: usize) -> P2 {
    let mut occ = oracle_verge(verge, w, h);
    for o in objects {
        occ.extend(oracle_squares(&o.polygon, w, h, TOL));
    }
    loop {
        let (i, j) = (rng.below(w), rng.below(h));
        if !occ.contains(&(i, j)) {
            return P2::new(i as f64 + rng.range(0.05, 0.95), j as f64 + rng.range(0.05, 0.95));
        }
    }
}

/// A sliver whose tip pokes 2.6e-7 (more than TOL) into the square above claims it, though
/// the area it covers there is only about 1e-14. (Found by a deep run of the random test,
/// where the oracle's first, area-only criterion missed it.)
#[test]
fn sliver_tip_poking_past_tol_claims_the_square() {
    let tri = vec![
        P2::new(11.21716454035366, 14.28699085913687),
        P2::new(10.854373145554646, 15.00000025869608),
        P2::new(10.845460528060157, 14.995465366261092),
    ];
    let want = BTreeSet::from([(10, 14), (10, 15), (11, 14)]);
    assert_eq!(impl_squares(&tri, 24, 24), want);
    assert_eq!(oracle_squares(&tri, 24, 24, TOL), want);
    // The same tip 1e-10 past the line (less than TOL) claims nothing there.
    let mut low = tri.clone();
    low[1].y = 15.0 + 1e-10;
    assert!(!impl_squares(&low, 24, 24).contains(&(10, 15)));
}

/// World validation against the oracle: two random objects close together are refused,
/// naming the second and its polygon, exactly when the oracle finds a shared square (or the
/// movable one on the verge); otherwise the world loads.
#[test]
fn shared_squares_are_refused_exactly_when_the_oracle_finds_them() {
    let mut rng = Rng::new(15);
    let (w, h) = (16usize, 16usize);
    let verge = room(w, h);
    let vsq = oracle_verge(&verge, w, h);
    let (mut refused, mut loaded) = (0, 0);
    for case in 0..3000 * deep() {
        let a = {
            let s = rng.range(0.5, 3.0);
            let sh = random_shape(&mut rng, s);
            place(&sh, rng.range(0.0, 6.3), P2::new(rng.range(4.0, 12.0), rng.range(4.0, 12.0)))
        };
        let b = {
            let s = rng.range(0.5, 3.0);
            let sh = random_shape(&mut rng, s);
            let c = a[0] + P2::new(rng.range(-4.0, 4.0), rng.range(-4.0, 4.0));
            place(&sh, rng.range(0.0, 6.3), c)
        };
        if [&a, &b].iter().any(|p| p.iter().any(|q| q.x < 0.0 || q.y < 0.0 || q.x > w as f64 || q.y > h as f64)) {
            continue;
        }
        let (sa, sb) = (oracle_squares(&a, w, h, TOL), oracle_squares(&b, w, h, TOL));
        let a_bad = sa.iter().any(|s| vsq.contains(s)) || sa.is_empty();
        if a_bad {
            continue;
        }
        let b_bad = sb.iter().any(|s| sa.contains(s) || vsq.contains(s)) || sb.is_empty();
        let objects = vec![
            ObjectSpec { name: "first".into(), colour: 'A', movable: true, polygon: a },
            ObjectSpec { name: "second".into(), colour: 'C', movable: true, polygon: b },
        ];
        // Utak in a corner square left free by both.
        let utak = (1..w - 1)
            .flat_map(|i| (1..h - 1).map(move |j| (i, j)))
            .find(|s| !sa.contains(s) && !sb.contains(s) && !near(s, &sa) && !near(s, &sb))
            .map(|(i, j)| P2::new(i as f64 + 0.5, j as f64 + 0.5))
            .unwrap();
        let spec = WorldSpec { width: w, height: h, verge: verge.clone(), objects, utak, heading: 0.0 };
        match Tabletop::new(&spec, Config::default()) {
            Ok(_) => {
                assert!(!b_bad, "case {case}: loaded, but the oracle finds the second object sharing a square: {spec:?}");
                loaded += 1;
            }
            Err(e) => {
                assert!(b_bad, "case {case}: refused ({e}), but the oracle finds no shared square");
                assert_eq!((e.object.as_deref(), e.field.as_str()), (Some("second"), "polygon"), "case {case}: {e}");
                refused += 1;
            }
        }
    }
    assert!(refused > 300 && loaded > 300, "refused {refused}, loaded {loaded}");
}

fn near(s: &(usize, usize), set: &BTreeSet<(usize, usize)>) -> bool {
    (-1i64..=1).any(|di| (-1i64..=1).any(|dj| set.contains(&((s.0 as i64 + di) as usize, (s.1 as i64 + dj) as usize))))
}
