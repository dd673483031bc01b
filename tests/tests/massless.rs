//! Exact static condensation: the seed rotor with massless shaft elements and its bearing-end
//! rotations as coordinates (12 DOFs) condenses to the hand-typed Eq. 2.18 (8 DOFs), and has
//! the same eigenvalues as the macro-derived `EightDof`.

use nalgebra::DMatrix;
use num_complex::Complex64;
use rotorgen::analysis::{
    ModalAnalysis, SpeedRange, StabilityOnset, campbell, critical_speeds, modal_analysis,
    modal_from_matrices, stability_onset,
};
use rotorgen::{DynMatrices, SystemMatrices, massless};
use rotorgen_tests::models::EightDof;
use rotorgen_tests::reference::params::{CXX, CXY, CYX, CYY, KXX, KXY, KYX, KYY};
use rotorgen_tests::reference::{EightDofParams, eight_dof as eq218};

/// Node `node`'s coordinate `dof` (0 x, 1 y, 2 θx, 3 θy) in `[x, y, θx, θy]` per node.
fn at(node: usize, dof: usize) -> usize {
    4 * node + dof
}

/// The classic Euler–Bernoulli beam stiffness on (w_i, slope_i, w_j, slope_j).
fn beam(ei: f64, l: f64) -> [[f64; 4]; 4] {
    let f = ei / l.powi(3);
    let (l1, l2) = (l, l * l);
    [
        [12.0 * f, 6.0 * l1 * f, -12.0 * f, 6.0 * l1 * f],
        [6.0 * l1 * f, 4.0 * l2 * f, -6.0 * l1 * f, 2.0 * l2 * f],
        [-12.0 * f, -6.0 * l1 * f, 12.0 * f, -6.0 * l1 * f],
        [6.0 * l1 * f, 2.0 * l2 * f, -6.0 * l1 * f, 4.0 * l2 * f],
    ]
}

/// The seed rotor as 3 nodes and 2 massless beam elements, 12 coordinates
/// `[x, y, θx, θy]` per node (θx = −dy/dz, θy = dx/dz): point masses at the bearing nodes
/// 0 and 2, the disk (m2, IT, IP) at node 1, the bearings on (x, y) of nodes 0 and 2.
fn twelve_dof(p: &EightDofParams) -> SystemMatrices {
    let n = 12;
    let mut k = DMatrix::zeros(n, n);
    let kb = beam(p.ei, p.l);
    for e in 0..2 {
        // x–z plane: (x, θy); y–z plane: (y, −θx), so the slope's sign flips.
        let xz = [
            (at(e, 0), 1.0),
            (at(e, 3), 1.0),
            (at(e + 1, 0), 1.0),
            (at(e + 1, 3), 1.0),
        ];
        let yz = [
            (at(e, 1), 1.0),
            (at(e, 2), -1.0),
            (at(e + 1, 1), 1.0),
            (at(e + 1, 2), -1.0),
        ];
        for plane in [xz, yz] {
            for (a, &(i, si)) in plane.iter().enumerate() {
                for (b, &(j, sj)) in plane.iter().enumerate() {
                    k[(i, j)] += si * sj * kb[a][b];
                }
            }
        }
    }
    let mut m = DMatrix::zeros(n, n);
    let mut c = DMatrix::zeros(n, n);
    for (node, mass, b) in [(0, p.m1, &p.bearing1), (2, p.m3, &p.bearing2)] {
        let (x, y) = (at(node, 0), at(node, 1));
        m[(x, x)] = mass;
        m[(y, y)] = mass;
        k[(x, x)] += b[KXX];
        k[(x, y)] += b[KXY];
        k[(y, x)] += b[KYX];
        k[(y, y)] += b[KYY];
        c[(x, x)] = b[CXX];
        c[(x, y)] = b[CXY];
        c[(y, x)] = b[CYX];
        c[(y, y)] = b[CYY];
    }
    for (dof, v) in [(0, p.m2), (1, p.m2), (2, p.it), (3, p.it)] {
        m[(at(1, dof), at(1, dof))] = v;
    }
    let mut g = DMatrix::zeros(n, n);
    g[(at(1, 2), at(1, 3))] = p.ip;
    g[(at(1, 3), at(1, 2))] = -p.ip;
    SystemMatrices {
        mass: m,
        damping: c,
        gyroscopic: g,
        stiffness: k,
    }
}

fn max_rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

