//! `rotorgen unbalance MODEL --speeds ... [--dofs x2,y2] [--svg FILE]`: the steady-state
//! unbalance response over a sweep (amplitude and phase per DOF), its peaks with the API 684
//! amplification factor and separation margin, and a Bode plot.

use std::path::Path;

use serde::{Deserialize, Serialize};

use rotorgen::analysis::{
    Forcing, PeakOptions, ResponsePeak, SeparationMargin, UnbalanceResponse, find_peaks, plot,
    rpm_to_rad_s, unbalance_response,
};

use crate::commands::campbell::write_file;
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;
use crate::sweep::{
    SpeedSpec, default_operating, parse_dofs, parse_operating, require_forcing, speeds_or_default,
};

/// Default number of speeds of an unbalance sweep.
pub const DEFAULT_COUNT: usize = 301;

/// Amplitude and phase of one DOF over the sweep.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DofJson {
    /// Coordinate name.
    pub dof: String,
    /// The coordinate's unit: `rad` for a declared angle, else `m`.
    pub unit: String,
    /// |Q| per speed (m, or rad for an angle).
    pub amplitude: Vec<f64>,
    /// arg Q per speed (degrees), `q = |Q| cos(Ωt + arg Q)`.
    pub phase_deg: Vec<f64>,
}

/// One response peak.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PeakJson {
    /// Coordinate.
    pub dof: String,
    /// The coordinate's unit: `rad` for a declared angle, else `m`.
    pub unit: String,
    /// Peak speed (rpm).
    pub rpm: f64,
    /// Peak speed (rad/s).
    pub rad_s: f64,
    /// Peak amplitude (m or rad).
    #[serde(deserialize_with = "output::f64_or_nan")]
    pub amplitude: f64,
    /// Phase there (degrees).
    #[serde(deserialize_with = "output::f64_or_nan")]
    pub phase_deg: f64,
    /// Half-power speeds N1, N2 (rpm), or null when the response does not fall to
    /// peak/√2 on one side.
    pub half_power_rpm: Option<(f64, f64)>,
    /// AF = Nc/(N2 − N1), or null.
    pub amplification_factor: Option<f64>,
    /// Why the AF is null (or null).
    pub amplification_factor_note: Option<String>,
    /// AF < 2.5 or no half-power points: no separation margin required (API 684/617).
    pub critically_damped: bool,
    /// An undamped resonance met exactly: unbounded response (amplitude null).
    pub resonance: bool,
    /// At or above the stability onset: no steady response, no margin verdict.
    pub above_stability_onset: bool,
    /// Against the operating range: `side`, `actual_percent`, `required_percent`, `meets`,
    /// `required`.
    pub separation_margin: Option<SeparationMargin>,
    /// The required margin (%), null when none is required or no verdict applies.
    pub separation_margin_required: Option<f64>,
    /// Why.
    pub separation_margin_reason: Option<String>,
}

/// The result of `unbalance`.
#[derive(Debug, Clone, Serialize, Deserialize)]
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
    /// True when the operating range is the default (the top quarter of the sweep): neither
    /// `--operating-rpm` nor declared by the model.
    pub operating_range_is_default: bool,
    /// Where the operating range came from: `flag` (`--operating-rpm`), `model` (the
    /// model's declared `operating_range_rpm`) or `default`.
    #[serde(default)]
    pub operating_range_source: OperatingSource,
    /// The model's declared operating range (rpm), or null; not used when `--operating-rpm`
    /// is given or it lies outside the sweep.
    #[serde(default)]
    pub declared_operating_range_rpm: Option<(f64, f64)>,
    /// Sweep speeds (rpm) at which the dynamic stiffness is singular (undamped resonances
    /// met exactly): left out of `speeds_rpm` and `dofs`.
    pub resonance_speeds_rpm: Vec<f64>,
    /// The stability onset (rpm) if the rotor is unstable somewhere in the sweep: above it
    /// there is no steady unbalance response.
    pub stability_onset_rpm: Option<f64>,
    /// That statement for a person, or null.
    pub stability_note: Option<String>,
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

/// Where the operating range of the separation margins came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OperatingSource {
    /// `--operating-rpm`.
    Flag,
    /// The model's declared `operating_range_rpm`.
    Model,
    /// Neither: the top quarter of the sweep (an assumption).
    #[default]
    Default,
}

