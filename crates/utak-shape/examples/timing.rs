//! Phase timings of the planner on a cluttered 1024-unit room (`UTAK_SHAPE_TIMING=1`); `K`
//! routes a random query, `REPEAT` rounds of them, `DESCRIBE=0` leaves them undescribed.
mod common;
use utak_shape::pathfind::{Planner, Query};
use utak_shape::screen::{Screen, Window};
use utak_shape::P2;

fn main() {
    let res: f64 = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(4.0);
    let objs = common::room_obstacles();
    let t = std::time::Instant::now();
    let scr = Screen::from_polygons(&objs, Window::bounds(0.0, 0.0, 1024.0, 1024.0, res)).unwrap();
    eprintln!("screen {:.3}s", t.elapsed().as_secs_f64());
    let t = std::time::Instant::now();
    let p = Planner::new(scr).unwrap();
    eprintln!("planner {:.3}s, {} vertices, {} chains", t.elapsed().as_secs_f64(), p.pathgraph.vertex.len(), p.pathgraph.chains.len());
    eprintln!("spurs {}, vertices of degree 2: {}", p.pathgraph.spur.iter().filter(|&&b| b).count(), p.pathgraph.at.iter().filter(|a| a.len() == 2).count());
    let t = std::time::Instant::now();
    let r = p.find(&Query::new(P2::new(20.0, 20.0), P2::new(1000.0, 1000.0)).k(3)).unwrap();
    eprintln!("query {:.4}s, best {:.3}", t.elapsed().as_secs_f64(), r[0].length);
    for tighten in [utak_shape::pathfind::Tighten::Exact, utak_shape::pathfind::Tighten::None] {
        let t = std::time::Instant::now();
        for _ in 0..20 {
            p.find(&Query::new(P2::new(20.0, 20.0), P2::new(1000.0, 1000.0)).k(1).tighten(tighten)).unwrap();
        }
        eprintln!("k=1 {tighten:?}: {:.4}s a query", t.elapsed().as_secs_f64() / 20.0);
    }
    // Random queries as in benchmarks/bench_shape.py (clearance >= 3), `K` routes each.
    let k: usize = std::env::var("K").ok().and_then(|v| v.parse().ok()).unwrap_or(1);
    // DESCRIBE=0: leave the routes undescribed, as the Python API does until asked.
    let describe = std::env::var("DESCRIBE").map_or(true, |v| v != "0");
    let mut seed = 7u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        4.0 + 1016.0 * ((seed >> 11) as f64 / (1u64 << 53) as f64)
    };
    let mut qs = Vec::new();
    while qs.len() < 100 {
        let (a, b) = (P2::new(rnd(), rnd()), P2::new(rnd(), rnd()));
        if p.screen.cartesian.distance(a) >= 3.0 && p.screen.cartesian.distance(b) >= 3.0 {
            qs.push(Query::new(a, b).k(k).describe(describe));
        }
    }
    let repeat: usize = std::env::var("REPEAT").ok().and_then(|v| v.parse().ok()).unwrap_or(1);
    let t = std::time::Instant::now();
    for _ in 0..repeat {
        for q in &qs {
            p.find(q).unwrap();
        }
    }
    eprintln!("k={k}, 100 random queries: {:.1} us a query", 1e4 * t.elapsed().as_secs_f64() / repeat as f64);
    let loops: usize = std::env::var("LOOPS").ok().and_then(|v| v.parse().ok()).unwrap_or(20);
    let t = std::time::Instant::now();
    for k in 0..loops {
        let f = (k % 7) as f64 * 100.0;
        p.find(&Query::new(P2::new(20.0 + f, 20.0), P2::new(1000.0 - f, 1000.0)).k(1)).unwrap();
    }
    eprintln!("k=1, varied queries: {:.1} us a query", 1e6 * t.elapsed().as_secs_f64() / loops as f64);
}
