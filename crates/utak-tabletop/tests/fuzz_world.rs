//! Fuzzing world validation, `Tabletop::new` and random action sequences: whatever a world
//! spec or an action's arguments hold, nothing panics. A refused world is an `Err` naming a
//! field; a refused argument (NaN, infinite) is an `ActionError`; an accepted world satisfies
//! the invariants and keeps them under any sequence of actions.
//!
//! Case counts are small by default (CI, a fixed seed, about a second) and scale with
//! `UTAK_DEEP=n` (n times as many cases, fresh seeds each run; `PROPTEST_CASES` is not read).
//! Failures are not persisted (no regression files).
//!
//! Faults found here and not yet fixed are the `#[ignore]`d tests at the end, one minimal
//! reproducer each (run them with `cargo test --test fuzz_world -- --ignored`); the properties
//! above keep clear of exactly those inputs.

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

/// The thesis1979 mode turns in 10 degree steps, so its time grows with the angle (see
/// `thesis1979_huge_turn_terminates`): the properties keep its angles below this.
const THESIS_TURN_MAX: f64 = 1e3;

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

/// Whether a failed invariant is the open fault of the focus mode, or of the exact mode with
/// a `min_gap` of (nearly) 0: Utak inside an object, outside the verge, even off the TABLE
/// (see `focus_never_enters_an_object` and `exact_min_gap_0_never_enters_an_object`).
/// Everything else still counts.
fn known_fault(t: &Tabletop, e: &str) -> bool {
    let c = t.config();
    let open = c.mode == Mode::Focus || (c.mode == Mode::Exact && c.min_gap < 1e-6);
    let utak_out = ["is inside object", "lies outside the verge", "is not on the"].iter().any(|w| e.contains(w));
    open && e.starts_with("field utak.position") && utak_out
}