/// The operating range of the separation margins (rpm) and where it came from.
#[derive(Debug, Clone, Copy)]
pub struct Operating {
    /// `(N_min, N_mcs)` (rpm).
    pub rpm: (f64, f64),
    /// Neither given by `--operating-rpm` nor declared by the model: the top quarter of the
    /// sweep.
    pub is_default: bool,
    /// Where `rpm` came from.
    pub source: OperatingSource,
    /// The model's declared operating range (rpm), used or not (not when `--operating-rpm`
    /// is given or the declared range lies outside the sweep).
    pub declared: Option<(f64, f64)>,
}

impl Operating {
    /// `--operating-rpm`, or the default of `spec` (the model's declaration ignored).
    pub fn from_flag(flag: Option<&str>, spec: &SpeedSpec) -> Result<Self> {
        Self::resolve(flag, None, spec)
    }

    /// `--operating-rpm`; without it the model's declared operating range when it lies
    /// inside the sweep; else the default of `spec`, the top quarter of the sweep.
    pub fn resolve(
        flag: Option<&str>,
        declared: Option<(f64, f64)>,
        spec: &SpeedSpec,
    ) -> Result<Self> {
        let (a, b) = (
            spec.start_rpm.min(spec.stop_rpm),
            spec.start_rpm.max(spec.stop_rpm),
        );
        let inside = |(lo, hi): (f64, f64)| lo >= a && hi <= b;
        let (rpm, source) = match (flag, declared) {
            (Some(o), _) => {
                let range = parse_operating(o)?;
                if !inside(range) {
                    return Err(CliError::Argument(format!(
                        "--operating-rpm {o}: the operating range must lie inside the sweep \
                         ({} to {} rpm), where the critical speeds are known; widen --speeds \
                         or narrow the range",
                        output::num(a),
                        output::num(b)
                    )));
                }
                (range, OperatingSource::Flag)
            }
            (None, Some(d)) if inside(d) => (d, OperatingSource::Model),
            (None, _) => (default_operating(spec), OperatingSource::Default),
        };
        Ok(Operating {
            rpm,
            is_default: source == OperatingSource::Default,
            source,
            declared,
        })
    }

    /// The operating range of `j`, as [`compute`] found it.
    pub fn of(j: &UnbalanceJson) -> Self {
        Operating {
            rpm: j.operating_range_rpm,
            is_default: j.operating_range_is_default,
            source: j.operating_range_source,
            declared: j.declared_operating_range_rpm,
        }
    }

    /// "the operating range A to B rpm (where it came from)" for a person.
    pub fn text(&self) -> String {
        format!(
            "the operating range {} to {} rpm ({})",
            output::num(self.rpm.0),
            output::num(self.rpm.1),
            self.source_text()
        )
    }

    /// Where the range came from, for a person: "--operating-rpm", "declared by the
    /// model", or the default and why.
    pub fn source_text(&self) -> String {
        match (self.source, self.declared) {
            (OperatingSource::Flag, _) => "--operating-rpm".into(),
            (OperatingSource::Model, _) => "declared by the model".into(),
            (OperatingSource::Default, Some((lo, hi))) => format!(
                "an assumption: the default, the top quarter of the sweep, since the model's \
                 declared {} to {} rpm lies outside the sweep; widen --speeds or give \
                 --operating-rpm MIN:MAX",
                output::num(lo),
                output::num(hi)
            ),
            (OperatingSource::Default, None) => {
                "an assumption: the default, the top quarter of the sweep; give --operating-rpm MIN:MAX".into()
            }
        }
    }
}

/// The statement next to every unbalance result of a rotor unstable from `onset_rpm`.
pub fn stability_note(onset_rpm: f64) -> String {
    format!(
        "UNSTABLE from {} rpm (the stability onset): above it there is no steady unbalance response; the values there are the particular solution only and get no margin verdict",
        output::num(onset_rpm)
    )
}

