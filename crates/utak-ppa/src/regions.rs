//! Edge and region finding (Rowat 1979, IV.4.2.1).
//!
//! The input is a `w x h` grid of squares, each classed [`FREE`], [`FULL`] or
//! [`UNSEEN`], row-major with square `(i, j)` (column `i` east, row `j` north)
//! at index `j * w + i`, together with a parallel array of evidence
//! `(graylevel, field_side)` per square (`field_side == 0`: no evidence).
//! Square `(i, j)` covers the unit square `[i, i+1] x [j, j+1]`; lattice
//! points are `(x, y)` with `0 <= x <= w`, `0 <= y <= h`.
//!
//! * A *region* is a maximal 4-connected (edge-adjacent; diagonal neighbours
//!   are not adjacent) set of squares of one class, FREE or FULL. UNSEEN
//!   squares belong to no region.
//! * A unit edge between a region square and a 4-neighbour outside the region
//!   is *exterior* when the other side is UNSEEN or outside the grid (it
//!   "coincides with an edge of the retina"), *interior* when the other side is
//!   a square of the opposite class.
//! * A *border* is a closed circuit of such unit edges. A FULL region's borders
//!   are traversed with the region on the turtle's right, a FREE region's with
//!   the region on the left, so the FULL side is on the right wherever there
//!   is one. Counting +1 per right turn and -1 per left turn (the Total Turtle
//!   Trip), a FULL region's outer border totals +4 and its holes -4; a FREE
//!   region's outer border -4 and its holes +4. At a pinch (the region's
//!   squares touching only diagonally at a vertex) the circuit hugs the square
//!   it is following, so each unit edge is in exactly one border.
//! * Each border is cut into *segments*: maximal cyclic runs of unit edges with
//!   the same direction of travel and the same type (exterior or interior).
//!   A border starts at the segment whose first point is lowest in `(y, x)`
//!   (ties, at a pinch, broken in the order N, E, S, W).
//!
//! Labelling joins the maximal one-class runs of each row by union-find (no
//! recursion). Tracing walks directed unit edges, starting from the ends of
//! the runs (every border has vertical edges, and every vertical boundary edge
//! is at a run end) and marking the vertical edges it passes in a visited
//! bitmap with one bit per class (an interior edge is on the border of one
//! FULL and one FREE region, traversed in the same direction by both).
//!
//! ```
//! use utak_ppa::regions::{find_regions, FREE, FULL};
//! // a FULL square in the middle of a FREE 3x3
//! let mut class = vec![FREE; 9];
//! class[4] = FULL;
//! let r = find_regions(3, 3, &class, &vec![(0, 0); 9]).unwrap();
//! assert_eq!(r.regions.len(), 2);
//! let free = &r.regions[0];
//! assert_eq!(free.borders.len(), 2); // the outer border and the hole
//! assert_eq!(free.borders[0].turtle_turns, -4);
//! assert_eq!(free.borders[1].turtle_turns, 4);
//! assert_eq!(r.surrounded_by(1), Some(0));
//! ```

/// Class of a free (empty) square.
pub const FREE: u8 = 0;
/// Class of a full (occupied) square.
pub const FULL: u8 = 1;
/// Class of a square not seen; it belongs to no region.
pub const UNSEEN: u8 = 2;

/// Label of a square in no region (an UNSEEN square) in [`Regions::labels`].
const NONE: u32 = u32::MAX;

/// Evidence used for the missing side of an exterior edge.
const NO_EVIDENCE: (u8, u8) = (255, 0);

/// A compass direction of travel along a unit edge: N is `+y`, E is `+x`.
///
/// ```
/// use utak_ppa::regions::Dirn;
/// assert_eq!(Dirn::W.letter(), 'W');
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dirn {
    /// North, `(0, +1)`.
    N,
    /// East, `(+1, 0)`.
    E,
    /// South, `(0, -1)`.
    S,
    /// West, `(-1, 0)`.
    W,
}

const DIRNS: [Dirn; 4] = [Dirn::N, Dirn::E, Dirn::S, Dirn::W];

