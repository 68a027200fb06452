//! Integration tests of SHAPE, one binary (STYLE: one link step).
mod common;
mod pathfind;
