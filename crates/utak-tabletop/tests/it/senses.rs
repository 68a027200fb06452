//! Integration tests: UTAK's senses (SPEC §3) against direct counts on the TABLE.
//!
//! The oracle never uses the retina's bitmask window: it asks `Tabletop::occupied` square by
//! square, so a fault in the window's clipping, shifts or popcounts shows up as a mismatch.
//! `UTAK_SENSES_CASES` raises the number of random worlds (default 600, each probed at 8
//! squares plus Utak's own).
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use std::collections::HashMap;
use utak_tabletop::actions::NEIGHBOURS;
use utak_tabletop::geom::P2;
use utak_tabletop::senses::retina::{graylevel, RetinalImpression, Ring, CENTRE, FIELDS, RETINAL_FIELDS, WINDOW};
use utak_tabletop::world::{ObjectSpec, WorldSpec};
use utak_tabletop::{Config, Tabletop};

/// Direct count: the graylevel of every field with `(ci, cj)` (the centre) counted occupied.
fn oracle(t: &Tabletop, ci: i64, cj: i64) -> Vec<u8> {
    RETINAL_FIELDS
        .iter()
        .map(|f| {
            let mut k = 0;
            for a in 0..f.size as i64 {
                for b in 0..f.size as i64 {
                    let (i, j) = (ci + f.dx as i64 + a, cj + f.dy as i64 + b);
                    if (i, j) == (ci, cj) || t.occupied(i, j) {
                        k += 1;
                    }
                }
            }
            graylevel(k, f.size * f.size)
        })
        .collect()
}

#[test]
fn fields_are_160_in_three_rings() {
    assert_eq!(RETINAL_FIELDS.len(), FIELDS);
    let mut by_ring: HashMap<Ring, Vec<u32>> = HashMap::new();
    for f in &RETINAL_FIELDS {
        by_ring.entry(f.ring()).or_default().push(f.size);
    }
    assert_eq!(by_ring[&Ring::Fovea].len(), 64);
    assert_eq!(by_ring[&Ring::Intermediate].len(), 48);
    assert_eq!(by_ring[&Ring::Periphery].len(), 48);
    assert!(RETINAL_FIELDS[..64].iter().all(|f| f.size == 1));
    assert!(RETINAL_FIELDS[64..112].iter().all(|f| f.size == 2));
    assert!(RETINAL_FIELDS[112..].iter().all(|f| f.size == 4));
}

#[test]
fn fields_cover_the_32x32_window_exactly_once() {
    let mut cover = [[0u32; WINDOW]; WINDOW];
    for f in &RETINAL_FIELDS {
        for a in 0..f.size as i32 {
            for b in 0..f.size as i32 {
                let (i, j) = (f.dx + a + CENTRE as i32, f.dy + b + CENTRE as i32);
                assert!((0..32).contains(&i) && (0..32).contains(&j), "{f:?} leaves the window");
                cover[j as usize][i as usize] += 1;
            }
        }
    }
    assert!(cover.iter().all(|row| row.iter().all(|&c| c == 1)), "{cover:?}");
}

#[test]
fn each_ring_fills_its_square_around_the_inner_one() {
    // Fovea: offsets -3..=4; intermediate fills -7..=8 minus the fovea; periphery -15..=16
    // minus the intermediate square. Fields sit on their own lattice (aligned with the TABLE).
    for f in &RETINAL_FIELDS {
        let (lo, hi, inner) = match f.ring() {
            Ring::Fovea => (-3, 4, None),
            Ring::Intermediate => (-7, 8, Some((-3, 4))),
            Ring::Periphery => (-15, 16, Some((-7, 8))),
        };
        let s = f.size as i32;
        assert!(f.dx >= lo && f.dx + s - 1 <= hi && f.dy >= lo && f.dy + s - 1 <= hi, "{f:?}");
        assert_eq!((f.dx - lo) % s, 0, "{f:?} off its lattice");
        assert_eq!((f.dy - lo) % s, 0, "{f:?} off its lattice");
        if let Some((a, b)) = inner {
            let inside = f.dx >= a && f.dx + s - 1 <= b && f.dy >= a && f.dy + s - 1 <= b;
            assert!(!inside, "{f:?} lies in the inner ring");
        }
    }
}

#[test]
fn utak_is_the_south_west_of_the_four_central_fovea_squares() {
    let centre: Vec<_> = [(0, 0), (1, 0), (0, 1), (1, 1)]
        .iter()
        .map(|&(x, y)| RETINAL_FIELDS.iter().position(|f| f.contains(x, y)).unwrap())
        .collect();
    assert!(centre.iter().all(|&k| RETINAL_FIELDS[k].size == 1));
    // The fovea spans -3..=4, so (0, 0), (1, 1) are its centre four's SW and NE squares.
    let xs: Vec<i32> = RETINAL_FIELDS[..64].iter().map(|f| f.dx).collect();
    assert_eq!((*xs.iter().min().unwrap(), *xs.iter().max().unwrap()), (-3, 4));
    let ys: Vec<i32> = RETINAL_FIELDS[..64].iter().map(|f| f.dy).collect();
    assert_eq!((*ys.iter().min().unwrap(), *ys.iter().max().unwrap()), (-3, 4));
}

