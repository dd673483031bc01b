//! Modal analysis at one speed: complex eigenvalues and eigenvectors of the state matrix.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

use super::eigen::{
    Band, BandedPencil, Continuation, EigenSolverPath, Eigenpairs, PartialRequest, PencilRef,
    SweepState, eigenpairs, eigenpairs_lifted, partial_eigenpairs,
};
use super::error::{AnalysisError, above, finite};
use super::rigid_body::{is_rigid_body, rigid_body_motions};
use super::speeds::rad_s_to_rpm;
use super::stations::Station;
use super::whirl::{Whirl, circular_basis, classify};
use super::window::{ModalOptions, WindowInfo};
use crate::error::ModelError;
use crate::massless::{StateForm, state_form};
use crate::state_space::{DynMatrices, SystemMatrices, check_finite};

/// One vibration mode (an eigenvalue with Im λ > 0 and its eigenvector).
///
/// JSON fields: `eigenvalue` (`[re, im]`, 1/s), `damped_natural_frequency_hz`,
/// `damped_natural_frequency_rad_s`, `undamped_natural_frequency_hz`,
/// `undamped_natural_frequency_rad_s`, `damping_ratio`, `log_dec`, `error_bound`, `stable`,
/// `whirl` (see [`Whirl`]), `shape` (array of `[re, im]`, one per coordinate).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// λ = σ + iω_d (1/s), ω_d > 0.
    pub eigenvalue: Complex64,
    /// ω_d/2π (Hz).
    pub damped_natural_frequency_hz: f64,
    /// ω_d (rad/s).
    pub damped_natural_frequency_rad_s: f64,
    /// |λ|/2π (Hz).
    pub undamped_natural_frequency_hz: f64,
    /// |λ| (rad/s).
    pub undamped_natural_frequency_rad_s: f64,
    /// ζ = −σ/|λ|.
    pub damping_ratio: f64,
    /// Logarithmic decrement δ = −2πσ/ω_d.
    pub log_dec: f64,
    /// First-order bound (1/s) of the rounding error of the computed eigenvalue:
    /// `2n ε ‖B‖ κ_B(λ)`, B the balanced state matrix the QR iterated on and κ_B the
    /// eigenvalue's condition number (left and right eigenvectors). At least 1e-10 |λ| for
    /// numerically repeated eigenvalues. Always given for σ > 0, where it decides the
    /// verdict; the small solver (state dimension ≤ 64) skips it for σ ≤ 0 (`None`, JSON
    /// `null`), stable whatever its error.
    pub error_bound: Option<f64>,
    /// σ ≤ 0 or σ ≤ `error_bound`: a real part within the mode's own accuracy of zero counts
    /// as zero (an undamped or purely gyroscopic mode is marginally stable, not unstable by
    /// rounding); a real part resolved above it is an instability, however small next to the
    /// model's other eigenvalues.
    pub stable: bool,
    /// Whirl at each station and overall.
    pub whirl: Whirl,
    /// The displacement part of the eigenvector, scaled so that its largest component is 1
    /// (real). Units are those of the coordinates (m, rad), relative.
    pub shape: Vec<Complex64>,
}

impl Mode {
    /// The state-space eigenvector `[shape; λ·shape]` on the state `[q; q̇]`.
    pub fn state_vector(&self) -> DVector<Complex64> {
        let n = self.shape.len();
        DVector::from_fn(2 * n, |i, _| {
            if i < n {
                self.shape[i]
            } else {
                self.eigenvalue * self.shape[i - n]
            }
        })
    }
}

