//! Which eigen-solver a modal analysis uses and, for the partial (Krylov) one, which modes:
//! the frequency window.
//!
//! Large models (state dimension ≥ [`KRYLOV_MIN_STATE`]) get only the modes of a window by
//! default: every eigenvalue with undamped natural frequency |λ| below a radius R, where R is
//! the largest of [`ModeWindow::max_frequency_rad_s`], [`ModeWindow::speed_factor`] × the
//! top speed of the analysis, and the radius that holds the lowest [`ModeWindow::min_modes`]
//! modes. The partial solver proves that it missed no eigenvalue inside (argument principle
//! on det P(λ) around |λ| = R) and reports the proof in [`WindowInfo`].

use serde::{Deserialize, Serialize};

/// State dimension (2 × DOFs) from which [`EigenMethod::Auto`] uses the partial solver.
pub const KRYLOV_MIN_STATE: usize = 200;

/// The eigen-solver of a modal analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EigenMethod {
    /// Dense below [`KRYLOV_MIN_STATE`] or for matrices whose bandwidth (lower + upper)
    /// exceeds n/8 + 8; otherwise partial (Krylov, the window's modes).
    #[default]
    Auto,
    /// Every mode, by the dense solver.
    Dense,
    /// The window's modes, by shift-invert Krylov iteration with banded solves.
    Krylov,
}

/// The modes a partial analysis computes (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeWindow {
    /// At least the lowest this many modes (by |λ|).
    pub min_modes: usize,
    /// Every mode with undamped natural frequency below this (rad/s).
    pub max_frequency_rad_s: Option<f64>,
    /// Every mode with undamped natural frequency below this × the top speed of the analysis.
    pub speed_factor: f64,
}

impl Default for ModeWindow {
    /// The lowest 12 modes and every mode up to 2.5 × the top speed.
    fn default() -> Self {
        ModeWindow {
            min_modes: 12,
            max_frequency_rad_s: None,
            speed_factor: 2.5,
        }
    }
}

impl ModeWindow {
    /// The lowest `k` modes.
    pub fn lowest(k: usize) -> Self {
        ModeWindow {
            min_modes: k,
            max_frequency_rad_s: None,
            speed_factor: 0.0,
        }
    }

    /// Every mode with undamped natural frequency below `f` (rad/s).
    pub fn below(f: f64) -> Self {
        ModeWindow {
            min_modes: 0,
            max_frequency_rad_s: Some(f),
            speed_factor: 0.0,
        }
    }

    /// The radius the window asks for at least, for an analysis whose top speed is `top`
    /// (rad/s), before `min_modes` widens it.
    pub fn radius_for(&self, top: f64) -> f64 {
        self.max_frequency_rad_s
            .unwrap_or(0.0)
            .max(self.speed_factor * top.abs())
    }
}

/// Tuning of the partial solver (tests use it to starve the iteration and watch the count
/// proof catch it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KrylovSettings {
    /// Eigenvalues wanted in the first run (`None`: from the window).
    pub subspace: Option<usize>,
    /// How many times the subspace may grow when the count disagrees.
    pub enlargements: usize,
}

impl Default for KrylovSettings {
    fn default() -> Self {
        KrylovSettings {
            subspace: None,
            enlargements: 6,
        }
    }
}

/// How a modal analysis computes its eigenvalues.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct ModalOptions {
    /// Dense, partial or automatic.
    pub method: EigenMethod,
    /// The partial solver's window.
    pub window: ModeWindow,
    /// The partial solver's tuning.
    pub krylov: KrylovSettings,
}

impl ModalOptions {
    /// Every mode, by the dense solver.
    pub fn all_modes() -> Self {
        ModalOptions {
            method: EigenMethod::Dense,
            ..Default::default()
        }
    }

    /// Whether a model with `ndof` coordinates uses the partial solver by its size (`Auto`
    /// also asks for narrow-banded matrices).
    pub fn partial_for(&self, ndof: usize) -> bool {
        match self.method {
            EigenMethod::Auto => 2 * ndof >= KRYLOV_MIN_STATE,
            EigenMethod::Dense => false,
            EigenMethod::Krylov => true,
        }
    }
}

/// The window of a partial modal analysis and the proof that it is complete.
///
/// JSON fields: `radius_rad_s`, `max_frequency_hz` (R/2π: every eigenvalue with
/// |λ| < R is reported, or is a rigid-body zero), `requested_radius_rad_s`, `min_modes`,
/// `eigenvalues_counted` (inside |λ| < R by the argument principle, conjugates and real ones
/// included), `rigid_body_eigenvalues` (of those, at zero, not reported as modes), `shift`
/// (the Krylov iteration's shift σ, 1/s), `krylov_runs` (0 where a sweep continued the
/// previous speed's eigenpairs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WindowInfo {
    /// R (rad/s).
    pub radius_rad_s: f64,
    /// R/2π (Hz).
    pub max_frequency_hz: f64,
    /// The radius asked for before `min_modes` widened it (rad/s).
    pub requested_radius_rad_s: f64,
    /// The lowest modes asked for.
    pub min_modes: usize,
    /// Eigenvalues inside |λ| < R (argument principle).
    pub eigenvalues_counted: usize,
    /// Eigenvalues at zero inside (rigid-body motion), left out of the modes and verdict.
    pub rigid_body_eigenvalues: usize,
    /// The shift σ (1/s).
    pub shift: f64,
    /// Krylov runs at this speed: 0 when a sweep continued the neighbouring speed's
    /// eigenpairs (refined here, and the same count proved them complete).
    #[serde(default)]
    pub krylov_runs: usize,
}
