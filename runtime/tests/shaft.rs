//! The derived Timoshenko shaft element against the closed forms of the literature, typed
//! here by hand, independently of the engine: Nelson (1980) and Friswell et al., *Dynamics of
//! Rotating Machines* (2010), ch. 5, for the plane (w, ψ = dw/dz) matrices; the classic
//! Euler–Bernoulli consistent matrices for Φ = 0.

use rotorgen::nalgebra::{SMatrix, SMatrix as Mat};
use rotorgen::shaft::{ShaftElement, ShaftElementModel, ShaftError, ShearCoefficient};
use rotorgen::{ModelError, ModelInfo};

type M4 = SMatrix<f64, 4, 4>;
type M8 = Mat<f64, 8, 8>;

fn symmetric(upper: [[f64; 4]; 4]) -> M4 {
    M4::from_fn(|i, j| if i <= j { upper[i][j] } else { upper[j][i] })
}

/// Translational mass, ρAL/(840(1+Φ)²) × … (Friswell Eq. 5.96, Nelson 1980).
fn translational_mass(rho_a: f64, l: f64, p: f64) -> M4 {
    let (a, b) = (
        312.0 + 588.0 * p + 280.0 * p * p,
        (44.0 + 77.0 * p + 35.0 * p * p) * l,
    );
    let c = 108.0 + 252.0 * p + 140.0 * p * p;
    let d = (26.0 + 63.0 * p + 35.0 * p * p) * l;
    let e = (8.0 + 14.0 * p + 7.0 * p * p) * l * l;
    let f = (6.0 + 14.0 * p + 7.0 * p * p) * l * l;
    let upper = [
        [a, b, c, -d],
        [0.0, e, d, -f],
        [0.0, 0.0, a, -b],
        [0.0, 0.0, 0.0, e],
    ];
    symmetric(upper) * (rho_a * l / (840.0 * (1.0 + p).powi(2)))
}

/// Rotary inertia, ρI/(30L(1+Φ)²) × ….
fn rotary_mass(rho_i: f64, l: f64, p: f64) -> M4 {
    let b = (3.0 - 15.0 * p) * l;
    let e = (4.0 + 5.0 * p + 10.0 * p * p) * l * l;
    let f = (-1.0 - 5.0 * p + 5.0 * p * p) * l * l;
    let upper = [
        [36.0, b, -36.0, b],
        [0.0, e, -b, f],
        [0.0, 0.0, 36.0, -b],
        [0.0, 0.0, 0.0, e],
    ];
    symmetric(upper) * (rho_i / (30.0 * l * (1.0 + p).powi(2)))
}

/// Bending and shear stiffness, EI/(L³(1+Φ)) × ….
fn stiffness4(ei: f64, l: f64, p: f64) -> M4 {
    let (b, e, f) = (6.0 * l, (4.0 + p) * l * l, (2.0 - p) * l * l);
    let upper = [
        [12.0, b, -12.0, b],
        [0.0, e, -b, f],
        [0.0, 0.0, 12.0, -b],
        [0.0, 0.0, 0.0, e],
    ];
    symmetric(upper) * (ei / (l.powi(3) * (1.0 + p)))
}

