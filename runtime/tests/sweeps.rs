//! Banded forced-response sweeps against the dense reference path, and rigid-body modes kept
//! out of the mode tables and the stability verdict.

use std::path::Path;

use nalgebra::DMatrix;
use rotorgen::analysis::*;
use rotorgen::rotor::load_station_path;
use rotorgen::{DynMatrices, SystemMatrices};

mod common;

/// The largest relative difference of two sweeps' complex amplitudes (per speed, against the
/// largest amplitude of that speed).
fn sweep_difference(a: &UnbalanceResponse, b: &UnbalanceResponse) -> f64 {
    assert_eq!(a.speeds_rad_s, b.speeds_rad_s);
    assert_eq!(a.resonance_speeds_rad_s, b.resonance_speeds_rad_s);
    let mut worst = 0.0f64;
    for (qa, qb) in a.complex.iter().zip(&b.complex) {
        let scale = qb.iter().map(|v| v.norm()).fold(0.0, f64::max);
        assert!(scale > 0.0);
        for (x, y) in qa.iter().zip(qb) {
            worst = worst.max((x - y).norm() / scale);
        }
    }
    worst
}

fn both_paths<M: DynMatrices + ?Sized>(model: &M, forcing: &Forcing, speeds: &[f64]) -> f64 {
    let banded = unbalance_response_with(model, forcing, speeds, LinearSolver::Banded).unwrap();
    let dense = unbalance_response_with(model, forcing, speeds, LinearSolver::Dense).unwrap();
    let auto = unbalance_response(model, forcing, speeds).unwrap();
    // The default takes one of the two paths.
    assert!(auto.complex == banded.complex || auto.complex == dense.complex);
    sweep_difference(&banded, &dense)
}

/// The largest backward error `‖D q − F‖∞ / (‖D‖∞ ‖q‖∞ + ‖F‖∞)` of a sweep's solutions.
fn backward_error<M: DynMatrices + ?Sized>(
    model: &M,
    forcing: &Forcing,
    r: &UnbalanceResponse,
) -> f64 {
    let mut worst = 0.0f64;
    for (&w, q) in r.speeds_rad_s.iter().zip(&r.complex) {
        let m = model.matrices_at(w).unwrap();
        let f = forcing_vector(model, forcing, w).unwrap();
        let n = q.len();
        let (mut res, mut norm_d) = (0.0f64, 0.0f64);
        for i in 0..n {
            let (mut acc, mut row) = (-f[i], 0.0);
            for (j, qj) in q.iter().enumerate() {
                let d = num_complex::Complex64::new(
                    m.stiffness[(i, j)] - w * w * m.mass[(i, j)],
                    w * m.damping[(i, j)] + w * w * m.gyroscopic[(i, j)],
                );
                acc += d * qj;
                row += d.norm();
            }
            res = res.max(acc.norm());
            norm_d = norm_d.max(row);
        }
        let qn = q.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let fnorm = f.iter().map(|v| v.norm()).fold(0.0, f64::max);
        worst = worst.max(res / (norm_d * qn + fnorm));
    }
    worst
}

#[test]
fn banded_sweeps_equal_dense_ones_on_beam_models() {
    for nodes in [12usize, 84] {
        let model = common::beam_model(nodes);
        let mid = nodes / 2;
        let forcing = Forcing::new(vec![
            RotatingLoad::unbalance(&format!("x{mid}"), &format!("y{mid}"), 1e-4, 0.0),
            RotatingLoad::unbalance("x1", "y1", 3e-5, 120.0),
        ]);
        // Below the first critical the two paths agree to 1e-10 on 48 DOFs; on 336 DOFs to
        // rounding × the condition of K (the stiffness of an 84-node beam spans 1e10), 1e-9.
        let low = [20.0, 100.0];
        let d = both_paths(&model, &forcing, &low);
        let tol = if nodes < 20 { 1e-10 } else { 1e-9 };
        assert!(d < tol, "{nodes} nodes: {d:e}");
        // Through the criticals the dynamic stiffness is indefinite and ill-conditioned: the
        // solutions differ by rounding × its condition, and both are backward stable.
        // (The dense path on 336 DOFs is slow in a debug build: the banded one only there.)
        let speeds: Vec<f64> = (0..5).map(|k| 150.0 + 500.0 * k as f64).collect();
        let r = unbalance_response_with(&model, &forcing, &speeds, LinearSolver::Banded).unwrap();
        let e = backward_error(&model, &forcing, &r);
        assert!(e < 1e-14, "{nodes} nodes: backward error {e:e}");
        if nodes < 20 {
            let r =
                unbalance_response_with(&model, &forcing, &speeds, LinearSolver::Dense).unwrap();
            let e = backward_error(&model, &forcing, &r);
            assert!(e < 1e-14, "{nodes} nodes, dense: backward error {e:e}");
            let d = both_paths(&model, &forcing, &speeds);
            assert!(d < 1e-8, "{nodes} nodes: {d:e}");
        }
    }
}

