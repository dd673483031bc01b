//! The lean core: a derived model's matrices against the closed form typed by hand, its state
//! matrix's eigenvalues against the natural frequencies, the printed equations, the
//! parameter checks and `DynMatrices`, all without the analysis stack.

use approx::assert_relative_eq;
use rotorgen::nalgebra::{DMatrix, Matrix4};
use rotorgen::{Bearing, DynMatrices, LinearModel, ModelError, ModelInfo};
use rotorgen_lean_test::{MassOnBearing, RigidRotor};

fn rotor() -> RigidRotor {
    RigidRotor {
        m: 12.0,
        it: 0.3,
        ip: 0.05,
        ka: 2.0e6,
        kb: 3.0e6,
        a: 0.2,
        b: 0.15,
        c: 40.0,
    }
}

#[test]
fn matrices_match_the_closed_form() {
    let r = rotor();
    let (ka, kb, a, b) = (r.ka, r.kb, r.a, r.b);
    let kt = ka + kb;
    let kc = ka * a - kb * b; // x–θy coupling; y–θx is its negative
    let kr = ka * a * a + kb * b * b;
    #[rustfmt::skip]
    let k = Matrix4::new(
        kt,  0.0, 0.0, kc,
        0.0, kt,  -kc, 0.0,
        0.0, -kc, kr,  0.0,
        kc,  0.0, 0.0, kr,
    );
    assert_relative_eq!(r.stiffness(), k, max_relative = 1e-14);
    assert_eq!(
        r.mass(),
        Matrix4::from_diagonal(&[r.m, r.m, r.it, r.it].into())
    );
    assert_eq!(
        r.damping(),
        Matrix4::from_diagonal(&[r.c, r.c, 0.0, 0.0].into())
    );
    // A disk adds G[θx, θy] = +Ip, skew-symmetric.
    let mut g = Matrix4::zeros();
    g[(2, 3)] = r.ip;
    g[(3, 2)] = -r.ip;
    assert_eq!(r.gyroscopic(), g);
    assert_eq!(r.damping_at(100.0), r.damping() + g * 100.0);
}

#[test]
fn state_matrix_eigenvalues_are_the_natural_frequencies() {
    // Symmetric supports, no damping, at rest: cylindrical ω² = 2k/m, conical ω² = 2ka²/It,
    // each twice (x and y planes).
    let r = RigidRotor {
        kb: 2.0e6,
        b: 0.2,
        c: 0.0,
        ..rotor()
    };
    let a = r.state_matrix(0.0).expect("valid rotor");
    let mut omegas: Vec<f64> = a.complex_eigenvalues().iter().map(|l| l.im.abs()).collect();
    omegas.sort_by(f64::total_cmp);
    let cylindrical = (2.0 * r.ka / r.m).sqrt();
    let conical = (2.0 * r.ka * r.a * r.a / r.it).sqrt();
    let mut expected = [cylindrical, cylindrical, conical, conical];
    expected.sort_by(f64::total_cmp);
    for (i, w) in expected.iter().enumerate() {
        // Each frequency appears as ±iω: sorted by |Im λ|, pairs of pairs.
        assert_relative_eq!(omegas[2 * i], *w, max_relative = 1e-9);
        assert_relative_eq!(omegas[2 * i + 1], *w, max_relative = 1e-9);
    }
    // The lower block row is −M⁻¹K, −M⁻¹C.
    assert_relative_eq!(a[(4, 0)], -(r.ka + r.kb) / r.m, max_relative = 1e-14);
    assert_eq!(a[(0, 4)], 1.0);
}

#[test]
fn equations_and_metadata_are_generated() {
    let r = rotor();
    assert_eq!(r.name(), "RigidRotor");
    assert_eq!(ModelInfo::dof_names(&r), ["x", "y", "theta_x", "theta_y"]);
    assert_eq!(ModelInfo::angular_dofs(&r), [2, 3]);
    assert_eq!(r.spin_symbol(), Some("omega"));
    let eq = r.equations();
    let mass: Vec<(usize, usize)> = eq.mass.entries.iter().map(|&(i, j, _)| (i, j)).collect();
    assert_eq!(mass, [(0, 0), (1, 1), (2, 2), (3, 3)]);
    assert_eq!(eq.gyroscopic.entries.len(), 2);
    assert!(eq.gyroscopic.entries.iter().all(|e| e.2.contains("ip")));
    assert!(eq.stiffness.latex.contains("pmatrix"));
    assert!(
        r.generated_source()
            .contains("impl ::rotorgen::LinearModel<4> for RigidRotor")
    );
}

#[test]
fn parameters_are_checked() {
    let mut r = rotor();
    assert_eq!(r.param("ka"), Ok(2.0e6));
    r.set_param("m", -1.0).expect("known key");
    assert!(matches!(r.validate(), Err(ModelError::NotPositive { .. })));
    assert!(matches!(
        r.state_matrix(0.0),
        Err(ModelError::NotPositive { .. })
    ));
    assert!(matches!(
        r.param("mass"),
        Err(ModelError::UnknownParameter { .. })
    ));
}

#[test]
fn dyn_matrices_and_bearings_work_on_the_lean_core() {
    let support = Bearing {
        kxx: 1.0e6,
        kxy: 2.0e5,
        kyx: -2.0e5,
        kyy: 1.5e6,
        cxx: 100.0,
        cxy: 10.0,
        cyx: 10.0,
        cyy: 150.0,
    };
    let model = MassOnBearing { m: 3.0, support };
    let dynamic: &dyn DynMatrices = &model;
    assert_eq!(dynamic.dof_names(), ["x", "y"]);
    assert!(!dynamic.speed_dependent());
    let mats = dynamic.matrices_at(0.0).expect("valid");
    // fx = −kxx x − kxy y − cxx ẋ − cxy ẏ: the rows of K and C are the coefficients.
    let k = DMatrix::from_row_slice(2, 2, &[1.0e6, 2.0e5, -2.0e5, 1.5e6]);
    let c = DMatrix::from_row_slice(2, 2, &[100.0, 10.0, 10.0, 150.0]);
    assert_eq!(mats.stiffness, k);
    assert_eq!(mats.damping, c);
    assert_eq!(mats.mass, DMatrix::identity(2, 2) * 3.0);
    assert_eq!(model.param("support.kxy"), Ok(2.0e5));
}
