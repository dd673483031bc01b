//! Massless coordinates (zero row and column of M): condensed exactly when undamped, kept as
//! first-order states when damped; checked against independent routes.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use rotorgen::analysis::*;
use rotorgen::file_model::load_model_path;
use rotorgen::{DynMatrices, ModelError, SystemMatrices, massless};

/// Matrices with names: the smallest model the analyses accept (no mass checks).
struct Mats {
    names: Vec<String>,
    mats: SystemMatrices,
}

impl DynMatrices for Mats {
    fn dof_names(&self) -> Vec<String> {
        self.names.clone()
    }
    fn matrices_at(&self, _spin: f64) -> Result<SystemMatrices, ModelError> {
        Ok(self.mats.clone())
    }
    fn speed_dependent(&self) -> bool {
        false
    }
}

fn mats_model(names: &[&str], m: DMatrix<f64>, c: DMatrix<f64>, k: DMatrix<f64>) -> Mats {
    let n = names.len();
    Mats {
        names: names.iter().map(|s| s.to_string()).collect(),
        mats: SystemMatrices {
            mass: m,
            damping: c,
            gyroscopic: DMatrix::zeros(n, n),
            stiffness: k,
        },
    }
}

const M: f64 = 2.0;
const K: f64 = 800.0;
/// Support stiffness and damping per direction (x, y).
const KB: [f64; 2] = [1200.0, 2000.0];
const CB: [f64; 2] = [30.0, 50.0];

/// Roots of `m cb s³ + m (k + kb) s² + k cb s + k kb` for (m, k) = (2, 800) and the two
/// supports: the real root, then the complex root with Im > 0. Made with mpmath
/// (`mp.polyroots([m*cb, m*(k+kb), k*cb, k*kb])` at 40 digits), rounded to the nearest f64.
const ROOTS: [(f64, (f64, f64)); 2] = [
    (-64.31534936745653, (-1.175658649605068, 15.728700937050224)),
    (-54.07464803777577, (-0.9626759811121139, 17.17441484445027)),
];

/// The Jeffcott disk (x, y) on a shaft of stiffness k whose end (xb, yb) sits on a massless
/// support of stiffness kb and damping cb per direction.
fn disk_on_massless_support() -> Mats {
    let m = DMatrix::from_diagonal(&DVector::from_vec(vec![M, M, 0.0, 0.0]));
    let c = DMatrix::from_diagonal(&DVector::from_vec(vec![0.0, 0.0, CB[0], CB[1]]));
    #[rustfmt::skip]
    let k = DMatrix::from_row_slice(4, 4, &[
        K,   0.0, -K,        0.0,
        0.0, K,    0.0,      -K,
        -K,  0.0,  K + KB[0], 0.0,
        0.0, -K,   0.0,       K + KB[1],
    ]);
    mats_model(&["x", "y", "xb", "yb"], m, c, k)
}

fn cubic(s: Complex64, dir: usize) -> Complex64 {
    let (kb, cb) = (KB[dir], CB[dir]);
    M * cb * s * s * s + M * (K + kb) * s * s + K * cb * s + K * kb
}

#[test]
fn the_fixture_roots_solve_the_cubic() {
    // The characteristic polynomial: det [[m s² + k, −k], [−k, cb s + k + kb]]
    // = (m s² + k)(cb s + k + kb) − k² = m cb s³ + m (k + kb) s² + k cb s + k kb.
    for (dir, (real, (re, im))) in ROOTS.iter().enumerate() {
        let scale = M * CB[dir] * 70f64.powi(3);
        assert!(cubic(Complex64::new(*real, 0.0), dir).norm() < 1e-12 * scale);
        assert!(cubic(Complex64::new(*re, *im), dir).norm() < 1e-12 * scale);
    }
}

fn check_support_modes(modal: &ModalAnalysis) {
    assert_eq!(modal.modes.len(), 2, "one complex pair per direction");
    assert_eq!(
        modal.real_eigenvalues.len(),
        2,
        "one real root per direction"
    );
    // y is stiffer: its mode is the higher one; its real root the less negative.
    let (rx, (xr, xi)) = ROOTS[0];
    let (ry, (yr, yi)) = ROOTS[1];
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-10 * b.abs().max(1.0);
    let (lx, ly) = (modal.modes[0].eigenvalue, modal.modes[1].eigenvalue);
    assert!(close(lx.re, xr) && close(lx.im, xi), "{lx} vs {xr} {xi}");
    assert!(close(ly.re, yr) && close(ly.im, yi), "{ly} vs {yr} {yi}");
    assert!(
        close(modal.real_eigenvalues[0], rx),
        "{:?}",
        modal.real_eigenvalues
    );
    assert!(
        close(modal.real_eigenvalues[1], ry),
        "{:?}",
        modal.real_eigenvalues
    );
    assert!(modal.stable);
}