/// The modes of a model at one speed.
///
/// JSON fields: `speed_rad_s`, `speed_rpm`, `modes` (ascending damped natural frequency, see
/// [`Mode`]), `real_eigenvalues` (1/s, overdamped roots, ascending),
/// `max_real_part` (1/s, over every eigenvalue), `marginal_tolerance` (1/s),
/// `stability_margin` (1/s), `stable`, `eigen_solver` (see [`EigenSolverPath`]),
/// `rigid_body_modes` (a count), `rigid_body_eigenvalues` (`[re, im]` each, 1/s).
///
/// Each eigenvalue's real part is judged against its own accuracy: a mode's against its
/// [`Mode::error_bound`] (a non-positive real part is stable in any case), a real eigenvalue's (no vector is computed for it) against
/// [`MARGINAL_TOLERANCE`] × the largest |λ|. So an undamped or purely gyroscopic model is
/// marginally stable, not unstable by the rounding of its eigenvalues, and a small but resolved
/// positive real part (a soft, cross-coupled station next to a stiff one) is an instability.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalAnalysis {
    /// Spin speed Ω (rad/s).
    pub speed_rad_s: f64,
    /// Spin speed (rpm).
    pub speed_rpm: f64,
    /// The oscillatory modes, in ascending damped natural frequency.
    pub modes: Vec<Mode>,
    /// Real eigenvalues (no oscillation), ascending.
    pub real_eigenvalues: Vec<f64>,
    /// The largest real part of any eigenvalue (1/s).
    pub max_real_part: f64,
    /// Model-wide summary: the tolerance (1/s) the eigenvalue with the largest real part is
    /// judged against (its mode's `error_bound`; for a real eigenvalue, or a mode without a
    /// bound, [`MARGINAL_TOLERANCE`] × the largest |λ|). The verdict itself is
    /// `stability_margin`'s.
    pub marginal_tolerance: f64,
    /// The largest `Re λ − tolerance of λ` over every eigenvalue (1/s; a mode's tolerance is
    /// its `error_bound`, 0 where it has none): positive when some eigenvalue's real part is
    /// resolved above zero.
    pub stability_margin: f64,
    /// True when no eigenvalue has a real part above its own tolerance
    /// (`stability_margin ≤ 0`).
    pub stable: bool,
    /// The eigen-solver back end that computed the modes.
    pub eigen_solver: EigenSolverPath,
    /// The number of rigid-body motions (free axial or torsional motion, an unsupported
    /// rotor): half the count of `rigid_body_eigenvalues`, rounded up.
    pub rigid_body_modes: usize,
    /// The eigenvalues (1/s) that are zero to within rounding (see [`super::rigid_body`]),
    /// conjugates included, ascending by real part. They are not in `modes` or
    /// `real_eigenvalues` and do not enter `max_real_part`, `stability_margin` or `stable`.
    pub rigid_body_eigenvalues: Vec<Complex64>,
    /// The frequency window of a partial analysis (`None`, JSON `null`: every mode). The
    /// modes, real eigenvalues and the verdict then cover the window's eigenvalues only.
    pub window: Option<WindowInfo>,
    /// What an analysis at a neighbouring speed continues from (partial solver only).
    #[serde(skip)]
    pub(crate) continuation: Continuation,
}

/// Relative size (to the largest |λ| at that speed) under which the real part of a real
/// eigenvalue counts as zero (rigid-body roots come out as small numbers of either sign).
pub const MARGINAL_TOLERANCE: f64 = 1e-9;

/// Modal analysis of `model` at spin speed `spin` (rad/s).
///
/// Builds the state matrix `A(Ω)` (one LU of M), computes all its eigenvalues and right
/// eigenvectors with faer, and reports every mode with Im λ > 0.
///
/// ```
/// use nalgebra::DMatrix;
/// use rotorgen::analysis::{modal_analysis, MatrixModel};
/// // Jeffcott rotor: m = 2 kg, k = 800 N/m, c = 4 N s/m in x and y.
/// let eye = DMatrix::<f64>::identity(2, 2);
/// let model = MatrixModel::new(
///     vec!["x".into(), "y".into()], &eye * 2.0, &eye * 4.0, DMatrix::zeros(2, 2), &eye * 800.0,
/// )?;
/// let modal = modal_analysis(&model, 0.0)?;
/// let wd = (800.0f64 / 2.0 - 1.0).sqrt(); // √(k/m − (c/2m)²)
/// assert!((modal.modes[0].damped_natural_frequency_rad_s - wd).abs() < 1e-9);
/// assert!((modal.modes[0].eigenvalue.re + 1.0).abs() < 1e-9); // −c/2m
/// # Ok::<(), rotorgen::analysis::AnalysisError>(())
/// ```
///
/// Large models (state dimension ≥ [`KRYLOV_MIN_STATE`](super::KRYLOV_MIN_STATE)) get the
/// modes of the default window only ([`ModalOptions`]; see [`modal_analysis_with`]).
pub fn modal_analysis<M: DynMatrices + ?Sized>(
    model: &M,
    spin: f64,
) -> Result<ModalAnalysis, AnalysisError> {
    modal_analysis_with(model, spin, &ModalOptions::default())
}

