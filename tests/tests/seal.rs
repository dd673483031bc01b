//! `seal(x, y, field)` on a macro model: the same forces as `bearing(x, y, field)`, declared
//! as a seal, so the critical speed map leaves it out exactly as it leaves out a model file's
//! `kind = "seal"` bearing.

use rotorgen::analysis::ucs::{StiffnessRange, UcsMap, ucs_map};
use rotorgen::file_model::load_model;
use rotorgen::{Bearing, BearingKind, DynMatrices, Model, ModelInfo};

/// Two masses on a shaft spring: a bearing at station 1, a seal at station 2.
#[derive(Model)]
#[rotorgen(coordinates = [x1, y1, x2, y2])]
#[rotorgen(kinetic = 0.5 * m1 * (dot(x1).powi(2) + dot(y1).powi(2))
    + 0.5 * m2 * (dot(x2).powi(2) + dot(y2).powi(2)))]
#[rotorgen(potential = 0.5 * ks * ((x2 - x1).powi(2) + (y2 - y1).powi(2)))]
#[rotorgen(bearing(x1, y1, journal), seal(x2, y2, ring))]
struct WithSeal {
    m1: f64,
    m2: f64,
    ks: f64,
    journal: Bearing,
    ring: Bearing,
}

/// The same rotor with the seal's field declared a bearing.
#[derive(Model)]
#[rotorgen(coordinates = [x1, y1, x2, y2])]
#[rotorgen(kinetic = 0.5 * m1 * (dot(x1).powi(2) + dot(y1).powi(2))
    + 0.5 * m2 * (dot(x2).powi(2) + dot(y2).powi(2)))]
#[rotorgen(potential = 0.5 * ks * ((x2 - x1).powi(2) + (y2 - y1).powi(2)))]
#[rotorgen(bearing(x1, y1, journal), bearing(x2, y2, ring))]
struct AsBearing {
    m1: f64,
    m2: f64,
    ks: f64,
    journal: Bearing,
    ring: Bearing,
}

/// The same rotor without the seal.
#[derive(Model)]
#[rotorgen(coordinates = [x1, y1, x2, y2])]
#[rotorgen(kinetic = 0.5 * m1 * (dot(x1).powi(2) + dot(y1).powi(2))
    + 0.5 * m2 * (dot(x2).powi(2) + dot(y2).powi(2)))]
#[rotorgen(potential = 0.5 * ks * ((x2 - x1).powi(2) + (y2 - y1).powi(2)))]
#[rotorgen(bearing(x1, y1, journal))]
struct NoSeal {
    m1: f64,
    m2: f64,
    ks: f64,
    journal: Bearing,
}

const M1: f64 = 20.0;
const M2: f64 = 5.0;
const KS: f64 = 4.0e6;

fn journal() -> Bearing {
    Bearing::isotropic(3.0e7, 500.0)
}

/// A seal with cross-coupling, so leaving it out and keeping it differ.
fn ring() -> Bearing {
    Bearing {
        kxy: 2.0e5,
        kyx: -2.0e5,
        ..Bearing::isotropic(8.0e5, 50.0)
    }
}

fn with_seal() -> WithSeal {
    WithSeal {
        m1: M1,
        m2: M2,
        ks: KS,
        journal: journal(),
        ring: ring(),
    }
}

fn as_bearing() -> AsBearing {
    AsBearing {
        m1: M1,
        m2: M2,
        ks: KS,
        journal: journal(),
        ring: ring(),
    }
}

fn no_seal() -> NoSeal {
    NoSeal {
        m1: M1,
        m2: M2,
        ks: KS,
        journal: journal(),
    }
}

fn range() -> StiffnessRange {
    StiffnessRange::new(1.0e5, 1.0e9, 9).unwrap()
}

/// Every critical speed of `a` equals that of `b` (same count, relative 1e-9).
fn same_map(a: &UcsMap, b: &UcsMap) -> bool {
    a.critical_speeds_rpm.len() == b.critical_speeds_rpm.len()
        && a.critical_speeds_rpm
            .iter()
            .zip(&b.critical_speeds_rpm)
            .all(|(sa, sb)| {
                sa.len() == sb.len() && sa.iter().zip(sb).all(|(x, y)| (x - y).abs() <= 1e-9 * y)
            })
}

#[test]
fn a_seal_is_declared_with_kind_seal_and_the_same_forces_as_a_bearing() {
    let m = with_seal();
    assert_eq!(m.seals(), ["ring"]);
    assert!(as_bearing().seals().is_empty());
    let kinds: Vec<(String, BearingKind)> = m
        .declared_bearings()
        .into_iter()
        .map(|b| (b.name, b.kind))
        .collect();
    assert_eq!(
        kinds,
        [
            ("journal".to_string(), BearingKind::Bearing),
            ("ring".to_string(), BearingKind::Seal)
        ]
    );
    // Its coefficients enter the equations exactly as a bearing's do.
    let (a, b) = (m.system_matrices(), as_bearing().system_matrices());
    assert_eq!(a.stiffness, b.stiffness);
    assert_eq!(a.damping, b.damping);
    assert_eq!(a.stiffness[(2, 3)], 2.0e5);
}

#[test]
fn the_critical_speed_map_leaves_a_macro_models_seal_out() {
    let with = ucs_map(&with_seal(), &range()).unwrap();
    let without = ucs_map(&no_seal(), &range()).unwrap();
    assert!(same_map(&with, &without));
    let names: Vec<&str> = with.bearings.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["journal"]);
    // As a bearing, the same field gets a spring too: the map changes.
    let bearing = ucs_map(&as_bearing(), &range()).unwrap();
    assert!(!same_map(&with, &bearing));
    assert!((bearing.critical_speeds_rpm[0][0] - with.critical_speeds_rpm[0][0]).abs() > 1.0);
    assert_eq!(bearing.bearings.len(), 2);
}

/// The same rotor as a model file whose second bearing is `kind = "seal"`.
const FILE: &str = r#"
coordinates = ["x1", "y1", "x2", "y2"]
kinetic = "0.5 * m1 * (dot(x1).powi(2) + dot(y1).powi(2)) + 0.5 * m2 * (dot(x2).powi(2) + dot(y2).powi(2))"
potential = "0.5 * ks * ((x2 - x1).powi(2) + (y2 - y1).powi(2))"

[parameters]
m1 = 20.0
m2 = 5.0
ks = 4.0e6

[[bearings]]
name = "journal"
x = "x1"
y = "y1"
kxx = 3.0e7
kyy = 3.0e7
cxx = 500.0
cyy = 500.0

[[bearings]]
name = "ring"
kind = "seal"
x = "x2"
y = "y2"
kxx = 8.0e5
kxy = 2.0e5
kyx = -2.0e5
kyy = 8.0e5
cxx = 50.0
cyy = 50.0
"#;

#[test]
fn a_macro_seal_gives_the_map_of_a_model_file_seal() {
    let file = load_model("seal.toml", FILE).unwrap();
    let kinds: Vec<BearingKind> = file.declared_bearings().iter().map(|b| b.kind).collect();
    assert_eq!(kinds, [BearingKind::Bearing, BearingKind::Seal]);
    // The derivation carries the kind, so the code generated from the file declares it too.
    let seals: Vec<bool> = file.derivation().bearings.iter().map(|b| b.seal).collect();
    assert_eq!(seals, [false, true]);
    let from_file = ucs_map(&file, &range()).unwrap();
    let from_macro = ucs_map(&with_seal(), &range()).unwrap();
    assert!(same_map(&from_file, &from_macro));
}
