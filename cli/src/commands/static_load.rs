//! `rotorgen static MODEL [--speed-rpm S] [--gravity G]`: deflection under gravity (along
//! −y), the bearings' reactions, and along a station rotor's shaft the shear force and
//! bending moment.

use std::path::Path;

use serde::{Deserialize, Serialize};

use rotorgen::analysis::static_load::{StaticLoad, rotor_static_load, static_load};

use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;

/// The JSON of `static`: the model's label and the runtime's [`StaticLoad`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StaticJson {
    /// The model's label.
    pub model: String,
    /// The analysis.
    #[serde(flatten)]
    pub result: StaticLoad,
}

/// The static analysis of `model` at `speed_rpm` under `gravity` (m/s², along −y).
pub fn analyse(model: &Loaded, speed_rpm: f64, gravity: f64) -> Result<StaticLoad> {
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    if !gravity.is_finite() {
        return Err(CliError::Argument(format!(
            "--gravity {gravity}: gravity must be a finite number of m/s²"
        )));
    }
    let spin = rpm_to_rad_s(speed_rpm);
    let r = match model.rotor() {
        Some(rotor) => rotor_static_load(rotor, spin, gravity),
        None => static_load(model.as_dyn(), spin, gravity),
    };
    r.map_err(|e| model.analysis_error(e))
}

/// Runs `static`.
pub fn run(
    model: &Loaded,
    speed_rpm: f64,
    gravity: f64,
    plot_path: Option<&Path>,
    json: bool,
) -> Result<String> {
    let r = analyse(model, speed_rpm, gravity)?;
    if let Some(p) = plot_path {
        let svg = rotorgen::analysis::plot::static_svg(&r).map_err(|e| model.analysis_error(e))?;
        crate::commands::campbell::write_file(p, &svg)?;
    }
    if json {
        return Ok(output::json(&StaticJson {
            model: model.label.clone(),
            result: r,
        }));
    }
    let mut out = format!(
        "{}: static load, gravity {} m/s² along -y, bearings at {} rpm; weight {} N\n\n",
        model.label,
        output::num(r.gravity),
        output::num(r.speed_rpm),
        output::num(r.weight)
    );
    out.push_str(&tables(&r));
    if let Some(p) = plot_path {
        out.push_str(&format!("\nwrote {}\n", p.display()));
    }
    Ok(out)
}

/// The deflection, reaction and section tables.
pub fn tables(r: &StaticLoad) -> String {
    let rows: Vec<Vec<String>> = r
        .deflection
        .iter()
        .map(|d| {
            vec![
                d.station.clone(),
                d.z.map_or("-".into(), output::num),
                output::num(d.x * 1e6),
                output::num(d.y * 1e6),
            ]
        })
        .collect();
    let mut out = output::table(&["station", "z (m)", "x (µm)", "y (µm)"], &rows);
    if !r.reactions.is_empty() {
        let rows: Vec<Vec<String>> = r
            .reactions
            .iter()
            .map(|b| vec![b.name.clone(), output::num(b.fx), output::num(b.fy)])
            .collect();
        out.push_str("\nbearing forces on the shaft\n");
        out.push_str(&output::table(&["bearing", "fx (N)", "fy (N)"], &rows));
    }
    if !r.sections.is_empty() {
        let rows: Vec<Vec<String>> = r
            .sections
            .iter()
            .map(|s| {
                vec![
                    output::num(s.z),
                    output::num(s.shear),
                    output::num(s.moment),
                ]
            })
            .collect();
        out.push_str("\nshear force and bending moment (y-z plane, sagging positive), both ends of each element\n");
        out.push_str(&output::table(&["z (m)", "V (N)", "M (N m)"], &rows));
    }
    out
}

/// Runs `rotorgen static` on its parsed arguments.
pub fn run_args(a: &crate::args::StaticArgs, json: bool) -> Result<String> {
    let m = crate::load(&a.model)?;
    let speed_rpm = crate::sweep::speed_or_default(&m, a.speed_rpm);
    run(&m, speed_rpm, a.gravity, a.plot.as_deref(), json)
}
