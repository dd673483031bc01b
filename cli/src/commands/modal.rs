//! `rotorgen modal MODEL --speed-rpm S`: the modes at one speed (Im λ > 0), sorted by damped
//! natural frequency, with damping, log dec and whirl.

use serde::{Deserialize, Serialize};

use rotorgen::analysis::{
    EigenMethod, ModalAnalysis, ModalOptions, ModeWindow, WhirlDirection, WindowInfo,
    modal_analysis_with,
};

use crate::args::WindowArgs;
use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output::{self, whirl_name};

/// A complex number as JSON `{"re", "im"}`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct ComplexJson {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// One mode.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ModeJson {
    /// 0-based, in ascending damped natural frequency.
    pub index: usize,
    /// λ = σ + iω_d (1/s).
    pub eigenvalue: ComplexJson,
    /// Damped natural frequency ω_d/2π (Hz).
    pub frequency_hz: f64,
    /// ω_d (rad/s).
    pub frequency_rad_s: f64,
    /// |λ|/2π (Hz).
    pub undamped_frequency_hz: f64,
    /// ζ = −σ/|λ|.
    pub damping_ratio: f64,
    /// δ = −2πσ/ω_d.
    pub log_dec: f64,
    /// forward, backward, planar, mixed (none: no x–y station moves).
    pub whirl: WhirlDirection,
    /// (Σ forward − Σ backward)/(Σ forward + Σ backward) over the stations.
    pub whirl_ratio: f64,
    /// σ ≤ the mode's own error bound (σ = 0 within rounding).
    pub stable: bool,
    /// The displacement part of the eigenvector (largest component 1), one per DOF.
    pub shape: Vec<ComplexJson>,
}

/// The modal analysis at one speed.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ModalJson {
    /// The model's label.
    pub model: String,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Speed (rad/s).
    pub speed_rad_s: f64,
    /// No eigenvalue with a positive real part.
    pub stable: bool,
    /// Largest real part of any eigenvalue (1/s).
    pub max_real_part: f64,
    /// Coordinate names (the order of each mode's `shape`).
    pub dofs: Vec<String>,
    /// The oscillatory modes.
    pub modes: Vec<ModeJson>,
    /// Real eigenvalues (overdamped roots), ascending (1/s).
    pub real_eigenvalues: Vec<f64>,
    /// The number of rigid-body motions (free axial or torsional motion, an unsupported
    /// rotor): zero eigenvalues, kept out of `modes`, `real_eigenvalues` and the verdict.
    pub rigid_body_modes: usize,
    /// Their eigenvalues (1/s), zero to within rounding.
    pub rigid_body_eigenvalues: Vec<ComplexJson>,
    /// The eigen-solver (`small`, `faer`, `faer_after_small_failed`, `krylov`).
    pub eigen_solver: rotorgen::analysis::EigenSolverPath,
    /// The frequency window of a partial analysis (null: every mode); see the runtime's
    /// `WindowInfo`.
    pub window: Option<WindowInfo>,
}

/// The JSON form of a modal analysis.
/// Each real part is judged against its own eigenvalue's error bound (the runtime's
/// `Mode::stable`, `ModalAnalysis::stable`): an undamped mode is marginally stable, not
/// unstable by rounding, and a small but resolved positive real part is unstable.
pub fn to_json(model: &Loaded, speed_rpm: f64, m: &ModalAnalysis) -> ModalJson {
    ModalJson {
        model: model.label.clone(),
        speed_rpm,
        speed_rad_s: m.speed_rad_s,
        stable: m.stable,
        max_real_part: m.max_real_part,
        dofs: model.dofs(),
        modes: m
            .modes
            .iter()
            .enumerate()
            .map(|(index, mode)| ModeJson {
                index,
                eigenvalue: ComplexJson {
                    re: mode.eigenvalue.re,
                    im: mode.eigenvalue.im,
                },
                frequency_hz: mode.damped_natural_frequency_hz,
                frequency_rad_s: mode.damped_natural_frequency_rad_s,
                undamped_frequency_hz: mode.undamped_natural_frequency_hz,
                damping_ratio: mode.damping_ratio,
                log_dec: mode.log_dec,
                whirl: mode.whirl.direction,
                whirl_ratio: mode.whirl.ratio,
                stable: mode.stable,
                shape: mode
                    .shape
                    .iter()
                    .map(|c| ComplexJson { re: c.re, im: c.im })
                    .collect(),
            })
            .collect(),
        real_eigenvalues: m.real_eigenvalues.clone(),
        rigid_body_modes: m.rigid_body_modes,
        rigid_body_eigenvalues: m
            .rigid_body_eigenvalues
            .iter()
            .map(|c| ComplexJson { re: c.re, im: c.im })
            .collect(),
        eigen_solver: m.eigen_solver,
        window: m.window,
    }
}