/// Computes the response at `speeds_rpm` (increasing) and the peaks of `dofs` (all when
/// empty), against `operating`, with no verdict above `onset_rpm`.
pub fn compute(
    model: &Loaded,
    speeds_rpm: &[f64],
    dofs: &[String],
    operating: Operating,
    onset_rpm: Option<f64>,
) -> Result<Unbalance> {
    let forcing = require_forcing(model)?;
    let err = |e| model.analysis_error(e);
    let speeds: Vec<f64> = speeds_rpm.iter().map(|&s| rpm_to_rad_s(s)).collect();
    let mut response = unbalance_response(model.as_dyn(), &forcing, &speeds).map_err(err)?;
    response.stability_onset_rad_s = onset_rpm.map(rpm_to_rad_s);
    let (lo, hi) = operating.rpm;
    let options = PeakOptions {
        dofs: (!dofs.is_empty()).then(|| dofs.to_vec()),
        operating_range_rad_s: Some((rpm_to_rad_s(lo), rpm_to_rad_s(hi))),
        stability_onset_rad_s: response.stability_onset_rad_s,
        ..PeakOptions::default()
    };
    let peaks = find_peaks(model.as_dyn(), &forcing, &response, &options).map_err(err)?;
    let json = UnbalanceJson {
        model: model.label.clone(),
        speeds_rpm: response.speeds_rpm.clone(),
        speeds_rad_s: response.speeds_rad_s.clone(),
        forcing: forcing.clone(),
        operating_range_rpm: operating.rpm,
        operating_range_is_default: operating.is_default,
        operating_range_source: operating.source,
        declared_operating_range_rpm: operating.declared,
        resonance_speeds_rpm: response.resonance_speeds_rpm.clone(),
        stability_onset_rpm: onset_rpm,
        stability_note: onset_rpm.map(stability_note),
        dofs: response
            .dofs
            .iter()
            .filter(|d| dofs.is_empty() || dofs.contains(&d.dof))
            .map(|d| DofJson {
                dof: d.dof.clone(),
                unit: unit_of(model, &d.dof).to_string(),
                amplitude: d.amplitude.clone(),
                phase_deg: d.phase_deg.clone(),
            })
            .collect(),
        peaks: peaks.iter().map(|p| peak_json(model, p)).collect(),
    };
    Ok(Unbalance {
        forcing,
        response,
        peaks,
        json,
    })
}

fn peak_json(model: &Loaded, p: &ResponsePeak) -> PeakJson {
    PeakJson {
        dof: p.dof.clone(),
        unit: unit_of(model, &p.dof).to_string(),
        rpm: p.speed_rpm,
        rad_s: p.speed_rad_s,
        amplitude: p.amplitude,
        phase_deg: p.phase_deg,
        half_power_rpm: p.half_power_rpm,
        amplification_factor: p.amplification_factor,
        amplification_factor_note: p.amplification_factor_note.clone(),
        critically_damped: p.critically_damped,
        resonance: p.resonance,
        above_stability_onset: p.above_stability_onset,
        separation_margin: p.separation_margin,
        separation_margin_required: p.separation_margin_required,
        separation_margin_reason: p.separation_margin_reason.clone(),
    }
}

/// The stability onset (rpm) over `d`, if the rotor is unstable somewhere in it.
pub fn onset_rpm(
    model: &Loaded,
    d: &mut rotorgen::analysis::CampbellDiagram,
) -> Result<Option<f64>> {
    Ok(crate::commands::campbell::stability(model, d)?.onset_rpm)
}

