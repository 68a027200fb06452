//! One integration-test binary for TABLETOP (one link step on a small machine).
mod contact_oracle;
mod digital_oracle;
mod invariants;
mod senses;
mod thesis_cases;
mod vertex_contacts;
