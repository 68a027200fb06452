//! Hints to the processor that change no result.

/// Ask the cache to fetch the line holding `s[i]` (nothing when `i` is past the end, or off
/// x86-64). A job that visits cells in an order the hardware cannot guess (by height, along
/// a route) issues it some visits ahead, so that the memory is there when the visit comes.
///
/// ```
/// let v = vec![0u8; 1 << 20];
/// utak_skeleton::hint::prefetch(&v, 12345);
/// utak_skeleton::hint::prefetch(&v, usize::MAX); // past the end: nothing
/// ```
#[inline(always)]
pub fn prefetch<T>(s: &[T], i: usize) {
    #[cfg(target_arch = "x86_64")]
    if i < s.len() {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        // SAFETY: a prefetch reads nothing into the program and never faults; the address
        // lies within `s`.
        unsafe { _mm_prefetch::<_MM_HINT_T0>(s.as_ptr().wrapping_add(i) as *const i8) };
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (s, i);
}

/// Run `f` compiled for AVX2 (and BMI) when the processor has them, as it is otherwise. The
/// package is built for plain x86-64, whose vectors hold two floats; the scans' row loops
/// (the candidates from the row done, the parent masks) take four at a time with AVX2.
/// Floats are not fused into multiply-adds (Rust never contracts them), so the results are
/// bit for bit the same either way. `f` and what it calls must be inlined into it to gain
/// (`#[inline(always)]` on the body).
///
/// ```
/// let s: u64 = utak_skeleton::hint::wide(|| (1..=10u64).sum());
/// assert_eq!(s, 55);
/// ```
#[inline(always)]
pub fn wide<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("bmi2") {
        #[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,popcnt")]
        unsafe fn v3<R>(f: impl FnOnce() -> R) -> R {
            f()
        }
        // SAFETY: the processor has the features enabled (checked just now).
        return unsafe { v3(f) };
    }
    f()
}
