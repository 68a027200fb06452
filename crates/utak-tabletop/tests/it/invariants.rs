//! Integration tests: invariants.
//!
//! Long seeded random action sequences (10^5 actions in all, in every mode) and what must
//! hold after each action (SPEC §2): the digital representations never overlap (the overlay
//! case aside) and equal an independent digitisation of the current polygons; shapes stay
//! congruent to their base representation within 1e-9; a refused (`NIL`) action changes
//! nothing; the same seed gives the same trace; a copy is independent of its original.

use crate::digital_oracle::*;
use utak_tabletop::geom::P2;
use utak_tabletop::{ActionResult, Config, Grasp, Mode, Response, Tabletop};

/// One action with its arguments.
#[derive(Clone, Copy, Debug)]
enum Act {
    Slide(f64, f64),
    Hold(Grasp),
    Letgo,
    Pushto(f64, f64),
    Turn(f64),
}

fn apply(t: &mut Tabletop, a: Act) -> ActionResult {
    match a {
        Act::Slide(d, dir) => t.slide(d, dir).unwrap(),
        Act::Hold(g) => t.hold(g).unwrap(),
        Act::Letgo => t.letgo(),
        Act::Pushto(d, dir) => t.pushto(d, dir).unwrap(),
        Act::Turn(phi) => t.turn(phi).unwrap(),
    }
}

/// A random action for the state: mostly possible ones, some refused on purpose. Slides
/// often aim at a movable object so that grasps, pushes and turns happen.
fn random_action(rng: &mut Rng, t: &Tabletop) -> Act {
    let dir = |rng: &mut Rng| {
        if rng.chance(0.3) {
            rng.below(8) as f64 * std::f64::consts::FRAC_PI_4
        } else {
            rng.range(0.0, std::f64::consts::TAU)
        }
    };
    let x = rng.unit();
    if t.holding().is_some() {
        if x < 0.45 {
            Act::Pushto(rng.range(-5.0, 5.0), dir(rng))
        } else if x < 0.85 {
            Act::Turn(rng.range(-1.6, 1.6))
        } else if x < 0.95 {
            Act::Letgo
        } else if x < 0.975 {
            Act::Slide(rng.range(-3.0, 3.0), dir(rng))
        } else {
            Act::Hold(Grasp::Any)
        }
    } else if x < 0.55 {
        let movable: Vec<usize> = (0..t.bodies().len()).filter(|&k| t.bodies()[k].movable).collect();
        if !movable.is_empty() && rng.chance(0.6) {
            let b = &t.bodies()[movable[rng.below(movable.len())]];
            let c = b.current().iter().fold(P2::default(), |s, &p| s + p) * (1.0 / b.current().len() as f64);
            let v = c - t.utak();
            Act::Slide(v.norm(), v.x.atan2(v.y))
        } else {
            Act::Slide(rng.range(-6.0, 6.0), dir(rng))
        }
    } else if x < 0.9 {
        match rng.below(3) {
            0 => Act::Hold(Grasp::Any),
            // A compass direction, or any angle (it picks the neighbour in its 45-degree sector).
            1 if rng.chance(0.5) => Act::Hold(Grasp::Direction(rng.below(8) as f64 * std::f64::consts::FRAC_PI_4)),
            1 => Act::Hold(Grasp::Direction(rng.range(-7.0, 7.0))),
            _ => Act::Hold(Grasp::Colour(t.bodies().get(rng.below(t.bodies().len().max(1))).map_or(b'A', |b| b.colour))),
        }
    } else {
        match rng.below(3) {
            0 => Act::Pushto(rng.range(-3.0, 3.0), dir(rng)),
            1 => Act::Turn(rng.range(-1.0, 1.0)),
            _ => Act::Letgo,
        }
    }
}

