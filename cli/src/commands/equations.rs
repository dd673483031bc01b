//! `rotorgen equations MODEL`: the symbolic M, C_b, G, K and the forcing R(t).

use serde::Serialize;

use rotorgen::lagrange::print::{Printed, PrintedEquations};

use crate::args::Format;
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;

/// One nonzero entry.
#[derive(Serialize)]
struct Entry {
    row: String,
    col: String,
    i: usize,
    j: usize,
    text: String,
}

/// One matrix: plain text, LaTeX and the entries.
#[derive(Serialize)]
struct Matrix {
    text: String,
    latex: String,
    entries: Vec<Entry>,
}

#[derive(Serialize)]
struct Json {
    model: String,
    dofs: Vec<String>,
    spin: Option<String>,
    #[serde(rename = "M")]
    mass: Matrix,
    #[serde(rename = "C_b")]
    damping: Matrix,
    #[serde(rename = "G")]
    gyroscopic: Matrix,
    #[serde(rename = "K")]
    stiffness: Matrix,
    #[serde(rename = "R")]
    forcing: Matrix,
}

fn matrix(p: &Printed, dofs: &[String], vector: bool) -> Matrix {
    let name = |i: usize| dofs.get(i).cloned().unwrap_or_default();
    Matrix {
        text: p.text.clone(),
        latex: p.latex.clone(),
        entries: p
            .entries
            .iter()
            .map(|(i, j, t)| Entry {
                row: name(*i),
                col: if vector { String::new() } else { name(*j) },
                i: *i,
                j: *j,
                text: t.clone(),
            })
            .collect(),
    }
}

/// The printed equations of a model (an error for a matrix model).
pub fn printed(model: &Loaded) -> Result<PrintedEquations> {
    model.equations().ok_or_else(|| {
        CliError::Unsupported(format!(
            "{}: `equations` does not apply to {}: it holds numeric matrices, not symbolic equations (try `matrices`)",
            model.label,
            model.kind_phrase()
        ))
    })
}

/// The symbolic matrices as JSON-ready data.
pub fn symbolic(model: &Loaded) -> Result<serde_json::Value> {
    let eq = printed(model)?;
    let dofs = model.dofs();
    let j = Json {
        model: model.name(),
        spin: model.spin_symbol().map(str::to_string),
        mass: matrix(&eq.mass, &dofs, false),
        damping: matrix(&eq.damping, &dofs, false),
        gyroscopic: matrix(&eq.gyroscopic, &dofs, false),
        stiffness: matrix(&eq.stiffness, &dofs, false),
        forcing: matrix(&eq.forcing, &dofs, true),
        dofs,
    };
    serde_json::to_value(j).map_err(|e| CliError::Argument(e.to_string()))
}

/// The LaTeX of every matrix, one display equation each.
pub fn latex(model: &Loaded, eq: &PrintedEquations) -> String {
    let spin = model.spin_symbol().unwrap_or("Ω");
    let spin = rotorgen::lagrange::print::latex_symbol(spin);
    let mut s = format!("M \\ddot{{q}} + (C_b + {spin} G) \\dot{{q}} + K q = R(t)\n");
    for (name, p) in [
        ("M", &eq.mass),
        ("C_b", &eq.damping),
        ("G", &eq.gyroscopic),
        ("K", &eq.stiffness),
        ("R(t)", &eq.forcing),
    ] {
        s.push_str(&format!("\n{name} = {}\n", p.latex));
    }
    s
}

/// Runs the command.
pub fn run(model: &Loaded, format: Format, json: bool) -> Result<String> {
    if json {
        return Ok(output::json(&symbolic(model)?));
    }
    let eq = printed(model)?;
    Ok(match format {
        Format::Text => format!(
            "{}: {}",
            model.name(),
            eq.to_text(model.spin_symbol().unwrap_or(""))
        ),
        Format::Latex => latex(model, &eq),
    })
}
