//! `rotorgen modal MODEL --speed-rpm S`: the modes at one speed (Im λ > 0), sorted by damped
//! natural frequency, with damping, log dec and whirl.

use serde::Serialize;

use rotorgen::analysis::{ModalAnalysis, WhirlDirection, modal_analysis};

use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::Result;
use crate::model::Loaded;
use crate::output;

/// A complex number as JSON `{"re", "im"}`.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ComplexJson {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// One mode.
#[derive(Debug, Clone, Serialize)]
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
#[derive(Debug, Clone, Serialize)]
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
    /// Real eigenvalues (overdamped or rigid-body roots), ascending (1/s).
    pub real_eigenvalues: Vec<f64>,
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
    }
}

/// The name of a whirl direction.
pub fn whirl_name(w: WhirlDirection) -> &'static str {
    match w {
        WhirlDirection::Forward => "forward",
        WhirlDirection::Backward => "backward",
        WhirlDirection::Planar => "planar",
        WhirlDirection::Mixed => "mixed",
        WhirlDirection::None => "none",
    }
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

/// Runs the command.
pub fn run(model: &Loaded, speed_rpm: f64, json: bool) -> Result<String> {
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    let spin = rpm_to_rad_s(speed_rpm);
    let m = modal_analysis(model.as_dyn(), spin).map_err(|e| model.analysis_error(e))?;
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
    out.push_str(&table(&j));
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
