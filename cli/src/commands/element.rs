//! `rotorgen element [--latex]`: the rotating Timoshenko shaft element's M, G and K in
//! closed form, as the engine derived them (`rotorgen::shaft::ShaftElementModel`).

use serde::Serialize;

use rotorgen::shaft::{ELEMENT_DOF_NAMES, ShaftElementModel};
use rotorgen::{MatrixEquations, ModelInfo};

use crate::error::{CliError, Result};
use crate::output;

/// What the symbols mean, printed above the matrices.
const LEGEND: &str = "\
Rotating Timoshenko shaft element (Nelson 1980), derived by the engine from its energies.
Coordinates: x0, y0, theta_x0, theta_y0, x1, y1, theta_x1, theta_y1 (theta_x = -dy/dz, theta_y = dx/dz).
Parameters: l = L, rho_a = rho A, rho_i = rho I (0: no rotary inertia), rho_ip = 2 rho I
(0: no gyroscopic matrix), ei = E I, phi = 12 E I/(kappa G A L^2) (0: Euler-Bernoulli).
M qddot + Omega G qdot + K q = 0 (G[theta_x0, theta_y0] > 0, as for a disk).";

/// One matrix: plain text, LaTeX and the entries in canonical form.
#[derive(Serialize)]
struct Matrix {
    text: &'static str,
    latex: &'static str,
    entries: Vec<Entry>,
}

/// One nonzero entry.
#[derive(Serialize)]
struct Entry {
    row: &'static str,
    col: &'static str,
    text: &'static str,
}

#[derive(Serialize)]
struct Json {
    element: &'static str,
    dofs: [&'static str; 8],
    parameters: Vec<&'static str>,
    #[serde(rename = "M")]
    mass: Matrix,
    #[serde(rename = "G")]
    gyroscopic: Matrix,
    #[serde(rename = "K")]
    stiffness: Matrix,
}

fn matrix(m: &MatrixEquations) -> Matrix {
    let name = |i: usize| ELEMENT_DOF_NAMES.get(i).copied().unwrap_or("");
    Matrix {
        text: m.text,
        latex: m.latex,
        entries: m
            .entries
            .iter()
            .map(|&(i, j, text)| Entry {
                row: name(i),
                col: name(j),
                text,
            })
            .collect(),
    }
}

/// Runs the command: text (default), LaTeX or JSON.
pub fn run(latex: bool, json: bool) -> Result<String> {
    let eq = ShaftElementModel::equations();
    let named = [("M", &eq.mass), ("G", &eq.gyroscopic), ("K", &eq.stiffness)];
    if json {
        let model = ShaftElementModel {
            l: 1.0,
            rho_a: 1.0,
            rho_i: 1.0,
            rho_ip: 1.0,
            ei: 1.0,
            phi: 1.0,
        };
        let j = Json {
            element: "timoshenko",
            dofs: ELEMENT_DOF_NAMES,
            parameters: model.params().iter().map(|p| p.key).collect(),
            mass: matrix(&eq.mass),
            gyroscopic: matrix(&eq.gyroscopic),
            stiffness: matrix(&eq.stiffness),
        };
        let value = serde_json::to_value(j).map_err(|e| CliError::Argument(e.to_string()))?;
        return Ok(output::json(&value));
    }
    let mut s = String::new();
    if latex {
        for (name, m) in named {
            s.push_str(&format!("{name} = {}\n\n", m.latex));
        }
    } else {
        s.push_str(LEGEND);
        s.push('\n');
        for (name, m) in named {
            s.push_str(&format!("\n{name} = {}\n", m.text));
        }
    }
    Ok(s)
}
