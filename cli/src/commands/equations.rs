//! `rotorgen equations MODEL`: the symbolic M, C_b, G, K and the forcing R(t).

use serde::Serialize;

use rotorgen::file_model::UnbalanceKind;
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
    /// The unbalance part of R(t), one entry per loaded coordinate (empty without
    /// unbalance).
    unbalance: Vec<UnbalanceTerm>,
}

/// One coordinate's unbalance forcing.
#[derive(Serialize)]
struct UnbalanceTerm {
    row: String,
    i: usize,
    text: String,
    latex: String,
}

/// The unbalance forcing of the model's `[[unbalance]]` loads, per loaded coordinate, as
/// text and LaTeX: a force `f_x = Ω² A cos(Ωt + φ)`, `f_y = Ω² A sin(Ωt + φ)`; a moment
/// `m_θx = −Ω² A sin(Ωt + φ)`, `m_θy = Ω² A cos(Ωt + φ)` (φ in degrees).
fn unbalance_terms(model: &Loaded) -> Vec<UnbalanceTerm> {
    let Some(meta) = model.meta() else {
        return Vec::new();
    };
    let names = &meta.derivation().names;
    let dofs = model.dofs();
    let spin = model.spin_symbol().unwrap_or("Ω").to_string();
    let spin_tex = rotorgen::lagrange::print::latex_symbol(&spin);
    let mut rows: Vec<(usize, Vec<String>, Vec<String>)> = Vec::new();
    let mut add = |i: usize, text: String, latex: String| match rows.iter_mut().find(|r| r.0 == i) {
        Some(r) => {
            r.1.push(text);
            r.2.push(latex);
        }
        None => rows.push((i, vec![text], vec![latex])),
    };
    for u in meta.unbalance() {
        let (a, a_tex) = (names.text(&u.amount), names.latex(&u.amount));
        let (p, p_tex) = (names.text(&u.phase_deg), names.latex(&u.phase_deg));
        let arg = if p == "0" {
            format!("{spin}*t")
        } else {
            format!("{spin}*t + ({p})°")
        };
        let arg_tex = if p == "0" {
            format!("{spin_tex} t")
        } else {
            format!("{spin_tex} t + {p_tex}^\\circ")
        };
        let amp = format!("{spin}^2*({a})");
        let amp_tex = format!("{spin_tex}^{{2}} \\left({a_tex}\\right)");
        let (first, second) = match u.kind {
            UnbalanceKind::Force => (("", "cos"), ("", "sin")),
            UnbalanceKind::Moment => (("-", "sin"), ("", "cos")),
        };
        for (i, (sign, f)) in [(u.first, first), (u.second, second)] {
            add(
                i,
                format!("{sign}{amp}*{f}({arg})"),
                format!("{sign}{amp_tex} \\{f}\\left({arg_tex}\\right)"),
            );
        }
    }
    rows.sort_by_key(|r| r.0);
    rows.into_iter()
        .map(|(i, t, l)| UnbalanceTerm {
            row: dofs.get(i).cloned().unwrap_or_default(),
            i,
            text: t.join(" + "),
            latex: l.join(" + "),
        })
        .collect()
}

/// The unbalance part of R(t) as text, after the printed R(t).
fn unbalance_text(terms: &[UnbalanceTerm]) -> String {
    if terms.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "R(t) above holds the declared generalized forces; the unbalance adds (R(t) = Re(F e^(iΩt))):\n",
    );
    for t in terms {
        s.push_str(&format!("  R[{}] += {}\n", t.row, t.text));
    }
    s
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
        unbalance: unbalance_terms(model),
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
    let terms = unbalance_terms(model);
    if !terms.is_empty() {
        let n = model.dofs().len();
        let rows: Vec<String> = (0..n)
            .map(|i| {
                terms
                    .iter()
                    .find(|t| t.i == i)
                    .map_or("0".to_string(), |t| t.latex.clone())
            })
            .collect();
        s.push_str(&format!(
            "\nR_{{\\mathrm{{unbalance}}}}(t) = \\begin{{bmatrix}} {} \\end{{bmatrix}}\n",
            rows.join(" \\\\ ")
        ));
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
            "{}: {}{}",
            model.name(),
            eq.to_text(model.spin_symbol().unwrap_or("")),
            unbalance_text(&unbalance_terms(model))
        ),
        Format::Latex => latex(model, &eq),
    })
}
