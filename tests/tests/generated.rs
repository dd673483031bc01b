//! The code `#[derive(Model)]` generates for the 8-DOF rotor: a snapshot of its source, and
//! the behaviour of the generated impls (matrices, parameters, equations).
//!
//! The model is the seed's, declared in `models/src/seeds.rs` exactly as a user would; the
//! cross-check tests compare its matrices with the independent reference routes.

use rotorgen::{LinearModel, ModelError, ModelInfo};
use rotorgen_tests::models::EightDof;

fn defaults() -> EightDof {
    EightDof::default()
}

#[test]
fn eight_dof_generated_source() {
    insta::assert_snapshot!(EightDof::generated_source());
}

#[test]
fn eight_dof_equations_read_like_eq_2_18() {
    insta::assert_snapshot!(
        "eight_dof_stiffness_text",
        EightDof::equations().stiffness.text
    );
    let eq = EightDof::equations();
    assert_eq!(eq.mass.entries.len(), 8);
    assert!(eq.stiffness.text.starts_with("3*ei/l^3 *\n"));
    assert!(
        eq.stiffness
            .latex
            .starts_with(r"\frac{3 \mathit{ei}}{l^{3}} \begin{pmatrix}")
    );
    assert!(eq.gyroscopic.entries.contains(&(4, 5, "ip")));
    assert!(eq.gyroscopic.entries.contains(&(5, 4, "-ip")));
    assert!(
        eq.stiffness
            .entries
            .contains(&(0, 0, "3*ei*l^-3 + bearing1.kxx"))
    );
}

#[test]
fn matrices_at_the_default_parameters() {
    let r = defaults();
    let k = 3.0 * r.ei / r.l.powi(3);
    let m = r.mass();
    assert_eq!(
        m,
        nalgebra::SMatrix::<f64, 8, 8>::from_diagonal(&nalgebra::SVector::<f64, 8>::from([
            5.0, 5.0, 30.0, 30.0, 0.16875, 0.16875, 5.0, 5.0
        ]))
    );
    let s = r.stiffness();
    assert!((s[(0, 0)] - (k + 1.0e7)).abs() <= 1e-9 * s[(0, 0)].abs());
    assert!((s[(4, 4)] - 2.0 * k * r.l * r.l).abs() <= 1e-12 * s[(4, 4)].abs());
    assert_eq!(s[(1, 0)], -2.0e6);
    let g = r.gyroscopic();
    assert_eq!((g[(4, 5)], g[(5, 4)]), (0.3375, -0.3375));
    let c = r.damping_at(100.0);
    assert_eq!(c[(4, 5)], 33.75);
    assert_eq!(r.damping()[(7, 6)], 50.0);
    assert_eq!(r.system_matrices().ndof(), 8);
}

#[test]
fn model_info() {
    let mut r = defaults();
    assert_eq!(r.name(), "EightDof");
    assert_eq!(EightDof::DOF_NAMES[4], "theta_x");
    assert_eq!(r.dof_names(), &EightDof::DOF_NAMES);
    assert_eq!(r.spin_symbol(), Some("omega"));
    assert_eq!(r.params().len(), 7 + 16);
    let info = |key: &str| *r.params().iter().find(|p| p.key == key).unwrap();
    assert!(info("m1").positive && info("it").positive && !info("ip").positive);
    assert!(info("l").nonzero && !info("bearing1.kxx").nonzero);
    assert_eq!(r.param("bearing2.kyx"), Ok(-1.5e6));
    r.set_param("bearing2.kyx", 7.0).unwrap();
    assert_eq!(r.bearing2.kyx, 7.0);
    assert_eq!(r.stiffness()[(7, 6)], 7.0);
    let err = r.param("bearing3.kxx").unwrap_err();
    assert!(
        matches!(&err, ModelError::UnknownParameter { known, .. } if known.starts_with("m1, m2, m3, it, ip, ei, l, bearing1.kxx"))
    );
    assert!(r.set_param("nope", 1.0).is_err());
    assert!(r.validate().is_ok());
    r.m2 = -1.0;
    assert!(matches!(r.validate(), Err(ModelError::NotPositive { .. })));
    assert_eq!(r.equations(), EightDof::equations());
    assert_eq!(
        ModelInfo::generated_source(&r),
        EightDof::generated_source()
    );
}

#[test]
fn usable_as_dyn_model_info() {
    let r: Box<dyn ModelInfo> = Box::new(defaults());
    assert_eq!(r.dof_names().len(), 8);
    assert_eq!(r.system_matrices().stiffness[(1, 0)], -2.0e6);
}

/// `system_matrices` fills heap matrices with the same generated code as the statically sized
/// `mass()` … `stiffness()`: the two must agree entry for entry, for every seed model.
#[test]
fn system_matrices_equal_the_static_matrices() {
    use rotorgen::SystemMatrices;
    use rotorgen_tests::models::{
        DoublePendulum, EightDofEuler, EightDofIntegral, EightDofNewton, EightDofSmallAngle,
        Jeffcott,
    };
    fn same<const N: usize, T: LinearModel<N>>(model: &T) {
        assert_eq!(
            model.system_matrices(),
            SystemMatrices::from_model(model),
            "{}",
            model.name()
        );
    }
    let mut eight = defaults();
    eight.set_param("bearing1.kxy", 1.25e6).unwrap();
    same(&eight);
    same(&EightDofEuler::default());
    same(&EightDofSmallAngle::default());
    same(&EightDofNewton::default());
    same(&EightDofIntegral::default());
    same(&Jeffcott {
        m: 2.0,
        k: 800.0,
        c: 4.0,
    });
    same(&DoublePendulum {
        m1: 1.0,
        m2: 0.5,
        l1: 1.2,
        l2: 0.7,
        g: 9.81,
    });
}
