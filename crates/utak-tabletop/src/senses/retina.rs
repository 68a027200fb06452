//! The retina (III.2.2, figure I.3): 160 retinal fields over a 32x32 window of TABLE squares.
//!
//! The camera sits on a stalk above Utak, looks straight down and keeps its bearing, so the
//! window is aligned with the TABLE and centred on Utak's square: that square is the
//! south-west one of the four central fovea squares, i.e. the window spans offsets
//! `-15..=16` from it in both axes (SPEC §3).
//!
//! - fovea: 8x8 fields of one square (offsets `-3..=4`);
//! - intermediate ring: 48 fields of 2x2 squares filling the 16x16 around the fovea;
//! - peripheral ring: 48 fields of 4x4 squares filling the 32x32 around that.
//!
//! A field with `k` occupied squares out of `n` registers the graylevel
//! `min(7, floor(8 k / n))`. Occupied means verge or object; squares off the TABLE count as
//! verge, and Utak's own square counts as occupied (the central 7 of figure I.3(b)).
//!
//! Fields are numbered ring by ring (fovea 0..64, intermediate 64..112, periphery 112..160),
//! and within a ring row by row from the south-west, west to east, south to north.
//!
//! The impression is computed from 32 row bitmasks of the window (bit `i` of row `j` set when
//! the square at offset `(i - 15, j - 15)` is occupied), so each field is a few popcounts.

use crate::tabletop::{Tabletop, EMPTY, VERGE};

/// Number of retinal fields.
pub const FIELDS: usize = 160;
/// Side of the retinal window in squares.
pub const WINDOW: usize = 32;
/// Index, in the window, of Utak's square along each axis (offset 0 is window index 15).
pub const CENTRE: usize = 15;

/// Which of the three zones a retinal field belongs to.
///
/// ```
/// use utak_tabletop::senses::retina::{Ring, RETINAL_FIELDS};
/// assert_eq!(RETINAL_FIELDS[0].ring(), Ring::Fovea);
/// assert_eq!(RETINAL_FIELDS[159].ring(), Ring::Periphery);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Ring {
    /// 64 fields of 1x1 squares.
    Fovea,
    /// 48 fields of 2x2 squares.
    Intermediate,
    /// 48 fields of 4x4 squares.
    Periphery,
}

/// One retinal field: the offset of its south-west square from Utak's square, and its side.
///
/// ```
/// use utak_tabletop::senses::retina::RETINAL_FIELDS;
/// let f = RETINAL_FIELDS[0];
/// assert_eq!((f.dx, f.dy, f.size), (-3, -3, 1));   // the fovea's south-west corner
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Field {
    /// Column offset (east positive) of the field's south-west square from Utak's square.
    pub dx: i32,
    /// Row offset (north positive) of the field's south-west square from Utak's square.
    pub dy: i32,
    /// Side in squares: 1, 2 or 4.
    pub size: u32,
}

impl Field {
    /// The field's zone, from its size.
    ///
    /// ```
    /// use utak_tabletop::senses::retina::{Field, Ring};
    /// assert_eq!(Field { dx: -7, dy: -7, size: 2 }.ring(), Ring::Intermediate);
    /// ```
    pub fn ring(&self) -> Ring {
        match self.size {
            1 => Ring::Fovea,
            2 => Ring::Intermediate,
            _ => Ring::Periphery,
        }
    }

    /// Whether the square at offset `(dx, dy)` from Utak's square lies in this field.
    ///
    /// ```
    /// use utak_tabletop::senses::retina::RETINAL_FIELDS;
    /// assert!(RETINAL_FIELDS.iter().filter(|f| f.contains(0, 0)).count() == 1);
    /// ```
    pub fn contains(&self, dx: i32, dy: i32) -> bool {
        let s = self.size as i32;
        dx >= self.dx && dx < self.dx + s && dy >= self.dy && dy < self.dy + s
    }
}

