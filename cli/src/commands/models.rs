//! `rotorgen models`: the built-in models with coordinates, parameters and a description.

use serde::Serialize;

use crate::builtin::{BUILTINS, load_builtin};
use crate::error::{CliError, Result};
use crate::output;

#[derive(Serialize)]
struct ModelRow {
    name: &'static str,
    type_name: String,
    description: &'static str,
    coordinates: Vec<String>,
    parameters: Vec<String>,
    spin: Option<String>,
}

/// Runs the command.
pub fn run(json: bool) -> Result<String> {
    let mut rows = Vec::new();
    for b in BUILTINS {
        let backend = load_builtin(b.name, None)
            .ok_or_else(|| CliError::Builtin(b.name.into(), "not found".into()))??;
        let m = crate::model::Loaded {
            label: b.name.into(),
            backend,
        };
        rows.push(ModelRow {
            name: b.name,
            type_name: m.name(),
            description: b.description,
            coordinates: m.dofs(),
            parameters: m.params().into_iter().map(|p| p.key).collect(),
            spin: m.spin_symbol().map(str::to_string),
        });
    }
    if json {
        return Ok(output::json(&serde_json::json!({ "models": rows })));
    }
    let mut out = String::new();
    for r in &rows {
        out.push_str(&format!(
            "{}  ({}, {} DOFs)\n",
            r.name,
            r.type_name,
            r.coordinates.len()
        ));
        out.push_str(&format!("  {}\n", r.description));
        out.push_str(&format!("  coordinates: {}\n", abbreviate(&r.coordinates)));
        out.push_str(&format!("  parameters:  {}\n\n", abbreviate(&r.parameters)));
    }
    out.push_str("MODEL may also be a model file (.toml) or a matrix file (.json).\n");
    Ok(out)
}

fn abbreviate(list: &[String]) -> String {
    if list.len() <= 24 {
        list.join(" ")
    } else {
        format!(
            "{} ... {} ({} in all)",
            list[..10].join(" "),
            list[list.len() - 4..].join(" "),
            list.len()
        )
    }
}
