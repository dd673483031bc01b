//! Modal analysis of random models against an independent route: the eigenvalues of the state
//! matrix by nalgebra's own Schur decomposition (a different algorithm and code base), and every
//! mode's state-space residual. Covers full and diagonal mass matrices, overdamped and rigid
//! (zero-stiffness) coordinates, gyroscopic coupling and sizes in every bucket of the small
//! solver and beyond it (faer).
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use proptest::prelude::*;
use rotorgen::analysis::{EigenSolverPath, MatrixModel, modal_analysis};

/// Deterministic pseudo-random numbers in [−1, 1) from a seed (splitmix64).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn matrix(&mut self, n: usize) -> DMatrix<f64> {
        DMatrix::from_fn(n, n, |_, _| self.next())
    }
}

struct Case {
    model: MatrixModel,
    mass: DMatrix<f64>,
    damping: DMatrix<f64>,
    gyroscopic: DMatrix<f64>,
    stiffness: DMatrix<f64>,
}

/// A random model of `n` DOFs; `kind` picks the mass form and special features.
fn random_model(n: usize, seed: u64, kind: u8) -> Case {
    let mut rng = Rng(seed);
    let eye = DMatrix::<f64>::identity(n, n);
    let mass = if kind.is_multiple_of(2) {
        DMatrix::from_diagonal(&DVector::from_fn(n, |_, _| 1.5 + rng.next()))
    } else {
        let a = rng.matrix(n);
        &a * a.transpose() + &eye * 0.5
    };
    let b = rng.matrix(n);
    let mut stiffness = (&b * b.transpose() + &eye * 0.1) * 1.0e4;
    // Non-symmetric cross-coupling, as fluid-film bearings give.
    stiffness += rng.matrix(n) * 2.0e3;
    let d = rng.matrix(n);
    let mut damping = &d * d.transpose() * if kind.is_multiple_of(3) { 400.0 } else { 5.0 };
    let s = rng.matrix(n);
    let gyroscopic = (&s - s.transpose()) * 2.0;
    if kind.is_multiple_of(5) && n > 1 {
        // A rigid coordinate: no stiffness and no damping on the last DOF.
        for i in 0..n {
            stiffness[(n - 1, i)] = 0.0;
            stiffness[(i, n - 1)] = 0.0;
            damping[(n - 1, i)] = 0.0;
            damping[(i, n - 1)] = 0.0;
        }
    }
    if kind.is_multiple_of(7) && n.is_multiple_of(2) {
        // Isotropic: every matrix the same in x and y (coordinates x_i, y_i interleaved) and
        // G coupling them; at rest every frequency is then a repeated eigenvalue.
        let h = n / 2;
        let iso = |base: &DMatrix<f64>| {
            DMatrix::from_fn(n, n, |i, j| {
                if i % 2 == j % 2 {
                    base[(i / 2, j / 2)]
                } else {
                    0.0
                }
            })
        };
        let e = DMatrix::<f64>::identity(h, h);
        let a = rng.matrix(h);
        let b = rng.matrix(h);
        let d = rng.matrix(h);
        let (m, k, c) = (
            &a * a.transpose() + &e * 0.5,
            (&b * b.transpose() + &e * 0.1) * 1.0e4,
            &d * d.transpose() * 5.0,
        );
        let g = DMatrix::from_fn(n, n, |i, j| match (i % 2, j % 2) {
            (0, 1) if i / 2 == j / 2 => 0.3,
            (1, 0) if i / 2 == j / 2 => -0.3,
            _ => 0.0,
        });
        return finish(n, iso(&m), iso(&c), g, iso(&k));
    }
    finish(n, mass, damping, gyroscopic, stiffness)
}

fn finish(
    n: usize,
    mass: DMatrix<f64>,
    damping: DMatrix<f64>,
    gyroscopic: DMatrix<f64>,
    stiffness: DMatrix<f64>,
) -> Case {
    let names = (0..n)
        .map(|i| {
            if i % 2 == 0 {
                format!("x{}", i / 2)
            } else {
                format!("y{}", i / 2)
            }
        })
        .collect();
    let model = MatrixModel::new(
        names,
        mass.clone(),
        damping.clone(),
        gyroscopic.clone(),
        stiffness.clone(),
    )
    .unwrap();
    Case {
        model,
        mass,
        damping,
        gyroscopic,
        stiffness,
    }
}

