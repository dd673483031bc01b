//! Independent reference routes for the cross-check tests.
//!
//! Nothing here depends on `rotorgen` or `rotorgen-lagrange`: the point is a check that shares
//! no code with the engine and the macro. Three routes per model:
//!
//! - hand-typed matrices: [`eight_dof`] (the book's Eq. 2.18 as laid out in
//!   `shared/docs/eight-dof-model.md`), [`jeffcott`], [`double_pendulum`];
//! - closed forms of eigenvalues / natural frequencies ([`jeffcott::eigenvalues`],
//!   [`double_pendulum::natural_frequencies_squared`]);
//! - automatic differentiation of plain-Rust energies and forces with num-dual ([`numdual`]),
//!   including approach (ii) of the 8-DOF model, where the spin lives in the kinetic energy.
//!
//! Parameter sets and proptest strategies are in [`params`]; [`max_rel_diff`] and
//! [`max_scaled_diff`] compare matrices.

pub mod double_pendulum;
pub mod eight_dof;
pub mod jeffcott;
pub mod numdual;
pub mod params;

pub use params::{DoublePendulumParams, EightDofParams, JeffcottParams};

use nalgebra::SMatrix;

/// Largest entrywise relative difference `|aᵢⱼ − bᵢⱼ| / max(|aᵢⱼ|, |bᵢⱼ|)`; entries equal in
/// both (including both zero) count 0. Strict: an entry that is zero in one matrix and
/// nonzero in the other gives 1. Returns infinity if any entry is not finite.
pub fn max_rel_diff<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
) -> f64 {
    a.iter().zip(b.iter()).fold(0.0, |acc: f64, (&x, &y)| {
        if !x.is_finite() || !y.is_finite() {
            f64::INFINITY
        } else if x == y {
            acc
        } else {
            acc.max((x - y).abs() / x.abs().max(y.abs()))
        }
    })
}

/// Largest entrywise difference relative to the largest entry magnitude of either matrix,
/// `max |aᵢⱼ − bᵢⱼ| / max(max |aᵢⱼ|, max |bᵢⱼ|)`; 0 when both are zero. For results that
/// carry rounding-level noise in entries that are exactly zero in the other matrix.
/// Returns infinity if any entry is not finite.
pub fn max_scaled_diff<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
) -> f64 {
    if a.iter().chain(b.iter()).any(|v| !v.is_finite()) {
        return f64::INFINITY;
    }
    let scale = a.amax().max(b.amax());
    if scale == 0.0 {
        0.0
    } else {
        (a - b).amax() / scale
    }
}
