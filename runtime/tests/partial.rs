//! The partial (Krylov) eigen-solver against the dense one: the same eigenvalues and shapes in
//! the window, the window's count proof, rigid-body zeros, a real eigenvalue at the shift,
//! empty windows, the automatic choice, and Campbell diagrams and critical speeds on it.

mod common;

use common::beam_model;
use nalgebra::DMatrix;
use num_complex::Complex64;
use rotorgen::DynMatrices;
use rotorgen::analysis::{
    AnalysisError, EigenMethod, EigenSolverPath, KrylovSettings, MatrixModel, ModalAnalysis,
    ModalOptions, ModeWindow, campbell_with, critical_speeds, mac, modal_analysis,
    modal_analysis_with,
};

fn krylov(window: ModeWindow) -> ModalOptions {
    ModalOptions {
        method: EigenMethod::Krylov,
        window,
        ..Default::default()
    }
}

/// `|a − b| ≤ 1e-10 |b|`, or within the two solvers' own error bounds where those are larger
/// (the dense QR's bound on a stiff beam is about 1e-10 relative).
fn close(a: &rotorgen::analysis::Mode, b: &rotorgen::analysis::Mode) -> bool {
    let tol =
        1e-10 * b.eigenvalue.norm() + a.error_bound.unwrap_or(0.0) + b.error_bound.unwrap_or(0.0);
    (a.eigenvalue - b.eigenvalue).norm() <= tol
}

/// Every dense mode inside the window is a partial mode with the same eigenvalue and shape
/// (MAC 1 − 1e-10, or inside the span of a repeated eigenvalue's dense shapes), and no other.
fn assert_matches_dense(partial: &ModalAnalysis, dense: &ModalAnalysis, rigid: f64) {
    assert_matches_dense_within(partial, dense, rigid, 1e-8);
}

/// [`assert_matches_dense`] with each partial mode's error bound below `bound` relative.
fn assert_matches_dense_within(
    partial: &ModalAnalysis,
    dense: &ModalAnalysis,
    rigid: f64,
    bound: f64,
) {
    let window = partial
        .window
        .expect("a partial analysis reports its window");
    assert_eq!(partial.eigen_solver, EigenSolverPath::Krylov);
    let r = window.radius_rad_s;
    let inside: Vec<_> = dense
        .modes
        .iter()
        .filter(|m| m.eigenvalue.norm() < r && m.eigenvalue.norm() > rigid)
        .collect();
    assert_eq!(partial.modes.len(), inside.len(), "modes in the window");
    for (p, d) in partial.modes.iter().zip(&inside) {
        let rel = (p.eigenvalue - d.eigenvalue).norm() / d.eigenvalue.norm();
        assert!(close(p, d), "{} vs {}: {rel:e}", p.eigenvalue, d.eigenvalue);
        assert!(rel < 1e-9, "{rel:e}");
        let cluster: Vec<&[Complex64]> = dense
            .modes
            .iter()
            // Near-repeated pairs (split below 1e-4 relative): each vector is ill-conditioned
            // (∝ 1/split), the pair's span is not; compared as a subspace.
            .filter(|m| (m.eigenvalue - d.eigenvalue).norm() <= 1e-4 * d.eigenvalue.norm())
            .map(|m| &m.shape[..])
            .collect();
        if cluster.len() == 1 {
            let m = mac(&p.shape, &d.shape);
            assert!(m > 1.0 - 1e-10, "MAC {m}");
        } else {
            let residual = span_residual(&p.shape, &cluster);
            assert!(
                residual < 1e-7,
                "shape outside the cluster's span: {residual:e}"
            );
        }
        assert!(
            p.error_bound
                .is_some_and(|b| b < bound * p.eigenvalue.norm())
        );
        assert_eq!(p.whirl.direction, d.whirl.direction);
    }
    let real_inside = dense
        .real_eigenvalues
        .iter()
        .filter(|v| v.abs() < r && v.abs() > rigid)
        .count();
    assert_eq!(partial.real_eigenvalues.len(), real_inside);
}

/// ‖v − proj(v)‖/‖v‖ onto the span of `basis`.
fn span_residual(v: &[Complex64], basis: &[&[Complex64]]) -> f64 {
    let n = v.len();
    let b = DMatrix::from_fn(n, basis.len(), |i, j| basis[j][i]);
    let x = DMatrix::from_column_slice(n, 1, v);
    let q = b.qr().q();
    let proj = &q * (q.adjoint() * &x);
    (&x - proj).norm() / x.norm()
}

