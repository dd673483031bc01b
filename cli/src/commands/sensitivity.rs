//! `rotorgen sensitivity MODEL --speed-rpm S [--mode K] [--parameter KEY,...]`: the exact
//! derivatives of every mode's eigenvalue, frequency and log dec with respect to every
//! parameter, ranked by their normalised effect `p·dδ/dp` on the log dec (then on the
//! frequency).
//!
//! JSON: `{"model", "speed_rpm", "speed_rad_s", "modes": [{"index", "eigenvalue": {"re",
//! "im"}, "frequency_hz", "log_dec", "differentiable", "not_differentiable", "parameters":
//! [{"parameter", "value", "d_eigenvalue": {"re", "im"}, "d_frequency_hz", "d_log_dec",
//! "normalised_d_frequency_hz", "normalised_d_log_dec", "rank"}]}]}`; derivatives per SI unit
//! of the parameter, modes in the order (and with the `index`) of `modal --json`, parameters
//! ranked (rank 1 first). A repeated eigenvalue has `"differentiable": false`, the reason in
//! `not_differentiable` and no parameters.

use serde::{Deserialize, Serialize};

use rotorgen::analysis::sensitivity::{
    ModeDerivatives, NotDifferentiable, ParamSensitivity, SensitivityAnalysis, SensitivityError,
    sensitivity_analysis,
};
use rotorgen::file_model::closest;

use crate::commands::modal::ComplexJson;
use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;

/// One parameter's effect on one mode.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ParamJson {
    /// The key, as `rotorgen params` prints it.
    pub parameter: String,
    /// Its value.
    pub value: f64,
    /// dλ/dp (1/s per unit).
    pub d_eigenvalue: ComplexJson,
    /// d(frequency)/dp (Hz per unit).
    pub d_frequency_hz: f64,
    /// d(log dec)/dp (per unit).
    pub d_log_dec: f64,
    /// p·d(frequency)/dp (Hz).
    pub normalised_d_frequency_hz: f64,
    /// p·d(log dec)/dp.
    pub normalised_d_log_dec: f64,
    /// 1 for the largest |p·dδ/dp| (ties by |p·df/dp|).
    pub rank: usize,
}

/// One mode.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ModeJson {
    /// 0-based, as in `modal --json`.
    pub index: usize,
    /// λ (1/s).
    pub eigenvalue: ComplexJson,
    /// Damped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Log dec.
    pub log_dec: f64,
    /// False for a repeated eigenvalue.
    pub differentiable: bool,
    /// Why not, when not differentiable.
    pub not_differentiable: Option<String>,
    /// The parameters, ranked.
    pub parameters: Vec<ParamJson>,
}

/// The command's JSON.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SensitivityJson {
    /// The model's label.
    pub model: String,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Speed (rad/s).
    pub speed_rad_s: f64,
    /// The modes.
    pub modes: Vec<ModeJson>,
}

/// The sensitivities of `model` at `speed_rpm`, as JSON data (every mode and parameter).
pub fn compute(model: &Loaded, speed_rpm: f64) -> Result<SensitivityJson> {
    if model.is_matrix() {
        return Err(CliError::Unsupported(format!(
            "{}: sensitivities need a model with parameters (a built-in, a model or a station file); {} has none",
            model.label,
            model.kind_phrase()
        )));
    }
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    let spin = rpm_to_rad_s(speed_rpm);
    let s = sensitivity_analysis(model.as_dyn(), spin).map_err(|e| match e {
        SensitivityError::Analysis(a) => model.analysis_error(a),
        other => CliError::Unsupported(format!("{}: {other}", model.label)),
    })?;
    Ok(to_json(model, speed_rpm, &s))
}

fn to_json(model: &Loaded, speed_rpm: f64, s: &SensitivityAnalysis) -> SensitivityJson {
    let modes = s
        .modes
        .iter()
        .map(|m| {
            let (parameters, why) = match &m.derivatives {
                ModeDerivatives::Differentiable(p) => (ranked(p), None),
                ModeDerivatives::NotDifferentiable(why) => (Vec::new(), Some(reason(why))),
            };
            ModeJson {
                index: m.index,
                eigenvalue: ComplexJson {
                    re: m.eigenvalue.re,
                    im: m.eigenvalue.im,
                },
                frequency_hz: m.frequency_hz,
                log_dec: m.log_dec,
                differentiable: why.is_none(),
                not_differentiable: why,
                parameters,
            }
        })
        .collect();
    SensitivityJson {
        model: model.label.clone(),
        speed_rpm,
        speed_rad_s: s.speed_rad_s,
        modes,
    }
}

/// Why a mode has no derivatives, numbering modes as the tables do (1 = lowest).
fn reason(why: &NotDifferentiable) -> String {
    match why {
        NotDifferentiable::Repeated { with, relative_gap } if *relative_gap == 0.0 => format!(
            "not differentiable: a repeated eigenvalue (equal to mode {}'s)",
            with + 1
        ),
        NotDifferentiable::Repeated { with, relative_gap } => format!(
            "not differentiable: a repeated eigenvalue (mode {}'s differs by {relative_gap:.1e} relative)",
            with + 1
        ),
        NotDifferentiable::Defective => "not differentiable: a defective eigenvalue".into(),
    }
}

