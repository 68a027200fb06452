//! Phase timings of SKEL-3, ridge-following and pruning (and SHAPE's skeleton without step points) on the SHAPE benchmark room (BENCHMARKS.md, "SHAPE"): `skel_phases [cells per unit]`.
mod common;
use utak_shape::screen::{Screen, Window};
use utak_skeleton::{grid::{Grid, Connectivity}, ridge, skel3::RidgePoints, graph::SkeletalGraph, pathgraph::PathGraph};

fn main() {
    let res: f64 = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(1.0);
    let objs = common::room_obstacles();
    let scr = Screen::from_polygons(&objs, Window::bounds(0.0, 0.0, 1024.0, 1024.0, res)).unwrap();
    let (w, h) = (scr.width(), scr.height());
    let (cells, sets) = scr.label_sets();
    let t = std::time::Instant::now();
    let labels: Vec<i32> = cells.iter().map(|&c| if c == 0 { 0 } else { sets[c as usize][0] as i32 + 1 }).collect();
    let lap = |s: &str, t: &std::time::Instant| eprintln!("{s}: {:.3}s", t.elapsed().as_secs_f64());
    lap("labels", &t);
    let grid = Grid::from_labels(&labels, w, h).unwrap();
    lap("grid", &t);
    let (hs, cs, r, p) = RidgePoints::scans(&grid, Connectivity::C8);
    lap("scans", &t);
    let multi = grid.interior().filter(|&q| grid.is_free(q) && cs.count(q) > 1).count();
    let free = grid.interior().filter(|&q| grid.is_free(q)).count();
    eprintln!("cells with several contacts: {multi} of {free} free; ridge cells {}, constructed points {}", r.iter().filter(|&&x| x).count(), p.count());
    let mut hg = ridge::HalfGrid::new(&grid);
    let band = ridge::coarse(&grid, &hs, &r, Some(&p));
    lap("coarse", &t);
    hg.mark(&grid, &band, &r, Some(&p));
    hg.thin(&grid, &hs);
    lap("thin", &t);
    let graph = SkeletalGraph::from_half_grid(&hg, &grid, &hs);
    lap("graph", &t);
    let pg = PathGraph::build(&graph, hg.w, &grid, &cs);
    lap("pathgraph", &t);
    let t = std::time::Instant::now();
    let sk = utak_skeleton::Skeleton::compute_labels(&labels, w, h, utak_skeleton::Options::default()).unwrap();
    lap("whole", &t);
    let t = std::time::Instant::now();
    let (g2, p2) = utak_skeleton::prune::prune(&sk, 4.0);
    lap("prune", &t);
    let (sk_edges, sk_len) = (pg.edges.len(), sk.graph.len());
    drop((sk, pg));
    // Each twice: the second run reuses the buffers of the first (`utak_skeleton::pool`).
    let twice = |what: &str, f: fn(Grid, utak_skeleton::Options, f64) -> utak_skeleton::Skeleton| {
        let mut out = None;
        for _ in 0..2 {
            drop(out.take());
            let t = std::time::Instant::now();
            out = Some(f(Grid::from_labels(&labels, w, h).unwrap(), utak_skeleton::Options::default(), 4.0));
            lap(what, &t);
        }
        out.expect("computed")
    };
    let pruned = twice("compute_pruned (whole job, pruned)", utak_skeleton::Skeleton::compute_pruned);
    let lean = twice("compute_without_steps (SHAPE's)", utak_skeleton::Skeleton::compute_without_steps);
    eprintln!("without steps: graph {} vertices, pathgraph {} edges", lean.graph.len(), lean.pathgraph().edges.len());
    assert_eq!((lean.graph.components(), lean.graph.cycles()), (pruned.graph.components(), pruned.graph.cycles()));
    assert_eq!(pruned.pathgraph().edges, p2.edges);
    assert_eq!(pruned.graph.pos, g2.pos);
    eprintln!("graph {} -> {} vertices, pathgraph {} -> {} edges ({})", sk_len, g2.len(), sk_edges, p2.edges.len(), p2.vertices.len());
}
