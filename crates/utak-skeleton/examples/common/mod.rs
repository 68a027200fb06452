//! The benchmark room of `benchmarks/bench_skeleton.py`, shared by the profiling example
//! and the criterion benches.

/// An n x n room (outside = walls) with 12 rectangular obstacles, the same layout at every
/// size.
pub fn room(n: usize) -> Vec<i32> {
    let mut img = vec![0i32; n * n];
    let mut s = 1u64;
    let mut next = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 33) as usize
    };
    for k in 0..12 {
        let (y, x) = (next() % (n - n / 8), next() % (n - n / 8));
        for j in y..y + n / 16 {
            for i in x..x + n / 10 {
                img[j * n + i] = k + 1;
            }
        }
    }
    img
}
