//! Edge and region finding (IV.4.2.1): hand cases and brute-force properties.

use proptest::prelude::*;
use std::collections::{HashMap, HashSet};
use utak_ppa::regions::{find_regions, Border, Chunk, Dirn, Region, Regions, FREE, FULL, UNSEEN};

const NONE: u32 = u32::MAX;
const NO_EV: (u8, u8) = (255, 0);

fn grid(w: usize, h: usize, class: &[u8]) -> Regions {
    find_regions(w, h, class, &vec![(0, 0); w * h]).unwrap()
}

/// Rows given top (north) first, as drawn: '#' FULL, '.' FREE, '?' UNSEEN.
fn parse(rows: &[&str]) -> (usize, usize, Vec<u8>) {
    let h = rows.len();
    let w = rows[0].len();
    let mut class = vec![0; w * h];
    for (r, row) in rows.iter().enumerate() {
        let j = h - 1 - r;
        for (i, ch) in row.chars().enumerate() {
            class[j * w + i] = match ch {
                '#' => FULL,
                '.' => FREE,
                '?' => UNSEEN,
                _ => panic!("bad char"),
            };
        }
    }
    (w, h, class)
}

fn unit(d: Dirn) -> (i32, i32) {
    match d {
        Dirn::N => (0, 1),
        Dirn::E => (1, 0),
        Dirn::S => (0, -1),
        Dirn::W => (-1, 0),
    }
}

/// Squares on the (left, right) of the unit edge leaving `p` going `d`.
fn left_right(p: (i32, i32), d: Dirn) -> ((i32, i32), (i32, i32)) {
    let (x, y) = p;
    match d {
        Dirn::N => ((x - 1, y), (x, y)),
        Dirn::S => ((x, y - 1), (x - 1, y - 1)),
        Dirn::E => ((x, y), (x, y - 1)),
        Dirn::W => ((x - 1, y - 1), (x - 1, y)),
    }
}

/// Every unit edge of a border: (start point, direction, exterior flag).
fn unit_edges(b: &Border) -> Vec<((i32, i32), Dirn, bool)> {
    let mut out = Vec::new();
    for s in &b.segments {
        let (dx, dy) = unit(s.dirn);
        for k in 0..s.len as i32 {
            out.push(((s.pt1.0 + k * dx, s.pt1.1 + k * dy), s.dirn, s.exterior));
        }
    }
    out
}

fn dirns(b: &Border) -> String {
    b.segments.iter().map(|s| s.dirn.letter()).collect()
}

// ---------------------------------------------------------------- hand cases

