//! Integration tests: thesis_cases.
//!
//! Regression tests named after the case they pin, each with a sketch (north up, `*` Utak,
//! letters objects). Expected values are worked out by hand from SPEC §2 and the thesis.

use crate::digital_oracle::{build, room, shapes};
use utak_tabletop::geom::P2;
use utak_tabletop::world::ObjectSpec;
use utak_tabletop::{Config, Grasp, Mode, Response, Tabletop};

fn obj(name: &str, colour: char, movable: bool, pts: &[(f64, f64)]) -> ObjectSpec {
    ObjectSpec { name: name.into(), colour, movable, polygon: pts.iter().map(|&(x, y)| P2::new(x, y)).collect() }
}

fn unit(name: &str, colour: char, movable: bool, i: f64, j: f64) -> ObjectSpec {
    obj(name, colour, movable, &[(i, j), (i + 1.0, j), (i + 1.0, j + 1.0), (i, j + 1.0)])
}

fn shifted(shape: &[P2], dx: f64, dy: f64) -> Vec<(f64, f64)> {
    shape.iter().map(|p| (p.x + dx, p.y + dy)).collect()
}

/// Figure III.11: Utak grasps the narrow end of a 1 x 14 stick; a one-square obstacle lies
/// beside the stick's far part, about 13 from Utak. A clockwise turn of 15 degrees:
/// `thesis1979` tests positions every 10 degrees, finds both the 10 and the 15 degree
/// positions clear, and jumps over the obstacle; the exact `digital` turn stops at once,
/// because the stick's east edge lies along the obstacle's west side and its far part swings
/// straight into it.
///
/// ```text
///   row 19   S .        S: the stick, squares (20, 6..19)
///   row 18   S B        B: the obstacle, square (21, 18), 13.04 from Utak
///   ...      S .
///   row 6    S .
///   row 5    * .        *: Utak at (20.5, 5.5), holding the stick's south end
/// ```
fn stick_world(mode: Mode, utak_x: f64, obstacle: (f64, f64)) -> Tabletop {
    let stick = obj("stick", 'S', true, &shifted(&shapes::stick(), 20.0, 6.0));
    let block = unit("block", 'K', false, obstacle.0, obstacle.1);
    let mut t = build(room(40, 40), vec![stick, block], 40, 40, P2::new(utak_x, 5.5), Config { mode, ..Config::default() });
    let g = t.hold(Grasp::Direction(0.0)).unwrap();
    assert_eq!(g.response, Response::Ok, "Utak grasps the stick's narrow end");
    t
}

#[test]
fn figure_iii_11_stick_thesis1979_jumps_over_the_obstacle() {
    let mut t = stick_world(Mode::Thesis1979, 20.5, (21.0, 18.0));
    let r = t.turn(15f64.to_radians()).unwrap();
    assert_eq!(r.response, Response::Ok, "the 10-degree test positions miss the obstacle");
    assert!((r.achieved - 15f64.to_radians()).abs() < 1e-12);
    t.check_invariants().unwrap();
}

#[test]
fn figure_iii_11_stick_digital_stops_before_the_obstacle() {
    let mut t = stick_world(Mode::Digital, 20.5, (21.0, 18.0));
    let r = t.turn(15f64.to_radians()).unwrap();
    assert_eq!(r.response, Response::Hit);
    // The stick's east edge runs along the obstacle's west side: contact at 0, no turn.
    assert!(r.achieved.abs() < 1e-9, "achieved {}", r.achieved);
    // The exact-mode turn (Cartesian contacts) stops there too.
    let mut e = stick_world(Mode::Exact, 20.5, (21.0, 18.0));
    let r = e.turn(15f64.to_radians()).unwrap();
    assert_eq!(r.response, Response::Hit);
    assert!(r.achieved < 1e-3, "exact achieved {}", r.achieved);
}

