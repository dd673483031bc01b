//! Time response of `M q̈ + (C_b + ΩG) q̇ + K q = Re(F e^{iΩt})` by exact discretization.
//!
//! The state `[q; q̇]` is augmented with the forcing's oscillator `[cos Ωt; sin Ωt]`, whose
//! dynamics are linear too. The augmented system `ż = Ã z` is then advanced by
//! `z_{k+1} = e^{Ã h} z_k` with one matrix exponential (nalgebra's scaling-and-squaring Padé
//! approximation), which is exact for this linear time-invariant system up to rounding:
//! no step-size error, for any step `h`. A model with massless coordinates advances its reduced
//! state (see [`crate::massless`]) and reports every coordinate.

use nalgebra::DMatrix;
use serde::Serialize;

use super::error::{AnalysisError, finite};
use super::linsolve::ComplexSolver;
use super::modal::{State, checked_speed, named, state_of};
use super::unbalance::{Forcing, force_vector, solve_at};
use crate::ModelError;
use crate::massless::StateForm;
use crate::state_space::{DynMatrices, SystemMatrices};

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
/// With massless coordinates (see [`crate::massless`]) the state is `[q_r; q̇_a]`: a
/// condensed coordinate follows from the others (its given q(0) and q̇(0) are not used), a
/// damped massless one takes its q(0) but not its q̇(0), which its first-order equation fixes.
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
    let force = match forcing {
        Some(forcing) => {
            let f = force_vector(&forcing.resolve(&names)?, n, spin);
            // R(t) = Re(F) cos Ωt − Im(F) sin Ωt.
            Some(DMatrix::from_fn(n, 2, |i, j| {
                if j == 0 { f[i].re } else { -f[i].im }
            }))
        }
        None => None,
    };
    let system = match state_of(&mats, spin).map_err(|e| named(e, model))? {
        State::Regular(a) => regular_system(&mats, a, force.as_ref(), spin)?,
        State::Massless(form) => massless_system(&form, force.as_ref(), spin),
    };
    let samples = options.steps + 1;
    let (displacements, velocities) = system.run(h, &q0, &v0, samples)?;
    Ok(TimeResponse {
        dof_names: names,
        speed_rad_s: spin,
        times: (0..samples).map(|k| k as f64 * h).collect(),
        displacements,
        velocities,
    })
}

/// The augmented system `ż = Ã z` on `z = [state; cos Ωt; sin Ωt]`, and how q, q̇ and z(0)
/// relate to it.
struct Augmented {
    /// Ã.
    matrix: DMatrix<f64>,
    /// q = D z (all n coordinates).
    displacement: DMatrix<f64>,
    /// q̇ = V z.
    velocity: DMatrix<f64>,
    /// z(0) from q(0), q̇(0): state entry k is entry `sources[k]` of `[q(0); q̇(0)]`; then
    /// `[cos 0; sin 0] = [1; 0]`.
    sources: Vec<usize>,
}

/// Values per coordinate, per sample.
type Histories = Vec<Vec<f64>>;

impl Augmented {
    /// q and q̇ (`[dof][sample]`) at `samples` steps of `h` from q(0) = `q0`, q̇(0) = `v0`.
    fn run(
        &self,
        h: f64,
        q0: &[f64],
        v0: &[f64],
        samples: usize,
    ) -> Result<(Histories, Histories), AnalysisError> {
        let phi = (&self.matrix * h).exp();
        if phi.iter().any(|v| !v.is_finite()) {
            return Err(AnalysisError::InvalidInput(
                "the matrix exponential overflowed: time step too large for this (unstable) system"
                    .into(),
            ));
        }
        let n = q0.len();
        // The states z_k = Φ^k z_0 as the columns of one matrix (the steps are sequential),
        // then q and q̇ of every sample in one matrix product each.
        let mut states = DMatrix::<f64>::zeros(self.sources.len() + 2, samples.max(1));
        {
            let mut z0 = states.column_mut(0);
            for (zk, &src) in z0.iter_mut().zip(&self.sources) {
                *zk = if src < n { q0[src] } else { v0[src - n] };
            }
            z0[self.sources.len()] = 1.0;
        }
        // Φ z by faer's matrix–vector kernel (about half the time of nalgebra's here).
        let phi = faer::MatRef::from_column_major_slice(phi.as_slice(), phi.nrows(), phi.ncols());
        let (rows, cols) = states.shape();
        let mut z = faer::MatMut::from_column_major_slice_mut(states.as_mut_slice(), rows, cols);
        for k in 1..samples {
            let (done, rest) = z.as_mut().split_at_col_mut(k);
            faer::linalg::matmul::matmul(
                rest.col_mut(0),
                faer::Accum::Replace,
                phi,
                done.as_ref().col(k - 1),
                1.0,
                faer::Par::Seq,
            );
        }
        let states = states.columns(0, samples);
        let rows = |m: DMatrix<f64>| -> Histories {
            m.row_iter().map(|r| r.iter().copied().collect()).collect()
        };
        Ok((
            rows(&self.displacement * states),
            rows(&self.velocity * states),
        ))
    }
}

