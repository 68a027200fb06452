//! Retinal fields as the body reports them, and what a graylevel says about its field.
//!
//! A field arrives as `[dx, dy, size]`: the offset of its south-west square from Utak's
//! square and its side (SPEC §3). A field of `n = size²` squares with `k` occupied registers
//! `min(7, floor(8k/n))`; [`count_bounds`] inverts that.

/// One retinal field in Utak's frame: south-west square `(dx, dy)` from his square, side `size`.
///
/// ```
/// use utak_ppa::fields::Field;
/// let f = Field { dx: -3, dy: -3, size: 1 };
/// assert_eq!(f.squares().count(), 1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Field {
    /// Column offset of the south-west square.
    pub dx: i32,
    /// Row offset of the south-west square.
    pub dy: i32,
    /// Side in squares (1, 2 or 4 on Utak's retina; any positive side is accepted).
    pub size: u32,
}

impl Field {
    /// The field's squares as offsets from Utak's square, row by row from the south-west.
    ///
    /// ```
    /// use utak_ppa::fields::Field;
    /// let v: Vec<_> = Field { dx: 0, dy: 0, size: 2 }.squares().collect();
    /// assert_eq!(v, [(0, 0), (1, 0), (0, 1), (1, 1)]);
    /// ```
    pub fn squares(self) -> impl Iterator<Item = (i32, i32)> {
        let s = self.size as i32;
        (0..s * s).map(move |k| (self.dx + k % s, self.dy + k / s))
    }

    /// Number of squares.
    pub fn n(self) -> u32 {
        self.size * self.size
    }
}

/// The fewest and the most occupied squares a field of `n` squares can hold when it shows
/// graylevel `g`, or `None` when no count gives `g` (a fovea field never shows 3).
///
/// ```
/// use utak_ppa::fields::count_bounds;
/// assert_eq!(count_bounds(0, 16), Some((0, 1)));    // a peripheral 0 may hide one square
/// assert_eq!(count_bounds(7, 16), Some((14, 16)));  // and a 7 two free ones
/// assert_eq!(count_bounds(2, 4), Some((1, 1)));     // intermediate fields are exact
/// assert_eq!(count_bounds(3, 1), None);
/// ```
pub fn count_bounds(g: u8, n: u32) -> Option<(u32, u32)> {
    if g > 7 || n == 0 {
        return None;
    }
    let level = |k: u32| (8 * k / n).min(7);
    let lo = (0..=n).find(|&k| level(k) == g as u32)?;
    let hi = (lo..=n).take_while(|&k| level(k) == g as u32).last()?;
    Some((lo, hi))
}

/// The graylevel of `k` occupied squares out of `n`.
///
/// ```
/// assert_eq!(utak_ppa::fields::graylevel(3, 16), 1);
/// ```
pub fn graylevel(k: u32, n: u32) -> u8 {
    (8 * k / n.max(1)).min(7) as u8
}

/// Check an impression: `levels` of graylevels 0-7, `fields` as `[dx, dy, size]` rows of the
/// same length, each level possible for its field. Names the first fault.
///
/// ```
/// use utak_ppa::fields::validate;
/// assert!(validate(&[7], &[[0, 0, 1]]).is_ok());
/// assert!(validate(&[9], &[[0, 0, 1]]).unwrap_err().contains("graylevel 9"));
/// ```
pub fn validate(levels: &[u8], fields: &[[i64; 3]]) -> Result<Vec<(Field, u32, u32)>, String> {
    if levels.len() != fields.len() {
        return Err(format!(
            "levels has {} graylevels but fields has {} rows",
            levels.len(),
            fields.len()
        ));
    }
    let mut out = Vec::with_capacity(levels.len());
    for (k, (&g, f)) in levels.iter().zip(fields).enumerate() {
        let [dx, dy, size] = *f;
        if !(1..=64).contains(&size) || dx.abs() > 1 << 20 || dy.abs() > 1 << 20 {
            return Err(format!(
                "field {k}: [dx, dy, size] = [{dx}, {dy}, {size}] is not a retinal field"
            ));
        }
        let field = Field {
            dx: dx as i32,
            dy: dy as i32,
            size: size as u32,
        };
        if g > 7 {
            return Err(format!("field {k}: graylevel {g} is outside 0-7"));
        }
        let Some((lo, hi)) = count_bounds(g, field.n()) else {
            return Err(format!(
                "field {k}: graylevel {g} is impossible for a field of {} squares",
                field.n()
            ));
        };
        out.push((field, lo, hi));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_invert_graylevel() {
        for n in [1u32, 4, 9, 16, 25] {
            for k in 0..=n {
                let (lo, hi) = count_bounds(graylevel(k, n), n).unwrap();
                assert!(lo <= k && k <= hi, "n={n} k={k}");
                assert!((lo..=hi).all(|m| graylevel(m, n) == graylevel(k, n)));
            }
        }
    }
}
