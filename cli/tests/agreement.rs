//! The run-time derivation of each shipped model file gives the same M, C_b, G, K as the
//! macro-compiled model of the same declaration (one engine serves both).

use rotorgen::{DynMatrices, LinearModel, ModelInfo, SystemMatrices};
use rotorgen_tests::models::{DoublePendulum, EightDof, EightDofEuler, EightDofNewton, Jeffcott};
use rotorgen_tests::reference::{DoublePendulumParams, JeffcottParams};

fn file(name: &str) -> rotorgen::DerivedModel {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/models")
        .join(name);
    rotorgen::file_model::load_model_path(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn assert_same(label: &str, a: &SystemMatrices, b: &SystemMatrices) {
    for (name, x, y) in [
        ("M", &a.mass, &b.mass),
        ("C_b", &a.damping, &b.damping),
        ("G", &a.gyroscopic, &b.gyroscopic),
        ("K", &a.stiffness, &b.stiffness),
    ] {
        assert_eq!(x.shape(), y.shape(), "{label} {name}");
        for (u, v) in x.iter().zip(y.iter()) {
            let tol = 1e-13 * u.abs().max(v.abs());
            assert!((u - v).abs() <= tol, "{label} {name}: {u} vs {v}");
        }
    }
}

/// Sets every parameter of the compiled model from the file model (the file's defaults).
fn with_file_params<T: ModelInfo>(mut m: T, f: &rotorgen::DerivedModel) -> T {
    for p in m.params() {
        m.set_param(p.key, f.param(p.key).unwrap()).unwrap();
    }
    m
}

fn check<const N: usize, T: LinearModel<N>>(label: &str, compiled: T, f: &rotorgen::DerivedModel) {
    let compiled = with_file_params(compiled, f);
    let a = SystemMatrices::from_model(&compiled);
    let b = f.matrices_at(0.0).unwrap();
    assert_same(label, &a, &b);
    assert_eq!(
        compiled
            .dof_names()
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>(),
        f.dof_names(),
        "{label}"
    );
    // Equal symbolic entries too (the same canonical text).
    let eq = compiled.equations();
    let d = f.derivation();
    let text = |m: &rotorgen::lagrange::SparseMatrix| -> Vec<(usize, usize, String)> {
        m.entries
            .iter()
            .map(|(i, j, e)| (*i, *j, d.names.text(e)))
            .collect()
    };
    let own = |m: &rotorgen::MatrixEquations| -> Vec<(usize, usize, String)> {
        m.entries
            .iter()
            .map(|(i, j, t)| (*i, *j, t.to_string()))
            .collect()
    };
    assert_eq!(own(&eq.mass), text(&d.mass), "{label} M");
    assert_eq!(own(&eq.stiffness), text(&d.stiffness), "{label} K");
    assert_eq!(own(&eq.gyroscopic), text(&d.gyroscopic), "{label} G");
}

#[test]
fn eight_dof_file_equals_the_macro_model() {
    check("eight_dof", EightDof::default(), &file("eight_dof.toml"));
}

#[test]
fn euler_and_newton_files_equal_their_macro_models() {
    check(
        "euler",
        EightDofEuler::default(),
        &file("eight_dof_euler.toml"),
    );
    check(
        "newton",
        EightDofNewton::default(),
        &file("eight_dof_newton.toml"),
    );
}

#[test]
fn jeffcott_and_double_pendulum_files_equal_their_macro_models() {
    check(
        "jeffcott",
        Jeffcott::from(&JeffcottParams::default()),
        &file("jeffcott.toml"),
    );
    check(
        "double_pendulum",
        DoublePendulum::from(&DoublePendulumParams::default()),
        &file("double_pendulum.toml"),
    );
}

#[test]
fn eight_dof_file_equals_the_engine_seed_derivation() {
    let seed =
        rotorgen::lagrange::derive_model(&rotorgen::lagrange::seed::eight_dof_spec()).unwrap();
    let f = file("eight_dof.toml");
    let d = f.derivation();
    let text = |d: &rotorgen::lagrange::Derivation, m: &rotorgen::lagrange::SparseMatrix| {
        m.entries
            .iter()
            .map(|(i, j, e)| (*i, *j, d.names.text(e)))
            .collect::<Vec<_>>()
    };
    assert_eq!(text(d, &d.mass), text(&seed, &seed.mass));
    assert_eq!(text(d, &d.damping), text(&seed, &seed.damping));
    assert_eq!(text(d, &d.gyroscopic), text(&seed, &seed.gyroscopic));
    assert_eq!(text(d, &d.stiffness), text(&seed, &seed.stiffness));
}
