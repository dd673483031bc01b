//! `rotorgen matrices MODEL --speed-rpm S`: the numeric M, C_b, G, K and C = C_b + ΩG.

use serde::Serialize;

use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::Result;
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
