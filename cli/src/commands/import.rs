//! `rotorgen import FILE.toml --out station.toml`: a rotor saved by ROSS (`Rotor.save`)
//! written as a station file. The rotor is validated first, and the written file is read back
//! and checked to give the same rotor before the command reports success.

use std::path::Path;

use rotorgen::rotor::{FileKind, file_kind, load_ross_file, load_station_file, station_toml};

use crate::error::{CliError, Result};
use crate::output;

/// Runs the command: reads `file`, writes `out` (replacing it), returns the summary.
pub fn run(file: &Path, out: &Path, json: bool) -> Result<String> {
    let label = file.display().to_string();
    let text = std::fs::read_to_string(file).map_err(|e| CliError::io(&label, e))?;
    if file_kind(&text) != FileKind::Ross {
        return Err(CliError::Unsupported(format!(
            "{label}: not a ROSS rotor file (it has no top-level `ross_version`); `import` reads files written by ROSS's `Rotor.save`"
        )));
    }
    let rotor = load_ross_file(&label, &text)?;
    let header = format!(
        "Station rotor imported by `rotorgen import` from the ROSS file {label}.\n\
         Node positions (m): {}",
        rotor
            .node_positions()
            .iter()
            .map(|z| z.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    let written = station_toml(rotor.spec(), &header)
        .map_err(|e| CliError::Unsupported(format!("{label}: {e}")))?;
    let out_label = out.display().to_string();
    // The station file must read back to the very same rotor.
    let again = load_station_file(&out_label, &written)?;
    if again.spec() != rotor.spec() {
        return Err(CliError::Unsupported(format!(
            "{label}: the station file written would not read back to the same rotor (a bug)"
        )));
    }
    std::fs::write(out, &written).map_err(|e| CliError::io(&out_label, e))?;
    let spec = rotor.spec();
    let counts = [
        ("nodes", rotor.node_count()),
        ("shaft_elements", spec.shaft.len()),
        ("materials", spec.materials.len()),
        ("disks", spec.disks.len()),
        ("bearings", spec.bearings.len()),
    ];
    if json {
        let mut v = serde_json::json!({
            "source": label,
            "written": out_label,
            "name": rotor.name(),
        });
        for (key, n) in counts {
            v[key] = n.into();
        }
        return Ok(output::json(&v));
    }
    let summary: Vec<String> = counts
        .iter()
        .map(|(k, n)| format!("{k} {n}").replace('_', " "))
        .collect();
    Ok(format!(
        "wrote {out_label}: station rotor `{}` from the ROSS file {label} ({})\n",
        rotor.name(),
        summary.join(", ")
    ))
}
