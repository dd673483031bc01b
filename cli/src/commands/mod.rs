//! One module per command; each returns the text for stdout.

pub mod campbell;
pub mod element;
pub mod equations;
pub mod generated;
pub mod import;
pub mod matrices;
pub mod modal;
pub mod models;
pub mod params;
pub mod report;
pub mod station;
pub mod time;
pub mod unbalance;

use crate::error::{CliError, Result};

/// rpm → rad/s.
pub fn rpm_to_rad_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::PI / 30.0
}

/// Checks a speed given on the command line.
pub fn check_speed(name: &str, rpm: f64) -> Result<f64> {
    if rpm.is_finite() {
        Ok(rpm)
    } else {
        Err(CliError::Argument(format!(
            "--{name}: the speed must be a finite number of rpm, got {rpm}"
        )))
    }
}
