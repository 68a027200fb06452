//! Re-projection where two objects touch on the screen (IV.4.5).

/// A passage found at finer resolution between two objects that touch on the screen.
#[derive(Clone, Debug, PartialEq)]
pub struct Passage {}
