//! The seed's 8-DOF rotor (Adams, sec. 2.2.3) as an engine declaration, approach (i):
//! gyroscopic moments as generalized forces. Used by the engine's tests and benchmarks.
//!
//! ```
//! let d = rotorgen_lagrange::derive_model(&rotorgen_lagrange::seed::eight_dof_spec()).unwrap();
//! assert_eq!(d.names.text(&d.gyroscopic.get(4, 5)), "ip");
//! ```

use crate::ast::Loc;
use crate::parse::{ParseError, parse_expr};
use crate::spec::{BearingDecl, Decl, GyroscopicDecl, ModelSpec};

/// The coordinates, in order.
pub const COORDINATES: [&str; 8] = ["x1", "y1", "x2", "y2", "theta_x", "theta_y", "x3", "y3"];

/// The scalar parameters (the bearings' `bearing1.*`, `bearing2.*` follow).
pub const PARAMS: [&str; 7] = ["m1", "m2", "m3", "it", "ip", "ei", "l"];

/// T of approach (i).
pub const KINETIC: &str = "0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2)) \
    + m2 * (dot(x2).powi(2) + dot(y2).powi(2)) \
    + it * (dot(theta_x).powi(2) + dot(theta_y).powi(2)) \
    + m3 * (dot(x3).powi(2) + dot(y3).powi(2)))";

/// V of Eq. 2.11.
pub const POTENTIAL: &str = "3 * ei / (2 * l.powi(3)) * (x1*x1 + 2*x2*x2 + x3*x3 - 2*x1*x2 \
    - 2*x2*x3 + 2*l*x1*theta_y - 2*l*x3*theta_y + 2*l*l*theta_y*theta_y \
    + y1*y1 + 2*y2*y2 + y3*y3 - 2*y1*y2 - 2*y2*y3 - 2*l*y1*theta_x + 2*l*y3*theta_x \
    + 2*l*l*theta_x*theta_x)";

fn d(name: &str) -> Decl {
    Decl::new(name, Loc(0))
}

/// The declaration, parsed from the constants above.
pub fn eight_dof_spec() -> ModelSpec {
    // The constants above parse (tested); an empty spec can never be returned in practice.
    try_eight_dof_spec().unwrap_or_default()
}

/// As [`eight_dof_spec`], reporting a parse failure.
pub fn try_eight_dof_spec() -> Result<ModelSpec, ParseError> {
    let mut params: Vec<Decl> = PARAMS.iter().map(|s| d(s)).collect();
    for b in ["bearing1", "bearing2"] {
        params.extend(BearingDecl::FIELDS.iter().map(|f| d(&format!("{b}.{f}"))));
    }
    Ok(ModelSpec {
        name: "EightDof".into(),
        coordinates: COORDINATES.iter().map(|s| d(s)).collect(),
        params,
        spin: Some(d("omega")),
        kinetic: vec![parse_expr(KINETIC)?],
        potential: vec![parse_expr(POTENTIAL)?],
        bearings: vec![
            BearingDecl::with_prefix(d("x1"), d("y1"), "bearing1", Loc(0)),
            BearingDecl::with_prefix(d("x3"), d("y3"), "bearing2", Loc(0)),
        ],
        gyroscopic: vec![GyroscopicDecl {
            theta_x: d("theta_x"),
            theta_y: d("theta_y"),
            polar_inertia: parse_expr("ip")?,
            loc: Loc(0),
        }],
        ..ModelSpec::default()
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn parses() {
        assert!(super::try_eight_dof_spec().is_ok());
    }
}
