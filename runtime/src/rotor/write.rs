//! Writing a [`RotorSpec`] as a station file: the TOML that [`load_station_file`] reads back
//! to the same rotor (numbers are written in the shortest form that reads back exactly).
//!
//! [`load_station_file`]: super::load_station_file

use super::spec::RotorSpec;

/// A rotor that cannot be written as TOML (a bug: every spec field has a TOML form).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("cannot write the station file: {0}")]
pub struct WriteError(String);

/// The station file of `spec`, with `header` (any number of lines, may be empty) as `# `
/// comments above it. Empty sections are left out.
///
/// ```
/// use rotorgen::rotor::{MaterialSpec, Rotor, ShaftSpec, load_station_file, station_toml};
/// let rotor = Rotor::builder()
///     .name("demo")
///     .material(MaterialSpec::with_poisson("steel", 7810.0, 2.11e11, 0.3))
///     .shaft(ShaftSpec::new(0, 0.25, 0.05, 0.0, "steel"))
///     .disk(1, 32.0, 0.18, 0.33)
///     .build()?;
/// let text = station_toml(rotor.spec(), "written by a doctest")?;
/// assert!(text.starts_with("# written by a doctest\n"));
/// let again = load_station_file("demo.toml", &text)?;
/// assert_eq!(again.spec(), rotor.spec());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn station_toml(spec: &RotorSpec, header: &str) -> Result<String, WriteError> {
    let body = toml::to_string(spec).map_err(|e| WriteError(e.to_string()))?;
    let body = without_empty_sections(&body);
    let mut out = String::new();
    for line in header.lines() {
        out.push_str("# ");
        out.push_str(line);
        out.push('\n');
    }
    if !out.is_empty() {
        out.push('\n');
    }
    out.push_str(&body);
    Ok(out)
}

/// `body` without the `key = []` lines of empty sections (they stand before the first table
/// header, among the top-level values).
fn without_empty_sections(body: &str) -> String {
    let mut out = String::with_capacity(body.len());
    let mut top = true;
    for line in body.split_inclusive('\n') {
        top &= !line.starts_with('[');
        let empty = line
            .trim_end()
            .strip_suffix(" = []")
            .is_some_and(|key| super::file::STATION_KEYS.contains(&key));
        if !(top && empty) {
            out.push_str(line);
        }
    }
    out
}