impl Dirn {
    /// The direction's initial: `'N'`, `'E'`, `'S'` or `'W'`.
    ///
    /// ```
    /// use utak_ppa::regions::Dirn;
    /// let s: String = [Dirn::N, Dirn::E, Dirn::S, Dirn::W].iter().map(|d| d.letter()).collect();
    /// assert_eq!(s, "NESW");
    /// ```
    pub fn letter(self) -> char {
        match self {
            Dirn::N => 'N',
            Dirn::E => 'E',
            Dirn::S => 'S',
            Dirn::W => 'W',
        }
    }

    /// Index in N, E, S, W order (a right turn adds 1 mod 4).
    #[inline]
    fn index(self) -> u8 {
        self as u8
    }
}

/// Unit vector of direction index `d` (N, E, S, W).
#[inline]
fn delta(d: u8) -> (i32, i32) {
    match d & 3 {
        0 => (0, 1),
        1 => (1, 0),
        2 => (0, -1),
        _ => (-1, 0),
    }
}

/// The square on the right of the unit edge leaving `(x, y)` in direction `d`.
#[inline]
fn right_square(x: i32, y: i32, d: u8) -> (i32, i32) {
    match d & 3 {
        0 => (x, y),
        1 => (x, y - 1),
        2 => (x - 1, y - 1),
        _ => (x - 1, y),
    }
}

/// The square on the left of the unit edge leaving `(x, y)` in direction `d`.
#[inline]
fn left_square(x: i32, y: i32, d: u8) -> (i32, i32) {
    match d & 3 {
        0 => (x - 1, y),
        1 => (x, y),
        2 => (x, y - 1),
        _ => (x - 1, y - 1),
    }
}

/// The evidence of one unit edge: the evidences of the two squares it
/// separates. On an exterior edge the missing side is `(255, 0)`.
///
/// ```
/// use utak_ppa::regions::Chunk;
/// let c = Chunk { full_side: (40, 1), free_side: (255, 0) };
/// assert_eq!(c.free_side.1, 0); // no evidence on the free side
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Chunk {
    /// `(graylevel, field_side)` of the FULL square (or `(255, 0)`).
    pub full_side: (u8, u8),
    /// `(graylevel, field_side)` of the FREE square (or `(255, 0)`).
    pub free_side: (u8, u8),
}

/// A maximal run of a border's unit edges with one direction of travel and
/// one type (exterior or interior).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Segment {
    /// The lattice point where the run starts.
    pub pt1: (i32, i32),
    /// The lattice point where the run ends: `pt1 + len * unit(dirn)`.
    pub pt2: (i32, i32),
    /// The direction of travel.
    pub dirn: Dirn,
    /// The number of unit edges.
    pub len: u32,
    /// Whether the edges face UNSEEN squares or the outside of the grid.
    pub exterior: bool,
    /// The unit edges' evidence in order of travel, run-length coded: each
    /// `(chunk, count)` differs from its predecessor; counts sum to `len`.
    pub evidence: Vec<(Chunk, u32)>,
}

/// A closed circuit of unit edges round a region (its outer border or a hole).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Border {
    /// The segments in order of travel; each starts where the previous ends,
    /// and the last ends where the first starts.
    pub segments: Vec<Segment>,
    /// Right turns minus left turns round the circuit: +4 or -4.
    pub turtle_turns: i32,
    /// The largest number of cyclically consecutive exterior segments (0 if
    /// none is exterior, the segment count if all are).
    pub max_resegs: u32,
}

impl Border {
    /// Whether this is the outer border of a region of the given class:
    /// `turtle_turns == 4` for a FULL region, `-4` for a FREE one.
    ///
    /// ```
    /// use utak_ppa::regions::{find_regions, FULL};
    /// let r = find_regions(2, 1, &[FULL, FULL], &[(0, 0); 2]).unwrap();
    /// assert!(r.regions[0].borders[0].outer(true));
    /// ```
    pub fn outer(&self, full: bool) -> bool {
        self.turtle_turns == if full { 4 } else { -4 }
    }

    /// The number of unit edges in the border (the sum of segment lengths).
    ///
    /// ```
    /// use utak_ppa::regions::{find_regions, FULL};
    /// let r = find_regions(2, 1, &[FULL, FULL], &[(0, 0); 2]).unwrap();
    /// assert_eq!(r.regions[0].borders[0].length(), 6);
    /// ```
    pub fn length(&self) -> u32 {
        self.segments.iter().map(|s| s.len).sum()
    }
}

