//! Modal analysis: residuals, analytic cases, and an independent check of the 8-DOF model.

mod common;

use approx::assert_relative_eq;
use common::{EightDof, beam_model, jeffcott, rigid_disk};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use rotorgen::DynMatrices;
use rotorgen::analysis::whirl::circular_components;
use rotorgen::analysis::{ModalAnalysis, WhirlDirection, modal_analysis, rpm_to_rad_s};

fn residual_check<M: DynMatrices + ?Sized>(model: &M, spin: f64) -> ModalAnalysis {
    let modal = modal_analysis(model, spin).expect("modal analysis");
    let a = model.matrices_at(spin).unwrap().state_matrix(spin).unwrap();
    let ac = a.map(|v| Complex64::new(v, 0.0));
    let a_norm = a.norm(); // Frobenius ≥ 2-norm
    assert!(!modal.modes.is_empty());
    for mode in &modal.modes {
        let v = mode.state_vector();
        let r: DVector<Complex64> = &ac * &v - &v * mode.eigenvalue;
        assert!(
            r.norm() <= 1e-10 * a_norm * v.norm(),
            "residual {} > 1e-10 ‖A‖‖v‖ = {} at λ = {}",
            r.norm(),
            1e-10 * a_norm * v.norm(),
            mode.eigenvalue
        );
    }
    modal
}

#[test]
fn residual_of_every_mode_eight_dof() {
    let model = EightDof::default();
    for rpm in [0.0, 3000.0, 12_000.0, 30_000.0] {
        let modal = residual_check(&model, rpm_to_rad_s(rpm));
        assert_eq!(modal.modes.len(), 8, "8 oscillatory modes at {rpm} rpm");
    }
}

#[test]
fn residual_of_every_mode_matrix_and_beam_models() {
    residual_check(&EightDof::default().matrix_model(), 2000.0);
    residual_check(&beam_model(10), 1500.0);
}

#[test]
fn jeffcott_matches_the_analytic_roots() {
    let (m, k, c) = (2.0, 800.0, 4.0);
    let modal = residual_check(&jeffcott(m, k, c), 100.0);
    let sigma = -c / (2.0 * m);
    let wd = (k / m - sigma * sigma).sqrt();
    assert_eq!(modal.modes.len(), 2);
    for mode in &modal.modes {
        assert_relative_eq!(mode.eigenvalue.re, sigma, max_relative = 1e-12);
        assert_relative_eq!(mode.eigenvalue.im, wd, max_relative = 1e-12);
        assert_relative_eq!(
            mode.undamped_natural_frequency_rad_s,
            (k / m).sqrt(),
            max_relative = 1e-12
        );
        assert_relative_eq!(
            mode.damping_ratio,
            c / (2.0 * (k * m).sqrt()),
            max_relative = 1e-12
        );
        assert_relative_eq!(
            mode.log_dec,
            -std::f64::consts::TAU * sigma / wd,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            mode.damped_natural_frequency_hz,
            wd / std::f64::consts::TAU,
            max_relative = 1e-12
        );
        assert!(mode.stable);
    }
    assert!(modal.stable);
}

#[test]
fn anisotropic_jeffcott_modes_are_planar() {
    let eye = DMatrix::<f64>::identity(2, 2);
    let mut k = &eye * 800.0;
    k[(1, 1)] = 1200.0;
    let model = rotorgen::analysis::MatrixModel::new(
        common::names(&["x", "y"]),
        &eye * 2.0,
        &eye * 1.0,
        DMatrix::zeros(2, 2),
        k,
    )
    .unwrap();
    let modal = residual_check(&model, 0.0);
    for mode in &modal.modes {
        assert_eq!(mode.whirl.direction, WhirlDirection::Planar);
        assert!(mode.whirl.ratio.abs() < 1e-9);
    }
}

