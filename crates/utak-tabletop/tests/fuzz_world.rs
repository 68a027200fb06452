//! Fuzzing world validation, `Tabletop::new` and random action sequences: whatever a world
//! spec or an action's arguments hold, nothing panics. A refused world is an `Err` naming a
//! field; a refused argument (NaN, infinite) is an `ActionError`; an accepted world satisfies
//! the invariants and keeps them under any sequence of actions.
//!
//! Case counts are small by default (CI, a fixed seed, about a second) and scale with
//! `UTAK_DEEP=n` (n times as many cases, fresh seeds each run; `PROPTEST_CASES` is not read).
//! Failures are not persisted (no regression files).
//!
//! Every fault found here became a regression test at the end, one minimal reproducer each;
//! all are fixed and run with the rest (a new fault found is pinned there the same way).

use proptest::prelude::*;
use proptest::test_runner::{Config as PtConfig, RngSeed};
use utak_tabletop::geom::P2;
use utak_tabletop::world::{ObjectSpec, WorldSpec};
use utak_tabletop::{scenes, ActionError, Config, Grasp, Mode, Response, Tabletop};

/// Case-count multiplier: `UTAK_DEEP=n` runs `n` times as many random cases.
fn deep() -> u32 {
    std::env::var("UTAK_DEEP").ok().and_then(|s| s.parse().ok()).unwrap_or(1).max(1)
}

/// `cases` per property (times `UTAK_DEEP`); a fixed seed by default, so CI is repeatable, and
/// a fresh one for a deeper hunt.
fn config(cases: u32) -> PtConfig {
    let rng_seed = if deep() == 1 { RngSeed::Fixed(0x5eed_f022) } else { RngSeed::Random };
    let cases = cases * deep();
    PtConfig { cases, max_global_rejects: 1024 + cases / 2, failure_persistence: None, max_shrink_iters: 2000, rng_seed, ..PtConfig::default() }
}

// ---------------------------------------------------------------------------------------
// values
// ---------------------------------------------------------------------------------------

/// Any f64 a file or a caller could hand over: ordinary, huge, tiny, subnormal, NaN, infinite.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -50.0f64..50.0,
        1 => prop::sample::select(vec![
            0.0, -0.0, 0.5, 1.0, -1.0, 1e-9, 1e-300, 5e-324, 1e9, 1e18, 1e300, -1e300, f64::MAX, f64::MIN,
            f64::MIN_POSITIVE, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 16384.0, 16385.0, 2f64.powi(53),
        ]),
        1 => any::<f64>(),
    ]
}

/// A coordinate: mostly on a small TABLE, sometimes anything.
fn coord(side: f64) -> impl Strategy<Value = f64> {
    prop_oneof![6 => 0.0f64..side, 1 => (0u32..=side as u32).prop_map(f64::from), 1 => any_f64()]
}

fn point(side: f64) -> impl Strategy<Value = P2> {
    (coord(side), coord(side)).prop_map(|(x, y)| P2::new(x, y))
}

fn ring(side: f64, max: usize) -> impl Strategy<Value = Vec<P2>> {
    let s = side.max(4.0); // the shaped rings need room (on a smaller TABLE they stick out)
    prop_oneof![
        4 => prop::collection::vec(point(side), 0..max),
        // A random rectangle: often valid.
        2 => (0.5f64..s / 2.0, 0.5f64..s / 2.0, 0.2f64..s / 2.0, 0.2f64..s / 2.0).prop_map(|(x, y, w, h)| {
            vec![P2::new(x, y), P2::new(x + w, y), P2::new(x + w, y + h), P2::new(x, y + h)]
        }),
        // A star (often concave), sometimes self-intersecting when shuffled by shrinking.
        1 => (1.0f64..s - 1.0, 1.0f64..s - 1.0, 0.3f64..4.0, prop::collection::vec(0.2f64..1.0, 3..12)).prop_map(
            |(cx, cy, r, rs)| {
                let n = rs.len() as f64;
                rs.iter()
                    .enumerate()
                    .map(|(k, f)| {
                        let a = k as f64 * std::f64::consts::TAU / n;
                        P2::new(cx + r * f * a.cos(), cy + r * f * a.sin())
                    })
                    .collect()
            }
        ),
    ]
}

fn colour() -> impl Strategy<Value = char> {
    prop_oneof![8 => (b'A'..=b'Z').prop_map(char::from), 1 => any::<char>(), 1 => Just('B')]
}

fn name() -> impl Strategy<Value = String> {
    prop_oneof![6 => "[a-z]{1,3}", 1 => Just(String::new()), 1 => any::<String>(), 1 => Just("a".to_string())]
}

fn object(side: f64) -> impl Strategy<Value = ObjectSpec> {
    (name(), colour(), any::<bool>(), ring(side, 9)).prop_map(|(name, colour, movable, polygon)| ObjectSpec {
        name,
        colour,
        movable,
        polygon,
    })
}

fn size() -> impl Strategy<Value = usize> {
    prop_oneof![8 => 1usize..40, 1 => prop::sample::select(vec![0usize, 1, 2, 16384, 16385, 1 << 20, usize::MAX])]
}

