//! Eigen-solver robustness (issue 14): eigenvalues whose exact values are known by
//! construction or from 40-digit mpmath runs, checked to relative accuracy (not to residuals
//! scaled by ‖A‖, which admit large errors in the low modes); per-mode stability verdicts
//! against each mode's own error bound; mode shapes of repeated eigenvalues; the back end used.

mod common;

use common::EightDof;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use rotorgen::DynMatrices;
use rotorgen::analysis::{
    EigenSolverPath, MatrixModel, ModalAnalysis, SpeedRange, StabilityOnset, campbell,
    modal_analysis, rpm_to_rad_s, stability_onset,
};

fn names(n: usize) -> Vec<String> {
    (0..n).map(|i| format!("q{i}")).collect()
}

fn model(m: DMatrix<f64>, c: DMatrix<f64>, g: DMatrix<f64>, k: DMatrix<f64>) -> MatrixModel {
    MatrixModel::new(names(m.nrows()), m, c, g, k).expect("model")
}

/// The oscillatory eigenvalues, ascending in Im λ.
fn eigenvalues(modal: &ModalAnalysis) -> Vec<Complex64> {
    let mut v: Vec<Complex64> = modal.modes.iter().map(|m| m.eigenvalue).collect();
    v.sort_by(|a, b| a.im.total_cmp(&b.im));
    v
}

/// Roots with Im > 0 of `λ² + cλ + κ = 0` (κ complex), both signs of the square root.
fn quadratic_roots(c: f64, kappa: Complex64) -> Vec<Complex64> {
    let disc = (Complex64::new(c * c, 0.0) - 4.0 * kappa).sqrt();
    let (a, b) = ((-c + disc) / 2.0, (-c - disc) / 2.0);
    [a, b].into_iter().filter(|l| l.im > 0.0).collect()
}