#[test]
fn beam_lowest_modes_match_dense() {
    let model = beam_model(14);
    for spin in [0.0, 1000.0] {
        let dense = modal_analysis_with(&model, spin, &ModalOptions::all_modes()).unwrap();
        let partial = modal_analysis_with(&model, spin, &krylov(ModeWindow::lowest(12))).unwrap();
        assert!(partial.modes.len() >= 12);
        assert_matches_dense(&partial, &dense, 0.0);
        // A frequency window: the same modes below it.
        let f = dense.modes[7].undamped_natural_frequency_rad_s * 1.01;
        let below = modal_analysis_with(&model, spin, &krylov(ModeWindow::below(f))).unwrap();
        assert_matches_dense(&below, &dense, 0.0);
        assert!(below.modes.len() >= 8);
        assert!(below.window.unwrap().eigenvalues_counted >= 16);
    }
}

/// The beam with both bearings isotropic (kxx = kyy, no cross-coupling, equal damping): the
/// forward and backward modes coincide at rest and split slightly at a low speed.
fn isotropic_beam(nodes: usize) -> MatrixModel {
    let base = beam_model(nodes);
    let mut m = base.matrices_at(0.0).unwrap();
    for o in [0, 4 * (nodes - 1)] {
        m.stiffness[(o, o + 1)] = 0.0;
        m.stiffness[(o + 1, o)] = 0.0;
        m.stiffness[(o + 1, o + 1)] = m.stiffness[(o, o)];
        m.damping[(o + 1, o + 1)] = m.damping[(o, o)];
    }
    let positions: Vec<f64> = base.stations().iter().filter_map(|s| s.position).collect();
    MatrixModel::new(
        base.dof_names(),
        m.mass,
        m.damping,
        m.gyroscopic,
        m.stiffness,
    )
    .and_then(|x| x.with_station_positions(&positions))
    .unwrap()
}

#[test]
fn repeated_and_near_repeated_pairs_are_resolved() {
    let model = isotropic_beam(14);
    for spin in [0.0, 0.05, 5.0] {
        let dense = modal_analysis_with(&model, spin, &ModalOptions::all_modes()).unwrap();
        let partial = modal_analysis_with(&model, spin, &krylov(ModeWindow::lowest(10))).unwrap();
        assert_matches_dense(&partial, &dense, 0.0);
        // Pairs: every eigenvalue twice (at rest) or split by the gyroscopic term.
        let (a, b) = (&partial.modes[0], &partial.modes[1]);
        let split = (a.eigenvalue - b.eigenvalue).norm() / a.eigenvalue.norm();
        assert!(split < 1e-3, "{split:e}");
        if spin == 0.0 {
            assert!(
                mac(&a.shape, &b.shape) < 1e-6,
                "independent circular shapes"
            );
        }
    }
}

#[test]
fn the_count_proof_catches_a_too_small_subspace() {
    let model = beam_model(14);
    let dense = modal_analysis_with(&model, 500.0, &ModalOptions::all_modes()).unwrap();
    let f = dense.modes[9].undamped_natural_frequency_rad_s * 1.01;
    let starved = ModalOptions {
        method: EigenMethod::Krylov,
        window: ModeWindow::below(f),
        krylov: KrylovSettings {
            subspace: Some(4),
            enlargements: 0,
        },
    };
    let err = modal_analysis_with(&model, 500.0, &starved).unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, AnalysisError::EigenSolver { .. }), "{text}");
    assert!(
        text.contains("counts") && text.contains("--all-modes"),
        "{text}"
    );
    // Allowed to grow, the same request succeeds and finds every mode below f.
    let grown = ModalOptions {
        krylov: KrylovSettings {
            subspace: Some(4),
            enlargements: 8,
        },
        ..starved
    };
    let ok = modal_analysis_with(&model, 500.0, &grown).unwrap();
    assert_matches_dense(&ok, &dense, 0.0);
}

/// The beam without bearings: free-free, eight zero eigenvalues (rigid-body translation and
/// tilt in two planes) at rest.
fn free_beam(nodes: usize) -> MatrixModel {
    let base = beam_model(nodes);
    let mut m = base.matrices_at(0.0).unwrap();
    for (o, kxx, kyy) in [(0, 1.0e7, 1.5e7), (4 * (nodes - 1), 1.2e7, 1.8e7)] {
        m.stiffness[(o, o)] -= kxx;
        m.stiffness[(o + 1, o + 1)] -= kyy;
        m.stiffness[(o, o + 1)] = 0.0;
        m.stiffness[(o + 1, o)] = 0.0;
    }
    m.damping.fill(0.0);
    let positions: Vec<f64> = base.stations().iter().filter_map(|s| s.position).collect();
    MatrixModel::new(
        base.dof_names(),
        m.mass,
        m.damping,
        m.gyroscopic,
        m.stiffness,
    )
    .and_then(|x| x.with_station_positions(&positions))
    .unwrap()
}

