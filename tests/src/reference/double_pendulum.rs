//! The planar double pendulum linearized about the hanging equilibrium, typed by hand, and its
//! natural frequencies in closed form.
//!
//! Coordinates `[θ1, θ2]`, absolute angles of the two massless rods from the downward vertical;
//! point masses m1 (end of rod 1) and m2 (end of rod 2). Positions
//! `(l1 sin θ1, −l1 cos θ1)` and `(l1 sin θ1 + l2 sin θ2, −l1 cos θ1 − l2 cos θ2)` give
//!
//! ```text
//! T = ½ (m1 + m2) l1² θ̇1² + ½ m2 l2² θ̇2² + m2 l1 l2 cos(θ1 − θ2) θ̇1 θ̇2
//! V = −(m1 + m2) g l1 cos θ1 − m2 g l2 cos θ2
//! ```
//!
//! and, about θ = θ̇ = 0 (cos → 1 in M; cos θ ≈ 1 − θ²/2 in V):
//!
//! ```text
//! M = [[(m1 + m2) l1², m2 l1 l2], [m2 l1 l2, m2 l2²]],   K = diag((m1 + m2) g l1, m2 g l2)
//! ```
//!
//! with no damping and no gyroscopic terms.

use nalgebra::SMatrix;

use super::params::DoublePendulumParams;

/// A 2 × 2 matrix of the double-pendulum model.
pub type Mat2 = SMatrix<f64, 2, 2>;

/// Names of the generalized coordinates, in matrix order.
pub const COORDINATES: [&str; 2] = ["theta1", "theta2"];

/// Mass matrix `[[(m1 + m2) l1², m2 l1 l2], [m2 l1 l2, m2 l2²]]`.
pub fn mass(p: &DoublePendulumParams) -> Mat2 {
    let c = p.m2 * p.l1 * p.l2;
    Mat2::new((p.m1 + p.m2) * p.l1 * p.l1, c, c, p.m2 * p.l2 * p.l2)
}

/// Damping matrix: zero.
pub fn damping(_p: &DoublePendulumParams) -> Mat2 {
    Mat2::zeros()
}

/// Gyroscopic matrix: zero.
pub fn gyroscopic(_p: &DoublePendulumParams) -> Mat2 {
    Mat2::zeros()
}

/// Stiffness matrix `diag((m1 + m2) g l1, m2 g l2)`.
pub fn stiffness(p: &DoublePendulumParams) -> Mat2 {
    Mat2::new((p.m1 + p.m2) * p.g * p.l1, 0.0, 0.0, p.m2 * p.g * p.l2)
}

/// Squared natural frequencies `[ω1², ω2²]` (ascending, rad²/s²), the roots of
/// `det(K − ω² M) = 0`.
///
/// Expanding the determinant and dividing by `m2 l1 l2`:
/// `m1 l1 l2 ω⁴ − (m1 + m2) g (l1 + l2) ω² + (m1 + m2) g² = 0`, so
/// `ω² = g (m1 + m2) / (2 m1 l1 l2) · [(l1 + l2) ∓ √((l1 + l2)² − 4 m1 l1 l2 / (m1 + m2))]`.
/// The discriminant is at least `(l1 − l2)² ≥ 0`, so both roots are real and positive. The
/// larger root is computed directly and the smaller from the product of the roots
/// `ω1² ω2² = (m1 + m2) g² / (m1 l1 l2)`, avoiding cancellation.
pub fn natural_frequencies_squared(p: &DoublePendulumParams) -> [f64; 2] {
    let mt = p.m1 + p.m2;
    let a = p.m1 * p.l1 * p.l2;
    let b = mt * p.g * (p.l1 + p.l2);
    let c = mt * p.g * p.g;
    let disc = (b * b - 4.0 * a * c).max(0.0);
    let high = (b + disc.sqrt()) / (2.0 * a);
    let low = c / (a * high);
    [low, high]
}

/// Natural frequencies `[ω1, ω2]` (ascending, rad/s).
pub fn natural_frequencies(p: &DoublePendulumParams) -> [f64; 2] {
    natural_frequencies_squared(p).map(f64::sqrt)
}

/// The equal-masses, equal-lengths special case `ω² = (g/l)(2 ∓ √2)`, ascending.
pub fn equal_case_frequencies_squared(g: f64, l: f64) -> [f64; 2] {
    let s = std::f64::consts::SQRT_2;
    [g / l * (2.0 - s), g / l * (2.0 + s)]
}