fn mode() -> impl Strategy<Value = Mode> {
    prop::sample::select(vec![Mode::Digital, Mode::Thesis1979, Mode::Exact, Mode::Focus])
}

fn cfg() -> impl Strategy<Value = Config> {
    (
        mode(),
        prop_oneof![4 => Just(0.01), 2 => 1e-4f64..0.5, 1 => any_f64()],
        prop_oneof![4 => Just(0.02), 2 => 0.0f64..0.5, 1 => any_f64()],
        any::<bool>(),
        0u32..=12,
    )
        .prop_map(|(mode, epsilon, min_gap, strict_grasp, focus_levels)| Config {
            mode,
            epsilon,
            min_gap,
            strict_grasp,
            focus_levels,
        })
}

/// A whole random spec. Large sizes come with small rings, so building stays cheap.
fn spec() -> impl Strategy<Value = WorldSpec> {
    (size(), size()).prop_flat_map(|(w, h)| {
        let side = (w.min(h).clamp(1, 40)) as f64;
        let verge = prop_oneof![
            3 => Just(WorldSpec::room(w.clamp(1, 40), h.clamp(1, 40), P2::new(0.0, 0.0)).verge),
            1 => ring(side, 7),
        ];
        (Just(w), Just(h), verge, prop::collection::vec(object(side), 0..5), point(side), any_f64())
            .prop_map(|(width, height, verge, objects, utak, heading)| WorldSpec { width, height, verge, objects, utak, heading })
    })
}

/// A random action with its arguments.
#[derive(Clone, Copy, Debug)]
enum Act {
    Slide(f64, f64),
    Hold(Grasp),
    Letgo,
    Pushto(f64, f64),
    Turn(f64),
}

fn act() -> impl Strategy<Value = Act> {
    let amount = || prop_oneof![6 => -8.0f64..8.0, 1 => any_f64()];
    let dir = || prop_oneof![3 => (0u8..8).prop_map(|k| f64::from(k) * std::f64::consts::FRAC_PI_4), 3 => -7.0f64..7.0, 1 => any_f64()];
    prop_oneof![
        4 => (amount(), dir()).prop_map(|(d, t)| Act::Slide(d, t)),
        3 => prop_oneof![
            Just(Grasp::Any),
            dir().prop_map(Grasp::Direction),
            any::<u8>().prop_map(Grasp::Colour),
            (b'A'..=b'Z').prop_map(Grasp::Colour),
        ]
        .prop_map(Act::Hold),
        1 => Just(Act::Letgo),
        4 => (amount(), dir()).prop_map(|(d, t)| Act::Pushto(d, t)),
        4 => prop_oneof![4 => -4.0f64..4.0, 1 => any_f64()].prop_map(Act::Turn),
    ]
}

/// Apply an action: `Err` only for a non-finite argument, and then nothing changed.
fn apply(t: &mut Tabletop, a: Act) -> Result<(), TestCaseError> {
    let before = t.fingerprint();
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    let (r, args): (Result<_, ActionError>, Vec<f64>) = match a {
        Act::Slide(d, dir) => (t.slide(d, dir), vec![d, dir]),
        Act::Hold(g) => (t.hold(g), if let Grasp::Direction(d) = g { vec![d] } else { vec![] }),
        Act::Letgo => (Ok(t.letgo()), vec![]),
        Act::Pushto(d, dir) => (t.pushto(d, dir), vec![d, dir]),
        Act::Turn(phi) => (t.turn(phi), vec![phi]),
    };
    match r {
        Ok(r) => {
            prop_assert!(finite(&args), "{a:?} accepted a non-finite argument: {r:?}");
            prop_assert!(r.achieved.abs() <= r.intended.abs() + 1e-12, "{a:?}: {r:?}");
            if r.response == Response::Nil {
                prop_assert_eq!(t.fingerprint(), before, "{:?}: NIL changed the state", a);
            }
        }
        Err(e) => {
            prop_assert!(!finite(&args), "{a:?} refused finite arguments: {e}");
            prop_assert_eq!(t.fingerprint(), before, "{:?}: a refused argument changed the state", a);
        }
    }
    Ok(())
}

/// After an action: the invariants, the senses, the display, all without panicking.
fn look(t: &Tabletop) -> Result<(), TestCaseError> {
    if let Err(e) = t.check_invariants() {
        return Err(TestCaseError::fail(format!("invariants: {e}")));
    }
    let _ = t.retina();
    let _ = t.tactile();
    let _ = t.render_ascii();
    let (i, j) = t.utak_square();
    let _ = t.retina_at(i, j);
    let _ = t.retina_at(i64::MAX, i64::MIN);
    prop_assert!(t.utak().is_finite() && t.heading().is_finite());
    Ok(())
}

// ---------------------------------------------------------------------------------------
// world validation and Tabletop::new
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(512))]

    /// Any spec: `Tabletop::new` answers Ok or Err, never panics; an accepted world holds its
    /// invariants, shows its senses, and the error of a refused one names a field.
    #[test]
    fn new_never_panics_on_random_specs(s in spec(), c in cfg()) {
        match Tabletop::new(&s, c) {
            Ok(t) => {
                look(&t)?;
                prop_assert!(t.bodies().len() == s.objects.len());
            }
            Err(e) => {
                prop_assert!(!e.field.is_empty());
                prop_assert!(!e.to_string().is_empty());
            }
        }
    }
}

