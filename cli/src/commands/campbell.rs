//! `rotorgen campbell`, `critical` and `stability`: the Campbell diagram over a speed sweep
//! (tracked modes), the critical speeds where a tracked mode meets an excitation line
//! n × speed, and the onset speed of instability.

use std::path::Path;

use serde::{Deserialize, Serialize};

use rotorgen::analysis::{
    CampbellDiagram, CriticalSpeed, ModalOptions, StabilityOnset, WhirlDirection, WindowInfo,
    campbell_with, critical_speeds, plot, stability_onset,
};

use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output::{self, whirl_name};
use crate::sweep::{SpeedSpec, parse_orders, speeds_or_default};

/// Default number of speeds of a Campbell sweep.
pub const DEFAULT_COUNT: usize = 301;

/// One tracked mode over the sweep: per-speed lists aligned with `speeds_rpm`, null where
/// the track does not exist (a mode may appear or vanish, e.g. become overdamped).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TrackJson {
    /// Track number (0-based, by frequency at the track's first speed).
    pub id: usize,
    /// The whirl held at most of its points.
    pub dominant_whirl: WhirlDirection,
    /// Damped natural frequency (Hz) per speed.
    pub frequency_hz: Vec<Option<f64>>,
    /// Logarithmic decrement per speed.
    pub log_dec: Vec<Option<f64>>,
    /// Damping ratio per speed.
    pub damping_ratio: Vec<Option<f64>>,
    /// Whirl direction per speed.
    pub whirl: Vec<Option<WhirlDirection>>,
    /// Whirl ratio per speed.
    pub whirl_ratio: Vec<Option<f64>>,
}

/// The Campbell diagram.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CampbellJson {
    /// The model's label.
    pub model: String,
    /// Speeds (rpm).
    pub speeds_rpm: Vec<f64>,
    /// Speeds (rad/s).
    pub speeds_rad_s: Vec<f64>,
    /// Largest real part of any eigenvalue per speed (1/s).
    pub max_real_part: Vec<f64>,
    /// The tracked modes.
    pub modes: Vec<TrackJson>,
    /// 1X critical speeds (as `critical --json` gives them).
    pub critical_speeds: Vec<CriticalJson>,
    /// The frequency window of a partial analysis at each speed (empty: every mode, dense).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub window: Vec<WindowInfo>,
}

/// One critical speed.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CriticalJson {
    /// Speed (rpm).
    pub rpm: f64,
    /// Speed (rad/s).
    pub rad_s: f64,
    /// The excitation order n (the line n × speed).
    pub order: f64,
    /// Whirl of the mode there.
    pub whirl: WhirlDirection,
    /// Its whirl ratio.
    pub whirl_ratio: f64,
    /// Its damped natural frequency (Hz), = n × rpm/60.
    pub frequency_hz: f64,
    /// Its logarithmic decrement.
    pub log_dec: f64,
    /// Its damping ratio.
    pub damping_ratio: f64,
    /// The id of the tracked mode (`campbell --json` `modes[].id`).
    pub track: usize,
}

/// The result of `critical`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CriticalListJson {
    /// The model's label.
    pub model: String,
    /// The sweep searched.
    pub speeds: SpeedSpec,
    /// The excitation orders.
    pub orders: Vec<f64>,
    /// Sorted by speed.
    pub critical_speeds: Vec<CriticalJson>,
}

/// The result of `stability`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StabilityJson {
    /// The model's label.
    pub model: String,
    /// Speeds (rpm).
    pub speeds_rpm: Vec<f64>,
    /// Onset speed of instability (rpm); the first speed when unstable from the start; null
    /// when stable over the range.
    pub onset_rpm: Option<f64>,
    /// Stable over the whole range.
    pub stable: bool,
    /// Already unstable at the first speed.
    pub unstable_at_start: bool,
    /// The analysis's detail (`kind`: `stable`, `unstable_at_start` or `onset`).
    pub onset: StabilityOnset,
    /// Largest real part of any eigenvalue per speed (1/s).
    pub max_real_part: Vec<f64>,
}

/// The Campbell diagram of `model` over `spec`.
pub fn diagram(model: &Loaded, spec: &SpeedSpec) -> Result<CampbellDiagram> {
    diagram_with(model, spec, &ModalOptions::default())
}

