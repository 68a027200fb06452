//! The squares of Utak's frame that the world model has an opinion on: a rectangle of
//! per-square records that grows as he sees more.
//!
//! Coordinates are square offsets `(i, j)` from the square Utak started in (east, north).

/// What is known of a square for certain (from a 1x1 field, touch, or counting).
pub const UNKNOWN: u8 = 0;
/// Known free.
pub const FREE: u8 = 1;
/// Known occupied (object or verge).
pub const FULL: u8 = 2;

/// Per-square records over a growable rectangle `[i0, i0 + w) x [j0, j0 + h)`.
///
/// ```
/// use utak_ppa::cells::Cells;
/// let mut c = Cells::new();
/// c.ensure(-5, -5, 5, 5);
/// let k = c.index(3, -2).unwrap();
/// c.seen[k] = true;
/// assert!(c.index(100, 0).is_none());
/// ```
#[derive(Clone, Debug, Default)]
pub struct Cells {
    /// Column of the first square.
    pub i0: i32,
    /// Row of the first square.
    pub j0: i32,
    /// Width in squares.
    pub w: usize,
    /// Height in squares.
    pub h: usize,
    /// [`UNKNOWN`], [`FREE`] or [`FULL`].
    pub known: Vec<u8>,
    /// Whether any field has covered the square.
    pub seen: Vec<bool>,
    /// The model's belief (occupied?) where seen.
    pub belief: Vec<bool>,
    /// The best evidence so far: `(graylevel, field side)` of the smallest field that covered
    /// the square (the latest among equals); `(0, 0)` when none.
    pub evidence: Vec<(u8, u8)>,
    /// Ids of the live constraints (retinal fields) that cover the square.
    pub cons: Vec<Vec<u32>>,
}

impl Cells {
    /// An empty frame.
    pub fn new() -> Self {
        Self::default()
    }

    /// Index of square `(i, j)`, if inside.
    #[inline]
    pub fn index(&self, i: i32, j: i32) -> Option<usize> {
        let (a, b) = (i - self.i0, j - self.j0);
        if a < 0 || b < 0 || a as usize >= self.w || b as usize >= self.h {
            None
        } else {
            Some(b as usize * self.w + a as usize)
        }
    }

    /// The square at index `k`.
    #[inline]
    pub fn square(&self, k: usize) -> (i32, i32) {
        (self.i0 + (k % self.w) as i32, self.j0 + (k / self.w) as i32)
    }

    /// Grow (never shrink) so that `[i_lo, i_hi) x [j_lo, j_hi)` is inside, with a margin so
    /// that a walk does not regrow on every step.
    pub fn ensure(&mut self, i_lo: i32, j_lo: i32, i_hi: i32, j_hi: i32) {
        let inside = self.w > 0
            && i_lo >= self.i0
            && j_lo >= self.j0
            && i_hi <= self.i0 + self.w as i32
            && j_hi <= self.j0 + self.h as i32;
        if inside {
            return;
        }
        const MARGIN: i32 = 16;
        let (ni0, nj0, ni1, nj1) = if self.w == 0 {
            (i_lo - MARGIN, j_lo - MARGIN, i_hi + MARGIN, j_hi + MARGIN)
        } else {
            (
                if i_lo < self.i0 {
                    i_lo - MARGIN
                } else {
                    self.i0
                },
                if j_lo < self.j0 {
                    j_lo - MARGIN
                } else {
                    self.j0
                },
                if i_hi > self.i0 + self.w as i32 {
                    i_hi + MARGIN
                } else {
                    self.i0 + self.w as i32
                },
                if j_hi > self.j0 + self.h as i32 {
                    j_hi + MARGIN
                } else {
                    self.j0 + self.h as i32
                },
            )
        };
        let (nw, nh) = ((ni1 - ni0) as usize, (nj1 - nj0) as usize);
        let mut next = Cells {
            i0: ni0,
            j0: nj0,
            w: nw,
            h: nh,
            known: vec![UNKNOWN; nw * nh],
            seen: vec![false; nw * nh],
            belief: vec![false; nw * nh],
            evidence: vec![(0, 0); nw * nh],
            cons: vec![Vec::new(); nw * nh],
        };
        for k in 0..self.w * self.h {
            let (i, j) = self.square(k);
            let m = next.index(i, j).expect("the new frame contains the old");
            next.known[m] = self.known[k];
            next.seen[m] = self.seen[k];
            next.belief[m] = self.belief[k];
            next.evidence[m] = self.evidence[k];
            next.cons[m] = std::mem::take(&mut self.cons[k]);
        }
        *self = next;
    }

    /// The rectangle `(i0, j0, i1, j1)` (half-open) of the squares seen so far, if any.
    pub fn seen_rect(&self) -> Option<(i32, i32, i32, i32)> {
        let mut r: Option<(i32, i32, i32, i32)> = None;
        for (k, &s) in self.seen.iter().enumerate() {
            if s {
                let (i, j) = self.square(k);
                r = Some(match r {
                    None => (i, j, i + 1, j + 1),
                    Some((a, b, c, d)) => (a.min(i), b.min(j), c.max(i + 1), d.max(j + 1)),
                });
            }
        }
        r
    }
}