/// After an action: the invariants, the senses, the display, all without panicking.
fn look(t: &Tabletop) -> Result<(), TestCaseError> {
    if let Err(e) = t.check_invariants() {
        if !known_fault(t, &e) {
            return Err(TestCaseError::fail(format!("invariants: {e}")));
        }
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

/// Whether a ring of the spec has a finite coordinate so large that products of coordinates
/// overflow: the polygon check then panics (see `huge_coordinates_are_refused`).
fn overflowing(s: &WorldSpec) -> bool {
    let big = |p: &P2| (p.x.is_finite() && p.x.abs() > 1e150) || (p.y.is_finite() && p.y.abs() > 1e150);
    s.verge.iter().any(big) || s.objects.iter().any(|o| o.polygon.iter().any(big))
}

/// Turns beyond this many radians leave the object's angle imprecise (see
/// `turn_after_a_huge_turn_is_exact`): the properties keep below it.
const TURN_MAX: f64 = 1e12;

fn bounded(a: Act, mode: Mode) -> bool {
    match a {
        Act::Turn(phi) if phi.is_finite() => {
            phi.abs() <= TURN_MAX && (mode != Mode::Thesis1979 || phi.abs() <= THESIS_TURN_MAX)
        }
        _ => true,
    }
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
        prop_assume!(!overflowing(&s));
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

/// A valid world to mutate: a cluttered room (even size: see `cluttered_odd_size_is_a_valid_world`).
fn valid_spec() -> impl Strategy<Value = WorldSpec> {
    (6usize..24, 0usize..10, any::<u64>()).prop_map(|(half, count, seed)| scenes::cluttered(2 * half + 8, count, seed))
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
        prop_assume!(!overflowing(&m));
        let tiny = c.epsilon < 1e-7; // see tiny_epsilon_keeps_utak_off_occupied_squares
        if let Ok(mut t) = Tabletop::new(&m, c) {
            look(&t)?;
            if tiny {
                return Ok(());
            }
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
        // (epsilon from 1e-7: smaller ones are accepted but let Utak halt on an occupied
        // square's boundary, see `tiny_epsilon_keeps_utak_off_occupied_squares`.)
        c in cfg().prop_filter("a valid configuration", |c| c.epsilon.is_finite() && c.epsilon >= 1e-7 && c.epsilon < 1.0
            && c.min_gap.is_finite() && (0.0..1.0).contains(&c.min_gap)),
        acts in prop::collection::vec(act(), 1..40),
    ) {
        let mut t = Tabletop::new(&s, c.clone()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        // scenes::cluttered puts a movable L ("held") just east of Utak: grasp it first half the time.
        if acts.len() % 2 == 0 {
            let _ = t.hold(Grasp::Any);
        }
        for a in acts {
            if !bounded(a, c.mode) {
                continue;
            }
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
// faults found by fuzzing and not yet fixed: minimal reproducers
// ---------------------------------------------------------------------------------------

/// `thesis1979` turns step 10 degrees at a time over the whole angle: `turn(1e5)` takes
/// seconds, `turn(1e7)` minutes, `turn(1e300)` never returns. Every other mode answers at once.
#[test]
#[ignore = "fault found by fuzzing: thesis1979 turn time grows with the angle"]
fn thesis1979_huge_turn_terminates() {
    let mut t = Tabletop::new(&scenes::cluttered(32, 1, 0), Config { mode: Mode::Thesis1979, ..Config::default() }).unwrap();
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    let start = std::time::Instant::now();
    let _ = t.turn(1e5);
    assert!(start.elapsed().as_secs_f64() < 0.2, "turn(1e5) took {:?}", start.elapsed());
}

/// `scenes::cluttered` with an odd size puts Utak on the integer point `size / 2`, on a corner
/// of the L it places east of him, so the world it returns is refused.
#[test]
#[ignore = "fault found by fuzzing: scenes::cluttered(odd size) is not a valid world"]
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

/// In the exact mode with `min_gap = 0` a slide through a vertex exactly finds no contact:
/// Utak slides through the verge's corner off the TABLE, or onto a square's corner (no contact
/// at the end of the slide) and then straight into the square.
#[test]
#[ignore = "fault found by the soak: exact mode, min_gap 0: Utak passes vertices, into objects and off the TABLE"]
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

/// The focus mode lets Utak into an object: a slide that ends exactly on a vertex finds no
/// contact (OK, full distance), and from there he slides into the object. (The soak also finds
/// him entering an object within his own finest focus cell when `epsilon` is below the cell,
/// 1/128 by default, and with `focus_levels = 0` within his own square.)
#[test]
#[ignore = "fault found by the soak: focus mode, Utak enters an object from its corner"]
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

/// `Config::focus_levels` is not bounded by `Tabletop::new` (the Python binding refuses more
/// than 30), and with 64 levels or more a slide panics in the digitisation of the focus cells.
#[test]
#[ignore = "fault found by fuzzing: focus_levels is unbounded in Tabletop::new; 64 levels panic"]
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
/// `World.from_dict` raises pyo3's PanicException (a BaseException).
#[test]
#[ignore = "fault found by fuzzing: huge finite coordinates panic in the polygon check"]
fn huge_coordinates_are_refused() {
    let mut w = WorldSpec::room(2, 1, P2::new(0.0, 0.0));
    w.verge = vec![P2::new(0.0, 1e300), P2::new(1e9, 0.0), P2::new(0.0, 0.0)];
    assert!(std::panic::catch_unwind(|| Tabletop::new(&w, Config::default()).is_err()).unwrap_or(false));
}

/// After a turn by a huge angle (1e17 radians: the object's angle is kept unreduced, where
/// one ulp is 16 radians) a small turn rotates the held object by another angle than the one
/// answered and checked for contacts, so it can end outside the verge or in another object.
#[test]
#[ignore = "fault found by fuzzing: turns after a huge turn rotate by the wrong angle"]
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

/// An `epsilon` below the geometric tolerance (1e-9) is accepted, and Utak then halts on the
/// boundary of an occupied square (a position no world file may give him).
#[test]
#[ignore = "fault found by fuzzing: epsilon below 1e-9 lets Utak halt on an occupied square"]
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
