//! Seeded synthetic worlds for benchmarks and stress tests: a large TABLE strewn with
//! non-overlapping rectangles and L-shapes.

use crate::geom::P2;
use crate::world::{ObjectSpec, WorldSpec};

/// A small deterministic generator (SplitMix64), so scenes are identical everywhere.
#[derive(Clone, Debug)]
pub struct SplitMix(pub u64);

impl SplitMix {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// Uniform in `[a, b)`.
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
}

/// A `size x size` room with `count` objects (every fourth an L, the rest rectangles; every
/// other one movable) placed without sharing squares, and Utak on a free square in the
/// middle with a movable L (the first object, "held") adjacent to his east, ready to grasp.
/// The middle is the integer `size / 2` (so an odd size puts him in the centre of square
/// `(size / 2, size / 2)`, as an even one does, not on a corner of the L); every `size` of at
/// least 10 gives a valid world (the L needs that room between Utak and the verge).
///
/// # Panics
///
/// When `size < 10`.
///
/// ```
/// let w = utak_tabletop::scenes::cluttered(256, 30, 7);
/// let mut t = utak_tabletop::Tabletop::new(&w, Default::default()).unwrap();
/// assert_eq!(t.bodies().len(), 30);
/// assert_eq!(t.hold(utak_tabletop::Grasp::Any).unwrap().response, utak_tabletop::Response::Ok);
/// ```
pub fn cluttered(size: usize, count: usize, seed: u64) -> WorldSpec {
    assert!(size >= 10, "scenes::cluttered: size {size} leaves no room for the L (at least 10)");
    let mut rng = SplitMix(seed);
    // Integer division: even sizes as ever, odd ones on a square's centre as well.
    let mid = (size / 2) as f64;
    let mut w = WorldSpec::room(size, size, P2::new(mid + 0.5, mid + 0.5));
    let mut taken: Vec<[f64; 4]> = vec![];
    let (cx, cy) = (mid, mid);
    taken.push([cx - 6.0, cy - 6.0, cx + 7.0, cy + 7.0]);
    let l = [(1.0, 0.0), (4.0, 0.0), (4.0, 1.0), (2.0, 1.0), (2.0, 3.0), (1.0, 3.0)];
    w.objects.push(ObjectSpec {
        name: "held".into(),
        colour: 'H',
        movable: true,
        polygon: l.iter().map(|&(x, y)| P2::new(cx + x, cy + y)).collect(),
    });
    let mut k = 0;
    while w.objects.len() < count && k < count * 200 {
        k += 1;
        let (bw, bh) = (rng.range(1.5, 9.0), rng.range(1.5, 9.0));
        let x0 = rng.range(3.0, size as f64 - 3.0 - bw);
        let y0 = rng.range(3.0, size as f64 - 3.0 - bh);
        let b = [x0 - 2.0, y0 - 2.0, x0 + bw + 2.0, y0 + bh + 2.0];
        if taken.iter().any(|t| b[0] < t[2] && t[0] < b[2] && b[1] < t[3] && t[1] < b[3]) {
            continue;
        }
        taken.push(b);
        let n = w.objects.len();
        let polygon = if n % 4 == 3 && bw > 3.0 && bh > 3.0 {
            let (aw, ah) = (bw * 0.4, bh * 0.4);
            vec![P2::new(x0, y0), P2::new(x0 + bw, y0), P2::new(x0 + bw, y0 + ah), P2::new(x0 + aw, y0 + ah),
                 P2::new(x0 + aw, y0 + bh), P2::new(x0, y0 + bh)]
        } else {
            vec![P2::new(x0, y0), P2::new(x0 + bw, y0), P2::new(x0 + bw, y0 + bh), P2::new(x0, y0 + bh)]
        };
        let colour = [b'A', b'C', b'D', b'E', b'F', b'G'][n % 6] as char;
        w.objects.push(ObjectSpec { name: format!("ob{n}"), colour, movable: n % 2 == 0, polygon });
    }
    w
}
