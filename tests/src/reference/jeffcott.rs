//! The Jeffcott rotor typed by hand, and its eigenvalues in closed form.
//!
//! Coordinates `[x, y]`; `M = m I`, `C = c I`, `K = k I`, no gyroscopic coupling (a point
//! mass has no polar inertia).

use nalgebra::{Complex, SMatrix};

use super::params::JeffcottParams;

/// A 2 × 2 matrix of the Jeffcott model.
pub type Mat2 = SMatrix<f64, 2, 2>;

/// Names of the generalized coordinates, in matrix order.
pub const COORDINATES: [&str; 2] = ["x", "y"];

/// Mass matrix `m I`.
pub fn mass(p: &JeffcottParams) -> Mat2 {
    Mat2::identity() * p.m
}

/// Damping matrix `c I`.
pub fn damping(p: &JeffcottParams) -> Mat2 {
    Mat2::identity() * p.c
}

/// Gyroscopic matrix: zero.
pub fn gyroscopic(_p: &JeffcottParams) -> Mat2 {
    Mat2::zeros()
}

/// Stiffness matrix `k I`.
pub fn stiffness(p: &JeffcottParams) -> Mat2 {
    Mat2::identity() * p.k
}

/// The two distinct eigenvalues of the state matrix `[[0, I], [−M⁻¹K, −M⁻¹C]]`; each is a
/// double eigenvalue of the 4 × 4 state matrix (one for x, one for y).
///
/// They are the roots of `m λ² + c λ + k = 0`. Underdamped (`c < 2√(km)`):
/// `λ = −c/2m ± i √(k/m − (c/2m)²)`, returned as `[σ + iω_d, σ − iω_d]`. Otherwise both are
/// real, returned as `[λ_fast, λ_slow]` with `λ_fast = −c/2m − √((c/2m)² − k/m)` and
/// `λ_slow = (k/m)/λ_fast` (product of the roots), which avoids the cancellation of the
/// textbook `+` root.
pub fn eigenvalues(p: &JeffcottParams) -> [Complex<f64>; 2] {
    let sigma = -p.c / (2.0 * p.m);
    let w2 = p.k / p.m;
    let disc = w2 - sigma * sigma;
    if disc > 0.0 {
        let wd = disc.sqrt();
        [Complex::new(sigma, wd), Complex::new(sigma, -wd)]
    } else {
        let fast = sigma - (-disc).sqrt();
        [Complex::new(fast, 0.0), Complex::new(w2 / fast, 0.0)]
    }
}

/// Undamped natural frequency `√(k/m)`, rad/s.
pub fn natural_frequency(p: &JeffcottParams) -> f64 {
    (p.k / p.m).sqrt()
}

/// Damping ratio `ζ = c / (2 √(k m))`.
pub fn damping_ratio(p: &JeffcottParams) -> f64 {
    p.c / (2.0 * (p.k * p.m).sqrt())
}