#[test]
fn single_full_square_in_free_3x3() {
    let (w, h, class) = parse(&["...", ".#.", "..."]);
    let r = grid(w, h, &class);
    assert_eq!(r.regions.len(), 2);
    assert_eq!(r.labels, vec![0, 0, 0, 0, 1, 0, 0, 0, 0]);

    let free = &r.regions[0];
    assert!(!free.full);
    assert_eq!(free.squares, 8);
    assert_eq!(free.rect, (0, 0, 3, 3));
    assert!(free.touches_unseen);
    assert_eq!(free.borders.len(), 2);
    let outer = &free.borders[0];
    assert_eq!(outer.turtle_turns, -4);
    assert!(outer.outer(false));
    assert_eq!(outer.length(), 12);
    assert_eq!(outer.segments.len(), 4);
    assert!(outer.segments.iter().all(|s| s.exterior && s.len == 3));
    assert_eq!(outer.max_resegs, 4);
    // FREE region on the left: anticlockwise from the origin.
    assert_eq!(dirns(outer), "ENWS");
    assert_eq!(outer.segments[0].pt1, (0, 0));
    let hole = &free.borders[1];
    assert_eq!(hole.turtle_turns, 4);
    assert!(!hole.outer(false));
    assert_eq!(hole.length(), 4);
    assert!(hole.segments.iter().all(|s| !s.exterior));
    assert_eq!(hole.max_resegs, 0);

    let full = &r.regions[1];
    assert!(full.full);
    assert_eq!(full.squares, 1);
    assert_eq!(full.rect, (1, 1, 2, 2));
    assert!(!full.touches_unseen);
    assert_eq!(full.borders.len(), 1);
    let b = &full.borders[0];
    assert_eq!(b.turtle_turns, 4);
    assert!(b.outer(true));
    assert_eq!(b.length(), 4);
    assert_eq!(b.segments.len(), 4);
    assert!(b.segments.iter().all(|s| !s.exterior && s.len == 1));
    assert_eq!(b.max_resegs, 0);
    // FULL region on the right: clockwise, starting at its lowest corner going N.
    assert_eq!(dirns(b), "NESW");
    assert_eq!(b.segments[0].pt1, (1, 1));
    assert_eq!(b.segments[0].pt2, (1, 2));

    // the hole traces the same unit edges in the same direction (FULL on the right)
    let mut e1 = unit_edges(hole);
    let mut e2 = unit_edges(b);
    e1.sort_by_key(|e| (e.0, e.1.letter()));
    e2.sort_by_key(|e| (e.0, e.1.letter()));
    assert_eq!(e1, e2);

    assert_eq!(r.neighbours(0), vec![1]);
    assert_eq!(r.neighbours(1), vec![0]);
    assert_eq!(r.surrounded_by(1), Some(0));
    assert_eq!(r.surrounded_by(0), None);
    assert_eq!(r.neighbours(7), Vec::<u32>::new());
    assert_eq!(r.surrounded_by(7), None);
}

#[test]
fn all_full_grid() {
    let r = grid(4, 3, &[FULL; 12]);
    assert_eq!(r.regions.len(), 1);
    let reg = &r.regions[0];
    assert_eq!(reg.squares, 12);
    assert_eq!(reg.rect, (0, 0, 4, 3));
    assert!(reg.touches_unseen);
    assert_eq!(reg.borders.len(), 1);
    let b = &reg.borders[0];
    assert_eq!(b.turtle_turns, 4);
    assert_eq!(b.length(), 14);
    assert_eq!(b.segments.len(), 4);
    assert!(b.segments.iter().all(|s| s.exterior));
    assert_eq!(b.max_resegs, 4);
    assert_eq!(dirns(b), "NESW");
    let lens: Vec<u32> = b.segments.iter().map(|s| s.len).collect();
    assert_eq!(lens, vec![3, 4, 3, 4]);
    assert_eq!(r.neighbours(0), Vec::<u32>::new());
    assert_eq!(r.surrounded_by(0), None);
}

#[test]
fn all_unseen_and_empty_grids() {
    let r = grid(3, 2, &[UNSEEN; 6]);
    assert!(r.regions.is_empty());
    assert_eq!(r.labels, vec![NONE; 6]);
    let r = grid(0, 5, &[]);
    assert!(r.regions.is_empty() && r.labels.is_empty());
}

