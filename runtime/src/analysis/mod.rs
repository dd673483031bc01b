//! Rotordynamic analyses on any [`DynMatrices`](crate::DynMatrices) model: modes and whirl,
//! Campbell diagrams with mode tracking, critical speeds, stability, unbalance and time
//! response, and SVG plots.
//!
//! Available with the `analysis` feature (the plots with `plots`).
//!
//! # Conventions
//! - Equations `M q̈ + (C_b + Ω G) q̇ + K q = F(t)`; speeds Ω are **rad/s** in every argument;
//!   results report rad/s and rpm.
//! - State `[q; q̇]`, `A = [[0, I], [−M⁻¹K, −M⁻¹(C_b + ΩG)]]`, eigenvalues `λ = σ ± iω_d`.
//!   Per mode (Im λ > 0): ω_d, |λ|, ζ = −σ/|λ|, log dec δ = −2πσ/ω_d; unstable when σ > 0.
//! - Whirl at an x–y station with complex amplitudes X, Y: forward (with the spin, +x toward
//!   +y) when |X + iY| > |X − iY| (see [`whirl`]).
//! - Harmonic quantities are `q(t) = Re(Q e^{iΩt}) = |Q| cos(Ωt + arg Q)`.
//! - Complex numbers serialize to JSON as `[re, im]`.
//!
//! # Entry points
//! [`modal_analysis`], [`campbell()`], [`critical_speeds`], [`stability_onset`],
//! [`unbalance_response`], [`find_peaks`], [`time_response()`], [`MatrixModel`], and the
//! [`plot`] functions.

pub mod campbell;
pub mod critical;
mod eigen;
pub mod error;
pub mod examples;
pub mod level1;
mod linsolve;
pub mod margin;
pub mod matrix_model;
pub mod modal;
pub mod peaks;
#[cfg(feature = "plots")]
pub mod plot;
pub mod rigid_body;
mod roots;
pub mod sensitivity;
pub mod speeds;
pub mod stability;
pub mod static_load;
pub mod stations;
pub mod sweep_solver;
pub mod time_response;
pub mod tracking;
pub mod ucs;
pub mod unbalance;
pub mod whirl;
pub mod window;

pub use campbell::{CampbellDiagram, ModeTrack, TrackPoint, campbell, campbell_with};
pub use critical::{CriticalSpeed, critical_speeds};
pub use examples::{eight_dof_example, jeffcott_example, rigid_disk_example};
pub use peaks::{
    CRITICALLY_DAMPED_AF, PeakOptions, RangeSide, ResponsePeak, SeparationMargin, find_peaks,
    required_separation_margin, separation_margin,
};
pub use rigid_body::{RIGID_BODY_TOLERANCE, is_rigid_body};
pub use stability::{StabilityOnset, stability_onset};
pub use sweep_solver::LinearSolver;
pub use time_response::{
    TimeResponse, TimeResponseOptions, steady_state_initial_conditions, time_response,
};
pub use tracking::mac;
pub use ucs::{StiffnessRange, UcsMap, ucs_map};
pub use unbalance::{
    DofResponse, Forcing, LoadScaling, OrbitEllipse, RotatingLoad, StationResponse,
    UnbalanceResponse, forcing_vector, unbalance_response, unbalance_response_with,
};

pub use eigen::EigenSolverPath;
pub use error::AnalysisError;
pub use matrix_model::MatrixModel;
pub use modal::{
    MARGINAL_TOLERANCE, ModalAnalysis, Mode, checked_speed, modal_analysis, modal_analysis_with,
    modal_from_matrices,
};
pub use speeds::{SpeedRange, check_speeds, rad_s_to_rpm, rpm_to_rad_s};
pub use stations::{Station, WithStations, detect_stations};
pub use whirl::{StationWhirl, Whirl, WhirlDirection};
pub use window::{
    EigenMethod, KRYLOV_MIN_STATE, KrylovSettings, ModalOptions, ModeWindow, WindowInfo,
};
