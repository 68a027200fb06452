//! The network of cells: the input image, padded with a ring of obstacle cells.
//!
//! Cells outside the image count as obstacle (they belong to the pseudo-object
//! [`OUTSIDE`]). The padding is two cells wide so that every link of the 16-connected
//! network stays inside the array, and so that no contact point ever lies on the outer ring
//! (a cell of the outer ring is always farther than the inner-ring cell beside it); this
//! makes index arithmetic safe for the neighbourly test.

/// The object label of cells outside the image.
pub const OUTSIDE: i32 = -1;
/// Width of the obstacle ring around the image.
pub const PAD: usize = 2;

/// The network and its metric (V.2.2, research problem 3(a)).
///
/// ```
/// use utak_skeleton::grid::Connectivity;
/// assert_eq!(Connectivity::parse("16"), Some(Connectivity::C16));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Connectivity {
    /// The thesis's 8-connected network: links of length 1 and sqrt2.
    C8,
    /// The 16-connected network: links of length 1, sqrt2 and sqrt5.
    C16,
    /// Exact Euclidean distance between cell centres.
    Euclidean,
}

impl Connectivity {
    /// Parse `"8"`, `"16"` or `"euclidean"`.
    ///
    /// ```
    /// use utak_skeleton::grid::Connectivity;
    /// assert_eq!(Connectivity::parse("euclidean"), Some(Connectivity::Euclidean));
    /// assert_eq!(Connectivity::parse("4"), None);
    /// ```
    pub fn parse(s: &str) -> Option<Connectivity> {
        match s {
            "8" => Some(Connectivity::C8),
            "16" => Some(Connectivity::C16),
            "euclidean" => Some(Connectivity::Euclidean),
            _ => None,
        }
    }
}

/// A link of the network: offset `(dx, dy)` and its length's coefficients `(a, b, c)`.
pub type Link = (i32, i32, [i32; 3]);

/// UPPER links of the 8-connected network (figure V.6): those towards cells already visited
/// in a forward raster scan.
pub const UPPER8: [Link; 4] =
    [(-1, 0, [1, 0, 0]), (-1, -1, [0, 1, 0]), (0, -1, [1, 0, 0]), (1, -1, [0, 1, 0])];
/// LOWER links of the 8-connected network.
pub const LOWER8: [Link; 4] =
    [(1, 0, [1, 0, 0]), (1, 1, [0, 1, 0]), (0, 1, [1, 0, 0]), (-1, 1, [0, 1, 0])];
/// The extra UPPER links (knight moves) of the 16-connected network.
pub const UPPER16X: [Link; 4] =
    [(-2, -1, [0, 0, 1]), (-1, -2, [0, 0, 1]), (1, -2, [0, 0, 1]), (2, -1, [0, 0, 1])];
/// The extra LOWER links (knight moves) of the 16-connected network.
pub const LOWER16X: [Link; 4] =
    [(2, 1, [0, 0, 1]), (1, 2, [0, 0, 1]), (-1, 2, [0, 0, 1]), (-2, 1, [0, 0, 1])];

/// The padded image: labels of every cell (0 free, `k > 0` object `k`, [`OUTSIDE`] on the
/// ring), stored row after row.
///
/// ```
/// use utak_skeleton::grid::Grid;
/// let g = Grid::from_labels(&[0, 3, 0, 0], 2, 2).unwrap();
/// assert_eq!(g.label(1, 0), 3);
/// assert_eq!(g.label(-1, 0), utak_skeleton::grid::OUTSIDE);
/// ```
#[derive(Clone, Debug)]
pub struct Grid {
    /// Image width (columns).
    pub w: usize,
    /// Image height (rows).
    pub h: usize,
    /// Padded width.
    pub pw: usize,
    /// Padded height.
    pub ph: usize,
    /// Padded labels.
    pub labels: Vec<i32>,
}

/// Set the [`PAD`]-wide ring of a padded `pw x ph` array to `x`.
pub(crate) fn fill_ring<T: Copy>(v: &mut [T], pw: usize, ph: usize, x: T) {
    v[..PAD * pw].fill(x);
    v[(ph - PAD) * pw..].fill(x);
    for j in PAD..ph - PAD {
        v[j * pw..j * pw + PAD].fill(x);
        v[(j + 1) * pw - PAD..(j + 1) * pw].fill(x);
    }
}

/// Set each element of the ring of a padded `pw x ph` array to `f` of its index.
pub(crate) fn ring_with<T>(v: &mut [T], pw: usize, ph: usize, f: impl Fn(usize) -> T) {
    let rows = (0..PAD * pw).chain((ph - PAD) * pw..ph * pw);
    let sides = (PAD..ph - PAD).flat_map(|j| (j * pw..j * pw + PAD).chain((j + 1) * pw - PAD..(j + 1) * pw));
    for p in rows.chain(sides) {
        v[p] = f(p);
    }
}

