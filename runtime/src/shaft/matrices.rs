//! The element's 8×8 matrices, from the engine-derived model.

use nalgebra::SMatrix;

use super::element::ShaftElement;
use super::error::ShaftError;
use super::model::ShaftElementModel;
use crate::LinearModel;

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
    /// The parameters of the derived model [`ShaftElementModel`] for this element (the
    /// switches set ρI, 2ρI or Φ to zero).
    pub fn model(&self) -> ShaftElementModel {
        let (a, i) = (self.area(), self.second_moment());
        ShaftElementModel {
            l: self.length,
            rho_a: self.rho * a,
            rho_i: if self.rotary_inertia {
                self.rho * i
            } else {
                0.0
            },
            rho_ip: if self.gyroscopic {
                2.0 * self.rho * i
            } else {
                0.0
            },
            ei: self.e * i,
            phi: self.phi(),
        }
    }

    /// M, G (C = C_b + ΩG, G[θx0, θy0] > 0 convention) and K, 8×8, in the DOF order of
    /// [`ELEMENT_DOF_NAMES`](super::ELEMENT_DOF_NAMES), from the engine-derived
    /// [`ShaftElementModel`].
    pub fn matrices(&self) -> Result<ElementMatrices, ShaftError> {
        self.check()?;
        let model = self.model();
        let phi = model.phi;
        if !phi.is_finite() {
            return Err(ShaftError::NonFinite {
                name: "phi",
                value: phi,
            });
        }
        Ok(ElementMatrices {
            mass: model.mass(),
            gyroscopic: model.gyroscopic(),
            stiffness: model.stiffness(),
        })
    }
}
