//! Compressed sparse rows: the offsets of lists laid end to end.

/// Turn counts into CSR offsets in place: on entry `v[k + 1]` is the length of list `k`
/// and `v[0]` is 0; on return list `k` is `v[k]..v[k + 1]`.
///
/// The sum runs in a register: `v[k + 1] += v[k]` over the slice waited on a store and
/// its reload at every step.
#[inline]
pub(crate) fn offsets_from_counts(v: &mut [u32]) {
    let mut sum = 0u32;
    for x in v {
        sum += *x;
        *x = sum;
    }
}

#[cfg(test)]
mod tests {
    /// The running sums, against the sums of each prefix.
    #[test]
    fn offsets_are_the_prefix_sums_of_the_counts() {
        let counts = [0u32, 3, 0, 1, 7, 0, 0, 2];
        let mut v = counts.to_vec();
        super::offsets_from_counts(&mut v);
        for k in 0..counts.len() {
            assert_eq!(v[k], counts[..=k].iter().sum::<u32>());
        }
    }
}