/// Fields of one ring of side `size`, with the ring's outer square of `cells` fields a side
/// and a hole of the inner `cells / 2` fields in the middle (none for the fovea).
const fn ring_fields<const N: usize>(size: i32, cells: i32, hollow: bool) -> [Field; N] {
    let mut out = [Field { dx: 0, dy: 0, size: 0 }; N];
    // Offset of the ring's south-west square: the window is centred so that offset 0 is the
    // south-west one of the central four squares.
    let origin = 1 - (cells * size) / 2;
    let (lo, hi) = (cells / 4, cells - cells / 4);
    let mut k = 0;
    let mut b = 0;
    while b < cells {
        let mut a = 0;
        while a < cells {
            if !(hollow && a >= lo && a < hi && b >= lo && b < hi) {
                out[k] = Field {
                    dx: origin + a * size,
                    dy: origin + b * size,
                    size: size as u32,
                };
                k += 1;
            }
            a += 1;
        }
        b += 1;
    }
    out
}

const fn all_fields() -> [Field; FIELDS] {
    let fovea: [Field; 64] = ring_fields(1, 8, false);
    let inter: [Field; 48] = ring_fields(2, 8, true);
    let peri: [Field; 48] = ring_fields(4, 8, true);
    let mut out = [Field { dx: 0, dy: 0, size: 0 }; FIELDS];
    let mut k = 0;
    while k < 64 {
        out[k] = fovea[k];
        k += 1;
    }
    while k < 112 {
        out[k] = inter[k - 64];
        k += 1;
    }
    while k < FIELDS {
        out[k] = peri[k - 112];
        k += 1;
    }
    out
}

/// The 160 retinal fields, in impression order (fovea, intermediate, periphery; each row by
/// row from the south-west).
///
/// ```
/// use utak_tabletop::senses::retina::{RETINAL_FIELDS, FIELDS};
/// let area: u32 = RETINAL_FIELDS.iter().map(|f| f.size * f.size).sum();
/// assert_eq!(area, 32 * 32);
/// assert_eq!(RETINAL_FIELDS[FIELDS - 1], utak_tabletop::senses::retina::Field { dx: 13, dy: 13, size: 4 });
/// ```
pub static RETINAL_FIELDS: [Field; FIELDS] = all_fields();

/// The graylevel of a field with `k` occupied squares out of `n`: `min(7, floor(8 k / n))`.
///
/// ```
/// use utak_tabletop::senses::retina::graylevel;
/// assert_eq!(graylevel(1, 1), 7);
/// assert_eq!(graylevel(1, 16), 0);   // a peripheral 0 may hide one occupied square
/// assert_eq!(graylevel(15, 16), 7);  // and a 7 may hide a free one
/// ```
#[inline]
pub fn graylevel(k: u32, n: u32) -> u8 {
    (8 * k / n).min(7) as u8
}

/// A retinal impression: the 160 graylevels (0-7), one per field of [`RETINAL_FIELDS`].
///
/// ```
/// use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop};
/// let t = Tabletop::new(&WorldSpec::room(40, 40, P2::new(20.5, 20.5)), Config::default()).unwrap();
/// let r = t.retina();
/// assert_eq!(r.levels[27], 7);               // Utak's own fovea square (offset 0, 0)
/// assert_eq!(r.levels.iter().filter(|&&g| g > 0).count(), 1);   // the room is empty around
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RetinalImpression {
    /// Graylevel of each field, in [`RETINAL_FIELDS`] order.
    pub levels: [u8; FIELDS],
}

/// The 32 row bitmasks of a retinal window: bit `i` of `rows[j]` is set when the square at
/// offset `(i - 15, j - 15)` from the centre is occupied.
pub type Window = [u32; WINDOW];