impl Drop for Grid {
    fn drop(&mut self) {
        crate::pool::give(std::mem::take(&mut self.labels));
    }
}

impl Grid {
    /// Build from `w*h` labels in row order (`labels[j*w + i]` is cell `(i, j)`).
    /// Negative labels are refused (they are reserved for the outside).
    ///
    /// ```
    /// use utak_skeleton::grid::Grid;
    /// assert!(Grid::from_labels(&[0, -2], 2, 1).is_err());
    /// ```
    pub fn from_labels(labels: &[i32], w: usize, h: usize) -> Result<Grid, String> {
        if labels.len() != w * h {
            return Err(format!("labels has {} cells, expected {}x{}", labels.len(), w, h));
        }
        Grid::from_fn(w, h, |k| labels[k])
    }

    /// Build from the label `f(k)` of each cell `k = j*w + i`, as [`Grid::from_labels`] does
    /// from an array (for a caller whose labels are not one yet: no array in between).
    ///
    /// ```
    /// use utak_skeleton::grid::Grid;
    /// let g = Grid::from_fn(3, 2, |k| (k == 4) as i32).unwrap();
    /// assert_eq!(g.label(1, 1), 1);
    /// assert!(Grid::from_fn(2, 2, |k| -(k as i32)).is_err());
    /// ```
    pub fn from_fn(w: usize, h: usize, f: impl Fn(usize) -> i32) -> Result<Grid, String> {
        if w >= (1 << 20) || h >= (1 << 20) || (w + 2 * PAD) * (h + 2 * PAD) >= (1 << 30) {
            return Err(format!("image {w}x{h} is too large"));
        }
        let pw = w + 2 * PAD;
        let ph = h + 2 * PAD;
        let mut padded = crate::pool::take_stale(pw * ph);
        // The ring row by row with the image, not in a pass of its own: a fresh array's pages
        // are then first touched in order (`crate::prefault` maps them ahead from the start).
        padded[..PAD * pw].fill(OUTSIDE);
        let mut least = 0;
        for j in 0..h {
            let row = &mut padded[(j + PAD) * pw..][..pw];
            row[..PAD].fill(OUTSIDE);
            row[PAD + w..].fill(OUTSIDE);
            for (i, x) in row[PAD..PAD + w].iter_mut().enumerate() {
                *x = f(j * w + i);
                least = least.min(*x);
            }
        }
        padded[(ph - PAD) * pw..].fill(OUTSIDE);
        if least < 0 {
            crate::pool::give(padded);
            return Err(format!("labels must be >= 0 (0 = free), found {least}"));
        }
        Ok(Grid { w, h, pw, ph, labels: padded })
    }

    /// Build from a free-space mask (`true` = free); obstacle cells get object 1.
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_free(&[true, false], 2, 1).unwrap();
    /// assert_eq!(g.label(1, 0), 1);
    /// ```
    pub fn from_free(free: &[bool], w: usize, h: usize) -> Result<Grid, String> {
        let labels: Vec<i32> = free.iter().map(|&f| if f { 0 } else { 1 }).collect();
        Grid::from_labels(&labels, w, h)
    }

    /// Padded index of image cell `(i, j)` (which may lie on the ring).
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_labels(&[0; 6], 3, 2).unwrap();
    /// assert_eq!(g.index(0, 0), 2 * g.pw + 2);
    /// ```
    #[inline]
    pub fn index(&self, i: i64, j: i64) -> usize {
        ((j + PAD as i64) as usize) * self.pw + (i + PAD as i64) as usize
    }

    /// Image coordinates `(i, j)` of a padded index.
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_labels(&[0; 6], 3, 2).unwrap();
    /// assert_eq!(g.coords(g.index(2, 1)), (2, 1));
    /// ```
    #[inline]
    pub fn coords(&self, p: usize) -> (i64, i64) {
        ((p % self.pw) as i64 - PAD as i64, (p / self.pw) as i64 - PAD as i64)
    }

    /// Label of image cell `(i, j)`; [`OUTSIDE`] off the image (within the ring).
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_labels(&[5], 1, 1).unwrap();
    /// assert_eq!(g.label(0, 0), 5);
    /// ```
    pub fn label(&self, i: i64, j: i64) -> i32 {
        self.labels[self.index(i, j)]
    }

    /// Whether padded index `p` is a free cell.
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_labels(&[0], 1, 1).unwrap();
    /// assert!(g.is_free(g.index(0, 0)));
    /// ```
    #[inline]
    pub fn is_free(&self, p: usize) -> bool {
        self.labels[p] == 0
    }

    /// Padded indices of the image cells, in forward raster order.
    ///
    /// ```
    /// let g = utak_skeleton::grid::Grid::from_labels(&[0; 4], 2, 2).unwrap();
    /// assert_eq!(g.interior().count(), 4);
    /// ```
    pub fn interior(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.h).flat_map(move |j| {
            let row = (j + PAD) * self.pw + PAD;
            row..row + self.w
        })
    }
}
