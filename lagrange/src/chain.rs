//! The N-station benchmark rotor, built as a [`ModelSpec`] (as a model file would be).
//!
//! Stations `s = 1..=N`, each with coordinates `x_s, y_s, theta_x_s, theta_y_s` and a lumped
//! mass `m_s`, transverse inertia `it_s` and polar inertia `ip_s`. Neighbouring stations are
//! joined by Euler–Bernoulli beam elements of bending stiffness `ei` and length `le`, with
//! slopes `dx/dz = θy` and `dy/dz = −θx`. Linear 8-coefficient bearings act at stations 1
//! and N (`bearing1.*`, `bearing2.*`). Every station carries a gyroscopic term, either as a
//! generalized force (approach (i)) or through the Euler-angle spin energy (approach (ii)).
//!
//! ```
//! use rotorgen_lagrange::{chain::{chain_spec, GyroForm}, derive_model};
//! let d = derive_model(&chain_spec(3, GyroForm::Force)).unwrap();
//! assert_eq!(d.mass.n, 12);
//! ```

use crate::ast::Loc;
use crate::parse::{ParseError, parse_expr};
use crate::spec::{BearingDecl, Decl, Definition, GyroscopicDecl, ModelSpec};

/// How the gyroscopic effect enters the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GyroForm {
    /// Approach (i): gyroscopic moments as generalized forces.
    Force,
    /// Approach (ii): the full trigonometric Euler-angle spin energy, φ = Ωt.
    EulerAngles,
}

fn d(name: &str) -> Decl {
    Decl::new(name, Loc(0))
}

/// The chain of `n` stations (`n ≥ 2`) as a model declaration.
pub fn chain_spec(n: usize, form: GyroForm) -> ModelSpec {
    // Every expression below is built by this function from fixed templates.
    try_chain_spec(n, form).unwrap_or_default()
}

