//! Integration tests: contact_oracle.