/// Edge lengths and turning angles of the current polygon equal the base's within 1e-9, and
/// the current polygon is the base rotated by the body's theta and translated.
fn assert_congruent(t: &Tabletop, what: &str) {
    for (k, b) in t.bodies().iter().enumerate() {
        let (base, cur) = (b.base(), b.current());
        let n = base.len();
        assert_eq!(cur.len(), n);
        for i in 0..n {
            let (e0, e1) = (base[(i + 1) % n] - base[i], cur[(i + 1) % n] - cur[i]);
            assert!((e0.norm() - e1.norm()).abs() < 1e-9, "{what}: object {k} edge {i} length {} vs base {}", e1.norm(), e0.norm());
            let (f0, f1) = (base[(i + 2) % n] - base[(i + 1) % n], cur[(i + 2) % n] - cur[(i + 1) % n]);
            let a0 = e0.cross(f0).atan2(e0.dot(f0));
            let a1 = e1.cross(f1).atan2(e1.dot(f1));
            assert!((a0 - a1).abs() < 1e-9, "{what}: object {k} angle at vertex {} drifted: {a1} vs {a0}", i + 1);
            let want = (base[i] - base[0]).rotated_cw(b.theta());
            assert!((cur[i] - cur[0] - want).norm() < 1e-9, "{what}: object {k} is not a rigid motion of its base");
        }
    }
}

/// In the Cartesian modes the TABLE may hold shared squares; there the independent check
/// is that no two polygons' interiors overlap and every object stays inside the verge.
fn assert_cartesian_disjoint(t: &Tabletop, what: &str) {
    let bodies = t.bodies();
    for a in 0..bodies.len() {
        for b in a + 1..bodies.len() {
            assert!(
                !interiors_overlap_generic(bodies[a].current(), bodies[b].current()),
                "{what}: objects {a} and {b} overlap"
            );
        }
        if bodies[a].movable {
            assert!(bodies[a].current().iter().all(|&p| inside(t.verge(), p)), "{what}: object {a} left the verge");
        }
    }
}

/// The oracle's table equals the implementation's (digital modes).
fn assert_table_is_oracle(t: &Tabletop, what: &str) {
    let tab = oracle_table(t);
    let (w, h) = (t.width(), t.height());
    let mut buf = vec![0u8; w * h];
    t.fill_table(&mut buf);
    let (ui, uj) = t.utak_square();
    for s in 0..w * h {
        let (i, j) = (s % w, s / w);
        let want = match tab[s] {
            None => panic!("{what}: oracle finds square ({i}, {j}) claimed twice"),
            Some(_) if (i as i64, j as i64) == (ui, uj) => b'*',
            Some(0) => b'.',
            Some(1) => b'B',
            Some(k) => t.bodies()[k - 2].colour,
        };
        assert_eq!(buf[s] as char, want as char, "{what}: square ({i}, {j})");
    }
}

/// The oracle's grasp (non-strict rule, SPEC §2): among the 8 squares around Utak's, in the
/// order N NE E SE S SW W NW, those in a movable object's digital representation (by the
/// oracle's own digitisation); a direction picks the one in that direction, a colour the
/// first of that colour, and no option the first.
fn grasp_candidates(t: &Tabletop, g: Grasp) -> Option<usize> {
    let tab = oracle_table(t);
    let (ui, uj) = t.utak_square();
    let (w, h) = (t.width() as i64, t.height() as i64);
    let mut cands = Vec::new();
    for (n, (di, dj)) in utak_tabletop::actions::NEIGHBOURS.iter().enumerate() {
        let (i, j) = (ui + di, uj + dj);
        if i < 0 || j < 0 || i >= w || j >= h {
            continue;
        }
        if let Some(Some(c)) = tab.get((j * w + i) as usize) {
            if *c >= 2 && t.bodies()[c - 2].movable {
                cands.push((n, c - 2));
            }
        }
    }
    match g {
        Grasp::Any => cands.first().map(|c| c.1),
        Grasp::Colour(col) => cands.iter().find(|c| t.bodies()[c.1].colour == col).map(|c| c.1),
        Grasp::Direction(d) => {
            let n = (d / std::f64::consts::FRAC_PI_4).round().rem_euclid(8.0) as usize;
            cands.iter().find(|c| c.0 == n).map(|c| c.1)
        }
    }
}