/// Ã of the state matrix `a` (dimension `dim`) with the forcing's input `b` (`dim × 2`) and the
/// oscillator `[cos Ωt; sin Ωt]` (spin taken from `omega`).
fn augment(a: &DMatrix<f64>, b: Option<DMatrix<f64>>, omega: f64) -> DMatrix<f64> {
    let dim = a.nrows();
    let mut at = DMatrix::<f64>::zeros(dim + 2, dim + 2);
    at.view_mut((0, 0), (dim, dim)).copy_from(a);
    at[(dim, dim + 1)] = -omega;
    at[(dim + 1, dim)] = omega;
    if let Some(b) = b {
        at.view_mut((0, dim), (dim, 2)).copy_from(&b);
    }
    at
}

/// The state `[q; q̇]` of a model with a regular M; the forcing enters as M⁻¹R.
fn regular_system(
    mats: &SystemMatrices,
    a: DMatrix<f64>,
    force: Option<&DMatrix<f64>>,
    spin: f64,
) -> Result<Augmented, AnalysisError> {
    let n = mats.ndof();
    // The input: M⁻¹R in the velocity rows.
    let b = match force {
        Some(f) => {
            let minv_f = mats.mass.clone().lu().solve(f);
            let minv_f = minv_f.ok_or(ModelError::SingularMass)?;
            let mut b = DMatrix::zeros(2 * n, f.ncols());
            b.view_mut((n, 0), (n, f.ncols())).copy_from(&minv_f);
            Some(b)
        }
        None => None,
    };
    let pick = |offset: usize| DMatrix::from_fn(n, 2 * n + 2, |i, j| f64::from(j == offset + i));
    Ok(Augmented {
        matrix: augment(&a, b, spin),
        displacement: pick(0),
        velocity: pick(n),
        sources: (0..2 * n).collect(),
    })
}

/// The state `[q_r; q̇_a]` of a model with massless coordinates (see [`crate::massless`]):
/// condensed coordinates follow from the retained ones and the forces on them, and the
/// velocities from `q̇ = D ż = D Ã z`.
fn massless_system(form: &StateForm, force: Option<&DMatrix<f64>>, spin: f64) -> Augmented {
    let cond = &form.condensation;
    let (n, dim, nr) = (cond.ndof(), form.dim(), form.retained());
    let matrix = augment(&form.matrix, force.map(|f| form.input(f)), spin);
    let mut displacement = DMatrix::zeros(n, dim + 2);
    for (l, &i) in cond.retained.iter().enumerate() {
        displacement[(i, l)] = 1.0;
    }
    let static_part = force.map(|f| {
        let all: Vec<usize> = (0..f.ncols()).collect();
        let f_u = DMatrix::from_fn(cond.partition.condensed.len(), all.len(), |k, c| {
            f[(cond.partition.condensed[k], c)]
        });
        &cond.compliance * f_u
    });
    for (k, &i) in cond.partition.condensed.iter().enumerate() {
        for l in 0..nr {
            displacement[(i, l)] = cond.recovery[(k, l)];
        }
        if let Some(s) = &static_part {
            displacement[(i, dim)] = s[(k, 0)];
            displacement[(i, dim + 1)] = s[(k, 1)];
        }
    }
    let velocity = &displacement * &matrix;
    let velocities = cond.partition.massive.iter().map(|i| n + i);
    Augmented {
        matrix,
        displacement,
        velocity,
        sources: cond.retained.iter().copied().chain(velocities).collect(),
    }
}
