//! Sensitivities of station rotors, against central differences of the rotor rebuilt from
//! its spec at p ± h: the shipped 8-DOF rotor as a shaft line (three disks, two
//! cross-coupled bearings) for its bearing coefficients and disk m, it, ip; a rotor with
//! hollow, layered, Euler–Bernoulli, no-rotary-inertia, non-gyroscopic and Hutchinson /
//! given-κ elements for every shaft key (`shaft[i].od`, `.id`, `.length`: the assembled
//! matrices' derivatives and the eigenvalues'); and the 56-node bench rotor's lowest 12
//! modes by the partial solver (left vectors from the banded LU).

mod common;

use rotorgen::analysis::sensitivity::{
    ModeDerivatives, SensitivityAnalysis, sensitivity_analysis, sensitivity_analysis_with,
};
use rotorgen::analysis::{EigenMethod, ModalOptions, ModeWindow, rpm_to_rad_s};
use rotorgen::rotor::{
    Coefficient, MaterialSpec, Rotor, RotorSpec, ShaftSpec, ShearCoefficientSpec, ShearFormula,
    load_station_path, read_station_spec,
};
use rotorgen::{Bearing, DynMatrices, MatrixKind, SystemMatrices};

fn station_rotor() -> Rotor {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/rotors/eight_dof.toml"
    );
    load_station_path(std::path::Path::new(path)).unwrap()
}

/// Sets disk 1's `field` (m, it, ip) or the kxy of the first bearing with a constant one to
/// `v`.
fn set(s: &mut RotorSpec, target: &str, v: f64) {
    match target {
        "disk.m" => s.disks[1].m = v,
        "disk.it" => s.disks[1].it = v,
        "disk.ip" => s.disks[1].ip = v,
        _ => {
            let b = s
                .bearings
                .iter_mut()
                .find(|b| matches!(b.kxy, Coefficient::Constant(_)))
                .unwrap();
            b.kxy = Coefficient::Constant(v);
        }
    }
}

#[test]
fn bearing_and_disk_derivatives_match_central_differences() {
    let rotor = station_rotor();
    let spin = rpm_to_rad_s(9000.0);
    let s = sensitivity_analysis(&rotor, spin).unwrap();
    let spec = rotor.spec();
    let disk = spec.disks[1]
        .name
        .clone()
        .unwrap_or_else(|| "disks[1]".into());
    let (bi, bearing) = spec
        .bearings
        .iter()
        .enumerate()
        .find(|(_, b)| matches!(b.kxy, Coefficient::Constant(_)))
        .unwrap();
    let bname = bearing
        .name
        .clone()
        .unwrap_or_else(|| format!("bearings[{bi}]"));
    let Coefficient::Constant(kxy) = bearing.kxy else {
        unreachable!()
    };
    let cases = [
        ("disk.m", format!("{disk}.m"), spec.disks[1].m),
        ("disk.it", format!("{disk}.it"), spec.disks[1].it),
        ("disk.ip", format!("{disk}.ip"), spec.disks[1].ip),
        ("kxy", format!("{bname}.kxy"), kxy),
    ];
    let dense = ModalOptions::default();
    for (target, key, v) in cases {
        let step = (v, 1e-6 * v.abs());
        let fds = common::eigenvalue_central_differences(spec, spin, &dense, step, |s, x| {
            set(s, target, x)
        });
        for (m, &fd) in s.modes.iter().zip(&fds).take(6) {
            let ModeDerivatives::Differentiable(ps) = &m.derivatives else {
                panic!("mode {} not differentiable", m.index)
            };
            let p = ps.iter().find(|p| p.parameter == key).unwrap();
            assert_eq!(p.value, v);
            assert!(
                ((p.d_eigenvalue - fd) * v).norm() <= 1e-6 * m.eigenvalue.norm(),
                "mode {} ∂λ/∂{key}: exact {}, central difference {fd}",
                m.index,
                p.d_eigenvalue
            );
        }
    }
}

