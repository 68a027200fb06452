//! Integration tests of utak-skeleton, one binary (one link step).
mod common;
mod contacts;
mod csquares;
mod figures;
mod heights;
mod parallel;
mod prefault;
mod steps;
mod symmetry;
mod topology;
