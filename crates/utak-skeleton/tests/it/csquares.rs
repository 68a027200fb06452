//! Appendix A.2: 256 csquare configurations, 51 classes; each handled the same up to
//! symmetry by the crest rule of the skeletal graph.
use std::collections::BTreeSet;
use utak_skeleton::csquare::{act, classes, fixed_counts, transform, LOCATIONS};
use utak_skeleton::graph::SkeletalGraph;
use utak_skeleton::grid::{Connectivity, Grid, PAD};
use utak_skeleton::ridge::{HalfGrid, ANCHOR, IN};
use utak_skeleton::skel1::Heights;

#[test]
fn fifty_one_classes_by_burnside() {
    assert_eq!(classes().len(), 51);
    let mut psi = fixed_counts().to_vec();
    psi.sort_unstable();
    // Identity 256, two quarter turns 4 each, half turn 16, four reflections 32 each (A.2).
    assert_eq!(psi, vec![4, 4, 16, 32, 32, 32, 32, 256]);
}

/// Crests the skeletal graph draws between the occupied locations of one csquare (with its
/// centre point `centre` occupied or not), as pairs of half-grid offsets.
fn crests(config: u8, centre: bool) -> BTreeSet<((i64, i64), (i64, i64))> {
    let g = Grid::from_labels(&[0; 16], 4, 4).unwrap();
    let h = Heights::compute(&g, Connectivity::C8);
    let mut hg = HalfGrid::new(&g);
    let o = (2 * (1 + PAD), 2 * (1 + PAD));
    let at = |(dx, dy): (i64, i64)| (o.1 + dy as usize) * hg.w + o.0 + dx as usize;
    let mut pts = Vec::new();
    for (k, &l) in LOCATIONS.iter().enumerate() {
        if config >> k & 1 == 1 {
            pts.push(l);
        }
    }
    if centre {
        pts.push((1, 1));
    }
    for &l in &pts {
        let x = at(l);
        hg.state[x] = IN | ANCHOR;
    }
    let gr = SkeletalGraph::from_half_grid(&hg, &g, &h);
    // Quarter-unit coordinates inside the csquare: locations at 0, 2, 4; junction sets at
    // the mean of their points.
    let loc = |p: [f64; 2]| {
        let x = ((p[0] + PAD as f64) * 4.0).round() as i64 - 2 * o.0 as i64;
        let y = ((p[1] + PAD as f64) * 4.0).round() as i64 - 2 * o.1 as i64;
        (x, y)
    };
    let mut out = BTreeSet::new();
    for e in &gr.edges {
        let (a, b) = (loc(gr.pos[e[0] as usize]), loc(gr.pos[e[1] as usize]));
        out.insert(if a < b { (a, b) } else { (b, a) });
    }
    out
}

/// [`act`] on quarter-unit coordinates (0..=4).
fn act4(g: usize, (x, y): (i64, i64)) -> (i64, i64) {
    let (mut x, mut y) = (x, y);
    for _ in 0..g % 4 {
        (x, y) = (4 - y, x);
    }
    if g >= 4 {
        x = 4 - x;
    }
    (x, y)
}

#[test]
fn act4_agrees_with_act_on_locations() {
    for g in 0..8 {
        for &(x, y) in &LOCATIONS {
            let (a, b) = act(g, (x, y));
            assert_eq!(act4(g, (2 * x, 2 * y)), (2 * a, 2 * b));
        }
    }
}

#[test]
fn every_configuration_is_handled_the_same_up_to_symmetry() {
    for centre in [false, true] {
        for c in 0..=255u8 {
            let base = crests(c, centre);
            for g in 1..8 {
                let want: BTreeSet<_> = base
                    .iter()
                    .map(|&(a, b)| {
                        let (a, b) = (act4(g, a), act4(g, b));
                        if a < b { (a, b) } else { (b, a) }
                    })
                    .collect();
                assert_eq!(crests(transform(g, c), centre), want, "config {c:08b} centre {centre} g {g}");
            }
        }
    }
}