#[test]
fn rigid_disk_splits_by_the_gyroscopic_moment() {
    let (it, ip, k) = (0.16875, 0.3375, 2.0e4);
    let model = rigid_disk(it, ip, k);
    for spin in [0.0, 100.0, 1000.0, 5000.0] {
        let modal = residual_check(&model, spin);
        assert_eq!(modal.modes.len(), 2);
        // IT ω² ∓ IP Ω ω − k = 0.
        let g = ip * spin;
        let root = (g * g + 4.0 * it * k).sqrt();
        let forward = (g + root) / (2.0 * it);
        let backward = (-g + root) / (2.0 * it);
        assert_relative_eq!(
            modal.modes[0].damped_natural_frequency_rad_s,
            backward,
            max_relative = 1e-10
        );
        assert_relative_eq!(
            modal.modes[1].damped_natural_frequency_rad_s,
            forward,
            max_relative = 1e-10
        );
        assert!(
            modal
                .modes
                .iter()
                .all(|m| m.eigenvalue.re.abs() < 1e-9 * m.eigenvalue.im)
        );
        if spin > 0.0 {
            // A point ahead of the disk moves as (x, y) ∝ (θy, −θx): the upper mode whirls forward.
            for (mode, forward_expected) in modal.modes.iter().zip([false, true]) {
                let (f, b) = circular_components(mode.shape[1], -mode.shape[0]);
                assert_eq!(f > b, forward_expected, "at {spin} rad/s");
                assert!((f - b).abs() > 0.99 * (f + b), "circular tilt whirl");
            }
        }
    }
}

/// Independent check: eigenvalues of the quadratic pencil from nalgebra's Schur form of a
/// state matrix built here by hand (explicit M⁻¹, diagonal M), and det(λ²M + λC + K) ≈ 0.
#[test]
fn eight_dof_agrees_with_an_independent_computation() {
    let model = EightDof::default();
    let s = model.system();
    for rpm in [0.0, 9000.0, 25_000.0] {
        let spin = rpm_to_rad_s(rpm);
        let modal = residual_check(&model, spin);
        let c = &s.damping + &s.gyroscopic * spin;
        let mut a = DMatrix::<f64>::zeros(16, 16);
        for i in 0..8 {
            a[(i, 8 + i)] = 1.0;
            let mi = 1.0 / s.mass[(i, i)];
            for j in 0..8 {
                a[(8 + i, j)] = -mi * s.stiffness[(i, j)];
                a[(8 + i, 8 + j)] = -mi * c[(i, j)];
            }
        }
        let mut reference: Vec<Complex64> = a
            .complex_eigenvalues()
            .iter()
            .copied()
            .filter(|l| l.im > 0.0)
            .collect();
        reference.sort_by(|x, y| x.im.total_cmp(&y.im));
        assert_eq!(reference.len(), modal.modes.len());
        for (r, mode) in reference.iter().zip(&modal.modes) {
            assert!(
                (r - mode.eigenvalue).norm() <= 1e-9 * r.norm(),
                "{r} vs {}",
                mode.eigenvalue
            );
            // det of the quadratic pencil, relative to the product of its column norms.
            let l = mode.eigenvalue;
            let p = DMatrix::<Complex64>::from_fn(8, 8, |i, j| {
                Complex64::new(s.mass[(i, j)], 0.0) * l * l
                    + Complex64::new(c[(i, j)], 0.0) * l
                    + Complex64::new(s.stiffness[(i, j)], 0.0)
            });
            let scale: f64 = (0..8).map(|j| p.column(j).norm()).product();
            assert!(p.determinant().norm() <= 1e-9 * scale);
        }
    }
}

#[test]
fn eight_dof_whirl_and_shapes() {
    let model = EightDof::default();
    let modal = modal_analysis(&model, rpm_to_rad_s(20_000.0)).unwrap();
    for mode in &modal.modes {
        let max = mode.shape.iter().map(|v| v.norm()).fold(0.0, f64::max);
        assert_relative_eq!(max, 1.0, max_relative = 1e-12);
        assert!(mode.shape.iter().any(|v| *v == Complex64::new(1.0, 0.0)));
        assert_eq!(mode.whirl.stations.len(), 3);
        assert!(mode.whirl.ratio.abs() <= 1.0);
    }
    let forward = modal
        .modes
        .iter()
        .filter(|m| m.whirl.direction == WhirlDirection::Forward)
        .count();
    let backward = modal
        .modes
        .iter()
        .filter(|m| m.whirl.direction == WhirlDirection::Backward)
        .count();
    assert!(
        forward >= 2 && backward >= 2,
        "forward {forward}, backward {backward}"
    );
}