#[test]
fn the_twelve_dof_seed_condenses_exactly_to_eq_2_18() {
    let p = EightDofParams::default();
    let full = twelve_dof(&p);
    let cond = massless::condense(&full).unwrap();
    let bearing_end_rotations = vec![at(0, 2), at(0, 3), at(2, 2), at(2, 3)];
    assert_eq!(cond.partition.condensed, bearing_end_rotations);
    assert!(cond.partition.damped.is_empty());
    // Retained order [x0, y0, x1, y1, θx1, θy1, x2, y2] is Eq. 2.18's.
    assert_eq!(cond.retained, vec![0, 1, 4, 5, 6, 7, 8, 9]);
    let r = &cond.reduced;
    let to_d = |m: eq218::Mat8| DMatrix::from_fn(8, 8, |i, j| m[(i, j)]);
    let k_rel = max_rel(&r.stiffness, &to_d(eq218::stiffness(&p)));
    assert!(k_rel < 1e-12, "K differs by {k_rel:e}");
    assert_eq!(r.mass, to_d(eq218::mass(&p)));
    assert_eq!(r.damping, to_d(eq218::damping(&p)));
    assert_eq!(r.gyroscopic, to_d(eq218::gyroscopic(&p)));
    // The recovered end rotation of a pinned, massless end: θy0 = (x1 − x0)·3/(2L) − θy1/2.
    let mut q_r = vec![0.0; 8];
    q_r[2] = 1.0; // x1, the disk
    let q = cond.expand(&q_r);
    assert!((q[at(0, 3)] - 1.5 / p.l).abs() < 1e-12 / p.l);
    assert!((q[at(2, 3)] + 1.5 / p.l).abs() < 1e-12 / p.l);
}

fn eigenvalues(m: &ModalAnalysis) -> Vec<Complex64> {
    let mut v: Vec<Complex64> = m.modes.iter().map(|m| m.eigenvalue).collect();
    v.extend(m.real_eigenvalues.iter().map(|&r| Complex64::new(r, 0.0)));
    v
}

#[test]
fn the_twelve_dof_seed_has_the_eight_dof_eigenvalues_and_full_shapes() {
    let p = EightDofParams::default();
    let full = twelve_dof(&p);
    for spin in [0.0, 500.0, 2000.0] {
        let big = modal_from_matrices(&full, spin, &[]).unwrap();
        let seed = modal_analysis(&EightDof::default(), spin).unwrap();
        let (a, b) = (eigenvalues(&big), eigenvalues(&seed));
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).norm() <= 1e-10 * y.norm(), "{x} vs {y} at {spin}");
        }
        // The shapes: the retained part is the 8-DOF shape, the end rotations follow.
        let cond = massless::condense(&full).unwrap();
        for (mb, ms) in big.modes.iter().zip(&seed.modes) {
            assert_eq!(mb.shape.len(), 12);
            let part: Vec<Complex64> = cond.retained.iter().map(|&i| mb.shape[i]).collect();
            let dot: Complex64 = part.iter().zip(&ms.shape).map(|(a, b)| a.conj() * b).sum();
            let scale = dot / part.iter().map(|v| v.norm_sqr()).sum::<f64>();
            for (a, b) in part.iter().zip(&ms.shape) {
                assert!((a * scale - b).norm() < 1e-8, "{a} vs {b}");
            }
            let recovered = cond.expand(&part);
            for (a, b) in recovered.iter().zip(&mb.shape) {
                assert!((a - b).norm() < 1e-8 * (1.0 + b.norm()), "{a} vs {b}");
            }
        }
    }
}

/// The 12-DOF seed as a model the sweeps run on; stations (x0, y0), (x1, y1), (x2, y2).
struct Twelve(SystemMatrices);

impl DynMatrices for Twelve {
    fn dof_names(&self) -> Vec<String> {
        (0..3)
            .flat_map(|i| ["x", "y", "theta_x", "theta_y"].map(|d| format!("{d}{i}")))
            .collect()
    }
    fn matrices_at(&self, _spin: f64) -> Result<SystemMatrices, rotorgen::ModelError> {
        Ok(self.0.clone())
    }
    fn speed_dependent(&self) -> bool {
        false
    }
}

#[test]
fn campbell_critical_speeds_and_stability_of_the_twelve_dof_seed_match_the_eight_dof() {
    let twelve = Twelve(twelve_dof(&EightDofParams::default()));
    let eight = EightDof::default();
    let speeds = SpeedRange::new(0.0, 3000.0, 13).speeds().unwrap();
    let (c12, c8) = (
        campbell(&twelve, &speeds).unwrap(),
        campbell(&eight, &speeds).unwrap(),
    );
    assert_eq!(c12.tracks.len(), c8.tracks.len());
    for (a, b) in c12.max_real_part.iter().zip(&c8.max_real_part) {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0), "{a} vs {b}");
    }
    let (k12, k8) = (
        critical_speeds(&twelve, &c12, &[1.0]).unwrap(),
        critical_speeds(&eight, &c8, &[1.0]).unwrap(),
    );
    assert!(!k8.is_empty());
    assert_eq!(k12.len(), k8.len());
    for (a, b) in k12.iter().zip(&k8) {
        assert!((a.speed_rad_s - b.speed_rad_s).abs() <= 1e-8 * b.speed_rad_s);
        assert_eq!(a.whirl, b.whirl);
    }
    let (s12, s8) = (
        stability_onset(&twelve, &c12).unwrap(),
        stability_onset(&eight, &c8).unwrap(),
    );
    match (&s12, &s8) {
        (
            StabilityOnset::Onset { speed_rpm: a, .. },
            StabilityOnset::Onset { speed_rpm: b, .. },
        ) // Two brackets of the bisection (0.01 rpm each).
        => assert!((a - b).abs() <= 0.02, "{a} vs {b}"),
        (
            StabilityOnset::Stable { max_real_part: a, .. },
            StabilityOnset::Stable { max_real_part: b, .. },
        ) => assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0)),
        other => panic!("{other:?}"),
    }
}