/// Every expected eigenvalue matched to its nearest computed one, each used once.
fn assert_close(got: &[Complex64], want: &[Complex64], rel: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: count");
    let mut left: Vec<Complex64> = got.to_vec();
    for w in want {
        let (k, err) = left
            .iter()
            .enumerate()
            .map(|(k, g)| (k, (g - w).norm() / w.norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("one left");
        assert!(
            err <= rel,
            "{what}: {} vs {w}, relative error {err:e} > {rel:e}",
            left[k]
        );
        left.swap_remove(k);
    }
}

/// M = C = I and K = [[1e4, ε], [1/ε·1e6, 2e4]]: diagonally similar (D = diag(1, 1e3/ε)) to
/// the symmetric K′ = [[1e4, 1e3], [1e3, 2e4]], so λ² + λ + κ = 0 for κ an eigenvalue of K′.
/// Unbalanced, the small solver lost 1.3e-5 (ε = 1e-7) and 3.7e-3 (ε = 1e-9).
#[test]
fn small_solver_balances_a_lopsided_coupling() {
    let disc = (0.25e8f64 + 1.0e6).sqrt();
    let mut want: Vec<Complex64> = [1.5e4 - disc, 1.5e4 + disc]
        .iter()
        .flat_map(|&k| quadratic_roots(1.0, Complex64::new(k, 0.0)))
        .collect();
    want.sort_by(|a, b| a.im.total_cmp(&b.im));
    let eye = DMatrix::<f64>::identity(2, 2);
    for eps in [1e-7, 1e-9] {
        let k = DMatrix::from_row_slice(2, 2, &[1e4, eps, 1e6 / eps, 2e4]);
        let m = model(eye.clone(), eye.clone(), DMatrix::zeros(2, 2), k);
        let modal = modal_analysis(&m, 0.0).unwrap();
        assert_eq!(modal.eigen_solver, EigenSolverPath::Small);
        assert_close(&eigenvalues(&modal), &want, 1e-13, &format!("ε = {eps:e}"));
    }
}

/// A stiff station (k = 1e12) next to an uncoupled soft one (k = 1, cross-coupling ±2e-3,
/// c = 1e-4): the soft modes are `λ² + cλ + 1 ± 2e-3 i = 0`, one with Re λ ≈ +9.5e-4. The
/// uniform rescaling of the state matrix lost 5e-5 on them, and the model-wide tolerance
/// (1e-9 × max|λ| = 1e-3) called the resolved instability stable.
#[test]
fn soft_station_next_to_a_stiff_one_keeps_its_accuracy_and_its_instability() {
    let (kstiff, q, c) = (1.0e12, 2.0e-3, 1.0e-4);
    let m = DMatrix::<f64>::identity(4, 4);
    let mut k = DMatrix::<f64>::zeros(4, 4);
    let mut cm = DMatrix::<f64>::zeros(4, 4);
    k[(0, 0)] = kstiff;
    k[(1, 1)] = kstiff;
    cm[(0, 0)] = 10.0;
    cm[(1, 1)] = 10.0;
    k[(2, 2)] = 1.0;
    k[(3, 3)] = 1.0;
    k[(2, 3)] = q;
    k[(3, 2)] = -q;
    cm[(2, 2)] = c;
    cm[(3, 3)] = c;
    let rotor = model(m, cm, DMatrix::zeros(4, 4), k);
    let modal = modal_analysis(&rotor, 0.0).unwrap();
    assert_eq!(modal.eigen_solver, EigenSolverPath::Small);
    let mut want: Vec<Complex64> = [Complex64::new(1.0, q), Complex64::new(1.0, -q)]
        .iter()
        .flat_map(|&kappa| quadratic_roots(c, kappa))
        .chain(quadratic_roots(10.0, Complex64::new(kstiff, 0.0)))
        .chain(quadratic_roots(10.0, Complex64::new(kstiff, 0.0)))
        .collect();
    want.sort_by(|a, b| a.im.total_cmp(&b.im));
    let got = eigenvalues(&modal);
    assert_close(&got, &want, 1e-12, "stiff + soft");
    // The soft pair's real parts, to relative accuracy.
    for w in &want[..2] {
        let g = got
            .iter()
            .find(|g| (*g - w).norm() < 1e-6)
            .expect("soft mode");
        assert!((g.re - w.re).abs() <= 1e-9 * w.re.abs(), "{g} vs {w}");
    }
    let unstable: Vec<_> = modal.modes.iter().filter(|m| !m.stable).collect();
    assert_eq!(unstable.len(), 1, "{:?}", modal.modes);
    let re = unstable[0].eigenvalue.re;
    assert!((re - 9.5e-4).abs() < 1e-6, "{re}");
    assert!(
        unstable[0].error_bound.is_some_and(|b| b < 1e-3 * re),
        "{:?}",
        unstable[0].error_bound
    );
    assert!(!modal.stable && modal.stability_margin > 0.0);
    // And the stability scan says so.
    let d = campbell(&rotor, &SpeedRange::rpm(0.0, 100.0, 3).speeds().unwrap()).unwrap();
    assert!(matches!(
        stability_onset(&rotor, &d).unwrap(),
        StabilityOnset::UnstableAtStart { .. }
    ));
}

/// `D⁻¹XD` for D = diag(2^k): exact in floating point, same spectrum.
fn scaled(x: &DMatrix<f64>, k: &[i32]) -> DMatrix<f64> {
    DMatrix::from_fn(x.nrows(), x.ncols(), |i, j| {
        x[(i, j)] * 2f64.powi(k[j] - k[i])
    })
}

/// Exponents in [−range, range] (a fixed pseudo-random sequence).
fn exponents(n: usize, range: i32, seed: u64) -> Vec<i32> {
    (0..n as u64)
        .map(|i| {
            let t = ((i + 1) * 2_654_435_761 + seed * 40_503) % (2 * range as u64 + 1);
            t as i32 - range
        })
        .collect()
}

/// A well-scaled rotor seen through a power-of-two change of scale of its coordinates has
/// exactly the same spectrum: the small solver used to lose up to 1e-5 at |k| ≤ 20 (and flip
/// the stability verdict), O(1) at |k| ≤ 30.
#[test]
fn power_of_two_rescaling_changes_nothing() {
    let rotor = EightDof::default();
    let spin = rpm_to_rad_s(12_000.0);
    let s = rotor.matrices_at(spin).unwrap();
    let plain = modal_analysis(&rotor, spin).unwrap();
    let want = eigenvalues(&plain);
    for (range, seed) in [(10, 1), (20, 2), (20, 3), (30, 4), (30, 5)] {
        let k = exponents(8, range, seed);
        let m = model(
            scaled(&s.mass, &k),
            scaled(&s.damping, &k),
            scaled(&s.gyroscopic, &k),
            scaled(&s.stiffness, &k),
        );
        let modal = modal_analysis(&m, spin).unwrap();
        assert_eq!(modal.eigen_solver, EigenSolverPath::Small);
        assert_close(
            &eigenvalues(&modal),
            &want,
            1e-12,
            &format!("|k| ≤ {range}"),
        );
        assert_eq!(modal.stable, plain.stable);
    }
}

/// The same through a power-of-two change of scale of the coordinates (|k| ≤ 8: further, the
/// full mass matrix D⁻¹MD fails the model's singular-mass check, whose pivot test is relative
/// to max|M_ij| and so not scale-invariant), against the 40-digit eigenvalues of the unscaled
/// fixture: the verdicts (every other mode unstable, the
/// lowest at Re λ ≈ +0.014) and the low modes' real parts survive.
#[test]
fn rescaled_unstable_beam_keeps_its_spectrum_and_verdict() {
    let f = fixture("beam_16dof.json");
    let s = f.model.matrices_at(f.spin).unwrap();
    for (range, seed) in [(6, 7), (7, 8), (8, 9)] {
        let k = exponents(s.ndof(), range, seed);
        let m = model(
            scaled(&s.mass, &k),
            scaled(&s.damping, &k),
            scaled(&s.gyroscopic, &k),
            scaled(&s.stiffness, &k),
        );
        let modal = modal_analysis(&m, f.spin).unwrap();
        assert_eq!(modal.eigen_solver, EigenSolverPath::Small);
        let got = eigenvalues(&modal);
        assert_close(&got, &f.eigenvalues, 1e-11, &format!("|k| ≤ {range}"));
        for (g, w) in got.iter().zip(&f.eigenvalues).take(4) {
            assert!((g.re - w.re).abs() <= 1e-6 * w.re.abs(), "{g} vs {w}");
        }
        assert!(!modal.stable);
        let unstable = f.eigenvalues.iter().filter(|w| w.re > 0.0).count();
        assert_eq!(modal.modes.iter().filter(|m| !m.stable).count(), unstable);
    }
}

/// A fixture of `runtime/tests/fixtures/eigen/` (see its README): matrices and their
/// oscillatory eigenvalues from mpmath at 40 digits.
struct Fixture {
    spin: f64,
    model: MatrixModel,
    eigenvalues: Vec<Complex64>,
}

fn fixture(name: &str) -> Fixture {
    let path = format!("{}/tests/fixtures/eigen/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("fixture");
    let v: serde_json::Value = serde_json::from_str(&text).expect("fixture JSON");
    let matrix = |key: &str| {
        let rows: Vec<Vec<f64>> = serde_json::from_value(v[key].clone()).expect("matrix");
        DMatrix::from_fn(rows.len(), rows.len(), |i, j| rows[i][j])
    };
    let pairs: Vec<[String; 2]> =
        serde_json::from_value(v["oscillatory_eigenvalues"].clone()).expect("eigenvalues");
    let parse = |s: &String| s.parse::<f64>().expect("number");
    Fixture {
        spin: v["spin_rad_s"].as_f64().expect("spin"),
        model: model(
            matrix("mass"),
            matrix("damping"),
            matrix("gyroscopic"),
            matrix("stiffness"),
        ),
        eigenvalues: pairs
            .iter()
            .map(|[re, im]| Complex64::new(parse(re), parse(im)))
            .collect(),
    }
}

/// Stiff (5e9 N/m), cross-coupled, damped bearings under a gyroscopic beam rotor, on both
/// back ends: every eigenvalue within its own error bound of the 40-digit value, the low modes
/// to relative accuracy (real parts included: the second mode is unstable, Re λ ≈ +0.01), and
/// the instability reported (the cross-coupling destabilises every forward mode).
#[test]
fn stiff_damped_gyroscopic_beams_match_mpmath() {
    for (name, path) in [
        ("beam_16dof.json", EigenSolverPath::Small),
        ("beam_40dof.json", EigenSolverPath::Faer),
    ] {
        let f = fixture(name);
        let modal = modal_analysis(&f.model, f.spin).unwrap();
        assert_eq!(modal.eigen_solver, path, "{name}");
        let mut modes: Vec<_> = modal.modes.iter().collect();
        modes.sort_by(|a, b| a.eigenvalue.im.total_cmp(&b.eigenvalue.im));
        assert_eq!(modes.len(), f.eigenvalues.len(), "{name}");
        for (i, (mode, want)) in modes.iter().zip(&f.eigenvalues).enumerate() {
            let err = (mode.eigenvalue - want).norm();
            // Given wherever it decides the verdict (Re λ > 0), on the faer path everywhere.
            match (mode.error_bound, path) {
                (Some(bound), _) => assert!(
                    err <= bound,
                    "{name} mode {i}: {} vs {want}: error {err:e} > bound {bound:e}",
                    mode.eigenvalue
                ),
                (None, EigenSolverPath::Small) => assert!(mode.eigenvalue.re <= 0.0),
                (None, _) => panic!("{name} mode {i}: no error bound"),
            }
            if i < 6 {
                assert!(err <= 1e-11 * want.norm(), "{name} mode {i}: {err:e}");
                let re_err = (mode.eigenvalue.re - want.re).abs();
                assert!(
                    re_err <= 1e-6 * want.re.abs(),
                    "{name} mode {i}: Re {re_err:e}"
                );
                assert_eq!(mode.stable, want.re < 0.0, "{name} mode {i}");
            }
        }
        assert!(!modal.stable, "{name}: mode 2 is unstable");
    }
}

/// An isotropic chain rotor at rest (masses on springs, the same in x and y): every frequency
/// is a repeated pair. faer's own vectors had backward errors of 3.6e-6 (34 DOFs) and 7.2e-4
/// (64 DOFs); the vectors of each cluster are now recomputed on the pencil.
#[test]
fn repeated_eigenvalues_get_accurate_independent_shapes_on_the_faer_path() {
    for masses in [17usize, 32] {
        let n = 2 * masses;
        let mut m = DMatrix::<f64>::zeros(n, n);
        let mut k = DMatrix::<f64>::zeros(n, n);
        for i in 0..masses {
            let mi = 1.0 + 0.37 * (i % 5) as f64;
            let (left, right) = (
                1.0e6 * (1.0 + 0.1 * i as f64),
                1.0e6 * (1.3 + 0.05 * i as f64),
            );
            for dir in 0..2 {
                let a = 2 * i + dir;
                m[(a, a)] = mi;
                k[(a, a)] += left;
                if i + 1 < masses {
                    let b = a + 2;
                    k[(a, a)] += right;
                    k[(b, b)] += right;
                    k[(a, b)] -= right;
                    k[(b, a)] -= right;
                } else {
                    k[(a, a)] += right;
                }
            }
        }
        let c = DMatrix::<f64>::zeros(n, n);
        let rotor = model(m.clone(), c.clone(), c.clone(), k.clone());
        let modal = modal_analysis(&rotor, 0.0).unwrap();
        assert_eq!(modal.eigen_solver, EigenSolverPath::Faer);
        assert_eq!(modal.modes.len(), n);
        let two_norm = |x: &DMatrix<f64>| x.singular_values().max();
        let (nm, nk) = (two_norm(&m), two_norm(&k));
        let to_c = |x: &DMatrix<f64>| x.map(|v| Complex64::new(v, 0.0));
        let (mc, kc) = (to_c(&m), to_c(&k));
        let mut worst: f64 = 0.0;
        for mode in &modal.modes {
            let l = mode.eigenvalue;
            let v = DVector::from_column_slice(&mode.shape);
            let r = (&mc * (l * l) + &kc) * &v;
            let eta = r.norm() / ((l.norm_sqr() * nm + nk) * v.norm());
            worst = worst.max(eta);
        }
        assert!(worst <= 1e-12, "{n} DOFs: backward error {worst:e}");
        // Each pair of equal frequencies spans two dimensions.
        let mut modes: Vec<_> = modal.modes.iter().collect();
        modes.sort_by(|a, b| a.eigenvalue.im.total_cmp(&b.eigenvalue.im));
        for pair in modes.chunks(2) {
            let (a, b) = (pair[0], pair[1]);
            assert!((a.eigenvalue - b.eigenvalue).norm() <= 1e-10 * a.eigenvalue.norm());
            let two = DMatrix::from_fn(n, 2, |i, j| [a, b][j].shape[i]);
            let sv = two.singular_values();
            assert!(
                sv.min() > 1e-3 * sv.max(),
                "{n} DOFs: dependent shapes {sv}"
            );
        }
    }
}

/// The small path is the one that runs on small models (it used to fall back to faer silently).
#[test]
fn small_models_are_solved_by_the_small_path() {
    let rotor = EightDof::default();
    for rpm in [0.0, 5000.0, 20_000.0] {
        let modal = modal_analysis(&rotor, rpm_to_rad_s(rpm)).unwrap();
        assert_eq!(modal.eigen_solver, EigenSolverPath::Small, "{rpm} rpm");
    }
    let big = modal_analysis(&common::beam_model(20), 100.0).unwrap();
    assert_eq!(big.eigen_solver, EigenSolverPath::Faer);
}