/// The Campbell diagram of `model` over `spec` with solver options.
pub fn diagram_with(
    model: &Loaded,
    spec: &SpeedSpec,
    options: &ModalOptions,
) -> Result<CampbellDiagram> {
    campbell_with(model.as_dyn(), &spec.rad_s(), options).map_err(|e| model.analysis_error(e))
}

/// Critical speeds for `orders`.
pub fn criticals(
    model: &Loaded,
    d: &CampbellDiagram,
    orders: &[f64],
) -> Result<Vec<CriticalSpeed>> {
    critical_speeds(model.as_dyn(), d, orders).map_err(|e| model.analysis_error(e))
}

/// The JSON form of critical speeds.
pub fn critical_json(c: &[CriticalSpeed]) -> Vec<CriticalJson> {
    c.iter()
        .map(|c| CriticalJson {
            rpm: c.speed_rpm,
            rad_s: c.speed_rad_s,
            order: c.harmonic,
            whirl: c.whirl,
            whirl_ratio: c.whirl_ratio,
            frequency_hz: c.frequency_hz,
            log_dec: c.log_dec,
            damping_ratio: c.damping_ratio,
            track: c.track,
        })
        .collect()
}

/// The JSON form of a diagram.
pub fn campbell_json(model: &Loaded, d: &CampbellDiagram, c: &[CriticalSpeed]) -> CampbellJson {
    let n = d.speeds_rpm.len();
    let modes = d
        .tracks
        .iter()
        .map(|t| {
            let mut j = TrackJson {
                id: t.id,
                dominant_whirl: t.dominant_whirl(),
                frequency_hz: vec![None; n],
                log_dec: vec![None; n],
                damping_ratio: vec![None; n],
                whirl: vec![None; n],
                whirl_ratio: vec![None; n],
            };
            for p in &t.points {
                let k = p.speed_index;
                if k < n {
                    j.frequency_hz[k] = Some(p.frequency_hz);
                    j.log_dec[k] = Some(p.log_dec);
                    j.damping_ratio[k] = Some(p.damping_ratio);
                    j.whirl[k] = Some(p.whirl);
                    j.whirl_ratio[k] = Some(p.whirl_ratio);
                }
            }
            j
        })
        .collect();
    CampbellJson {
        model: model.label.clone(),
        speeds_rpm: d.speeds_rpm.clone(),
        speeds_rad_s: d.speeds_rad_s.clone(),
        max_real_part: d.max_real_part.clone(),
        modes,
        critical_speeds: critical_json(c),
        window: d.modal.iter().filter_map(|m| m.window).collect(),
    }
}

/// The stability scan. Real parts within the runtime's marginal tolerance of zero count as
/// zero (an undamped mode is marginally stable, not unstable by rounding).
pub fn stability(model: &Loaded, d: &CampbellDiagram) -> Result<StabilityJson> {
    let onset = stability_onset(model.as_dyn(), d);
    let onset = onset.map_err(|e| model.analysis_error(e))?;
    let onset_rpm = match &onset {
        StabilityOnset::Stable { .. } => None,
        StabilityOnset::UnstableAtStart { speed_rpm, .. } => Some(*speed_rpm),
        StabilityOnset::Onset { speed_rpm, .. } => Some(*speed_rpm),
    };
    Ok(StabilityJson {
        model: model.label.clone(),
        speeds_rpm: d.speeds_rpm.clone(),
        onset_rpm,
        stable: onset_rpm.is_none(),
        unstable_at_start: matches!(onset, StabilityOnset::UnstableAtStart { .. }),
        onset,
        max_real_part: d.max_real_part.clone(),
    })
}