/// [`modal_analysis`] with a choice of solver and window: dense (every mode) or partial (the
/// modes of `options.window`, the top speed being `spin`).
pub fn modal_analysis_with<M: DynMatrices + ?Sized>(
    model: &M,
    spin: f64,
    options: &ModalOptions,
) -> Result<ModalAnalysis, AnalysisError> {
    ModalEvaluator::with_options(model, options, spin)?.at(spin)
}

/// `e` with massless coordinates named after `model`'s coordinates (see [`ModelError::named`]).
pub(crate) fn named<M: DynMatrices + ?Sized>(e: AnalysisError, model: &M) -> AnalysisError {
    match e {
        AnalysisError::Model(m) => AnalysisError::Model(m.named(&model.dof_names())),
        other => other,
    }
}

/// `D⁻¹ A D` with `D = diag(I, s I)` splitting the state after its first `split` entries
/// (displacements, then velocities) and `s = √max|A_vq|`: the same eigenvalues and the same
/// displacement part of the eigenvectors, with the two halves of even size (as the small
/// solver does for `[[0, I], [X, Y]]` itself), which the QR iteration needs for full accuracy
/// when K/M is large.
fn evened(a: &DMatrix<f64>, split: usize) -> DMatrix<f64> {
    let dim = a.nrows();
    let xmax = a.view((split, 0), (dim - split, split)).amax();
    if !(xmax > 0.0 && xmax.is_finite()) {
        return a.clone();
    }
    let s = xmax.sqrt();
    DMatrix::from_fn(dim, dim, |i, j| match (i < split, j < split) {
        (true, false) => a[(i, j)] * s,
        (false, true) => a[(i, j)] / s,
        _ => a[(i, j)],
    })
}

/// The first-order form of a model at one speed.
pub(crate) enum State {
    /// `[[0, I], [−M⁻¹K, −M⁻¹C]]` on `[q; q̇]` (M regular).
    Regular(DMatrix<f64>),
    /// Massless coordinates condensed or kept as first-order states (see [`crate::massless`]).
    Massless(Box<StateForm>),
}

/// The state matrix of `mats` at `spin`; only when M is singular, the massless coordinates are
/// looked for (a regular M pays nothing for them).
pub(crate) fn state_of(mats: &SystemMatrices, spin: f64) -> Result<State, AnalysisError> {
    match state_matrix_of(mats, spin) {
        Err(AnalysisError::Model(ModelError::SingularMass)) => {
            Ok(State::Massless(Box::new(state_form(mats, spin)?)))
        }
        other => other.map(State::Regular),
    }
}

/// Checks a speed (rad/s): finite and inside the model's speed limits
/// ([`DynMatrices::speed_limits`]); outside them the error names the coefficient table (a
/// station rotor's bearing) and its range.
pub fn checked_speed<M: DynMatrices + ?Sized>(model: &M, spin: f64) -> Result<f64, AnalysisError> {
    finite("speed", spin)?;
    match model.speed_limits() {
        Some((min, max)) if !(spin >= min && spin <= max) => {
            // A model that can say which table the speed misses (a station rotor's bearing)
            // names it.
            if let Err(e @ ModelError::SpeedOutsideNamedTable { .. }) = model.matrices_at(spin) {
                return Err(AnalysisError::Model(e));
            }
            Err(AnalysisError::SpeedOutsideTable {
                speed: spin,
                min,
                max,
            })
        }
        _ => Ok(spin),
    }
}

