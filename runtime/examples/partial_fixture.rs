//! Writes `runtime/tests/data/compressor_dense_modes.json`: the dense solver's lowest 14 modes
//! (eigenvalues, error bounds and shapes) of `examples/rotors/compressor.toml` at two speeds,
//! the reference of the partial solver's test (`runtime/tests/partial.rs`; the dense solver on
//! 448 states is too slow for a debug-build test).
//!
//! `cargo run --release -p rotorgen --example partial_fixture`
use rotorgen::analysis::{ModalOptions, modal_analysis_with};
use std::fmt::Write;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let rotor = rotorgen::rotor::load_station_path(std::path::Path::new(&format!(
        "{root}/examples/rotors/compressor.toml"
    )))
    .map_err(|e| format!("{e:?}"))?;
    let mut out = String::from("{\"speeds\": [\n");
    let speeds = [500.0, 1100.0];
    for (k, &spin) in speeds.iter().enumerate() {
        let m = modal_analysis_with(&rotor, spin, &ModalOptions::all_modes())?;
        writeln!(out, "{{\"speed_rad_s\": {spin:?}, \"modes\": [")?;
        for (i, mode) in m.modes.iter().take(14).enumerate() {
            let shape: Vec<String> = mode
                .shape
                .iter()
                .map(|c| format!("[{:?}, {:?}]", c.re, c.im))
                .collect();
            writeln!(
                out,
                "{{\"eigenvalue\": [{:?}, {:?}], \"error_bound\": {:?}, \"shape\": [{}]}}{}",
                mode.eigenvalue.re,
                mode.eigenvalue.im,
                mode.error_bound.unwrap_or(0.0),
                shape.join(", "),
                if i + 1 < m.modes.len().min(14) {
                    ","
                } else {
                    ""
                }
            )?;
        }
        writeln!(out, "]}}{}", if k + 1 < speeds.len() { "," } else { "" })?;
    }
    out.push_str("]}\n");
    std::fs::write(
        format!("{root}/runtime/tests/data/compressor_dense_modes.json"),
        out,
    )?;
    Ok(())
}