#[test]
fn rigid_body_zero_eigenvalues_are_counted_not_reported() {
    let model = free_beam(14);
    let dense = modal_analysis_with(&model, 0.0, &ModalOptions::all_modes()).unwrap();
    let partial = modal_analysis_with(&model, 0.0, &krylov(ModeWindow::lowest(6))).unwrap();
    let w = partial.window.unwrap();
    assert_eq!(w.rigid_body_eigenvalues, 8, "{w:?}");
    // One home: the analysis itself reports them, as the dense path does.
    assert_eq!(partial.rigid_body_eigenvalues.len(), 8);
    assert_eq!(partial.rigid_body_modes, 4);
    assert_eq!(partial.rigid_body_modes, dense.rigid_body_modes);
    // The flexible modes are the dense solver's (its rigid-body roots come out as tiny
    // numbers of either kind: left out by size).
    let rigid = 1e-3 * partial.modes[0].eigenvalue.norm();
    assert_matches_dense(&partial, &dense, rigid);
    assert!(partial.modes.iter().all(|m| m.eigenvalue.norm() > 1.0));
    assert!(partial.stable);
}

#[test]
fn a_real_eigenvalue_at_the_shift_moves_the_shift() {
    // The beam plus a decoupled damped coordinate whose real roots are −ρ (ρ = 0.3 R, the
    // first shift for the window radius R) and −2R.
    let base = beam_model(14);
    let m = base.matrices_at(0.0).unwrap();
    let n = m.ndof();
    let r = 3000.0;
    let (rho, r2) = (0.3 * r, 2.0 * r);
    let grow = |a: &DMatrix<f64>, v: f64| {
        DMatrix::from_fn(n + 1, n + 1, |i, j| match (i < n, j < n) {
            (true, true) => a[(i, j)],
            _ if i == n && j == n => v,
            _ => 0.0,
        })
    };
    let mut names = base.dof_names();
    names.push("z".into());
    let model = MatrixModel::new(
        names,
        grow(&m.mass, 1.0),
        grow(&m.damping, rho + r2),
        grow(&m.gyroscopic, 0.0),
        grow(&m.stiffness, rho * r2),
    )
    .unwrap();
    let partial = modal_analysis_with(&model, 0.0, &krylov(ModeWindow::below(r))).unwrap();
    assert!(
        partial
            .real_eigenvalues
            .iter()
            .any(|v| (v + rho).abs() < 1e-9 * rho),
        "{:?}",
        partial.real_eigenvalues
    );
    assert!(partial.window.unwrap().shift != -rho);
    let dense = modal_analysis_with(&model, 0.0, &ModalOptions::all_modes()).unwrap();
    assert_matches_dense(&partial, &dense, 0.0);
}

#[test]
fn an_empty_window_says_so() {
    let model = beam_model(14);
    let partial = modal_analysis_with(&model, 0.0, &krylov(ModeWindow::below(1.0))).unwrap();
    assert!(partial.modes.is_empty() && partial.real_eigenvalues.is_empty());
    let w = partial.window.unwrap();
    assert_eq!(w.eigenvalues_counted, 0);
    assert!(partial.stable);
    // Asking for more modes than the model has is an error, not a panic.
    let tiny = common::jeffcott(1.0, 100.0, 0.1);
    let err = modal_analysis_with(&tiny, 0.0, &krylov(ModeWindow::lowest(5))).unwrap_err();
    assert!(err.to_string().contains("fewer than"), "{err}");
}

#[test]
fn large_models_pick_the_partial_solver_small_ones_the_dense() {
    let big = beam_model(25);
    let modal = modal_analysis(&big, 800.0).unwrap();
    assert_eq!(modal.eigen_solver, EigenSolverPath::Krylov);
    let w = modal.window.unwrap();
    assert!(modal.modes.len() >= 12);
    assert!(w.radius_rad_s >= 2.5 * 800.0);
    let small = common::EightDof::default();
    let modal = modal_analysis(&small, 800.0).unwrap();
    assert_eq!(modal.eigen_solver, EigenSolverPath::Small);
    assert!(modal.window.is_none());
    // Explicit Krylov on a small model: the same modes as the dense solver.
    let all = modal_analysis_with(&small, 800.0, &ModalOptions::all_modes()).unwrap();
    let part = modal_analysis_with(&small, 800.0, &krylov(ModeWindow::lowest(3))).unwrap();
    assert_matches_dense(&part, &all, 0.0);
}

