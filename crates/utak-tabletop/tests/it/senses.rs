//! Integration tests: senses.
