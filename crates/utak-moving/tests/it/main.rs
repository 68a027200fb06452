mod common;
mod worlds;
