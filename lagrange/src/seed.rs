//! The seed's 8-DOF rotor (Adams, sec. 2.2.3) as an engine declaration, approach (i):
//! gyroscopic moments as generalized forces. Used by the engine's tests and benchmarks.
//!
//! ```
//! let d = rotorgen_lagrange::derive_model(&rotorgen_lagrange::seed::eight_dof_spec()).unwrap();
//! assert_eq!(d.names.text(&d.gyroscopic.get(4, 5)), "ip");
//! ```

use crate::ast::Loc;
use crate::parse::{ParseError, parse_expr};
use crate::spec::{BearingDecl, Decl, Definition, GyroscopicDecl, ModelSpec, NewtonDecl};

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

/// T of the translational motion alone (approach (ii) adds the disk's rotation).
pub const KINETIC_TRANSLATION: &str = "0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2)) \
    + m2 * (dot(x2).powi(2) + dot(y2).powi(2)) + m3 * (dot(x3).powi(2) + dot(y3).powi(2)))";

/// The Euler-angle definitions of approach (ii): φ = Ωt and the body-frame ωx, ωy, ωz.
pub const EULER_DEFINITIONS: [(&str, &str); 4] = [
    ("phi", "omega * t"),
    (
        "wx",
        "dot(theta_y) * phi.sin() * theta_x.cos() + dot(theta_x) * phi.cos()",
    ),
    (
        "wy",
        "dot(theta_y) * phi.cos() * theta_x.cos() - dot(theta_x) * phi.sin()",
    ),
    ("wz", "omega - dot(theta_y) * theta_x.sin()"),
];

/// T_rot of Eq. 2.28 in terms of the definitions above.
pub const KINETIC_ROTATION_FULL: &str = "0.5 * (it * (wx.powi(2) + wy.powi(2)) + ip * wz.powi(2))";

/// T_rot of Eq. 2.29, the small-angle form.
pub const KINETIC_ROTATION_SMALL: &str = "0.5 * (it * (dot(theta_x).powi(2) + dot(theta_y).powi(2)) \
     + ip * (omega.powi(2) - 2 * omega * dot(theta_y) * theta_x))";

/// The half-shaft curvatures of Eqs. 2.5–2.10 (left: 0 ≤ z ≤ L, right: L ≤ z ≤ 2L).
pub const CURVATURES: [(&str, &str); 4] = [
    ("xl", "3 / l.powi(3) * (x1 - x2 + l * theta_y) * z"),
    ("yl", "3 / l.powi(3) * (y1 - y2 - l * theta_x) * z"),
    (
        "xr",
        "3 / l.powi(3) * (x3 - x2 - l * theta_y) * (2 * l - z)",
    ),
    (
        "yr",
        "3 / l.powi(3) * (y3 - y2 + l * theta_x) * (2 * l - z)",
    ),
];

/// V = (EI/2) ∫₀^{2L} (x''² + y''²) dz, in two pieces.
pub const POTENTIAL_INTEGRAL: &str = "ei / 2 * (integrate(xl.powi(2) + yl.powi(2), z, 0, l) \
    + integrate(xr.powi(2) + yr.powi(2), z, l, 2 * l))";

/// The Newton–Euler equations (Eq. 2.33 with the beam reactions of Eq. 2.32), `k = 3EI/L³`;
/// the bearing forces and gyroscopic moments are added as in approach (i).
pub const NEWTON: [(&str, &str, &str); 8] = [
    ("x1", "m1 * ddot(x1)", "k * (-x1 + x2 - l * theta_y)"),
    ("y1", "m1 * ddot(y1)", "k * (-y1 + y2 + l * theta_x)"),
    ("x2", "m2 * ddot(x2)", "k * (x1 - 2 * x2 + x3)"),
    ("y2", "m2 * ddot(y2)", "k * (y1 - 2 * y2 + y3)"),
    (
        "theta_x",
        "it * ddot(theta_x)",
        "k * (l * y1 - 2 * l.powi(2) * theta_x - l * y3)",
    ),
    (
        "theta_y",
        "it * ddot(theta_y)",
        "k * (-l * x1 - 2 * l.powi(2) * theta_y + l * x3)",
    ),
    ("x3", "m3 * ddot(x3)", "k * (x2 - x3 + l * theta_y)"),
    ("y3", "m3 * ddot(y3)", "k * (y2 - y3 - l * theta_x)"),
];