impl RetinalImpression {
    /// The impression of a window given as occupancy row bitmasks (see [`Window`]). The
    /// centre square is taken as given: set bit 15 of `rows[15]` to see Utak there.
    ///
    /// ```
    /// use utak_tabletop::senses::retina::RetinalImpression;
    /// let mut rows = [0u32; 32];
    /// rows[0] = 0xF;                         // the south-west peripheral field's bottom row
    /// let r = RetinalImpression::from_window(&rows);
    /// assert_eq!(r.levels[112], 2);           // 4 of 16 squares: floor(32 / 16)
    /// ```
    pub fn from_window(rows: &Window) -> RetinalImpression {
        // Each ring is read straight off its own lattice, in RETINAL_FIELDS order (rows from
        // the south, west to east; the inner quarter of the two outer rings is a hole). The
        // graylevel min(7, 8k/n) is a shift for n = 1, 4, 16.
        let hole = |a: usize, b: usize| (2..6).contains(&a) && (2..6).contains(&b);
        let mut levels = [0u8; FIELDS];
        let mut k = 0;
        for row in &rows[12..20] {
            let bits = row >> 12;
            for a in 0..8 {
                levels[k] = (((bits >> a) & 1) * 7) as u8;
                k += 1;
            }
        }
        // Counts by SWAR: per-lane popcounts of each row, split into even and odd lanes so
        // that sums over the field's rows cannot overflow a lane.
        for b in 0..8 {
            let pairs = |r: u32| {
                let r = r >> 8;
                let n = r - ((r >> 1) & 0x5555_5555);
                (n & 0x3333_3333, (n >> 2) & 0x3333_3333)
            };
            let ((e0, o0), (e1, o1)) = (pairs(rows[8 + 2 * b]), pairs(rows[9 + 2 * b]));
            let (e, o) = (e0 + e1, o0 + o1);
            for a in 0..8 {
                if !hole(a, b) {
                    let c = ((if a % 2 == 0 { e } else { o }) >> (4 * (a / 2))) & 15;
                    levels[k] = (2 * c).min(7) as u8;
                    k += 1;
                }
            }
        }
        for b in 0..8 {
            let nibbles = |r: u32| {
                let n = r - ((r >> 1) & 0x5555_5555);
                let n = (n & 0x3333_3333) + ((n >> 2) & 0x3333_3333);
                (n & 0x0F0F_0F0F, (n >> 4) & 0x0F0F_0F0F)
            };
            let (mut e, mut o) = (0u32, 0u32);
            for &r in &rows[4 * b..4 * b + 4] {
                let (re, ro) = nibbles(r);
                e += re;
                o += ro;
            }
            for a in 0..8 {
                if !hole(a, b) {
                    let c = ((if a % 2 == 0 { e } else { o }) >> (8 * (a / 2))) & 255;
                    levels[k] = (c / 2).min(7) as u8;
                    k += 1;
                }
            }
        }
        RetinalImpression { levels }
    }

    /// The graylevel seen on each square of the window: `grid[j][i]` for the square at offset
    /// `(i - 15, j - 15)` from Utak's square (row 0 is the south).
    ///
    /// ```
    /// use utak_tabletop::senses::retina::RetinalImpression;
    /// let r = RetinalImpression { levels: [3; 160] };
    /// assert!(r.grid().iter().all(|row| row.iter().all(|&g| g == 3)));
    /// ```
    pub fn grid(&self) -> [[u8; WINDOW]; WINDOW] {
        let mut grid = [[0u8; WINDOW]; WINDOW];
        for (&g, f) in self.levels.iter().zip(RETINAL_FIELDS.iter()) {
            let (i0, j0) = ((f.dx + CENTRE as i32) as usize, (f.dy + CENTRE as i32) as usize);
            for row in &mut grid[j0..j0 + f.size as usize] {
                row[i0..i0 + f.size as usize].fill(g);
            }
        }
        grid
    }

    /// The graylevels of one ring.
    ///
    /// ```
    /// use utak_tabletop::senses::retina::{RetinalImpression, Ring};
    /// assert_eq!(RetinalImpression { levels: [0; 160] }.ring(Ring::Intermediate).len(), 48);
    /// ```
    pub fn ring(&self, ring: Ring) -> &[u8] {
        match ring {
            Ring::Fovea => &self.levels[..64],
            Ring::Intermediate => &self.levels[64..112],
            Ring::Periphery => &self.levels[112..],
        }
    }
}

