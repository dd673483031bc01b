//! Models declared in a TOML **model file** and derived at run time by the same engine the
//! macro uses, and **parameter files** that override their parameters.
//!
//! Available with the `files` feature.
//!
//! [`load_model`] reads a model file into an engine declaration
//! ([`ModelSpec`](rotorgen_lagrange::ModelSpec)), derives it, and returns a [`DerivedModel`]
//! that implements [`DynMatrices`](crate::DynMatrices), so every analysis runs on it. The
//! expressions use the macro's syntax (parsed by `rotorgen_lagrange::parse`), so a model
//! behaves identically declared either way. Every error names the file, the line and column,
//! and the key or expression at fault ([`FileError`]).
//!
//! # The model-file schema
//!
//! | key | type | meaning |
//! | --- | --- | --- |
//! | `name` | string | type name (default: the file stem in CamelCase) |
//! | `description` | string | one line |
//! | `speed_range_rpm`, `operating_range_rpm` | array of two numbers | `[lo, hi]` in rpm, `0 ≤ lo < hi`: the default speed range of sweeps (`--speeds`), and the operating range; the same keys as the macro's `#[rotorgen(speed_range_rpm = (lo, hi))]` |
//! | `coordinates` | array of names | the generalized coordinates, in order (**required**) |
//! | `angles` | array of names | the coordinates that are angles (rad); the others are lengths (m). The `[[gyroscopic]]` pairs are angles without being listed. Results print units by it, never by a coordinate's name |
//! | `spin` | name | the spin-speed symbol Ω (rad/s), if any |
//! | `time` | name | the time symbol (default `t`) |
//! | `variables` | array of names | integration variables for `integrate(f, z, lo, hi)` |
//! | `parameters` | table | `key = number`, or `key = { value, unit, description }`; a sub-table without `value` is a group of nested keys (`[parameters.unbalance]` → `unbalance.static`) |
//! | `definitions` | table | `name = "expr"`, usable by later expressions, in file order |
//! | `kinetic`, `potential` | string or array of strings | T and V (terms summed) |
//! | `forces` | table | `coordinate = "expr"` or an array of them: generalized forces |
//! | `[[bearings]]` | array of tables | `name`, `x`, `y`, and the eight coefficients `kxx kxy kyx kyy cxx cxy cyx cyy` (defaults, 0 when absent), which become the parameters `name.kxx`, …; `kind` `"bearing"` (default) or `"seal"` (left out of the critical speed map) |
//! | `[[gyroscopic]]` | array of tables | `theta_x`, `theta_y`, `polar_inertia` (expr): `Q_θx += −IP Ω θ̇y`, `Q_θy += IP Ω θ̇x` |
//! | `equations` | table | direct (F = ma) form instead of T, V: `coordinate = "inertia = forces"` |
//! | `[[unbalance]]` | array of tables | `x`, `y` (a rotating force) or `theta_x`, `theta_y` (a rotating moment), `amount`, optional `phase_deg` (numbers or expressions of the parameters); see [`UnbalanceKind`] |
//! | `[[stations]]` | array of tables | `x`, `y`, optional `z` (axial position, number or expression of the parameters), optional `name` |
//! | `[[cross_coupling]]` | array of tables | the stations of the Level I cross-coupling: `station` (a station's `name`, or its x coordinate: the names `--at` takes), optional `weight` (> 0, on every entry or none; default: equal shares) |
//! | `[level1]` | table | the Level I analysis, as in a station file: `qa` (N/m, the anticipated cross-coupling q_A), `speed_rpm` (default: the top of `operating_range_rpm`); needs `[[cross_coupling]]` |
//!
//! Expressions: numbers (read exactly), parameters (`m1`, `bearing1.kxx`), coordinates,
//! `dot(q)`, `ddot(q)`, the spin and time symbols, definitions, `+ - * /`, `x.powi(n)`,
//! `sin`, `cos`, `integrate(f, z, lo, hi)`. Strings may be TOML's multi-line `"""` strings;
//! error columns are exact in strings without escapes.
//!
//! A complete example, the Jeffcott rotor with a disk unbalance:
//!
//! ```
//! let text = r#"
//! name = "Jeffcott"
//! description = "point mass on a massless shaft"
//! coordinates = ["x", "y"]
//! spin = "omega"
//! kinetic = "0.5 * m * (dot(x).powi(2) + dot(y).powi(2))"
//! potential = "0.5 * k * (x.powi(2) + y.powi(2))"
//!
//! [parameters]
//! m = { value = 10.0, unit = "kg", description = "disk mass" }
//! k = { value = 1.0e6, unit = "N/m" }
//! c = { value = 100.0, unit = "N s/m" }
//! unbalance = { value = 1.0e-4, unit = "kg m" }
//!
//! [forces]
//! x = "-c * dot(x)"
//! y = "-c * dot(y)"
//!
//! [[unbalance]]
//! x = "x"
//! y = "y"
//! amount = "unbalance"
//!
//! [[stations]]
//! x = "x"
//! y = "y"
//! z = 0.5
//! "#;
//! use rotorgen::DynMatrices;
//! let model = rotorgen::file_model::load_model("jeffcott.toml", text).unwrap();
//! let m = model.matrices_at(0.0).unwrap();
//! assert_eq!((m.mass[(0, 0)], m.damping[(1, 1)], m.stiffness[(0, 0)]), (10.0, 100.0, 1.0e6));
//! let f = model.unbalance_forcing(100.0);
//! assert_eq!((f[0].re, f[1].im), (1.0, -1.0)); // Ω² U, −i Ω² U
//! assert_eq!(model.station_positions(), vec![Some(0.5)]);
//! ```
//!
//! `examples/models/eight_dof.toml` in the repository is the 8-DOF rotor with bearings,
//! gyroscopic moments, static and couple unbalance and station positions.

mod derivatives;
mod derived;
mod error;
mod load;
pub mod params;
pub(crate) mod walk;

pub use derived::{
    DeriveError, DerivedModel, ParamMeta, StationPlace, UnbalanceKind, UnbalanceLoad,
};
pub use error::{FileError, FileErrorKind, FileErrors, closest, edit_distance};
pub use load::{
    MODEL_KEYS, ModelFile, StationDecl, UnbalanceDecl, load_model, type_name_from_stem,
};
pub use params::{ParamRow, ParamValue, apply_param_file, read_param_file, render_param_file};

/// Reads a model file from disk and derives it.
pub fn load_model_path(path: &std::path::Path) -> Result<DerivedModel, FileErrors> {
    let (file, text) = read_text(path)?;
    load_model(&file, &text)
}

/// The name errors give a file (its path, displayed) and its text.
pub fn read_text(path: &std::path::Path) -> Result<(String, String), FileError> {
    let file = path.display().to_string();
    match std::fs::read_to_string(path) {
        Ok(text) => Ok((file, text)),
        Err(e) => Err(FileError {
            file,
            line: 0,
            column: 0,
            key: None,
            kind: FileErrorKind::Io(e.to_string()),
        }),
    }
}
