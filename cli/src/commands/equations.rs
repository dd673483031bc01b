//! `rotorgen equations MODEL`: the symbolic M, C_b, G, K and the forcing.

use serde::Serialize;

use rotorgen::lagrange::{Derivation, SparseMatrix};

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

#[derive(Serialize)]
struct Json {
    model: String,
    dofs: Vec<String>,
    spin: Option<String>,
    #[serde(rename = "M")]
    mass: Vec<Entry>,
    #[serde(rename = "C_b")]
    damping: Vec<Entry>,
    #[serde(rename = "G")]
    gyroscopic: Vec<Entry>,
    #[serde(rename = "K")]
    stiffness: Vec<Entry>,
    forcing: Vec<Entry>,
}

fn entries(d: &Derivation, m: &SparseMatrix) -> Vec<Entry> {
    let name = |i: usize| d.names.coordinates.get(i).cloned().unwrap_or_default();
    m.entries
        .iter()
        .map(|(i, j, e)| Entry {
            row: name(*i),
            col: name(*j),
            i: *i,
            j: *j,
            text: d.names.text(e),
        })
        .collect()
}

/// The symbolic matrices of a model, as JSON-ready data.
pub fn symbolic(model: &Loaded) -> Result<serde_json::Value> {
    let d = derivation(model)?;
    let forcing = d
        .forcing
        .iter()
        .enumerate()
        .filter(|(_, e)| !e.is_zero())
        .map(|(i, e)| Entry {
            row: d.names.coordinates[i].clone(),
            col: String::new(),
            i,
            j: 0,
            text: d.names.text(e),
        })
        .collect();
    let j = Json {
        model: d.name.clone(),
        dofs: d.names.coordinates.clone(),
        spin: d.has_spin.then(|| d.names.spin.clone()),
        mass: entries(d, &d.mass),
        damping: entries(d, &d.damping),
        gyroscopic: entries(d, &d.gyroscopic),
        stiffness: entries(d, &d.stiffness),
        forcing,
    };
    serde_json::to_value(j).map_err(|e| CliError::Argument(e.to_string()))
}

fn derivation(model: &Loaded) -> Result<&Derivation> {
    model.derivation().ok_or_else(|| {
        CliError::Unsupported(format!(
            "{}: a matrix model has no symbolic equations",
            model.label
        ))
    })
}

/// Runs the command.
pub fn run(model: &Loaded, format: Format, json: bool) -> Result<String> {
    if json {
        return Ok(output::json(&symbolic(model)?));
    }
    let d = derivation(model)?;
    let spin = if d.has_spin {
        d.names.spin.as_str()
    } else {
        "Ω"
    };
    let mut out = String::new();
    match format {
        Format::Text => {
            out.push_str(&format!(
                "{}: M q'' + (C_b + {spin} G) q' + K q = R(t)\nq = [{}]\n",
                d.name,
                d.names.coordinates.join(", ")
            ));
            for (label, m) in [
                ("M", &d.mass),
                ("C_b", &d.damping),
                ("G", &d.gyroscopic),
                ("K", &d.stiffness),
            ] {
                out.push_str(&format!(
                    "\n{label} ({} nonzero entries)\n",
                    m.entries.len()
                ));
                for e in entries(d, m) {
                    out.push_str(&format!("  {label}[{}, {}] = {}\n", e.row, e.col, e.text));
                }
            }
            let forcing: Vec<_> = d
                .forcing
                .iter()
                .enumerate()
                .filter(|(_, e)| !e.is_zero())
                .collect();
            if !forcing.is_empty() {
                out.push_str("\nR(t)\n");
                for (i, e) in forcing {
                    out.push_str(&format!(
                        "  R[{}] = {}\n",
                        d.names.coordinates[i],
                        d.names.text(e)
                    ));
                }
            }
        }
        Format::Latex => {
            for (label, m) in [
                ("M", &d.mass),
                ("C_b", &d.damping),
                ("G", &d.gyroscopic),
                ("K", &d.stiffness),
            ] {
                out.push_str(&latex_matrix(d, label, m));
            }
        }
    }
    Ok(out)
}

/// A matrix as a LaTeX `pmatrix`, entries in the plain canonical form.
fn latex_matrix(d: &Derivation, label: &str, m: &SparseMatrix) -> String {
    let n = m.n;
    let mut s = format!("{label} = \\begin{{pmatrix}}\n");
    for i in 0..n {
        let row: Vec<String> = (0..n)
            .map(|j| {
                let e = m.get(i, j);
                if e.is_zero() {
                    "0".into()
                } else {
                    format!("\\mathtt{{{}}}", d.names.text(&e).replace('_', "\\_"))
                }
            })
            .collect();
        s.push_str(&format!("  {} \\\\\n", row.join(" & ")));
    }
    s.push_str("\\end{pmatrix}\n");
    s
}
