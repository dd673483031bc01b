//! Run-time errors of models.

/// An error about a model's parameters or matrices, found at run time.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A parameter is NaN or infinite.
    #[error("parameter `{name}` is not finite ({value})")]
    NonFinite {
        /// Parameter key, e.g. `bearing1.kxx`.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// A mass or inertia (a parameter that appears in M) is zero or negative.
    #[error("parameter `{name}` is a mass or inertia and must be positive, got {value}")]
    NotPositive {
        /// Parameter key.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// A parameter that the equations divide by is zero.
    #[error("parameter `{name}` appears in a denominator and must be nonzero")]
    Zero {
        /// Parameter key.
        name: String,
    },
    /// A denominator of the equations (a sum of parameters, e.g. `1 + phi`) is zero.
    #[error("the denominator `{denominator}` of the equations is zero at these parameters")]
    ZeroDenominator {
        /// The denominator, printed.
        denominator: String,
    },
    /// No parameter of that key exists on the model.
    #[error("unknown parameter `{name}`; known parameters: {known}")]
    UnknownParameter {
        /// The key asked for.
        name: String,
        /// The model's keys, comma separated.
        known: String,
    },
    /// The mass matrix cannot be inverted. The analyses report it only when that is not
    /// because of massless coordinates (zero rows and columns of M, see [`crate::massless`]),
    /// which they handle; [`state_matrix`](crate::state_matrix) reports it for those too.
    #[error("the mass matrix is singular")]
    SingularMass,
    /// A massless coordinate (zero row and column of M, no damping) that its static equations
    /// do not determine: the stiffness block of the condensed coordinates is singular.
    #[error(
        "massless coordinate `{coordinate}` is not determined by the stiffness: it has no inertia and no damping, and the stiffness of the massless coordinates is singular"
    )]
    MasslessUndetermined {
        /// The coordinate's name (`q[i]` when the matrices carry no names).
        coordinate: String,
        /// Its index.
        index: usize,
    },
    /// Damped massless coordinates whose damping block `(C_b + ΩG)` is singular, so they are
    /// neither condensable nor first-order states.
    #[error(
        "massless coordinate `{coordinate}` has no inertia and its damping (with the other damped massless coordinates) is singular"
    )]
    MasslessSingularDamping {
        /// The coordinate's name (`q[i]` when the matrices carry no names).
        coordinate: String,
        /// Its index.
        index: usize,
    },
    /// Matrix dimensions do not agree.
    #[error("matrix `{name}` is {rows}×{cols}, expected {expected}×{expected}")]
    Shape {
        /// Which matrix.
        name: String,
        /// Its rows.
        rows: usize,
        /// Its columns.
        cols: usize,
        /// The model's DOF count.
        expected: usize,
    },
    /// A speed lies outside the speeds at which a model's coefficients are tabulated.
    #[error("speed {speed} rad/s is outside the coefficient table [{min}, {max}] rad/s")]
    SpeedOutsideTable {
        /// The requested speed (rad/s).
        speed: f64,
        /// Lowest tabulated speed (rad/s).
        min: f64,
        /// Highest tabulated speed (rad/s).
        max: f64,
    },
    /// A speed lies outside one named coefficient table (a station rotor's bearing).
    #[error(
        "speed {} is outside the coefficient table of `{table}`: {}",
        crate::error::speed_text(*.speed),
        crate::error::range_text(*.min, *.max)
    )]
    SpeedOutsideNamedTable {
        /// The table's owner (a bearing's name).
        table: String,
        /// The requested speed (rad/s).
        speed: f64,
        /// Lowest tabulated speed (rad/s).
        min: f64,
        /// Highest tabulated speed (rad/s).
        max: f64,
    },
    /// A matrix entry is NaN or infinite.
    #[error("matrix `{name}` has a non-finite entry at ({row}, {col})")]
    NonFiniteMatrix {
        /// Which matrix.
        name: String,
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
    },
}

impl ModelError {
    /// The same error with coordinates named from `names` (the massless-coordinate errors
    /// carry an index; the matrices they come from carry no names).
    ///
    /// ```
    /// use rotorgen::ModelError;
    /// let e = ModelError::MasslessUndetermined { coordinate: "q[1]".into(), index: 1 };
    /// let named = e.named(&["x".to_string(), "theta_x".to_string()]);
    /// assert!(named.to_string().contains("`theta_x`"));
    /// ```
    pub fn named(self, names: &[String]) -> Self {
        match self {
            ModelError::MasslessUndetermined { index, coordinate } => {
                ModelError::MasslessUndetermined {
                    coordinate: names.get(index).cloned().unwrap_or(coordinate),
                    index,
                }
            }
            ModelError::MasslessSingularDamping { index, coordinate } => {
                ModelError::MasslessSingularDamping {
                    coordinate: names.get(index).cloned().unwrap_or(coordinate),
                    index,
                }
            }
            other => other,
        }
    }
}

/// A speed for a message: rpm and rad/s, without rounding noise (`1000 rpm (104.72 rad/s)`).
pub(crate) fn speed_text(rad_s: f64) -> String {
    format!(
        "{} rpm ({} rad/s)",
        short(rad_s * 60.0 / std::f64::consts::TAU),
        short(rad_s)
    )
}

/// A speed range for a message: `4000 to 12000 rpm (418.879 to 1256.64 rad/s)`.
pub(crate) fn range_text(min: f64, max: f64) -> String {
    let rpm = 60.0 / std::f64::consts::TAU;
    format!(
        "{} to {} rpm ({} to {} rad/s)",
        short(min * rpm),
        short(max * rpm),
        short(min),
        short(max)
    )
}

/// Six significant digits, trailing zeros dropped.
fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let magnitude = v.abs().log10().floor() as i32;
    let decimals = (5 - magnitude).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}
