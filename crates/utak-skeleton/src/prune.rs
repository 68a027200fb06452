//! Pruning superfluous branches (V.2.7).
