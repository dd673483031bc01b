//! `rotorgen ucs MODEL [--stiffness LO:HI:N]`: the undamped critical speed map (every bearing
//! an isotropic spring k, the synchronous critical speeds against k), as a table, JSON and an
//! SVG on log–log axes.

use std::path::Path;

use serde::{Deserialize, Serialize};

use rotorgen::analysis::plot;
use rotorgen::analysis::ucs::{BearingCurve, SHOWN, StiffnessRange, UcsMap, ucs_map};
use rotorgen::analysis::whirl::WhirlDirection;

use crate::commands::campbell::write_file;
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output::{self, whirl_name};

/// The default stiffness range: 1e5 to 1e10 N/m, 51 values.
pub const DEFAULT_STIFFNESS: &str = "1e5:1e10:51";

/// The JSON of `ucs`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct UcsJson {
    /// The model's label.
    pub model: String,
    /// The bearing stiffnesses (N/m), log-spaced.
    pub stiffness_n_per_m: Vec<f64>,
    /// For each stiffness, the synchronous critical speeds (rpm), ascending.
    pub critical_speeds_rpm: Vec<Vec<f64>>,
    /// For each stiffness, the whirl of each critical speed (`forward`, `backward`, ...).
    pub whirl: Vec<Vec<WhirlDirection>>,
    /// The model's real bearings: kxx and kyy over speed.
    pub bearings: Vec<BearingCurve>,
}

/// Parses `LO:HI:N` (N/m), checked positive and increasing.
pub fn parse_stiffness(text: &str) -> Result<StiffnessRange> {
    let bad = |why: String| CliError::Argument(format!("--stiffness {text}: {why}"));
    let parts: Vec<&str> = text.split(':').collect();
    let [lo, hi, n] = parts.as_slice() else {
        return Err(bad(
            "expected LO:HI:COUNT in N/m, such as 1e5:1e10:51".into()
        ));
    };
    let num = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| bad(format!("`{s}` is not a number")))
    };
    let count = n
        .trim()
        .parse::<usize>()
        .map_err(|_| bad(format!("`{n}` is not a count")))?;
    StiffnessRange::new(num(lo)?, num(hi)?, count).map_err(|e| {
        let why = e.to_string();
        bad(why
            .rsplit_once(": ")
            .map_or(why.clone(), |(_, w)| w.to_string()))
    })
}

/// The map of `model` over `stiffness` (`LO:HI:N`).
pub fn map(model: &Loaded, stiffness: &str) -> Result<UcsMap> {
    let range = parse_stiffness(stiffness)?;
    ucs_map(model.as_dyn(), &range).map_err(|e| model.analysis_error(e))
}

/// Runs `ucs`.
pub fn run(
    model: &Loaded,
    stiffness: Option<&str>,
    plot_path: Option<&Path>,
    json: bool,
) -> Result<String> {
    let m = map(model, stiffness.unwrap_or(DEFAULT_STIFFNESS))?;
    if let Some(path) = plot_path {
        let svg = plot::ucs_svg(&m).map_err(|e| model.analysis_error(e))?;
        write_file(path, &svg)?;
    }
    if json {
        return Ok(output::json(&to_json(model, &m)));
    }
    let mut out = format!(
        "{}: undamped critical speed map, every bearing an isotropic spring k ({} bearings), {} stiffnesses\n\n",
        model.label,
        m.bearings.len(),
        m.stiffness_n_per_m.len()
    );
    out.push_str(&table(&m));
    if let Some(p) = plot_path {
        out.push_str(&format!("\nwrote {}\n", p.display()));
    }
    Ok(out)
}

/// The JSON of a map.
pub fn to_json(model: &Loaded, m: &UcsMap) -> UcsJson {
    UcsJson {
        model: model.label.clone(),
        stiffness_n_per_m: m.stiffness_n_per_m.clone(),
        critical_speeds_rpm: m.critical_speeds_rpm.clone(),
        whirl: m.whirl.clone(),
        bearings: m.bearings.clone(),
    }
}

/// The lowest [`SHOWN`] critical speeds per stiffness, each with its whirl.
pub fn table(m: &UcsMap) -> String {
    let mut headers = vec!["k (N/m)".to_string()];
    headers.extend((1..=SHOWN).map(|j| format!("critical {j} (rpm)")));
    let rows: Vec<Vec<String>> = m
        .stiffness_n_per_m
        .iter()
        .zip(m.critical_speeds_rpm.iter().zip(&m.whirl))
        .map(|(k, (s, w))| {
            let mut row = vec![output::num(*k)];
            row.extend((0..SHOWN).map(|j| match (s.get(j), w.get(j)) {
                (Some(v), Some(d)) => format!("{} {}", output::fixed(*v, 0), whirl_name(*d)),
                _ => "-".into(),
            }));
            row
        })
        .collect();
    let headers: Vec<&str> = headers.iter().map(String::as_str).collect();
    output::table(&headers, &rows)
}