/// The solver options of `--all-modes`, `--modes K`, `--max-frequency-hz F`: dense for the
/// first, partial with the window for the others, automatic without any.
pub fn options(w: &WindowArgs) -> Result<ModalOptions> {
    if w.all_modes {
        return Ok(ModalOptions::all_modes());
    }
    if w.modes.is_none() && w.max_frequency_hz.is_none() {
        return Ok(ModalOptions::default());
    }
    let max = match w.max_frequency_hz {
        Some(f) if !(f.is_finite() && f > 0.0) => {
            return Err(CliError::Argument(format!(
                "--max-frequency-hz must be a positive number, got {f}"
            )));
        }
        Some(f) => Some(f * std::f64::consts::TAU),
        None => None,
    };
    Ok(ModalOptions {
        method: EigenMethod::Krylov,
        window: ModeWindow {
            min_modes: w.modes.unwrap_or(0),
            max_frequency_rad_s: max,
            speed_factor: 0.0,
        },
        ..Default::default()
    })
}

/// One line on a partial analysis's window: which modes, and the proof that none is missing.
pub fn window_line(w: &WindowInfo, modes: usize) -> String {
    let mut s = if modes == 0 {
        format!(
            "no modes in the window (undamped natural frequency below {} Hz)",
            output::num(w.max_frequency_hz)
        )
    } else {
        format!(
            "partial solver: the {modes} modes with undamped natural frequency below {} Hz",
            output::num(w.max_frequency_hz)
        )
    };
    s.push_str(&format!(
        " ({} eigenvalues inside, counted by the argument principle",
        w.eigenvalues_counted
    ));
    if w.rigid_body_eigenvalues > 0 {
        s.push_str(&format!(
            "; {} at zero, rigid-body, not listed",
            w.rigid_body_eigenvalues
        ));
    }
    s.push_str("; --all-modes for every mode)\n");
    s
}

/// The column headers of the modes table.
pub const HEADERS: [&str; 7] = [
    "mode",
    "f_d (Hz)",
    "Re λ (1/s)",
    "ζ",
    "log dec",
    "whirl",
    "whirl ratio",
];

/// One row of cells per mode, in the order of [`HEADERS`].
pub fn rows(j: &ModalJson) -> Vec<Vec<String>> {
    j.modes
        .iter()
        .map(|m| {
            vec![
                (m.index + 1).to_string(),
                output::num(m.frequency_hz),
                output::num(m.eigenvalue.re),
                output::num(m.damping_ratio),
                output::num(m.log_dec),
                whirl_name(m.whirl).to_string(),
                output::fixed(m.whirl_ratio, 3),
            ]
        })
        .collect()
}

/// The modes as a table.
pub fn table(j: &ModalJson) -> String {
    output::table(&HEADERS, &rows(j))
}

/// Runs the command (default solver options).
pub fn run(model: &Loaded, speed_rpm: f64, json: bool) -> Result<String> {
    run_with(model, speed_rpm, &ModalOptions::default(), json)
}

/// Runs the command with solver options.
pub fn run_with(
    model: &Loaded,
    speed_rpm: f64,
    options: &ModalOptions,
    json: bool,
) -> Result<String> {
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    let spin = rpm_to_rad_s(speed_rpm);
    let m =
        modal_analysis_with(model.as_dyn(), spin, options).map_err(|e| model.analysis_error(e))?;
    let j = to_json(model, speed_rpm, &m);
    if json {
        return Ok(output::json(&j));
    }
    let mut out = format!(
        "{} at {} rpm ({} rad/s): {} modes, {} (max Re λ = {} 1/s)\n\n",
        model.label,
        speed_rpm,
        output::num(spin),
        j.modes.len(),
        if j.stable { "stable" } else { "UNSTABLE" },
        output::num(j.max_real_part)
    );
    if let Some(w) = &j.window {
        out.push_str(&window_line(w, j.modes.len()));
        out.push('\n');
    }
    if !j.modes.is_empty() {
        out.push_str(&table(&j));
    }
    if j.rigid_body_modes > 0 {
        out.push_str(&format!(
            "\nrigid-body modes: {} (zero eigenvalues within rounding, largest |λ| {} 1/s; not in the table or the verdict)\n",
            j.rigid_body_modes,
            output::num(
                m.rigid_body_eigenvalues
                    .iter()
                    .map(|l| l.norm())
                    .fold(0.0, f64::max)
            )
        ));
    }
    if !j.real_eigenvalues.is_empty() {
        out.push_str(&format!(
            "\nreal eigenvalues (1/s): {}\n",
            j.real_eigenvalues
                .iter()
                .map(|v| output::num(*v))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    Ok(out)
}

/// Runs `rotorgen modal` on its parsed arguments.
pub fn run_args(a: &crate::args::ModalArgs, json: bool) -> Result<String> {
    let m = crate::load(&a.model)?;
    let speed_rpm = crate::sweep::speed_or_default(&m, a.speed_rpm);
    run_with(&m, speed_rpm, &options(&a.window)?, json)
}
