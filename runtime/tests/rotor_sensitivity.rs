//! Sensitivities of a station rotor (the shipped 8-DOF rotor as a shaft line: three disks,
//! two cross-coupled bearings) to its bearing coefficients and disk m, it, ip, against central differences of
//! the eigenvalues of the rotor rebuilt from its spec at p ± h.

use rotorgen::analysis::sensitivity::{ModeDerivatives, sensitivity_analysis};
use rotorgen::analysis::{modal_analysis, rpm_to_rad_s};
use rotorgen::rotor::{Coefficient, Rotor, RotorSpec, load_station_path};

fn station_rotor() -> Rotor {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/rotors/eight_dof.toml"
    );
    load_station_path(std::path::Path::new(path)).unwrap()
}

/// The rotor with disk 1's `field` (m, it, ip) or a constant coefficient of the first
/// bearing with one (`kxx`...) set to `v`.
fn with(spec: &RotorSpec, target: &str, v: f64) -> Rotor {
    let mut s = spec.clone();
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
    s.build().unwrap()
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
    for (target, key, v) in cases {
        let h = 1e-6 * v.abs();
        let hi = modal_analysis(&with(spec, target, v + h), spin)
            .unwrap()
            .modes;
        let lo = modal_analysis(&with(spec, target, v - h), spin)
            .unwrap()
            .modes;
        for (m, (a, b)) in s.modes.iter().zip(hi.iter().zip(&lo)).take(6) {
            let ModeDerivatives::Differentiable(ps) = &m.derivatives else {
                panic!("mode {} not differentiable", m.index)
            };
            let p = ps.iter().find(|p| p.parameter == key).unwrap();
            assert_eq!(p.value, v);
            let fd = (a.eigenvalue - b.eigenvalue) / (2.0 * h);
            assert!(
                ((p.d_eigenvalue - fd) * v).norm() <= 1e-6 * m.eigenvalue.norm(),
                "mode {} ∂λ/∂{key}: exact {}, central difference {fd}",
                m.index,
                p.d_eigenvalue
            );
        }
    }
}
