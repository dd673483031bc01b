//! The element's 8×8 matrices, from the engine-derived model.

use nalgebra::SMatrix;

use super::element::ShaftElement;
use super::error::ShaftError;

/// The element's matrices in the DOF order
/// `x0, y0, theta_x0, theta_y0, x1, y1, theta_x1, theta_y1`.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementMatrices {
    /// The mass matrix M (translational and, when enabled, rotary inertia).
    pub mass: SMatrix<f64, 8, 8>,
    /// The gyroscopic matrix G: C = C_b + ΩG, with G[θx0, θy0] > 0 as for a disk.
    pub gyroscopic: SMatrix<f64, 8, 8>,
    /// The stiffness matrix K (bending and shear).
    pub stiffness: SMatrix<f64, 8, 8>,
}

impl ShaftElement {
    /// M, G (C = C_b + ΩG, G[θx0, θy0] > 0 convention) and K, 8×8, in the DOF order of
    /// [`ELEMENT_DOF_NAMES`](super::ELEMENT_DOF_NAMES).
    pub fn matrices(&self) -> Result<ElementMatrices, ShaftError> {
        self.check()?;
        Err(ShaftError::NotYetDerived)
    }
}