#[test]
fn banded_sweeps_equal_dense_ones_on_a_station_rotor_with_tables() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/rotors/compressor.toml");
    let rotor = load_station_path(&path).unwrap();
    let (lo, hi) = rotor.speed_limits().unwrap();
    let speeds: Vec<f64> = (0..5).map(|k| lo + (hi - lo) * k as f64 / 4.0).collect();
    let d = both_paths(&rotor, &rotor.unbalance(), &speeds);
    assert!(d < 1e-10, "{d:e}");
}

#[test]
fn a_singular_speed_is_a_resonance_on_both_paths() {
    // Undamped free-free beam (no bearings): singular at rest would need a load; at the first
    // flexible frequency of an undamped chain of springs the banded path finds the resonance.
    let n = 40;
    let (m, k) = (2.0, 1.0e6);
    let mass = DMatrix::<f64>::identity(n, n) * m;
    let mut stiff = DMatrix::<f64>::zeros(n, n);
    for i in 0..n {
        stiff[(i, i)] = 2.0 * k;
        if i + 1 < n {
            stiff[(i, i + 1)] = -k;
            stiff[(i + 1, i)] = -k;
        }
    }
    // The first natural frequency of the fixed-fixed chain: 2√(k/m) sin(π/(2(n+1))).
    let w1 = 2.0 * (k / m).sqrt() * (std::f64::consts::PI / (2.0 * (n as f64 + 1.0))).sin();
    let names: Vec<String> = (0..n).map(|i| format!("q{i}")).collect();
    let model = MatrixModel::new(
        names,
        mass,
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
        stiff,
    )
    .unwrap();
    let forcing = Forcing::new(vec![RotatingLoad {
        dof_a: "q3".into(),
        dof_b: "q4".into(),
        magnitude: 1.0,
        phase_deg: 0.0,
        scaling: LoadScaling::Constant,
    }]);
    let speeds = [0.5 * w1, w1, 1.5 * w1];
    for choice in [LinearSolver::Banded, LinearSolver::Dense] {
        let r = unbalance_response_with(&model, &forcing, &speeds, choice).unwrap();
        assert_eq!(r.resonance_speeds_rad_s, vec![w1], "{choice:?}");
        assert_eq!(r.speeds_rad_s.len(), 2);
    }
}

/// The beam of `common::beam_model` without its bearings (both removed exactly: C_b is all
/// bearing damping, K's x–y coupling is all bearing).
fn free_free_beam(nodes: usize) -> (MatrixModel, SystemMatrices) {
    let model = common::beam_model(nodes);
    let mut m = model.matrices_at(0.0).unwrap();
    let last = 4 * (nodes - 1);
    for (o, kxx, kyy) in [(0, 1.0e7, 1.5e7), (last, 1.2e7, 1.8e7)] {
        m.stiffness[(o, o)] -= kxx;
        m.stiffness[(o + 1, o + 1)] -= kyy;
        m.stiffness[(o, o + 1)] = 0.0;
        m.stiffness[(o + 1, o)] = 0.0;
    }
    m.damping.fill(0.0);
    let free = MatrixModel::new(
        model.dof_names(),
        m.mass.clone(),
        m.damping.clone(),
        m.gyroscopic.clone(),
        m.stiffness.clone(),
    )
    .unwrap();
    (free, m)
}

#[test]
fn a_free_free_beam_has_four_rigid_body_motions_at_rest() {
    for nodes in [4usize, 12] {
        let (free, _) = free_free_beam(nodes);
        let modal = modal_analysis(&free, 0.0).unwrap();
        // Two translations and two tilts: eight zero eigenvalues of the state matrix.
        assert_eq!(modal.rigid_body_modes, 4, "{nodes} nodes");
        assert_eq!(modal.rigid_body_eigenvalues.len(), 8, "{nodes} nodes");
        assert_eq!(modal.modes.len(), 4 * nodes - 4, "{nodes} nodes");
        assert!(modal.real_eigenvalues.is_empty());
        assert!(modal.stable, "{nodes} nodes: {modal:?}");
        // The flexible modes are the supported beam's free-free ones: the lowest is far from 0.
        assert!(modal.modes[0].damped_natural_frequency_rad_s > 100.0);
    }
}