#[test]
fn campbell_and_critical_speeds_on_the_partial_solver() {
    let model = beam_model(10);
    let speeds: Vec<f64> = (0..9).map(|i| 400.0 * i as f64).collect();
    let window = ModalOptions {
        method: EigenMethod::Krylov,
        window: ModeWindow::lowest(6),
        ..Default::default()
    };
    let part = campbell_with(&model, &speeds, &window).unwrap();
    let dense = campbell_with(&model, &speeds, &ModalOptions::all_modes()).unwrap();
    for (p, d) in part.modal.iter().zip(&dense.modal) {
        assert_matches_dense(p, d, 0.0);
    }
    let cp = critical_speeds(&model, &part, &[1.0]).unwrap();
    let cd = critical_speeds(&model, &dense, &[1.0]).unwrap();
    let top = part
        .modal
        .iter()
        .map(|m| m.window.unwrap().radius_rad_s)
        .fold(f64::INFINITY, f64::min);
    let cd: Vec<_> = cd
        .into_iter()
        .filter(|c| c.frequency_hz * std::f64::consts::TAU < 0.9 * top)
        .collect();
    assert!(!cd.is_empty());
    for c in &cd {
        assert!(
            cp.iter()
                .any(|p| (p.speed_rad_s - c.speed_rad_s).abs() < 1e-6 * c.speed_rad_s),
            "dense critical speed {} rad/s missing",
            c.speed_rad_s
        );
    }
}

/// The station rotor `examples/rotors/compressor.toml` (224 DOFs, tabulated bearings): the
/// partial solver's lowest modes against the dense solver's, stored by
/// `cargo run --release -p rotorgen --example partial_fixture` (the dense solver on 448
/// states is too slow for a debug-build test).
#[test]
fn compressor_station_rotor_matches_dense_fixture() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/rotors/compressor.toml");
    let rotor = rotorgen::rotor::load_station_path(&path).unwrap();
    let fixture: serde_json::Value =
        serde_json::from_str(include_str!("data/compressor_dense_modes.json")).unwrap();
    let c = |v: &serde_json::Value| Complex64::new(v[0].as_f64().unwrap(), v[1].as_f64().unwrap());
    for speed in fixture["speeds"].as_array().unwrap() {
        let spin = speed["speed_rad_s"].as_f64().unwrap();
        let modes = speed["modes"].as_array().unwrap();
        let partial = modal_analysis_with(&rotor, spin, &krylov(ModeWindow::lowest(12))).unwrap();
        assert_eq!(partial.eigen_solver, EigenSolverPath::Krylov);
        assert!(partial.modes.len() >= 12);
        // The dense modes below the window's radius, in the same order.
        let r = partial.window.unwrap().radius_rad_s;
        let inside: Vec<_> = modes
            .iter()
            .filter(|m| c(&m["eigenvalue"]).norm() < r)
            .collect();
        assert!(
            inside.len() >= 12 && inside.len() < modes.len(),
            "the fixture covers the window"
        );
        assert_eq!(partial.modes.len(), inside.len());
        for (p, d) in partial.modes.iter().zip(inside) {
            let l = c(&d["eigenvalue"]);
            let bound = d["error_bound"].as_f64().unwrap() + p.error_bound.unwrap();
            let err = (p.eigenvalue - l).norm();
            assert!(
                err <= 1e-10 * l.norm() + bound,
                "{} vs {l}: {:e}",
                p.eigenvalue,
                err / l.norm()
            );
            let shape: Vec<Complex64> = d["shape"].as_array().unwrap().iter().map(c).collect();
            let m = mac(&p.shape, &shape);
            assert!(m > 1.0 - 1e-10, "MAC {m}");
        }
    }
}