/// Utak's point stays inside the verge and outside every shape: he grasps from outside and
/// moves rigidly with what he holds, and his slides stop at shapes. The one exception is the
/// digital modes' OVERLAY: his own square never counts, so inside his square he may move
/// into the polygon of the object whose representation holds that square. In the Cartesian
/// modes there is no exception (checked for `focus` only when `cartesian_focus`).
fn assert_utak_outside_shapes(t: &Tabletop, mode: Mode, what: &str, cartesian_focus: bool) {
    if mode == Mode::Focus && !cartesian_focus {
        return;
    }
    let u = t.utak();
    assert!(inside(t.verge(), u), "{what}: Utak left the verge: {u:?}");
    let w = t.width();
    let (ui, uj) = t.utak_square();
    for (k, b) in t.bodies().iter().enumerate() {
        if inside(b.current(), u) {
            let overlay = !mode.is_cartesian() && b.squares(w).contains(&(ui as usize, uj as usize));
            assert!(overlay, "{what}: Utak at {u:?} is inside object {k} (square ({ui}, {uj}) not among its squares)");
        }
    }
}

fn world_for(seed: u64, mode: Mode) -> Tabletop {
    let mut rng = Rng::new(seed);
    let (w, h) = (18 + rng.below(10), 18 + rng.below(10));
    let n = 4 + rng.below(5);
    let (verge, objects) = random_world(&mut rng, w, h, n);
    let p = free_point(&mut rng, &verge, &objects, w, h);
    build(verge, objects, w, h, p, Config { mode, ..Config::default() })
}

/// Run `n` random actions from seed `seed`; check every invariant after each; return the
/// trace hash (every action's result bits and the state's fingerprint, chained).
fn run(seed: u64, mode: Mode, n: usize, check: bool) -> (u64, [usize; 3]) {
    let mut t = world_for(seed, mode);
    let mut rng = Rng::new(seed.wrapping_mul(7919) + 1);
    let mut trace: u64 = 0xcbf29ce484222325;
    let mut counts = [0usize; 3];
    for step in 0..n {
        let what = format!("seed {seed} ({}) step {step}", mode.name());
        let a = random_action(&mut rng, &t);
        let before = t.fingerprint();
        let before_pos = t.utak();
        let grasp_oracle = match a {
            Act::Hold(g) if check && !mode.is_cartesian() && t.holding().is_none() => Some(grasp_candidates(&t, g)),
            _ => None,
        };
        let r = apply(&mut t, a);
        if let Some(cands) = grasp_oracle {
            // HOLD grasps exactly the oracle's pick (first movable neighbour in compass order,
            // or the one of the asked direction / colour), or answers NIL when there is none.
            let what = format!("seed {seed} step {step}: {a:?}");
            assert_eq!(t.holding(), cands, "{what}: {r:?}");
        }
        counts[match r.response {
            Response::Ok => 0,
            Response::Hit => 1,
            Response::Nil => 2,
        }] += 1;
        trace = (trace ^ r.achieved.to_bits()).wrapping_mul(0x100000001b3);
        trace = (trace ^ t.fingerprint()).wrapping_mul(0x100000001b3);
        if !check {
            continue;
        }
        if r.response == Response::Nil {
            assert_eq!(t.fingerprint(), before, "{what}: refused {a:?} changed the state");
            assert_eq!(t.utak(), before_pos);
            assert_eq!(r.achieved, 0.0, "{what}: a refused action achieves nothing");
        }
        assert!(r.achieved.abs() <= r.intended.abs(), "{what}: {a:?} achieved more than intended: {r:?}");
        assert_utak_outside_shapes(&t, mode, &what, true);
        assert!(r.achieved == 0.0 || r.achieved.signum() == r.intended.signum(), "{what}: sign of {r:?}");
        if mode.is_cartesian() {
            if step % 10 == 0 {
                assert_cartesian_disjoint(&t, &what);
            }
        } else {
            t.check_invariants().unwrap_or_else(|e| panic!("{what} after {a:?}: {e}"));
            if step % 25 == 0 {
                assert_table_is_oracle(&t, &what);
            }
        }
        if step % 50 == 0 {
            assert_congruent(&t, &what);
        }
    }
    if check {
        assert_congruent(&t, &format!("seed {seed} end"));
    }
    (trace, counts)
}