/// Modal analysis of given matrices at spin speed `spin` (rad/s), whirl at `stations`: every
/// mode, by the dense solver.
pub fn modal_from_matrices(
    mats: &SystemMatrices,
    spin: f64,
    stations: &[Station],
) -> Result<ModalAnalysis, AnalysisError> {
    let n = mats.ndof();
    let pencil = PencilRef {
        n,
        m: &mats.mass,
        c_b: &mats.damping,
        g: &mats.gyroscopic,
        spin,
        k: &mats.stiffness,
    };
    let pairs = match state_of(mats, spin)? {
        State::Regular(a) => eigenpairs(&a, &pencil, spin)?,
        State::Massless(form) => {
            let cond = &form.condensation;
            let lift = |q: &[Complex64]| cond.expand(q);
            let a = evened(&form.matrix, form.retained());
            eigenpairs_lifted(&a, &pencil, spin, Some((form.retained(), &lift)))?
        }
    };
    Ok(finish(pairs, n, spin, stations, None))
}

/// Modal analysis of given matrices by the partial solver: the eigenvalues of `request`'s
/// window, `band` the matrices' bandwidth (detected when `None`); `warm`: what a neighbouring
/// speed hands on (its eigenpairs, continued here), replaced by this speed's (see
/// [`partial_eigenpairs`]).
pub(crate) fn modal_partial(
    mats: &SystemMatrices,
    spin: f64,
    stations: &[Station],
    request: PartialRequest,
    band: Option<Band>,
    warm: &mut Option<Arc<SweepState>>,
) -> Result<ModalAnalysis, AnalysisError> {
    mats.check_shapes()?;
    // `band` is that of `mats` (detected here or once for a constant model): every entry
    // outside it is zero, so the band's entries decide finiteness; the dense check names the
    // entry.
    let band = band.unwrap_or_else(|| band_of(mats));
    let pencil = BandedPencil::new(mats, spin, band);
    if !pencil.all_finite() {
        mats.check_finite()?;
    }
    let mut partial = partial_eigenpairs(&pencil, spin, request, warm.as_deref())?;
    let next = Arc::new(std::mem::take(&mut partial.next));
    *warm = Some(Arc::clone(&next));
    let info = WindowInfo {
        radius_rad_s: partial.radius,
        max_frequency_hz: partial.radius / std::f64::consts::TAU,
        requested_radius_rad_s: request.radius,
        min_modes: request.min_modes,
        eigenvalues_counted: partial.counted,
        rigid_body_eigenvalues: partial.rigid_body,
        shift: partial.shift,
        krylov_runs: partial.krylov_runs,
    };
    let mut analysis = finish(partial.pairs, mats.ndof(), spin, stations, Some(info));
    // The partial solver's rigid-body roots (left out of its pairs) join any `finish` found:
    // one home for them, as on the dense path.
    analysis
        .rigid_body_eigenvalues
        .extend(partial.rigid_body_values);
    analysis
        .rigid_body_eigenvalues
        .sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    analysis.rigid_body_modes = rigid_body_motions(analysis.rigid_body_eigenvalues.len());
    analysis.continuation = Continuation(Some(next));
    Ok(analysis)
}

/// Whether banded solves pay off: the band (lower + upper) at most an eighth of n, plus 8.
fn narrow(band: Band, n: usize) -> bool {
    band.lower + band.upper <= n / 8 + 8
}

/// The bandwidth of a model's four matrices.
pub(crate) fn band_of(mats: &SystemMatrices) -> Band {
    Band::of(&[&mats.mass, &mats.damping, &mats.gyroscopic, &mats.stiffness])
}