/// One line on stability.
pub fn stability_line(s: &StabilityJson) -> String {
    let (a, b) = (
        s.speeds_rpm.first().copied().unwrap_or(0.0),
        s.speeds_rpm.last().copied().unwrap_or(0.0),
    );
    match &s.onset {
        StabilityOnset::Stable {
            max_real_part,
            at_speed_rpm,
        } => format!(
            "stable over {} to {} rpm (largest Re λ = {} 1/s, at {} rpm)",
            output::num(a),
            output::num(b),
            output::num(*max_real_part),
            output::num(*at_speed_rpm)
        ),
        StabilityOnset::UnstableAtStart {
            speed_rpm,
            max_real_part,
        } => format!(
            "UNSTABLE already at {} rpm (Re λ = {} 1/s)",
            output::num(*speed_rpm),
            output::num(*max_real_part)
        ),
        StabilityOnset::Onset {
            speed_rpm,
            track,
            frequency_hz,
            whirl,
            ..
        } => format!(
            "onset of instability at {} rpm: {} mode{} at {} Hz goes unstable",
            output::num(*speed_rpm),
            whirl_name(*whirl),
            track.map(|t| format!(" (track {t})")).unwrap_or_default(),
            output::num(*frequency_hz)
        ),
    }
}

/// Critical speeds as a table.
pub fn critical_table(c: &[CriticalJson]) -> String {
    let rows: Vec<Vec<String>> = c
        .iter()
        .map(|c| {
            vec![
                output::num(c.rpm),
                format!("{}X", c.order),
                output::num(c.frequency_hz),
                whirl_name(c.whirl).to_string(),
                output::num(c.log_dec),
                output::num(c.damping_ratio),
                c.track.to_string(),
            ]
        })
        .collect();
    output::table(
        &["rpm", "order", "f (Hz)", "whirl", "log dec", "ζ", "track"],
        &rows,
    )
}

/// The Campbell diagram as a table: about a dozen speeds, the first 8 tracks.
pub fn campbell_table(j: &CampbellJson) -> String {
    let n = j.speeds_rpm.len();
    let shown: Vec<&TrackJson> = j.modes.iter().take(8).collect();
    let step = n.div_ceil(12).max(1);
    let mut idx: Vec<usize> = (0..n).step_by(step).collect();
    if n > 0 && idx.last() != Some(&(n - 1)) {
        idx.push(n - 1);
    }
    let headers: Vec<String> = std::iter::once("rpm".to_string())
        .chain(shown.iter().map(|t| format!("mode {} (Hz)", t.id)))
        .collect();
    let rows: Vec<Vec<String>> = idx
        .iter()
        .map(|&k| {
            std::iter::once(output::num(j.speeds_rpm[k]))
                .chain(shown.iter().map(|t| match (t.frequency_hz[k], t.whirl[k]) {
                    (Some(f), Some(w)) => {
                        format!("{} {}", output::num(f), &whirl_name(w)[..1].to_uppercase())
                    }
                    _ => "-".into(),
                }))
                .collect()
        })
        .collect();
    let h: Vec<&str> = headers.iter().map(String::as_str).collect();
    let mut s = output::table(&h, &rows);
    s.push_str("F forward, B backward, P planar, M mixed, N none");
    if j.modes.len() > shown.len() {
        s.push_str(&format!(
            "; {} more tracks in --json",
            j.modes.len() - shown.len()
        ));
    }
    s.push('\n');
    s
}

fn write(path: &Path, text: &str) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| CliError::io(dir.display(), e))?;
    }
    std::fs::write(path, text).map_err(|e| CliError::io(path.display(), e))
}

/// Writes a text file, creating its directory.
pub fn write_file(path: &Path, text: &str) -> Result<()> {
    write(path, text)
}

/// Runs `campbell` (default solver options).
pub fn run_campbell(
    model: &Loaded,
    speeds: Option<&str>,
    svg: Option<(&Path, Option<f64>)>,
    json: bool,
) -> Result<String> {
    run_campbell_with(model, speeds, svg, &ModalOptions::default(), json)
}

