mod common;
mod scenes;
mod worlds;
