//! A 4-DOF rigid rotor declared on the lean core of `rotorgen`
//! (`default-features = false`): the derive macro, the model traits, `Bearing` and the state
//! matrix, on nalgebra only. `.ci/run` checks that `cargo tree -p rotorgen-lean-test` lists
//! none of the analysis, plot or file crates.

use rotorgen::{Bearing, Model};

/// A rigid rotor (mass `m`, transverse inertia `it`, polar inertia `ip`) on two isotropic
/// springs at `z = +a` (stiffness `ka`) and `z = −b` (stiffness `kb`) from its centre of mass.
/// Coordinates `[x, y, theta_x, theta_y]` of the centre of mass, θx = −dy/dz, θy = dx/dz, so
/// the spring at `z` sees `(x + z θy, y − z θx)`.
#[derive(Debug, Clone, Copy, PartialEq, Model)]
#[rotorgen(coordinates = [x, y, theta_x, theta_y], spin = omega)]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2))
    + 0.5 * it * (dot(theta_x).powi(2) + dot(theta_y).powi(2)))]
#[rotorgen(potential = 0.5 * ka * ((x + a * theta_y).powi(2) + (y - a * theta_x).powi(2))
    + 0.5 * kb * ((x - b * theta_y).powi(2) + (y + b * theta_x).powi(2)))]
#[rotorgen(force(x) = -c * dot(x), force(y) = -c * dot(y))]
#[rotorgen(gyroscopic(theta_x, theta_y, ip))]
pub struct RigidRotor {
    /// Mass (kg).
    pub m: f64,
    /// Transverse moment of inertia about the centre of mass (kg m²).
    pub it: f64,
    /// Polar moment of inertia (kg m²).
    pub ip: f64,
    /// Stiffness of the spring at `z = +a` (N/m).
    pub ka: f64,
    /// Stiffness of the spring at `z = −b` (N/m).
    pub kb: f64,
    /// Distance of the first spring from the centre of mass (m).
    pub a: f64,
    /// Distance of the second spring from the centre of mass (m).
    pub b: f64,
    /// Translational damping (N s/m).
    pub c: f64,
}

/// A point mass on a [`Bearing`]: the generated code's bearing path on the lean core.
#[derive(Debug, Clone, Copy, PartialEq, Model)]
#[rotorgen(coordinates = [x, y])]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
#[rotorgen(bearing(x, y, support))]
pub struct MassOnBearing {
    /// Mass (kg).
    pub m: f64,
    /// The support.
    pub support: Bearing,
}