/// The same stick with Utak at x = 20.8 and the obstacle at square (21, 20), corner to
/// corner with the stick's tip: the `digital` turn halts after a small angle, `thesis1979`
/// again turns the full 15 degrees through the obstacle.
///
/// ```text
///   row 20   . B      B's SW corner Q = (21, 20) touches the stick's NE corner
///   row 19   S .
///    ...     S .
///   row 5    * .      Utak at (20.8, 5.5)
/// ```
///
/// Relative to Utak, Q = (0.2, 14.5) and the stick's top edge is y' = 14.5 in its own frame.
/// Turned clockwise by psi, Q has stick coordinates (0.2 cos psi - 14.5 sin psi,
/// 0.2 sin psi + 14.5 cos psi): it falls under the top edge (enters the stick) when
/// 0.2 sin psi = 14.5 (1 - cos psi), i.e. psi = 2 atan(0.2 / 14.5) (formula (D) of III.1.1).
/// Achieved = psi - epsilon / r_max, r_max = |(-0.8, 14.5)| the NW corner's radius.
#[test]
fn figure_iii_11_stick_digital_halts_after_a_small_turn() {
    let mut d = stick_world(Mode::Digital, 20.8, (21.0, 20.0));
    let r = d.turn(15f64.to_radians()).unwrap();
    assert_eq!(r.response, Response::Hit);
    let psi = 2.0 * (0.2f64 / 14.5).atan();
    let r_max = (0.8f64 * 0.8 + 14.5 * 14.5).sqrt();
    let want = psi - 0.01 / r_max;
    assert!((r.achieved - want).abs() < 1e-8, "digital achieved {} rad, want {want}", r.achieved);
    let mut t = stick_world(Mode::Thesis1979, 20.8, (21.0, 20.0));
    let r79 = t.turn(15f64.to_radians()).unwrap();
    assert_eq!(r79.response, Response::Ok);
    assert!((r79.achieved - 15f64.to_radians()).abs() < 1e-12);
}

/// Figure III.12, the canal trap: an object with a canal of width 1.5. With the canal's
/// west wall on the grid line x = 13, column 13 of the canal is free in the digital
/// representation; Utak slides down it to the canal's head and grasps the object there.
/// Pushed 0.25 east, the canal no longer holds a whole column: it closes over Utak. After
/// LETGO he is trapped in his own square: no slide gets him beyond its borders.
///
/// ```text
///  (b) canal open            (c) canal closed (object 0.25 east)
///   AAA.AAA                   AAAAAAA
///   AAA.AAA                   AAAAAAA
///   AAA*AAA   <- canal head   AAA*AAA   <- Utak's square inside the object's
///   AAAAAAA                   AAAAAAA
/// ```
fn canal_world(strict: bool) -> Tabletop {
    // Outer 7 x 10 box with a canal x in [13, 14.5], y in [12, 20] opening north.
    let canal = obj(
        "canal",
        'A',
        true,
        &[(10.0, 10.0), (17.0, 10.0), (17.0, 20.0), (14.5, 20.0), (14.5, 12.0), (13.0, 12.0), (13.0, 20.0), (10.0, 20.0)],
    );
    let cfg = Config { strict_grasp: strict, ..Config::default() };
    build(room(30, 30), vec![canal], 30, 30, P2::new(13.5, 24.5), cfg)
}

