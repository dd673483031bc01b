//! Hand-written models for the tests and benches: the 8-DOF rotor of the model doc (Eq. 2.18,
//! default parameters), a Jeffcott rotor, a gyroscopic rigid disk and a beam finite-element
//! chain of any size.
#![allow(dead_code)]

use nalgebra::DMatrix;
use rotorgen::analysis::{MatrixModel, Station};
use rotorgen::{Bearing, DynMatrices, ModelError, SystemMatrices};

/// The 8-DOF lateral rotor with the default parameter set of the model doc.
#[derive(Debug, Clone)]
pub struct EightDof {
    pub m1: f64,
    pub m2: f64,
    pub m3: f64,
    pub it: f64,
    pub ip: f64,
    pub ei: f64,
    pub l: f64,
    pub bearing1: Bearing,
    pub bearing2: Bearing,
}

impl Default for EightDof {
    fn default() -> Self {
        EightDof {
            m1: 5.0,
            m2: 30.0,
            m3: 5.0,
            it: 0.16875,
            ip: 0.3375,
            ei: 61359.23151542566,
            l: 0.4,
            bearing1: Bearing {
                kxx: 1.0e7,
                kxy: 2.0e6,
                kyx: -2.0e6,
                kyy: 1.5e7,
                cxx: 2000.0,
                cxy: 100.0,
                cyx: 100.0,
                cyy: 2500.0,
            },
            bearing2: Bearing {
                kxx: 1.2e7,
                kxy: 1.5e6,
                kyx: -1.5e6,
                kyy: 1.8e7,
                cxx: 2500.0,
                cxy: 50.0,
                cyx: 50.0,
                cyy: 3000.0,
            },
        }
    }
}

pub const EIGHT_DOF_NAMES: [&str; 8] = ["x1", "y1", "x2", "y2", "theta_x", "theta_y", "x3", "y3"];

impl EightDof {
    /// M, C_b, G, K of Eq. 2.18.
    pub fn system(&self) -> SystemMatrices {
        let mut mass = DMatrix::zeros(8, 8);
        for (i, v) in [
            self.m1, self.m1, self.m2, self.m2, self.it, self.it, self.m3, self.m3,
        ]
        .into_iter()
        .enumerate()
        {
            mass[(i, i)] = v;
        }
        let mut damping = DMatrix::zeros(8, 8);
        let mut stiffness = DMatrix::zeros(8, 8);
        let k = 3.0 * self.ei / self.l.powi(3);
        let l = self.l;
        #[rustfmt::skip]
        let shaft = [
            1.0, 0.0, -1.0, 0.0, 0.0, l, 0.0, 0.0,
            0.0, 1.0, 0.0, -1.0, -l, 0.0, 0.0, 0.0,
            -1.0, 0.0, 2.0, 0.0, 0.0, 0.0, -1.0, 0.0,
            0.0, -1.0, 0.0, 2.0, 0.0, 0.0, 0.0, -1.0,
            0.0, -l, 0.0, 0.0, 2.0 * l * l, 0.0, 0.0, l,
            l, 0.0, 0.0, 0.0, 0.0, 2.0 * l * l, -l, 0.0,
            0.0, 0.0, -1.0, 0.0, 0.0, -l, 1.0, 0.0,
            0.0, 0.0, 0.0, -1.0, l, 0.0, 0.0, 1.0,
        ];
        for i in 0..8 {
            for j in 0..8 {
                stiffness[(i, j)] = k * shaft[8 * i + j];
            }
        }
        for (b, o) in [(&self.bearing1, 0), (&self.bearing2, 6)] {
            stiffness[(o, o)] += b.kxx;
            stiffness[(o, o + 1)] += b.kxy;
            stiffness[(o + 1, o)] += b.kyx;
            stiffness[(o + 1, o + 1)] += b.kyy;
            damping[(o, o)] += b.cxx;
            damping[(o, o + 1)] += b.cxy;
            damping[(o + 1, o)] += b.cyx;
            damping[(o + 1, o + 1)] += b.cyy;
        }
        let mut gyroscopic = DMatrix::zeros(8, 8);
        gyroscopic[(4, 5)] = self.ip;
        gyroscopic[(5, 4)] = -self.ip;
        SystemMatrices {
            mass,
            damping,
            gyroscopic,
            stiffness,
        }
    }

