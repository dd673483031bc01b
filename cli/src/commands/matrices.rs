//! `rotorgen matrices MODEL --speed-rpm S`: the numeric M, C_b, G, K and C = C_b + ΩG.

use serde::Serialize;

use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;

#[derive(Serialize)]
struct Json {
    model: String,
    speed_rpm: f64,
    speed_rad_s: f64,
    dofs: Vec<String>,
    #[serde(rename = "M")]
    mass: Vec<Vec<f64>>,
    #[serde(rename = "C_b")]
    damping: Vec<Vec<f64>>,
    #[serde(rename = "G")]
    gyroscopic: Vec<Vec<f64>>,
    #[serde(rename = "K")]
    stiffness: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    damping_at: Vec<Vec<f64>>,
}

/// Runs the command.
pub fn run(model: &Loaded, speed_rpm: f64, json: bool) -> Result<String> {
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    let spin = rpm_to_rad_s(speed_rpm);
    let m = model.matrices_at(spin)?;
    let c = m.damping_at(spin);
    let dofs = model.dofs();
    if json {
        return Ok(output::json(&Json {
            model: model.label.clone(),
            speed_rpm,
            speed_rad_s: spin,
            dofs,
            mass: output::rows(&m.mass),
            damping: output::rows(&m.damping),
            gyroscopic: output::rows(&m.gyroscopic),
            stiffness: output::rows(&m.stiffness),
            damping_at: output::rows(&c),
        }));
    }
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
    Ok(mm)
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