/// Runs `campbell` with solver options.
pub fn run_campbell_with(
    model: &Loaded,
    speeds: Option<&str>,
    svg: Option<(&Path, Option<f64>)>,
    options: &ModalOptions,
    json: bool,
) -> Result<String> {
    if let Some((_, Some(f))) = svg
        && !(f.is_finite() && f > 0.0)
    {
        return Err(CliError::Argument(format!(
            "--max-frequency {f}: must be a positive number of Hz"
        )));
    }
    let spec = speeds_or_default(model, speeds, DEFAULT_COUNT)?;
    let d = diagram_with(model, &spec, options)?;
    let c = criticals(model, &d, &[1.0])?;
    let j = campbell_json(model, &d, &c);
    if let Some((path, max_frequency_hz)) = svg {
        let options = plot::CampbellPlot { max_frequency_hz };
        let s = plot::campbell_svg_with(&d, &c, &[1.0], &options)
            .map_err(|e| model.analysis_error(e))?;
        write(path, &s)?;
    }
    let svg = svg.map(|(p, _)| p);
    if json {
        return Ok(output::json(&j));
    }
    let mut out = format!(
        "{}: Campbell diagram, {} speeds from {} to {} rpm, {} tracked modes\n\n",
        model.label,
        spec.count,
        spec.start_rpm,
        spec.stop_rpm,
        j.modes.len()
    );
    if let (Some(first), Some(last)) = (j.window.first(), j.window.last()) {
        let fmax = j
            .window
            .iter()
            .map(|w| w.max_frequency_hz)
            .fold(0.0, f64::max);
        out.push_str(&format!(
            "partial solver: modes with undamped natural frequency below {} Hz at each speed \
             (argument-principle count of {} to {} eigenvalues; --all-modes for every mode)\n",
            output::num(fmax),
            first.eigenvalues_counted,
            last.eigenvalues_counted
        ));
        if j.modes.is_empty() {
            out.push_str("no modes in the window\n");
        }
    }
    out.push_str(&campbell_table(&j));
    if !j.critical_speeds.is_empty() {
        out.push_str("\n1X critical speeds\n");
        out.push_str(&critical_table(&j.critical_speeds));
    }
    if let Some(p) = svg {
        out.push_str(&format!("\nwrote {}\n", p.display()));
    }
    Ok(out)
}

/// Runs `critical`.
pub fn run_critical(
    model: &Loaded,
    speeds: Option<&str>,
    order: &str,
    json: bool,
) -> Result<String> {
    let orders = parse_orders(order)?;
    let spec = speeds_or_default(model, speeds, DEFAULT_COUNT)?;
    let d = diagram(model, &spec)?;
    let c = critical_json(&criticals(model, &d, &orders)?);
    let j = CriticalListJson {
        model: model.label.clone(),
        speeds: spec,
        orders,
        critical_speeds: c,
    };
    if json {
        return Ok(output::json(&j));
    }
    let mut out = format!(
        "{}: {} critical speed(s) between {} and {} rpm for order(s) {}\n",
        model.label,
        j.critical_speeds.len(),
        spec.start_rpm,
        spec.stop_rpm,
        j.orders
            .iter()
            .map(|o| format!("{o}X"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    if !j.critical_speeds.is_empty() {
        out.push('\n');
        out.push_str(&critical_table(&j.critical_speeds));
    }
    Ok(out)
}

/// Runs `stability`.
pub fn run_stability(model: &Loaded, speeds: Option<&str>, json: bool) -> Result<String> {
    let spec = speeds_or_default(model, speeds, DEFAULT_COUNT)?;
    let d = diagram(model, &spec)?;
    let s = stability(model, &d)?;
    if json {
        return Ok(output::json(&s));
    }
    let mut out = format!("{}: {}\n\n", model.label, stability_line(&s));
    let n = s.speeds_rpm.len();
    let step = n.div_ceil(12).max(1);
    let mut idx: Vec<usize> = (0..n).step_by(step).collect();
    if n > 0 && idx.last() != Some(&(n - 1)) {
        idx.push(n - 1);
    }
    let rows: Vec<Vec<String>> = idx
        .iter()
        .map(|&k| {
            vec![
                output::num(s.speeds_rpm[k]),
                output::num(s.max_real_part[k]),
            ]
        })
        .collect();
    out.push_str(&output::table(&["rpm", "max Re λ (1/s)"], &rows));
    Ok(out)
}

/// Runs `rotorgen campbell` on its parsed arguments.
pub fn run_args(a: &crate::args::CampbellArgs, json: bool) -> Result<String> {
    let m = crate::load(&a.model)?;
    let options = crate::commands::modal::options(&a.window)?;
    let svg = a.svg.as_deref().map(|p| (p, a.max_frequency));
    run_campbell_with(&m, a.speeds.as_deref(), svg, &options, json)
}
