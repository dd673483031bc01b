//! `rotorgen params MODEL`: the model's full default parameter file, commented with units.

use serde::Serialize;

use rotorgen::file_model::{ParamRow, render_param_file};

use crate::error::Result;
use crate::model::Loaded;
use crate::output;

#[derive(Serialize)]
struct Json<'a> {
    model: &'a str,
    parameters: Vec<crate::model::ParamEntry>,
}

/// Runs the command (values are the current ones: defaults, or those of `--params`).
pub fn run(model: &Loaded, json: bool) -> Result<String> {
    if model.is_matrix() {
        return Err(crate::error::CliError::Unsupported(format!(
            "{}: a matrix file has no parameters (its matrices are numbers)",
            model.label
        )));
    }
    if model.is_station() {
        return Err(crate::error::CliError::Unsupported(format!(
            "{}: a station file has no parameters: its numbers are the file's keys (edit the file)",
            model.label
        )));
    }
    let params = model.params();
    if json {
        return Ok(output::json(&Json {
            model: &model.label,
            parameters: params,
        }));
    }
    let rows: Vec<ParamRow<'_>> = params
        .iter()
        .map(|p| ParamRow {
            key: &p.key,
            value: p.value,
            unit: &p.unit,
            description: &p.description,
        })
        .collect();
    let header = format!(
        "# Parameters of `{}` ({}): {}\n# SI units. Every key is optional: edit, delete what you keep at its default, and pass\n# the file with `--params FILE`.",
        model.label,
        model.name(),
        model.description()
    );
    Ok(render_param_file(&header, &rows))
}
