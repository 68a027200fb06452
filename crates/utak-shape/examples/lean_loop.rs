mod common;
use utak_shape::screen::{Screen, Window};
fn main() {
    let res: f64 = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(1.0);
    let n: usize = std::env::args().nth(2).and_then(|a| a.parse().ok()).unwrap_or(20);
    let objs = common::room_obstacles();
    let scr = Screen::from_polygons(&objs, Window::bounds(0.0, 0.0, 1024.0, 1024.0, res)).unwrap();
    let (w, h) = (scr.width(), scr.height());
    let (cells, sets) = scr.label_sets();
    let labels: Vec<i32> = cells.iter().map(|&c| if c == 0 { 0 } else { sets[c as usize][0] as i32 + 1 }).collect();
    let mut best = f64::MAX;
    for _ in 0..n {
        let t = std::time::Instant::now();
        let s = utak_skeleton::Skeleton::compute_without_steps(utak_skeleton::grid::Grid::from_labels(&labels, w, h).unwrap(), utak_skeleton::Options::default(), 4.0);
        best = best.min(t.elapsed().as_secs_f64());
        drop(s);
    }
    eprintln!("best {:.1} ms", best * 1e3);
    for _ in 0..2 {
        let t = std::time::Instant::now();
        let s = utak_shape::skeletal::ThesisSkeleton::new(&scr).unwrap();
        eprintln!("thesis skeleton {:.1} ms", t.elapsed().as_secs_f64() * 1e3);
        drop(s);
    }
    let t = std::time::Instant::now();
    let f = utak_shape::distance::FeatureMap::new(&scr.blocked(), w, h);
    eprintln!("features {:.1} ms", t.elapsed().as_secs_f64() * 1e3);
    drop(f);
}
#[allow(dead_code)]
fn unused() {}
