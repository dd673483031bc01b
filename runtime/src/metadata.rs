//! What a model says about itself besides its matrices: a description and its speed ranges.
//!
//! The macro and the engine keep their own copy (`rotorgen_lagrange::codegen::Metadata`,
//! used at compile time); this one serves the analyses without the engine (matrix files, the
//! `analysis` feature alone).

/// A model's description and speed ranges (rpm).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModelMetadata {
    /// One line saying what the model is.
    pub description: Option<String>,
    /// The default speed range of sweeps, rpm `(lo, hi)`.
    pub speed_range_rpm: Option<(f64, f64)>,
    /// The operating speed range, rpm `(lo, hi)`.
    pub operating_range_rpm: Option<(f64, f64)>,
}

/// Why a speed range `(lo, hi)` in rpm is not one: `None` when it is (finite, `0 ≤ lo < hi`).
///
/// The same rule as the engine's `rotorgen_lagrange::codegen::range_problem` (a test checks
/// that they agree), so that the attribute, model, station and matrix files judge alike.
pub fn range_problem(lo: f64, hi: f64) -> Option<&'static str> {
    if !lo.is_finite() || !hi.is_finite() {
        Some("the speeds must be finite numbers")
    } else if lo < 0.0 || hi < 0.0 {
        Some("speeds must not be negative")
    } else if lo >= hi {
        Some("the first speed must be below the second")
    } else {
        None
    }
}

#[cfg(all(test, feature = "files"))]
mod tests {
    use super::range_problem;

    #[test]
    fn the_rule_is_the_engines() {
        let values = [
            f64::NAN,
            f64::NEG_INFINITY,
            -1.0,
            0.0,
            0.5,
            3000.0,
            f64::INFINITY,
        ];
        for lo in values {
            for hi in values {
                assert_eq!(
                    range_problem(lo, hi),
                    rotorgen_lagrange::codegen::range_problem(lo, hi),
                    "({lo}, {hi})"
                );
            }
        }
    }
}
