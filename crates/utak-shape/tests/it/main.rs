//! Integration tests of SHAPE, one binary (STYLE: one link step).
mod astar;
mod common;
mod distance;
mod homotopy;
mod passage;
mod others;
mod pathfind;
mod rope;
mod screen;
mod skeletal;
mod thin;