/// A maximal 4-connected set of squares of one class.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Region {
    /// The region's index in [`Regions::regions`] and its label.
    pub id: u32,
    /// Whether the region is FULL (else FREE).
    pub full: bool,
    /// The number of squares.
    pub squares: u32,
    /// The containing rectangle `(i0, j0, i1, j1)`, half-open in squares:
    /// columns `i0..i1`, rows `j0..j1`.
    pub rect: (i32, i32, i32, i32),
    /// The outer border first, then the holes in ascending `(y, x)` of their
    /// first segment's `pt1`.
    pub borders: Vec<Border>,
    /// Whether any border edge is exterior (faces UNSEEN or the grid's edge).
    pub touches_unseen: bool,
}

/// The regions of a grid and the label of each square.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Regions {
    /// Grid width in squares.
    pub w: usize,
    /// Grid height in squares.
    pub h: usize,
    /// The region id of each square, row-major; `u32::MAX` for UNSEEN.
    pub labels: Vec<u32>,
    /// The regions, ids `0..` in order of their first square in row-major
    /// order.
    pub regions: Vec<Region>,
}

/// One traced unit edge.
#[derive(Clone, Copy)]
struct Step {
    p: (i32, i32),
    d: u8,
    ext: bool,
    chunk: Chunk,
}

/// A maximal run of one class along a row: squares `i0..i1` of row `j`.
#[derive(Clone, Copy)]
struct Run {
    j: u32,
    i0: u32,
    i1: u32,
    c: u8,
}

/// Union-find root, halving the path.
#[inline]
fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let g = parent[parent[x as usize] as usize];
        parent[x as usize] = g;
        x = g;
    }
    x
}

/// Joins the sets of `a` and `b` (the smaller root index becomes the root).
#[inline]
fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra < rb {
        parent[rb as usize] = ra;
    } else if rb < ra {
        parent[ra as usize] = rb;
    }
}

/// Grid access for tracing.
struct Grid<'a> {
    w: i32,
    h: i32,
    labels: &'a [u32],
    class: &'a [u8],
    evidence: &'a [(u8, u8)],
}

impl Grid<'_> {
    /// Row-major index of square `(i, j)` if it lies in the grid.
    #[inline]
    fn index(&self, (i, j): (i32, i32)) -> Option<usize> {
        if i >= 0 && j >= 0 && i < self.w && j < self.h {
            Some(j as usize * self.w as usize + i as usize)
        } else {
            None
        }
    }

    #[inline]
    fn in_region(&self, sq: (i32, i32), id: u32) -> bool {
        self.index(sq).is_some_and(|k| self.labels[k] == id)
    }

    /// The region-side and other-side squares of the directed edge.
    #[inline]
    fn sides(&self, p: (i32, i32), d: u8, full: bool) -> ((i32, i32), (i32, i32)) {
        let r = right_square(p.0, p.1, d);
        let l = left_square(p.0, p.1, d);
        if full {
            (r, l)
        } else {
            (l, r)
        }
    }

    /// Whether the directed edge is on a border of region `id`, with the
    /// region on the side its class requires.
    #[inline]
    fn is_border(&self, p: (i32, i32), d: u8, id: u32, full: bool) -> bool {
        let (inside, outside) = self.sides(p, d, full);
        self.in_region(inside, id) && !self.in_region(outside, id)
    }

    /// Index in the visited bitmap of the vertical unit edge travelled by
    /// `(p, d)`, `d` N or S.
    #[inline]
    fn vertical_index(&self, (x, y): (i32, i32), d: u8) -> usize {
        let y = if d == 0 { y } else { y - 1 };
        y as usize * (self.w as usize + 1) + x as usize
    }
}

