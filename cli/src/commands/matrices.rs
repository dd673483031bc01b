//! `rotorgen matrices MODEL --speed-rpm S`: the numeric M, C_b, G, K and C = C_b + ΩG.

use serde::{Deserialize, Serialize};

use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;

/// The result of `matrices --json`: each matrix a list of rows.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MatricesJson {
    /// The model's label.
    pub model: String,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Speed (rad/s).
    pub speed_rad_s: f64,
    /// Coordinate names (the rows and columns).
    pub dofs: Vec<String>,
    /// M.
    #[serde(rename = "M")]
    pub mass: Vec<Vec<f64>>,
    /// C_b.
    #[serde(rename = "C_b")]
    pub damping: Vec<Vec<f64>>,
    /// G.
    #[serde(rename = "G")]
    pub gyroscopic: Vec<Vec<f64>>,
    /// K.
    #[serde(rename = "K")]
    pub stiffness: Vec<Vec<f64>>,
    /// C = C_b + Ω G.
    #[serde(rename = "C")]
    pub damping_at: Vec<Vec<f64>>,
}

/// The JSON form of the matrices `m` of `model` at `speed_rpm`.
pub fn to_json(model: &Loaded, speed_rpm: f64, m: &rotorgen::SystemMatrices) -> MatricesJson {
    let spin = rpm_to_rad_s(speed_rpm);
    MatricesJson {
        model: model.label.clone(),
        speed_rpm,
        speed_rad_s: spin,
        dofs: model.dofs(),
        mass: output::rows(&m.mass),
        damping: output::rows(&m.damping),
        gyroscopic: output::rows(&m.gyroscopic),
        stiffness: output::rows(&m.stiffness),
        damping_at: output::rows(&m.damping_at(spin)),
    }
}

/// Runs the command.
pub fn run(model: &Loaded, speed_rpm: f64, json: bool) -> Result<String> {
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    let spin = rpm_to_rad_s(speed_rpm);
    let m = model.matrices_at(spin)?;
    if json {
        return Ok(output::json(&to_json(model, speed_rpm, &m)));
    }
    let c = m.damping_at(spin);
    let dofs = model.dofs();
    let mut out = format!(
        "{} at {speed_rpm} rpm ({} rad/s)\n",
        model.label,
        output::num(spin)
    );
    for (label, mat) in [
        ("M", &m.mass),
        ("C_b", &m.damping),
        ("G", &m.gyroscopic),
        ("K", &m.stiffness),
        ("C = C_b + Ω G", &c),
    ] {
        out.push_str(&format!("\n{label}\n"));
        out.push_str(&output::matrix(mat, &dofs));
    }
    Ok(out)
}

/// The model as a matrix model (M, C_b, G, K at `speed_rpm`, the station positions where the
/// matrix model's stations, detected from the names, are the model's, and the unbalance).
pub fn matrix_model(model: &Loaded, speed_rpm: f64) -> Result<rotorgen::analysis::MatrixModel> {
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    let m = model.matrices_at(rpm_to_rad_s(speed_rpm))?;
    let err = |e| model.analysis_error(e);
    let mut mm = rotorgen::analysis::MatrixModel::new(
        model.dofs(),
        m.mass,
        m.damping,
        m.gyroscopic,
        m.stiffness,
    )
    .map_err(err)?;
    let dofs = model.dofs();
    let angles: Vec<&str> = (model.as_dyn().angular_dofs().into_iter())
        .filter_map(|i| dofs.get(i).map(String::as_str))
        .collect();
    mm = mm.with_angles(&angles).map_err(err)?;
    let declared = model.stations();
    let positions: Option<Vec<f64>> = rotorgen::DynMatrices::stations(&mm)
        .iter()
        .map(|s| {
            declared
                .iter()
                .find(|d| d.x == s.x && d.y == s.y)
                .and_then(|d| d.position)
                .map(|z| z + 0.0) // no -0
        })
        .collect();
    if let Some(p) = positions.filter(|p| !p.is_empty()) {
        mm = mm.with_station_positions(&p).map_err(err)?;
    }
    if let Some(f) = model.forcing() {
        mm = mm.with_unbalance(f);
    }
    let d = model.as_dyn();
    mm.with_metadata(rotorgen::ModelMetadata {
        description: d.description(),
        speed_range_rpm: d.speed_range_rpm(),
        operating_range_rpm: d.operating_range_rpm(),
    })
    .map_err(err)
}

