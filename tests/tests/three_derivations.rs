//! The book's three derivations (plus the small-angle variant and V from the curvature
//! integral), each declared from its own inputs, give the same M, C_b, G, K: symbolically
//! (canonical forms) and numerically, and all equal the hand-typed Eq. 2.18.

use proptest::prelude::*;
use rotorgen::{Equations, LinearModel, ModelInfo};
use rotorgen_tests::models::{
    EightDof, EightDofEuler, EightDofIntegral, EightDofNewton, EightDofSmallAngle,
};
use rotorgen_tests::reference::{self, eight_dof as eq218, max_rel_diff};

type Mat8 = nalgebra::SMatrix<f64, 8, 8>;

fn forms() -> [(&'static str, &'static Equations); 5] {
    [
        ("(i) gyroscopic force", EightDof::equations()),
        ("(ii) Euler angles", EightDofEuler::equations()),
        ("(ii) small angle", EightDofSmallAngle::equations()),
        ("F = ma", EightDofNewton::equations()),
        ("(i) V by integration", EightDofIntegral::equations()),
    ]
}

#[test]
fn symbolically_identical() {
    let base = EightDof::equations();
    for (name, eq) in forms() {
        assert_eq!(eq.mass.entries, base.mass.entries, "{name}: M");
        assert_eq!(eq.damping.entries, base.damping.entries, "{name}: C_b");
        assert_eq!(eq.gyroscopic.entries, base.gyroscopic.entries, "{name}: G");
        assert_eq!(eq.stiffness.entries, base.stiffness.entries, "{name}: K");
        assert_eq!(eq.stiffness.text, base.stiffness.text, "{name}: printed K");
    }
    assert_eq!(base.gyroscopic.entries, &[(4, 5, "ip"), (5, 4, "-ip")]);
}

#[test]
fn spin_energy_leaves_a_constant_and_no_forcing() {
    // ½ IP Ω² does not enter the equations; nothing is left on the right-hand side.
    for (name, eq) in forms() {
        assert!(
            eq.forcing.entries.is_empty(),
            "{name}: {:?}",
            eq.forcing.entries
        );
    }
}

fn matrices(m: &impl LinearModel<8>) -> [Mat8; 4] {
    [m.mass(), m.damping(), m.gyroscopic(), m.stiffness()]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn numerically_identical(p in reference::params::eight_dof_params()) {
        let base = EightDof::from(&p);
        let hand = [eq218::mass(&p), eq218::damping(&p), eq218::gyroscopic(&p), eq218::stiffness(&p)];
        let all = [
            matrices(&base),
            matrices(&EightDofEuler::from(base)),
            matrices(&EightDofSmallAngle::from(base)),
            matrices(&EightDofNewton::from(base)),
            matrices(&EightDofIntegral::from(base)),
        ];
        for (form, mats) in all.iter().enumerate() {
            for (k, (m, h)) in mats.iter().zip(&hand).enumerate() {
                prop_assert!(max_rel_diff(m, h) <= 1e-12, "form {} matrix {}", form, k);
            }
        }
    }
}

#[test]
fn generated_source_of_each_form() {
    insta::assert_snapshot!("euler", EightDofEuler::generated_source());
    insta::assert_snapshot!("small_angle", EightDofSmallAngle::generated_source());
    insta::assert_snapshot!("newton", EightDofNewton::generated_source());
    insta::assert_snapshot!("integral", EightDofIntegral::generated_source());
}

#[test]
fn every_form_names_its_parameters_alike() {
    let keys = |m: &dyn ModelInfo| m.params().iter().map(|p| p.key).collect::<Vec<_>>();
    let base = keys(&EightDof::default());
    assert_eq!(keys(&EightDofEuler::default()), base);
    assert_eq!(keys(&EightDofNewton::default()), base);
    assert_eq!(keys(&EightDofIntegral::default()), base);
}
