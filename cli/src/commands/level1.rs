//! `rotorgen level1 MODEL --speed-rpm S --at STATIONS [--qa VALUE]`: Level I stability (API
//! 617 style), the cross-coupled stiffness Q at the named stations swept to the threshold Q0
//! where the least-damped forward mode reaches log dec 0.

use std::path::Path;

use serde::Serialize;

use rotorgen::analysis::Station;
use rotorgen::analysis::level1::{Level1, Level1Options, level1, sites_at};
use rotorgen::analysis::plot;

use crate::commands::campbell::write_file;
use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;

/// The default bound of the search (N/m).
pub const DEFAULT_Q_MAX: f64 = 1.0e10;

/// The anticipated cross-coupling q_A and the bound of the search (N/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coupling {
    /// q_A, if given.
    pub q_a: Option<f64>,
    /// The largest Q searched.
    pub q_max: f64,
}

/// The JSON of `level1`: the model's label and the runtime's [`Level1`].
#[derive(Debug, Clone, Serialize)]
pub struct Level1Json {
    /// The model's label.
    pub model: String,
    /// The analysis.
    #[serde(flatten)]
    pub result: Level1,
}

/// The Level I analysis of `model` at `speed_rpm` with Q at the stations `at` (comma
/// separated), shared by weight: a station rotor's disk masses at those nodes (equal shares
/// when a node carries none), else equal shares.
pub fn analyse(
    model: &Loaded,
    speed_rpm: f64,
    at: &str,
    q_a: Option<f64>,
    q_max: f64,
) -> Result<Level1> {
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    let names: Vec<&str> = at
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    let weight = |s: &Station| disk_mass(model, s).unwrap_or(1.0);
    let sites = sites_at(model.as_dyn(), &names, weight)
        .map_err(|e| CliError::Argument(format!("--at {at}: {}", reason(&e.to_string()))))?;
    let equal = sites
        .iter()
        .any(|s| disk_mass_of_name(model, &s.station).is_none());
    let sites = if equal {
        sites
            .into_iter()
            .map(|s| rotorgen::analysis::level1::CouplingSite { weight: 1.0, ..s })
            .collect()
    } else {
        sites
    };
    let opts = Level1Options {
        spin: rpm_to_rad_s(speed_rpm),
        sites,
        q_a,
        q_max,
    };
    level1(model.as_dyn(), &opts).map_err(|e| model.analysis_error(e))
}

/// An error's message without the analysis error's "invalid input: " prefix.
fn reason(text: &str) -> &str {
    text.strip_prefix("invalid input: ").unwrap_or(text)
}

/// The total disk mass at a station rotor's node `s` (None without disks there).
fn disk_mass(model: &Loaded, s: &Station) -> Option<f64> {
    disk_mass_of_name(model, &s.name)
}

fn disk_mass_of_name(model: &Loaded, name: &str) -> Option<f64> {
    let r = model.rotor()?;
    let n: usize = name.parse().ok()?;
    let m: f64 = r
        .spec()
        .disks
        .iter()
        .filter(|d| d.n == n)
        .map(|d| d.m)
        .sum();
    (m > 0.0).then_some(m)
}

/// Runs `level1`.
pub fn run(
    model: &Loaded,
    speed_rpm: f64,
    at: &str,
    q: Coupling,
    plot_path: Option<&Path>,
    json: bool,
) -> Result<String> {
    let r = analyse(model, speed_rpm, at, q.q_a, q.q_max)?;
    if let Some(p) = plot_path {
        let svg = plot::level1_svg(&r).map_err(|e| model.analysis_error(e))?;
        write_file(p, &svg)?;
    }
    if json {
        return Ok(output::json(&Level1Json {
            model: model.label.clone(),
            result: r,
        }));
    }
    let mut out = format!(
        "{}: Level I stability at {} rpm, cross-coupling at {}\n\n",
        model.label,
        output::num(r.speed_rpm),
        r.sites
            .iter()
            .map(|s| format!(
                "station {} (share {})",
                s.station,
                output::fixed(share(&r, s.weight), 3)
            ))
            .collect::<Vec<_>>()
            .join(", ")
    );
    out.push_str(&summary(&r));
    if let Some(p) = plot_path {
        out.push_str(&format!("\nwrote {}\n", p.display()));
    }
    Ok(out)
}

fn share(r: &Level1, w: f64) -> f64 {
    w / r.sites.iter().map(|s| s.weight).sum::<f64>()
}

/// The threshold, the q_A verdict and the curve.
pub fn summary(r: &Level1) -> String {
    let mut out = match r.threshold {
        Some(t) => format!(
            "threshold Q0 = {} N/m (log dec of the least-damped forward mode 0)\n",
            output::num(t)
        ),
        None => format!(
            "no threshold below Q = {} N/m: the least-damped forward mode stays damped\n",
            output::num(r.q_max)
        ),
    };
    if let (Some(a), Some(d)) = (r.q_a, r.log_dec_at_q_a) {
        out.push_str(&format!(
            "q_A = {} N/m: log dec {}",
            output::num(a),
            output::fixed(d, 4)
        ));
        if let Some(ratio) = r.ratio {
            out.push_str(&format!(", Q0/q_A = {}", output::fixed(ratio, 3)));
        }
        out.push('\n');
    }
    out.push('\n');
    let rows: Vec<Vec<String>> = r
        .curve
        .iter()
        .map(|p| {
            vec![
                output::num(p.q),
                output::fixed(p.log_dec, 4),
                output::fixed(p.frequency_hz, 2),
            ]
        })
        .collect();
    out.push_str(&output::table(
        &["Q (N/m)", "log dec", "frequency (Hz)"],
        &rows,
    ));
    out
}