#[test]
fn figure_iii_12_canal_trap() {
    let mut t = canal_world(false);
    // (b) The canal is open: Utak slides south down it to its head (the bottom at y = 12).
    let r = t.slide(20.0, std::f64::consts::PI).unwrap();
    assert_eq!(r.response, Response::Hit);
    assert!((t.utak().y - 12.01).abs() < 1e-9, "Utak at the canal head, epsilon above y = 12: {:?}", t.utak());
    assert_eq!(t.utak_square(), (13, 12));
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    // (c) Push the object 0.25 east: the canal x in [13.25, 14.75] holds no whole column.
    let r = t.pushto(0.25, std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!(r.response, Response::Ok);
    assert_eq!(t.utak_square(), (13, 12));
    assert_eq!(t.overlay(), b'A', "Utak's square is now inside the object's digital representation");
    assert_eq!(t.object_at(13, 13), Some(0), "the canal has closed");
    assert_eq!(t.letgo().response, Response::Ok);
    t.check_invariants().unwrap();
    // Trapped: in 16 directions, a slide of 5 halts inside his own square.
    for k in 0..16 {
        let dir = k as f64 * std::f64::consts::TAU / 16.0;
        let mut s = t.clone();
        let r = s.slide(5.0, dir).unwrap();
        assert_eq!(r.response, Response::Hit, "direction {dir}");
        assert!(r.achieved < std::f64::consts::SQRT_2, "direction {dir}: achieved {}", r.achieved);
        assert_eq!(s.utak_square(), (13, 12), "direction {dir}: Utak got out");
        // And a second slide from there gets no farther.
        let r2 = s.slide(5.0, dir).unwrap();
        assert!(r2.achieved < 1e-9, "direction {dir}: second slide achieved {}", r2.achieved);
    }
    // The way out: grasp the object again (its squares surround him), push it back 0.25
    // west so the canal reopens, let go, and slide north up the canal and out.
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    assert_eq!(t.pushto(0.25, 3.0 * std::f64::consts::FRAC_PI_2).unwrap().response, Response::Ok);
    assert_eq!(t.object_at(13, 13), None, "the canal is open again");
    t.letgo();
    let r = t.slide(12.0, 0.0).unwrap();
    assert_eq!(r.response, Response::Ok, "up the reopened canal: {r:?}");
    assert!(t.utak().y > 20.0);
}

/// The remedy of figure III.13: with `strict_grasp`, a grasp needs the 20 squares nearest
/// Utak empty; at the canal head they are not, so the grasp is refused and nothing changes.
#[test]
fn figure_iii_13_strict_grasp_refuses_the_canal_head() {
    let mut t = canal_world(true);
    t.slide(20.0, std::f64::consts::PI).unwrap();
    assert_eq!(t.utak_square(), (13, 12));
    let f = t.fingerprint();
    let r = t.hold(Grasp::Any).unwrap();
    assert_eq!(r.response, Response::Nil);
    assert_eq!(t.fingerprint(), f);
    assert_eq!(t.holding(), None);
    // Without the rule the same grasp succeeds (the trap's first step).
    let mut loose = canal_world(false);
    loose.slide(20.0, std::f64::consts::PI).unwrap();
    assert_eq!(loose.hold(Grasp::Any).unwrap().response, Response::Ok);
}

/// Figure III.13's positive case: Utak with the 20 nearest squares empty and the object in
/// the ring of 24 may grasp (with `strict_grasp`), two squares away.
///
/// ```text
///   . . . . .
///   . . * . A      A at square (x+3, y): in the ring of 24 (distance^2 = 9)
///   . . . . .
/// ```
#[test]
fn figure_iii_13_strict_grasp_allows_the_ring_of_24() {
    let a = unit("box", 'A', true, 13.0, 10.0);
    let cfg = Config { strict_grasp: true, ..Config::default() };
    let mut t = build(room(30, 30), vec![a], 30, 30, P2::new(10.5, 10.5), cfg);
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    assert_eq!(t.holding(), Some(0));
    // Two squares away (distance^2 = 4, among the 20 nearest): refused.
    let a = unit("box", 'A', true, 12.0, 10.0);
    let cfg = Config { strict_grasp: true, ..Config::default() };
    let mut t = build(room(30, 30), vec![a], 30, 30, P2::new(10.5, 10.5), cfg);
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Nil);
}