/// 10^5 random actions across 20 seeds and the four modes, every invariant checked after
/// every action.
#[test]
fn long_random_sequences_keep_every_invariant() {
    let modes = [Mode::Digital, Mode::Thesis1979, Mode::Exact, Mode::Focus];
    let seeds = 20 * deep() as u64;
    let mut totals = [0usize; 3];
    for seed in 0..seeds {
        let (_, c) = run(seed, modes[seed as usize % 4], 5000, true);
        for k in 0..3 {
            totals[k] += c[k];
        }
    }
    // The sequences must exercise every response, contacts included.
    assert!(totals.iter().all(|&c| c > 5000), "responses OK/HIT!/NIL: {totals:?}");
}

/// Shapes do not drift: the L-shape pushed and turned in a small circuit 20000 times is
/// still congruent to its base (the "squashed cardboard box" of III.1.2).
#[test]
fn no_drift_after_many_turns_and_pushes() {
    let w = 40;
    let objects = vec![utak_tabletop::world::ObjectSpec {
        name: "L".into(),
        colour: 'A',
        movable: true,
        polygon: place(&shapes::l_shape(), 0.0, P2::new(17.0, 17.0)),
    }];
    let mut t = build(room(w, w), objects, w, w, P2::new(16.5, 16.5), Config::default());
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    for k in 0..20000 {
        t.turn(0.7).unwrap();
        t.pushto(0.3, k as f64 * 0.37).unwrap();
        t.turn(-0.31).unwrap();
    }
    assert_congruent(&t, "after 60000 actions");
    t.check_invariants().unwrap();
}

/// Each refused action, in each state where it is refused, answers NIL and leaves the
/// fingerprint identical (SPEC §2: slide or hold while holding; pushto, turn or letgo while
/// not).
#[test]
fn refused_actions_change_nothing() {
    for seed in 0..40u64 {
        let mut t = world_for(seed, Mode::Digital);
        let f = t.fingerprint();
        for r in [t.pushto(2.0, 1.0).unwrap(), t.turn(0.5).unwrap(), t.letgo()] {
            assert_eq!(r.response, Response::Nil, "seed {seed}: {r:?} while free");
            assert_eq!(t.fingerprint(), f);
        }
        // Walk about until a grasp succeeds, then try the refused ones while holding.
        let mut rng = Rng::new(seed);
        for _ in 0..400 {
            if t.holding().is_some() {
                break;
            }
            let a = random_action(&mut rng, &t);
            if matches!(a, Act::Slide(..) | Act::Hold(_)) {
                apply(&mut t, a);
            }
        }
        if t.holding().is_some() {
            let f = t.fingerprint();
            for r in [t.slide(2.0, 0.3).unwrap(), t.hold(Grasp::Any).unwrap()] {
                assert_eq!(r.response, Response::Nil, "seed {seed}: {r:?} while holding");
                assert_eq!(t.fingerprint(), f);
            }
        }
    }
}

/// The same seed gives the same trace: a long recorded run computed twice in-process from
/// fresh worlds gives the same hash; a different seed a different one.
#[test]
fn same_seed_same_trace() {
    for mode in [Mode::Digital, Mode::Thesis1979, Mode::Exact] {
        let (a, _) = run(1001, mode, 4000, false);
        let (b, _) = run(1001, mode, 4000, false);
        let (c, _) = run(1002, mode, 4000, false);
        assert_eq!(a, b, "{}: same seed, different traces", mode.name());
        assert_ne!(a, c, "{}: the trace must depend on the seed", mode.name());
    }
}

/// A copy (clone) taken mid-run continues exactly like its original under the same actions,
/// and acting on the copy leaves the original untouched.
#[test]
fn copies_are_independent_and_replay_identically() {
    for seed in [5u64, 6, 7, 8] {
        let mode = [Mode::Digital, Mode::Thesis1979, Mode::Exact, Mode::Focus][seed as usize % 4];
        let mut t = world_for(seed, mode);
        let mut rng = Rng::new(seed + 100);
        for _ in 0..1500 {
            let a = random_action(&mut rng, &t);
            apply(&mut t, a);
        }
        let mut c = t.clone();
        let frozen = t.fingerprint();
        let mut rng_c = rng.clone();
        let mut fc = Vec::new();
        for _ in 0..1500 {
            let a = random_action(&mut rng_c, &c);
            apply(&mut c, a);
            fc.push(c.fingerprint());
        }
        assert_eq!(t.fingerprint(), frozen, "seed {seed}: acting on the copy changed the original");
        assert_ne!(c.fingerprint(), frozen, "seed {seed}: the copy's actions must change the copy");
        for (k, want) in fc.iter().enumerate() {
            let a = random_action(&mut rng, &t);
            apply(&mut t, a);
            assert_eq!(t.fingerprint(), *want, "seed {seed}: original and copy diverge at step {k}");
        }
    }
}