#[test]
fn graylevels_of_each_ring_take_the_values_spec_lists() {
    let seen = |n: u32| (0..=n).map(|k| graylevel(k, n)).collect::<std::collections::BTreeSet<u8>>();
    assert_eq!(seen(1).into_iter().collect::<Vec<_>>(), vec![0, 7]);
    assert_eq!(seen(4).into_iter().collect::<Vec<_>>(), vec![0, 2, 4, 6, 7]);
    assert_eq!(seen(16).into_iter().collect::<Vec<_>>(), (0..=7).collect::<Vec<_>>());
    assert_eq!(graylevel(1, 16), 0);
    assert_eq!(graylevel(15, 16), 7);
}

#[test]
fn empty_room_shows_only_utak_and_the_verge() {
    // 40x40 room, Utak at square (20, 20): the verge ring (row/column 0 and 39) lies 20 and 19
    // squares away, outside the window, so only Utak's own fovea square is grey.
    let t = Tabletop::new(&WorldSpec::room(40, 40, P2::new(20.5, 20.5)), Config::default()).unwrap();
    let r = t.retina();
    for (k, f) in RETINAL_FIELDS.iter().enumerate() {
        assert_eq!(r.levels[k], if (f.dx, f.dy) == (0, 0) { 7 } else { 0 }, "field {k} {f:?}");
    }
    let g = r.grid();
    assert_eq!(g[CENTRE][CENTRE], 7);
    assert_eq!(g.iter().flatten().filter(|&&v| v != 0).count(), 1);
}

#[test]
fn off_table_counts_as_verge() {
    // A 1x1 TABLE: Utak's square is the only one on it; everything else is verge, so every
    // field is full.
    let spec = WorldSpec {
        width: 1,
        height: 1,
        verge: vec![P2::new(0.0, 0.0), P2::new(1.0, 0.0), P2::new(1.0, 1.0), P2::new(0.0, 1.0)],
        objects: vec![],
        utak: P2::new(0.5, 0.5),
        heading: 0.0,
    };
    let t = Tabletop::new(&spec, Config::default()).unwrap();
    assert!(t.retina().levels.iter().all(|&g| g == 7));
    assert_eq!(&t.tactile(), b"BBBBBBBB");
}

#[test]
fn grid_repeats_each_fields_level_on_its_squares() {
    let mut levels = [0u8; FIELDS];
    for (k, g) in levels.iter_mut().enumerate() {
        *g = (k % 8) as u8;
    }
    let r = RetinalImpression { levels };
    let grid = r.grid();
    for (k, f) in RETINAL_FIELDS.iter().enumerate() {
        for a in 0..f.size as i32 {
            for b in 0..f.size as i32 {
                let (i, j) = ((f.dx + a + 15) as usize, (f.dy + b + 15) as usize);
                assert_eq!(grid[j][i], levels[k]);
            }
        }
    }
}

#[test]
fn tactile_order_is_n_ne_e_se_s_sw_w_nw() {
    // One unit square object on each neighbour in turn: only that receptor feels it.
    for (n, &(di, dj)) in NEIGHBOURS.iter().enumerate() {
        let (ci, cj) = (5i64, 5i64);
        let (x, y) = ((ci + di) as f64, (cj + dj) as f64);
        let mut spec = WorldSpec::room(11, 11, P2::new(ci as f64 + 0.5, cj as f64 + 0.5));
        spec.objects.push(ObjectSpec {
            name: "cube".into(),
            colour: 'C',
            movable: true,
            polygon: vec![P2::new(x, y), P2::new(x + 1.0, y), P2::new(x + 1.0, y + 1.0), P2::new(x, y + 1.0)],
        });
        let t = Tabletop::new(&spec, Config::default()).unwrap();
        let mut want = *b"........";
        want[n] = b'C';
        assert_eq!(t.tactile(), want, "neighbour {n} at {:?}", (di, dj));
    }
    assert_eq!((NEIGHBOURS[0], NEIGHBOURS[2], NEIGHBOURS[4], NEIGHBOURS[6]), ((0, 1), (1, 0), (0, -1), (-1, 0)));
}