fn definitions(defs: &[(&str, &str)]) -> Result<Vec<Definition>, ParseError> {
    defs.iter()
        .map(|(n, v)| {
            Ok(Definition {
                name: d(n),
                value: parse_expr(v)?,
            })
        })
        .collect()
}

/// Approach (ii): the spin energy through Euler angles (Eq. 2.28), no gyroscopic force.
pub fn try_eight_dof_euler_spec() -> Result<ModelSpec, ParseError> {
    let mut spec = try_eight_dof_spec()?;
    spec.name = "EightDofEuler".into();
    spec.gyroscopic.clear();
    spec.definitions = definitions(&EULER_DEFINITIONS)?;
    spec.kinetic = vec![
        parse_expr(KINETIC_TRANSLATION)?,
        parse_expr(KINETIC_ROTATION_FULL)?,
    ];
    Ok(spec)
}

/// Approach (ii) in the small-angle form of Eq. 2.29.
pub fn try_eight_dof_small_angle_spec() -> Result<ModelSpec, ParseError> {
    let mut spec = try_eight_dof_spec()?;
    spec.name = "EightDofSmallAngle".into();
    spec.gyroscopic.clear();
    spec.kinetic = vec![
        parse_expr(KINETIC_TRANSLATION)?,
        parse_expr(KINETIC_ROTATION_SMALL)?,
    ];
    Ok(spec)
}

/// Approach (i) with V from the curvature integral.
pub fn try_eight_dof_integral_spec() -> Result<ModelSpec, ParseError> {
    let mut spec = try_eight_dof_spec()?;
    spec.name = "EightDofIntegral".into();
    spec.variables = vec![d("z")];
    spec.definitions = definitions(&CURVATURES)?;
    spec.potential = vec![parse_expr(POTENTIAL_INTEGRAL)?];
    Ok(spec)
}

/// The direct F = ma form.
pub fn try_eight_dof_newton_spec() -> Result<ModelSpec, ParseError> {
    let mut spec = try_eight_dof_spec()?;
    spec.name = "EightDofNewton".into();
    spec.kinetic.clear();
    spec.potential.clear();
    spec.definitions = definitions(&[("k", "3 * ei / l.powi(3)")])?;
    spec.newton = NEWTON
        .iter()
        .map(|(q, lhs, rhs)| {
            Ok(NewtonDecl {
                coordinate: d(q),
                lhs: parse_expr(lhs)?,
                rhs: parse_expr(rhs)?,
            })
        })
        .collect::<Result<_, ParseError>>()?;
    Ok(spec)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::derive_model;

    #[test]
    fn every_form_gives_eq_2_18() {
        let base = derive_model(&eight_dof_spec()).unwrap();
        for spec in [
            try_eight_dof_euler_spec(),
            try_eight_dof_small_angle_spec(),
            try_eight_dof_integral_spec(),
            try_eight_dof_newton_spec(),
        ] {
            let spec = spec.unwrap();
            let d = derive_model(&spec).unwrap_or_else(|e| panic!("{}: {e:?}", spec.name));
            assert_eq!(d.mass, base.mass, "{}", spec.name);
            assert_eq!(d.damping, base.damping, "{}", spec.name);
            assert_eq!(d.gyroscopic, base.gyroscopic, "{}", spec.name);
            assert_eq!(d.stiffness, base.stiffness, "{}", spec.name);
        }
    }
}
