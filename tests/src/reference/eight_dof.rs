//! The book's Eq. 2.18 typed by hand: the 8-DOF rotor's M, C_b, G and K as numbers.
//!
//! Typed from the matrix layout in `shared/docs/eight-dof-model.md` ("The result all three must
//! give"), not computed from energies. Coordinate order is [`COORDINATES`]:
//! `[x1, y1, x2, y2, θx, θy, x3, y3]`. The equation of motion is
//! `M q̈ + (C_b + Ω G) q̇ + K q = R(t)`.

use nalgebra::SMatrix;

use super::params::{CXX, CXY, CYX, CYY, EightDofParams, KXX, KXY, KYX, KYY};

/// An 8 × 8 matrix of the 8-DOF model.
pub type Mat8 = SMatrix<f64, 8, 8>;

/// Names of the generalized coordinates, in matrix order.
pub const COORDINATES: [&str; 8] = ["x1", "y1", "x2", "y2", "theta_x", "theta_y", "x3", "y3"];

/// Index of x1 (station 1, bearing 1).
pub const X1: usize = 0;
/// Index of y1 (station 1, bearing 1).
pub const Y1: usize = 1;
/// Index of x2 (disk).
pub const X2: usize = 2;
/// Index of y2 (disk).
pub const Y2: usize = 3;
/// Index of θx (disk rotation about x).
pub const THETA_X: usize = 4;
/// Index of θy (disk rotation about y).
pub const THETA_Y: usize = 5;
/// Index of x3 (station 3, bearing 2).
pub const X3: usize = 6;
/// Index of y3 (station 3, bearing 2).
pub const Y3: usize = 7;

/// Mass matrix `M = diag(m1, m1, m2, m2, IT, IT, m3, m3)`.
pub fn mass(p: &EightDofParams) -> Mat8 {
    Mat8::from_diagonal(&nalgebra::SVector::<f64, 8>::from([
        p.m1, p.m1, p.m2, p.m2, p.it, p.it, p.m3, p.m3,
    ]))
}

/// Bearing damping `C_b`: bearing 1's `[[cxx, cxy], [cyx, cyy]]` on (x1, y1), bearing 2's on
/// (x3, y3), zero elsewhere.
pub fn damping(p: &EightDofParams) -> Mat8 {
    let (b1, b2) = (&p.bearing1, &p.bearing2);
    #[rustfmt::skip]
    let c = Mat8::from_row_slice(&[
        b1[CXX], b1[CXY], 0.0, 0.0, 0.0, 0.0, 0.0,     0.0,
        b1[CYX], b1[CYY], 0.0, 0.0, 0.0, 0.0, 0.0,     0.0,
        0.0,     0.0,     0.0, 0.0, 0.0, 0.0, 0.0,     0.0,
        0.0,     0.0,     0.0, 0.0, 0.0, 0.0, 0.0,     0.0,
        0.0,     0.0,     0.0, 0.0, 0.0, 0.0, 0.0,     0.0,
        0.0,     0.0,     0.0, 0.0, 0.0, 0.0, 0.0,     0.0,
        0.0,     0.0,     0.0, 0.0, 0.0, 0.0, b2[CXX], b2[CXY],
        0.0,     0.0,     0.0, 0.0, 0.0, 0.0, b2[CYX], b2[CYY],
    ]);
    c
}

/// Gyroscopic matrix `G` (per unit spin speed): `G[θx, θy] = +IP`, `G[θy, θx] = −IP`, zero
/// elsewhere. Skew-symmetric.
pub fn gyroscopic(p: &EightDofParams) -> Mat8 {
    let ip = p.ip;
    #[rustfmt::skip]
    let g = Mat8::from_row_slice(&[
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, ip,  0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, -ip, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ]);
    g
}

/// Total velocity coefficient `C_b + Ω G` at spin speed `omega` (rad/s).
pub fn damping_at(p: &EightDofParams, omega: f64) -> Mat8 {
    damping(p) + gyroscopic(p) * omega
}

/// Stiffness matrix `K = (3EI/L³) × [...]` in the layout of Eq. 2.18, with the bearing
/// stiffnesses entering as `k̄ᵢⱼ⁽ⁿ⁾ = kᵢⱼ⁽ⁿ⁾ L³/(3EI)`. Not symmetric when `kxy ≠ kyx`.
pub fn stiffness(p: &EightDofParams) -> Mat8 {
    let l = p.l;
    let factor = 3.0 * p.ei / l.powi(3);
    let kbar = |k: f64| k * l.powi(3) / (3.0 * p.ei);
    let (b1, b2) = (&p.bearing1, &p.bearing2);
    let l2 = l * l;
    #[rustfmt::skip]
    let k = Mat8::from_row_slice(&[
        1.0 + kbar(b1[KXX]), kbar(b1[KXY]),        -1.0,  0.0,  0.0,       l,         0.0,                 0.0,
        kbar(b1[KYX]),       1.0 + kbar(b1[KYY]),   0.0, -1.0, -l,         0.0,       0.0,                 0.0,
        -1.0,                0.0,                   2.0,  0.0,  0.0,       0.0,      -1.0,                 0.0,
        0.0,                -1.0,                   0.0,  2.0,  0.0,       0.0,       0.0,                -1.0,
        0.0,                -l,                     0.0,  0.0,  2.0 * l2,  0.0,       0.0,                 l,
        l,                   0.0,                   0.0,  0.0,  0.0,       2.0 * l2, -l,                   0.0,
        0.0,                 0.0,                  -1.0,  0.0,  0.0,      -l,         1.0 + kbar(b2[KXX]), kbar(b2[KXY]),
        0.0,                 0.0,                   0.0, -1.0,  l,         0.0,       kbar(b2[KYX]),       1.0 + kbar(b2[KYY]),
    ]);
    k * factor
}
