//! Errors of the analyses.

use crate::error::ModelError;

/// An error of an analysis: bad input, or a numerical failure. Never a panic.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The model's parameters or matrices are invalid.
    #[error(transparent)]
    Model(ModelError),
    /// A speed range has no points, or a speed list is empty.
    #[error("the speed range is empty")]
    EmptySpeedRange,
    /// A speed range ends before it starts (or start == end with more than one point).
    #[error("the speed range is reversed or degenerate: start {start} rad/s, end {end} rad/s")]
    ReversedSpeedRange {
        /// First speed (rad/s).
        start: f64,
        /// Last speed (rad/s).
        end: f64,
    },
    /// A speed (or time step, or another scalar input) is NaN or infinite.
    #[error("`{name}` is not finite ({value})")]
    NonFiniteInput {
        /// What the value is.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// A speed lies outside the speeds at which a matrix model's coefficients are tabulated.
    #[error(
        "speed {} is outside the coefficient table: {}",
        crate::error::speed_text(*.speed),
        crate::error::range_text(*.min, *.max)
    )]
    SpeedOutsideTable {
        /// The requested speed (rad/s).
        speed: f64,
        /// Lowest tabulated speed (rad/s).
        min: f64,
        /// Highest tabulated speed (rad/s).
        max: f64,
    },
    /// The eigenvalue solver did not converge.
    #[error("the eigenvalue solver failed at {speed} rad/s: {reason}")]
    EigenSolver {
        /// Spin speed (rad/s).
        speed: f64,
        /// What went wrong.
        reason: String,
    },
    /// The dynamic-stiffness matrix `K − Ω²M + iΩC` is singular at this speed (undamped
    /// resonance hit exactly).
    #[error("the dynamic-stiffness matrix is singular at {speed} rad/s")]
    SingularDynamicStiffness {
        /// Spin speed (rad/s).
        speed: f64,
    },
    /// A matrix that must be square is not, or its size disagrees with the DOF count.
    #[error("matrix `{name}` is {rows}×{cols}, expected {expected_rows}×{expected_cols}")]
    Shape {
        /// Which matrix.
        name: String,
        /// Its rows.
        rows: usize,
        /// Its columns.
        cols: usize,
        /// Rows expected.
        expected_rows: usize,
        /// Columns expected.
        expected_cols: usize,
    },
    /// A coordinate named in the input does not exist in the model.
    #[error("unknown coordinate `{name}`; the model's coordinates are: {known}")]
    UnknownDof {
        /// The name asked for.
        name: String,
        /// The model's coordinates, comma separated.
        known: String,
    },
    /// A matrix file could not be parsed or is inconsistent.
    #[error("matrix model file: {0}")]
    MatrixFile(String),
    /// Any other invalid input, described.
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// Writing a plot failed.
    #[error("plot: {0}")]
    Plot(String),
}

impl From<ModelError> for AnalysisError {
    /// Wraps a model error; a speed outside a coefficient table becomes
    /// [`AnalysisError::SpeedOutsideTable`].
    fn from(e: ModelError) -> Self {
        match e {
            ModelError::SpeedOutsideTable { speed, min, max } => {
                AnalysisError::SpeedOutsideTable { speed, min, max }
            }
            e => AnalysisError::Model(e),
        }
    }
}

/// `a > b`, false when either is NaN (so that `!above(a, b)` rejects NaN too).
#[inline]
pub(crate) fn above(a: f64, b: f64) -> bool {
    a > b
}

/// Checks that a scalar input is finite.
pub(crate) fn finite(name: &str, value: f64) -> Result<f64, AnalysisError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AnalysisError::NonFiniteInput {
            name: name.to_string(),
            value,
        })
    }
}