/// The speeds (rad/s) of a station rotor's bearing tables inside its speed limits, sorted,
/// without duplicates.
fn table_speeds(rotor: &rotorgen::rotor::Rotor) -> Vec<f64> {
    let mut v: Vec<f64> = rotor
        .spec()
        .bearings
        .iter()
        .flat_map(|b| {
            let rpm = b.speeds_rpm.iter().flatten().map(|&s| rpm_to_rad_s(s));
            rpm.chain(b.speeds_rad_s.iter().flatten().copied())
        })
        .collect();
    if let Some((lo, hi)) = rotorgen::DynMatrices::speed_limits(rotor) {
        v.retain(|&s| s >= lo && s <= hi);
    }
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs().max(1.0));
    v
}

/// A station rotor with bearing tables as a matrix model with a speed table: K and C_b at
/// every speed of its tables inside its range, linear in between (the station file's own
/// interpolation passes through the same points; between them a pchip table differs).
fn station_table_model(
    model: &Loaded,
    rotor: &rotorgen::rotor::Rotor,
    speed_rpm: f64,
) -> Result<rotorgen::analysis::MatrixModel> {
    let speeds = table_speeds(rotor);
    let mut stiffness = Vec::with_capacity(speeds.len());
    let mut damping = Vec::with_capacity(speeds.len());
    for &s in &speeds {
        let m = model.matrices_at(s)?;
        stiffness.push(m.stiffness);
        damping.push(m.damping);
    }
    matrix_model(model, speed_rpm)?
        .with_speed_table(speeds, Some(stiffness), Some(damping))
        .map_err(|e| model.analysis_error(e))
}

/// Writes the model as a matrix file: M, C_b, G, K at `speed_rpm`; for a station rotor with
/// bearing tables, with a speed table at the tables' speeds.
pub fn export(model: &Loaded, speed_rpm: f64, path: &std::path::Path) -> Result<()> {
    if path.extension().and_then(|e| e.to_str()) != Some("json") {
        return Err(CliError::Argument(format!(
            "--export {}: a matrix file is JSON; name it `.json` (a `.toml` MODEL is a model file)",
            path.display()
        )));
    }
    let mm = match model.rotor() {
        Some(r) if model.as_dyn().speed_dependent() => station_table_model(model, r, speed_rpm)?,
        _ => matrix_model(model, speed_rpm)?,
    };
    let text = mm.to_json_string().map_err(|e| model.analysis_error(e))?;
    let text = serde_json::from_str::<serde_json::Value>(&text)
        .map(|v| output::json_rows(&v))
        .unwrap_or(text);
    if rotorgen::DynMatrices::speed_dependent(&mm) != model.as_dyn().speed_dependent() {
        return Err(CliError::Unsupported(format!(
            "{}: its matrices depend on the speed; a matrix file of one speed would not be the same model",
            model.label
        )));
    }
    std::fs::write(path, text).map_err(|e| CliError::io(path.display(), e))
}

/// Runs `rotorgen matrices` on its parsed arguments.
pub fn run_args(a: &crate::args::MatricesArgs, json: bool) -> Result<String> {
    let m = crate::load(&a.model)?;
    let speed_rpm = crate::sweep::speed_or_default(&m, a.speed_rpm);
    if let Some(path) = &a.export {
        export(&m, speed_rpm, path)?;
    }
    run(&m, speed_rpm, json)
}