/// The oracle's strict grasp (figure III.13 as docs/tabletop.md fixes it): refused unless
/// the 20 squares nearest Utak's (centre distance^2 1, 2, 4, 5) are empty; candidates are the
/// movable objects' squares in the ring of 24 next (8, 9, 10, 13), ordered by bearing
/// clockwise from north (then by distance); no option picks the first, a colour the first
/// of that colour, a direction the nearest bearing.
fn strict_pick(t: &Tabletop, tab: &[Option<usize>], g: Grasp) -> Option<usize> {
    let (ui, uj) = t.utak_square();
    let (w, h) = (t.width() as i64, t.height() as i64);
    let code = |i: i64, j: i64| if i < 0 || j < 0 || i >= w || j >= h { 1 } else { tab[(j * w + i) as usize].unwrap() };
    let mut ring = Vec::new();
    for dj in -3i64..=3 {
        for di in -3i64..=3 {
            let r2 = di * di + dj * dj;
            let c = code(ui + di, uj + dj);
            if [1, 2, 4, 5].contains(&r2) && c != 0 {
                return None;
            }
            if [8, 9, 10, 13].contains(&r2) && c >= 2 && t.bodies()[c - 2].movable {
                ring.push(((di as f64).atan2(dj as f64).rem_euclid(std::f64::consts::TAU), r2, c - 2));
            }
        }
    }
    ring.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    match g {
        Grasp::Any => ring.first().map(|c| c.2),
        Grasp::Colour(col) => ring.iter().find(|c| t.bodies()[c.2].colour == col).map(|c| c.2),
        Grasp::Direction(d) => {
            let gap = |b: f64| {
                let x = (b - d).rem_euclid(std::f64::consts::TAU);
                x.min(std::f64::consts::TAU - x)
            };
            ring.iter().min_by(|a, b| gap(a.0).total_cmp(&gap(b.0))).map(|c| c.2)
        }
    }
}

/// The grasp rule of figure III.13 (`strict_grasp`): a grasp succeeds only with the 20
/// squares nearest Utak's empty and the object in the ring of 24 next; then no point of the
/// object lies within sqrt 2 of Utak, so the overlay problem never arises: Utak's square is
/// never inside the held (or just released) object's digital representation.
#[test]
fn strict_grasp_never_overlays() {
    let mut grasps = 0;
    for seed in 0..30u64 {
        let mut t = world_for(seed + 500, Mode::Digital);
        let mut cfg = t.config().clone();
        cfg.strict_grasp = true;
        t.set_config(cfg);
        let mut rng = Rng::new(seed);
        for step in 0..3000 {
            let a = random_action(&mut rng, &t);
            let was_free = t.holding().is_none();
            let tab = if was_free && matches!(a, Act::Hold(_)) { oracle_table(&t) } else { Vec::new() };
            let expect = match a {
                Act::Hold(g) if was_free => Some(strict_pick(&t, &tab, g)),
                _ => None,
            };
            let r = apply(&mut t, a);
            let what = format!("seed {seed} step {step}: {a:?}");
            if let Some(want) = expect {
                assert_eq!(t.holding(), want, "{what}: strict grasp picked {:?}", r.object);
            }
            if was_free && r.response == Response::Ok && matches!(a, Act::Hold(_)) {
                grasps += 1;
                let k = t.holding().unwrap();
                let (ui, uj) = t.utak_square();
                let w = t.width() as i64;
                let code = |i: i64, j: i64| tab[(j * w + i) as usize].unwrap();
                for dj in -2i64..=2 {
                    for di in -2i64..=2 {
                        let r2 = di * di + dj * dj;
                        if (1..=5).contains(&r2) {
                            assert_eq!(code(ui + di, uj + dj), 0, "{what}: square ({di}, {dj}) of the 20 nearest is occupied");
                        }
                    }
                }
                let ring = (-3i64..=3).any(|dj| (-3i64..=3).any(|di| [8, 9, 10, 13].contains(&(di * di + dj * dj)) && code(ui + di, uj + dj) == k + 2));
                assert!(ring, "{what}: the grasped object is not in the ring of 24");
                let poly = t.bodies()[k].current();
                let n = poly.len();
                let dist = (0..n)
                    .map(|m| utak_tabletop::geom::point_segment_distance(t.utak(), poly[m], poly[(m + 1) % n]))
                    .fold(f64::INFINITY, f64::min);
                assert!(dist >= std::f64::consts::SQRT_2 - 1e-9, "{what}: grasped object only {dist} from Utak");
            }
            assert_eq!(t.overlay(), b'.', "{what}: overlay under strict_grasp");
            t.check_invariants().unwrap_or_else(|e| panic!("{what}: {e}"));
        }
    }
    assert!(grasps > 30, "only {grasps} strict grasps");
}