#[test]
fn a_free_torsional_coordinate_is_a_rigid_body_mode_and_the_rotor_reads_stable() {
    // The 40-DOF beam (state 80: the balanced faer path with bounds) plus a torsion chain of
    // 20 inertias joined by shaft springs and no ground: one free torsional motion.
    let nodes = 10;
    let base = common::beam_model(nodes);
    let b = base.matrices_at(0.0).unwrap();
    let (nb, nt) = (4 * nodes, 20);
    let n = nb + nt;
    let grow = |x: &DMatrix<f64>| {
        let mut y = DMatrix::zeros(n, n);
        y.view_mut((0, 0), (nb, nb)).copy_from(x);
        y
    };
    let (mut mass, damp, gyro, mut stiff) = (
        grow(&b.mass),
        grow(&b.damping),
        grow(&b.gyroscopic),
        grow(&b.stiffness),
    );
    let (j, kt) = (0.02, 4.0e5);
    for i in 0..nt {
        let a = nb + i;
        mass[(a, a)] = j * (1.0 + 0.1 * i as f64);
        if i + 1 < nt {
            stiff[(a, a)] += kt;
            stiff[(a + 1, a + 1)] += kt;
            stiff[(a, a + 1)] -= kt;
            stiff[(a + 1, a)] -= kt;
        }
    }
    let mut names = base.dof_names();
    names.extend((0..nt).map(|i| format!("phi{i}")));
    let model = MatrixModel::new(names, mass, damp, gyro, stiff).unwrap();
    for spin in [0.0, 1500.0] {
        let with = modal_analysis(&model, spin).unwrap();
        let without = modal_analysis(&base, spin).unwrap();
        assert_eq!(with.rigid_body_modes, 1, "{spin}");
        assert_eq!(with.rigid_body_eigenvalues.len(), 2, "{spin}");
        // The beam's modes and the 19 torsional ones: nothing else.
        assert_eq!(with.modes.len(), without.modes.len() + nt - 1, "{spin}");
        assert_eq!(with.stable, without.stable, "{spin}");
        assert!(with.stable, "{spin}: {with:?}");
        // The undamped torsional modes are marginal: real parts at rounding, judged stable.
        assert!(with.max_real_part < 1e-9, "{spin}: {}", with.max_real_part);
        assert!(
            with.modes
                .iter()
                .all(|m| m.damped_natural_frequency_rad_s > 1.0)
        );
    }
    // The Campbell diagram tracks no rigid-body branch.
    let d = campbell(&model, &[0.0, 1000.0]).unwrap();
    let lowest = d
        .tracks
        .iter()
        .flat_map(|t| t.points.iter().map(|p| p.frequency_rad_s))
        .fold(f64::INFINITY, f64::min);
    assert!(lowest > 1.0, "{lowest}");
}

#[test]
fn a_soft_but_real_mode_is_not_rigid_body() {
    // The free-free beam on very soft springs at both ends: its rigid motions become real
    // modes far below the flexible ones (state 80: the bounds decide).
    let nodes = 10;
    let (free, m) = free_free_beam(nodes);
    let top = modal_analysis(&free, 0.0)
        .unwrap()
        .modes
        .iter()
        .map(|m| m.eigenvalue.norm())
        .fold(0.0, f64::max);
    let last = 4 * (nodes - 1);
    // Total mass ≈ 104 kg; ks = 100 N/m: bounce at ≈ 1.4 rad/s, ≈ 1e-5 of the top mode (the
    // relative test alone would pass it too; the bounds must not call it rigid either).
    let ks = 100.0;
    let mut k = m.stiffness.clone();
    for o in [0, 1, last, last + 1] {
        k[(o, o)] += ks;
    }
    let soft = MatrixModel::new(
        free.dof_names(),
        m.mass.clone(),
        m.damping.clone(),
        m.gyroscopic.clone(),
        k,
    )
    .unwrap();
    let modal = modal_analysis(&soft, 0.0).unwrap();
    assert_eq!(
        modal.rigid_body_modes, 0,
        "{:?}",
        modal.rigid_body_eigenvalues
    );
    assert_eq!(modal.modes.len(), 4 * nodes);
    let low = modal.modes[0].damped_natural_frequency_rad_s;
    assert!(low < 1e-4 * top && low > 0.1, "{low} rad/s against {top}");

    // The small solver (state ≤ 64): a Jeffcott on a soft spring next to a stiff one, 1e-4
    // of the top, is a mode.
    let eye = DMatrix::<f64>::identity(2, 2);
    let two = MatrixModel::new(
        vec!["a".into(), "b".into()],
        &eye * 1.0,
        &eye * 1e-6,
        DMatrix::zeros(2, 2),
        DMatrix::from_row_slice(2, 2, &[1.0e-2, 0.0, 0.0, 1.0e6]),
    )
    .unwrap();
    let modal = modal_analysis(&two, 0.0).unwrap();
    assert_eq!(modal.rigid_body_modes, 0);
    assert_eq!(modal.modes.len(), 2);
}

#[test]
fn the_eight_dof_rotor_has_no_rigid_body_mode() {
    let m = eight_dof_example();
    for spin in [0.0, 1000.0, 3000.0] {
        let modal = modal_analysis(&m, spin).unwrap();
        assert_eq!(modal.rigid_body_modes, 0);
        assert_eq!(modal.modes.len(), 8);
    }
}
