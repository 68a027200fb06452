//! Integration tests: digital_oracle.