    /// The same model as a `MatrixModel` with station positions 0, L, 2L.
    pub fn matrix_model(&self) -> MatrixModel {
        let s = self.system();
        MatrixModel::new(
            names(&EIGHT_DOF_NAMES),
            s.mass,
            s.damping,
            s.gyroscopic,
            s.stiffness,
        )
        .and_then(|m| m.with_station_positions(&[0.0, self.l, 2.0 * self.l]))
        .expect("the default model is valid")
    }
}

/// The hand-written model implements the trait directly (as a macro model would via
/// `ModelInfo`): constant matrices, stations detected from the names.
impl DynMatrices for EightDof {
    fn dof_names(&self) -> Vec<String> {
        names(&EIGHT_DOF_NAMES)
    }
    fn matrices_at(&self, _spin: f64) -> Result<SystemMatrices, ModelError> {
        for (name, v) in [
            ("m1", self.m1),
            ("m2", self.m2),
            ("m3", self.m3),
            ("it", self.it),
        ] {
            if !v.is_finite() {
                return Err(ModelError::NonFinite {
                    name: name.into(),
                    value: v,
                });
            }
            if v <= 0.0 {
                return Err(ModelError::NotPositive {
                    name: name.into(),
                    value: v,
                });
            }
        }
        Ok(self.system())
    }
    fn speed_dependent(&self) -> bool {
        false
    }
    /// `bearing1` on (x1, y1), `bearing2` on (x3, y3).
    fn declared_bearings(&self) -> Vec<rotorgen::DeclaredBearing> {
        vec![
            rotorgen::DeclaredBearing::constant("bearing1", 0, 1, self.bearing1),
            rotorgen::DeclaredBearing::constant("bearing2", 6, 7, self.bearing2),
        ]
    }
    fn stations(&self) -> Vec<Station> {
        let mut s = rotorgen::analysis::detect_stations(&self.dof_names());
        for (st, z) in s.iter_mut().zip([0.0, self.l, 2.0 * self.l]) {
            st.position = Some(z);
        }
        s
    }
}

pub fn names(n: &[&str]) -> Vec<String> {
    n.iter().map(|s| s.to_string()).collect()
}

/// Jeffcott rotor: mass m, stiffness k, damping c in x and y.
pub fn jeffcott(m: f64, k: f64, c: f64) -> MatrixModel {
    let eye = DMatrix::<f64>::identity(2, 2);
    MatrixModel::new(
        names(&["x", "y"]),
        &eye * m,
        &eye * c,
        DMatrix::zeros(2, 2),
        &eye * k,
    )
    .expect("valid")
}

/// A rigid disk on a tilting spring: coordinates theta_x, theta_y.
pub fn rigid_disk(it: f64, ip: f64, k: f64) -> MatrixModel {
    let eye = DMatrix::<f64>::identity(2, 2);
    let mut g = DMatrix::zeros(2, 2);
    g[(0, 1)] = ip;
    g[(1, 0)] = -ip;
    MatrixModel::new(
        names(&["theta_x", "theta_y"]),
        &eye * it,
        DMatrix::zeros(2, 2),
        g,
        &eye * k,
    )
    .expect("valid")
}

