//! The digital skeleton of free space (Rowat 1979, chapter V.2).
#![warn(missing_docs)]
