//! `rotorgen report MODEL --out DIR`: the model's summary on stdout, and `DIR/index.html`
//! (one self-contained page: description, parameters, symbolic equations, numeric matrices,
//! an SVG sketch of the rotor inline), `DIR/rotor.svg` and `DIR/results.json`.
//!
//! The analyses (modes, Campbell diagram, critical speeds, stability, unbalance response)
//! join the page once `rotorgen::analysis` is available.

use std::fmt::Write;
use std::path::Path;

use crate::commands::{equations, matrices, params};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;

/// Escapes text for HTML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// An SVG sketch of the rotor: the shaft along z, each station a disk, bearings as
/// triangles under the stations they act on. `None` without station positions.
pub fn rotor_svg(model: &Loaded) -> Option<String> {
    let stations = model.stations();
    let zs: Vec<f64> = stations.iter().filter_map(|s| s.3).collect();
    if zs.is_empty() || zs.len() != stations.len() {
        return None;
    }
    let (lo, hi) = zs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
            (a.min(*z), b.max(*z))
        });
    let span = if hi > lo { hi - lo } else { 1.0 };
    let (w, h, pad) = (640.0, 220.0, 60.0);
    let x = |z: f64| pad + (z - lo) / span * (w - 2.0 * pad);
    let bearing_dofs: Vec<usize> = model
        .derivation()
        .map(|d| {
            d.damping
                .entries
                .iter()
                .chain(&d.stiffness.entries)
                .filter(|(i, j, e)| i == j && d.names.text(e).contains("bearing"))
                .map(|(i, _, _)| *i)
                .collect()
        })
        .unwrap_or_default();
    let mut s = String::new();
    let _ = write!(
        s,
        r##"<svg xmlns="http://www.w3.org/2000/svg" class="plot" id="rotor-sketch" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"##
    );
    let _ = write!(s, r##"<rect width="{w}" height="{h}" fill="#ffffff"/>"##);
    let _ = write!(
        s,
        r##"<line x1="{}" y1="100" x2="{}" y2="100" stroke="#555" stroke-width="6"/>"##,
        x(lo) - 20.0,
        x(hi) + 20.0
    );
    for (name, xi, _, z) in &stations {
        let (cx, z) = (x(z.unwrap_or(lo)), z.unwrap_or(lo));
        let _ = write!(
            s,
            r##"<rect x="{}" y="70" width="12" height="60" rx="3" fill="#2a6fb0"/><text x="{cx}" y="55" text-anchor="middle">station {}</text><text x="{cx}" y="190" text-anchor="middle">z = {} m</text>"##,
            cx - 6.0,
            esc(name),
            output::num(z)
        );
        if bearing_dofs.contains(xi) {
            let _ = write!(
                s,
                r##"<polygon points="{},160 {},135 {},160" fill="#c0392b"/>"##,
                cx - 14.0,
                cx,
                cx + 14.0
            );
        }
    }
    s.push_str("</svg>");
    Some(s)
}

fn table_html(headers: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = String::from("<table><thead><tr>");
    table_body(&mut s, headers, rows);
    s
}

fn table_body(s: &mut String, headers: &[&str], rows: &[Vec<String>]) {
    for h in headers {
        let _ = write!(s, "<th>{}</th>", esc(h));
    }
    s.push_str("</tr></thead><tbody>");
    for r in rows {
        s.push_str("<tr>");
        for c in r {
            let _ = write!(s, "<td>{}</td>", esc(c));
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table>");
}

fn matrix_html(m: &nalgebra::DMatrix<f64>, dofs: &[String]) -> String {
    let headers: Vec<&str> = std::iter::once("")
        .chain(dofs.iter().map(String::as_str))
        .collect();
    let rows: Vec<Vec<String>> = (0..m.nrows())
        .map(|i| {
            std::iter::once(dofs.get(i).cloned().unwrap_or_default())
                .chain((0..m.ncols()).map(|j| output::num(m[(i, j)])))
                .collect()
        })
        .collect();
    table_html(&headers, &rows)
}

const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}\
table{border-collapse:collapse;margin:1em 0;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}\
th{background:#eef}.params td{text-align:left}.params td:nth-child(2){text-align:right}pre{background:#f6f6f6;padding:1em;overflow-x:auto;font-size:12px}h1{color:#2a6fb0}";

/// Runs the command.
pub fn run(model: &Loaded, out: &Path, json: bool) -> Result<String> {
    std::fs::create_dir_all(out).map_err(|e| CliError::io(out.display(), e))?;
    let eq = equations::printed(model)?;
    let m0 = model.matrices_at(0.0)?;
    let dofs = model.dofs();
    let svg = rotor_svg(model);
    let params = model.params();
    let results = serde_json::json!({
        "model": model.label,
        "type_name": model.name(),
        "description": model.description(),
        "dofs": dofs,
        "parameters": params,
        "equations": equations::symbolic(model)?,
        "matrices": serde_json::from_str::<serde_json::Value>(&matrices::run(model, 0.0, true)?)
            .unwrap_or_default(),
    });
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rotorgen report: {}</title><style>{STYLE}</style></head><body>\n<h1>{}</h1>\n<p>{}</p>\n",
        esc(&model.label),
        esc(model.name()),
        esc(model.description())
    );
    if let Some(svg) = &svg {
        let _ = write!(html, "<h2>The rotor</h2>\n<figure>{svg}</figure>\n");
    }
    html.push_str("<h2>Parameters</h2>\n");
    let rows: Vec<Vec<String>> = params
        .iter()
        .map(|p| {
            vec![
                p.key.clone(),
                output::num(p.value),
                p.unit.clone(),
                p.description.clone(),
            ]
        })
        .collect();
    html.push_str("<table class=\"params\"><thead><tr>");
    table_body(&mut html, &["key", "value", "unit", "description"], &rows);
    let _ = write!(
        html,
        "<h2>Equations of motion</h2>\n<pre>{}</pre>\n",
        esc(&eq.to_text(model.spin_symbol().unwrap_or("")))
    );
    html.push_str("<h2>Matrices (SI units)</h2>\n");
    for (label, mat) in [
        ("M", &m0.mass),
        ("C_b", &m0.damping),
        ("G", &m0.gyroscopic),
        ("K", &m0.stiffness),
    ] {
        let _ = write!(html, "<h3>{label}</h3>{}", matrix_html(mat, &dofs));
    }
    let _ = write!(
        html,
        "<h2>Parameter file</h2>\n<pre>{}</pre>\n</body></html>\n",
        esc(&params::run(model, false)?)
    );
    let write = |name: &str, text: &str| {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| CliError::io(p.display(), e))
    };
    write("index.html", &html)?;
    if let Some(svg) = &svg {
        write("rotor.svg", svg)?;
    }
    write("results.json", &output::json(&results))?;
    if json {
        return Ok(output::json(&results));
    }
    Ok(format!(
        "{} ({}, {} DOFs): {}\nwrote {}, {}{}\n",
        model.label,
        model.name(),
        dofs.len(),
        model.description(),
        out.join("index.html").display(),
        out.join("results.json").display(),
        if svg.is_some() {
            format!(", {}", out.join("rotor.svg").display())
        } else {
            String::new()
        }
    ))
}
