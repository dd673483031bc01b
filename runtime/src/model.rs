//! The traits that `#[derive(Model)]` implements.

use nalgebra::SMatrix;

use crate::error::ModelError;
use crate::state_space::{SystemMatrices, state_matrix};

/// What the run time knows about one parameter of a model.
///
/// With the `serde` feature, `Serialize`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ParamInfo {
    /// The key: a field name, or `field.sub` for a nested parameter struct (`bearing1.kxx`).
    pub key: &'static str,
    /// True for masses and inertias (parameters that appear in M): must be `> 0`.
    pub positive: bool,
    /// True for parameters the equations divide by: must be nonzero.
    pub nonzero: bool,
}

/// One symbolic matrix (or vector), printed.
///
/// With the `serde` feature, `Serialize`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MatrixEquations {
    /// Plain text, rows on lines, a common factor pulled out where there is one.
    pub text: &'static str,
    /// LaTeX (`pmatrix`).
    pub latex: &'static str,
    /// Every nonzero entry `(row, col, canonical text)`, row-major: the engine's canonical
    /// form printed by `rotorgen_lagrange::print::Names::text` (for a vector, `col` is 0).
    /// Two equal expressions print identically, so tests compare these strings.
    pub entries: &'static [(usize, usize, &'static str)],
}

/// The symbolic equations of motion `M q̈ + (C_b + Ω G) q̇ + K q = R(t)` of a model.
///
/// With the `serde` feature, `Serialize`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Equations {
    /// The mass matrix M.
    pub mass: MatrixEquations,
    /// The damping matrix C_b (the part of C that does not scale with the spin speed).
    pub damping: MatrixEquations,
    /// The gyroscopic matrix G (C = C_b + Ω G).
    pub gyroscopic: MatrixEquations,
    /// The stiffness matrix K.
    pub stiffness: MatrixEquations,
    /// The forcing R(t): what is left of the equations when q = q̇ = q̈ = 0, moved to the right.
    pub forcing: MatrixEquations,
}

/// Model metadata and parameter access, without the static size (object safe).
///
/// Implemented by `#[derive(Model)]`; the analyses and the command line use it through
/// `&dyn ModelInfo`.
pub trait ModelInfo {
    /// The model's name (the struct's name).
    fn name(&self) -> &'static str;
    /// The generalized coordinates, in order.
    fn dof_names(&self) -> &'static [&'static str];
    /// The indices (into [`dof_names`](ModelInfo::dof_names)) of the coordinates that are
    /// angles (rad), ascending; every other coordinate is a length (m). Generated from the
    /// declaration: `#[rotorgen(angles = [...])]` and the pairs of every `gyroscopic(...)`,
    /// never from the names. Default: none.
    fn angular_dofs(&self) -> &'static [usize] {
        &[]
    }
    /// Every parameter, in declaration order.
    fn params(&self) -> &'static [ParamInfo];
    /// The spin-speed symbol, if the model declares one.
    fn spin_symbol(&self) -> Option<&'static str>;
    /// The symbolic matrices, as derived at compile time.
    fn equations(&self) -> &'static Equations;
    /// The Rust source the macro generated for this model, pretty-printed.
    fn generated_source(&self) -> &'static str;
    /// The value of the parameter `key` (see [`ParamInfo::key`]).
    fn param(&self, key: &str) -> Result<f64, ModelError>;
    /// Sets the parameter `key`. Unknown keys are an error.
    fn set_param(&mut self, key: &str, value: f64) -> Result<(), ModelError>;
    /// M, C_b, G and K at the current parameters, as dynamically sized matrices.
    fn system_matrices(&self) -> SystemMatrices;

    /// Checks every parameter: finite; masses and inertias positive; divisors nonzero.
    fn validate(&self) -> Result<(), ModelError> {
        check_params(self.params(), |key| self.param(key))
    }

    /// The declared bearings (`bearing(x, y, field)`), in order. Default: none.
    fn bearings(&self) -> &'static [crate::BearingInfo] {
        &[]
    }

    /// One line saying what the model is, if declared (`description = "..."`).
    fn description(&self) -> Option<&'static str> {
        None
    }
    /// The default speed range of sweeps, rpm `(lo, hi)`, if declared
    /// (`speed_range_rpm = (lo, hi)`).
    fn speed_range_rpm(&self) -> Option<(f64, f64)> {
        None
    }
    /// The operating speed range, rpm `(lo, hi)`, if declared (`operating_range_rpm = (lo, hi)`).
    fn operating_range_rpm(&self) -> Option<(f64, f64)> {
        None
    }
}