#[test]
fn two_diagonal_full_squares_pinch() {
    // FULL squares (1,1) and (2,2) meet at the vertex (2,2) only.
    let (w, h, class) = parse(&["....", "..#.", ".#..", "...."]);
    let r = grid(w, h, &class);
    assert_eq!(r.regions.len(), 3);
    let free = &r.regions[0];
    assert!(!free.full);
    assert_eq!(free.squares, 14);
    let (a, b) = (r.labels[w + 1], r.labels[2 * w + 2]);
    assert_ne!(a, b);
    for id in [a, b] {
        let reg = &r.regions[id as usize];
        assert!(reg.full);
        assert_eq!(reg.borders.len(), 1);
        assert_eq!(reg.borders[0].length(), 4);
        assert_eq!(reg.borders[0].turtle_turns, 4);
    }
    // The FREE region's squares (2,1) and (1,2) touch diagonally at (2,2);
    // its hole border hugs them: one circuit of 8 round both FULL squares.
    assert_eq!(free.borders.len(), 2);
    assert_eq!(free.borders[0].turtle_turns, -4);
    let hole = &free.borders[1];
    assert_eq!(hole.turtle_turns, 4);
    assert_eq!(hole.length(), 8);
    assert_eq!(hole.segments.len(), 8);
    let edges = unit_edges(hole);
    let set: HashSet<_> = edges.iter().map(|e| (e.0, e.1)).collect();
    assert_eq!(set.len(), 8, "each unit edge used once");
    // the pinch vertex is passed twice
    assert_eq!(edges.iter().filter(|e| e.0 == (2, 2)).count(), 2);
    // Clockwise round (1,1) from its lowest corner: at the pinch (2,2) the
    // circuit, arriving E along the top of (1,1) with the FREE square (1,2) on
    // its left, turns left (N) to keep following (1,2) rather than right (S).
    assert_eq!(dirns(hole), "NENESWSW");
    assert_eq!(hole.segments[0].pt1, (1, 1));
    assert_eq!(hole.segments[2].pt1, (2, 2));
    assert_eq!(hole.segments[2].dirn, Dirn::N);
    assert_eq!(r.neighbours(0), vec![1, 2]);
    assert_eq!(r.surrounded_by(1), Some(0));
    assert_eq!(r.surrounded_by(2), Some(0));
}

#[test]
fn full_region_pinch_on_its_own_border() {
    // A FULL hook whose squares (1,1) and (2,2) meet at vertex (2,2) only;
    // the FREE square (1,2) is enclosed 4-wise but escapes diagonally.
    let (w, h, class) = parse(&[".....", "####.", "#.#..", "##...", "....."]);
    let r = grid(w, h, &class);
    let full_id = r.labels[w + 1];
    let full = &r.regions[full_id as usize];
    assert!(full.full);
    assert_eq!(full.squares, 8);
    // no hole: the FREE square (1,2) is 8-connected to the outside FREE squares
    assert_eq!(full.borders.len(), 1);
    let b = &full.borders[0];
    assert_eq!(b.turtle_turns, 4);
    let brute: usize = (0..h as i32)
        .flat_map(|j| (0..w as i32).map(move |i| (i, j)))
        .filter(|&(i, j)| r.labels[j as usize * w + i as usize] == full_id)
        .map(|(i, j)| {
            [(i - 1, j), (i + 1, j), (i, j - 1), (i, j + 1)]
                .iter()
                .filter(|&&(a, c)| {
                    a < 0
                        || c < 0
                        || a >= w as i32
                        || c >= h as i32
                        || r.labels[c as usize * w + a as usize] != full_id
                })
                .count()
        })
        .sum();
    assert_eq!(b.length() as usize, brute);
    assert_eq!(unit_edges(b).iter().filter(|e| e.0 == (2, 2)).count(), 2);
    // the enclosed FREE square is its own region, surrounded by the hook
    let inner = r.labels[2 * w + 1];
    assert_eq!(r.regions[inner as usize].squares, 1);
    assert_eq!(r.surrounded_by(inner), Some(full_id));
    assert_eq!(r.neighbours(inner), vec![full_id]);
}

