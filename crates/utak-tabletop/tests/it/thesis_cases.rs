//! Integration tests: thesis_cases.