#[test]
fn disk_on_a_massless_damped_support_has_a_pair_and_a_real_root_per_direction() {
    let model = disk_on_massless_support();
    assert!(
        model.mats.state_matrix(0.0).is_err(),
        "the plain state matrix needs M⁻¹"
    );
    let modal = modal_analysis(&model, 0.0).unwrap();
    check_support_modes(&modal);
    // Full-length shapes (support coordinates included) in the null space of λ²M + λC + K.
    let mats = &model.mats;
    for mode in &modal.modes {
        let l = mode.eigenvalue;
        assert_eq!(mode.shape.len(), 4);
        let p = DMatrix::from_fn(4, 4, |i, j| {
            l * l * mats.mass[(i, j)] + l * mats.damping[(i, j)] + mats.stiffness[(i, j)]
        });
        let x = DVector::from_vec(mode.shape.clone());
        assert!((p * &x).norm() < 1e-9 * K * x.norm());
        // The support moves with the disk: xb = k x / (cb λ + k + kb).
        let dir = if mode.shape[0].norm() > mode.shape[1].norm() {
            0
        } else {
            1
        };
        let xb = mode.shape[dir] * K / (CB[dir] * l + K + KB[dir]);
        assert!((mode.shape[2 + dir] - xb).norm() < 1e-10);
    }
}

#[test]
fn a_model_file_with_a_massless_support_loads_and_runs_modal() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/models/massless_support.toml");
    let model = load_model_path(&path).unwrap();
    let mats = model.matrices_at(0.0).unwrap();
    assert_eq!(mats.mass[(2, 2)], 0.0);
    let p = massless::partition(&mats).unwrap();
    assert_eq!((p.massive, p.damped), (vec![0, 1], vec![2, 3]));
    check_support_modes(&modal_analysis(&model, 0.0).unwrap());
    // No gyroscopic term: the same roots at speed, and through a Campbell sweep.
    check_support_modes(&modal_analysis(&model, 300.0).unwrap());
    let speeds = SpeedRange::new(0.0, 100.0, 3).speeds().unwrap();
    let campbell = campbell(&model, &speeds).unwrap();
    assert!(!campbell.tracks.is_empty());
}

/// A disk (x, y) on a shaft with a massless mid-point (xs, ys, condensed) whose end (xb, yb)
/// sits on a massless damped, cross-coupled support: both kinds at once, K not symmetric.
fn disk_shaft_support() -> Mats {
    let (k1, k2, kbx, kby, kxy, cb) = (900.0, 1500.0, 1200.0, 2000.0, 300.0, 40.0);
    let mut m = DMatrix::zeros(6, 6);
    m[(0, 0)] = M;
    m[(1, 1)] = M;
    let mut c = DMatrix::zeros(6, 6);
    c[(4, 4)] = cb;
    c[(5, 5)] = 1.5 * cb;
    c[(4, 5)] = 5.0;
    #[rustfmt::skip]
    let k = DMatrix::from_row_slice(6, 6, &[
        k1,  0.0, -k1,      0.0,      0.0,       0.0,
        0.0, k1,   0.0,     -k1,      0.0,       0.0,
        -k1, 0.0,  k1 + k2,  0.0,     -k2,       0.0,
        0.0, -k1,  0.0,      k1 + k2,  0.0,      -k2,
        0.0, 0.0, -k2,       0.0,      k2 + kbx,  kxy,
        0.0, 0.0,  0.0,     -k2,      -kxy,       k2 + kby,
    ]);
    mats_model(&["x", "y", "xs", "ys", "xb", "yb"], m, c, k)
}

fn forcing() -> Forcing {
    Forcing::new(vec![
        RotatingLoad::unbalance("x", "y", 1e-3, 30.0),
        RotatingLoad::unbalance("xs", "ys", 2e-4, -60.0),
    ])
}

/// Q at speed `w` by the state form: `(iΩ I − A) Z = B F`, then the condensed coordinates
/// `q_u = R q_r + K_uu⁻¹ F_u`.
fn response_by_state_form(model: &Mats, w: f64) -> Vec<Complex64> {
    let form = massless::state_form(&model.mats, w).unwrap();
    let f = forcing_vector(model, &forcing(), w).unwrap();
    let f2 = DMatrix::from_fn(6, 2, |i, j| if j == 0 { f[i].re } else { f[i].im });
    let b = form.input(&f2);
    let dim = form.dim();
    let lhs = DMatrix::from_fn(dim, dim, |i, j| {
        Complex64::new(-form.matrix[(i, j)], if i == j { w } else { 0.0 })
    });
    let rhs = DVector::from_fn(dim, |i, _| Complex64::new(b[(i, 0)], b[(i, 1)]));
    let z = lhs.lu().solve(&rhs).unwrap();
    let cond = &form.condensation;
    let mut q = cond.expand(&z.as_slice()[..form.retained()]);
    for (k, &i) in cond.partition.condensed.iter().enumerate() {
        for (l, &u) in cond.partition.condensed.iter().enumerate() {
            q[i] += f[u] * cond.compliance[(k, l)];
        }
    }
    q
}

