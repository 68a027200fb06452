//! A fingerprint of the planner on the benchmark room at four resolutions (its cell mask,
//! pathgraph and the routes of one query), for checking that a speed change keeps the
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
        println!("res {res}: {} cells, {} vertices, hash {:x}", p.skeletal_cells(), p.pathgraph.vertex.len(), hs.finish());
    }
}