/// A steel shaft of Euler–Bernoulli beam elements with `nodes` nodes (4 DOFs each: x, y,
/// theta_x, theta_y), cross-coupled bearings at both ends and a disk at the middle node:
/// `4 nodes` DOFs (84 nodes give the 336-DOF model).
pub fn beam_model(nodes: usize) -> MatrixModel {
    assert!(nodes >= 2);
    let n = 4 * nodes;
    let length = 1.5;
    let d: f64 = 0.08;
    let (e, rho) = (2.0e11, 7800.0);
    let area = std::f64::consts::PI * d * d / 4.0;
    let inertia = std::f64::consts::PI * d.powi(4) / 64.0;
    let le = length / (nodes - 1) as f64;
    let mut mass = DMatrix::zeros(n, n);
    let mut stiff = DMatrix::zeros(n, n);
    let mut gyro = DMatrix::zeros(n, n);
    let mut damp = DMatrix::zeros(n, n);
    let ei = e * inertia / le.powi(3);
    #[rustfmt::skip]
    let ke = [
        12.0, 6.0 * le, -12.0, 6.0 * le,
        6.0 * le, 4.0 * le * le, -6.0 * le, 2.0 * le * le,
        -12.0, -6.0 * le, 12.0, -6.0 * le,
        6.0 * le, 2.0 * le * le, -6.0 * le, 4.0 * le * le,
    ];
    let me_f = rho * area * le / 420.0;
    #[rustfmt::skip]
    let me = [
        156.0, 22.0 * le, 54.0, -13.0 * le,
        22.0 * le, 4.0 * le * le, 13.0 * le, -3.0 * le * le,
        54.0, 13.0 * le, 156.0, -22.0 * le,
        -13.0 * le, -3.0 * le * le, -22.0 * le, 4.0 * le * le,
    ];
    for el in 0..nodes - 1 {
        let (a, b) = (4 * el, 4 * (el + 1));
        // x–z plane: (x, theta_y), dx/dz = +theta_y.
        let xz = [a, a + 3, b, b + 3];
        // y–z plane: (y, −theta_x), dy/dz = −theta_x.
        let yz = [a + 1, a + 2, b + 1, b + 2];
        let sign = [1.0, -1.0, 1.0, -1.0];
        for r in 0..4 {
            for c in 0..4 {
                stiff[(xz[r], xz[c])] += ei * ke[4 * r + c];
                mass[(xz[r], xz[c])] += me_f * me[4 * r + c];
                stiff[(yz[r], yz[c])] += sign[r] * sign[c] * ei * ke[4 * r + c];
                mass[(yz[r], yz[c])] += sign[r] * sign[c] * me_f * me[4 * r + c];
            }
        }
        // Shaft polar inertia, lumped half to each node.
        let ip_half = 0.5 * rho * 2.0 * inertia * le;
        for node in [a, b] {
            gyro[(node + 2, node + 3)] += ip_half;
            gyro[(node + 3, node + 2)] -= ip_half;
        }
    }
    // Disk at the middle node.
    let mid = 4 * (nodes / 2);
    let (md, it, ip) = (30.0, 0.16875, 0.3375);
    mass[(mid, mid)] += md;
    mass[(mid + 1, mid + 1)] += md;
    mass[(mid + 2, mid + 2)] += it;
    mass[(mid + 3, mid + 3)] += it;
    gyro[(mid + 2, mid + 3)] += ip;
    gyro[(mid + 3, mid + 2)] -= ip;
    for (o, kxx, kyy, kxy) in [
        (0, 1.0e7, 1.5e7, 2.0e6),
        (4 * (nodes - 1), 1.2e7, 1.8e7, 1.5e6),
    ] {
        stiff[(o, o)] += kxx;
        stiff[(o + 1, o + 1)] += kyy;
        stiff[(o, o + 1)] += kxy;
        stiff[(o + 1, o)] -= kxy;
        damp[(o, o)] += 2000.0;
        damp[(o + 1, o + 1)] += 2500.0;
    }
    let mut dof_names = Vec::with_capacity(n);
    for i in 0..nodes {
        for p in ["x", "y", "theta_x", "theta_y"] {
            dof_names.push(format!("{p}{i}"));
        }
    }
    let positions: Vec<f64> = (0..nodes).map(|i| i as f64 * le).collect();
    MatrixModel::new(dof_names, mass, damp, gyro, stiff)
        .and_then(|m| m.with_station_positions(&positions))
        .expect("valid beam model")
}

/// Jeffcott rotor with rotating (internal) damping `cr` and non-rotating damping `cn`:
/// `K(Ω) = [[k, cr Ω], [−cr Ω, k]]`, `C = (cn + cr) I`, tabulated (exactly, being linear) on
/// `[0, max_speed]`. Unstable above `Ω = √(k/m) (1 + cn/cr)`.
pub fn internally_damped_jeffcott(m: f64, k: f64, cn: f64, cr: f64, max_speed: f64) -> MatrixModel {
    let eye = DMatrix::<f64>::identity(2, 2);
    let k_at = |w: f64| DMatrix::from_row_slice(2, 2, &[k, cr * w, -cr * w, k]);
    MatrixModel::new(
        names(&["x", "y"]),
        &eye * m,
        &eye * (cn + cr),
        DMatrix::zeros(2, 2),
        &eye * k,
    )
    .and_then(|model| {
        model.with_speed_table(
            vec![0.0, max_speed],
            Some(vec![k_at(0.0), k_at(max_speed)]),
            None,
        )
    })
    .expect("valid")
}

