//! Contact points against exhaustive nearest-obstacle search (definition 3).
use crate::common::*;
use utak_skeleton::grid::Grid;
use utak_skeleton::{Options, Skeleton};

#[test]
fn contacts_are_all_nearest_obstacle_cells() {
    for seed in 0..cases(200) as u64 {
        let im = random_shape(seed, 18);
        for conn in CONNS {
            let g = Grid::from_labels(&im.labels, im.w, im.h).unwrap();
            let o = Options { connectivity: conn, ..Options::default() };
            let sk = Skeleton::compute(g.clone(), o);
            for p in g.interior().filter(|&p| g.is_free(p)) {
                let (_, want) = nearest(&g, conn, p);
                assert_eq!(sk.contacts.get(p), &want[..], "seed {seed} {conn:?} {:?}", g.coords(p));
            }
        }
    }
}
