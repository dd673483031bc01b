//! Self-checks of the independent reference routes in `rotorgen_tests::reference`: the
//! hand-typed matrices, the closed forms and the num-dual route must agree with each other
//! before anything else is checked against them.

use nalgebra::{Complex, SMatrix, SVector};
use proptest::prelude::*;
use rotorgen_tests::reference::eight_dof::{THETA_X, THETA_Y, X1, X2, X3, Y1, Y2, Y3};
use rotorgen_tests::reference::numdual::{self, Lagrangian};
use rotorgen_tests::reference::params::{
    self, DoublePendulumParams, EightDofParams, JeffcottParams, KXY, KYX,
};
use rotorgen_tests::reference::{
    double_pendulum, eight_dof, jeffcott, max_rel_diff, max_scaled_diff,
};

const REL: f64 = 1e-12;

fn check_eight_dof_hand_vs_numdual(p: &EightDofParams) -> Result<(), TestCaseError> {
    let nd = numdual::eight_dof::matrices(p);
    let pairs = [
        ("M", eight_dof::mass(p), nd.mass),
        ("C_b", eight_dof::damping(p), nd.damping),
        ("G", eight_dof::gyroscopic(p), nd.gyroscopic),
        ("K", eight_dof::stiffness(p), nd.stiffness),
    ];
    for (name, hand, auto) in pairs {
        let d = max_rel_diff(&hand, &auto);
        prop_assert!(
            d <= REL,
            "{}: max rel diff {:e}\nhand {}\nnum-dual {}",
            name,
            d,
            hand,
            auto
        );
    }
    // The convenience accessors return the same matrices.
    prop_assert_eq!(numdual::eight_dof::stiffness(p), nd.stiffness);
    prop_assert_eq!(numdual::eight_dof::gyroscopic(p), nd.gyroscopic);
    Ok(())
}

/// The doc's expanded V (the polynomial under "Potential energy from the beam-deflection
/// model"), typed as written, with the sum of the terms' magnitudes for a rounding scale.
fn doc_potential(p: &EightDofParams, q: &[f64; 8]) -> (f64, f64) {
    let l = p.l;
    let (x1, y1, x2, y2, tx, ty, x3, y3) = (
        q[X1], q[Y1], q[X2], q[Y2], q[THETA_X], q[THETA_Y], q[X3], q[Y3],
    );
    let terms = [
        x1 * x1,
        2.0 * x2 * x2,
        x3 * x3,
        -2.0 * x1 * x2,
        -2.0 * x2 * x3,
        2.0 * l * x1 * ty,
        -2.0 * l * x3 * ty,
        2.0 * l * l * ty * ty,
        y1 * y1,
        2.0 * y2 * y2,
        y3 * y3,
        -2.0 * y1 * y2,
        -2.0 * y2 * y3,
        -2.0 * l * y1 * tx,
        2.0 * l * y3 * tx,
        2.0 * l * l * tx * tx,
    ];
    let f = 3.0 * p.ei / (2.0 * l.powi(3));
    (
        f * terms.iter().sum::<f64>(),
        f * terms.iter().map(|t| t.abs()).sum::<f64>(),
    )
}