/// A valid world to mutate: a cluttered room (any size it takes, odd ones too).
fn valid_spec() -> impl Strategy<Value = WorldSpec> {
    (10usize..56, 0usize..10, any::<u64>()).prop_map(|(size, count, seed)| scenes::cluttered(size, count, seed))
}

/// One mutation of a spec, by path.
#[derive(Clone, Debug)]
enum Mutation {
    Vertex { object: usize, vertex: usize, p: P2 },
    VergeVertex { vertex: usize, p: P2 },
    DropVertex { object: usize, vertex: usize },
    DuplicateVertex { object: usize, vertex: usize },
    ReverseRing { object: usize },
    Colour { object: usize, c: char },
    Name { object: usize, n: String },
    Movable { object: usize },
    CopyObject { object: usize },
    Utak(P2),
    Heading(f64),
    Size(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let ix = || any::<prop::sample::Index>();
    prop_oneof![
        4 => (ix(), ix(), point(60.0)).prop_map(|(o, v, p)| Mutation::Vertex { object: o.index(64), vertex: v.index(64), p }),
        1 => (ix(), point(60.0)).prop_map(|(v, p)| Mutation::VergeVertex { vertex: v.index(64), p }),
        1 => (ix(), ix()).prop_map(|(o, v)| Mutation::DropVertex { object: o.index(64), vertex: v.index(64) }),
        1 => (ix(), ix()).prop_map(|(o, v)| Mutation::DuplicateVertex { object: o.index(64), vertex: v.index(64) }),
        1 => ix().prop_map(|o| Mutation::ReverseRing { object: o.index(64) }),
        1 => (ix(), colour()).prop_map(|(o, c)| Mutation::Colour { object: o.index(64), c }),
        1 => (ix(), name()).prop_map(|(o, n)| Mutation::Name { object: o.index(64), n }),
        1 => ix().prop_map(|o| Mutation::Movable { object: o.index(64) }),
        1 => ix().prop_map(|o| Mutation::CopyObject { object: o.index(64) }),
        1 => point(60.0).prop_map(Mutation::Utak),
        1 => any_f64().prop_map(Mutation::Heading),
        1 => (size(), size()).prop_map(|(w, h)| Mutation::Size(w, h)),
    ]
}

fn mutate(s: &mut WorldSpec, m: &Mutation) {
    let n = s.objects.len();
    let pick = |k: usize| if n == 0 { None } else { Some(k % n) };
    match m.clone() {
        Mutation::Vertex { object, vertex, p } => {
            if let Some(o) = pick(object) {
                let r = &mut s.objects[o].polygon;
                let len = r.len();
                r[vertex % len] = p;
            }
        }
        Mutation::VergeVertex { vertex, p } => {
            let len = s.verge.len();
            s.verge[vertex % len] = p;
        }
        Mutation::DropVertex { object, vertex } => {
            if let Some(o) = pick(object) {
                let r = &mut s.objects[o].polygon;
                if !r.is_empty() {
                    let len = r.len();
                    r.remove(vertex % len);
                }
            }
        }
        Mutation::DuplicateVertex { object, vertex } => {
            if let Some(o) = pick(object) {
                let r = &mut s.objects[o].polygon;
                if !r.is_empty() {
                    let k = vertex % r.len();
                    r.insert(k, r[k]);
                }
            }
        }
        Mutation::ReverseRing { object } => {
            if let Some(o) = pick(object) {
                s.objects[o].polygon.reverse();
            }
        }
        Mutation::Colour { object, c } => {
            if let Some(o) = pick(object) {
                s.objects[o].colour = c;
            }
        }
        Mutation::Name { object, n: name } => {
            if let Some(o) = pick(object) {
                s.objects[o].name = name;
            }
        }
        Mutation::Movable { object } => {
            if let Some(o) = pick(object) {
                s.objects[o].movable = !s.objects[o].movable;
            }
        }
        Mutation::CopyObject { object } => {
            if let Some(o) = pick(object) {
                let mut c = s.objects[o].clone();
                c.name.push('2');
                s.objects.push(c);
            }
        }
        Mutation::Utak(p) => s.utak = p,
        Mutation::Heading(h) => s.heading = h,
        Mutation::Size(w, h) => {
            s.width = w;
            s.height = h;
        }
    }
}

proptest! {
    #![proptest_config(config(384))]

    /// A valid world with a few fields mutated: Ok (and then sound) or Err, never a panic.
    #[test]
    fn new_never_panics_on_mutated_valid_worlds(
        s in valid_spec(),
        ms in prop::collection::vec(mutation(), 1..4),
        c in cfg(),
    ) {
        prop_assert!(Tabletop::new(&s, Config::default()).is_ok(), "the unmutated world is valid");
        let mut m = s.clone();
        for x in &ms {
            mutate(&mut m, x);
        }
        if let Ok(mut t) = Tabletop::new(&m, c) {
            look(&t)?;
            // An accepted world can be acted in.
            for a in [Act::Hold(Grasp::Any), Act::Pushto(1.0, 1.0), Act::Turn(0.3), Act::Letgo, Act::Slide(2.0, 4.0)] {
                apply(&mut t, a)?;
                look(&t)?;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// random action sequences
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(256))]

    /// Any sequence of actions, with any arguments, in any mode: no panic, refusals only for
    /// non-finite arguments, and the invariants after every action.
    #[test]
    fn random_actions_never_panic(
        s in valid_spec(),
        c in cfg().prop_filter("a valid configuration", |c| c.epsilon.is_finite() && c.epsilon > 0.0 && c.epsilon < 1.0
            && c.min_gap.is_finite() && (0.0..1.0).contains(&c.min_gap)),
        acts in prop::collection::vec(act(), 1..40),
    ) {
        let mut t = Tabletop::new(&s, c.clone()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        // scenes::cluttered puts a movable L ("held") just east of Utak: grasp it first half the time.
        if acts.len() % 2 == 0 {
            let _ = t.hold(Grasp::Any);
        }
        for a in acts {
            apply(&mut t, a)?;
            look(&t)?;
        }
    }

    /// `restore` with any poses: Ok (then the invariants hold) or Err, never a panic.
    #[test]
    fn restore_never_panics(
        s in valid_spec(),
        m in mode(),
        utak in point(60.0),
        heading in any_f64(),
        holding in prop::option::of(0usize..12),
        poses in prop::collection::vec((any_f64(), point(60.0)), 0..12),
    ) {
        let mut t = Tabletop::new(&s, Config { mode: m, ..Config::default() }).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let mut poses = poses;
        if poses.len() > t.bodies().len() || (poses.len() + 1) % 3 != 0 {
            poses.resize(t.bodies().len(), (0.0, P2::new(0.0, 0.0)));
        }
        let _ = t.restore(utak, heading, holding, &poses);
        let _ = t.retina();
        let _ = t.tactile();
        let _ = t.render_ascii();
    }
}

// ---------------------------------------------------------------------------------------
// faults found by fuzzing, fixed: minimal reproducers as regression tests
// ---------------------------------------------------------------------------------------

/// `thesis1979` turns stepped 10 degrees at a time over the whole angle: `turn(1e5)` took
/// seconds, `turn(1e7)` minutes, `turn(1e300)` never returned. (Found by fuzzing; fixed: a
/// turn of more than a revolution steps through the first revolution and the last step.)
#[test]
fn thesis1979_huge_turn_terminates() {
    let mut t = Tabletop::new(&scenes::cluttered(32, 1, 0), Config { mode: Mode::Thesis1979, ..Config::default() }).unwrap();
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    let start = std::time::Instant::now();
    let _ = t.turn(1e5);
    assert!(start.elapsed().as_secs_f64() < 0.2, "turn(1e5) took {:?}", start.elapsed());
    for phi in [1e300, -1e300, f64::MAX, 1e17 + 0.5, -7e6] {
        let start = std::time::Instant::now();
        let r = t.turn(phi).unwrap();
        assert!(start.elapsed().as_secs_f64() < 0.2, "turn({phi}) took {:?}", start.elapsed());
        assert!(r.achieved.abs() <= phi.abs() && r.achieved * phi >= 0.0, "{r:?}");
        t.check_invariants().unwrap();
    }
}

/// `scenes::cluttered` with an odd size put Utak on the integer point `size / 2`, on a corner
/// of the L it places east of him, so the world it returned was refused. (Found by fuzzing;
/// fixed: the middle is the integer `size / 2`.)
#[test]
fn cluttered_odd_size_is_a_valid_world() {
    for size in [21, 33, 65] {
        let w = scenes::cluttered(size, 5, 1);
        assert!(Tabletop::new(&w, Config::default()).is_ok(), "size {size}: {:?}", Tabletop::new(&w, Config::default()).err());
    }
}

/// `restore` refuses an object's pose off the TABLE (digital mode), one overlapping a fixed
/// object (exact mode), and NaN. (Found by fuzzing; fixed by the restore checks.)
#[test]
fn restore_refuses_impossible_poses() {
    let mut w = WorldSpec::room(20, 20, P2::new(3.5, 3.5));
    let sq = |x: f64, y: f64, s: f64| vec![P2::new(x, y), P2::new(x + s, y), P2::new(x + s, y + s), P2::new(x, y + s)];
    w.objects.push(ObjectSpec { name: "box".into(), colour: 'A', movable: true, polygon: sq(5.0, 5.0, 2.0) });
    w.objects.push(ObjectSpec { name: "wall".into(), colour: 'W', movable: false, polygon: sq(12.0, 5.0, 2.0) });
    let mut t = Tabletop::new(&w, Config::default()).unwrap();
    assert!(t.restore(P2::new(3.5, 3.5), 0.0, None, &[(0.0, P2::new(100.0, 0.0)), (0.0, P2::new(0.0, 0.0))]).is_err(), "off the TABLE");
    let mut t = Tabletop::new(&w, Config { mode: Mode::Exact, ..Config::default() }).unwrap();
    assert!(t.restore(P2::new(3.5, 3.5), 0.0, None, &[(0.0, P2::new(7.0, 0.0)), (0.0, P2::new(0.0, 0.0))]).is_err(), "onto the wall");
    let mut t = Tabletop::new(&w, Config::default()).unwrap();
    assert!(t.restore(P2::new(3.5, 3.5), f64::NAN, None, &[(0.0, P2::new(0.0, 0.0)), (0.0, P2::new(0.0, 0.0))]).is_err(), "NaN heading");
    let mut t = Tabletop::new(&w, Config::default()).unwrap();
    assert!(t.restore(P2::new(3.5, 3.5), 0.0, None, &[(f64::NAN, P2::new(0.0, 0.0)), (0.0, P2::new(0.0, 0.0))]).is_err(), "NaN theta");
}

/// In the exact mode with `min_gap = 0` a slide through a vertex exactly found no contact:
/// Utak slid through the verge's corner off the TABLE, or onto a square's corner (no contact
/// at the end of the slide) and then straight into the square. (Found by the soak; fixed: a
/// point's contact with a shape is taken with its whole ring, `contact::point_ring`, not with
/// the open interiors of its triangles.)
#[test]
fn exact_min_gap_0_never_enters_an_object() {
    let room = WorldSpec::room(20, 20, P2::new(10.5, 10.5));
    let mut t = Tabletop::new(&room, Config { mode: Mode::Exact, min_gap: 0.0, ..Config::default() }).unwrap();
    let r = t.slide(30.0, 5.0 * std::f64::consts::FRAC_PI_4).unwrap(); // SW, through the verge's corner (0.5, 0.5)
    assert_eq!(r.response, Response::Hit, "Utak at {:?}: {r:?}", t.utak());
    let mut w = WorldSpec::room(20, 20, P2::new(10.0, 5.0));
    w.objects.push(ObjectSpec {
        name: "square".into(),
        colour: 'A',
        movable: true,
        polygon: vec![P2::new(10.0, 10.0), P2::new(14.0, 10.0), P2::new(14.0, 14.0), P2::new(10.0, 14.0)],
    });
    let mut t = Tabletop::new(&w, Config { mode: Mode::Exact, min_gap: 0.0, ..Config::default() }).unwrap();
    let r = t.slide(5.0, 0.0).unwrap();
    assert_eq!(r.response, Response::Hit, "reached the corner: {r:?}");
    t.slide(2.0, std::f64::consts::FRAC_PI_4).unwrap();
    let p = t.utak();
    assert!(!(p.x > 10.0 && p.x < 14.0 && p.y > 10.0 && p.y < 14.0), "Utak at {p:?} is inside the square");
}

/// The focus mode let Utak into an object: a slide that ends exactly on a vertex found no
/// contact (OK, full distance), and from there he slid into the object. (The soak also found
/// him entering an object within his own finest focus cell when `epsilon` is below the cell,
/// 1/128 by default, and with `focus_levels = 0` within his own square. Fixed: a level's
/// contact counts a cell touched at the previous level's contact, and Utak's own last-level
/// cell, when occupied, by the Cartesian point contact.)
#[test]
fn focus_never_enters_an_object() {
    let mut w = WorldSpec::room(20, 20, P2::new(4.5, 4.5));
    w.objects.push(ObjectSpec {
        name: "brick".into(),
        colour: 'A',
        movable: true,
        polygon: vec![P2::new(6.0, 4.0), P2::new(14.0, 4.0), P2::new(14.0, 6.0), P2::new(6.0, 6.0)],
    });
    let mut t = Tabletop::new(&w, Config { mode: Mode::Focus, ..Config::default() }).unwrap();
    // From (4.5, 4.5) exactly onto the corner (6, 4) (the floats land there exactly).
    let r = t.slide(1.5811388300841898, 1.892546881191539).unwrap();
    assert_eq!(r.response, Response::Hit, "reached the corner {:?}: {r:?}", t.utak());
    t.slide(3.6, std::f64::consts::FRAC_PI_4).unwrap();
    let p = t.utak();
    assert!(!(p.x > 6.0 && p.x < 14.0 && p.y > 4.0 && p.y < 6.0), "Utak at {p:?} is inside the brick");
}

/// `Config::focus_levels` was not bounded by `Tabletop::new` (the Python binding refused more
/// than 30), and with 62 levels or more a slide panicked in the digitisation of the focus
/// cells. (Found by fuzzing; fixed: `Tabletop::new` refuses more than `MAX_FOCUS_LEVELS`.)
#[test]
fn focus_levels_are_bounded() {
    let w = WorldSpec::room(20, 20, P2::new(3.5, 3.5));
    for levels in [64, 1100] {
        if let Ok(mut t) = Tabletop::new(&w, Config { mode: Mode::Focus, focus_levels: levels, ..Config::default() }) {
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| t.slide(30.0, 1.0)));
            assert!(r.is_ok(), "focus_levels {levels}: Tabletop::new accepted it and the slide panicked");
        }
    }
}

/// A ring with coordinates whose products overflow (1e300 * 1e9) makes the exact orientation
/// test meet NaN: `Tabletop::new` panics in `simple.rs` (`partial_cmp(..).unwrap()`), before
/// the check that the vertices lie on the TABLE would have refused them. From Python,
/// `World.from_dict` raised pyo3's PanicException (a BaseException). (Found by fuzzing;
/// fixed by the rewrite of the simple-polygon check.)
#[test]
fn huge_coordinates_are_refused() {
    let mut w = WorldSpec::room(2, 1, P2::new(0.0, 0.0));
    w.verge = vec![P2::new(0.0, 1e300), P2::new(1e9, 0.0), P2::new(0.0, 0.0)];
    assert!(std::panic::catch_unwind(|| Tabletop::new(&w, Config::default()).is_err()).unwrap_or(false));
}

/// After a turn by a huge angle (1e17 radians: the object's angle was kept unreduced, where
/// one ulp is 16 radians) a small turn rotated the held object by another angle than the one
/// answered and checked for contacts, so it could end outside the verge or in another object.
/// (Found by fuzzing; fixed: object angles and the heading are kept reduced.)
#[test]
fn turn_after_a_huge_turn_is_exact() {
    let mut t = Tabletop::new(&scenes::cluttered(32, 1, 0), Config::default()).unwrap();
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    t.turn(1e17).unwrap();
    let k = t.holding().unwrap();
    let before: Vec<P2> = t.bodies()[k].current().to_vec();
    let pivot = t.utak();
    let r = t.turn(0.3).unwrap();
    let want: Vec<P2> = before.iter().map(|&v| pivot + (v - pivot).rotated_cw(r.achieved)).collect();
    let err = t.bodies()[k].current().iter().zip(&want).map(|(a, b)| (*a - *b).norm()).fold(0.0, f64::max);
    assert!(err < 1e-9, "turned {} but the object moved {err} away from that rotation", r.achieved);
}

/// An `epsilon` below the geometric tolerance (1e-9) was accepted, and Utak then halted on the
/// boundary of an occupied square (a position no world file may give him). (Found by fuzzing;
/// fixed: a halt within `TOL` of an occupied square backs off further, for any `epsilon`.)
#[test]
fn tiny_epsilon_keeps_utak_off_occupied_squares() {
    let w = WorldSpec::room(20, 20, P2::new(10.5, 10.5));
    match Tabletop::new(&w, Config { epsilon: 1e-12, ..Config::default() }) {
        Err(e) => assert_eq!(e.field, "epsilon"),
        Ok(mut t) => {
            t.slide(100.0, 0.0).unwrap();
            assert!(t.check_invariants().is_ok(), "{:?}: {:?}", t.utak(), t.check_invariants());
        }
    }
}

// ---------------------------------------------------------------------------------------
// regressions beside the fixes above
// ---------------------------------------------------------------------------------------

/// The thesis1979 turn as it was: every 10 degrees over the whole angle, then bisection of
/// the obstructed step to 2 degrees (the reference the reduced turn must agree with).
fn thesis1979_reference(t: &Tabletop, phi: f64) -> (f64, Response) {
    let k = t.holding().unwrap();
    let pivot = t.utak();
    let (w, h) = (t.width(), t.height());
    let collides = |a: f64| {
        let poly = t.bodies()[k].turned_polygon(pivot, a.copysign(phi));
        let mut hit = false;
        utak_tabletop::digital::digitize(&[&poly[..]], w, h, |i, j| {
            hit |= t.occupied(i as i64, j as i64) && t.object_at(i as i64, j as i64) != Some(k);
        });
        hit || poly.iter().any(|p| p.x < 0.0 || p.y < 0.0 || p.x > w as f64 || p.y > h as f64)
    };
    let (step, tol) = (10f64.to_radians(), 2f64.to_radians());
    let mut good = 0.0;
    while good < phi.abs() {
        let next = (good + step).min(phi.abs());
        if collides(next) {
            let mut bad = next;
            while bad - good > tol {
                let mid = 0.5 * (good + bad);
                if collides(mid) {
                    bad = mid;
                } else {
                    good = mid;
                }
            }
            return (good.copysign(phi), Response::Hit);
        }
        good = next;
    }
    (phi, Response::Ok)
}

/// A stick held at one end and a post the 10 degree steps jump over (figure III.11): Utak at
/// (15.5, 15.5), the stick north of him, the post's square (16, 25) about 5 degrees clockwise
/// of it, free of the stick at 0 and at 10 degrees.
fn stick_and_post() -> Tabletop {
    let mut w = WorldSpec::room(32, 32, P2::new(15.5, 15.5));
    let rect = |x0: f64, y0: f64, x1: f64, y1: f64| vec![P2::new(x0, y0), P2::new(x1, y0), P2::new(x1, y1), P2::new(x0, y1)];
    w.objects.push(ObjectSpec { name: "stick".into(), colour: 'S', movable: true, polygon: rect(15.4, 16.2, 15.6, 26.0) });
    w.objects.push(ObjectSpec { name: "post".into(), colour: 'P', movable: false, polygon: rect(16.3, 25.3, 16.7, 25.7) });
    let mut t = Tabletop::new(&w, Config { mode: Mode::Thesis1979, ..Config::default() }).unwrap();
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    t
}

/// A thesis1979 turn of several revolutions answers what stepping through the whole angle
/// answers, and puts the object where that leaves it: in cluttered rooms (hits within the
/// first revolution) and past a post the steps jump over (a hit in the last step only).
#[test]
fn thesis1979_turns_of_many_revolutions_agree_with_stepping() {
    let tau = std::f64::consts::TAU;
    let five = 5f64.to_radians();
    let mut cases: Vec<Tabletop> = vec![stick_and_post()];
    for seed in 0..24u64 {
        let mut t = Tabletop::new(&scenes::cluttered(22 + seed as usize % 7, 40, seed), Config { mode: Mode::Thesis1979, ..Config::default() }).unwrap();
        assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
        let _ = t.pushto(1.0 + (seed % 5) as f64, seed as f64 * 0.7);
        cases.push(t);
    }
    let mut late_hits = 0;
    for (n, t) in cases.iter().enumerate() {
        for phi in [0.5, 7.0, -7.0, 13.3, tau + 1e-9, 3.0 * tau + five, -(2.0 * tau + five), 30.0, -45.5, 4.0 * tau + 0.8 * five] {
            let (want, resp) = thesis1979_reference(t, phi);
            let mut u = t.clone();
            let k = u.holding().unwrap();
            let pivot = u.utak();
            let r = u.turn(phi).unwrap();
            assert_eq!(r.response, resp, "case {n}, turn({phi}): {r:?}, stepping {want}");
            assert!((r.achieved - want).abs() < 1e-9, "case {n}, turn({phi}): achieved {} stepping {want}", r.achieved);
            let poly = t.bodies()[k].turned_polygon(pivot, want);
            let err = u.bodies()[k].current().iter().zip(&poly).map(|(a, b)| (*a - *b).norm()).fold(0.0, f64::max);
            assert!(err < 1e-9, "case {n}, turn({phi}): the object is {err} from where stepping leaves it");
            u.check_invariants().unwrap();
            late_hits += usize::from(r.response == Response::Hit && r.achieved.abs() > tau);
        }
    }
    assert!(late_hits >= 2, "no turn hit in its last step after whole revolutions ({late_hits})");
    // The same with a turn of 1e6 revolutions: the post is met in the last step.
    let mut t = stick_and_post();
    let phi = 1e6 * tau + five;
    let r = t.turn(phi).unwrap();
    assert_eq!(r.response, Response::Hit, "{r:?}");
    assert!(r.achieved < phi && r.achieved > phi - five - 1e-6, "{r:?}");
    t.check_invariants().unwrap();
}

/// However far and often the held object turns, its angle and Utak's heading stay within a
/// revolution, agree with each other, and the shape is the base moved rigidly (no drift).
#[test]
fn huge_turns_keep_angles_reduced_and_precise() {
    let tau = std::f64::consts::TAU;
    let mut w = WorldSpec::room(30, 30, P2::new(15.5, 15.5));
    w.objects.push(ObjectSpec {
        name: "L".into(),
        colour: 'L',
        movable: true,
        polygon: vec![P2::new(16.0, 15.0), P2::new(18.5, 15.0), P2::new(18.5, 15.7), P2::new(16.7, 15.7), P2::new(16.7, 17.0), P2::new(16.0, 17.0)],
    });
    for mode in [Mode::Digital, Mode::Thesis1979, Mode::Exact] {
        let mut t = Tabletop::new(&w, Config { mode, ..Config::default() }).unwrap();
        assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
        let base: Vec<P2> = t.bodies()[0].current().to_vec();
        let pivot = t.utak();
        let mut total = 0.0f64; // the rotation so far, reduced
        for (n, phi) in [1e17, 0.3, -1e300, 12345.678, -2.5, 7.0, f64::MAX, 1e-3, -1e17, 3.0].into_iter().cycle().take(60).enumerate() {
            let r = t.turn(phi).unwrap();
            assert_eq!(r.response, Response::Ok, "{mode:?} turn({phi})");
            total = utak_tabletop::geom::reduce_angle(total + utak_tabletop::geom::reduce_angle(r.achieved));
            let b = &t.bodies()[0];
            assert!(b.theta().abs() <= tau && (0.0..=tau).contains(&t.heading()), "{mode:?} #{n}: theta {} heading {}", b.theta(), t.heading());
            let gap = |a: f64, b: f64| {
                let d = (a - b).rem_euclid(tau);
                d.min(tau - d)
            };
            assert!(gap(b.theta(), total) < 1e-9 && gap(t.heading(), total) < 1e-9, "{mode:?} #{n}: theta {} heading {} turned {total}", b.theta(), t.heading());
            let want: Vec<P2> = base.iter().map(|&v| pivot + (v - pivot).rotated_cw(total)).collect();
            let err = b.current().iter().zip(&want).map(|(a, b)| (*a - *b).norm()).fold(0.0, f64::max);
            assert!(err < 1e-9, "{mode:?} #{n}: the L is {err} from its base turned by {total}");
            t.check_invariants().unwrap();
        }
    }
}

/// A halt that the exact closed squares allow but that leaves Utak within `TOL` of an occupied
/// square (grazing incidence: the back-off `epsilon` along the motion is a hair across the
/// square's side; a full slide ending a hair short of a square) backs off further: the
/// invariants hold, in both digital modes, for slides and for pushes.
#[test]
fn grazing_halts_stay_off_occupied_squares() {
    let rect = |x0: f64, y0: f64, x1: f64, y1: f64| vec![P2::new(x0, y0), P2::new(x1, y0), P2::new(x1, y1), P2::new(x0, y1)];
    for mode in [Mode::Digital, Mode::Thesis1979] {
        for eps in [0.01, 0.1, 1e-12, 5e-324] {
            let cfg = Config { mode, epsilon: eps, ..Config::default() };
            // Utak 1e-8 above row 6, a square at (10, 5): east with a drop of 1e-8 over 8 units.
            let mut w = WorldSpec::room(20, 20, P2::new(2.5, 6.0 + 1e-8));
            w.objects.push(ObjectSpec { name: "sq".into(), colour: 'A', movable: false, polygon: rect(10.0, 5.0, 11.0, 6.0) });
            let mut t = Tabletop::new(&w, cfg.clone()).unwrap();
            let r = t.slide(20.0, std::f64::consts::FRAC_PI_2 + (1e-8f64 / 8.0).atan()).unwrap();
            assert_eq!(r.response, Response::Hit, "{mode:?} {eps}: {r:?}");
            t.check_invariants().unwrap_or_else(|e| panic!("{mode:?} {eps}: {e}"));
            // A full slide a hair short of the verge at y = 19.
            let mut t = Tabletop::new(&WorldSpec::room(20, 20, P2::new(10.5, 10.5)), cfg.clone()).unwrap();
            let r = t.slide(8.5 - 1e-12, 0.0).unwrap();
            assert!(r.achieved <= 8.5 - 1e-12, "{r:?}");
            t.check_invariants().unwrap_or_else(|e| panic!("{mode:?} {eps}: {e}"));
            // Pushing a box east along the row, Utak grazing the square at (14, 5) below.
            let mut w = WorldSpec::room(20, 20, P2::new(2.5, 6.0 + 1e-8));
            w.objects.push(ObjectSpec { name: "box".into(), colour: 'C', movable: true, polygon: rect(3.0, 6.0, 4.0, 7.0) });
            w.objects.push(ObjectSpec { name: "sq".into(), colour: 'A', movable: false, polygon: rect(14.0, 4.0, 15.0, 5.0) });
            w.objects.push(ObjectSpec { name: "sq2".into(), colour: 'D', movable: false, polygon: rect(10.0, 5.0, 11.0, 6.0) });
            let mut t = Tabletop::new(&w, cfg.clone()).unwrap();
            assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
            let r = t.pushto(20.0, std::f64::consts::FRAC_PI_2 + (1e-8f64 / 8.0).atan()).unwrap();
            assert_eq!(r.response, Response::Hit, "{mode:?} {eps}: {r:?}");
            t.check_invariants().unwrap_or_else(|e| panic!("{mode:?} {eps}: {e}"));
        }
    }
    // Ordinary halts are the SPEC's number: epsilon before the contact.
    let mut t = Tabletop::new(&WorldSpec::room(20, 20, P2::new(10.5, 10.5)), Config::default()).unwrap();
    assert_eq!(t.slide(100.0, 0.0).unwrap().achieved, 19.0 - 10.5 - 0.01);
}

/// `focus_levels` up to `MAX_FOCUS_LEVELS` works; more is a refusal naming the option.
#[test]
fn focus_levels_up_to_the_maximum() {
    use utak_tabletop::tabletop::MAX_FOCUS_LEVELS;
    let w = WorldSpec::room(20, 20, P2::new(3.5, 3.5));
    let mut t = Tabletop::new(&w, Config { mode: Mode::Focus, focus_levels: MAX_FOCUS_LEVELS, ..Config::default() }).unwrap();
    assert_eq!(t.slide(30.0, 1.0).unwrap().response, Response::Hit);
    t.check_invariants().unwrap();
    for levels in [MAX_FOCUS_LEVELS + 1, 64, u32::MAX] {
        let e = Tabletop::new(&w, Config { mode: Mode::Focus, focus_levels: levels, ..Config::default() }).unwrap_err();
        assert_eq!((e.object.as_deref(), e.field.as_str()), (None, "focus_levels"), "{e}");
        assert!(e.message.contains("at most 30"), "{e}");
    }
}

/// Every size `scenes::cluttered` takes (from 10) gives a valid world with the L ready to
/// grasp; smaller ones are refused by a panic that says so.
#[test]
fn cluttered_every_size_is_a_valid_world() {
    for size in 10..=80 {
        for (count, seed) in [(0, 0), (5, 1), (40, size as u64)] {
            let w = scenes::cluttered(size, count, seed);
            let mut t = Tabletop::new(&w, Config::default()).unwrap_or_else(|e| panic!("size {size}, {count} objects, seed {seed}: {e}"));
            assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok, "size {size}");
            t.check_invariants().unwrap();
        }
    }
    assert!(std::panic::catch_unwind(|| scenes::cluttered(9, 1, 0)).is_err());
}
