//! The engine alone derives the 8-DOF rotor (approach (i)) and reproduces Eq. 2.18.

use rotorgen_lagrange::parse::parse_expr;
use rotorgen_lagrange::{ModelSpec, derive_model, seed};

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

/// A deliberately wrong sign in ωz (Ω + θ̇y sin θx) changes G: the cross-check catches it.
#[test]
fn a_wrong_sign_in_the_spin_energy_is_caught() {
    let right = derive_model(&seed::try_eight_dof_euler_spec().unwrap()).unwrap();
    let mut spec = seed::try_eight_dof_euler_spec().unwrap();
    let wz = spec
        .definitions
        .iter_mut()
        .find(|d| d.name.name == "wz")
        .unwrap();
    wz.value = parse_expr("omega + dot(theta_y) * theta_x.sin()").unwrap();
    let wrong = derive_model(&spec).unwrap();
    assert_eq!(right.mass, wrong.mass);
    assert_ne!(right.gyroscopic, wrong.gyroscopic);
    assert_eq!(wrong.names.text(&wrong.gyroscopic.get(4, 5)), "-ip");
}

/// A free z outside the integral is an error that points at the expression.
#[test]
fn a_free_integration_variable_is_an_error() {
    let mut spec = seed::try_eight_dof_integral_spec().unwrap();
    spec.potential = vec![parse_expr("ei * xl.powi(2)").unwrap()];
    let errs = derive_model(&spec).unwrap_err();
    assert!(
        errs[0].to_string().contains("integration variable `z`"),
        "{}",
        errs[0]
    );
}