/// The Campbell sweep on the partial solver starts each Krylov iteration from the previous
/// speed's eigenvectors: on the isotropic beam (forward and backward modes equal at rest,
/// split by the gyroscopic term, close pairs at the low speeds) every speed's modes equal a
/// cold single-speed analysis (same window) and the dense solver's.
#[test]
fn warm_started_campbell_equals_cold_per_speed_solves() {
    let model = isotropic_beam(14);
    let speeds = [
        0.0, 0.05, 0.5, 5.0, 50.0, 200.0, 400.0, 800.0, 1600.0, 3200.0,
    ];
    let window = krylov(ModeWindow::lowest(10));
    let sweep = campbell_with(&model, &speeds, &window).unwrap();
    for (p, &s) in sweep.modal.iter().zip(&speeds) {
        let cold = modal_analysis_with(&model, s, &window).unwrap();
        let dense = modal_analysis_with(&model, s, &ModalOptions::all_modes()).unwrap();
        assert_matches_dense(p, &dense, 0.0);
        assert_eq!(p.modes.len(), cold.modes.len(), "speed {s}");
        for (a, b) in p.modes.iter().zip(&cold.modes) {
            assert!(
                close(a, b),
                "speed {s}: {} vs {}",
                a.eigenvalue,
                b.eigenvalue
            );
        }
        let (w, c) = (p.window.unwrap(), cold.window.unwrap());
        assert_eq!(w.eigenvalues_counted, c.eigenvalues_counted, "speed {s}");
    }
}

/// The 56-node station rotor (bearings and seals with damping) has overdamped, real
/// eigenvalues among its lowest ones at 6000 rpm. They take Krylov slots: the run widens its
/// wanted set to hold the 13 modes the window needs (one run); a run too small for that (a
/// given subspace of 12) finds fewer and the next, larger run (started from the first one's
/// Ritz vectors) must finish. Both give exactly the dense solver's modes and real eigenvalues
/// inside the window.
#[test]
fn overdamped_eigenvalues_widen_the_run_without_losing_modes() {
    let spec = rotorgen::rotor::read_station_spec("bench.toml", &common::station_rotor_56())
        .expect("the bench rotor reads");
    let rotor = spec.build().expect("the bench rotor builds");
    let spin = 6000.0 * std::f64::consts::PI / 30.0;
    let dense = modal_analysis_with(&rotor, spin, &ModalOptions::all_modes()).unwrap();
    let small = ModalOptions {
        krylov: KrylovSettings {
            subspace: Some(12),
            enlargements: 4,
        },
        ..krylov(ModeWindow::lowest(12))
    };
    for (options, runs) in [(krylov(ModeWindow::lowest(12)), 1), (small, 2)] {
        let partial = modal_analysis_with(&rotor, spin, &options).unwrap();
        assert!(partial.modes.len() >= 12);
        assert!(
            !partial.real_eigenvalues.is_empty(),
            "the case has real eigenvalues in the window"
        );
        assert_eq!(partial.window.unwrap().krylov_runs, runs);
        // Stiff bearings next to a soft shaft: the modes' error bounds (not their errors,
        // which the comparison checks to 1e-9) reach 1.1e-7 relative here.
        assert_matches_dense_within(&partial, &dense, 0.0, 1e-6);
    }
}

/// A sweep continues each speed's eigenpairs to the next (refined there, the count replayed
/// on the neighbour's samples) instead of a Krylov run. On the cross-coupled chain (bearings
/// with kxy ≠ kyx: a non-normal pencil, where a one-sided Rayleigh quotient is only first-order
/// accurate) most speeds are continued, and every speed's modes are still the dense solver's
/// to 1e-9 relative.
#[test]
fn continued_speeds_match_dense_on_a_cross_coupled_chain() {
    let model = common::chain_model(20);
    let m = model.matrices_at(0.0).unwrap();
    assert!(
        (m.stiffness[(0, 1)] - m.stiffness[(1, 0)]).abs() > 0.0,
        "the case is cross-coupled"
    );
    let rpm = std::f64::consts::PI / 30.0;
    let speeds: Vec<f64> = (0..21).map(|i| i as f64 * 400.0 * rpm).collect();
    let window = krylov(ModeWindow::lowest(12));
    let sweep = campbell_with(&model, &speeds, &window).unwrap();
    let runs: Vec<usize> = sweep
        .modal
        .iter()
        .map(|m| m.window.unwrap().krylov_runs)
        .collect();
    assert_eq!(runs[0], 1, "the first speed runs Krylov");
    let continued = runs.iter().filter(|&&r| r == 0).count();
    assert!(continued >= 15, "continued: {runs:?}");
    // Against the dense solver (slow in a debug build) at continued speeds near the start,
    // in the middle and at the end.
    for k in [2, 9, 15, 20] {
        let (p, s) = (&sweep.modal[k], speeds[k]);
        assert_eq!(runs[k], 0, "speed {k} continued: {runs:?}");
        let dense = modal_analysis_with(&model, s, &ModalOptions::all_modes()).unwrap();
        // The chain's modes are ill-conditioned: error bounds (not errors, checked to 1e-9)
        // up to 8e-8 relative, cold or continued.
        assert_matches_dense_within(p, &dense, 0.0, 1e-6);
    }
}
