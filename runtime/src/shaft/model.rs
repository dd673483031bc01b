//! The element as a derived model: coordinates, Nelson's shape functions and the energies.
//!
//! Everything below the declaration is the engine's: `#[derive(Model)]` substitutes the
//! interpolated fields into T and V, differentiates and integrates them along the element
//! (ξ = z/L), applies the Lagrange equations and extracts M, G and K, keeping the factors
//! 1/(1+Φ) as exact reciprocal atoms. The shear stiffness κGA is written through Φ
//! (κGA = 12EI/(ΦL²)); the shear strain of Nelson's functions is proportional to Φ, so the
//! 1/Φ cancels exactly and Φ = 0 (Euler–Bernoulli) is a regular value of the matrices.

use crate::Model;

/// The rotating Timoshenko beam element (Nelson 1980), as the engine derives it.
///
/// Coordinates `x0, y0, theta_x0, theta_y0, x1, y1, theta_x1, theta_y1` (θx = −dy/dz,
/// θy = dx/dz); the fields over the element are
/// `x = N1 x0 + N2 θy0 + N3 x1 + N4 θy1`, `θy = R1 x0 + R2 θy0 + R3 x1 + R4 θy1`, and the
/// y–z plane with (x, θy) → (y, −θx). Energies:
/// - T = ½∫ [ρA(ẋ² + ẏ²) + ρI(θ̇x² + θ̇y²)] dz + ½∫ ρIp (Ω − θ̇y θx)² dz, the spin term of the
///   polar inertia per unit length ρIp = 2ρI (the disk's sign: G[θx, θy] > 0);
/// - V = ½∫ [EI(θx′² + θy′²) + κGA((x′ − θy)² + (y′ + θx)²)] dz, κGA = 12EI/(ΦL²).
///
/// The parameters are per element: `l` = L, `rho_a` = ρA, `rho_i` = ρI (0 drops the rotary
/// inertia), `rho_ip` = 2ρI (0 drops the gyroscopic matrix), `ei` = EI, `phi` = Φ
/// (0: Euler–Bernoulli).
#[derive(Model, Debug, Clone, Copy, PartialEq)]
#[rotorgen(coordinates = [x0, y0, theta_x0, theta_y0, x1, y1, theta_x1, theta_y1])]
#[rotorgen(spin = omega, variables = [z])]
#[rotorgen(define(xi = z / l))]
#[rotorgen(
    define(n1 = (1 - 3 * xi.powi(2) + 2 * xi.powi(3) + phi * (1 - xi)) / (1 + phi)),
    define(n2 = l * (xi - 2 * xi.powi(2) + xi.powi(3) + phi / 2 * (xi - xi.powi(2))) / (1 + phi)),
    define(n3 = (3 * xi.powi(2) - 2 * xi.powi(3) + phi * xi) / (1 + phi)),
    define(n4 = l * (-xi.powi(2) + xi.powi(3) + phi / 2 * (xi.powi(2) - xi)) / (1 + phi)),
    define(r1 = 6 * (xi.powi(2) - xi) / ((1 + phi) * l)),
    define(r2 = (1 - 4 * xi + 3 * xi.powi(2) + phi * (1 - xi)) / (1 + phi)),
    define(r3 = 6 * (xi - xi.powi(2)) / ((1 + phi) * l)),
    define(r4 = (3 * xi.powi(2) - 2 * xi + phi * xi) / (1 + phi))
)]
#[rotorgen(
    define(x = n1 * x0 + n2 * theta_y0 + n3 * x1 + n4 * theta_y1),
    define(y = n1 * y0 - n2 * theta_x0 + n3 * y1 - n4 * theta_x1),
    define(theta_y = r1 * x0 + r2 * theta_y0 + r3 * x1 + r4 * theta_y1),
    define(theta_x = -(r1 * y0 - r2 * theta_x0 + r3 * y1 - r4 * theta_x1)),
    define(vx = n1 * dot(x0) + n2 * dot(theta_y0) + n3 * dot(x1) + n4 * dot(theta_y1)),
    define(vy = n1 * dot(y0) - n2 * dot(theta_x0) + n3 * dot(y1) - n4 * dot(theta_x1)),
    define(wy = r1 * dot(x0) + r2 * dot(theta_y0) + r3 * dot(x1) + r4 * dot(theta_y1)),
    define(wx = -(r1 * dot(y0) - r2 * dot(theta_x0) + r3 * dot(y1) - r4 * dot(theta_x1)))
)]
#[rotorgen(kinetic = integrate(
    0.5 * (rho_a * (vx.powi(2) + vy.powi(2)) + rho_i * (wx.powi(2) + wy.powi(2))),
    z, 0, l
))]
#[rotorgen(kinetic = integrate(0.5 * rho_ip * (omega - wy * theta_x).powi(2), z, 0, l))]
#[rotorgen(potential = integrate(
    0.5 * ei * (diff(theta_x, z).powi(2) + diff(theta_y, z).powi(2))
        + 0.5 * 12 * ei / (phi * l.powi(2))
            * ((diff(x, z) - theta_y).powi(2) + (diff(y, z) + theta_x).powi(2)),
    z, 0, l
))]
pub struct ShaftElementModel {
    /// Length L (m).
    pub l: f64,
    /// Mass per unit length ρA (kg/m).
    pub rho_a: f64,
    /// Diametral rotary inertia per unit length ρI (kg·m); 0 drops the rotary inertia.
    pub rho_i: f64,
    /// Polar inertia per unit length 2ρI (kg·m); 0 drops the gyroscopic matrix.
    pub rho_ip: f64,
    /// Bending stiffness EI (N·m²).
    pub ei: f64,
    /// Shear parameter Φ = 12EI/(κGAL²); 0 for Euler–Bernoulli.
    pub phi: f64,
}
