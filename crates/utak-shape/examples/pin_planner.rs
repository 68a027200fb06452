//! A fingerprint of the planner on the benchmark room at four resolutions (its cell mask,
//! pathgraph, the routes of one query and of 100 seeded random ones), for checking that a speed change keeps the
//! planner's output bit for bit: run it before and after and compare the lines.
mod common;
use std::hash::{Hash, Hasher};
use utak_shape::pathfind::{Planner, Query};
use utak_shape::screen::{Screen, Window};
use utak_shape::P2;
fn main() {
    let objs = common::room_obstacles();
    for res in [0.25, 0.5, 1.0, 2.0] {
        let scr = Screen::from_polygons(&objs, Window::bounds(0.0, 0.0, 1024.0, 1024.0, res)).unwrap();
        let n = scr.width() * scr.height();
        let p = Planner::new(scr).unwrap();
        let mut hs = std::collections::hash_map::DefaultHasher::new();
        for c in 0..n {
            p.is_node(c).hash(&mut hs);
        }
        p.pathgraph.vertex.hash(&mut hs);
        for ch in &p.pathgraph.chains {
            (ch.a, ch.b, &ch.cells, ch.len.to_bits(), ch.clear.to_bits(), &ch.word).hash(&mut hs);
        }
        let r = p.find(&Query::new(P2::new(20.0, 20.0), P2::new(1000.0, 1000.0)).k(3)).unwrap();
        for x in &r {
            (x.length.to_bits(), &x.word, &x.cells).hash(&mut hs);
        }
        // Random queries (as in `timing`), each route's tightened points bit for bit.
        let mut qh = std::collections::hash_map::DefaultHasher::new();
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            4.0 + 1016.0 * ((seed >> 11) as f64 / (1u64 << 53) as f64)
        };
        let mut asked = 0;
        while asked < 100 {
            let (a, b) = (P2::new(rnd(), rnd()), P2::new(rnd(), rnd()));
            if p.screen.cartesian.distance(a) < 3.0 || p.screen.cartesian.distance(b) < 3.0 {
                continue;
            }
            asked += 1;
            for x in p.find(&Query::new(a, b).k(3).describe(false)).unwrap_or_default() {
                (x.length.to_bits(), &x.word, &x.cells, x.clearance.to_bits()).hash(&mut qh);
                x.points.iter().for_each(|q| (q.x.to_bits(), q.y.to_bits()).hash(&mut qh));
            }
        }
        println!("res {res}: {} cells, {} vertices, hash {:x}, queries {:x}", p.skeletal_cells(), p.pathgraph.vertex.len(), hs.finish(), qh.finish());
    }
}
