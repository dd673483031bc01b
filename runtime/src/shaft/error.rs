//! Errors of the shaft element.

/// Why a [`ShaftElement`](super::ShaftElement) has no matrices.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShaftError {
    /// A dimension, material constant or shear coefficient is NaN or infinite.
    #[error("shaft element `{name}` is not finite ({value})")]
    NonFinite {
        /// The field, e.g. `od`.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A quantity that must be positive is zero or negative.
    #[error("shaft element `{name}` must be positive, got {value}")]
    NotPositive {
        /// The field, e.g. `length`.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The inner diameter is negative or not smaller than the outer diameter.
    #[error("shaft element inner diameter {id} must lie in [0, od = {od})")]
    BadDiameters {
        /// Outer diameter.
        od: f64,
        /// Inner diameter.
        id: f64,
    },
    /// The shear coefficient came out zero, negative or non-finite (e.g. from an
    /// unphysical Poisson's ratio).
    #[error("shear coefficient κ = {kappa} is not a positive number (ν = {poisson})")]
    BadShearCoefficient {
        /// The coefficient.
        kappa: f64,
        /// The Poisson's ratio it was computed from.
        poisson: f64,
    },
    /// A shear coefficient that is neither `cowper`, `hutchinson` nor a number.
    #[error("unknown shear coefficient `{given}`: expected \"cowper\", \"hutchinson\" or a number")]
    UnknownShearCoefficient {
        /// What was given.
        given: String,
    },
}
