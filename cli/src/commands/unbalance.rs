//! `rotorgen unbalance MODEL --speeds ... [--dofs x2,y2] [--svg FILE]`: the steady-state
//! unbalance response over a sweep (amplitude and phase per DOF), its peaks with the API 684
//! amplification factor and separation margin, and a Bode plot.

use std::path::Path;

use serde::Serialize;

use rotorgen::analysis::{
    Forcing, PeakOptions, ResponsePeak, SeparationMargin, UnbalanceResponse, find_peaks, plot,
    rpm_to_rad_s, unbalance_response,
};

use crate::commands::campbell::write_file;
use crate::error::Result;
use crate::model::Loaded;
use crate::output;
use crate::sweep::{
    SpeedSpec, default_operating, parse_dofs, parse_operating, require_forcing, speeds_or_default,
};

/// Default number of speeds of an unbalance sweep.
pub const DEFAULT_COUNT: usize = 301;

/// Amplitude and phase of one DOF over the sweep.
#[derive(Debug, Clone, Serialize)]
pub struct DofJson {
    /// Coordinate name.
    pub dof: String,
    /// The coordinate's unit: `rad` for a declared angle, else `m`.
    pub unit: &'static str,
    /// |Q| per speed (m, or rad for an angle).
    pub amplitude: Vec<f64>,
    /// arg Q per speed (degrees), `q = |Q| cos(Ωt + arg Q)`.
    pub phase_deg: Vec<f64>,
}

/// One response peak.
#[derive(Debug, Clone, Serialize)]
pub struct PeakJson {
    /// Coordinate.
    pub dof: String,
    /// The coordinate's unit: `rad` for a declared angle, else `m`.
    pub unit: &'static str,
    /// Peak speed (rpm).
    pub rpm: f64,
    /// Peak speed (rad/s).
    pub rad_s: f64,
    /// Peak amplitude (m or rad).
    pub amplitude: f64,
    /// Phase there (degrees).
    pub phase_deg: f64,
    /// Half-power speeds N1, N2 (rpm), or null when the sweep ends first.
    pub half_power_rpm: Option<(f64, f64)>,
    /// AF = Nc/(N2 − N1), or null.
    pub amplification_factor: Option<f64>,
    /// Against the operating range: `side`, `actual_percent`, `required_percent`, `meets`.
    pub separation_margin: Option<SeparationMargin>,
}

/// The result of `unbalance`.
#[derive(Debug, Clone, Serialize)]
pub struct UnbalanceJson {
    /// The model's label.
    pub model: String,
    /// Speeds (rpm).
    pub speeds_rpm: Vec<f64>,
    /// Speeds (rad/s).
    pub speeds_rad_s: Vec<f64>,
    /// The rotating loads.
    pub forcing: Forcing,
    /// The operating range of the separation margins (rpm).
    pub operating_range_rpm: (f64, f64),
    /// Per DOF.
    pub dofs: Vec<DofJson>,
    /// Peaks of the listed DOFs, by DOF then speed.
    pub peaks: Vec<PeakJson>,
}

/// Everything an unbalance sweep computes.
pub struct Unbalance {
    /// The forcing.
    pub forcing: Forcing,
    /// The response at every DOF.
    pub response: UnbalanceResponse,
    /// The peaks.
    pub peaks: Vec<ResponsePeak>,
    /// The JSON form.
    pub json: UnbalanceJson,
}