/// The modal analysis of computed eigenpairs: whirl, normalized shapes, verdict.
fn finish(
    mut pairs: Eigenpairs,
    n: usize,
    spin: f64,
    stations: &[Station],
    window: Option<WindowInfo>,
) -> ModalAnalysis {
    circular_basis(&mut pairs.oscillatory, stations);
    let largest = pairs
        .real
        .iter()
        .map(|v| v.abs())
        .chain(pairs.oscillatory.iter().map(|(l, _)| l.norm()))
        .fold(0.0, f64::max);
    let rigid_body_eigenvalues = take_rigid_body(&mut pairs, largest);
    let real_tolerance = MARGINAL_TOLERANCE * largest;
    // (Re λ, the tolerance it is judged against, the summary's tolerance) of every eigenvalue.
    let judged = pairs
        .real
        .iter()
        .map(|&r| (r, real_tolerance, real_tolerance))
        .chain(
            pairs
                .oscillatory
                .iter()
                .zip(&pairs.error_bounds)
                .map(|((l, _), &b)| (l.re, b.unwrap_or(0.0), b.unwrap_or(real_tolerance))),
        );
    let empty = n == 0 || (pairs.real.is_empty() && pairs.oscillatory.is_empty());
    let (mut max_real_part, mut marginal_tolerance, mut stability_margin) = if empty {
        (0.0, 0.0, 0.0)
    } else {
        (f64::NEG_INFINITY, 0.0, f64::NEG_INFINITY)
    };
    for (re, tol, summary) in judged {
        if re > max_real_part {
            (max_real_part, marginal_tolerance) = (re, summary);
        }
        stability_margin = stability_margin.max(re - tol);
    }
    let mut real_eigenvalues = pairs.real;
    let mut modes = Vec::with_capacity(pairs.oscillatory.len());
    for ((lambda, mut shape), error_bound) in pairs.oscillatory.into_iter().zip(pairs.error_bounds)
    {
        // Normalize on the largest component.
        let (imax, _) = shape.iter().enumerate().fold((0, -1.0), |acc, (i, v)| {
            if v.norm_sqr() > acc.1 {
                (i, v.norm_sqr())
            } else {
                acc
            }
        });
        let pivot = shape[imax];
        if pivot.norm_sqr() > 0.0 {
            let inv = pivot.inv();
            for v in &mut shape {
                *v *= inv;
            }
            shape[imax] = Complex64::new(1.0, 0.0);
        }
        modes.push(mode_from(lambda, shape, stations, error_bound));
    }
    modes.sort_by(|a, b| {
        a.damped_natural_frequency_rad_s
            .total_cmp(&b.damped_natural_frequency_rad_s)
            .then(a.eigenvalue.re.total_cmp(&b.eigenvalue.re))
    });
    real_eigenvalues.sort_by(f64::total_cmp);
    ModalAnalysis {
        speed_rad_s: spin,
        speed_rpm: rad_s_to_rpm(spin),
        modes,
        real_eigenvalues,
        max_real_part,
        marginal_tolerance,
        stability_margin,
        stable: stability_margin <= 0.0,
        eigen_solver: pairs.solver,
        rigid_body_modes: rigid_body_motions(rigid_body_eigenvalues.len()),
        rigid_body_eigenvalues,
        window,
        continuation: Continuation::default(),
    }
}

/// Removes the rigid-body roots ([`is_rigid_body`], `largest` the largest |λ|) from `pairs`
/// and returns them (a complex root with its conjugate), ascending by real part.
fn take_rigid_body(pairs: &mut Eigenpairs, largest: f64) -> Vec<Complex64> {
    let mut rigid = Vec::new();
    pairs.real.retain(|&r| {
        let zero = is_rigid_body(Complex64::new(r, 0.0), None, largest);
        if zero {
            rigid.push(Complex64::new(r, 0.0));
        }
        !zero
    });
    let (mut kept, mut bounds) = (Vec::new(), Vec::new());
    for ((l, shape), b) in pairs
        .oscillatory
        .drain(..)
        .zip(pairs.error_bounds.drain(..))
    {
        if is_rigid_body(l, b, largest) {
            rigid.extend([l, l.conj()]);
        } else {
            kept.push((l, shape));
            bounds.push(b);
        }
    }
    (pairs.oscillatory, pairs.error_bounds) = (kept, bounds);
    rigid.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    rigid
}

fn mode_from(
    lambda: Complex64,
    shape: Vec<Complex64>,
    stations: &[Station],
    error_bound: Option<f64>,
) -> Mode {
    let sigma = lambda.re;
    let omega = lambda.im;
    let wn = lambda.norm();
    let tau = std::f64::consts::TAU;
    Mode {
        eigenvalue: lambda,
        damped_natural_frequency_hz: omega / tau,
        damped_natural_frequency_rad_s: omega,
        undamped_natural_frequency_hz: wn / tau,
        undamped_natural_frequency_rad_s: wn,
        damping_ratio: if wn > 0.0 { -sigma / wn } else { 0.0 },
        log_dec: -tau * sigma / omega,
        error_bound,
        stable: sigma <= error_bound.unwrap_or(0.0),
        whirl: classify(&shape, stations),
        shape,
    }
}

