//! One module per command; each returns the text for stdout.

pub mod campbell;
pub mod element;
pub mod equations;
pub mod generated;
pub mod import;
pub mod level1;
pub mod matrices;
pub mod modal;
pub mod models;
pub mod params;
pub mod report;
pub mod sensitivity;
pub mod static_load;
pub mod station;
pub mod time;
pub mod ucs;
pub mod unbalance;

use crate::error::{CliError, Result};

/// rpm → rad/s.
pub fn rpm_to_rad_s(rpm: f64) -> f64 {
    rotorgen::analysis::rpm_to_rad_s(rpm)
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

/// Prints a warning on standard error (the output itself stays on standard output).
pub fn warn(message: &str) {
    eprintln!("warning: {message}");
}

/// Makes sure `--out DIR` is, or can be made, a writable directory; the error names `--out`
/// and says what is wrong.
pub fn prepare_out_dir(dir: &std::path::Path) -> Result<()> {
    let bad = |what: String| CliError::Argument(format!("--out {}: {what}", dir.display()));
    if dir.exists() && !dir.is_dir() {
        return Err(bad(
            "is a file, not a directory; give a directory for the report (created if needed)"
                .into(),
        ));
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| bad(format!("cannot create the directory ({})", io_reason(&e))))?;
    let probe = dir.join(".rotorgen-write-check");
    std::fs::write(&probe, b"")
        .map_err(|e| bad(format!("cannot write in the directory ({})", io_reason(&e))))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// An I/O error's reason without the OS error number ("Permission denied").
pub fn io_reason(e: &std::io::Error) -> String {
    let s = e.to_string();
    match s.find(" (os error") {
        Some(i) => s[..i].to_string(),
        None => s,
    }
}