fn state_matrix(case: &Case, spin: f64) -> DMatrix<f64> {
    let n = case.mass.nrows();
    let inv = case.mass.clone().try_inverse().unwrap();
    let c = &case.damping + &case.gyroscopic * spin;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n))
        .copy_from(&DMatrix::identity(n, n));
    a.view_mut((n, 0), (n, n))
        .copy_from(&(-&inv * &case.stiffness));
    a.view_mut((n, n), (n, n)).copy_from(&(-&inv * c));
    a
}

fn check(n: usize, seed: u64, kind: u8, spin: f64) -> Result<(), TestCaseError> {
    let case = random_model(n, seed, kind);
    let modal = modal_analysis(&case.model, spin).unwrap();
    // The small solver must not fail silently into faer's.
    let path = if 2 * n <= 64 {
        EigenSolverPath::Small
    } else {
        EigenSolverPath::Faer
    };
    prop_assert_eq!(modal.eigen_solver, path, "eigen-solver path");
    let a = state_matrix(&case, spin);
    let scale = a.norm();
    let reference: Vec<Complex64> = a.complex_eigenvalues().iter().copied().collect();
    // Ours, as the full spectrum: each mode and its conjugate, the real roots, and the
    // rigid-body roots reported apart (zero to within rounding).
    let mut ours: Vec<Complex64> = modal
        .modes
        .iter()
        .flat_map(|m| [m.eigenvalue, m.eigenvalue.conj()])
        .chain(
            modal
                .real_eigenvalues
                .iter()
                .map(|&r| Complex64::new(r, 0.0)),
        )
        .chain(modal.rigid_body_eigenvalues.iter().copied())
        .collect();
    prop_assert_eq!(ours.len(), 2 * n, "spectrum size");
    // Greedy nearest matching against the reference.
    for r in &reference {
        let (k, d) = ours
            .iter()
            .enumerate()
            .map(|(k, l)| (k, (l - r).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap();
        // Zero roots of a rigid coordinate form a Jordan block: √ε accuracy there.
        let tol = if r.norm() < 1e-6 * scale {
            1e-6 * scale
        } else {
            1e-8 * scale
        };
        prop_assert!(
            d <= tol,
            "eigenvalue {} has no match (nearest at {:e})",
            r,
            d
        );
        ours.swap_remove(k);
    }
    for mode in &modal.modes {
        let v = mode.state_vector();
        let av = a.map(|x| Complex64::new(x, 0.0)) * &v;
        let res = (av - &v * mode.eigenvalue).norm();
        prop_assert!(
            res <= 1e-10 * scale * v.norm(),
            "residual {:e} at {}",
            res,
            mode.eigenvalue
        );
        prop_assert!(mode.eigenvalue.im > 0.0);
    }
    // Numerically repeated eigenvalues must come with independent shapes.
    for (i, a) in modal.modes.iter().enumerate() {
        for b in &modal.modes[i + 1..] {
            if (a.eigenvalue - b.eigenvalue).norm() <= 1e-8 * a.eigenvalue.norm() {
                let (u, v) = (
                    DVector::from_vec(a.shape.clone()),
                    DVector::from_vec(b.shape.clone()),
                );
                let cos = u.dotc(&v).norm() / (u.norm() * v.norm());
                prop_assert!(
                    cos < 0.999,
                    "dependent shapes for {} (cos {})",
                    a.eigenvalue,
                    cos
                );
            }
        }
    }
    let ascending = modal.modes.windows(2).all(|pair| {
        pair[0].damped_natural_frequency_rad_s <= pair[1].damped_natural_frequency_rad_s
    });
    prop_assert!(ascending, "modes not in ascending frequency");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn random_small_models_match_an_independent_eigen_solver(
        n in 1usize..=20, seed in any::<u64>(), kind in any::<u8>(), spin in 0.0f64..3000.0,
    ) {
        check(n, seed, kind, spin)?;
    }

    #[test]
    fn isotropic_models_at_rest_have_independent_vectors_for_repeated_roots(
        half in 1usize..=8, seed in any::<u64>(),
    ) {
        check(2 * half, seed, 0, 0.0)?;
    }
}

#[test]
fn random_models_beyond_the_small_solver_match_too() {
    // 40 DOFs = 80 states, above the small solver's 64: faer's path.
    for seed in 0..3 {
        if let Err(e) = check(40, seed, seed as u8, 500.0) {
            panic!("{e}");
        }
    }
}