/// A linear model of `N` degrees of freedom: `M q̈ + (C_b + Ω G) q̇ + K q = R(t)`.
///
/// Implemented by `#[derive(Model)]` with straight-line code on the parameters.
pub trait LinearModel<const N: usize>: ModelInfo {
    /// The mass matrix M.
    fn mass(&self) -> SMatrix<f64, N, N>;
    /// The damping matrix C_b (bearings, dampers; not proportional to the spin speed).
    fn damping(&self) -> SMatrix<f64, N, N>;
    /// The gyroscopic matrix G, skew-symmetric for a rotor.
    fn gyroscopic(&self) -> SMatrix<f64, N, N>;
    /// The stiffness matrix K (not symmetric when bearings are cross-coupled).
    fn stiffness(&self) -> SMatrix<f64, N, N>;

    /// The full damping matrix at spin speed `spin` (rad/s): `C_b + Ω G`.
    fn damping_at(&self, spin: f64) -> SMatrix<f64, N, N> {
        self.damping() + self.gyroscopic() * spin
    }

    /// The state matrix `A(Ω) = [[0, I], [−M⁻¹K, −M⁻¹C(Ω)]]` on the state `[q; q̇]`.
    ///
    /// Validates the parameters first; a singular M is an error.
    fn state_matrix(&self, spin: f64) -> Result<nalgebra::DMatrix<f64>, ModelError> {
        self.validate()?;
        let m = self.mass();
        let c = self.damping_at(spin);
        let k = self.stiffness();
        state_matrix(&m, &c, &k)
    }
}

/// Checks parameter values against their [`ParamInfo`] constraints.
///
/// ```
/// use rotorgen::{ModelError, ParamInfo};
/// let info = [ParamInfo { key: "m", positive: true, nonzero: true }];
/// let bad = rotorgen::__private::check_params(&info, |_| Ok(-1.0));
/// assert!(matches!(bad, Err(ModelError::NotPositive { .. })));
/// ```
pub fn check_params(
    params: &[ParamInfo],
    mut value: impl FnMut(&str) -> Result<f64, ModelError>,
) -> Result<(), ModelError> {
    for p in params {
        let v = value(p.key)?;
        if !v.is_finite() {
            return Err(ModelError::NonFinite {
                name: p.key.to_string(),
                value: v,
            });
        }
        if p.positive && v <= 0.0 {
            return Err(ModelError::NotPositive {
                name: p.key.to_string(),
                value: v,
            });
        }
        if p.nonzero && v == 0.0 {
            return Err(ModelError::Zero {
                name: p.key.to_string(),
            });
        }
    }
    Ok(())
}

impl SystemMatrices {
    /// Builds the dynamically sized matrices of a statically sized model.
    pub fn from_model<const N: usize, T: LinearModel<N> + ?Sized>(model: &T) -> Self {
        SystemMatrices {
            mass: to_dynamic(&model.mass()),
            damping: to_dynamic(&model.damping()),
            gyroscopic: to_dynamic(&model.gyroscopic()),
            stiffness: to_dynamic(&model.stiffness()),
        }
    }
}

fn to_dynamic<const N: usize>(m: &SMatrix<f64, N, N>) -> nalgebra::DMatrix<f64> {
    nalgebra::DMatrix::from_fn(N, N, |i, j| m[(i, j)])
}
