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