/// Computes the response at `speeds_rpm` (increasing) and the peaks of `dofs` (all when
/// empty).
pub fn compute(
    model: &Loaded,
    speeds_rpm: &[f64],
    dofs: &[String],
    operating_rpm: (f64, f64),
) -> Result<Unbalance> {
    let forcing = require_forcing(model)?;
    let err = |e| model.analysis_error(e);
    let speeds: Vec<f64> = speeds_rpm.iter().map(|&s| rpm_to_rad_s(s)).collect();
    let response = unbalance_response(model.as_dyn(), &forcing, &speeds).map_err(err)?;
    let options = PeakOptions {
        dofs: (!dofs.is_empty()).then(|| dofs.to_vec()),
        operating_range_rad_s: Some((rpm_to_rad_s(operating_rpm.0), rpm_to_rad_s(operating_rpm.1))),
        ..PeakOptions::default()
    };
    let peaks = find_peaks(model.as_dyn(), &forcing, &response, &options).map_err(err)?;
    let json = UnbalanceJson {
        model: model.label.clone(),
        speeds_rpm: response.speeds_rpm.clone(),
        speeds_rad_s: response.speeds_rad_s.clone(),
        forcing: forcing.clone(),
        operating_range_rpm: operating_rpm,
        dofs: response
            .dofs
            .iter()
            .filter(|d| dofs.is_empty() || dofs.contains(&d.dof))
            .map(|d| DofJson {
                dof: d.dof.clone(),
                unit: unit_of(model, &d.dof),
                amplitude: d.amplitude.clone(),
                phase_deg: d.phase_deg.clone(),
            })
            .collect(),
        peaks: peaks
            .iter()
            .map(|p| PeakJson {
                dof: p.dof.clone(),
                unit: unit_of(model, &p.dof),
                rpm: p.speed_rpm,
                rad_s: p.speed_rad_s,
                amplitude: p.amplitude,
                phase_deg: p.phase_deg,
                half_power_rpm: p.half_power_rpm,
                amplification_factor: p.amplification_factor,
                separation_margin: p.separation_margin,
            })
            .collect(),
    };
    Ok(Unbalance {
        forcing,
        response,
        peaks,
        json,
    })
}

/// The speeds of `spec` refined around the model's 1X critical speeds (±4 %, 121 more
/// points each), so that sharp peaks show in the plots.
pub fn refined(model: &Loaded, spec: &SpeedSpec) -> Result<Vec<f64>> {
    let d = crate::commands::campbell::diagram(model, spec)?;
    let c = crate::commands::campbell::criticals(model, &d, &[1.0])?;
    let centers: Vec<f64> = c.iter().map(|c| c.speed_rpm).collect();
    Ok(crate::sweep::refine_around(spec, &centers, 0.04, 121))
}

/// The DOFs to plot when none are given: the x–y pair of the station with the largest
/// response, else the DOF with the largest response.
pub fn default_plot_dofs(model: &Loaded, r: &UnbalanceResponse) -> Vec<String> {
    let top = |i: usize| {
        r.dofs
            .get(i)
            .map_or(0.0, |d| d.amplitude.iter().copied().fold(0.0, f64::max))
    };
    let names = model.dofs();
    let best = model
        .stations()
        .into_iter()
        .max_by(|a, b| (top(a.x) + top(a.y)).total_cmp(&(top(b.x) + top(b.y))));
    match best {
        Some(s) => vec![names[s.x].clone(), names[s.y].clone()],
        None => (0..names.len())
            .max_by(|&a, &b| top(a).total_cmp(&top(b)))
            .map(|i| vec![names[i].clone()])
            .unwrap_or_default(),
    }
}

/// The unit of coordinate `dof`: `rad` when the model declares it an angle
/// ([`DynMatrices::angular_dofs`](rotorgen::DynMatrices::angular_dofs)), else `m`.
pub fn unit_of(model: &Loaded, dof: &str) -> &'static str {
    let angles = model.as_dyn().angular_dofs();
    match model.dofs().iter().position(|d| d == dof) {
        Some(i) if angles.contains(&i) => "rad",
        _ => "m",
    }
}

/// An amplitude in `unit` (`m` or `rad`, see [`unit_of`]) for a person: µm or µrad.
pub fn amplitude_text(unit: &str, a: f64) -> String {
    format!("{} µ{unit}", output::num(a * 1e6))
}