#[test]
fn unbalance_response_with_massless_coordinates_agrees_with_the_state_form() {
    let model = disk_shaft_support();
    let p = massless::partition(&model.mats).unwrap();
    assert_eq!(
        (p.massive.clone(), p.condensed.clone(), p.damped.clone()),
        (vec![0, 1], vec![2, 3], vec![4, 5])
    );
    let speeds = [5.0, 17.0, 40.0];
    let r = unbalance_response(&model, &forcing(), &speeds).unwrap();
    for (s, &w) in speeds.iter().enumerate() {
        let q = response_by_state_form(&model, w);
        let scale = q.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for (a, b) in r.complex[s].iter().zip(&q) {
            assert!((a - b).norm() <= 1e-10 * scale, "{a} vs {b} at {w}");
        }
    }
}

#[test]
fn time_response_with_massless_coordinates_stays_on_the_steady_state() {
    let model = disk_shaft_support();
    let w = 17.0;
    let forcing = forcing();
    let (q0, v0) = steady_state_initial_conditions(&model, &forcing, w).unwrap();
    let opts = TimeResponseOptions {
        speed_rad_s: w,
        time_step: 0.01,
        steps: 200,
        initial_displacement: Some(q0),
        initial_velocity: Some(v0),
    };
    let r = time_response(&model, Some(&forcing), &opts).unwrap();
    let q = unbalance_response(&model, &forcing, &[w]).unwrap().complex[0].clone();
    let scale = q.iter().map(|v| v.norm()).fold(0.0, f64::max);
    for (s, &t) in r.times.iter().enumerate() {
        let e = Complex64::from_polar(1.0, w * t);
        for (i, qi) in q.iter().enumerate() {
            let x = (qi * e).re;
            let v = (Complex64::i() * w * qi * e).re;
            assert!(
                (r.displacements[i][s] - x).abs() <= 1e-9 * scale,
                "q{i} at {t}"
            );
            assert!(
                (r.velocities[i][s] - v).abs() <= 1e-9 * w * scale,
                "v{i} at {t}"
            );
        }
    }
}

#[test]
fn free_vibration_of_the_massless_support_decays_on_the_modes() {
    // From the disk displaced, the response stays bounded, decays, and the support follows.
    let model = disk_on_massless_support();
    let opts = TimeResponseOptions {
        speed_rad_s: 0.0,
        time_step: 0.05,
        steps: 400,
        initial_displacement: Some(vec![1e-3, 0.0, 0.0, 0.0]),
        initial_velocity: None,
    };
    let r = time_response(&model, None, &opts).unwrap();
    let last = r.displacements[0].last().copied().unwrap();
    // |x| decays like e^{−1.1757 t}: below 1e-3 e^{−20} · (a few) at t = 20 s.
    assert!(last.abs() < 1e-3 * (-20.0f64).exp() * 10.0, "{last}");
    assert!(r.displacements[1].iter().all(|v| *v == 0.0));
}

#[test]
fn an_undetermined_massless_coordinate_is_a_named_error() {
    // Two massless points joined by a spring to each other only: K_uu is singular.
    let (m, k) = (1.0, 100.0);
    let mass = DMatrix::from_diagonal(&DVector::from_vec(vec![m, 0.0, 0.0]));
    #[rustfmt::skip]
    let stiffness = DMatrix::from_row_slice(3, 3, &[
        k,   0.0, 0.0,
        0.0, k,   -k,
        0.0, -k,  k,
    ]);
    let model = mats_model(&["x", "p", "q"], mass, DMatrix::zeros(3, 3), stiffness);
    match modal_analysis(&model, 0.0) {
        Err(AnalysisError::Model(ModelError::MasslessUndetermined { coordinate, index })) => {
            assert_eq!((coordinate.as_str(), index), ("q", 2));
        }
        other => panic!("{other:?}"),
    }
    let e = massless::condense(&model.mats).unwrap_err();
    assert!(e.to_string().contains("`q[2]`"), "{e}");
}

