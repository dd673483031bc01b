//! The engine alone derives the 8-DOF rotor (approach (i)) and reproduces Eq. 2.18.

use rotorgen_lagrange::parse::parse_expr;
use rotorgen_lagrange::{Decl, Loc, ModelSpec, derive_model};

fn d(name: &str) -> Decl {
    Decl::new(name, Loc(0))
}

fn eight_dof_spec() -> ModelSpec {
    rotorgen_lagrange::seed::try_eight_dof_spec().unwrap()
}

#[test]
fn eight_dof_matrices_read_like_eq_2_18() {
    let der = derive_model(&eight_dof_spec()).unwrap();
    let n = &der.names;
    let text = |m: &rotorgen_lagrange::SparseMatrix, i, j| n.text(&m.get(i, j));
    // M
    assert_eq!(text(&der.mass, 0, 0), "m1");
    assert_eq!(text(&der.mass, 4, 4), "it");
    assert_eq!(text(&der.mass, 7, 7), "m3");
    assert_eq!(der.mass.entries.len(), 8);
    // C_b and G
    assert_eq!(text(&der.damping, 0, 1), "bearing1.cxy");
    assert_eq!(text(&der.damping, 7, 6), "bearing2.cyx");
    assert_eq!(der.damping.entries.len(), 8);
    assert_eq!(text(&der.gyroscopic, 4, 5), "ip");
    assert_eq!(text(&der.gyroscopic, 5, 4), "-ip");
    assert_eq!(der.gyroscopic.entries.len(), 2);
    // K
    assert_eq!(text(&der.stiffness, 0, 0), "3*ei*l^-3 + bearing1.kxx");
    assert_eq!(text(&der.stiffness, 0, 5), "3*ei*l^-2");
    assert_eq!(text(&der.stiffness, 4, 1), "-3*ei*l^-2");
    assert_eq!(text(&der.stiffness, 4, 4), "6*ei*l^-1");
    assert_eq!(text(&der.stiffness, 1, 0), "bearing1.kyx");
    assert_eq!(text(&der.stiffness, 2, 6), "-3*ei*l^-3");
    assert!(der.forcing.iter().all(|f| f.is_zero()));
    // masses and inertias positive; l is a divisor
    let idx = |k: &str| n.params.iter().position(|p| p == k).unwrap();
    assert!(der.constraints[idx("m1")].positive);
    assert!(der.constraints[idx("it")].positive);
    assert!(!der.constraints[idx("ip")].positive);
    assert!(der.constraints[idx("l")].nonzero);
}

/// Approach (ii): the disk's spin energy through Euler angles, no gyroscopic force.
#[test]
fn euler_angle_spin_energy_gives_the_same_matrices() {
    let base = eight_dof_spec();
    let mut spec = base.clone();
    spec.gyroscopic.clear();
    spec.definitions = vec![
        rotorgen_lagrange::Definition {
            name: d("phi"),
            value: parse_expr("omega * t").unwrap(),
        },
        rotorgen_lagrange::Definition {
            name: d("wx"),
            value: parse_expr(
                "dot(theta_y) * phi.sin() * theta_x.cos() + dot(theta_x) * phi.cos()",
            )
            .unwrap(),
        },
        rotorgen_lagrange::Definition {
            name: d("wy"),
            value: parse_expr(
                "dot(theta_y) * phi.cos() * theta_x.cos() - dot(theta_x) * phi.sin()",
            )
            .unwrap(),
        },
        rotorgen_lagrange::Definition {
            name: d("wz"),
            value: parse_expr("omega - dot(theta_y) * theta_x.sin()").unwrap(),
        },
    ];
    spec.kinetic = vec![
        parse_expr(
            "0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2)) + m2 * (dot(x2).powi(2) + dot(y2).powi(2))
             + m3 * (dot(x3).powi(2) + dot(y3).powi(2)))",
        )
        .unwrap(),
        parse_expr("0.5 * (it * (wx.powi(2) + wy.powi(2)) + ip * wz.powi(2))").unwrap(),
    ];
    let a = derive_model(&base).unwrap();
    let b = derive_model(&spec).unwrap();
    assert_eq!(a.mass, b.mass);
    assert_eq!(a.damping, b.damping);
    assert_eq!(a.gyroscopic, b.gyroscopic);
    assert_eq!(a.stiffness, b.stiffness);
    // and a wrong sign in ωz flips G
    spec.definitions[3].value = parse_expr("omega + dot(theta_y) * theta_x.sin()").unwrap();
    let c = derive_model(&spec).unwrap();
    assert_ne!(a.gyroscopic, c.gyroscopic);
}

/// V from the beam-deflection model (Eqs. 2.5–2.10): curvatures of the two half shafts,
/// integrated exactly over [0, L] and [L, 2L], equal Eq. 2.11.
#[test]
fn potential_from_the_curvature_integral_equals_eq_2_11() {
    let base = eight_dof_spec();
    let mut spec = base.clone();
    spec.variables = vec![d("z")];
    let def = |name: &str, value: &str| rotorgen_lagrange::Definition {
        name: d(name),
        value: parse_expr(value).unwrap(),
    };
    spec.definitions = vec![
        def("xl", "3 / l.powi(3) * (x1 - x2 + l * theta_y) * z"),
        def("yl", "3 / l.powi(3) * (y1 - y2 - l * theta_x) * z"),
        def(
            "xr",
            "3 / l.powi(3) * (x3 - x2 - l * theta_y) * (2 * l - z)",
        ),
        def(
            "yr",
            "3 / l.powi(3) * (y3 - y2 + l * theta_x) * (2 * l - z)",
        ),
    ];
    spec.potential = vec![parse_expr(
        "ei / 2 * (integrate(xl.powi(2) + yl.powi(2), z, 0, l) + integrate(xr.powi(2) + yr.powi(2), z, l, 2 * l))",
    )
    .unwrap()];
    let a = derive_model(&base).unwrap();
    let b = derive_model(&spec).unwrap();
    assert_eq!(a.stiffness, b.stiffness);
    assert_eq!(a.mass, b.mass);
    // A free z outside the integral is an error that points at the expression.
    spec.potential = vec![parse_expr("ei * xl.powi(2)").unwrap()];
    let errs = derive_model(&spec).unwrap_err();
    assert!(
        errs[0].to_string().contains("integration variable `z`"),
        "{}",
        errs[0]
    );
}
