//! The element as a derived model: coordinates, shape functions and energies.

/// The engine's declaration of the rotating Timoshenko element (not yet derived).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftElementModel {
    /// Length L.
    pub l: f64,
}