/// A slide diagonally between two squares touching corner to corner is stopped: the point
/// would pass through their shared corner, which lies in both closed squares.
///
/// ```text
///   row 5   . Y .        Y: square (4, 5)    X: square (5, 4)
///   row 4   . * X        Utak at (4.5, 4.5) slides NE toward the corner (5, 5)
///   row 3   . . .
/// ```
#[test]
fn slide_between_corner_touching_squares_is_stopped() {
    for mode in [Mode::Digital, Mode::Exact] {
        let objs = vec![unit("X", 'X', false, 5.0, 4.0), unit("Y", 'Y', false, 4.0, 5.0)];
        let mut t = build(room(12, 12), objs, 12, 12, P2::new(4.5, 4.5), Config { mode, ..Config::default() });
        let r = t.slide(3.0, std::f64::consts::FRAC_PI_4).unwrap();
        assert_eq!(r.response, Response::Hit, "{}", mode.name());
        let want = 0.5 * std::f64::consts::SQRT_2 - 0.01;
        // In the exact mode Utak is a disk of diameter min_gap: he stops a little sooner.
        let slack = if mode == Mode::Exact { 0.02 } else { 1e-9 };
        assert!(r.achieved <= want + 1e-9 && r.achieved >= want - slack, "{}: achieved {}", mode.name(), r.achieved);
        assert_eq!(t.utak_square(), (4, 4));
    }
    // A parallel offset path meets Y's south side first: stopped as well.
    let objs = vec![unit("X", 'X', false, 5.0, 4.0), unit("Y", 'Y', false, 4.0, 5.0)];
    let mut t = build(room(12, 12), objs, 12, 12, P2::new(4.3, 4.5), Config::default());
    let r = t.slide(3.0, std::f64::consts::FRAC_PI_4).unwrap();
    assert_eq!(r.response, Response::Hit);
    assert!((r.achieved - (0.5 * std::f64::consts::SQRT_2 - 0.01)).abs() < 1e-8, "achieved {}", r.achieved);
}

