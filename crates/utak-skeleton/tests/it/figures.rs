//! The thesis's figures as tests.
use utak_skeleton::graph::JUNCTION_SET;
use utak_skeleton::{Algorithm, Options, Skeleton};

fn with(alg: Algorithm) -> Options {
    Options { algorithm: alg, ..Options::default() }
}

/// Figure V.7(b): SKEL-1 on a 12x4 room gives the four corner cells and a double row of
/// cells between them (columns 1..=10 of rows 1 and 2):
/// ```text
///   * . . . . . . . . . . *
///   . * * * * * * * * * * .
///   . * * * * * * * * * * .
///   * . . . . . . . . . . *
/// ```
#[test]
fn figure_v7b_skel1_double_row() {
    let sk = Skeleton::compute_labels(&[0; 48], 12, 4, with(Algorithm::Skel1)).unwrap();
    let r = sk.ridge_cells();
    for j in 0..4 {
        for i in 0..12 {
            let corner = (i == 0 || i == 11) && (j == 0 || j == 3);
            let row = (1..=10).contains(&i) && (j == 1 || j == 2);
            assert_eq!(r[j * 12 + i], corner || row, "cell ({i}, {j})");
        }
    }
}

/// V.2.4: in a straight corridor of even width SKEL-2 computes no skeleton points (away
/// from the ends) while SKEL-3 constructs a ridge point between the two middle rows.
#[test]
fn even_corridor_skel2_finds_nothing_skel3_finds_the_ridge() {
    for width in [2usize, 4, 6] {
        let (w, h) = (30, width);
        let sk2 = Skeleton::compute_labels(&vec![0; w * h], w, h, with(Algorithm::Skel2)).unwrap();
        let r = sk2.ridge_cells();
        for j in 0..h {
            for i in width..w - width {
                assert!(!r[j * w + i], "SKEL-2 ridge cell at ({i}, {j}), width {width}");
            }
        }
        let sk3 = Skeleton::compute_labels(&vec![0; w * h], w, h, with(Algorithm::Skel3)).unwrap();
        let pts = sk3.ridge_point_positions();
        let mid = (h as f64 - 1.0) / 2.0;
        for i in width..w - width {
            assert!(pts.contains(&[i as f64, mid]), "no SKEL-3 point at ({i}, {mid})");
        }
        // The skeletal graph runs along y = mid through the corridor.
        let on_axis = sk3.graph.pos.iter().filter(|p| p[1] == mid).count();
        assert!(on_axis >= w - 2 * width);
    }
}

/// Odd width: SKEL-2 already finds the middle row.
#[test]
fn odd_corridor_skel2_finds_the_middle_row() {
    let (w, h) = (30, 5);
    let sk2 = Skeleton::compute_labels(&vec![0; w * h], w, h, with(Algorithm::Skel2)).unwrap();
    let r = sk2.ridge_cells();
    for i in 5..25 {
        assert!(r[2 * w + i]);
    }
}

/// Figure V.10: where corridors cross, the skeletal graph has a junction (a junction cell
/// of degree >= 3 or a junction set), and the pathgraph has a vertex of degree >= 3 there.
#[test]
fn crossing_corridors_make_a_junction() {
    for width in [3usize, 4] {
        let n = 21;
        let mut img = vec![1; n * n];
        let lo = n / 2 - width / 2;
        for j in 0..n {
            for i in 0..n {
                if (lo..lo + width).contains(&i) || (lo..lo + width).contains(&j) {
                    img[j * n + i] = 0;
                }
            }
        }
        let sk = Skeleton::compute_labels(&img, n, n, Options::default()).unwrap();
        let deg = sk.graph.degrees();
        let c = (n / 2) as f64;
        let junction = (0..sk.graph.len()).any(|v| {
            let p = sk.graph.pos[v];
            let near = (p[0] - c).abs() <= 1.0 && (p[1] - c).abs() <= 1.0;
            near && (deg[v] >= 3 || sk.graph.kind[v] == JUNCTION_SET)
        });
        assert!(junction, "width {width}");
        assert_eq!(sk.graph.cycles(), 0);
    }
}

/// Figure V.7(a), its upper part (the lower room of the figure is not a rectangle and its
/// outline is not recoverable from the scan): SKEL-1 in a 18x6 room joined to a second room
/// by a passage 4 cells wide and 3 long. Transcribed from the thesis (`I` obstacle, `*`
/// skeleton point):
const FIGURE_V7A_TOP: [&str; 12] = [
    "IIIIIIIIIIIIIIIIIIII",
    "I*................*I",
    "I.*..............*.I",
    "I..**************..I",
    "I..**************..I",
    "I.*..............*.I",
    "I*......**........*I",
    "IIIIIII.**.IIIIIIIII",
    "IIIIIII.**.IIIIIIIII",
    "IIIIIII.**.IIIIIIIII",
    "I*......**........*I",
    "I.*..............*.I",
];

#[test]
fn figure_v7a_rooms_and_passage_skel1() {
    // The two rooms and the passage; the lower room taken as a rectangle 18x9.
    let (w, h) = (20usize, 20usize);
    let mut img = vec![1; w * h];
    for j in 0..h {
        for i in 0..w {
            let top = (1..7).contains(&j) && (1..19).contains(&i);
            let passage = (7..10).contains(&j) && (7..11).contains(&i);
            let bottom = (10..19).contains(&j) && (1..19).contains(&i);
            if top || passage || bottom {
                img[j * w + i] = 0;
            }
        }
    }
    let sk = Skeleton::compute_labels(&img, w, h, with(Algorithm::Skel1)).unwrap();
    let r = sk.ridge_cells();
    for (j, line) in FIGURE_V7A_TOP.iter().enumerate() {
        for (i, ch) in line.chars().enumerate() {
            assert_eq!(img[j * w + i] != 0, ch == 'I', "outline at ({i}, {j})");
            assert_eq!(r[j * w + i], ch == '*', "SKEL-1 point at ({i}, {j})");
        }
    }
}
