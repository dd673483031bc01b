//! Parameter sensitivities of the 8-DOF rotor, checked by independent routes:
//! - the generated derivative matrices ∂M/∂p, ∂C_b/∂p, ∂G/∂p, ∂K/∂p against central
//!   differences of Eq. 2.18 typed by hand (`reference::eight_dof`), for all 23 parameters;
//! - dλ/dp, d(frequency)/dp and d(log dec)/dp against central differences of re-solved
//!   eigenvalues (the model at p ± h);
//! - the run-time engine's derivatives of the model file against the macro's;
//! - an isotropic rotor at rest: the double eigenvalues are reported as not differentiable.

use rotorgen::analysis::modal_analysis;
use rotorgen::analysis::sensitivity::{
    ModeDerivatives, NotDifferentiable, ParamSensitivity, sensitivity_analysis,
};
use rotorgen::{Bearing, DynMatrices, MatrixKind, ModelInfo};
use rotorgen_tests::models::EightDof;
use rotorgen_tests::reference::{EightDofParams, eight_dof as eq218};

const SPIN: f64 = 1500.0; // rad/s

/// Sets parameter `key` of the reference parameter set.
fn set(p: &mut EightDofParams, key: &str, v: f64) {
    let fields = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];
    match key {
        "m1" => p.m1 = v,
        "m2" => p.m2 = v,
        "m3" => p.m3 = v,
        "it" => p.it = v,
        "ip" => p.ip = v,
        "ei" => p.ei = v,
        "l" => p.l = v,
        _ => {
            let (b, f) = key.split_once('.').unwrap();
            let i = fields.iter().position(|x| *x == f).unwrap();
            match b {
                "bearing1" => p.bearing1[i] = v,
                "bearing2" => p.bearing2[i] = v,
                _ => panic!("unknown key {key}"),
            }
        }
    }
}

fn reference_matrix(p: &EightDofParams, which: MatrixKind) -> eq218::Mat8 {
    match which {
        MatrixKind::Mass => eq218::mass(p),
        MatrixKind::Damping => eq218::damping(p),
        MatrixKind::Gyroscopic => eq218::gyroscopic(p),
        MatrixKind::Stiffness => eq218::stiffness(p),
    }
}

#[test]
fn derivative_matrices_match_central_differences_of_eq_2_18() {
    let model = EightDof::default();
    let ders = model.matrix_derivatives().expect("generated");
    assert_eq!(ders.keys.len(), 23);
    let base = EightDofParams::default();
    let mut checked = 0;
    for (k, key) in ders.keys.iter().enumerate() {
        let v = model.param(key).unwrap();
        let h = 1e-4 * v.abs().max(1e-3);
        let (mut hi, mut lo) = (base, base);
        set(&mut hi, key, v + h);
        set(&mut lo, key, v - h);
        for which in [
            MatrixKind::Mass,
            MatrixKind::Damping,
            MatrixKind::Gyroscopic,
            MatrixKind::Stiffness,
        ] {
            let fd = (reference_matrix(&hi, which) - reference_matrix(&lo, which)) / (2.0 * h);
            let exact = ders.dense(k, which, 8);
            let scale = fd.amax().max(exact.amax()).max(1e-300);
            for i in 0..8 {
                for j in 0..8 {
                    let (a, b) = (exact[(i, j)], fd[(i, j)]);
                    assert!(
                        (a - b).abs() <= 1e-7 * scale,
                        "∂{which:?}[{i},{j}]/∂{key}: generated {a}, central difference {b}"
                    );
                    checked += usize::from(a != 0.0);
                }
            }
        }
    }
    // Every nonzero generated entry was compared; the list holds no zeros.
    assert_eq!(checked, ders.entries.len());
}

/// The eigenvalues at `spin` with parameter `key` set to `v`.
fn eigenvalues(key: &str, v: f64) -> Vec<(num_complex::Complex64, f64, f64)> {
    let mut model = EightDof::default();
    model.set_param(key, v).unwrap();
    modal_analysis(&model, SPIN)
        .unwrap()
        .modes
        .iter()
        .map(|m| (m.eigenvalue, m.damped_natural_frequency_hz, m.log_dec))
        .collect()
}

fn params_of(d: &ModeDerivatives) -> &[ParamSensitivity] {
    match d {
        ModeDerivatives::Differentiable(p) => p,
        ModeDerivatives::NotDifferentiable(why) => panic!("not differentiable: {why}"),
    }
}