/// As [`chain_spec`], reporting a parse failure instead of an empty spec.
pub fn try_chain_spec(n: usize, form: GyroForm) -> Result<ModelSpec, ParseError> {
    let n = n.max(2);
    let mut spec = ModelSpec {
        name: format!("Chain{n}"),
        spin: Some(d("omega")),
        ..ModelSpec::default()
    };
    for s in 1..=n {
        for c in ["x", "y", "theta_x", "theta_y"] {
            spec.coordinates.push(d(&format!("{c}_{s}")));
        }
    }
    for s in 1..=n {
        for p in ["m", "it", "ip"] {
            spec.params.push(d(&format!("{p}_{s}")));
        }
    }
    spec.params.push(d("ei"));
    spec.params.push(d("le"));
    for b in ["bearing1", "bearing2"] {
        for f in BearingDecl::FIELDS {
            spec.params.push(d(&format!("{b}.{f}")));
        }
    }
    for s in 1..=n {
        let translational = format!("0.5 * m_{s} * (dot(x_{s}).powi(2) + dot(y_{s}).powi(2))");
        spec.kinetic.push(parse_expr(&translational)?);
        match form {
            GyroForm::Force => {
                let tilt =
                    format!("0.5 * it_{s} * (dot(theta_x_{s}).powi(2) + dot(theta_y_{s}).powi(2))");
                spec.kinetic.push(parse_expr(&tilt)?);
                spec.gyroscopic.push(GyroscopicDecl {
                    theta_x: d(&format!("theta_x_{s}")),
                    theta_y: d(&format!("theta_y_{s}")),
                    polar_inertia: parse_expr(&format!("ip_{s}"))?,
                    loc: Loc(0),
                });
            }
            GyroForm::EulerAngles => {
                let (tx, ty) = (format!("theta_x_{s}"), format!("theta_y_{s}"));
                let defs = [
                    (
                        format!("wx_{s}"),
                        format!("dot({ty}) * phi.sin() * {tx}.cos() + dot({tx}) * phi.cos()"),
                    ),
                    (
                        format!("wy_{s}"),
                        format!("dot({ty}) * phi.cos() * {tx}.cos() - dot({tx}) * phi.sin()"),
                    ),
                    (format!("wz_{s}"), format!("omega - dot({ty}) * {tx}.sin()")),
                ];
                if s == 1 {
                    spec.definitions.push(Definition {
                        name: d("phi"),
                        value: parse_expr("omega * t")?,
                    });
                }
                for (name, value) in defs {
                    spec.definitions.push(Definition {
                        name: d(&name),
                        value: parse_expr(&value)?,
                    });
                }
                let rot = format!(
                    "0.5 * (it_{s} * (wx_{s}.powi(2) + wy_{s}.powi(2)) + ip_{s} * wz_{s}.powi(2))"
                );
                spec.kinetic.push(parse_expr(&rot)?);
            }
        }
    }
    for e in 1..n {
        let (a, b) = (e, e + 1);
        // Beam element: V = EI/(2 Le³) uᵀ k u with u = (w_a, Le·s_a, w_b, Le·s_b) and
        // k = [[12, 6, −12, 6], [6, 4, −6, 2], [−12, −6, 12, −6], [6, 2, −6, 4]].
        for (w, slope) in [
            ("x", format!("theta_y_{a}")),
            ("y", format!("-theta_x_{a}")),
        ] {
            let slope_b = slope.replace(&format!("_{a}"), &format!("_{b}"));
            let wa = format!("{w}_{a}");
            let wb = format!("{w}_{b}");
            let (sa, sb) = (format!("(le * {slope})"), format!("(le * {slope_b})"));
            let v = format!(
                "ei / (2 * le.powi(3)) * (12*{wa}*{wa} + 12*{wa}*{sa} - 24*{wa}*{wb} + 12*{wa}*{sb} \
                 + 4*{sa}*{sa} - 12*{sa}*{wb} + 4*{sa}*{sb} + 12*{wb}*{wb} - 12*{wb}*{sb} + 4*{sb}*{sb})"
            );
            spec.potential.push(parse_expr(&v)?);
        }
    }
    spec.bearings.push(BearingDecl::with_prefix(
        d("x_1"),
        d("y_1"),
        "bearing1",
        Loc(0),
    ));
    spec.bearings.push(BearingDecl::with_prefix(
        d(&format!("x_{n}")),
        d(&format!("y_{n}")),
        "bearing2",
        Loc(0),
    ));
    Ok(spec)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::derive_model;

    #[test]
    fn beam_element_stiffness() {
        let der = derive_model(&chain_spec(2, GyroForm::Force)).unwrap();
        let t = |i, j| der.names.text(&der.stiffness.get(i, j));
        // x_1 row: 12 EI/Le³ + kxx; x_1–θy_1: 6 EI/Le²; x_1–x_2: −12 EI/Le³
        assert_eq!(t(0, 0), "12*ei*le^-3 + bearing1.kxx");
        assert_eq!(t(0, 3), "6*ei*le^-2");
        assert_eq!(t(0, 4), "-12*ei*le^-3");
        // θy_1: 4 EI/Le; θy_1–θy_2: 2 EI/Le; y_1–θx_1: −6 EI/Le² (slope −θx)
        assert_eq!(t(3, 3), "4*ei*le^-1");
        assert_eq!(t(3, 7), "2*ei*le^-1");
        assert_eq!(t(1, 2), "-6*ei*le^-2");
        assert_eq!(t(2, 2), "4*ei*le^-1");
    }

    #[test]
    fn both_forms_agree() {
        let a = derive_model(&chain_spec(3, GyroForm::Force)).unwrap();
        let b = derive_model(&chain_spec(3, GyroForm::EulerAngles)).unwrap();
        assert_eq!(a.mass, b.mass);
        assert_eq!(a.gyroscopic, b.gyroscopic);
        assert_eq!(a.stiffness, b.stiffness);
        assert_eq!(a.damping, b.damping);
        assert_eq!(a.gyroscopic.entries.len(), 6);
    }
}