/// A rigid disk (tilt coordinates) and an uncoupled anisotropic Jeffcott (x, y) whose
/// frequencies the backward tilt mode crosses as the speed rises.
pub fn disk_and_jeffcott() -> MatrixModel {
    let (it, ip, kt) = (0.16875, 0.3375, 2.0e4); // tilt modes at 344 rad/s at rest
    let (m, kx, ky) = (2.0, 2.0e5, 2.4e5); // 316 and 346 rad/s
    let mut mass = DMatrix::zeros(4, 4);
    let mut stiff = DMatrix::zeros(4, 4);
    let mut g = DMatrix::zeros(4, 4);
    for (i, (mi, ki)) in [(m, kx), (m, ky), (it, kt), (it, kt)]
        .into_iter()
        .enumerate()
    {
        mass[(i, i)] = mi;
        stiff[(i, i)] = ki;
    }
    g[(2, 3)] = ip;
    g[(3, 2)] = -ip;
    let c = &mass * 0.5;
    MatrixModel::new(names(&["x", "y", "theta_x", "theta_y"]), mass, c, g, stiff).expect("valid")
}

/// The text of a 56-node, 91-element station rotor: a stepped 55-element main shaft, 36
/// sleeve layers (an impeller hub and a thrust collar region), three disks, two bearings
/// with speed tables and a seal, and an unbalance.
pub fn station_rotor_56() -> String {
    let mut s = String::from(
        "name = \"Bench56\"\n\
         [[materials]]\nname = \"steel\"\nrho = 7833.4\ne = 2.0684e11\ng = 8.2737e10\n\
         [[materials]]\nname = \"sleeve\"\nrho = 7833.4\ne = 2.0684e11\npoisson = 0.3\n",
    );
    for n in 0..55 {
        let od = 0.08 + 0.002 * (n % 7) as f64;
        s += &format!(
            "[[shaft]]\nn = {n}\nlength = {}\nod = {od}\nid = 0.01\nmaterial = \"steel\"\n",
            0.02 + 0.0005 * (n % 5) as f64
        );
    }
    for n in 10..46 {
        s += &format!(
            "[[shaft]]\nn = {n}\nlength = {}\nod = 0.13\nid = 0.095\nmaterial = \"sleeve\"\n",
            0.02 + 0.0005 * (n % 5) as f64
        );
    }
    for (n, m) in [(15, 6.9), (28, 12.0), (40, 5.5)] {
        s += &format!("[[disks]]\nn = {n}\nm = {m}\nit = 0.025\nip = 0.047\n");
    }
    for n in [4, 50] {
        s += &format!(
            "[[bearings]]\nn = {n}\nspeeds_rpm = [1000, 4000, 7000, 10000]\n\
             kxx = [1.0e8, 1.2e8, 1.5e8, 1.7e8]\nkyy = [1.1e8, 1.3e8, 1.6e8, 1.8e8]\n\
             kxy = [1e6, 3e6, 6e6, 9e6]\nkyx = [-1e6, -3e6, -6e6, -9e6]\n\
             cxx = [2e5, 1.8e5, 1.6e5, 1.5e5]\ncyy = [2e5, 1.8e5, 1.6e5, 1.5e5]\n"
        );
    }
    s += "[[bearings]]\nn = 30\nname = \"seal\"\nkxx = 1e6\nkyy = 1e6\nkxy = 2e5\nkyx = -2e5\ncxx = 1e3\ncyy = 1e3\n";
    s += "[[unbalance]]\nn = 28\nmagnitude = 1e-4\n";
    s
}