/// Bit `a` set when square `a` of a window row is occupied. A fixed-length loop with no
/// branches, so the compiler vectorises it.
#[inline]
fn occupied_bits(cells: &[u16; WINDOW]) -> u32 {
    cells.iter().enumerate().fold(0u32, |acc, (a, &c)| acc | ((c != EMPTY) as u32) << a)
}

impl Tabletop {
    /// The occupancy window centred on square `(ci, cj)`: bit `i` of row `j` set when square
    /// `(ci + i - 15, cj + j - 15)` is occupied (verge, object, or off the TABLE). The centre
    /// square is reported as it is on the TABLE (see [`Tabletop::retina`] for Utak's).
    ///
    /// ```
    /// use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop};
    /// let t = Tabletop::new(&WorldSpec::room(40, 40, P2::new(1.5, 1.5)), Config::default()).unwrap();
    /// let rows = t.retinal_window(1, 1);
    /// assert_eq!(rows[15] & (1 << 14), 1 << 14);   // the verge square west of (1, 1)
    /// assert_eq!(rows[0], u32::MAX);                // far off the TABLE: all verge
    /// ```
    pub fn retinal_window(&self, ci: i64, cj: i64) -> Window {
        let mut rows = [u32::MAX; WINDOW];
        let (w, h) = (self.w as i64, self.h as i64);
        let i_lo = ci - CENTRE as i64;
        // Columns of the window that fall on the TABLE.
        let a0 = (-i_lo).clamp(0, WINDOW as i64) as usize;
        let a1 = (w - i_lo).clamp(0, WINDOW as i64) as usize;
        if a0 >= a1 {
            return rows;
        }
        for (b, row) in rows.iter_mut().enumerate() {
            let j = cj - CENTRE as i64 + b as i64;
            if j < 0 || j >= h {
                continue;
            }
            let base = j as usize * self.w;
            *row = if self.w >= WINDOW {
                // Read a whole row of 32 TABLE squares that holds the window's on-TABLE part,
                // shift it into place, and set the off-TABLE columns (verge).
                let s = i_lo.clamp(0, w - WINDOW as i64);
                let cells: &[u16; WINDOW] = self.owner[base + s as usize..][..WINDOW].try_into().expect("32 squares");
                let bits = occupied_bits(cells);
                let d = i_lo - s;
                let shifted = if d >= 0 { bits >> d } else { bits << -d };
                let on = (((1u64 << (a1 - a0)) - 1) as u32) << a0;
                (shifted & on) | !on
            } else {
                // A TABLE narrower than the window: pad the row with verge.
                let start = base + (i_lo + a0 as i64) as usize;
                let mut padded = [VERGE; WINDOW];
                padded[a0..a1].copy_from_slice(&self.owner[start..start + (a1 - a0)]);
                occupied_bits(&padded)
            };
        }
        rows
    }

    /// Utak's retinal impression: the retina centred on his square, which counts as
    /// occupied (III.2.2; figure I.3(b)).
    ///
    /// ```
    /// use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop};
    /// let t = Tabletop::new(&WorldSpec::room(12, 12, P2::new(1.5, 1.5)), Config::default()).unwrap();
    /// let r = t.retina();
    /// assert_eq!(r.levels[112], 7);   // the south-west periphery lies off the TABLE: verge
    /// ```
    pub fn retina(&self) -> RetinalImpression {
        let (i, j) = self.utak_square();
        self.retina_at(i, j)
    }

    /// The retinal impression Utak would receive with his square at `(i, j)` (that square
    /// counts as occupied), the rest of the TABLE as it is now.
    ///
    /// ```
    /// use utak_tabletop::{world::WorldSpec, geom::P2, Config, Tabletop};
    /// let t = Tabletop::new(&WorldSpec::room(12, 12, P2::new(1.5, 1.5)), Config::default()).unwrap();
    /// assert_eq!(t.retina_at(1, 1), t.retina());
    /// ```
    pub fn retina_at(&self, i: i64, j: i64) -> RetinalImpression {
        let mut rows = self.retinal_window(i, j);
        rows[CENTRE] |= 1 << CENTRE;
        RetinalImpression::from_window(&rows)
    }
}