/// The state matrix `A(Ω)`; a diagonal M (the usual lumped case) is inverted entry by entry,
/// any other M goes through [`crate::state_matrix`] (one LU). Same checks either way.
pub(crate) fn state_matrix_of(
    mats: &SystemMatrices,
    spin: f64,
) -> Result<DMatrix<f64>, AnalysisError> {
    let n = mats.ndof();
    let m = &mats.mass;
    mats.check_shapes()?;
    let diagonal = m
        .as_slice()
        .chunks_exact(n.max(1))
        .enumerate()
        .all(|(j, col)| col.iter().enumerate().all(|(i, v)| i == j || *v == 0.0));
    if !diagonal {
        if n <= 32 {
            return Ok(mats.state_matrix(spin)?);
        }
        return state_matrix_faer(mats, spin);
    }
    for (name, x) in [
        ("M", m),
        ("C", &mats.damping),
        ("G", &mats.gyroscopic),
        ("K", &mats.stiffness),
    ] {
        check_finite(name, x)?;
    }
    let scale = (0..n).map(|i| m[(i, i)].abs()).fold(0.0, f64::max);
    if n > 0 && (0..n).any(|i| !above(m[(i, i)].abs(), scale * 1e-14)) {
        return Err(ModelError::SingularMass.into());
    }
    let inv: Vec<f64> = (0..n).map(|i| 1.0 / m[(i, i)]).collect();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    // Column by column (nalgebra is column-major): column j of the top half is e_{j−n} for
    // j ≥ n; the bottom half is −M⁻¹K, then −M⁻¹(C_b + ΩG).
    let (k, c, g) = (
        mats.stiffness.as_slice(),
        mats.damping.as_slice(),
        mats.gyroscopic.as_slice(),
    );
    for (j, col) in a.as_mut_slice().chunks_exact_mut(2 * n).enumerate() {
        let (top, bottom) = col.split_at_mut(n);
        if j < n {
            let kj = &k[j * n..(j + 1) * n];
            for ((out, &kv), &iv) in bottom.iter_mut().zip(kj).zip(&inv) {
                *out = -iv * kv;
            }
        } else {
            let jj = j - n;
            top[jj] = 1.0;
            let cj = &c[jj * n..(jj + 1) * n];
            let gj = &g[jj * n..(jj + 1) * n];
            for (((out, &cv), &gv), &iv) in bottom.iter_mut().zip(cj).zip(gj).zip(&inv) {
                *out = -iv * (cv + spin * gv);
            }
        }
    }
    Ok(a)
}

/// Repeated modal analyses of one model: stations looked up once, and the matrices fetched
/// once when they do not depend on the speed.
pub(crate) struct ModalEvaluator<'a, M: ?Sized> {
    model: &'a M,
    stations: Vec<Station>,
    constant: Option<SystemMatrices>,
    /// The partial solver's window and the constant matrices' bandwidth (detected once);
    /// `None`: dense.
    partial: Option<(PartialRequest, Option<Band>)>,
}

impl<'a, M: DynMatrices + ?Sized> ModalEvaluator<'a, M> {
    /// The evaluator of `options` for an analysis whose top speed is `top` (rad/s).
    pub(crate) fn with_options(
        model: &'a M,
        options: &ModalOptions,
        top: f64,
    ) -> Result<Self, AnalysisError> {
        let constant = if model.speed_dependent() {
            None
        } else {
            let probe = model.speed_limits().map_or(0.0, |(lo, _)| lo);
            Some(model.matrices_at(probe)?)
        };
        let ndof = || match &constant {
            Some(m) => m.ndof(),
            None => model.dof_names().len(),
        };
        let wants_partial = match options.method {
            super::window::EigenMethod::Dense => false,
            super::window::EigenMethod::Krylov => true,
            // Large and banded: a dense matrix file's band is the whole matrix, and banded
            // solves of it cost more than the dense eigen-solver.
            super::window::EigenMethod::Auto => {
                options.partial_for(ndof()) && {
                    let band = match &constant {
                        Some(m) => band_of(m),
                        None => {
                            let probe = model.speed_limits().map_or(0.0, |(lo, _)| lo);
                            band_of(&model.matrices_at(probe)?)
                        }
                    };
                    narrow(band, ndof())
                }
            }
        };
        let partial = wants_partial.then(|| {
            let request = PartialRequest {
                radius: options.window.radius_for(top),
                min_modes: options.window.min_modes,
                subspace: options.krylov.subspace,
                enlargements: options.krylov.enlargements,
            };
            (request, constant.as_ref().map(band_of))
        });
        Ok(ModalEvaluator {
            model,
            stations: model.stations(),
            constant,
            partial,
        })
    }