#[test]
fn ring_has_a_hole() {
    let (w, h, class) = parse(&[".....", ".###.", ".#.#.", ".###.", "....."]);
    let r = grid(w, h, &class);
    assert_eq!(r.regions.len(), 3);
    let ring = &r.regions[1];
    assert!(ring.full);
    assert_eq!(ring.squares, 8);
    assert_eq!(ring.rect, (1, 1, 4, 4));
    assert_eq!(ring.borders.len(), 2);
    assert_eq!(ring.borders[0].turtle_turns, 4);
    assert_eq!(ring.borders[0].length(), 12);
    assert_eq!(ring.borders[1].turtle_turns, -4);
    assert_eq!(ring.borders[1].length(), 4);
    // the hole, traced with the ring on the right, runs anticlockwise
    assert_eq!(dirns(&ring.borders[1]), "ENWS");
    assert_eq!(ring.borders[1].segments[0].pt1, (2, 2));
    let centre = &r.regions[2];
    assert_eq!(centre.squares, 1);
    assert_eq!(centre.borders.len(), 1);
    assert_eq!(centre.borders[0].turtle_turns, -4);
    assert_eq!(r.surrounded_by(2), Some(1));
    // the ring meets no exterior edge and its outer border faces region 0 only
    assert_eq!(r.surrounded_by(1), Some(0));
    assert_eq!(r.surrounded_by(0), None);
    assert_eq!(r.neighbours(1), vec![0, 2]);
}

#[test]
fn surrounded_full_block_inside_free() {
    let (w, h, class) = parse(&["....", ".##.", ".##.", "...."]);
    let r = grid(w, h, &class);
    // the block's outer border faces only region 0 and it has no exterior edge
    assert_eq!(r.surrounded_by(1), Some(0));
    // the FREE region meets the grid's edge
    assert_eq!(r.surrounded_by(0), None);
}

#[test]
fn ring_surrounded_when_not_touching_exterior() {
    // A FULL ring inside a FREE field: the ring's outer border faces the
    // field only, so it is surrounded by it (holes do not matter).
    let (w, h, class) = parse(&[".......", ".#####.", ".#...#.", ".#####.", "......."]);
    let r = grid(w, h, &class);
    let ring = r.labels[w + 1];
    assert_eq!(r.surrounded_by(ring), Some(0));
}

#[test]
fn unseen_squares_make_exterior_edges() {
    // FULL 3x1 strip with an UNSEEN square above its middle.
    let (w, h, class) = parse(&[".?.", "###"]);
    let r = grid(w, h, &class);
    let full = &r.regions[0];
    assert!(full.full);
    assert_eq!(full.borders.len(), 1);
    let b = &full.borders[0];
    assert_eq!(b.turtle_turns, 4);
    assert_eq!(b.length(), 8);
    // N(ext, grid edge) E(int) E(ext, unseen) E(int) S(ext) W(ext)
    let desc: Vec<(char, u32, bool)> = b
        .segments
        .iter()
        .map(|s| (s.dirn.letter(), s.len, s.exterior))
        .collect();
    assert_eq!(
        desc,
        vec![
            ('N', 1, true),
            ('E', 1, false),
            ('E', 1, true),
            ('E', 1, false),
            ('S', 1, true),
            ('W', 3, true)
        ]
    );
    assert_eq!(b.max_resegs, 3); // S, W and the wrapped N
    assert_eq!(b.segments[0].pt1, (0, 0));
    // the two FREE squares above are separate regions (the UNSEEN square parts them)
    assert_eq!(r.regions.len(), 3);
    assert_eq!(r.labels[4], NONE);
    for id in [1, 2] {
        let reg = &r.regions[id];
        assert!(!reg.full);
        assert!(reg.touches_unseen);
        assert_eq!(reg.borders.len(), 1);
        assert_eq!(reg.borders[0].turtle_turns, -4);
        assert_eq!(reg.borders[0].length(), 4);
    }
    // an UNSEEN square inside a FULL block: a hole of exterior edges
    let (w, h, class) = parse(&["###", "#?#", "###"]);
    let r = grid(w, h, &class);
    let reg = &r.regions[0];
    assert_eq!(reg.borders.len(), 2);
    assert_eq!(reg.borders[1].turtle_turns, -4);
    assert!(reg.borders[1].segments.iter().all(|s| s.exterior));
    assert_eq!(reg.borders[1].max_resegs, 4);
}