#[test]
fn massless_dampers_with_a_singular_damping_block_are_a_named_error() {
    // Two massless points joined by one damper: C_dd is singular.
    let (m, k, c) = (1.0, 100.0, 3.0);
    let mass = DMatrix::from_diagonal(&DVector::from_vec(vec![m, 0.0, 0.0]));
    let damping = DMatrix::from_row_slice(3, 3, &[0.0, 0.0, 0.0, 0.0, c, -c, 0.0, -c, c]);
    #[rustfmt::skip]
    let stiffness = DMatrix::from_row_slice(3, 3, &[
        k,  -k,       0.0,
        -k,  2.0 * k, 0.0,
        0.0, 0.0,     k,
    ]);
    let model = mats_model(&["x", "a", "b"], mass, damping, stiffness);
    match modal_analysis(&model, 0.0) {
        Err(AnalysisError::Model(ModelError::MasslessSingularDamping { coordinate, .. })) => {
            assert_eq!(coordinate, "b");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_singular_mass_without_a_massless_coordinate_is_still_singular_mass() {
    // Rank 1, no zero row.
    let mass = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0]);
    let stiffness = DMatrix::from_row_slice(2, 2, &[2.0, -1.0, -1.0, 2.0]);
    let model = mats_model(&["x", "y"], mass, DMatrix::zeros(2, 2), stiffness);
    assert_eq!(
        modal_analysis(&model, 0.0).unwrap_err(),
        AnalysisError::Model(ModelError::SingularMass)
    );
    // A zero row with a nonzero column is not massless either.
    let mass = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.5, 0.0]);
    let stiffness = DMatrix::from_row_slice(2, 2, &[2.0, -1.0, -1.0, 2.0]);
    let other = mats_model(&["x", "y"], mass, DMatrix::zeros(2, 2), stiffness);
    assert_eq!(
        modal_analysis(&other, 0.0).unwrap_err(),
        AnalysisError::Model(ModelError::SingularMass)
    );
}

/// A destabilising cross-coupled stiffness on the disk: the unstable mode's error bound is
/// computed on the reduced (descriptor) state of the small path (it indexed past the state's
/// scaling before: a fuzzed station file with a massless coordinate panicked there).
#[test]
fn an_unstable_mode_with_massless_coordinates_has_an_error_bound_and_reads_unstable() {
    let mut model = disk_on_massless_support();
    let q = 600.0;
    model.mats.stiffness[(0, 1)] += q;
    model.mats.stiffness[(1, 0)] -= q;
    let modal = modal_analysis(&model, 0.0).unwrap();
    assert!(!modal.stable, "max Re λ = {}", modal.max_real_part);
    let unstable: Vec<&Mode> = modal
        .modes
        .iter()
        .filter(|m| m.eigenvalue.re > 0.0)
        .collect();
    assert!(!unstable.is_empty());
    let mats = &model.mats;
    for mode in unstable {
        let bound = mode.error_bound.expect("a bound where Re λ > 0");
        assert!(
            bound < 1e-6 * mode.eigenvalue.re,
            "bound {bound} for {}",
            mode.eigenvalue
        );
        assert!(!mode.stable);
        // The shape is an eigenvector of the full pencil, massless coordinates included.
        let l = mode.eigenvalue;
        let v = DVector::from_vec(mode.shape.clone());
        let p = mats.stiffness.map(|x| Complex64::new(x, 0.0))
            + mats.damping.map(|x| Complex64::new(x, 0.0)) * l
            + mats.mass.map(|x| Complex64::new(x, 0.0)) * (l * l);
        let r = (&p * &v).norm() / v.norm();
        assert!(r < 1e-9 * (K + KB[1] + q), "residual {r}");
    }
}

/// `SystemMatrices::check_finite` guards the partition and the state matrix of a large model
/// with a full M (the faer path): a NaN in G is named as G, with its row and column, even at
/// spin 0 where C = C_b + ΩG would hide which matrix it came from.
#[test]
fn a_non_finite_entry_is_named_by_its_matrix() {
    let mut model = disk_on_massless_support();
    model.mats.gyroscopic[(1, 0)] = f64::NAN;
    let named = |e: &ModelError| match e {
        ModelError::NonFiniteMatrix { name, row, col } => Some((name.clone(), *row, *col)),
        _ => None,
    };
    let e = massless::partition(&model.mats).unwrap_err();
    assert_eq!(named(&e), Some(("G".to_string(), 1, 0)));
    // 40 DOFs, a full (tridiagonal) mass matrix: the faer state matrix.
    let n = 40;
    let m = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
        0 => 4.0,
        1 => 1.0,
        _ => 0.0,
    });
    let k = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
        0 => 2.0e4,
        1 => -1.0e4,
        _ => 0.0,
    });
    let names: Vec<String> = (0..n).map(|i| format!("q{i}")).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut big = mats_model(&names, m, DMatrix::zeros(n, n), k);
    assert!(modal_analysis(&big, 0.0).is_ok());
    big.mats.gyroscopic[(7, 3)] = f64::INFINITY;
    match modal_analysis(&big, 0.0) {
        Err(AnalysisError::Model(e)) => assert_eq!(named(&e), Some(("G".to_string(), 7, 3))),
        other => panic!("{other:?}"),
    }
}