/// Finds the regions of a classed grid and traces their borders.
///
/// `class` and `evidence` are row-major, `w * h` long; `class` values are
/// [`FREE`], [`FULL`] or [`UNSEEN`].
///
/// # Errors
/// A `class` or `evidence` length other than `w * h`, a class value above 2,
/// or a grid too large for `i32` lattice coordinates: `Err` naming the fault.
///
/// ```
/// use utak_ppa::regions::{find_regions, FULL, UNSEEN};
/// let r = find_regions(2, 2, &[FULL, FULL, FULL, UNSEEN], &[(9, 1); 4]).unwrap();
/// assert_eq!(r.labels, vec![0, 0, 0, u32::MAX]);
/// assert_eq!(r.regions[0].borders[0].segments.len(), 6);
/// assert!(r.regions[0].touches_unseen);
/// assert!(find_regions(2, 2, &[0, 1, 3, 0], &[(0, 0); 4]).unwrap_err().contains("class value 3"));
/// ```
pub fn find_regions(
    w: usize,
    h: usize,
    class: &[u8],
    evidence: &[(u8, u8)],
) -> Result<Regions, String> {
    if w >= i32::MAX as usize / 2 || h >= i32::MAX as usize / 2 {
        return Err(format!(
            "grid {w} x {h} is too large for i32 lattice coordinates"
        ));
    }
    let n = w
        .checked_mul(h)
        .filter(|_| {
            (w + 1)
                .checked_mul(h + 1)
                .and_then(|e| e.checked_mul(2))
                .is_some()
        })
        .ok_or_else(|| format!("grid {w} x {h} is too large"))?;
    if class.len() != n {
        return Err(format!(
            "class length {} != w * h = {w} * {h} = {n}",
            class.len()
        ));
    }
    if evidence.len() != n {
        return Err(format!(
            "evidence length {} != w * h = {w} * {h} = {n}",
            evidence.len()
        ));
    }
    if let Some(k) = class.iter().position(|&c| c > UNSEEN) {
        return Err(format!(
            "class value {} at square ({}, {}) (index {k}) is not FREE (0), FULL (1) or UNSEEN (2)",
            class[k],
            k % w,
            k / w
        ));
    }

    // Labelling: maximal runs of one class along each row, joined by
    // union-find where runs of one class in adjacent rows share a column.
    let mut runs: Vec<Run> = Vec::new();
    let mut row_start: Vec<usize> = Vec::with_capacity(h + 1);
    for j in 0..h {
        row_start.push(runs.len());
        let row = &class[j * w..(j + 1) * w];
        let mut i = 0;
        while i < w {
            let c = row[i];
            let i0 = i;
            i += 1;
            while i < w && row[i] == c {
                i += 1;
            }
            if c != UNSEEN {
                runs.push(Run {
                    j: j as u32,
                    i0: i0 as u32,
                    i1: i as u32,
                    c,
                });
            }
        }
    }
    row_start.push(runs.len());
    let mut parent: Vec<u32> = (0..runs.len() as u32).collect();
    for j in 1..h {
        let (mut a, ae) = (row_start[j - 1], row_start[j]);
        let (mut b, be) = (row_start[j], row_start[j + 1]);
        while a < ae && b < be {
            let (ra, rb) = (runs[a], runs[b]);
            if ra.c == rb.c && ra.i0 < rb.i1 && rb.i0 < ra.i1 {
                union(&mut parent, a as u32, b as u32);
            }
            if ra.i1 <= rb.i1 {
                a += 1;
            }
            if rb.i1 <= ra.i1 {
                b += 1;
            }
        }
    }
    // Ids in order of first square: runs are in row-major order.
    let mut labels = vec![NONE; n];
    let mut root_id = vec![NONE; runs.len()];
    let mut run_id = vec![NONE; runs.len()];
    let mut regions: Vec<Region> = Vec::new();
    for (r, run) in runs.iter().enumerate() {
        let root = find(&mut parent, r as u32) as usize;
        if root_id[root] == NONE {
            root_id[root] = regions.len() as u32;
            regions.push(Region {
                id: regions.len() as u32,
                full: run.c == FULL,
                squares: 0,
                rect: (i32::MAX, run.j as i32, 0, 0),
                borders: Vec::new(),
                touches_unseen: false,
            });
        }
        let id = root_id[root];
        run_id[r] = id;
        let region = &mut regions[id as usize];
        region.squares += run.i1 - run.i0;
        let rect = &mut region.rect;
        rect.0 = rect.0.min(run.i0 as i32);
        rect.2 = rect.2.max(run.i1 as i32);
        rect.3 = run.j as i32 + 1;
        let k = run.j as usize * w;
        labels[k + run.i0 as usize..k + run.i1 as usize].fill(id);
    }

    // Tracing: every border has vertical unit edges, and every vertical
    // boundary edge is at an end of a run, so the unvisited run ends start
    // all the circuits. The bitmap covers the vertical edges, a bit a class.
    let grid = Grid {
        w: w as i32,
        h: h as i32,
        labels: &labels,
        class,
        evidence,
    };
    let mut visited = vec![0u8; (w + 1) * h];
    let mut steps: Vec<Step> = Vec::new();
    for (run, &id) in runs.iter().zip(&run_id) {
        let full = run.c == FULL;
        let bit = if full { 1u8 } else { 2u8 };
        let (i0, i1, j) = (run.i0 as i32, run.i1 as i32, run.j as i32);
        // West end (region to the east) and east end (region to the west),
        // directed with the region on its class's side.
        let ends: [((i32, i32), u8); 2] = if full {
            [((i0, j), 0), ((i1, j + 1), 2)]
        } else {
            [((i0, j + 1), 2), ((i1, j), 0)]
        };
        for (p, d) in ends {
            if visited[grid.vertical_index(p, d)] & bit != 0 {
                continue;
            }
            let turns = trace(&grid, &mut visited, bit, id, full, p, d, &mut steps);
            let border = make_border(&steps, turns);
            let region = &mut regions[id as usize];
            region.touches_unseen |= border.max_resegs > 0;
            region.borders.push(border);
        }
    }
    for region in &mut regions {
        let full = region.full;
        region
            .borders
            .sort_by_key(|b| (!b.outer(full), b.segments[0].pt1.1, b.segments[0].pt1.0));
    }
    Ok(Regions {
        w,
        h,
        labels,
        regions,
    })
}

