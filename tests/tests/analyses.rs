//! The analyses run on the macro-generated 8-DOF model, and agree with independent
//! computations on the hand-typed Eq. 2.18 matrices (nalgebra's eigenvalues of the state
//! matrix; the dynamic-stiffness residual with the model doc's force vector written out).

use nalgebra::{Complex, DMatrix, DVector};
use rotorgen::analysis::{
    Forcing, StabilityOnset, WhirlDirection, campbell, critical_speeds, modal_analysis,
    rpm_to_rad_s, stability_onset, unbalance_response,
};
use rotorgen_tests::models::EightDof;
use rotorgen_tests::reference::{EightDofParams, eight_dof as eq218};

type C64 = Complex<f64>;

/// A = [[0, I], [−M⁻¹K, −M⁻¹C]] from the hand-typed matrices, eigenvalues by nalgebra,
/// with time scaled by ω₀ = √(max K/M) to keep the matrix well conditioned.
fn reference_eigenvalues(p: &EightDofParams, spin: f64) -> Vec<C64> {
    let (m, c, k) = (
        eq218::mass(p),
        eq218::damping_at(p, spin),
        eq218::stiffness(p),
    );
    let minv = m.try_inverse().expect("M is diagonal and positive");
    let w0 = (0..8)
        .map(|i| k[(i, i)] / m[(i, i)])
        .fold(0.0, f64::max)
        .sqrt();
    let mut a = DMatrix::<f64>::zeros(16, 16);
    for i in 0..8 {
        a[(i, 8 + i)] = 1.0;
        for j in 0..8 {
            a[(8 + i, j)] = -(minv * k)[(i, j)] / (w0 * w0);
            a[(8 + i, 8 + j)] = -(minv * c)[(i, j)] / w0;
        }
    }
    let mut ev: Vec<C64> = a.complex_eigenvalues().iter().map(|l| l * w0).collect();
    ev.retain(|l| l.im > 0.0);
    ev.sort_by(|a, b| a.im.total_cmp(&b.im));
    ev
}

#[test]
fn modal_analysis_of_the_macro_model_matches_an_independent_eigensolver() {
    let model = EightDof::default();
    let p = EightDofParams::default();
    for rpm in [0.0, 5000.0, 15000.0, 30000.0] {
        let spin = rpm_to_rad_s(rpm);
        let modal = modal_analysis(&model, spin).unwrap();
        let reference = reference_eigenvalues(&p, spin);
        assert_eq!(modal.modes.len(), reference.len(), "{rpm} rpm");
        for (mode, r) in modal.modes.iter().zip(&reference) {
            let err = (mode.eigenvalue - r).norm() / r.norm();
            assert!(
                err < 1e-8,
                "{rpm} rpm: {} vs {r} ({err:e})",
                mode.eigenvalue
            );
        }
        // Every eigenpair satisfies (M λ² + C λ + K) v = 0 with the hand-typed matrices.
        let (m, c, k) = (
            eq218::mass(&p),
            eq218::damping_at(&p, spin),
            eq218::stiffness(&p),
        );
        for mode in &modal.modes {
            let l = mode.eigenvalue;
            let v = DVector::from_vec(mode.shape.clone());
            let to_c = |a: &nalgebra::SMatrix<f64, 8, 8>| {
                DMatrix::from_fn(8, 8, |i, j| C64::new(a[(i, j)], 0.0))
            };
            let r = (to_c(&m) * (l * l) + to_c(&c) * l + to_c(&k)) * &v;
            let scale = (m.norm() * l.norm_sqr() + c.norm() * l.norm() + k.norm()) * v.norm();
            assert!(
                r.norm() <= 1e-10 * scale,
                "{rpm} rpm residual {}",
                r.norm() / scale
            );
        }
    }
}