/// A rotor whose shaft exercises every case of the geometry derivatives: hollow elements, a
/// two-layer node pair (a sleeve of another material on element 2), each switch off once,
/// Hutchinson's and a given κ, two disks and two cross-coupled bearings.
fn shaft_test_spec() -> RotorSpec {
    let mut b = Rotor::builder()
        .material(MaterialSpec::with_poisson("steel", 7810.0, 2.11e11, 0.29))
        .material(MaterialSpec::with_shear_modulus(
            "sleeve", 2700.0, 7.0e10, 2.6e10,
        ));
    let mut shafts = vec![
        ShaftSpec::new(0, 0.12, 0.06, 0.0, "steel"),
        ShaftSpec::new(1, 0.15, 0.07, 0.02, "steel"),
        ShaftSpec::new(2, 0.10, 0.065, 0.03, "steel"),
        ShaftSpec::new(3, 0.14, 0.06, 0.015, "steel").euler_bernoulli(),
        ShaftSpec::new(4, 0.11, 0.055, 0.01, "steel").effects(true, false, true),
        ShaftSpec::new(5, 0.13, 0.05, 0.02, "steel").effects(true, true, false),
        ShaftSpec::new(6, 0.12, 0.06, 0.025, "steel"),
        ShaftSpec::new(7, 0.10, 0.05, 0.0, "steel"),
        // The sleeve layer on element 2 (same node pair, same length).
        ShaftSpec::new(2, 0.10, 0.09, 0.065, "sleeve"),
    ];
    shafts[6].shear_coefficient = ShearCoefficientSpec::Formula(ShearFormula::Hutchinson);
    shafts[7].shear_coefficient = ShearCoefficientSpec::Value(0.8);
    for s in shafts {
        b = b.shaft(s);
    }
    let bearing =
        |k: f64, c: f64| Bearing::from_array([k, 0.2 * k, -0.2 * k, 1.3 * k, c, 0.0, 0.0, 1.2 * c]);
    b.disk(3, 12.0, 0.08, 0.15)
        .disk(6, 6.0, 0.03, 0.05)
        .bearing(1, &bearing(2e7, 800.0))
        .bearing(7, &bearing(3e7, 600.0))
        .spec()
        .clone()
}

/// The spec with shaft key `key` (`shaft[i].od` etc.) moved to `v`: od or id of entry i, or
/// the length of every entry on entry i's node pair.
fn with_shaft(spec: &RotorSpec, key: &str, v: f64) -> RotorSpec {
    let (i, field) = parse_shaft_key(key);
    let mut s = spec.clone();
    match field {
        "od" => s.shaft[i].od = v,
        "id" => s.shaft[i].id = v,
        "length" => {
            let n = s.shaft[i].n;
            s.shaft
                .iter_mut()
                .filter(|e| e.n == n)
                .for_each(|e| e.length = v);
        }
        other => panic!("not a shaft field: {other}"),
    }
    s
}

fn parse_shaft_key(key: &str) -> (usize, &str) {
    let rest = key.strip_prefix("shaft[").unwrap();
    let (i, field) = rest.split_once("].").unwrap();
    (i.parse().unwrap(), field)
}

fn matrix(m: &SystemMatrices, kind: MatrixKind) -> &nalgebra::DMatrix<f64> {
    match kind {
        MatrixKind::Mass => &m.mass,
        MatrixKind::Damping => &m.damping,
        MatrixKind::Gyroscopic => &m.gyroscopic,
        MatrixKind::Stiffness => &m.stiffness,
    }
}

#[test]
fn shaft_keys_are_every_entrys_diameters_and_each_node_pairs_length() {
    let rotor = shaft_test_spec().build().unwrap();
    let d = rotor.matrix_derivatives(0.0).unwrap();
    let shaft: Vec<&str> = d
        .keys
        .iter()
        .map(String::as_str)
        .filter(|k| k.starts_with("shaft["))
        .collect();
    let mut expected = Vec::new();
    for i in 0..9 {
        expected.push(format!("shaft[{i}].od"));
        expected.push(format!("shaft[{i}].id"));
        // Entry 8 is the second layer on element 2: its length is `shaft[2].length`.
        if i != 8 {
            expected.push(format!("shaft[{i}].length"));
        }
    }
    assert_eq!(shaft, expected);
    // A solid element's id has no effect (A and I are even in id); a hollow one's has.
    let of = |key: &str| d.keys.iter().position(|k| k == key).unwrap();
    assert!(d.of_param(of("shaft[0].id")).is_empty());
    assert!(!d.of_param(of("shaft[1].id")).is_empty());
    // The entries are sorted by parameter (what `of_param` relies on).
    assert!(d.entries.windows(2).all(|w| w[0].param <= w[1].param));
}

#[test]
fn shaft_matrix_derivatives_match_central_differences_of_the_assembled_matrices() {
    let spec = shaft_test_spec();
    let rotor = spec.build().unwrap();
    let spin = 700.0;
    let d = rotor.matrix_derivatives(spin).unwrap();
    let n = rotor.dof_names().len();
    let mut checked = 0;
    for (p, key) in d
        .keys
        .iter()
        .enumerate()
        .filter(|(_, k)| k.starts_with("shaft["))
    {
        let v = d.values[p];
        if v == 0.0 {
            // A solid element's id: checked to be without entries above.
            continue;
        }
        let h = 1e-5 * v;
        let hi = with_shaft(&spec, key, v + h)
            .build()
            .unwrap()
            .matrices_at(spin)
            .unwrap();
        let lo = with_shaft(&spec, key, v - h)
            .build()
            .unwrap()
            .matrices_at(spin)
            .unwrap();
        let base = rotor.matrices_at(spin).unwrap();
        for kind in [
            MatrixKind::Mass,
            MatrixKind::Damping,
            MatrixKind::Gyroscopic,
            MatrixKind::Stiffness,
        ] {
            let exact = d.dense(p, kind, n);
            let fd = (matrix(&hi, kind) - matrix(&lo, kind)) / (2.0 * h);
            let scale = exact.amax().max(fd.amax());
            let err = (&exact - &fd).amax();
            // Relative 1e-6 of the derivative; a derivative that must vanish (C_b, G of a
            // non-gyroscopic element for its length) against the matrix's own size per unit.
            let floor = 1e-12 * matrix(&base, kind).amax() / v;
            assert!(
                err <= 1e-6 * scale + floor,
                "{key} {kind:?}: exact vs central difference differ by {err:e} (size {scale:e})"
            );
        }
        checked += 1;
    }
    assert_eq!(
        checked,
        9 + 9 + 8 - 2,
        "od ×9, id ×9 (two solid), length ×8"
    );
}

