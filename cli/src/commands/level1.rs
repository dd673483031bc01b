//! `rotorgen level1 MODEL --speed-rpm S --at STATIONS [--qa VALUE]`: Level I stability (API
//! 617 style), the cross-coupled stiffness Q at the named stations swept to the threshold Q0
//! where the least-damped forward mode reaches log dec 0. A station or model file's
//! `[[cross_coupling]]` and `[level1]` stand in for `--at`, `--qa` and `--speed-rpm`.

use std::path::Path;

use serde::{Deserialize, Serialize};

use rotorgen::analysis::level1::{CouplingSite, Level1, Level1Options, level1, sites_at};
use rotorgen::analysis::plot;

use crate::commands::campbell::write_file;
use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;

/// The default bound of the search (N/m).
pub const DEFAULT_Q_MAX: f64 = 1.0e10;

/// The JSON of `level1`: the model's label and the runtime's [`Level1`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Level1Json {
    /// The model's label.
    pub model: String,
    /// The analysis.
    #[serde(flatten)]
    pub result: Level1,
}

/// Where Q acts, at what speed, and q_A: the command line's, else the station or model
/// file's declaration (`[[cross_coupling]]`, `[level1]`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Request<'a> {
    /// `--speed-rpm`: default `[level1].speed_rpm`, else the top of the operating range.
    pub speed_rpm: Option<f64>,
    /// `--at` (comma separated): default the file's `[[cross_coupling]]` nodes.
    pub at: Option<&'a str>,
    /// `--qa`: default `[level1].qa`.
    pub q_a: Option<f64>,
    /// `--q-max`.
    pub q_max: f64,
}

/// The Level I analysis of `model` for `req`. Stations named by `--at` share Q by weight: a
/// station rotor's disk masses at those nodes (equal shares when a node carries none), else
/// equal shares; the file's `[[cross_coupling]]` entries by their `weight`s, else the same
/// way.
pub fn analyse(model: &Loaded, req: &Request<'_>) -> Result<Level1> {
    let declared = Declared::of(model);
    let speed_rpm = match req.speed_rpm {
        Some(s) => check_speed("speed-rpm", s)?,
        None => declared.speed_rpm.ok_or_else(|| {
            CliError::Argument(
                "give --speed-rpm: the model declares no Level I speed (`[level1].speed_rpm` or `operating_range_rpm` in a station or model file)".into(),
            )
        })?,
    };
    let sites = match req.at {
        Some(at) => named_sites(model, at)?,
        None => declared_sites(model, declared.sites)?,
    };
    let opts = Level1Options {
        spin: rpm_to_rad_s(speed_rpm),
        sites,
        q_a: req.q_a.or(declared.q_a),
        q_max: req.q_max,
    };
    level1(model.as_dyn(), &opts).map_err(|e| model.analysis_error(e))
}

/// The sites of `--at`, shared by disk mass on a station rotor, else equally.
fn named_sites(model: &Loaded, at: &str) -> Result<Vec<CouplingSite>> {
    let names: Vec<&str> = at
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    let mut sites = sites_at(model.as_dyn(), &names, |_| 1.0)
        .map_err(|e| CliError::Argument(format!("--at {at}: {}", reason(&e.to_string()))))?;
    if let Some(r) = model.rotor() {
        r.share_by_disk_mass(&mut sites);
    }
    Ok(sites)
}

/// The Level I analysis a station or model file declares (`[[cross_coupling]]`, `[level1]`).
#[derive(Default)]
pub(crate) struct Declared {
    /// The `[[cross_coupling]]` sites (empty without entries).
    pub(crate) sites: Vec<CouplingSite>,
    /// `[level1].speed_rpm`, else the top of the operating range (with a declaration).
    pub(crate) speed_rpm: Option<f64>,
    /// `[level1].qa`.
    pub(crate) q_a: Option<f64>,
}

impl Declared {
    /// The declaration of `model` (none for a matrix file or a built-in without one).
    pub(crate) fn of(model: &Loaded) -> Self {
        if let Some(r) = model.rotor() {
            return Declared {
                sites: r.cross_coupling_sites(),
                speed_rpm: r.level1_speed_rpm(),
                q_a: r.level1_qa(),
            };
        }
        model.meta().map_or_else(Declared::default, |m| Declared {
            sites: m.cross_coupling_sites().to_vec(),
            speed_rpm: m.level1_speed_rpm(),
            q_a: m.level1_qa(),
        })
    }
}

/// The file's `[[cross_coupling]]` sites, which must not be empty.
fn declared_sites(model: &Loaded, sites: Vec<CouplingSite>) -> Result<Vec<CouplingSite>> {
    if sites.is_empty() {
        return Err(CliError::Argument(format!(
            "give --at: {} declares no `[[cross_coupling]]` (the stations the cross-coupling acts at)",
            model.label
        )));
    }
    Ok(sites)
}

/// An error's message without the analysis error's "invalid input: " prefix.
fn reason(text: &str) -> &str {
    text.strip_prefix("invalid input: ").unwrap_or(text)
}

/// Runs `level1`.
pub fn run(
    model: &Loaded,
    req: &Request<'_>,
    plot_path: Option<&Path>,
    json: bool,
) -> Result<String> {
    let r = analyse(model, req)?;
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

/// The fragments that word a Level I result, shared by [`summary`] and the report's summary
/// line.
#[derive(Debug, Clone, PartialEq)]
pub struct Wording {
    /// `threshold Q0 = … N/m`, or `no threshold below Q = … N/m`.
    pub threshold: String,
    /// With q_A: `q_A = … N/m` and `log dec …`.
    pub q_a: Option<(String, String)>,
    /// `, Q0/q_A = …` with q_A and a threshold, else empty.
    pub ratio: String,
}

/// The [`Wording`] of `r`.
pub fn wording(r: &Level1) -> Wording {
    let threshold = match r.threshold {
        Some(t) => format!("threshold Q0 = {} N/m", output::num(t)),
        None => format!("no threshold below Q = {} N/m", output::num(r.q_max)),
    };
    let q_a = match (r.q_a, r.log_dec_at_q_a) {
        (Some(a), Some(d)) => Some((
            format!("q_A = {} N/m", output::num(a)),
            format!("log dec {}", output::fixed(d, 4)),
        )),
        _ => None,
    };
    let ratio = match (&q_a, r.ratio) {
        (Some(_), Some(ratio)) => format!(", Q0/q_A = {}", output::fixed(ratio, 3)),
        _ => String::new(),
    };
    Wording {
        threshold,
        q_a,
        ratio,
    }
}

/// The threshold, the q_A verdict and the curve.
pub fn summary(r: &Level1) -> String {
    let w = wording(r);
    let mut out = match r.threshold {
        Some(_) => format!(
            "{} (log dec of the least-damped forward mode 0)\n",
            w.threshold
        ),
        None => format!(
            "{}: the least-damped forward mode stays damped\n",
            w.threshold
        ),
    };
    if let Some((q_a, log_dec)) = &w.q_a {
        out.push_str(&format!("{q_a}: {log_dec}{}\n", w.ratio));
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

/// Runs `rotorgen level1` on its parsed arguments.
pub fn run_args(a: &crate::args::Level1Args, json: bool) -> Result<String> {
    let m = crate::load(&a.model)?;
    let req = Request {
        speed_rpm: a.speed_rpm,
        at: a.at.as_deref(),
        q_a: a.qa,
        q_max: a.q_max,
    };
    run(&m, &req, a.plot.as_deref(), json)
}
