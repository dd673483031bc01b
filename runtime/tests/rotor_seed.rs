//! The seed rotor (Adams sec. 2.2.3) as a station file, `examples/rotors/eight_dof.toml`:
//! after condensing the massless bearing-end rotations it gives exactly Eq. 2.18 and the
//! 8-DOF model's eigenvalues; the modal analysis of the uncondensed rotor gives them too.

mod common;

use nalgebra::DMatrix;
use num_complex::Complex64;
use rotorgen::analysis::{ModalAnalysis, modal_analysis, modal_from_matrices, rpm_to_rad_s};
use rotorgen::rotor::{Rotor, load_station_path};
use rotorgen::{DynMatrices, SystemMatrices};

fn example(dir: &str, name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(dir)
        .join(name)
}

fn seed() -> Rotor {
    load_station_path(&example("rotors", "eight_dof.toml")).unwrap()
}

/// The coordinates of the seed kept after condensation, in Eq. 2.18's order
/// (x1 y1 x2 y2 θx θy x3 y3 = x0 y0 x1 y1 θx1 θy1 x2 y2).
const KEPT: [usize; 8] = [0, 1, 4, 5, 6, 7, 8, 9];
/// The massless rotations θx0, θy0, θx2, θy2.
const CONDENSED: [usize; 4] = [2, 3, 10, 11];

fn block(m: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
}

/// Exact static condensation of coordinates without inertia, damping or gyroscopic
/// coupling: K_aa − K_ab K_bb⁻¹ K_ba (typed here, independent of the library's own).
fn condense(m: &SystemMatrices) -> SystemMatrices {
    for mat in [&m.mass, &m.damping, &m.gyroscopic] {
        for &b in &CONDENSED {
            for j in 0..mat.ncols() {
                assert_eq!(mat[(b, j)], 0.0);
                assert_eq!(mat[(j, b)], 0.0);
            }
        }
    }
    let k = &m.stiffness;
    let kbb = block(k, &CONDENSED, &CONDENSED).lu();
    let kba = block(k, &CONDENSED, &KEPT);
    let stiffness = block(k, &KEPT, &KEPT) - block(k, &KEPT, &CONDENSED) * kbb.solve(&kba).unwrap();
    SystemMatrices {
        mass: block(&m.mass, &KEPT, &KEPT),
        damping: block(&m.damping, &KEPT, &KEPT),
        gyroscopic: block(&m.gyroscopic, &KEPT, &KEPT),
        stiffness,
    }
}

fn assert_close(name: &str, a: &DMatrix<f64>, b: &DMatrix<f64>, tol: f64) {
    assert_eq!(a.shape(), b.shape(), "{name}");
    let scale = b.amax();
    for i in 0..a.nrows() {
        for j in 0..a.ncols() {
            let d = (a[(i, j)] - b[(i, j)]).abs();
            assert!(
                d <= tol * scale,
                "{name}[{i},{j}]: {} vs {}",
                a[(i, j)],
                b[(i, j)]
            );
        }
    }
}

#[test]
fn the_seed_station_file_has_three_nodes_and_two_massless_elements() {
    let rotor = seed();
    assert_eq!(rotor.node_count(), 3);
    assert_eq!(rotor.node_positions(), &[0.0, 0.4, 0.8]);
    assert_eq!(rotor.elements().len(), 2);
    for e in rotor.elements() {
        assert_eq!((e.rho, e.shear), (0.0, false));
        assert!((e.e * e.second_moment() - 61359.23151542566).abs() < 1e-9);
    }
    let names = rotor.dof_names();
    assert_eq!(names.len(), 12);
    assert_eq!(names[8..12], ["x2", "y2", "theta_x2", "theta_y2"]);
    let st = rotor.stations();
    assert_eq!(st.len(), 3);
    assert_eq!(
        (&*st[1].name, st[1].x, st[1].y, st[1].position),
        ("1", 4, 5, Some(0.4))
    );
    assert_eq!(rotor.angular_dofs(), vec![2, 3, 6, 7, 10, 11]);
    let f = rotor.unbalance();
    assert_eq!(f.loads.len(), 1);
    assert_eq!(
        (f.loads[0].dof_a.as_str(), f.loads[0].dof_b.as_str()),
        ("x1", "y1")
    );
    assert_eq!(f.loads[0].magnitude, 1.0e-4);
}

#[test]
fn condensed_seed_is_eq_2_18() {
    let rotor = seed();
    let reference = common::EightDof::default().system();
    for rpm in [0.0, 10_000.0] {
        let full = rotor.matrices_at(rpm_to_rad_s(rpm)).unwrap();
        // The library's condensation finds the four massless rotations and agrees with the
        // one typed here.
        let lib = rotorgen::massless::condense(&full).unwrap();
        assert_eq!(lib.partition.condensed, CONDENSED);
        assert!(lib.partition.damped.is_empty());
        assert_eq!(lib.retained, KEPT);
        let c = condense(&full);
        for m in [&c, &lib.reduced] {
            assert_close("M", &m.mass, &reference.mass, 0.0);
            assert_close("C_b", &m.damping, &reference.damping, 0.0);
            assert_close("G", &m.gyroscopic, &reference.gyroscopic, 0.0);
            // EI = E π d⁴/64 differs from the doc's EI in the last digit.
            assert_close("K", &m.stiffness, &reference.stiffness, 1e-13);
        }
    }
}

fn eigenvalues(m: &ModalAnalysis) -> Vec<Complex64> {
    let mut out: Vec<Complex64> = m.modes.iter().map(|m| m.eigenvalue).collect();
    out.extend(m.real_eigenvalues.iter().map(|&r| Complex64::new(r, 0.0)));
    out.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    out
}

#[test]
fn condensed_seed_has_the_eight_dof_eigenvalues() {
    let rotor = seed();
    let hand = common::EightDof::default();
    // The same rotor derived at run time from the model file (as `rotorgen eight-dof`).
    let derived =
        rotorgen::file_model::load_model_path(&example("models", "eight_dof.toml")).unwrap();
    for rpm in [0.0, 3000.0, 10_000.0, 20_000.0] {
        let spin = rpm_to_rad_s(rpm);
        let c = condense(&rotor.matrices_at(spin).unwrap());
        let condensed = eigenvalues(&modal_from_matrices(&c, spin, &[]).unwrap());
        // The analyses take the 12-coordinate rotor as it is (massless rotations and all).
        let full = modal_analysis(&rotor, spin).unwrap();
        assert_eq!(full.modes[0].shape.len(), 12);
        let ours = eigenvalues(&full);
        assert_eq!(ours.len(), condensed.len());
        for (a, b) in ours.iter().zip(&condensed) {
            assert!((a - b).norm() <= 1e-10 * b.norm(), "{rpm} rpm: {a} vs {b}");
        }
        for reference in [
            modal_analysis(&hand, spin).unwrap(),
            modal_analysis(&derived, spin).unwrap(),
        ] {
            let theirs = eigenvalues(&reference);
            assert_eq!(ours.len(), theirs.len(), "{rpm} rpm");
            for (a, b) in ours.iter().zip(&theirs) {
                let err = (a - b).norm() / b.norm();
                assert!(err < 1e-10, "{rpm} rpm: {a} vs {b} (relative {err})");
            }
        }
    }
}