/// Traces the circuit through the directed edge `(start, d0)`, filling
/// `steps` and marking `visited`; returns right turns minus left turns.
#[allow(clippy::too_many_arguments)]
fn trace(
    grid: &Grid<'_>,
    visited: &mut [u8],
    bit: u8,
    id: u32,
    full: bool,
    start: (i32, i32),
    d0: u8,
    steps: &mut Vec<Step>,
) -> i32 {
    steps.clear();
    // Region on the right: prefer right, straight, left; mirrored on the left.
    let turn_order: [u8; 3] = if full { [1, 0, 3] } else { [3, 0, 1] };
    let limit = 2 * visited.len() + 2 * grid.w as usize + 4;
    let (mut p, mut d) = (start, d0);
    let mut turns = 0i32;
    loop {
        if d & 1 == 0 {
            visited[grid.vertical_index(p, d)] |= bit;
        }
        let (inside, outside) = grid.sides(p, d, full);
        let own = grid.evidence[grid.index(inside).expect("region square in grid")];
        let (ext, other) = match grid.index(outside) {
            Some(q) if grid.class[q] != UNSEEN => (false, grid.evidence[q]),
            _ => (true, NO_EVIDENCE),
        };
        let chunk = if full {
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
        steps.push(Step { p, d, ext, chunk });
        let (dx, dy) = delta(d);
        let q = (p.0 + dx, p.1 + dy);
        let nd = turn_order
            .iter()
            .map(|&t| (d + t) & 3)
            .find(|&nd| grid.is_border(q, nd, id, full))
            .expect("a border circuit continues at every vertex");
        turns += match (nd + 4 - d) & 3 {
            1 => 1,
            3 => -1,
            _ => 0,
        };
        p = q;
        d = nd;
        if p == start && d == d0 {
            return turns;
        }
        assert!(steps.len() <= limit, "border trace failed to close");
    }
}

/// Groups a traced circuit into segments, starting at the segment whose first
/// point is lowest in `(y, x)` (then N, E, S, W).
fn make_border(steps: &[Step], turtle_turns: i32) -> Border {
    let n = steps.len();
    let key = |k: usize| (steps[k].d, steps[k].ext);
    let mut first = None;
    for (k, s) in steps.iter().enumerate() {
        if key(k) != key((k + n - 1) % n) {
            let rank = (s.p.1, s.p.0, s.d);
            if first.is_none_or(|(r, _)| rank < r) {
                first = Some((rank, k));
            }
        }
    }
    // A closed circuit always turns, so some step starts a segment.
    let start = first.map_or(0, |(_, k)| k);
    let mut segments: Vec<Segment> = Vec::new();
    for m in 0..n {
        let s = &steps[(start + m) % n];
        let (dx, dy) = delta(s.d);
        let continues = segments
            .last()
            .is_some_and(|g| g.dirn.index() == s.d && g.exterior == s.ext);
        if continues {
            let g = segments.last_mut().expect("checked");
            g.len += 1;
            g.pt2 = (g.pt2.0 + dx, g.pt2.1 + dy);
            match g.evidence.last_mut() {
                Some((c, count)) if *c == s.chunk => *count += 1,
                _ => g.evidence.push((s.chunk, 1)),
            }
        } else {
            segments.push(Segment {
                pt1: s.p,
                pt2: (s.p.0 + dx, s.p.1 + dy),
                dirn: DIRNS[s.d as usize],
                len: 1,
                exterior: s.ext,
                evidence: vec![(s.chunk, 1)],
            });
        }
    }
    let max_resegs = max_cyclic_run(&segments);
    Border {
        segments,
        turtle_turns,
        max_resegs,
    }
}

/// The largest number of cyclically consecutive exterior segments.
fn max_cyclic_run(segments: &[Segment]) -> u32 {
    let n = segments.len();
    if segments.iter().all(|s| s.exterior) {
        return n as u32;
    }
    let (mut best, mut run) = (0u32, 0u32);
    for m in 0..2 * n {
        if segments[m % n].exterior {
            run += 1;
            best = best.max(run);
        } else {
            run = 0;
        }
    }
    best
}

impl Regions {
    /// The regions that region `id` touches across interior edges (sorted,
    /// deduplicated); empty for an unknown id.
    ///
    /// ```
    /// use utak_ppa::regions::{find_regions, FREE, FULL};
    /// let r = find_regions(3, 1, &[FREE, FULL, FREE], &[(0, 0); 3]).unwrap();
    /// assert_eq!(r.neighbours(1), vec![0, 2]);
    /// ```
    pub fn neighbours(&self, id: u32) -> Vec<u32> {
        let Some(region) = self.regions.get(id as usize) else {
            return Vec::new();
        };
        let (w, h) = (self.w, self.h);
        let (i0, j0, i1, j1) = region.rect;
        let mut out = Vec::new();
        for j in j0 as usize..j1 as usize {
            for i in i0 as usize..i1 as usize {
                let k = j * w + i;
                if self.labels[k] != id {
                    continue;
                }
                let mut look = |q: usize| {
                    let l = self.labels[q];
                    if l != id && l != NONE {
                        out.push(l);
                    }
                };
                if i > 0 {
                    look(k - 1);
                }
                if i + 1 < w {
                    look(k + 1);
                }
                if j > 0 {
                    look(k - w);
                }
                if j + 1 < h {
                    look(k + w);
                }
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// `Some(other)` when region `id` has no exterior edge (on any border) and
    /// every edge of its outer border faces region `other`; `None` otherwise
    /// or for an unknown id.
    ///
    /// ```
    /// use utak_ppa::regions::{find_regions, FREE, FULL};
    /// let mut class = vec![FULL; 9];
    /// class[4] = FREE;
    /// let r = find_regions(3, 3, &class, &vec![(0, 0); 9]).unwrap();
    /// assert_eq!(r.surrounded_by(1), Some(0)); // the FREE hole
    /// assert_eq!(r.surrounded_by(0), None); // the FULL ring meets the retina's edge
    /// ```
    pub fn surrounded_by(&self, id: u32) -> Option<u32> {
        let region = self.regions.get(id as usize)?;
        if region.touches_unseen {
            return None;
        }
        let outer = region.borders.first()?;
        let mut other = None;
        for seg in &outer.segments {
            let d = seg.dirn.index();
            let (dx, dy) = delta(d);
            let mut p = seg.pt1;
            for _ in 0..seg.len {
                let sq = if region.full {
                    left_square(p.0, p.1, d)
                } else {
                    right_square(p.0, p.1, d)
                };
                let l = self.labels[sq.1 as usize * self.w + sq.0 as usize];
                match other {
                    None => other = Some(l),
                    Some(o) if o != l => return None,
                    _ => {}
                }
                p = (p.0 + dx, p.1 + dy);
            }
        }
        other
    }
}