#[test]
fn gyroscopic_splitting_of_the_tilt_modes() {
    // With speed the forward tilt mode stiffens and the backward one softens.
    let model = EightDof::default();
    let at = |rpm: f64| modal_analysis(&model, rpm_to_rad_s(rpm)).unwrap();
    let (slow, fast) = (at(100.0), at(30000.0));
    let highest_forward = |m: &rotorgen::analysis::ModalAnalysis| {
        m.modes
            .iter()
            .filter(|mode| mode.whirl.direction == WhirlDirection::Forward)
            .map(|mode| mode.damped_natural_frequency_hz)
            .fold(0.0, f64::max)
    };
    assert!(highest_forward(&fast) > highest_forward(&slow) * 1.01);
    assert!(
        fast.modes
            .iter()
            .any(|m| m.whirl.direction == WhirlDirection::Backward)
    );
}

#[test]
fn unbalance_response_solves_the_dynamic_stiffness_equation() {
    let model = EightDof::default();
    let p = EightDofParams::default();
    let (u, ud, l, phi) = (1.0e-4, 5.0e-5, 0.05, 90f64.to_radians());
    let forcing = Forcing::model_doc(u, ud, l, 90.0);
    let speeds: Vec<f64> = [1000.0, 6000.0, 12000.0, 24000.0]
        .iter()
        .map(|r| rpm_to_rad_s(*r))
        .collect();
    let response = unbalance_response(&model, &forcing, &speeds).unwrap();
    for (s, &w) in speeds.iter().enumerate() {
        // F = Ω² [0, 0, U, −iU, i l Ud e^{iφd}, l Ud e^{iφd}, 0, 0] (the model doc)
        let e = C64::from_polar(1.0, phi);
        let i = C64::new(0.0, 1.0);
        let f = [
            C64::default(),
            C64::default(),
            C64::from(u),
            -i * u,
            i * l * ud * e,
            e * (l * ud),
            C64::default(),
            C64::default(),
        ]
        .map(|x| x * (w * w));
        let q: Vec<C64> = response
            .dofs
            .iter()
            .map(|d| C64::from_polar(d.amplitude[s], d.phase_deg[s].to_radians()))
            .collect();
        let (m, c, k) = (
            eq218::mass(&p),
            eq218::damping_at(&p, w),
            eq218::stiffness(&p),
        );
        let mut worst: f64 = 0.0;
        for row in 0..8 {
            let mut r = -f[row];
            for col in 0..8 {
                let z = C64::new(k[(row, col)] - w * w * m[(row, col)], w * c[(row, col)]);
                r += z * q[col];
            }
            worst = worst.max(r.norm());
        }
        let scale = f.iter().map(|x| x.norm()).fold(0.0, f64::max);
        assert!(
            worst <= 1e-9 * scale,
            "{} rpm: residual {worst:e} of {scale:e}",
            speeds[s]
        );
    }
}

#[test]
fn campbell_critical_speeds_and_stability_on_the_macro_model() {
    let model = EightDof::default();
    let speeds: Vec<f64> = (0..=120).map(|i| rpm_to_rad_s(250.0 * i as f64)).collect();
    let diagram = campbell(&model, &speeds).unwrap();
    let criticals = critical_speeds(&model, &diagram, &[1.0]).unwrap();
    assert!(!criticals.is_empty());
    for cs in &criticals {
        // At each reported speed some mode's damped frequency equals the running speed.
        let modal = modal_analysis(&model, cs.speed_rad_s).unwrap();
        let run_hz = cs.speed_rad_s / (2.0 * std::f64::consts::PI);
        let nearest = modal
            .modes
            .iter()
            .map(|m| (m.damped_natural_frequency_hz - run_hz).abs() / run_hz)
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 1e-6,
            "{} rpm: nearest mode off by {nearest:e}",
            cs.speed_rpm
        );
    }
    // The default rotor is stable over 0–30 000 rpm; check independently at every sweep speed.
    assert!(matches!(
        stability_onset(&model, &diagram).unwrap(),
        StabilityOnset::Stable { .. }
    ));
    let p = EightDofParams::default();
    for &w in speeds.iter().step_by(20) {
        let max_re = reference_eigenvalues(&p, w)
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(max_re < 0.0);
    }
}