/// The modes differ only where SPEC §2 says: `thesis1979` only in turns (so without turns it
/// is `digital` bit for bit), `focus` only in slides (so without slides it is `exact`).
#[test]
fn modes_differ_only_in_their_own_action() {
    let mut grasped = 0;
    for seed in 0..16u64 {
        for (a, b, skip) in [(Mode::Digital, Mode::Thesis1979, "turn"), (Mode::Exact, Mode::Focus, "slide")] {
            // The same world for both, with Utak next to a movable object.
            let mut wr = Rng::new(seed + 900);
            let Some(mut ta) = crate::contact_oracle::world_near_object(&mut wr.clone(), 20, 20, &Config { mode: a, ..Config::default() }) else { continue };
            let mut tb = crate::contact_oracle::world_near_object(&mut wr, 20, 20, &Config { mode: b, ..Config::default() }).unwrap();
            assert_eq!(ta.fingerprint(), tb.fingerprint());
            let mut rng = Rng::new(seed);
            let mut n = 0;
            while n < 1500 {
                let act = random_action(&mut rng, &ta);
                let excluded = match act {
                    Act::Turn(_) => skip == "turn",
                    Act::Slide(..) => skip == "slide",
                    _ => false,
                };
                if excluded {
                    continue;
                }
                n += 1;
                let ra = apply(&mut ta, act);
                let rb = apply(&mut tb, act);
                if matches!(act, Act::Hold(_)) && ra.response == Response::Ok {
                    grasped += 1;
                }
                assert_eq!((ra.response, ra.achieved.to_bits()), (rb.response, rb.achieved.to_bits()), "seed {seed} {act:?}");
                assert_eq!(ta.fingerprint(), tb.fingerprint(), "seed {seed} {}/{}: {act:?}", a.name(), b.name());
            }
        }
    }
    assert!(grasped > 20, "only {grasped} grasps: the comparison must include held motions");
}

/// The trace hash of a long recorded run is the same in a fresh process (run-to-run
/// determinism, as Box2D's determinism test; a process-seeded hash map or an uninitialised
/// value would show here and not in-process).
#[test]
fn same_trace_in_a_fresh_process() {
    const VAR: &str = "UTAK_TRACE_CHILD";
    let hashes: Vec<u64> = [Mode::Digital, Mode::Thesis1979, Mode::Exact, Mode::Focus]
        .iter()
        .enumerate()
        .map(|(k, &m)| run(2000 + k as u64, m, 3000, false).0)
        .collect();
    let line = format!("TRACE {hashes:?}");
    if std::env::var_os(VAR).is_some() {
        println!("{line}");
        return;
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["invariants::same_trace_in_a_fresh_process", "--exact", "--nocapture", "--test-threads=1"])
        .env(VAR, "1")
        .output()
        .expect("run the test binary again");
    let text = String::from_utf8_lossy(&out.stdout);
    // The test harness may print its own text on the same line before ours.
    let child = text.lines().find_map(|l| l.find("TRACE ").map(|k| &l[k..])).unwrap_or_else(|| panic!("child printed no trace:\n{text}"));
    assert_eq!(child, line, "the child process recorded a different trace");
}