/// An object pushed along a wall it touches is not stopped: the 2 x 1 box lies on a fixed
/// wall (edge to edge); pushed east it slides along the wall the full distance; pushed
/// away from it (north-east) too; pushed into it (south), not at all.
///
/// ```text
///   row 3   * . . .        Utak at (5.5, 3.5), holding the box below him
///   row 2   A A . .        A: the box [5, 7] x [2, 3]
///   row 1   W W W W W      W: the fixed wall [2, 14] x [1, 2]
/// ```
#[test]
fn object_pushed_along_a_wall_it_touches_is_not_stopped() {
    let make = || {
        let a = obj("box", 'A', true, &shifted(&shapes::rect(2.0, 1.0), 5.0, 2.0));
        let wall = obj("wall", 'W', false, &shifted(&shapes::rect(12.0, 1.0), 2.0, 1.0));
        let mut t = build(room(20, 10), vec![a, wall], 20, 10, P2::new(5.5, 3.5), Config::default());
        assert_eq!(t.hold(Grasp::Direction(std::f64::consts::PI)).unwrap().response, Response::Ok);
        t
    };
    let mut t = make();
    let r = t.pushto(4.0, std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!(r.response, Response::Ok, "along the wall: {r:?}");
    assert_eq!(r.achieved, 4.0);
    t.check_invariants().unwrap();
    let mut t = make();
    let r = t.pushto(2.0, std::f64::consts::FRAC_PI_4).unwrap();
    assert_eq!(r.response, Response::Ok, "away from the wall: {r:?}");
    let mut t = make();
    let r = t.pushto(2.0, std::f64::consts::PI).unwrap();
    assert_eq!(r.response, Response::Hit, "into the wall: {r:?}");
    assert_eq!(r.achieved, 0.0);
    // The same along the verge: a box on the verge's first free row.
    let a = obj("box", 'A', true, &shifted(&shapes::rect(2.0, 1.0), 5.0, 1.0));
    let mut t = build(room(20, 10), vec![a], 20, 10, P2::new(5.5, 2.5), Config::default());
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    let r = t.pushto(-4.0, 3.0 * std::f64::consts::FRAC_PI_2).unwrap(); // backwards along W = east
    assert_eq!(r.response, Response::Ok, "along the verge: {r:?}");
    assert_eq!(t.bodies()[0].current()[0], P2::new(9.0, 1.0));
}

/// A start on a square's boundary moving away is no contact. Utak is brought exactly onto
/// the east side of square (4, 4) by two exact pushes, lets go of the box there, and then
/// slides east (away) the full distance, while a slide west (into the box) achieves 0.
///
/// ```text
///   load:                  after pushto 0.5 W, 1.0 S, letgo:
///   row 5  . A * .          . . . .
///   row 4  . . . .          A A* .      Utak at (5.0, 4.5), on the boundary of (4, 4)
///         3 4 5 6           3 4 5 6
/// ```
#[test]
fn start_on_a_square_boundary_moving_away_is_no_contact() {
    let a = obj("box", 'A', true, &[(4.25, 5.25), (4.75, 5.25), (4.75, 5.75), (4.25, 5.75)]);
    let mut t = build(room(12, 12), vec![a], 12, 12, P2::new(5.5, 5.5), Config::default());
    assert_eq!(t.hold(Grasp::Direction(3.0 * std::f64::consts::FRAC_PI_2)).unwrap().response, Response::Ok);
    assert_eq!(t.pushto(0.5, 3.0 * std::f64::consts::FRAC_PI_2).unwrap().response, Response::Ok);
    assert_eq!(t.pushto(1.0, std::f64::consts::PI).unwrap().response, Response::Ok);
    assert_eq!(t.utak(), P2::new(5.0, 4.5));
    assert_eq!(t.object_at(4, 4), Some(0));
    assert_eq!(t.letgo().response, Response::Ok);
    t.check_invariants().unwrap();
    let mut east = t.clone();
    let r = east.slide(3.0, std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!(r.response, Response::Ok, "moving away from the box: {r:?}");
    assert_eq!(r.achieved, 3.0);
    // Sliding north along the box's side keeps him on its closed area: contact at once.
    let mut north = t.clone();
    let r = north.slide(0.4, 0.0).unwrap();
    assert_eq!(r.response, Response::Hit, "along the boundary of the box's square: {r:?}");
    assert_eq!(r.achieved, 0.0);
    let mut west = t.clone();
    let r = west.slide(3.0, 3.0 * std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!(r.response, Response::Hit, "into the box: {r:?}");
    assert_eq!(r.achieved, 0.0);
}

/// Cure 1 of III.3 (mode `exact`): a gap between two objects straddling the grid line x = 5
/// is closed on the TABLE (their squares touch edge to edge) but open in the Cartesian
/// shapes. Utak (a disk of diameter `min_gap` = 0.02) slides north along x = 5 through a
/// gap of 0.03, and is stopped by one of 0.015 where his disk touches the corner of the west
/// block: at y = 4 - sqrt(0.01^2 - 0.0075^2). The digital mode stops him at y = 4 either way.
///
/// ```text
///   row 5   A A|C C        A: [2, 5 - g/2] x [4, 6]    C: [5 + g/2, 8] x [4, 6]
///   row 4   A A|C C
///   row 2      *           Utak at (5.0, 2.5), sliding N
/// ```
#[test]
fn exact_mode_passes_a_gap_wider_than_min_gap_and_not_a_narrower_one() {
    let world = |gap: f64, mode: Mode| {
        let half = gap / 2.0;
        let a = obj("A", 'A', false, &[(2.0, 4.0), (5.0 - half, 4.0), (5.0 - half, 6.0), (2.0, 6.0)]);
        let c = obj("C", 'C', false, &[(5.0 + half, 4.0), (8.0, 4.0), (8.0, 6.0), (5.0 + half, 6.0)]);
        build(room(12, 12), vec![a, c], 12, 12, P2::new(5.0, 2.5), Config { mode, ..Config::default() })
    };
    let mut t = world(0.03, Mode::Exact);
    let r = t.slide(5.0, 0.0).unwrap();
    assert_eq!(r.response, Response::Ok, "gap 0.03 > min_gap: {r:?}");
    let mut t = world(0.015, Mode::Exact);
    let r = t.slide(5.0, 0.0).unwrap();
    assert_eq!(r.response, Response::Hit);
    let y = 4.0 - (0.01f64 * 0.01 - 0.0075 * 0.0075).sqrt();
    assert!((r.achieved - (y - 2.5 - 0.01)).abs() < 1e-9, "achieved {}", r.achieved);
    for gap in [0.015, 0.03] {
        let mut t = world(gap, Mode::Digital);
        let r = t.slide(5.0, 0.0).unwrap();
        assert_eq!(r.response, Response::Hit);
        assert!((r.achieved - (4.0 - 2.5 - 0.01)).abs() < 1e-8, "digital, gap {gap}: {}", r.achieved);
    }
    // The focus method (cure 2, 7 levels: cells of 1/128) agrees with `exact` on both.
    let mut t = world(0.03, Mode::Focus);
    assert_eq!(t.slide(5.0, 0.0).unwrap().response, Response::Ok);
    let mut t = world(0.015, Mode::Focus);
    let r = t.slide(5.0, 0.0).unwrap();
    assert_eq!(r.response, Response::Hit);
    assert!(r.achieved < 4.0 - 2.5 && r.achieved > 4.0 - 2.5 - 0.02, "focus achieved {}", r.achieved);
}

/// HOLD's choice among several adjacent movable objects (SPEC §2): the first in the order
/// N NE E SE S SW W NW, unless a direction or a colour picks one; a fixed object is never
/// grasped.
///
/// ```text
///   . F Y       F: fixed, north
///   . * .       Y: movable, north-east
///   . . X       X: movable, south-east
/// ```
#[test]
fn hold_picks_the_first_candidate_in_compass_order() {
    let make = || {
        let objs = vec![
            unit("F", 'F', false, 5.0, 6.0),
            unit("Y", 'Y', true, 6.0, 6.0),
            unit("X", 'X', true, 6.0, 4.0),
        ];
        build(room(12, 12), objs, 12, 12, P2::new(5.5, 5.5), Config::default())
    };
    let mut t = make();
    let r = t.hold(Grasp::Any).unwrap();
    assert_eq!((r.response, t.holding()), (Response::Ok, Some(1)), "NE (Y) comes before SE (X); N is fixed");
    let mut t = make();
    t.hold(Grasp::Colour(b'X')).unwrap();
    assert_eq!(t.holding(), Some(2));
    let mut t = make();
    t.hold(Grasp::Direction(3.0 * std::f64::consts::FRAC_PI_4)).unwrap();
    assert_eq!(t.holding(), Some(2), "SE picks X");
    let mut t = make();
    let f = t.fingerprint();
    let r = t.hold(Grasp::Colour(b'F')).unwrap();
    assert_eq!(r.response, Response::Nil, "the fixed F cannot be grasped");
    assert_eq!(t.fingerprint(), f);
}

/// Mode `exact`, Utak closer to an edge than his disk's radius (min_gap / 2 = 0.01), as he
/// can be after letting go of an object he held: sliding along the edge one way or the other
/// is the same motion, mirrored; the answers must be the mirror of each other. (The
/// rectangle's internal triangulation diagonal must not matter: contacts are between the
/// Cartesian shapes.)
///
/// ```text
///   y = 5.005   <-- * -->      Utak at (5.5, 5.005), 0.005 above the block's top edge
///   y = 5     AAAAAAAAAA       A: fixed [3, 8] x [4, 5]
/// ```
#[test]
fn exact_slide_along_a_nearby_edge_is_mirror_symmetric() {
    let a = obj("A", 'A', false, &[(3.0, 4.0), (8.0, 4.0), (8.0, 5.0), (3.0, 5.0)]);
    for y in [5.005, 5.009] {
        let t0 = build(room(14, 14), vec![a.clone()], 14, 14, P2::new(5.5, y), Config { mode: Mode::Exact, ..Config::default() });
        let (mut e, mut w) = (t0.clone(), t0.clone());
        let re = e.slide(4.0, std::f64::consts::FRAC_PI_2).unwrap();
        let rw = w.slide(4.0, 3.0 * std::f64::consts::FRAC_PI_2).unwrap();
        assert_eq!((re.response, re.achieved), (rw.response, rw.achieved), "y = {y}: east {re:?}, west {rw:?}");
        // Away from the edge he can always move.
        let mut n = t0.clone();
        assert_eq!(n.slide(4.0, 0.0).unwrap().response, Response::Ok);
    }
}

/// An object pushed diagonally so that one of its corners runs exactly through a corner of
/// an occupied square, passing it corner to corner, is not stopped: its closed polygon
/// meets the square only at that corner, never the square's open interior. (Found by the
/// grid-aligned oracle test: a U-shape pushed SW was halted there.)
///
/// ```text
///   row 6   . . *        *: Utak at (6.5, 6.5), holding A
///   row 5   . . A .      A: the box [5, 6] x [5, 6], pushed SW by 3
///   row 4   . . . .      its SE corner runs along x - y = 1, through (5, 4)
///   row 3   . . . K      K: fixed square (5, 3), its NW corner at (5, 4)
///          3 4 5 6
/// ```
#[test]
fn object_passing_a_square_corner_to_corner_is_not_stopped() {
    for mode in [Mode::Digital, Mode::Thesis1979] {
        let objs = vec![unit("A", 'A', true, 5.0, 5.0), unit("K", 'K', false, 5.0, 3.0)];
        let mut t = build(room(12, 12), objs, 12, 12, P2::new(6.5, 6.5), Config { mode, ..Config::default() });
        assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
        let r = t.pushto(3.0, 5.0 * std::f64::consts::FRAC_PI_4).unwrap();
        assert_eq!((r.response, r.achieved), (Response::Ok, 3.0), "{}: {r:?}", mode.name());
        t.check_invariants().unwrap();
    }
    // Shifted a tenth east, the corner cuts into K: stopped after about 1 - 0.1 * sqrt 2.
    let objs = vec![unit("A", 'A', true, 5.1, 5.0), unit("K", 'K', false, 5.0, 3.0)];
    let mut t = build(room(12, 12), objs, 12, 12, P2::new(6.5, 6.5), Config::default());
    assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
    let r = t.pushto(3.0, 5.0 * std::f64::consts::FRAC_PI_4).unwrap();
    assert_eq!(r.response, Response::Hit);
    // The SE corner (6.1, 5) reaches K's top y = 4 after a move of 1 in y, at x = 5.1 > 5.
    let want = std::f64::consts::SQRT_2 - 0.01;
    assert!((r.achieved - want).abs() < 1e-8, "achieved {}", r.achieved);
}

/// The focus method (cure 2) from inside an occupied square: in the Cartesian modes Utak may
/// stand in a square a shape partly covers (here halted 0.01 above the block's top y = 5.5,
/// inside the block's square row 5). Sliding on toward the block must stop at once, as in
/// `exact`; it must not start the search at the TABLE's next contact and miss the part of
/// the shape inside his own square.
///
/// ```text
///   row 6   . . * . .      Utak from (5.5, 6.5) slides S: halts at y = 5.51
///   row 5   A A A A A      A: fixed [3, 8] x [3, 5.5] (covers half of row 5)
///   row 4   A A A A A
/// ```
#[test]
fn focus_mode_does_not_slide_into_a_shape_in_his_own_square() {
    let a = obj("A", 'A', false, &[(3.0, 3.0), (8.0, 3.0), (8.0, 5.5), (3.0, 5.5)]);
    for mode in [Mode::Exact, Mode::Focus] {
        let mut t = build(room(14, 14), vec![a.clone()], 14, 14, P2::new(5.5, 6.5), Config { mode, ..Config::default() });
        let r = t.slide(3.0, std::f64::consts::PI).unwrap();
        assert_eq!(r.response, Response::Hit);
        assert_eq!(t.utak_square(), (5, 5), "{}: Utak now stands in the block's square", mode.name());
        assert!(t.utak().y > 5.5, "{}: above the block", mode.name());
        let r = t.slide(3.0, std::f64::consts::PI).unwrap();
        assert_eq!(r.response, Response::Hit, "{}", mode.name());
        assert!(t.utak().y > 5.5, "{}: slid into the block, now at {:?} ({r:?})", mode.name(), t.utak());
        assert!(r.achieved < 0.01, "{}: achieved {}", mode.name(), r.achieved);
    }
}

/// Cure 1 of III.3 (mode `exact`): the TABLE is only the broad phase. A triangle covering
/// just the south-west corner of square (5, 5) occupies that square; a slide east along
/// y = 5.8 crosses the square's empty part: stopped at x = 5 in `digital`, free in `exact`
/// (and in `focus`, whose finest cells hug the triangle).
///
/// ```text
///   row 5   * . |\ . . .     Utak at (2.5, 5.8) sliding E; triangle (5,5) (5.3,5) (5,5.3)
///   row 4   . . . . . .
/// ```
#[test]
fn exact_mode_crosses_the_empty_part_of_an_occupied_square() {
    let tri = obj("T", 'T', false, &[(5.0, 5.0), (5.3, 5.0), (5.0, 5.3)]);
    for (mode, ok) in [(Mode::Digital, false), (Mode::Exact, true), (Mode::Focus, true)] {
        let mut t = build(room(12, 12), vec![tri.clone()], 12, 12, P2::new(2.5, 5.8), Config { mode, ..Config::default() });
        let r = t.slide(6.0, std::f64::consts::FRAC_PI_2).unwrap();
        if ok {
            assert_eq!((r.response, r.achieved), (Response::Ok, 6.0), "{}: {r:?}", mode.name());
        } else {
            assert_eq!(r.response, Response::Hit);
            assert!((r.achieved - (5.0 - 2.5 - 0.01)).abs() < 1e-8, "digital: {r:?}");
        }
    }
    // Lower, along y = 5.1, the exact slide meets the triangle's west side x = 5, less the
    // disk's radius 0.01.
    let mut t = build(room(12, 12), vec![tri], 12, 12, P2::new(2.5, 5.1), Config { mode: Mode::Exact, ..Config::default() });
    let r = t.slide(6.0, std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!(r.response, Response::Hit);
    let want = (5.0 - 0.01) - 2.5 - 0.01;
    assert!((r.achieved - want).abs() < 1e-9, "exact achieved {}, want {want}", r.achieved);
}

/// In the Cartesian modes digital representations may share squares, but the TABLE must
/// still show every object's squares (it is the broad phase, what HOLD and the retina read).
/// A box pushed into a square it then shares with a fixed block, and pushed far away again,
/// must give the shared square back to the block.
///
/// ```text
///   row 2   G G A *  ->  G G/A *   ->  G G . . . . A *
///           8 9 10 11    (9,2) shared  (9,2) must show G again
/// ```
#[test]
fn cartesian_modes_give_shared_squares_back() {
    for mode in [Mode::Exact, Mode::Focus] {
        let g = obj("G", 'G', false, &[(8.0, 2.0), (9.5, 2.0), (9.5, 3.0), (8.0, 3.0)]);
        let a = obj("A", 'A', true, &[(10.0, 2.0), (11.0, 2.0), (11.0, 3.0), (10.0, 3.0)]);
        let mut t = build(room(24, 10), vec![g, a], 24, 10, P2::new(11.5, 2.5), Config { mode, ..Config::default() });
        assert_eq!(t.hold(Grasp::Any).unwrap().response, Response::Ok);
        let r = t.pushto(0.49, 3.0 * std::f64::consts::FRAC_PI_2).unwrap();
        assert_eq!(r.response, Response::Ok, "{}: the gap is 0.5", mode.name());
        assert!(t.occupied(9, 2));
        let r = t.pushto(6.0, std::f64::consts::FRAC_PI_2).unwrap();
        assert_eq!(r.response, Response::Ok);
        assert_eq!(t.object_at(9, 2), Some(0), "{}: square (9, 2) of G shows {:?}", mode.name(), t.colour_at(9, 2) as char);
        assert_eq!(t.object_at(8, 2), Some(0));
    }
}