#[test]
fn max_resegs_wraps_round_the_start() {
    // 3x2 FULL block whose neighbours: FREE square to its east on the lower row
    let (w, h, class) = parse(&["###.", "###."]);
    let r = grid(w, h, &class);
    let b = &r.regions[0].borders[0];
    // N(ext) E(ext) S(int, against FREE) W(ext): exterior run S..: W, N, E = 3
    let desc: Vec<(char, bool)> = b
        .segments
        .iter()
        .map(|s| (s.dirn.letter(), s.exterior))
        .collect();
    assert_eq!(
        desc,
        vec![('N', true), ('E', true), ('S', false), ('W', true)]
    );
    assert_eq!(b.max_resegs, 3);
}

#[test]
fn evidence_run_lengths() {
    // 4x2: FULL bottom row, FREE top row; evidence varies along the top row.
    let (w, h, class) = parse(&["....", "####"]);
    let ev = vec![
        (10, 1),
        (10, 1),
        (11, 1),
        (12, 2),
        (20, 3),
        (20, 3),
        (20, 3),
        (21, 3),
    ];
    let r = find_regions(w, h, &class, &ev).unwrap();
    let full = &r.regions[0];
    assert!(full.full);
    let b = &full.borders[0];
    // N(ext,1) E(int,4) S(ext,1) W(ext,4)
    let desc: Vec<(char, u32, bool)> = b
        .segments
        .iter()
        .map(|s| (s.dirn.letter(), s.len, s.exterior))
        .collect();
    assert_eq!(
        desc,
        vec![
            ('N', 1, true),
            ('E', 4, false),
            ('S', 1, true),
            ('W', 4, true)
        ]
    );
    let top = &b.segments[1];
    let c = |f: (u8, u8), e: (u8, u8)| Chunk {
        full_side: f,
        free_side: e,
    };
    assert_eq!(
        top.evidence,
        vec![
            (c((10, 1), (20, 3)), 2),
            (c((11, 1), (20, 3)), 1),
            (c((12, 2), (21, 3)), 1)
        ]
    );
    let bottom = &b.segments[3];
    assert_eq!(
        bottom.evidence,
        vec![
            (c((12, 2), NO_EV), 1),
            (c((11, 1), NO_EV), 1),
            (c((10, 1), NO_EV), 2)
        ]
    );
    assert_eq!(b.segments[0].evidence, vec![(c((10, 1), NO_EV), 1)]);
    // The FREE region's border runs the same interior edges, same direction,
    // with the same chunks: the FULL square on the full side.
    let free = &r.regions[1];
    let fb = &free.borders[0];
    let inter: Vec<_> = fb.segments.iter().filter(|s| !s.exterior).collect();
    assert_eq!(inter.len(), 1);
    assert_eq!(inter[0].dirn, Dirn::E);
    assert_eq!(inter[0].evidence, top.evidence);
    let ext_free: Vec<_> = fb.segments.iter().filter(|s| s.exterior).collect();
    for s in ext_free {
        for (ch, _) in &s.evidence {
            assert_eq!(ch.full_side, NO_EV);
            assert_ne!(ch.free_side, NO_EV);
        }
    }
}

#[test]
fn bad_input_is_an_error() {
    let e = find_regions(2, 2, &[0, 0, 0], &[(0, 0); 4]).unwrap_err();
    assert!(e.contains("class length 3"), "{e}");
    let e = find_regions(2, 2, &[0; 4], &[(0, 0); 5]).unwrap_err();
    assert!(e.contains("evidence length 5"), "{e}");
    let e = find_regions(2, 2, &[0, 1, 2, 7], &[(0, 0); 4]).unwrap_err();
    assert!(e.contains("class value 7") && e.contains("(1, 1)"), "{e}");
    let e = find_regions(usize::MAX, 2, &[], &[]).unwrap_err();
    assert!(e.contains("too large"), "{e}");
}

// ---------------------------------------------------------------- properties