/// The classic Euler–Bernoulli consistent mass ρAL/420 × … and stiffness EI/L³ × ….
fn euler_bernoulli(rho_a: f64, ei: f64, l: f64) -> (M4, M4) {
    let m = [
        [156.0, 22.0 * l, 54.0, -13.0 * l],
        [0.0, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
        [0.0, 0.0, 156.0, -22.0 * l],
        [0.0, 0.0, 0.0, 4.0 * l * l],
    ];
    let k = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [0.0, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
        [0.0, 0.0, 12.0, -6.0 * l],
        [0.0, 0.0, 0.0, 4.0 * l * l],
    ];
    (
        symmetric(m) * (rho_a * l / 420.0),
        symmetric(k) * (ei / l.powi(3)),
    )
}

/// The plane index and sign of each of the 8 DOFs: the x–z plane is (x, θy) in the
/// standard (w, ψ) basis; the y–z plane is (y, −θx).
const X_PLANE: [(usize, f64); 4] = [(0, 1.0), (3, 1.0), (4, 1.0), (7, 1.0)];
const Y_PLANE: [(usize, f64); 4] = [(1, 1.0), (2, -1.0), (5, 1.0), (6, -1.0)];

/// Both planes of a plane matrix, placed in the 8×8 DOF order.
fn both_planes(m: &M4) -> M8 {
    let mut out = M8::zeros();
    for plane in [X_PLANE, Y_PLANE] {
        for (a, &(i, si)) in plane.iter().enumerate() {
            for (b, &(j, sj)) in plane.iter().enumerate() {
                out[(i, j)] = si * sj * m[(a, b)];
            }
        }
    }
    out
}

/// Friswell's gyroscopic matrix from the polar rotary matrix (ρIp = 2ρI per length):
/// G couples the y–z rotations to the x–z ones, G[y-plane a, x-plane b] = −ρIp/ρI · Mr[a, b]
/// and G[x-plane b, y-plane a] = +ρIp/ρI · Mr[b, a] (so G[θx0, θy0] = +2 Mr[ψ0, ψ0] > 0).
fn gyroscopic8(rho_ip: f64, l: f64, p: f64) -> M8 {
    let mr = rotary_mass(rho_ip, l, p);
    let mut out = M8::zeros();
    for (a, &(i, si)) in Y_PLANE.iter().enumerate() {
        for (b, &(j, sj)) in X_PLANE.iter().enumerate() {
            out[(i, j)] = -si * sj * mr[(a, b)];
            out[(j, i)] = si * sj * mr[(b, a)];
        }
    }
    out
}

fn steel(length: f64, od: f64, id: f64) -> ShaftElement {
    ShaftElement {
        length,
        od,
        id,
        rho: 7810.0,
        e: 211e9,
        g: 81.2e9,
        shear_coefficient: ShearCoefficient::Cowper,
        shear: true,
        rotary_inertia: true,
        gyroscopic: true,
    }
}

/// Max entry-wise difference relative to the largest entry of `expect`.
fn relative_error(got: &M8, expect: &M8) -> f64 {
    let scale = expect.amax();
    (got - expect).amax() / scale
}

fn assert_close(label: &str, got: &M8, expect: &M8, tol: f64) {
    let err = relative_error(got, expect);
    assert!(
        err <= tol,
        "{label}: relative error {err:e}\ngot {got}\nexpected {expect}"
    );
}

fn cases() -> Vec<ShaftElement> {
    let mut sleeve = steel(0.08, 0.2, 0.12);
    sleeve.g = sleeve.e; // a mass-only sleeve material: ν = −1/2
    let mut hutchinson = steel(0.1, 0.06, 0.03);
    hutchinson.shear_coefficient = ShearCoefficient::Hutchinson;
    let mut given = steel(0.3, 0.04, 0.0);
    given.shear_coefficient = ShearCoefficient::Value(0.9);
    vec![
        steel(0.25, 0.05, 0.0),  // ROSS's rotor_example element
        steel(0.05, 0.08, 0.05), // short and hollow: Φ ≈ 1
        steel(1.5, 0.02, 0.0),   // slender: Φ ≈ 1e-4
        sleeve,
        hutchinson,
        given,
    ]
}

#[test]
fn derived_element_equals_the_closed_forms_of_the_literature() {
    for el in cases() {
        let (a, i, l, p) = (el.area(), el.second_moment(), el.length, el.phi());
        let m = el.matrices().unwrap();
        let mass =
            both_planes(&(translational_mass(el.rho * a, l, p) + rotary_mass(el.rho * i, l, p)));
        let k = both_planes(&stiffness4(el.e * i, l, p));
        let g = gyroscopic8(2.0 * el.rho * i, l, p);
        let label = format!("L = {l}, od = {}, id = {}, Φ = {p}", el.od, el.id);
        assert_close(&format!("M, {label}"), &m.mass, &mass, 1e-14);
        assert_close(&format!("K, {label}"), &m.stiffness, &k, 1e-14);
        assert_close(&format!("G, {label}"), &m.gyroscopic, &g, 1e-14);
    }
}

#[test]
fn mass_and_stiffness_are_symmetric_and_gyroscopic_antisymmetric() {
    for el in cases() {
        let m = el.matrices().unwrap();
        let (mm, kk, gg) = (&m.mass, &m.stiffness, &m.gyroscopic);
        assert!((mm - mm.transpose()).amax() <= 1e-15 * mm.amax());
        assert!((kk - kk.transpose()).amax() <= 1e-15 * kk.amax());
        assert!((gg + gg.transpose()).amax() <= 1e-15 * gg.amax());
        assert!(gg.amax() > 0.0);
        // The disk's sign: G[θx0, θy0] > 0.
        assert!(gg[(2, 3)] > 0.0 && gg[(3, 2)] < 0.0);
        // M is positive definite, K positive semi-definite with the 4 rigid-body modes.
        let em = mm.symmetric_eigen().eigenvalues;
        assert!(em.min() > 0.0, "{em}");
        let ek = kk.symmetric_eigen().eigenvalues;
        let zero = ek.iter().filter(|v| v.abs() <= 1e-9 * kk.amax()).count();
        assert_eq!(zero, 4, "{ek}");
    }
}

#[test]
fn without_shear_the_element_is_the_classic_euler_bernoulli_beam() {
    for mut el in cases() {
        el.shear = false;
        el.rotary_inertia = false;
        el.gyroscopic = false;
        assert_eq!(el.phi(), 0.0);
        let (a, i, l) = (el.area(), el.second_moment(), el.length);
        let (m4, k4) = euler_bernoulli(el.rho * a, el.e * i, l);
        let m = el.matrices().unwrap();
        assert_close("EB mass", &m.mass, &both_planes(&m4), 1e-14);
        assert_close("EB stiffness", &m.stiffness, &both_planes(&k4), 1e-14);
        assert_eq!(m.gyroscopic, M8::zeros());
    }
}

#[test]
fn small_phi_tends_to_euler_bernoulli() {
    // Φ ∝ (od/L)²: a very slender element differs from Euler–Bernoulli by O(Φ).
    let el = steel(10.0, 0.01, 0.0);
    let p = el.phi();
    assert!(p > 0.0 && p < 1e-5, "{p}");
    let mut eb = el;
    eb.shear = false;
    let (m, m_eb) = (el.matrices().unwrap(), eb.matrices().unwrap());
    let err = relative_error(&m.stiffness, &m_eb.stiffness);
    assert!(err > 0.0 && err < 10.0 * p, "{err} vs Φ = {p}");
}

#[test]
fn switches_drop_rotary_inertia_and_gyroscopic_terms() {
    let el = steel(0.2, 0.06, 0.02);
    let (a, l, p) = (el.area(), el.length, el.phi());
    let full = el.matrices().unwrap();
    let mut no_rotary = el;
    no_rotary.rotary_inertia = false;
    let m = no_rotary.matrices().unwrap();
    assert_close(
        "M without ρI",
        &m.mass,
        &both_planes(&translational_mass(el.rho * a, l, p)),
        1e-14,
    );
    assert_eq!(m.gyroscopic, full.gyroscopic);
    assert_eq!(m.stiffness, full.stiffness);
    let mut no_gyro = el;
    no_gyro.gyroscopic = false;
    let m = no_gyro.matrices().unwrap();
    assert_eq!(m.gyroscopic, M8::zeros());
    assert_eq!(m.mass, full.mass);
}

#[test]
fn shear_coefficients_of_cowper_and_hutchinson() {
    // Solid section, ν = 0.3: Cowper 6(1.3)/(8.8); Hutchinson (as ROSS) 6(1.3)/(10.96).
    let mut el = steel(0.2, 0.05, 0.0);
    el.g = el.e / 2.6;
    assert!((el.poisson() - 0.3).abs() < 1e-15);
    assert!((el.kappa() - 7.8 / 8.8).abs() < 1e-15);
    el.shear_coefficient = ShearCoefficient::Hutchinson;
    assert!((el.kappa() - 7.8 / 10.96).abs() < 1e-15);
    // Thin-walled limit r → 1, Cowper: κ = 6(1+ν)·4/((7+6ν)·4 + 20 + 12ν) = 2(1+ν)/(4+3ν).
    let mut tube = steel(0.2, 0.1, 0.1 * (1.0 - 1e-9));
    tube.g = tube.e / 2.6;
    assert!((tube.kappa() - 2.6 / 4.9).abs() < 1e-8);
    // A given κ, and Φ = 12EI/(κGAL²).
    el.shear_coefficient = ShearCoefficient::Value(0.75);
    let expect = 12.0 * el.e * el.second_moment() / (0.75 * el.g * el.area() * 0.04);
    assert!((el.phi() - expect).abs() <= 1e-15 * expect);
    // Section properties.
    let hollow = steel(1.0, 0.1, 0.06);
    let pi = std::f64::consts::PI;
    let (a, i) = (
        pi * (0.01 - 0.0036) / 4.0,
        pi * (1e-4 - 0.06f64.powi(4)) / 64.0,
    );
    assert!((hollow.area() - a).abs() <= 1e-15 * a);
    assert!((hollow.second_moment() - i).abs() <= 1e-15 * i);
}

/// A change that makes an element invalid.
type Spoil = fn(&mut ShaftElement);

#[test]
fn bad_geometry_is_a_typed_error() {
    let ok = steel(0.2, 0.05, 0.01);
    let cases: [(Spoil, &str); 7] = [
        (|e| e.length = 0.0, "length"),
        (|e| e.length = f64::NAN, "length"),
        (|e| e.od = -0.05, "od"),
        (|e| e.id = 0.05, "diameters"),
        (|e| e.id = -0.01, "diameters"),
        (|e| e.rho = f64::INFINITY, "rho"),
        (|e| e.g = 0.0, "g"),
    ];
    for (spoil, what) in cases {
        let mut el = ok;
        spoil(&mut el);
        let err = el.matrices().unwrap_err();
        let matches = match &err {
            ShaftError::NonFinite { name, .. } | ShaftError::NotPositive { name, .. } => {
                *name == what
            }
            ShaftError::BadDiameters { .. } => what == "diameters",
            _ => false,
        };
        assert!(matches, "{what}: {err}");
    }
    let mut el = ok;
    el.shear_coefficient = ShearCoefficient::Value(-1.0);
    assert!(matches!(
        el.matrices(),
        Err(ShaftError::BadShearCoefficient { .. })
    ));
    el.shear = false; // κ is not used without shear
    assert!(el.matrices().is_ok());
}

#[test]
fn interpolation_reproduces_the_nodes_and_a_rigid_tilt() {
    let el = steel(0.3, 0.08, 0.0);
    assert!(el.phi() > 0.01);
    let q = [1.0, 2.0, 0.3, -0.4, 5.0, -6.0, 0.7, 0.8];
    assert_eq!(el.interpolate(&q, 0.0), (1.0, 2.0));
    let (x, y) = el.interpolate(&q, 1.0);
    assert!((x - 5.0).abs() < 1e-15 && (y + 6.0).abs() < 1e-15);
    // A rigid tilt x = a + b z (θy = b), y = c − d z (θx = d) is reproduced exactly.
    let (a, b, c, d) = (0.1, 0.5, -0.2, 0.25);
    let l = el.length;
    let tilt = [a, c, d, b, a + b * l, c - d * l, d, b];
    for xi in [0.2, 0.5, 0.9] {
        let (x, y) = el.interpolate(&tilt, xi);
        assert!((x - (a + b * xi * l)).abs() < 1e-15, "{x}");
        assert!((y - (c - d * xi * l)).abs() < 1e-15, "{y}");
    }
    let qc = tilt.map(|v| rotorgen::nalgebra::Complex::new(v, -v));
    let (xc, _) = el.interpolate_complex(&qc, 0.5);
    assert!((xc.re - (a + 0.5 * b * l)).abs() < 1e-15 && (xc.im + xc.re).abs() < 1e-15);
}

#[test]
fn the_derived_model_validates_its_own_parameters() {
    let mut el = steel(0.2, 0.05, 0.0);
    el.shear = false;
    el.rotary_inertia = false;
    el.gyroscopic = false;
    // Φ = 0, ρI = 0 and 2ρI = 0 are regular values; L is a divisor.
    let mut model = el.model();
    assert_eq!((model.phi, model.rho_i, model.rho_ip), (0.0, 0.0, 0.0));
    assert_eq!(model.validate(), Ok(()));
    let info = |key: &str| *model.params().iter().find(|p| p.key == key).unwrap();
    assert!(info("l").nonzero && info("l").positive);
    assert!(!info("phi").positive && !info("rho_i").positive && !info("rho_ip").positive);
    // Φ = −1 makes the denominator 1 + Φ zero: a typed error, not a NaN.
    model.phi = -1.0;
    assert_eq!(
        model.validate(),
        Err(ModelError::ZeroDenominator {
            denominator: "1 + phi".into()
        })
    );
    assert_eq!(
        ShaftElementModel::DOF_NAMES,
        rotorgen::shaft::ELEMENT_DOF_NAMES
    );
}

#[test]
fn shear_coefficient_names_parse() {
    assert_eq!(
        "cowper".parse::<ShearCoefficient>(),
        Ok(ShearCoefficient::Cowper)
    );
    assert_eq!(
        "Hutchinson".parse::<ShearCoefficient>(),
        Ok(ShearCoefficient::Hutchinson)
    );
    assert_eq!(
        "0.85".parse::<ShearCoefficient>(),
        Ok(ShearCoefficient::Value(0.85))
    );
    assert!(matches!(
        "timoshenko".parse::<ShearCoefficient>(),
        Err(ShaftError::UnknownShearCoefficient { .. })
    ));
    assert_eq!(ShearCoefficient::default(), ShearCoefficient::Cowper);
    let g = ShaftElement::shear_modulus(211e9, 0.3);
    assert!((g - 211e9 / 2.6).abs() <= 1e-15 * g);
}
