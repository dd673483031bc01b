//! PLACEHOLDER of the interface of branch `element` (the engine-derived Timoshenko element):
//! replaced by that branch's module when it is merged. `matrices()` returns an error here.

use nalgebra::SMatrix;

/// The shear coefficient κ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShearCoefficient {
    /// Cowper (1966).
    Cowper,
    /// Hutchinson (2001).
    Hutchinson,
    /// A given value.
    Value(f64),
}

/// One shaft element.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftElement {
    /// Length (m).
    pub length: f64,
    /// Outer diameter (m).
    pub od: f64,
    /// Inner diameter (m).
    pub id: f64,
    /// Density.
    pub rho: f64,
    /// Young's modulus.
    pub e: f64,
    /// Shear modulus.
    pub g: f64,
    /// κ.
    pub shear_coefficient: ShearCoefficient,
    /// Shear on.
    pub shear: bool,
    /// Rotary inertia on.
    pub rotary_inertia: bool,
    /// Gyroscopic on.
    pub gyroscopic: bool,
}

/// M, G, K of an element.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementMatrices {
    /// M.
    pub mass: SMatrix<f64, 8, 8>,
    /// G.
    pub gyroscopic: SMatrix<f64, 8, 8>,
    /// K.
    pub stiffness: SMatrix<f64, 8, 8>,
}

/// Element errors.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShaftError {
    /// Placeholder.
    #[error("the shaft element is not merged yet")]
    NotMerged,
}

impl ShaftElement {
    /// Placeholder.
    pub fn matrices(&self) -> Result<ElementMatrices, ShaftError> {
        Err(ShaftError::NotMerged)
    }
}
