//! Rigid-body modes: eigenvalues of the state matrix that are zero to within rounding (free
//! axial or torsional motion, an unsupported rotor).
//!
//! # Why rounding does not give a clean zero
//! A free coordinate (K q = 0 for a rigid-body vector q) makes `λ = 0` a **defective** double
//! eigenvalue of the state matrix: the motion `q(t) = (a + b t) q` is a 2 × 2 Jordan block.
//! Rounding perturbs the state matrix B by `δ ≈ ε ‖B‖`, and a Jordan block splits by the
//! square root of that: the two computed eigenvalues are `≈ ±√(ε) ‖B‖` (about 1e-8 × the
//! largest |λ|), real or complex, of either sign. A 56-node compressor with free axial and
//! torsional motion shows `±0.0046 1/s`: "unstable" and a "mode at 0.46 mHz", both rounding.
//!
//! # The test
//! An eigenvalue is rigid-body when zero lies within its own accuracy:
//! - with an error bound (the balanced solver's first-order `2n ε ‖B‖ κ(λ)`, see
//!   [`Mode::error_bound`](super::Mode::error_bound)): `|λ| ≤ error_bound`. For a split
//!   Jordan block the condition number is `κ ≈ 1/(2√ε)`, so the bound is `≈ n √ε ‖B‖ ≥ |λ|`:
//!   the split pair is caught by its own bound, whatever the model's scaling. A soft but real
//!   mode (a very soft bearing) is resolved from zero, its bound below |λ|: it stays a mode.
//!   (Far enough down, about 1e-7 of the highest eigenvalue on a 40-DOF beam, a soft mode's
//!   own bound reaches |λ|: the solver no longer resolves it from zero, and neither test can.)
//! - without one (real roots, and the small solver's stable modes):
//!   `|λ| ≤` [`RIGID_BODY_TOLERANCE`] `× scale`, `scale` the largest |λ| of the model at that
//!   speed. The tolerance is 64 √ε (≈ 1e-6), above the `√ε`-split with room for the dimension
//!   and the balance; a real mode within a factor of a million of the model's highest one is
//!   a mode.
//! - in any case `|λ| ≤ 1024 ε × scale`: at the rounding level of the largest eigenvalue
//!   nothing is resolved from zero (a simple zero, from a free body with damping to ground,
//!   comes out there).
//!
//! Both tests are invariant under a change of coordinate units (a diagonal similarity does
//! not change eigenvalues, and the solver balances the state matrix before it iterates) and
//! of the time unit (every |λ| and every bound scales alike): a badly scaled model (mm next to
//! rad, 1e12 N/m next to 1 N m/rad) classifies as its well-scaled twin.

use num_complex::Complex64;

/// Relative size (to the largest |λ| at that speed) under which an eigenvalue without an
/// error bound counts as a rigid-body root: 64 √ε ≈ 9.5e-7 (see the module doc).
pub const RIGID_BODY_TOLERANCE: f64 = 64.0 * 1.490_116_119_384_765_6e-8;

/// Whether the eigenvalue `lambda` (with its error bound, if the solver gave one) is a
/// rigid-body root of a model whose largest |λ| at that speed is `scale` (see the module
/// doc). A zero eigenvalue is always rigid-body; a non-finite one never.
pub fn is_rigid_body(lambda: Complex64, error_bound: Option<f64>, scale: f64) -> bool {
    let size = lambda.norm();
    if !size.is_finite() {
        return false;
    }
    let scale = if scale.is_finite() { scale } else { 0.0 };
    size == 0.0
        || size <= 1024.0 * f64::EPSILON * scale
        || match error_bound {
            Some(b) => size <= b,
            None => size <= RIGID_BODY_TOLERANCE * scale,
        }
}

/// The number of rigid-body motions behind `roots` eigenvalues of the state matrix counted
/// as rigid-body (conjugates counted apart): each free motion is a double zero eigenvalue.
pub fn rigid_body_motions(roots: usize) -> usize {
    roots.div_ceil(2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_split_jordan_block_is_rigid_body_and_a_resolved_root_is_not() {
        let c = |re: f64, im: f64| Complex64::new(re, im);
        // Split of ≈ √ε × 3e5 against the largest |λ| 3e5: rigid by the relative test.
        assert!(is_rigid_body(c(0.0046, 0.0), None, 3.0e5));
        assert!(is_rigid_body(c(-0.002, 0.0029), None, 3.0e5));
        // Same split with its own bound (n √ε ‖B‖).
        assert!(is_rigid_body(c(0.0046, 0.0), Some(0.05), 1.0));
        // A soft real mode: 1 rad/s next to 1e5 rad/s, bound 1e-9; with its bound it stays a
        // mode even 1e-7 below the top.
        assert!(!is_rigid_body(c(-0.01, 1.0), Some(1e-9), 1.0e5));
        assert!(!is_rigid_body(c(-0.01, 1.0), None, 1.0e5));
        assert!(!is_rigid_body(c(-1e-4, 0.01), Some(1e-9), 1.0e5));
        assert!(is_rigid_body(c(-1e-4, 0.01), None, 1.0e5));
        // At the rounding level of the largest eigenvalue, whatever the bound says.
        assert!(is_rigid_body(c(1e-12, 0.0), Some(0.0), 1.0e5));
        assert!(is_rigid_body(c(0.0, 0.0), None, 0.0));
        assert!(!is_rigid_body(c(f64::NAN, 0.0), Some(1.0), 1.0));
        assert_eq!(rigid_body_motions(4), 2);
        assert_eq!(rigid_body_motions(3), 2);
        assert_eq!(rigid_body_motions(0), 0);
    }
}