/// A random world: a room (or a TABLE-sized verge) with a few random triangles and rotated
/// rectangles; objects the loader refuses are dropped one by one, so every case is valid.
fn random_world(seed: u64) -> Tabletop {
    let mut s = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let w = 1 + (next() * 60.0) as usize;
    let h = 1 + (next() * 60.0) as usize;
    let (fw, fh) = (w as f64, h as f64);
    let verge = if next() < 0.5 || w < 3 || h < 3 {
        vec![P2::new(0.0, 0.0), P2::new(fw, 0.0), P2::new(fw, fh), P2::new(0.0, fh)]
    } else {
        WorldSpec::room(w, h, P2::new(0.0, 0.0)).verge
    };
    let mut objects = Vec::new();
    for k in 0..(next() * 8.0) as usize {
        let (cx, cy) = (next() * fw, next() * fh);
        let r = 0.3 + next() * 4.0;
        let a0 = next() * std::f64::consts::TAU;
        let sides = 3 + (next() * 3.0) as usize;
        let polygon = (0..sides)
            .map(|v| {
                let a = a0 + v as f64 * std::f64::consts::TAU / sides as f64;
                P2::new((cx + r * a.sin()).clamp(0.0, fw), (cy + r * a.cos()).clamp(0.0, fh))
            })
            .collect();
        let colour = (b'C' + k as u8) as char;
        objects.push(ObjectSpec { name: format!("o{k}"), colour, movable: next() < 0.5, polygon });
    }
    let utak = P2::new(next() * fw, next() * fh);
    let mut spec = WorldSpec { width: w, height: h, verge, objects, utak, heading: 0.0 };
    loop {
        match Tabletop::new(&spec, Config::default()) {
            Ok(t) => return t,
            Err(e) if e.object.is_some() => spec.objects.retain(|o| Some(&o.name) != e.object.as_ref()),
            Err(_) => {
                // Utak's start is refused: any TABLE square serves, as retina_at is probed
                // wherever we like; put him on a fresh random point (or give up on objects).
                spec.utak = P2::new(next() * fw, next() * fh);
                if next() < 0.1 {
                    spec.objects.clear();
                    spec.verge = vec![P2::new(0.0, 0.0), P2::new(fw, 0.0), P2::new(fw, fh), P2::new(0.0, fh)];
                }
            }
        }
    }
}

fn seed() -> RngSeed {
    std::env::var("PROPTEST_RNG_SEED").ok().and_then(|v| v.parse().ok()).map_or(RngSeed::Fixed(1979), RngSeed::Fixed)
}

fn cases() -> u32 {
    std::env::var("UTAK_SENSES_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(600)
}

proptest! {
    // A fixed seed: the same cases every run (PROPTEST_RNG_SEED overrides it).
    #![proptest_config(ProptestConfig { cases: cases(), rng_seed: seed(), ..ProptestConfig::default() })]

    #[test]
    fn every_graylevel_equals_a_direct_count(seed in any::<u64>(), probes in prop::collection::vec((-20i64..80, -20i64..80), 8)) {
        let t = random_world(seed);
        let (ui, uj) = t.utak_square();
        prop_assert_eq!(t.retina().levels.to_vec(), oracle(&t, ui, uj));
        for (i, j) in probes {
            prop_assert_eq!(t.retina_at(i, j).levels.to_vec(), oracle(&t, i, j), "centre ({}, {})", i, j);
        }
    }

    #[test]
    fn impression_of_any_window_is_the_count_per_field(rows in prop::array::uniform32(any::<u32>()), density in 0u32..4) {
        // About 1/4, 1/2, 3/4 or 7/8 of the squares set, so sparse and dense fields (and
        // every graylevel) occur.
        let rows: [u32; 32] = std::array::from_fn(|j| match density {
            0 => rows[j] & rows[(j + 7) % 32],
            1 => rows[j],
            2 => rows[j] | rows[(j + 3) % 32],
            _ => rows[j] | rows[(j + 3) % 32] | rows[(j + 11) % 32],
        });
        let r = RetinalImpression::from_window(&rows);
        for (k, f) in RETINAL_FIELDS.iter().enumerate() {
            let mut n = 0;
            for b in 0..f.size as i32 {
                for a in 0..f.size as i32 {
                    n += (rows[(f.dy + b + 15) as usize] >> (f.dx + a + 15)) & 1;
                }
            }
            prop_assert_eq!(r.levels[k], graylevel(n, f.size * f.size), "field {} {:?}", k, f);
        }
    }

    #[test]
    fn window_bits_are_the_occupied_squares(seed in any::<u64>(), ci in -40i64..100, cj in -40i64..100) {
        let t = random_world(seed);
        let rows = t.retinal_window(ci, cj);
        for (b, row) in rows.iter().enumerate() {
            for a in 0..32 {
                let want = t.occupied(ci + a as i64 - 15, cj + b as i64 - 15);
                prop_assert_eq!((row >> a) & 1 == 1, want, "square at window ({}, {})", a, b);
            }
        }
    }

    #[test]
    fn tactile_is_the_colours_of_the_neighbours(seed in any::<u64>()) {
        let t = random_world(seed);
        let (ui, uj) = t.utak_square();
        let want: Vec<u8> = NEIGHBOURS.iter().map(|&(di, dj)| t.colour_at(ui + di, uj + dj)).collect();
        prop_assert_eq!(t.tactile().to_vec(), want);
    }

    #[test]
    fn impressions_follow_utak_after_slides(seed in any::<u64>(), moves in prop::collection::vec((0.0f64..12.0, 0.0f64..6.3), 1..6)) {
        let mut t = random_world(seed);
        for (d, dir) in moves {
            t.slide(d, dir).unwrap();
            let (ui, uj) = t.utak_square();
            prop_assert_eq!(t.retina().levels.to_vec(), oracle(&t, ui, uj));
        }
    }
}