/// Column headers of the peak table (terminal and report).
pub const PEAK_HEADERS: [&str; 8] = [
    "dof",
    "rpm",
    "amplitude",
    "phase (°)",
    "AF",
    "SM (%)",
    "required SM (%)",
    "meets",
];

/// One row per peak, in [`PEAK_HEADERS`] order; `fails` is the text of an unmet margin.
pub fn peak_rows(peaks: &[PeakJson], fails: &str) -> Vec<Vec<String>> {
    peaks
        .iter()
        .map(|p| {
            let sm = p.separation_margin.as_ref();
            vec![
                p.dof.clone(),
                output::num(p.rpm),
                amplitude_text(p.unit, p.amplitude),
                format!("{:.1}", p.phase_deg),
                p.amplification_factor
                    .map_or("-".into(), |a| format!("{a:.2}")),
                sm.map_or("-".into(), |s| format!("{:.1}", s.actual_percent)),
                sm.map_or("-".into(), |s| format!("{:.1}", s.required_percent)),
                sm.map_or("-".into(), |s| if s.meets { "yes" } else { fails }.into()),
            ]
        })
        .collect()
}

/// The peaks as a terminal table (an unmet margin in capitals).
pub fn peak_table(peaks: &[PeakJson]) -> String {
    output::table(&PEAK_HEADERS, &peak_rows(peaks, "NO"))
}

/// Runs the command.
pub fn run(
    model: &Loaded,
    speeds: Option<&str>,
    dofs: Option<&str>,
    operating: Option<&str>,
    svg: Option<&Path>,
    json: bool,
) -> Result<String> {
    let dofs = match dofs {
        Some(d) => parse_dofs(d, model)?,
        None => Vec::new(),
    };
    let spec = speeds_or_default(model, speeds, DEFAULT_COUNT)?;
    let operating = match operating {
        Some(o) => parse_operating(o)?,
        None => default_operating(&spec),
    };
    let speeds_rpm = match speeds {
        Some(_) => spec.rpm(),
        None => refined(model, &spec)?,
    };
    let u = compute(model, &speeds_rpm, &dofs, operating)?;
    if let Some(path) = svg {
        let plot_dofs = if dofs.is_empty() {
            default_plot_dofs(model, &u.response)
        } else {
            dofs.clone()
        };
        let refs: Vec<&str> = plot_dofs.iter().map(String::as_str).collect();
        let s = plot::bode_svg(&u.response, &refs).map_err(|e| model.analysis_error(e))?;
        write_file(path, &s)?;
    }
    if json {
        return Ok(output::json(&u.json));
    }
    let j = &u.json;
    let mut out = format!(
        "{}: unbalance response, {} speeds from {} to {} rpm{}; separation margins against the operating range {} to {} rpm\n\n",
        model.label,
        j.speeds_rpm.len(),
        spec.start_rpm,
        spec.stop_rpm,
        if speeds.is_none() {
            " (refined around the 1X critical speeds)"
        } else {
            ""
        },
        output::num(operating.0),
        output::num(operating.1)
    );
    let rows: Vec<Vec<String>> = j
        .dofs
        .iter()
        .map(|d| {
            let (k, a) = d
                .amplitude
                .iter()
                .copied()
                .enumerate()
                .fold((0, 0.0), |acc, (k, a)| if a > acc.1 { (k, a) } else { acc });
            vec![
                d.dof.clone(),
                amplitude_text(d.unit, a),
                output::num(j.speeds_rpm.get(k).copied().unwrap_or(0.0)),
            ]
        })
        .collect();
    out.push_str(&output::table(&["dof", "max amplitude", "at rpm"], &rows));
    out.push_str("\npeaks\n");
    if j.peaks.is_empty() {
        out.push_str("(none inside the sweep)\n");
    } else {
        out.push_str(&peak_table(&j.peaks));
    }
    if let Some(p) = svg {
        out.push_str(&format!("\nwrote {}\n", p.display()));
    }
    Ok(out)
}