/// The doc's "Direct F = ma" beam reactions, as written, in coordinate order.
fn doc_beam_reactions(p: &EightDofParams, q: &[f64; 8]) -> [f64; 8] {
    let l = p.l;
    let k = 3.0 * p.ei / l.powi(3);
    let (x1, y1, x2, y2, tx, ty, x3, y3) = (
        q[X1], q[Y1], q[X2], q[Y2], q[THETA_X], q[THETA_Y], q[X3], q[Y3],
    );
    [
        k * (-x1 + x2 - l * ty),
        k * (-y1 + y2 + l * tx),
        k * (x1 - 2.0 * x2 + x3),
        k * (y1 - 2.0 * y2 + y3),
        k * (l * y1 - 2.0 * l * l * tx - l * y3),
        k * (-l * x1 - 2.0 * l * l * ty + l * x3),
        k * (x2 - x3 + l * ty),
        k * (y2 - y3 - l * tx),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Eq. 2.18 typed by hand == the num-dual route (approach (i)), 256 random parameter sets,
    /// every entry to 1e-12 relative (zero pattern exact).
    #[test]
    fn eight_dof_hand_typed_matches_numdual(p in params::eight_dof_params()) {
        check_eight_dof_hand_vs_numdual(&p)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The quadrature strain energy (cubic shapes from their boundary conditions) equals the
    /// doc's expanded polynomial V.
    #[test]
    fn eight_dof_potential_matches_doc_polynomial(
        p in params::eight_dof_params(),
        q in proptest::array::uniform8(-1.0f64..1.0),
    ) {
        let v = numdual::eight_dof::potential_energy(&p, &SVector::from(q));
        let (doc, scale) = doc_potential(&p, &q);
        prop_assert!((v - doc).abs() <= 1e-13 * scale, "V {} vs doc {}", v, doc);
    }

    /// The doc's direct-F=ma beam reactions are −∂V/∂q.
    #[test]
    fn eight_dof_doc_beam_reactions_are_minus_grad_v(
        p in params::eight_dof_params(),
        q in proptest::array::uniform8(-1.0f64..1.0),
    ) {
        let (_, grad) = num_dual::gradient(
            |q: SVector<num_dual::DualSVec64<8>, 8>| numdual::eight_dof::potential_energy(&p, &q),
            &SVector::from(q),
        );
        let reactions = doc_beam_reactions(&p, &q);
        let k = 3.0 * p.ei / p.l.powi(3);
        let scale = k * q.iter().map(|v| v.abs()).sum::<f64>() * (1.0 + p.l).powi(2);
        for i in 0..8 {
            prop_assert!(
                (reactions[i] + grad[i]).abs() <= 1e-13 * scale,
                "dof {}: doc reaction {} vs -dV/dq {}", eight_dof::COORDINATES[i], reactions[i], -grad[i]
            );
        }
    }

    /// Approach (ii) (spin in T through Euler angles) gives approach (i)'s M, C_b, G and K at
    /// random spin speeds (0–30 000 rpm) and times.
    #[test]
    fn eight_dof_spin_energy_matches_gyro_force(
        p in params::eight_dof_params(),
        omega in 0.0f64..3141.6,
        t in 0.0f64..10.0,
    ) {
        let i = numdual::eight_dof::matrices(&p);
        let ii = numdual::eight_dof::spin_energy_matrices(&p, omega, t);
        for (name, a, b) in [
            ("M", i.mass, ii.mass),
            ("C_b", i.damping, ii.damping),
            ("G", i.gyroscopic, ii.gyroscopic),
            ("K", i.stiffness, ii.stiffness),
        ] {
            let d = max_scaled_diff(&a, &b);
            prop_assert!(d <= REL, "{}: {:e}\n(i) {}\n(ii) {}", name, d, a, b);
        }
        let g_t = numdual::eight_dof::spin_energy_gyroscopic(&p, omega, t);
        prop_assert!(max_scaled_diff(&g_t, &eight_dof::gyroscopic(&p)) <= REL);
    }

    /// Jeffcott: num-dual == hand-typed, entrywise.
    #[test]
    fn jeffcott_numdual_matches_hand_typed(p in params::jeffcott_params()) {
        let nd = numdual::jeffcott::matrices(&p);
        prop_assert!(max_rel_diff(&nd.mass, &jeffcott::mass(&p)) <= REL);
        prop_assert!(max_rel_diff(&nd.damping, &jeffcott::damping(&p)) <= REL);
        prop_assert!(max_rel_diff(&nd.gyroscopic, &jeffcott::gyroscopic(&p)) <= REL);
        prop_assert!(max_rel_diff(&nd.stiffness, &jeffcott::stiffness(&p)) <= REL);
    }

    /// Jeffcott: the eigenvalues of the state matrix built from the num-dual matrices are the
    /// closed-form roots, each twice.
    #[test]
    fn jeffcott_eigenvalues_match_closed_form(p in params::jeffcott_params()) {
        check_jeffcott_eigenvalues(&p)?;
    }

    /// Double pendulum: num-dual == hand-typed, and the closed-form ω² are the generalized
    /// eigenvalues of (K, M) from the num-dual matrices.
    #[test]
    fn double_pendulum_numdual_matches_closed_forms(p in params::double_pendulum_params()) {
        let nd = numdual::double_pendulum::matrices(&p);
        prop_assert!(max_rel_diff(&nd.mass, &double_pendulum::mass(&p)) <= REL);
        prop_assert!(max_rel_diff(&nd.stiffness, &double_pendulum::stiffness(&p)) <= REL);
        prop_assert_eq!(nd.damping, SMatrix::<f64, 2, 2>::zeros());
        prop_assert_eq!(nd.gyroscopic, SMatrix::<f64, 2, 2>::zeros());
        let numeric = generalized_eigenvalues(&nd.mass, &nd.stiffness);
        let closed = double_pendulum::natural_frequencies_squared(&p);
        for (a, b) in numeric.iter().zip(closed) {
            prop_assert!((a - b).abs() <= 1e-10 * b, "ω² {} vs closed form {}", a, b);
        }
        // And they are roots of det(K − ω² M).
        for w2 in closed {
            let m = nd.stiffness - nd.mass * w2;
            let scale = (nd.stiffness.amax() + w2 * nd.mass.amax()).powi(2);
            prop_assert!(m.determinant().abs() <= 1e-12 * scale);
        }
    }

    /// The double pendulum's T (with cos(θ1 − θ2)) and V equal the Cartesian point-mass
    /// energies at random states.
    #[test]
    fn double_pendulum_energies_match_cartesian(
        p in params::double_pendulum_params(),
        q in proptest::array::uniform2(-3.0f64..3.0),
        qd in proptest::array::uniform2(-5.0f64..5.0),
    ) {
        let (s1, c1) = q[0].sin_cos();
        let (s2, c2) = q[1].sin_cos();
        let (v1x, v1y) = (p.l1 * c1 * qd[0], p.l1 * s1 * qd[0]);
        let (v2x, v2y) = (v1x + p.l2 * c2 * qd[1], v1y + p.l2 * s2 * qd[1]);
        let t_cart = 0.5 * p.m1 * (v1x * v1x + v1y * v1y) + 0.5 * p.m2 * (v2x * v2x + v2y * v2y);
        let v_cart = p.m1 * p.g * (-p.l1 * c1) + p.m2 * p.g * (-p.l1 * c1 - p.l2 * c2);
        let (q, qd) = (SVector::from(q), SVector::from(qd));
        let t = numdual::double_pendulum::kinetic_energy(&p, &q, &qd);
        let v = numdual::double_pendulum::potential_energy(&p, &q);
        let t_scale = (p.m1 + p.m2) * (p.l1 + p.l2).powi(2) * 25.0;
        let v_scale = (p.m1 + p.m2) * p.g * (p.l1 + p.l2);
        prop_assert!((t - t_cart).abs() <= 1e-13 * t_scale, "T {} vs {}", t, t_cart);
        prop_assert!((v - v_cart).abs() <= 1e-13 * v_scale, "V {} vs {}", v, v_cart);
    }
}

fn check_jeffcott_eigenvalues(p: &JeffcottParams) -> Result<(), TestCaseError> {
    let nd = numdual::jeffcott::matrices(p);
    let closed = jeffcott::eigenvalues(p);
    // Each closed-form root makes M λ² + C λ + K (num-dual matrices) vanish: both axes.
    for l in closed {
        let poly = nd.mass.map(|v| l * l * v)
            + nd.damping.map(|v| l * v)
            + nd.stiffness.map(Complex::from);
        let scale =
            nd.mass.amax() * l.norm_sqr() + nd.damping.amax() * l.norm() + nd.stiffness.amax();
        let r = poly.iter().map(|v| v.norm()).fold(0.0, f64::max);
        prop_assert!(
            r <= 1e-13 * scale,
            "|M λ² + C λ + K| = {:e} for λ = {}",
            r,
            l
        );
    }
    // The state matrix in the balanced state [q; q̇/ωn] (similar to [[0, I], [−M⁻¹K, −M⁻¹C]],
    // better conditioned for the eigensolver) has the closed-form roots, each twice.
    let minv = nd.mass.try_inverse().expect("m > 0");
    let wn = (nd.stiffness[(0, 0)] / nd.mass[(0, 0)]).sqrt();
    let mut a = SMatrix::<f64, 4, 4>::zeros();
    a.fixed_view_mut::<2, 2>(0, 2)
        .copy_from(&(SMatrix::<f64, 2, 2>::identity() * wn));
    a.fixed_view_mut::<2, 2>(2, 0)
        .copy_from(&(-minv * nd.stiffness / wn));
    a.fixed_view_mut::<2, 2>(2, 2)
        .copy_from(&(-minv * nd.damping));
    let numeric = a.complex_eigenvalues();
    let closed = jeffcott::eigenvalues(p);
    let rho = closed.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let mut hits = [0usize; 2];
    for l in numeric.iter() {
        let (j, d) = closed
            .iter()
            .enumerate()
            .map(|(j, c)| (j, (l - c).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap();
        prop_assert!(
            d <= 1e-10 * rho,
            "state eigenvalue {} not near closed form {:?}",
            l,
            closed
        );
        hits[j] += 1;
    }
    if closed[0] != closed[1] {
        prop_assert_eq!(
            hits,
            [2, 2],
            "each root is a double eigenvalue: {:?}",
            numeric
        );
    }
    // Underdamped: the textbook form λ = −c/2m ± i√(k/m − (c/2m)²).
    let s = p.c / (2.0 * p.m);
    if p.k / p.m > s * s {
        let wd = (p.k / p.m - s * s).sqrt();
        prop_assert_eq!(closed, [Complex::new(-s, wd), Complex::new(-s, -wd)]);
    }
    Ok(())
}

/// Ascending generalized eigenvalues of `K v = ω² M v` for SPD M (Cholesky reduction).
fn generalized_eigenvalues(m: &SMatrix<f64, 2, 2>, k: &SMatrix<f64, 2, 2>) -> [f64; 2] {
    let l = m.cholesky().expect("M is SPD").l();
    let linv = l.try_inverse().expect("L invertible");
    let s = linv * k * linv.transpose();
    let s = (s + s.transpose()) * 0.5;
    let mut e = [s.symmetric_eigenvalues()[0], s.symmetric_eigenvalues()[1]];
    e.sort_by(f64::total_cmp);
    e
}

#[test]
fn eight_dof_default_hand_typed_matches_numdual() {
    check_eight_dof_hand_vs_numdual(&EightDofParams::default()).unwrap();
}

/// Spot values of Eq. 2.18 at the default parameters, computed by hand from the doc.
#[test]
fn eight_dof_default_spot_values() {
    let p = EightDofParams::default();
    let k = eight_dof::stiffness(&p);
    let f = 3.0 * 61359.23151542566 / 0.4f64.powi(3); // 3EI/L³ ≈ 2.876e6 N/m
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    assert!(close(k[(X1, X1)], f + 1.0e7));
    assert!(close(k[(X1, Y1)], 2.0e6));
    assert!(close(k[(Y1, X1)], -2.0e6));
    assert!(close(k[(Y3, Y3)], f + 1.8e7));
    assert!(close(k[(X1, THETA_Y)], f * 0.4));
    assert!(close(k[(Y1, THETA_X)], -f * 0.4));
    assert!(close(k[(THETA_X, THETA_X)], 2.0 * f * 0.16));
    assert!(close(k[(X2, X2)], 2.0 * f));
    assert_eq!(k[(X1, X3)], 0.0);
    let g = eight_dof::gyroscopic(&p);
    assert_eq!(g[(THETA_X, THETA_Y)], 0.3375);
    assert_eq!(g[(THETA_Y, THETA_X)], -0.3375);
    let c = eight_dof::damping(&p);
    assert_eq!(c[(X3, Y3)], 50.0);
    assert_eq!(c[(Y1, Y1)], 2500.0);
    assert_eq!(eight_dof::mass(&p)[(THETA_Y, THETA_Y)], 0.16875);
    assert_eq!(
        eight_dof::damping_at(&p, 100.0)[(THETA_X, THETA_Y)],
        0.3375 * 100.0
    );
}

/// K is not symmetric when kxy ≠ kyx (both routes), and its asymmetry is exactly the
/// bearings' kxy − kyx; with kxy = kyx it is symmetric. M and K's shaft part are symmetric,
/// G is skew.
#[test]
fn eight_dof_stiffness_asymmetry() {
    let p = EightDofParams::default();
    for k in [eight_dof::stiffness(&p), numdual::eight_dof::stiffness(&p)] {
        let asym = k - k.transpose();
        assert!(asym.amax() > 0.0, "K should not be symmetric");
        let mut expected = SMatrix::<f64, 8, 8>::zeros();
        expected[(X1, Y1)] = p.bearing1[KXY] - p.bearing1[KYX];
        expected[(Y1, X1)] = -expected[(X1, Y1)];
        expected[(X3, Y3)] = p.bearing2[KXY] - p.bearing2[KYX];
        expected[(Y3, X3)] = -expected[(X3, Y3)];
        assert!(max_scaled_diff(&asym, &expected) <= 1e-12, "{asym}");
    }
    let mut sym = p;
    sym.bearing1[KYX] = sym.bearing1[KXY];
    sym.bearing2[KYX] = sym.bearing2[KXY];
    for k in [
        eight_dof::stiffness(&sym),
        numdual::eight_dof::stiffness(&sym),
    ] {
        assert!((k - k.transpose()).amax() <= 1e-12 * k.amax());
    }
    let g = numdual::eight_dof::gyroscopic(&p);
    assert_eq!(g, -g.transpose());
    let m = numdual::eight_dof::mass(&p);
    assert_eq!(m, m.transpose());
}

/// Approach (ii) at several times for fixed Ω: G is the same at every t (φ = Ωt sweeps
/// through many turns), and equals approach (i)'s G; the signs come out as
/// G[θx, θy] = +IP, G[θy, θx] = −IP.
#[test]
fn eight_dof_spin_energy_gyroscopic_is_time_independent() {
    let p = EightDofParams::default();
    let g_i = eight_dof::gyroscopic(&p);
    for omega in [0.0, 1.0, 314.159, 3141.59] {
        let g0 = numdual::eight_dof::spin_energy_gyroscopic(&p, omega, 0.0);
        for t in [0.0, 1e-3, 0.123, 0.5, 1.0, 2.5, 10.0] {
            let g = numdual::eight_dof::spin_energy_gyroscopic(&p, omega, t);
            assert!(
                max_scaled_diff(&g, &g0) <= 1e-12,
                "Ω {omega}, t {t}:\n{g}\n{g0}"
            );
            assert!(max_scaled_diff(&g, &g_i) <= 1e-12, "Ω {omega}, t {t}:\n{g}");
            assert!((g[(THETA_X, THETA_Y)] - p.ip).abs() <= 1e-12 * p.ip);
            assert!((g[(THETA_Y, THETA_X)] + p.ip).abs() <= 1e-12 * p.ip);
            let all = numdual::eight_dof::spin_energy_matrices(&p, omega, t);
            assert!(max_scaled_diff(&all.gyroscopic, &g_i) <= 1e-12);
            assert!(
                max_scaled_diff(&all.damping_at(omega), &eight_dof::damping_at(&p, omega)) <= 1e-12
            );
        }
    }
}

/// The sign and index convention of the T-route: with `Nᵢⱼ = ∂²T/∂q̇ᵢ∂qⱼ`, the raw mixed
/// derivative of the spin energy is `N[θy, θx] = −IP Ω`, `N[θx, θy] = 0`, and
/// `Ω G = N − Nᵀ` (from `d/dt(∂T/∂q̇ᵢ) − ∂T/∂qᵢ`). The opposite convention, `Nᵀ − N`, gives
/// `−G` and would flip the whirl directions.
#[test]
fn eight_dof_spin_energy_sign_convention() {
    let p = EightDofParams::default();
    let omega = 250.0;
    let model = numdual::eight_dof::SpinEnergyModel(p);
    for t in [0.0, 0.3, 7.0] {
        let n = numdual::kinetic_mixed_hessian(&model, omega, t);
        assert!((n[(THETA_Y, THETA_X)] + p.ip * omega).abs() <= 1e-12 * p.ip * omega);
        assert!(n[(THETA_X, THETA_Y)].abs() <= 1e-12 * p.ip * omega);
        let g = (n - n.transpose()) / omega;
        assert!(max_scaled_diff(&g, &eight_dof::gyroscopic(&p)) <= 1e-12);
        let wrong = (n.transpose() - n) / omega;
        assert!(max_scaled_diff(&wrong, &(-eight_dof::gyroscopic(&p))) <= 1e-12);
    }
    // Approach (i) carries no spin in T: its mixed derivative is zero.
    let n_i = numdual::kinetic_mixed_hessian(&numdual::eight_dof::GyroForceModel(p), omega, 0.0);
    assert_eq!(n_i, SMatrix::<f64, 8, 8>::zeros());
}

/// The linearization is the same at any Ω for approach (i) (linear in Ω): C_b + Ω G
/// reproduces C(Ω).
#[test]
fn eight_dof_linearization_independent_of_omega() {
    let p = EightDofParams::default();
    let at0 = numdual::eight_dof::matrices(&p);
    let model = numdual::eight_dof::GyroForceModel(p);
    for omega in [1.0, 500.0, 3141.59] {
        let at = numdual::linearize(&model, omega, 0.0);
        assert!(max_scaled_diff(&at.damping, &at0.damping) <= 1e-12);
        assert_eq!(at.gyroscopic, at0.gyroscopic);
        assert_eq!(at.stiffness, at0.stiffness);
        assert_eq!(at.mass, at0.mass);
    }
}

/// Jeffcott at its default: eigenvalues closed form and the textbook form; one overdamped case.
#[test]
fn jeffcott_default_and_overdamped() {
    let p = JeffcottParams::default();
    check_jeffcott_eigenvalues(&p).unwrap();
    let wn = jeffcott::natural_frequency(&p);
    assert!((wn - 316.227_766_016_837_94).abs() < 1e-9);
    let over = JeffcottParams {
        m: 0.1,
        k: 1e3,
        c: 1e4,
    };
    assert!(jeffcott::damping_ratio(&over) > 1.0);
    let l = jeffcott::eigenvalues(&over);
    assert_eq!(l[0].im, 0.0);
    assert!(
        (l[1].re - (-0.1)).abs() < 1e-6,
        "slow root ≈ −k/c: {}",
        l[1]
    );
    check_jeffcott_eigenvalues(&over).unwrap();
}

/// Double pendulum, equal masses and lengths: ω² = (g/l)(2 ∓ √2) from the closed form and
/// from the num-dual matrices.
#[test]
fn double_pendulum_equal_case() {
    for (m, l, g) in [(1.0, 1.0, 9.81), (3.7, 0.42, 9.81), (0.2, 1.9, 1.62)] {
        let p = DoublePendulumParams {
            m1: m,
            m2: m,
            l1: l,
            l2: l,
            g,
        };
        let expected = double_pendulum::equal_case_frequencies_squared(g, l);
        let closed = double_pendulum::natural_frequencies_squared(&p);
        let nd = numdual::double_pendulum::matrices(&p);
        let numeric = generalized_eigenvalues(&nd.mass, &nd.stiffness);
        for i in 0..2 {
            assert!((closed[i] - expected[i]).abs() <= 1e-13 * expected[i]);
            assert!((numeric[i] - expected[i]).abs() <= 1e-12 * expected[i]);
        }
        let w = double_pendulum::natural_frequencies(&p);
        assert!((w[0] * w[0] - expected[0]).abs() <= 1e-13 * expected[0]);
    }
}

/// The comparison helpers behave as documented.
#[test]
fn comparison_helpers() {
    let a = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 2.0, -4.0);
    let b = SMatrix::<f64, 2, 2>::new(1.0, 1e-20, 2.0 * (1.0 + 1e-15), -4.0);
    assert_eq!(max_rel_diff(&a, &a), 0.0);
    assert_eq!(max_rel_diff(&a, &b), 1.0); // zero vs 1e-20 is a different zero pattern
    assert!(max_scaled_diff(&a, &b) < 1e-15);
    let nan = SMatrix::<f64, 2, 2>::new(f64::NAN, 0.0, 0.0, 0.0);
    assert_eq!(max_rel_diff(&nan, &nan), f64::INFINITY);
    assert_eq!(max_scaled_diff(&nan, &a), f64::INFINITY);
    let z = SMatrix::<f64, 2, 2>::zeros();
    assert_eq!(max_scaled_diff(&z, &z), 0.0);
}

/// The strategies stay inside their documented ranges and give physical disks.
#[test]
fn strategies_are_plausible() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let s = params::eight_dof_params();
    let mut ratios = Vec::new();
    for _ in 0..500 {
        let p = s.new_tree(&mut runner).unwrap().current();
        for m in [p.m1, p.m2, p.m3] {
            assert!((0.1..=100.0).contains(&m));
        }
        assert!((1e3..=1e7).contains(&p.ei));
        assert!((0.05..=2.0).contains(&p.l));
        assert!(p.it > 0.0 && p.ip > 0.0 && p.ip <= 2.0 * p.it);
        for b in [p.bearing1, p.bearing2] {
            assert!((1e5..=1e9).contains(&b[0]) && (1e5..=1e9).contains(&b[3]));
            assert!((1e5..=1e9).contains(&b[1].abs()) && (1e5..=1e9).contains(&b[2].abs()));
            assert!((0.0..=1e4).contains(&b[4]) && (0.0..=1e4).contains(&b[7]));
            assert!(b[5].abs() <= 1e4 && b[6].abs() <= 1e4);
        }
        ratios.push(p.ip / p.it);
    }
    let lo = ratios.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = ratios.iter().cloned().fold(0.0, f64::max);
    assert!(lo < 1.0 && hi > 1.9, "IP/IT should vary: {lo}..{hi}");
    // Default Lagrangian trait objects are usable directly too.
    let _ = numdual::linearize(&JeffcottParams::default(), 0.0, 0.0);
    let _: f64 = JeffcottParams::default().potential_energy(0.0, &SVector::from([1.0, 0.0]));
}