/// The parameters sorted by |p·dδ/dp|, then |p·df/dp|, then key (deterministic), ranked.
fn ranked(params: &[ParamSensitivity]) -> Vec<ParamJson> {
    let mut v: Vec<ParamJson> = params
        .iter()
        .map(|p| ParamJson {
            parameter: p.parameter.clone(),
            value: p.value,
            d_eigenvalue: ComplexJson {
                re: p.d_eigenvalue.re,
                im: p.d_eigenvalue.im,
            },
            d_frequency_hz: p.d_frequency_hz,
            d_log_dec: p.d_log_dec,
            normalised_d_frequency_hz: p.normalised_d_frequency_hz,
            normalised_d_log_dec: p.normalised_d_log_dec,
            rank: 0,
        })
        .collect();
    v.sort_by(|a, b| {
        let key = |p: &ParamJson| {
            (
                p.normalised_d_log_dec.abs(),
                p.normalised_d_frequency_hz.abs(),
            )
        };
        let (ka, kb) = (key(a), key(b));
        kb.0.total_cmp(&ka.0)
            .then(kb.1.total_cmp(&ka.1))
            .then(a.parameter.cmp(&b.parameter))
    });
    for (k, p) in v.iter_mut().enumerate() {
        p.rank = k + 1;
    }
    v
}

/// Keeps mode `mode` (1-based, as the `modal` table numbers them) only; out of range is an
/// error naming the nearest valid number.
fn select_mode(j: &mut SensitivityJson, mode: usize) -> Result<()> {
    let n = j.modes.len();
    if mode == 0 || mode > n {
        let nearest = mode.clamp(1, n.max(1));
        let hint = if n == 0 {
            "the model has no modes at this speed".to_string()
        } else {
            format!("the model has modes 1 to {n} at this speed; did you mean --mode {nearest}?")
        };
        return Err(CliError::Argument(format!(
            "--mode {mode}: no such mode: {hint}"
        )));
    }
    j.modes = vec![j.modes.swap_remove(mode - 1)];
    Ok(())
}

/// Keeps only the parameters in the comma-separated `list`; an unknown key is an error that
/// suggests the closest.
fn select_params(j: &mut SensitivityJson, known: &[String], list: &str) -> Result<()> {
    let wanted: Vec<&str> = list
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    for w in &wanted {
        if !known.iter().any(|k| k == w) {
            let hint = match closest(w, known.iter().map(String::as_str)) {
                Some(k) => format!("; did you mean `{k}`?"),
                None => format!("; the parameters are: {}", known.join(", ")),
            };
            return Err(CliError::Argument(format!(
                "--parameter: unknown parameter `{w}`{hint}"
            )));
        }
    }
    for m in &mut j.modes {
        m.parameters
            .retain(|p| wanted.contains(&p.parameter.as_str()));
    }
    Ok(())
}

/// Runs the command.
pub fn run(
    model: &Loaded,
    speed_rpm: f64,
    mode: Option<usize>,
    parameters: Option<&str>,
    json: bool,
) -> Result<String> {
    let mut j = compute(model, speed_rpm)?;
    if let Some(list) = parameters {
        let mut known: Vec<String> = model.params().into_iter().map(|p| p.key).collect();
        let computed = j.modes.iter().flat_map(|m| m.parameters.iter());
        for p in computed {
            if !known.contains(&p.parameter) {
                known.push(p.parameter.clone());
            }
        }
        select_params(&mut j, &known, list)?;
    }
    if let Some(k) = mode {
        select_mode(&mut j, k)?;
    }
    if json {
        return Ok(output::json(&j));
    }
    Ok(text(&j))
}

/// The human output: per mode, the parameters ranked.
pub fn text(j: &SensitivityJson) -> String {
    let mut out = format!(
        "{} at {} rpm ({} rad/s): parameter sensitivities of {} modes, ranked by p·dδ/dp (the change of log dec for +100 % of p, to first order)\n",
        j.model,
        j.speed_rpm,
        output::num(j.speed_rad_s),
        j.modes.len()
    );
    for m in &j.modes {
        out.push_str(&format!(
            "\nmode {}: {} Hz, log dec {} (λ = {} {} {}i 1/s)\n",
            m.index + 1,
            output::num(m.frequency_hz),
            output::num(m.log_dec),
            output::num(m.eigenvalue.re),
            if m.eigenvalue.im < 0.0 { "-" } else { "+" },
            output::num(m.eigenvalue.im.abs())
        ));
        if let Some(why) = &m.not_differentiable {
            out.push_str(&format!("  {why}\n"));
            continue;
        }
        let (moving, still): (Vec<&ParamJson>, Vec<&ParamJson>) = m
            .parameters
            .iter()
            .partition(|p| p.d_eigenvalue.re != 0.0 || p.d_eigenvalue.im != 0.0);
        out.push_str(&output::table(&HEADERS, &rows(&moving)));
        if !still.is_empty() {
            let names: Vec<&str> = still.iter().map(|p| p.parameter.as_str()).collect();
            out.push_str(&format!("no effect: {}\n", names.join(", ")));
        }
    }
    out
}

const HEADERS: [&str; 7] = [
    "rank",
    "parameter",
    "value",
    "p·dδ/dp",
    "p·df/dp (Hz)",
    "dδ/dp",
    "df/dp (Hz)",
];

fn rows(params: &[&ParamJson]) -> Vec<Vec<String>> {
    params
        .iter()
        .map(|p| {
            vec![
                p.rank.to_string(),
                p.parameter.clone(),
                output::num(p.value),
                output::num(p.normalised_d_log_dec),
                output::num(p.normalised_d_frequency_hz),
                output::num(p.d_log_dec),
                output::num(p.d_frequency_hz),
            ]
        })
        .collect()
}

/// Runs `rotorgen sensitivity` on its parsed arguments.
pub fn run_args(a: &crate::args::SensitivityArgs, json: bool) -> Result<String> {
    let m = crate::load(&a.model)?;
    run(&m, a.speed_rpm, a.mode, a.parameter.as_deref(), json)
}