/// The speeds of `spec` refined around the 1X critical speeds of diagram `d` (±4 %, 121
/// more points each), so that sharp peaks show in the plots.
pub fn refined(
    model: &Loaded,
    spec: &SpeedSpec,
    d: &rotorgen::analysis::CampbellDiagram,
) -> Result<Vec<f64>> {
    let c = crate::commands::campbell::criticals(model, d, &[1.0])?;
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
/// A critically damped peak requires no margin ("none"); above the stability onset there is
/// no verdict ("unstable").
pub fn peak_rows(peaks: &[PeakJson], fails: &str) -> Vec<Vec<String>> {
    peaks
        .iter()
        .map(|p| {
            let sm = p.separation_margin.as_ref();
            let required = match (sm, p.separation_margin_required) {
                (None, _) => "-".to_string(),
                _ if p.above_stability_onset => "-".to_string(),
                (Some(_), Some(r)) => format!("{r:.1}"),
                (Some(_), None) => "none".to_string(),
            };
            let meets = match sm {
                None => "-".to_string(),
                Some(_) if p.above_stability_onset => "unstable".to_string(),
                Some(s) if s.meets => "yes".to_string(),
                Some(_) => fails.to_string(),
            };
            vec![
                p.dof.clone(),
                output::num(p.rpm),
                if p.resonance {
                    "unbounded".to_string()
                } else {
                    amplitude_text(&p.unit, p.amplitude)
                },
                if p.phase_deg.is_finite() {
                    format!("{:.1}", p.phase_deg)
                } else {
                    "-".to_string()
                },
                match (p.amplification_factor, p.resonance, p.critically_damped) {
                    (Some(a), _, _) => format!("{a:.2}"),
                    (None, true, _) => "∞".to_string(),
                    (None, false, true) => "- (crit. damped)".to_string(),
                    (None, false, false) => "-".to_string(),
                },
                sm.map_or("-".into(), |s| format!("{:.1}", s.actual_percent)),
                required,
                meets,
            ]
        })
        .collect()
}

/// The notes under a peak table: the AF/SM rule, and the unstable range.
pub fn peak_notes(j: &UnbalanceJson) -> Vec<String> {
    let mut notes = vec![format!(
        "separation margins against {}; AF < 2.5 or no half-power points: critically damped, no margin required; otherwise min(16, 17(1 − 1/(AF − 1.5))) % below and min(26, 10 + 17(1 − 1/(AF − 1.5))) % above the range (API 617)",
        Operating::of(j).text()
    )];
    if !j.resonance_speeds_rpm.is_empty() {
        notes.push(format!(
            "resonance at {} rpm: the dynamic stiffness is singular there (an undamped mode met exactly), the response is unbounded; those speeds are left out of the sweep",
            j.resonance_speeds_rpm
                .iter()
                .map(|&r| output::num(r))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    if let Some(n) = &j.stability_note {
        notes.push(n.clone());
    }
    notes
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
    svg: Option<(&Path, bool)>,
    json: bool,
) -> Result<String> {
    let dofs = match dofs {
        Some(d) => parse_dofs(d, model)?,
        None => Vec::new(),
    };
    let spec = speeds_or_default(model, speeds, DEFAULT_COUNT)?;
    let operating = Operating::resolve(operating, model.as_dyn().operating_range_rpm(), &spec)?;
    let mut d = crate::commands::campbell::diagram(model, &spec)?;
    let speeds_rpm = match speeds {
        Some(_) => spec.rpm(),
        None => refined(model, &spec, &d)?,
    };
    let onset = onset_rpm(model, &mut d)?;
    let u = compute(model, &speeds_rpm, &dofs, operating, onset)?;
    if let Some((path, log_amplitude)) = svg {
        let plot_dofs = if dofs.is_empty() {
            default_plot_dofs(model, &u.response)
        } else {
            dofs.clone()
        };
        let refs: Vec<&str> = plot_dofs.iter().map(String::as_str).collect();
        let options = plot::BodeOptions {
            log_amplitude,
            critical_speeds_rpm: crate::commands::campbell::criticals(model, &d, &[1.0])?
                .iter()
                .map(|c| c.speed_rpm)
                .collect(),
            operating_range_rpm: Some(operating.rpm),
        };
        let s = plot::bode_svg_with(&u.response, &refs, &options)
            .map_err(|e| model.analysis_error(e))?;
        write_file(path, &s)?;
    }
    let svg = svg.map(|(p, _)| p);
    if json {
        return Ok(output::json(&u.json));
    }
    let j = &u.json;
    let mut out = format!(
        "{}: unbalance response, {} speeds from {} to {} rpm{}; separation margins against {}\n",
        model.label,
        j.speeds_rpm.len(),
        spec.start_rpm,
        spec.stop_rpm,
        if speeds.is_none() {
            " (refined around the 1X critical speeds)"
        } else {
            ""
        },
        operating.text()
    );
    if let Some(n) = &j.stability_note {
        out.push_str(&format!("{n}\n"));
    }
    out.push('\n');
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
                amplitude_text(&d.unit, a),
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
    for n in peak_notes(j) {
        out.push_str(&format!("note: {n}\n"));
    }
    if let Some(p) = svg {
        out.push_str(&format!("\nwrote {}\n", p.display()));
    }
    Ok(out)
}

/// Runs `rotorgen unbalance` on its parsed arguments.
pub fn run_args(a: &crate::args::UnbalanceArgs, json: bool) -> Result<String> {
    let m = crate::load(&a.model)?;
    let svg = a.svg.as_deref().map(|p| (p, a.log_amplitude));
    run(
        &m,
        a.speeds.as_deref(),
        a.dofs.as_deref(),
        a.operating_rpm.as_deref(),
        svg,
        json,
    )
}