#[test]
fn eigenvalue_derivatives_match_central_differences() {
    let model = EightDof::default();
    let s = sensitivity_analysis(&model, SPIN).unwrap();
    assert_eq!(s.modes.len(), 8);
    let keys: Vec<&str> = model.params().iter().map(|p| p.key).collect();
    for (k, key) in keys.iter().enumerate() {
        let v = model.param(key).unwrap();
        let h = 1e-6 * v.abs();
        let (hi, lo) = (eigenvalues(key, v + h), eigenvalues(key, v - h));
        for (mode, (a, b)) in s.modes.iter().zip(hi.iter().zip(&lo)) {
            let p = &params_of(&mode.derivatives)[k];
            assert_eq!(p.parameter, *key);
            let fd = (a.0 - b.0) / (2.0 * h);
            // Normalised (p·dλ/dp, 1/s) against the eigenvalue's size.
            let tol = 1e-6 * mode.eigenvalue.norm();
            assert!(
                ((p.d_eigenvalue - fd) * v).norm() <= tol,
                "mode {} ∂λ/∂{key}: exact {}, central difference {fd}",
                mode.index,
                p.d_eigenvalue
            );
            let fd_f = (a.1 - b.1) / (2.0 * h);
            assert!(((p.d_frequency_hz - fd_f) * v).abs() <= tol / 6.0);
            let fd_d = (a.2 - b.2) / (2.0 * h);
            assert!(
                ((p.d_log_dec - fd_d) * v).abs() <= 1e-6 * (1.0 + mode.log_dec.abs()),
                "mode {} ∂δ/∂{key}: exact {}, central difference {fd_d}",
                mode.index,
                p.d_log_dec
            );
            assert_eq!(p.normalised_d_log_dec, v * p.d_log_dec);
        }
    }
}

#[test]
fn model_file_derivatives_equal_the_macros() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/models/eight_dof.toml"
    );
    let file = rotorgen::file_model::load_model_path(std::path::Path::new(path)).unwrap();
    let from_file = file.matrix_derivatives_at(SPIN).unwrap().unwrap();
    let from_macro = EightDof::default().matrix_derivatives().unwrap();
    // The file also declares the unbalance (parameters outside the matrices: no entries).
    let key_of = |d: &rotorgen::MatrixDerivatives, k: usize| d.keys[k].clone();
    assert_eq!(from_file.entries.len(), from_macro.entries.len());
    for (a, b) in from_file.entries.iter().zip(&from_macro.entries) {
        assert_eq!(key_of(&from_file, a.param), key_of(&from_macro, b.param));
        assert_eq!((a.matrix, a.row, a.col), (b.matrix, b.row, b.col));
        assert!((a.value - b.value).abs() <= 1e-12 * b.value.abs());
    }
    // And the sensitivities through the run-time model equal the macro model's.
    let (sf, sm) = (
        sensitivity_analysis(&file, SPIN).unwrap(),
        sensitivity_analysis(&EightDof::default(), SPIN).unwrap(),
    );
    for (a, b) in sf.modes.iter().zip(&sm.modes) {
        let by_key = params_of(&a.derivatives);
        for y in params_of(&b.derivatives) {
            let x = by_key.iter().find(|x| x.parameter == y.parameter).unwrap();
            let tol = 1e-9 * y.d_eigenvalue.norm();
            assert!(
                (x.d_eigenvalue - y.d_eigenvalue).norm() <= tol,
                "{}",
                y.parameter
            );
        }
        let mut unbalance = by_key
            .iter()
            .filter(|x| x.parameter.starts_with("unbalance."));
        assert!(unbalance.clone().count() == 4 && unbalance.all(|x| x.d_eigenvalue.norm() == 0.0));
    }
}

#[test]
fn an_isotropic_rotor_at_rest_has_repeated_eigenvalues_not_derivatives() {
    let model = EightDof {
        bearing1: Bearing::isotropic(1e7, 2000.0),
        bearing2: Bearing::isotropic(1e7, 2000.0),
        ..EightDof::default()
    };
    let s = sensitivity_analysis(&model, 0.0).unwrap();
    assert_eq!(s.modes.len(), 8);
    for m in &s.modes {
        match &m.derivatives {
            ModeDerivatives::NotDifferentiable(NotDifferentiable::Repeated { with, .. }) => {
                assert_eq!(*with, m.index ^ 1, "pairs are adjacent modes");
            }
            other => panic!("mode {}: expected repeated, got {other:?}", m.index),
        }
    }
    // Spinning, the pairs split (forward/backward): differentiable again.
    let s = sensitivity_analysis(&model, SPIN).unwrap();
    let split = s
        .modes
        .iter()
        .filter(|m| matches!(m.derivatives, ModeDerivatives::Differentiable(_)))
        .count();
    assert!(split >= 4, "{split} of 8 modes differentiable at speed");
}
