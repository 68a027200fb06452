//! The exact distance and feature transform against brute force.
use proptest::prelude::*;
use utak_shape::distance::FeatureMap;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// Every cell's squared distance is the least over all obstacle cells and the frame
    /// (brute force), and its contact is one of those nearest obstacle cells; unframed, the
    /// same over the mask's own obstacle cells.
    #[test]
    fn distances_and_contacts_are_those_of_brute_force(w in 1usize..23, h in 1usize..19, density in 0.0f64..0.5, seed in any::<u64>(), framed in any::<bool>()) {
        let mut s = seed | 1;
        let blocked: Vec<bool> = (0..w * h)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                (s >> 11) as f64 / (1u64 << 53) as f64 <= density
            })
            .collect();
        prop_assume!(framed || blocked.iter().any(|&b| b));
        let fm = if framed { FeatureMap::new(&blocked, w, h) } else { FeatureMap::unframed(&blocked, w, h) };
        let (wi, hi) = (w as i64, h as i64);
        let obstacle = |i: i64, j: i64| {
            if i < 0 || j < 0 || i >= wi || j >= hi {
                framed && i >= -1 && j >= -1 && i <= wi && j <= hi
            } else {
                blocked[(j * wi + i) as usize]
            }
        };
        for c in 0..w * h {
            let (i, j) = ((c % w) as i64, (c / w) as i64);
            let mut best = i64::MAX;
            for y in -1..=hi {
                for x in -1..=wi {
                    if obstacle(x, y) {
                        best = best.min((x - i).pow(2) + (y - j).pow(2));
                    }
                }
            }
            prop_assert_eq!(fm.sqd[c] as i64, best, "cell ({}, {})", i, j);
            let (ci, cj) = fm.contact(c);
            prop_assert!(obstacle(ci, cj), "contact ({}, {}) of ({}, {}) is no obstacle", ci, cj, i, j);
            prop_assert_eq!((ci - i).pow(2) + (cj - j).pow(2), best);
        }
    }
}
