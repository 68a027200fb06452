//! Describing a route in the world's terms (V.3.1, figure V.12):
//! `(move ((keep-right-of ob1) & (keep-left-of ob2)) d1) (turn right 45) ...`.
//!
//! Each cell of a route has a nearest object on its left and on its right (from its contact
//! cells). Runs of cells with the same pair become *moves*; bends of the tightened path become
//! *turns* (positive = right = clockwise, SPEC §1). Where a run boundary falls is found by
//! projecting its cell onto the tightened path, so distances are those Utak will travel.
//! Runs shorter than `min_run` cells are digitisation noise and join their neighbour.

use utak_tabletop::geom::P2;

/// One step of a route description.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// Move `distance` keeping right of `left` and left of `right`.
    Move {
        /// The object on the left (keep right of it).
        left: String,
        /// The object on the right (keep left of it).
        right: String,
        /// World distance.
        distance: f64,
    },
    /// Turn by `degrees`, positive to the right (clockwise).
    Turn {
        /// Degrees, positive clockwise.
        degrees: f64,
    },
}

impl std::fmt::Display for Step {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Step::Move { left, right, distance } => {
                write!(f, "(move ((keep-right-of {left}) & (keep-left-of {right})) {})", fmt_num(*distance))
            }
            Step::Turn { degrees } => {
                let side = if *degrees >= 0.0 { "right" } else { "left" };
                write!(f, "(turn {side} {})", degrees.abs().round())
            }
        }
    }
}

fn fmt_num(x: f64) -> String {
    let s = format!("{x:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A whole description as one line.
///
/// ```
/// use utak_shape::describe::{text, Step};
/// let steps = vec![
///     Step::Move { left: "ob1".into(), right: "ob2".into(), distance: 4.5 },
///     Step::Turn { degrees: 45.0 },
/// ];
/// assert_eq!(text(&steps), "(move ((keep-right-of ob1) & (keep-left-of ob2)) 4.5) (turn right 45)");
/// ```
pub fn text(steps: &[Step]) -> String {
    steps.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(" ")
}

/// Heading change at the bend `a b c`, degrees, positive clockwise.
fn turn_degrees(a: P2, b: P2, c: P2) -> f64 {
    let (u, v) = (b - a, c - b);
    let ang = u.cross(v).atan2(u.dot(v));
    -ang.to_degrees()
}

fn project(poly: &[P2], cum: &[f64], p: P2, from: f64) -> f64 {
    let mut best = (f64::INFINITY, from);
    for k in 0..poly.len().saturating_sub(1) {
        if cum[k + 1] < from {
            continue;
        }
        let (a, b) = (poly[k], poly[k + 1]);
        let ab = b - a;
        let l2 = ab.dot(ab);
        let t = if l2 > 0.0 { ((p - a).dot(ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
        let s = (cum[k] + t * l2.sqrt()).max(from);
        let d = (a + ab * t - p).norm();
        if d < best.0 - 1e-12 {
            best = (d, s);
        }
    }
    best.1
}

/// Describe a route: `sides[m]` are the (left, right) object names (`String`s or `&str`s) of
/// route cell `m`, whose world centre is `centres[m]`; `poly` is the tightened path. Turns
/// smaller than `min_turn` degrees are not told.
pub fn describe<S: AsRef<str> + PartialEq>(sides: &[(S, S)], centres: &[P2], poly: &[P2], min_run: usize, min_turn: f64) -> Vec<Step> {
    assert_eq!(sides.len(), centres.len(), "one side pair per cell");
    let mut cum = vec![0.0];
    for w in poly.windows(2) {
        cum.push(cum.last().unwrap() + (w[1] - w[0]).norm());
    }
    let total = *cum.last().unwrap();
    // Runs of equal sides (start, end, representative cell), short ones merged away.
    let mut runs: Vec<(usize, usize, usize)> = Vec::new();
    for m in 0..sides.len() {
        match runs.last_mut() {
            Some(r) if sides[r.2] == sides[m] => r.1 = m + 1,
            _ => runs.push((m, m + 1, m)),
        }
    }
    let mut merged: Vec<(usize, usize, usize)> = Vec::new();
    for r in runs {
        let short = r.1 - r.0 < min_run;
        match merged.last_mut() {
            Some(last) if short || sides[last.2] == sides[r.2] => last.1 = r.1,
            _ => merged.push(r),
        }
    }
    if merged.len() >= 2 && merged[0].1 - merged[0].0 < min_run {
        let first = merged.remove(0);
        merged[0].0 = first.0;
    }
    // Arc position where each run begins.
    let mut starts = Vec::new();
    let mut at = 0.0;
    for (k, r) in merged.iter().enumerate() {
        if k > 0 {
            at = project(poly, &cum, centres[r.0], at);
        }
        starts.push(at);
    }
    let mut events: Vec<(f64, Option<f64>)> = starts.iter().skip(1).map(|&s| (s, None)).collect();
    for k in 1..poly.len().saturating_sub(1) {
        let t = turn_degrees(poly[k - 1], poly[k], poly[k + 1]);
        if t.abs() >= min_turn {
            events.push((cum[k], Some(t)));
        }
    }
    events.sort_by(|a, b| a.0.total_cmp(&b.0));
    let run_at = |s: f64| starts.iter().rposition(|&x| x <= s + 1e-12).unwrap_or(0);
    let mut steps: Vec<Step> = Vec::new();
    let mut pos = 0.0;
    let emit = |steps: &mut Vec<Step>, from: f64, to: f64| {
        if to - from <= 1e-9 || merged.is_empty() {
            return;
        }
        let (l, r) = &sides[merged[run_at(0.5 * (from + to))].2];
        if let Some(Step::Move { left, right, distance }) = steps.last_mut() {
            if left == l.as_ref() && right == r.as_ref() {
                *distance += to - from;
                return;
            }
        }
        steps.push(Step::Move { left: l.as_ref().to_string(), right: r.as_ref().to_string(), distance: to - from });
    };
    for (s, turn) in events {
        emit(&mut steps, pos, s);
        pos = pos.max(s);
        if let Some(t) = turn {
            steps.push(Step::Turn { degrees: t });
        }
    }
    emit(&mut steps, pos, total);
    steps
}
