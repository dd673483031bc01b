//! # rotorgen
//!
//! Rotordynamic models whose equations of motion are derived symbolically **at compile time**.
//!
//! A model is a struct of `f64` parameters with a `#[derive(Model)]` and `#[rotorgen(...)]`
//! attributes declaring its coordinates, energies and forces. The macro applies the Lagrange
//! equations with exact arithmetic, linearizes about `q = q̇ = 0`, and implements
//! [`LinearModel`] with straight-line code that fills `nalgebra` matrices:
//!
//! `M q̈ + (C_b + Ω G) q̇ + K q = R(t)`.
//!
//! ```
//! use rotorgen::{LinearModel, Model};
//!
//! /// The Jeffcott rotor: a point mass on a massless shaft.
//! #[derive(Model)]
//! #[rotorgen(coordinates = [x, y])]
//! #[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
//! #[rotorgen(potential = 0.5 * k * (x.powi(2) + y.powi(2)))]
//! #[rotorgen(force(x) = -c * dot(x), force(y) = -c * dot(y))]
//! struct Jeffcott {
//!     m: f64,
//!     k: f64,
//!     c: f64,
//! }
//!
//! let rotor = Jeffcott { m: 2.0, k: 800.0, c: 4.0 };
//! assert_eq!(rotor.mass()[(0, 0)], 2.0);
//! assert_eq!(rotor.stiffness()[(1, 1)], 800.0);
//! assert_eq!(rotor.damping()[(0, 0)], 4.0);
//! ```

#![warn(missing_docs)]

// The crate derives its own models (the shaft element); generated code names `::rotorgen`.
extern crate self as rotorgen;

pub mod analysis;
mod bearing;
mod error;
pub mod file_model;
pub mod massless;
mod model;
pub mod rotor;
pub mod shaft;
mod state_space;
mod station;

pub use bearing::Bearing;
pub use error::ModelError;
pub use file_model::{DerivedModel, FileError, FileErrors};
pub use model::{Equations, LinearModel, MatrixEquations, ModelInfo, ParamInfo};
pub use rotorgen_derive::Model;
pub use state_space::{DynMatrices, SystemMatrices, state_matrix};

/// Re-exported so generated code and users agree on one `nalgebra` version.
pub use nalgebra;
/// The symbolic engine, re-exported for run-time derivation of model files.
pub use rotorgen_lagrange as lagrange;

#[doc(hidden)]
pub mod __private {
    //! Items the generated code uses. Not part of the public API.
    pub use crate::model::check_params;
}
