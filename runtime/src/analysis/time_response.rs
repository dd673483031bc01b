//! Time response of `M q̈ + (C_b + ΩG) q̇ + K q = Re(F e^{iΩt})` by exact discretization.
//!
//! The state `[q; q̇]` is augmented with the forcing's oscillator `[cos Ωt; sin Ωt]`, whose
//! dynamics are linear too. The augmented system `ż = Ã z` is then advanced by
//! `z_{k+1} = e^{Ã h} z_k` with one matrix exponential (nalgebra's scaling-and-squaring Padé
//! approximation), which is exact for this linear time-invariant system up to rounding:
//! no step-size error, for any step `h`.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::error::{AnalysisError, finite};
use super::linsolve::ComplexSolver;
use super::modal::{checked_speed, state_matrix_of};
use super::unbalance::{Forcing, force_vector, solve_at};
use crate::state_space::DynMatrices;

/// Options of [`time_response`].
///
/// JSON fields: `speed_rad_s`, `time_step`, `steps`, `initial_displacement`,
/// `initial_velocity` (null for zero).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct TimeResponseOptions {
    /// Spin speed Ω (rad/s), constant.
    pub speed_rad_s: f64,
    /// Output (and integration) step h (s), > 0.
    pub time_step: f64,
    /// Number of steps; the result has `steps + 1` samples including t = 0.
    pub steps: usize,
    /// q(0); zero when `None`.
    pub initial_displacement: Option<Vec<f64>>,
    /// q̇(0); zero when `None`.
    pub initial_velocity: Option<Vec<f64>>,
}

/// A time history. JSON fields: `dof_names`, `speed_rad_s`, `times` (s), `displacements` and
/// `velocities` (`[dof][sample]`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeResponse {
    /// Coordinate names.
    pub dof_names: Vec<String>,
    /// Spin speed (rad/s).
    pub speed_rad_s: f64,
    /// Sample times (s).
    pub times: Vec<f64>,
    /// q per coordinate, per sample.
    pub displacements: Vec<Vec<f64>>,
    /// q̇ per coordinate, per sample.
    pub velocities: Vec<Vec<f64>>,
}

/// The initial conditions `(q(0), q̇(0))` that put the rotor on its steady-state response to
/// `forcing` at `spin`: `q = Re(Q)`, `q̇ = Re(iΩQ)`.
pub fn steady_state_initial_conditions<M: DynMatrices + ?Sized>(
    model: &M,
    forcing: &Forcing,
    spin: f64,
) -> Result<(Vec<f64>, Vec<f64>), AnalysisError> {
    let spin = checked_speed(model, spin)?;
    let names = model.dof_names();
    let resolved = forcing.resolve(&names)?;
    let mats = model.matrices_at(spin)?;
    let f = force_vector(&resolved, names.len(), spin);
    let q = solve_at(&mats, &f, spin, &mut ComplexSolver::new(names.len()))?;
    Ok((
        q.iter().map(|c| c.re).collect(),
        q.iter().map(|c| -spin * c.im).collect(),
    ))
}

/// Integrates the equations of motion at constant speed from the given initial conditions,
/// forced by `forcing` (or free when `None`).
///
/// ```
/// use rotorgen::analysis::{jeffcott_example, time_response, TimeResponseOptions};
/// // Free vibration of an undamped Jeffcott rotor: x(t) = cos(10 t).
/// let model = jeffcott_example(1.0, 100.0, 0.0);
/// let opts = TimeResponseOptions {
///     speed_rad_s: 0.0, time_step: 0.01, steps: 100,
///     initial_displacement: Some(vec![1.0, 0.0]), initial_velocity: None,
/// };
/// let r = time_response(&model, None, &opts)?;
/// assert!((r.displacements[0][100] - (10.0f64 * 1.0).cos()).abs() < 1e-10);
/// # Ok::<(), rotorgen::analysis::AnalysisError>(())
/// ```
pub fn time_response<M: DynMatrices + ?Sized>(
    model: &M,
    forcing: Option<&Forcing>,
    options: &TimeResponseOptions,
) -> Result<TimeResponse, AnalysisError> {
    let spin = checked_speed(model, options.speed_rad_s)?;
    let h = finite("time step", options.time_step)?;
    if h <= 0.0 {
        return Err(AnalysisError::InvalidInput(format!(
            "time step must be positive, got {h}"
        )));
    }
    let names = model.dof_names();
    let n = names.len();
    let initial = |v: &Option<Vec<f64>>, what: &str| -> Result<Vec<f64>, AnalysisError> {
        match v {
            None => Ok(vec![0.0; n]),
            Some(v) if v.len() != n => Err(AnalysisError::InvalidInput(format!(
                "{what} has {} entries for {n} coordinates",
                v.len()
            ))),
            Some(v) => {
                for &x in v {
                    finite(what, x)?;
                }
                Ok(v.clone())
            }
        }
    };
    let q0 = initial(&options.initial_displacement, "initial displacement")?;
    let v0 = initial(&options.initial_velocity, "initial velocity")?;
    let mats = model.matrices_at(spin)?;
    let a = state_matrix_of(&mats, spin)?;
    // Augmented matrix on [q; q̇; cos Ωt; sin Ωt].
    let size = 2 * n + 2;
    let mut at = DMatrix::<f64>::zeros(size, size);
    at.view_mut((0, 0), (2 * n, 2 * n)).copy_from(&a);
    at[(2 * n, 2 * n + 1)] = -spin;
    at[(2 * n + 1, 2 * n)] = spin;
    if let Some(forcing) = forcing {
        let f = force_vector(&forcing.resolve(&names)?, n, spin);
        // R(t) = Re(F) cos Ωt − Im(F) sin Ωt; the state equation needs M⁻¹R.
        let mut rhs = DMatrix::<f64>::zeros(n, 2);
        for i in 0..n {
            rhs[(i, 0)] = f[i].re;
            rhs[(i, 1)] = -f[i].im;
        }
        let lu = mats.mass.clone().lu();
        let sol = lu.solve(&rhs).ok_or(crate::ModelError::SingularMass)?;
        at.view_mut((n, 2 * n), (n, 2)).copy_from(&sol);
    }
    let phi = (at * h).exp();
    if phi.iter().any(|v| !v.is_finite()) {
        return Err(AnalysisError::InvalidInput(
            "the matrix exponential overflowed: time step too large for this (unstable) system"
                .into(),
        ));
    }
    let mut z = DVector::<f64>::zeros(size);
    for i in 0..n {
        z[i] = q0[i];
        z[n + i] = v0[i];
    }
    z[2 * n] = 1.0;
    let samples = options.steps + 1;
    let mut displacements = vec![Vec::with_capacity(samples); n];
    let mut velocities = vec![Vec::with_capacity(samples); n];
    let mut next = DVector::<f64>::zeros(size);
    for k in 0..samples {
        for i in 0..n {
            displacements[i].push(z[i]);
            velocities[i].push(z[n + i]);
        }
        if k + 1 < samples {
            phi.mul_to(&z, &mut next);
            std::mem::swap(&mut z, &mut next);
        }
    }
    Ok(TimeResponse {
        dof_names: names,
        speed_rad_s: spin,
        times: (0..samples).map(|k| k as f64 * h).collect(),
        displacements,
        velocities,
    })
}
