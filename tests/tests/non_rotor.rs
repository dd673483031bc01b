//! The macro is general: the Jeffcott rotor and a planar double pendulum, against closed forms.

use nalgebra::Matrix2;
use proptest::prelude::*;
use rotorgen::LinearModel;
use rotorgen_tests::models::{DoublePendulum, Jeffcott};
use rotorgen_tests::reference::{self, double_pendulum as dp, jeffcott as jc, max_rel_diff};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1e-300)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn jeffcott_matrices_and_eigenvalues(p in reference::params::jeffcott_params()) {
        let m = Jeffcott::from(&p);
        prop_assert!(max_rel_diff(&m.mass(), &jc::mass(&p)) <= 1e-12);
        prop_assert!(max_rel_diff(&m.damping(), &jc::damping(&p)) <= 1e-12);
        prop_assert!(max_rel_diff(&m.stiffness(), &jc::stiffness(&p)) <= 1e-12);
        prop_assert!(m.gyroscopic().iter().all(|v| *v == 0.0));
        // λ = −c/2m ± i√(k/m − (c/2m)²) solves det(M λ² + C λ + K) = 0 for the derived matrices.
        for lambda in jc::eigenvalues(&p) {
            let (mm, cc, kk) = (m.mass()[(0, 0)], m.damping()[(0, 0)], m.stiffness()[(0, 0)]);
            let r = lambda * lambda * mm + lambda * cc + kk;
            prop_assert!(r.norm() <= 1e-9 * kk, "residual {}", r.norm());
        }
    }

    #[test]
    fn double_pendulum_matrices_and_frequencies(p in reference::params::double_pendulum_params()) {
        let m = DoublePendulum::from(&p);
        prop_assert!(max_rel_diff(&m.mass(), &dp::mass(&p)) <= 1e-12);
        prop_assert!(max_rel_diff(&m.stiffness(), &dp::stiffness(&p)) <= 1e-12);
        prop_assert!(m.damping().iter().all(|v| *v == 0.0));
        // det(K − ω² M) = 0 at the closed-form frequencies.
        for w2 in dp::natural_frequencies_squared(&p) {
            let d: Matrix2<f64> = m.stiffness() - m.mass() * w2;
            let scale = (m.stiffness().norm() + w2 * m.mass().norm()).powi(2);
            prop_assert!(d.determinant().abs() <= 1e-10 * scale);
        }
    }
}

#[test]
fn double_pendulum_equal_masses_and_lengths() {
    // ω² = (g/l)(2 ∓ √2)
    let m = DoublePendulum {
        m1: 1.0,
        m2: 1.0,
        l1: 0.5,
        l2: 0.5,
        g: 9.81,
    };
    let minv = m.mass().try_inverse().unwrap();
    let eig = (minv * m.stiffness()).complex_eigenvalues();
    let mut w2: Vec<f64> = eig.iter().map(|c| c.re).collect();
    w2.sort_by(f64::total_cmp);
    let g_l = 9.81 / 0.5;
    assert!(close(w2[0], g_l * (2.0 - 2f64.sqrt()), 1e-12), "{w2:?}");
    assert!(close(w2[1], g_l * (2.0 + 2f64.sqrt()), 1e-12), "{w2:?}");
}