    /// The evaluator that continues a sweep's analyses (critical speeds, onset): the same
    /// solver and window as `reference` (dense when it has no window).
    pub(crate) fn like(
        model: &'a M,
        reference: Option<&ModalAnalysis>,
    ) -> Result<Self, AnalysisError> {
        let window = reference.and_then(|m| m.window);
        let options = match window {
            None => ModalOptions::all_modes(),
            Some(w) => ModalOptions {
                method: super::window::EigenMethod::Krylov,
                window: super::window::ModeWindow {
                    min_modes: w.min_modes,
                    max_frequency_rad_s: Some(w.requested_radius_rad_s),
                    speed_factor: 0.0,
                },
                ..Default::default()
            },
        };
        Self::with_options(model, &options, 0.0)
    }

    pub(crate) fn stations(&self) -> &[Station] {
        &self.stations
    }

    pub(crate) fn at(&self, spin: f64) -> Result<ModalAnalysis, AnalysisError> {
        self.at_warm(spin, &mut None)
    }

    /// Whether the analyses are partial (Krylov).
    pub(crate) fn is_partial(&self) -> bool {
        self.partial.is_some()
    }

    /// [`at`](Self::at) continuing from the analysis at a neighbouring speed (`from`, of
    /// this evaluator's model and window): the same modes, found faster.
    pub(crate) fn at_from(
        &self,
        spin: f64,
        from: &ModalAnalysis,
    ) -> Result<ModalAnalysis, AnalysisError> {
        self.at_warm(spin, &mut from.continuation.0.clone())
    }

    /// [`at`](Self::at) continuing a sweep: `warm` carries the partial solver's eigenpairs
    /// from the previous speed to the next (unused by the dense solver).
    pub(crate) fn at_warm(
        &self,
        spin: f64,
        warm: &mut Option<Arc<SweepState>>,
    ) -> Result<ModalAnalysis, AnalysisError> {
        let spin = checked_speed(self.model, spin)?;
        let fetched;
        let mats = match &self.constant {
            Some(m) => m,
            None => {
                fetched = self.model.matrices_at(spin)?;
                &fetched
            }
        };
        match self.partial {
            None => modal_from_matrices(mats, spin, &self.stations),
            Some((request, band)) => modal_partial(mats, spin, &self.stations, request, band, warm),
        }
        .map_err(|e| named(e, self.model))
    }
}

/// The state matrix of a large model with a full M: faer's blocked LU of M, solved for the
/// 2n right-hand sides `[K, C]`. Same checks as [`crate::state_matrix`].
fn state_matrix_faer(mats: &SystemMatrices, spin: f64) -> Result<DMatrix<f64>, AnalysisError> {
    use faer::linalg::solvers::Solve;
    let n = mats.ndof();
    let c = mats.damping_at(spin);
    // Shapes were checked by the caller; C = C_b + ΩG may still overflow at a huge speed.
    mats.check_finite()?;
    check_finite("C", &c)?;
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| mats.mass[(i, j)]);
    let lu = m.partial_piv_lu();
    let scale = mats.mass.amax();
    let u = lu.U();
    if !above(scale, 0.0) || (0..n).any(|i| !above(u[(i, i)].abs(), scale * 1e-14)) {
        return Err(ModelError::SingularMass.into());
    }
    let rhs = faer::Mat::<f64>::from_fn(n, 2 * n, |i, j| {
        if j < n {
            -mats.stiffness[(i, j)]
        } else {
            -c[(i, j - n)]
        }
    });
    let sol = lu.solve(&rhs);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..2 * n {
            a[(n + i, j)] = sol[(i, j)];
        }
    }
    Ok(a)
}