/// Brute-force labels: repeated min-propagation to a fixed point, then
/// renumbered by first square in row-major order.
fn brute_labels(w: usize, h: usize, class: &[u8]) -> Vec<u32> {
    let n = w * h;
    let mut lab: Vec<usize> = (0..n).collect();
    loop {
        let mut changed = false;
        for k in 0..n {
            if class[k] == UNSEEN {
                continue;
            }
            let (i, j) = (k % w, k / w);
            let mut nb = Vec::new();
            if i > 0 {
                nb.push(k - 1);
            }
            if i + 1 < w {
                nb.push(k + 1);
            }
            if j > 0 {
                nb.push(k - w);
            }
            if j + 1 < h {
                nb.push(k + w);
            }
            for q in nb {
                if class[q] == class[k] && lab[q] < lab[k] {
                    lab[k] = lab[q];
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
    let mut map = HashMap::new();
    let mut out = vec![NONE; n];
    for k in 0..n {
        if class[k] == UNSEEN {
            continue;
        }
        let next = map.len() as u32;
        out[k] = *map.entry(lab[k]).or_insert(next);
    }
    out
}

fn check_all(w: usize, h: usize, class: &[u8], ev: &[(u8, u8)]) -> Result<(), TestCaseError> {
    let r = find_regions(w, h, class, ev).unwrap();
    let lab = |i: i32, j: i32| -> Option<u32> {
        if i < 0 || j < 0 || i >= w as i32 || j >= h as i32 {
            None
        } else {
            Some(r.labels[j as usize * w + i as usize])
        }
    };
    let evid = |i: i32, j: i32| ev[j as usize * w + i as usize];

    // labels
    let bl = brute_labels(w, h, class);
    prop_assert_eq!(&r.labels, &bl);
    let nreg = bl
        .iter()
        .filter(|&&l| l != NONE)
        .max()
        .map_or(0, |&m| m as usize + 1);
    prop_assert_eq!(r.regions.len(), nreg);

    // determinism
    let r2 = find_regions(w, h, class, ev).unwrap();
    prop_assert_eq!(&r, &r2);

    for (id, reg) in r.regions.iter().enumerate() {
        let id = id as u32;
        prop_assert_eq!(reg.id, id);
        check_region(w, h, class, &r, reg, &lab, &evid)?;
    }
    Ok(())
}

fn check_region(
    w: usize,
    h: usize,
    class: &[u8],
    r: &Regions,
    reg: &Region,
    lab: &dyn Fn(i32, i32) -> Option<u32>,
    evid: &dyn Fn(i32, i32) -> (u8, u8),
) -> Result<(), TestCaseError> {
    let id = reg.id;
    let squares: Vec<(i32, i32)> = (0..h as i32)
        .flat_map(|j| (0..w as i32).map(move |i| (i, j)))
        .filter(|&(i, j)| r.labels[j as usize * w + i as usize] == id)
        .collect();
    let (i, j) = squares[0];
    prop_assert_eq!(reg.full, class[j as usize * w + i as usize] == FULL);
    prop_assert_eq!(reg.squares as usize, squares.len());
    let rect = (
        squares.iter().map(|s| s.0).min().unwrap(),
        squares.iter().map(|s| s.1).min().unwrap(),
        squares.iter().map(|s| s.0).max().unwrap() + 1,
        squares.iter().map(|s| s.1).max().unwrap() + 1,
    );
    prop_assert_eq!(reg.rect, rect);

    // brute-force boundary edges, directed with FULL on the right
    let mut brute: HashSet<((i32, i32), Dirn)> = HashSet::new();
    let mut brute_ext = false;
    let mut brute_nb: Vec<u32> = Vec::new();
    for &(i, j) in &squares {
        // (neighbour, directed edge with the square on the right (clockwise))
        let sides = [
            ((i - 1, j), ((i, j), Dirn::N)),
            ((i, j + 1), ((i, j + 1), Dirn::E)),
            ((i + 1, j), ((i + 1, j + 1), Dirn::S)),
            ((i, j - 1), ((i + 1, j), Dirn::W)),
        ];
        for ((a, b), (p, d)) in sides {
            let l = lab(a, b);
            if l == Some(id) {
                continue;
            }
            match l {
                None | Some(NONE) => brute_ext = true,
                Some(o) => brute_nb.push(o),
            }
            let e = if reg.full {
                (p, d)
            } else {
                // the reverse edge: square on the left
                let (dx, dy) = unit(d);
                let rev = match d {
                    Dirn::N => Dirn::S,
                    Dirn::S => Dirn::N,
                    Dirn::E => Dirn::W,
                    Dirn::W => Dirn::E,
                };
                ((p.0 + dx, p.1 + dy), rev)
            };
            brute.insert(e);
        }
    }
    brute_nb.sort_unstable();
    brute_nb.dedup();
    prop_assert_eq!(r.neighbours(id), brute_nb);
    prop_assert_eq!(reg.touches_unseen, brute_ext);

    // exactly one outer border, first; the rest are holes
    prop_assert!(!reg.borders.is_empty());
    prop_assert!(
        reg.borders[0].outer(reg.full),
        "first border turns {}",
        reg.borders[0].turtle_turns
    );
    let hole_turns = if reg.full { -4 } else { 4 };
    for b in &reg.borders[1..] {
        prop_assert_eq!(b.turtle_turns, hole_turns);
    }
    // holes in ascending (y, x) of their start
    for pair in reg.borders[1..].windows(2) {
        let (a, b) = (pair[0].segments[0].pt1, pair[1].segments[0].pt1);
        prop_assert!((a.1, a.0) < (b.1, b.0));
    }

    // lengths and each unit edge used exactly once over the region's borders
    let total: u32 = reg.borders.iter().map(|b| b.length()).sum();
    prop_assert_eq!(total as usize, brute.len());
    let mut seen: HashSet<((i32, i32), Dirn)> = HashSet::new();
    for b in &reg.borders {
        for (p, d, ext) in unit_edges(b) {
            prop_assert!(seen.insert((p, d)), "edge {:?} {:?} twice", p, d);
            prop_assert!(
                brute.contains(&(p, d)),
                "edge {:?} {:?} not a boundary edge",
                p,
                d
            );
            let (l, rt) = left_right(p, d);
            let (inside, outside) = if reg.full { (rt, l) } else { (l, rt) };
            prop_assert_eq!(lab(inside.0, inside.1), Some(id));
            let o = lab(outside.0, outside.1);
            prop_assert_ne!(o, Some(id));
            prop_assert_eq!(ext, matches!(o, None | Some(NONE)));
        }
    }
    prop_assert_eq!(seen.len(), brute.len());

    for b in &reg.borders {
        let segs = &b.segments;
        let n = segs.len();
        prop_assert!(n >= 4);
        // start: lowest (y, x) point of the circuit
        let low = unit_edges(b)
            .iter()
            .map(|e| (e.0 .1, e.0 .0))
            .min()
            .unwrap();
        prop_assert_eq!((segs[0].pt1.1, segs[0].pt1.0), low);
        let mut turns = 0;
        for k in 0..n {
            let s = &segs[k];
            let t = &segs[(k + 1) % n];
            let (dx, dy) = unit(s.dirn);
            prop_assert!(s.len >= 1);
            prop_assert_eq!(
                s.pt2,
                (s.pt1.0 + dx * s.len as i32, s.pt1.1 + dy * s.len as i32)
            );
            prop_assert_eq!(s.pt2, t.pt1);
            prop_assert!((s.dirn, s.exterior) != (t.dirn, t.exterior));
            // turtle turns from the segment directions
            let (ex, ey) = unit(t.dirn);
            let cross = dx * ey - dy * ex; // +1 left, -1 right
            turns -= cross;
            // evidence: run-lengths summing to len, runs differ, chunks right
            let cnt: u32 = s.evidence.iter().map(|e| e.1).sum();
            prop_assert_eq!(cnt, s.len);
            for pair in s.evidence.windows(2) {
                prop_assert_ne!(pair[0].0, pair[1].0);
            }
            let mut chunks = Vec::new();
            for (c, m) in &s.evidence {
                prop_assert!(*m >= 1);
                for _ in 0..*m {
                    chunks.push(*c);
                }
            }
            for (k, c) in chunks.iter().enumerate() {
                let p = (s.pt1.0 + dx * k as i32, s.pt1.1 + dy * k as i32);
                let (l, rt) = left_right(p, s.dirn);
                let (inside, outside) = if reg.full { (rt, l) } else { (l, rt) };
                let own = evid(inside.0, inside.1);
                let other = if s.exterior {
                    NO_EV
                } else {
                    evid(outside.0, outside.1)
                };
                let want = if reg.full {
                    Chunk {
                        full_side: own,
                        free_side: other,
                    }
                } else {
                    Chunk {
                        full_side: other,
                        free_side: own,
                    }
                };
                prop_assert_eq!(*c, want);
            }
        }
        prop_assert_eq!(turns, b.turtle_turns);
        // max_resegs by brute force: longest cyclic run from every start
        let mut best = 0u32;
        for s0 in 0..n {
            let mut m = 0;
            while m < n && segs[(s0 + m) % n].exterior {
                m += 1;
            }
            best = best.max(m as u32);
        }
        prop_assert_eq!(b.max_resegs, best);
    }

    // surrounded_by by brute force over the outer border's edges
    let want = if brute_ext {
        None
    } else {
        let mut faces: Vec<u32> = unit_edges(&reg.borders[0])
            .iter()
            .map(|&(p, d, _)| {
                let (l, rt) = left_right(p, d);
                let o = if reg.full { l } else { rt };
                lab(o.0, o.1).unwrap()
            })
            .collect();
        faces.sort_unstable();
        faces.dedup();
        if faces.len() == 1 {
            Some(faces[0])
        } else {
            None
        }
    };
    prop_assert_eq!(r.surrounded_by(id), want);
    Ok(())
}

fn grid_strategy() -> impl Strategy<Value = (usize, usize, Vec<u8>, Vec<(u8, u8)>)> {
    (1usize..=12, 1usize..=12, 0u32..4).prop_flat_map(|(w, h, mode)| {
        let n = w * h;
        // mode 0: uniform classes; 1: few UNSEEN; 2: FULL/FREE only; 3: mostly FREE
        let cls = match mode {
            0 => prop::collection::vec(0u8..3, n).boxed(),
            1 => {
                prop::collection::vec(prop::sample::select(vec![0u8, 0, 0, 1, 1, 1, 2]), n).boxed()
            }
            2 => prop::collection::vec(0u8..2, n).boxed(),
            _ => prop::collection::vec(prop::sample::select(vec![0u8, 0, 0, 0, 1, 2]), n).boxed(),
        };
        let ev = prop::collection::vec((0u8..3, 0u8..3), n);
        (Just(w), Just(h), cls, ev)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn random_grids_agree_with_brute_force((w, h, class, ev) in grid_strategy()) {
        check_all(w, h, &class, &ev)?;
    }
}

#[test]
fn checkerboard_every_square_its_own_region() {
    let (w, h) = (6, 5);
    let class: Vec<u8> = (0..w * h)
        .map(|k| (((k % w) + (k / w)) % 2) as u8)
        .collect();
    let ev = vec![(1, 1); w * h];
    let r = find_regions(w, h, &class, &ev).unwrap();
    assert_eq!(r.regions.len(), w * h);
    check_all(w, h, &class, &ev).unwrap();
    for reg in &r.regions {
        assert_eq!(reg.borders.len(), 1);
        assert_eq!(reg.borders[0].length(), 4);
    }
}
