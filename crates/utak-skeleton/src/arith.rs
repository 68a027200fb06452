//! Exact arithmetic of network distances (V.2.5, last paragraph).
//!
//! Every distance on the 8-connected network is `a + b*sqrt2`, on the 16-connected network
//! `a + b*sqrt2 + c*sqrt5`, with integers `a, b, c`; on the Euclidean option it is
//! `sqrt(a)` with `a` the integer squared distance. [`Exact`] holds the coefficients and
//! compares them exactly: a float is used only when it provably decides the order, and an
//! integer sign computation (no rounding at all) otherwise.
use std::cmp::Ordering;

/// The square root of two.
pub const SQRT2: f64 = std::f64::consts::SQRT_2;
/// The square root of five.
pub const SQRT5: f64 = 2.236_067_977_499_79;

/// An exact network distance `a + b*sqrt2 + c*sqrt5` (or, for the Euclidean metric,
/// `sqrt(a)` with `b = c = 0`; see [`Exact::value_euclid`]).
///
/// ```
/// use utak_skeleton::arith::Exact;
/// let x = Exact::new(3, 0, 0);        // 3
/// let y = Exact::new(0, 2, 0);        // 2*sqrt2 = 2.828...
/// assert!(x.cmp_exact(&y).is_gt());
/// assert_eq!(y.add(&Exact::new(0, 1, 0)), Exact::new(0, 3, 0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Exact {
    /// Integer part.
    pub a: i32,
    /// Coefficient of sqrt2.
    pub b: i32,
    /// Coefficient of sqrt5.
    pub c: i32,
}

impl Exact {
    /// Zero distance.
    pub const ZERO: Exact = Exact { a: 0, b: 0, c: 0 };

    /// The distance `a + b*sqrt2 + c*sqrt5`.
    ///
    /// ```
    /// let d = utak_skeleton::arith::Exact::new(1, 1, 0);
    /// assert!((d.value() - 2.414_213_562).abs() < 1e-8);
    /// ```
    pub const fn new(a: i32, b: i32, c: i32) -> Exact {
        Exact { a, b, c }
    }

    /// Sum of two distances.
    ///
    /// ```
    /// use utak_skeleton::arith::Exact;
    /// assert_eq!(Exact::new(1, 0, 1).add(&Exact::new(0, 1, 1)), Exact::new(1, 1, 2));
    /// ```
    pub fn add(&self, o: &Exact) -> Exact {
        Exact { a: self.a + o.a, b: self.b + o.b, c: self.c + o.c }
    }

    /// The nearest float to the network distance.
    ///
    /// ```
    /// assert_eq!(utak_skeleton::arith::Exact::new(2, 0, 0).value(), 2.0);
    /// ```
    pub fn value(&self) -> f64 {
        self.a as f64 + self.b as f64 * SQRT2 + self.c as f64 * SQRT5
    }

    /// The Euclidean value `sqrt(a)` (the Euclidean metric stores squared distances).
    ///
    /// ```
    /// assert_eq!(utak_skeleton::arith::Exact::new(25, 0, 0).value_euclid(), 5.0);
    /// ```
    pub fn value_euclid(&self) -> f64 {
        (self.a as f64).sqrt()
    }

    /// Exact comparison of `a + b*sqrt2 + c*sqrt5` values.
    ///
    /// ```
    /// use utak_skeleton::arith::Exact;
    /// // 7 + 5*sqrt2 and 0 + 10*sqrt2 differ by 7 - 5*sqrt2 = -0.0711
    /// assert!(Exact::new(7, 5, 0).cmp_exact(&Exact::new(0, 10, 0)).is_lt());
    /// ```
    pub fn cmp_exact(&self, o: &Exact) -> Ordering {
        if self == o {
            return Ordering::Equal;
        }
        let d = self.value() - o.value();
        // Float error here is below 1e-9 for coefficients under 2^25; beyond 1e-7 it decides.
        if d > 1e-7 {
            return Ordering::Greater;
        }
        if d < -1e-7 {
            return Ordering::Less;
        }
        sign3(
            self.a as i128 - o.a as i128,
            self.b as i128 - o.b as i128,
            self.c as i128 - o.c as i128,
        )
        .cmp(&0)
    }
}

/// Exact sign of `p + q*sqrt2`.
///
/// ```
/// use utak_skeleton::arith::sign2;
/// assert_eq!(sign2(-7, 5), 1);   // 5*sqrt2 = 7.07 > 7
/// assert_eq!(sign2(3, -2), 1);   // 3 > 2.83
/// assert_eq!(sign2(0, 0), 0);
/// ```
pub fn sign2(p: i128, q: i128) -> i32 {
    let sp = p.signum() as i32;
    let sq = q.signum() as i32;
    if sp == 0 {
        return sq;
    }
    if sq == 0 || sp == sq {
        return sp;
    }
    let lhs = p * p;
    let rhs = 2 * q * q;
    // |p| versus |q|*sqrt2 decides which term wins.
    match lhs.cmp(&rhs) {
        Ordering::Greater => sp,
        Ordering::Less => sq,
        Ordering::Equal => 0,
    }
}

/// Exact sign of `p + q*sqrt2 + r*sqrt5`.
///
/// ```
/// use utak_skeleton::arith::sign3;
/// assert_eq!(sign3(0, 1, -1), -1);  // sqrt2 < sqrt5
/// assert_eq!(sign3(-3, 0, 1), -1);  // sqrt5 < 3
/// assert_eq!(sign3(0, 0, 0), 0);
/// ```
pub fn sign3(p: i128, q: i128, r: i128) -> i32 {
    let ss = sign2(p, q);
    let st = r.signum() as i32;
    if ss == 0 {
        return st;
    }
    if st == 0 || ss == st {
        return ss;
    }
    // Opposite signs: compare (p + q*sqrt2)^2 with 5 r^2.
    let d = sign2(p * p + 2 * q * q - 5 * r * r, 2 * p * q);
    match d {
        1 => ss,
        -1 => st,
        _ => 0,
    }
}

/// `floor(x)` of a non-negative network distance, exactly.
///
/// ```
/// use utak_skeleton::arith::{floor_exact, Exact};
/// assert_eq!(floor_exact(&Exact::new(1, 1, 0)), 2);   // 2.414
/// assert_eq!(floor_exact(&Exact::new(0, 0, 1)), 2);   // 2.236
/// ```
pub fn floor_exact(x: &Exact) -> i64 {
    let f = x.value().floor() as i64;
    // Correct the float floor by exact comparisons with the neighbouring integers.
    let mut k = f;
    while sign3(x.a as i128 - k as i128, x.b as i128, x.c as i128) < 0 {
        k -= 1;
    }
    while sign3(x.a as i128 - (k + 1) as i128, x.b as i128, x.c as i128) >= 0 {
        k += 1;
    }
    k
}