/// `(exact − fd)·p` within 1e-6 |λ| for every one of the first `modes` modes and each key.
fn check_eigenvalue_derivatives(
    s: &SensitivityAnalysis,
    keys: &[&str],
    modes: usize,
    central_differences: impl Fn(&str, (f64, f64)) -> Vec<num_complex::Complex64>,
) {
    for key in keys {
        let m0 = &s.modes[0];
        let ModeDerivatives::Differentiable(ps) = &m0.derivatives else {
            panic!("mode 0 not differentiable")
        };
        let v = ps.iter().find(|p| p.parameter == *key).unwrap().value;
        let fds = central_differences(key, (v, 1e-5 * v));
        let mut largest: f64 = 0.0;
        for (m, &fd) in s.modes.iter().zip(&fds).take(modes) {
            let ModeDerivatives::Differentiable(ps) = &m.derivatives else {
                panic!("mode {} not differentiable", m.index)
            };
            let p = ps.iter().find(|p| p.parameter == *key).unwrap();
            assert!(
                ((p.d_eigenvalue - fd) * v).norm() <= 1e-6 * m.eigenvalue.norm(),
                "mode {} ∂λ/∂{key}: exact {}, central difference {fd}",
                m.index,
                p.d_eigenvalue
            );
            largest = largest.max((p.d_eigenvalue * v).norm() / m.eigenvalue.norm());
        }
        // Not a vacuous comparison: the key moves some mode well above the tolerance.
        assert!(largest > 1e-5, "{key} moves no mode ({largest:e} relative)");
    }
}

#[test]
fn shaft_eigenvalue_derivatives_match_central_differences() {
    let spec = shaft_test_spec();
    let rotor = spec.build().unwrap();
    let spin = rpm_to_rad_s(8000.0);
    let s = sensitivity_analysis(&rotor, spin).unwrap();
    let keys = [
        "shaft[1].od",
        "shaft[2].id",
        "shaft[8].od",
        "shaft[8].id",
        "shaft[2].length",
        "shaft[3].od",
        "shaft[4].length",
        "shaft[5].od",
        "shaft[6].id",
        "shaft[7].od",
    ];
    let dense = ModalOptions::default();
    check_eigenvalue_derivatives(&s, &keys, 6, |key, step| {
        common::eigenvalue_central_differences(&spec, spin, &dense, step, |sp, x| {
            *sp = with_shaft(sp, key, x)
        })
    });
}

#[test]
fn partial_solver_sensitivities_of_the_56_node_rotor_match_central_differences() {
    let spec = read_station_spec("bench.toml", &common::station_rotor_56()).unwrap();
    let rotor = spec.build().unwrap();
    let spin = rpm_to_rad_s(6000.0);
    let options = ModalOptions {
        method: EigenMethod::Krylov,
        window: ModeWindow::lowest(12),
        ..Default::default()
    };
    let s = sensitivity_analysis_with(&rotor, spin, &options).unwrap();
    assert!(s.modes.len() >= 12);
    // 55 base elements + 36 sleeve layers: od, id of each, and 55 lengths.
    let ModeDerivatives::Differentiable(ps) = &s.modes[0].derivatives else {
        panic!("mode 0 not differentiable")
    };
    let shaft = ps
        .iter()
        .filter(|p| p.parameter.starts_with("shaft["))
        .count();
    assert_eq!(shaft, 2 * 91 + 55);
    // shaft[60] is the sleeve layer on node 15 (entries 55.. are the sleeves on 10..45).
    let keys = [
        "shaft[20].od",
        "shaft[20].id",
        "shaft[60].od",
        "shaft[15].length",
        "seal.kxy",
    ];
    check_eigenvalue_derivatives(&s, &keys, 12, |key, step| {
        common::eigenvalue_central_differences(&spec, spin, &options, step, |sp, x| {
            if key == "seal.kxy" {
                sp.bearings[2].kxy = Coefficient::Constant(x);
            } else {
                *sp = with_shaft(sp, key, x);
            }
        })
    });
}