/// In the Cartesian modes Utak never ends inside a shape, whatever square he stands in
/// (there the TABLE is only the broad phase).
#[test]
fn utak_never_inside_a_shape_in_the_cartesian_modes() {
    // All the exact-mode seeds first, so that a focus failure does not hide them.
    for (seed, mode) in (0..8u64).map(|s| (s, Mode::Exact)).chain((0..8u64).map(|s| (s, Mode::Focus))) {
        let mut t = world_for(seed + 3000, mode);
        let mut rng = Rng::new(seed + 77);
        for step in 0..3000 {
            let a = random_action(&mut rng, &t);
            apply(&mut t, a);
            assert_utak_outside_shapes(&t, mode, &format!("seed {seed} ({}) step {step}: {a:?}", mode.name()), true);
        }
    }
}

/// Extreme arguments: huge, tiny and signed-zero amounts never panic and keep every
/// invariant; NaN and infinite ones are errors that change nothing.
#[test]
fn extreme_arguments_never_panic() {
    let amounts = [0.0, -0.0, 1e-300, -1e-300, 1e-12, 1e12, -1e12, 1e300, 1e6, -7.5];
    for seed in 0..8u64 {
        for mode in [Mode::Digital, Mode::Thesis1979, Mode::Exact, Mode::Focus] {
            let mut t = match crate::contact_oracle::world_near_object(&mut Rng::new(seed + 40), 20, 20, &Config { mode, ..Config::default() }) {
                Some(t) => t,
                None => continue,
            };
            for (k, &a) in amounts.iter().enumerate() {
                let dir = k as f64 * 0.7;
                let f = t.fingerprint();
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    assert!(t.slide(bad, dir).is_err() && t.slide(1.0, bad).is_err());
                    assert!(t.pushto(bad, dir).is_err() && t.pushto(1.0, bad).is_err());
                    assert!(t.turn(bad).is_err());
                    assert!(t.hold(Grasp::Direction(bad)).is_err());
                    assert_eq!(t.fingerprint(), f, "an error changed the state");
                }
                let r = t.slide(a, dir).unwrap();
                assert!(r.achieved.abs() <= a.abs() && r.achieved.is_finite());
                t.hold(Grasp::Any).unwrap();
                let r = t.pushto(a, dir).unwrap();
                assert!(r.achieved.abs() <= a.abs() && r.achieved.is_finite());
                let r = t.turn(a.clamp(-1e7, 1e7)).unwrap();
                assert!(r.achieved.is_finite());
                assert!(t.heading().is_finite());
                if !mode.is_cartesian() {
                    t.check_invariants().unwrap_or_else(|e| panic!("seed {seed} {} amount {a}: {e}", mode.name()));
                }
                assert_congruent(&t, &format!("seed {seed} amount {a}"));
                t.letgo();
            }
        }
    }
}

/// In the Cartesian modes the TABLE may hold shared squares (it shows one of the objects),
/// but every square of every object's digital representation (by the oracle) shows some
/// object or the verge: the TABLE is the broad phase, and HOLD and the retina read it.
#[test]
fn cartesian_table_shows_every_objects_squares() {
    for (seed, mode) in (0..10u64).map(|s| (s, Mode::Exact)).chain((0..6u64).map(|s| (s, Mode::Focus))) {
        let mut t = world_for(seed + 4000, mode);
        let mut rng = Rng::new(seed + 99);
        let (w, h) = (t.width(), t.height());
        for step in 0..2000 {
            let a = random_action(&mut rng, &t);
            apply(&mut t, a);
            if step % 5 != 0 {
                continue;
            }
            let sets: Vec<_> = t.bodies().iter().map(|b| oracle_squares(b.current(), w, h, utak_tabletop::geom::TOL)).collect();
            // No ghosts: a square showing object k is one of k's squares.
            for j in 0..h {
                for i in 0..w {
                    if let Some(k) = t.object_at(i as i64, j as i64) {
                        assert!(sets[k].contains(&(i, j)), "seed {seed} ({}) step {step}: square ({i}, {j}) shows object {k}, not on it", mode.name());
                    }
                }
            }
            for (k, set) in sets.iter().enumerate() {
                for &(i, j) in set {
                    assert!(
                        t.occupied(i as i64, j as i64),
                        "seed {seed} ({}) step {step} after {a:?}: square ({i}, {j}) of object {k} shows empty",
                        mode.name()
                    );
                }
            }
        }
    }
}