/// The CLI's `chain:N` built-in as a matrix model (the same as the engine derives from
/// `rotorgen_lagrange::chain`, assembled by hand): N stations along a 0.8 m steel shaft
/// (EI = 61359.23 N m²), station mass 40/N kg, It = 0.17/N, Ip = 0.34/N kg m², Euler–Bernoulli
/// elements between neighbours, the 8-coefficient bearings of the built-in at stations 1
/// and N. Coordinates x, y, θx, θy per station.
pub fn chain_model(stations: usize) -> MatrixModel {
    let n = 4 * stations;
    let le = 0.8 / (stations - 1) as f64;
    let ei = 61359.23151542566 / le.powi(3);
    let (m, it, ip) = (
        40.0 / stations as f64,
        0.17 / stations as f64,
        0.34 / stations as f64,
    );
    let mut mass = DMatrix::zeros(n, n);
    let mut stiff = DMatrix::zeros(n, n);
    let mut gyro = DMatrix::zeros(n, n);
    let mut damp = DMatrix::zeros(n, n);
    for s in 0..stations {
        let o = 4 * s;
        mass[(o, o)] = m;
        mass[(o + 1, o + 1)] = m;
        mass[(o + 2, o + 2)] = it;
        mass[(o + 3, o + 3)] = it;
        gyro[(o + 2, o + 3)] = ip;
        gyro[(o + 3, o + 2)] = -ip;
    }
    #[rustfmt::skip]
    let ke = [
        12.0, 6.0 * le, -12.0, 6.0 * le,
        6.0 * le, 4.0 * le * le, -6.0 * le, 2.0 * le * le,
        -12.0, -6.0 * le, 12.0, -6.0 * le,
        6.0 * le, 2.0 * le * le, -6.0 * le, 4.0 * le * le,
    ];
    for el in 0..stations - 1 {
        let (a, b) = (4 * el, 4 * (el + 1));
        let xz = [a, a + 3, b, b + 3];
        let yz = [a + 1, a + 2, b + 1, b + 2];
        let sign = [1.0, -1.0, 1.0, -1.0];
        for r in 0..4 {
            for c in 0..4 {
                stiff[(xz[r], xz[c])] += ei * ke[4 * r + c];
                stiff[(yz[r], yz[c])] += sign[r] * sign[c] * ei * ke[4 * r + c];
            }
        }
    }
    let bearings = [
        (
            0,
            [1.0e7, 2.0e6, -2.0e6, 1.5e7, 2000.0, 100.0, 100.0, 2500.0],
        ),
        (
            4 * (stations - 1),
            [1.2e7, 1.5e6, -1.5e6, 1.8e7, 2500.0, 50.0, 50.0, 3000.0],
        ),
    ];
    for (o, c) in bearings {
        stiff[(o, o)] += c[0];
        stiff[(o, o + 1)] += c[1];
        stiff[(o + 1, o)] += c[2];
        stiff[(o + 1, o + 1)] += c[3];
        damp[(o, o)] += c[4];
        damp[(o, o + 1)] += c[5];
        damp[(o + 1, o)] += c[6];
        damp[(o + 1, o + 1)] += c[7];
    }
    let mut dof_names = Vec::with_capacity(n);
    for i in 1..=stations {
        for p in ["x", "y", "theta_x", "theta_y"] {
            dof_names.push(format!("{p}_{i}"));
        }
    }
    let positions: Vec<f64> = (0..stations).map(|i| i as f64 * le).collect();
    MatrixModel::new(dof_names, mass, damp, gyro, stiff)
        .and_then(|m| m.with_station_positions(&positions))
        .expect("valid chain model")
}

/// dλ/dp of a station rotor's modes by central differences, `(λ(v + h) − λ(v − h)) / 2h` mode
/// by mode: `set(spec, x)` sets the parameter p of a copy of `spec` to x, and the rebuilt
/// rotor's modes are those of `modal_analysis_with(rotor, spin, options)`.
#[cfg(feature = "files")]
pub fn eigenvalue_central_differences(
    spec: &rotorgen::rotor::RotorSpec,
    spin: f64,
    options: &rotorgen::analysis::ModalOptions,
    (v, h): (f64, f64),
    set: impl Fn(&mut rotorgen::rotor::RotorSpec, f64),
) -> Vec<num_complex::Complex64> {
    let eigenvalues = |x: f64| {
        let mut s = spec.clone();
        set(&mut s, x);
        let rotor = s.build().expect("the perturbed rotor builds");
        rotorgen::analysis::modal_analysis_with(&rotor, spin, options)
            .expect("the perturbed rotor's modes")
            .modes
            .into_iter()
            .map(|m| m.eigenvalue)
            .collect::<Vec<_>>()
    };
    let (hi, lo) = (eigenvalues(v + h), eigenvalues(v - h));
    hi.iter()
        .zip(&lo)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect()
}
