//! ROSS rotor files read as station rotors (`rotorgen::rotor::ross`), and station files
//! written back (`station_toml`).
//!
//! `data/ross_rotor_example.toml` is ROSS 3.1's `rotor_example()` saved by `Rotor.save`, and
//! `data/ross_rotor_example_eigen.json` ROSS's lateral eigenvalues of it (both copied from
//! shared/fixtures/ross). The imported file must give every eigenvalue to 1e-9 relative; the
//! refusals name the file, line and section.

use std::path::{Path, PathBuf};

use num_complex::Complex64;
use rotorgen::DynMatrices;
use rotorgen::analysis::{modal_analysis, rpm_to_rad_s};
use rotorgen::rotor::{
    Coefficient, Interpolation, Rotor, ShearCoefficientSpec, ShearFormula, load_ross_file,
    load_ross_path, load_station_file, load_station_path, read_ross_spec, station_toml,
};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn ross_example() -> Rotor {
    load_ross_path(&data("ross_rotor_example.toml")).unwrap()
}

#[test]
fn ross_file_matches_ross_eigenvalues_to_1e9() {
    let rotor = ross_example();
    let fixture: serde_json::Value =
        serde_json::from_str(include_str!("data/ross_rotor_example_eigen.json")).unwrap();
    let positions: Vec<f64> = fixture["nodes_pos"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(rotor.node_positions(), &positions[..]);
    let speeds = fixture["speeds"].as_array().unwrap();
    assert_eq!(speeds.len(), 3);
    for speed in speeds {
        let rpm = speed["speed_rpm"].as_f64().unwrap();
        let modal = modal_analysis(&rotor, rpm_to_rad_s(rpm)).unwrap();
        let ross = speed["eigenvalues"].as_array().unwrap();
        // x, y, α, β of 7 nodes: 28 DOFs, 28 modes with Im λ > 0.
        assert_eq!(ross.len(), 28);
        assert_eq!(modal.modes.len(), ross.len(), "{rpm} rpm");
        for (k, (mode, l)) in modal.modes.iter().zip(ross).enumerate() {
            let want = Complex64::new(l[0].as_f64().unwrap(), l[1].as_f64().unwrap());
            let err = (mode.eigenvalue - want).norm() / want.norm();
            assert!(
                err < 1e-9,
                "{rpm} rpm, mode {k}: {} vs {want} ({err})",
                mode.eigenvalue
            );
        }
    }
}

/// The import equals the hand translation `examples/rotors/ross_rotor_example.toml`.
#[test]
fn ross_file_matches_the_hand_translation() {
    let imported = ross_example();
    let hand = load_station_path(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/rotors/ross_rotor_example.toml"),
    )
    .unwrap();
    assert_eq!(imported.node_positions(), hand.node_positions());
    for rpm in [0.0, 5000.0] {
        let a = imported.matrices_at(rpm_to_rad_s(rpm)).unwrap();
        let b = hand.matrices_at(rpm_to_rad_s(rpm)).unwrap();
        assert_eq!(a, b, "{rpm} rpm");
    }
    let spec = imported.spec();
    assert_eq!(spec.name, "ross_rotor_example");
    assert_eq!(spec.materials.len(), 1);
    assert_eq!(spec.disks[1].name.as_deref(), Some("Disk 1"));
    assert_eq!(spec.bearings[0].name.as_deref(), Some("Bearing 0"));
    assert_eq!(spec.bearings[1].kyy, Coefficient::Constant(800_000.0));
}

fn max_rel_diff(a: &nalgebra::DMatrix<f64>, b: &nalgebra::DMatrix<f64>) -> f64 {
    let scale = a.amax().max(b.amax()).max(f64::MIN_POSITIVE);
    (a - b).amax() / scale
}

/// Writes `rotor` as a station file, reads it back, and compares spec and matrices.
fn round_trip(rotor: &Rotor, speeds: &[f64]) -> String {
    let text = station_toml(rotor.spec(), "a header\nof two lines").unwrap();
    let again = load_station_file("written.toml", &text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(again.spec(), rotor.spec(), "{text}");
    for &w in speeds {
        let a = rotor.matrices_at(w).unwrap();
        let b = again.matrices_at(w).unwrap();
        for (x, y) in [
            (&a.mass, &b.mass),
            (&a.damping, &b.damping),
            (&a.gyroscopic, &b.gyroscopic),
            (&a.stiffness, &b.stiffness),
        ] {
            assert!(max_rel_diff(x, y) <= 1e-12, "{w} rad/s");
        }
    }
    text
}

#[test]
fn station_file_written_reads_back_to_the_same_rotor() {
    let text = round_trip(&ross_example(), &[0.0, 300.0, 1000.0]);
    assert!(
        text.starts_with("# a header\n# of two lines\n\nname = "),
        "{text}"
    );
    // No empty sections.
    assert!(!text.contains("unbalance"), "{text}");
    let tabulated = load_ross_file("tabulated.toml", TABULATED).unwrap();
    round_trip(&tabulated, &[0.0, 50.0, 150.0, 400.0]);
}

/// A ROSS file with the features the import maps beyond `rotor_example()`: a hollow
/// Hutchinson element, a layer (two elements on one node pair), a material given by E and
/// Poisson, two materials of the same name, a seal, and bearings with speed tables.
const TABULATED: &str = r#"
ross_version = "3.1.0"

[parameters]
tag = "tabulated"
alpha = 0.0
beta = 0.0
default_damping_ratio = 0.0

["ShaftElement_s0"]
L = 0.3
idl = 0.01
odl = 0.06
idr = 0.01
odr = 0.06
n = 0
shear_method_calc = "hutchinson"
tag = "s0"

["ShaftElement_s0".material]
name = "Steel"
rho = 7810.0
E = 211000000000.0
G_s = 81200000000.0

["ShaftElement_s0b"]
L = 0.3
idl = 0.06
odl = 0.07
n = 0
rotary_inertia = false

["ShaftElement_s0b".material]
name = "Sleeve"
rho = 2700.0
E = 70000000000.0
Poisson = 0.33

["ShaftElement_s1"]
L = 0.4
idl = 0.0
odl = 0.05
n = 1
shear_effects = false
gyroscopic = false

["ShaftElement_s1".material]
name = "Steel"
rho = 7850.0
E = 205000000000.0
G_s = 80000000000.0

["DiskElement_d"]
n = 1
m = 12.0
Id = 0.05
Ip = 0.09
tag = "impeller"

["BearingElement_b0"]
n = 0
kxx = [1.0e7, 2.0e7, 4.0e7]
kyy = [0.8e7, 1.5e7, 3.0e7]
kxy = [0.0, 1.0e6, 3.0e6]
cxx = [500.0, 400.0, 300.0]
frequency = [0.0, 100.0, 300.0]
interpolation = "linear"
tag = "b0"

["BearingElement_b1"]
n = 2
kxx = [5.0e7, 6.0e7]
cxx = [800.0, 800.0]
speed = [0.0, 200.0]
tag = "b1"

["SealElement_s"]
n = 1
kxx = [1.0e5]
kxy = [2.0e4]
kyx = [-2.0e4]
cxx = [50.0]
seal_leakage = 0.1
tag = "eye"
"#;

#[test]
fn ross_features_map_onto_the_station_rotor() {
    let spec = read_ross_spec("tabulated.toml", TABULATED).unwrap();
    assert_eq!(spec.name, "tabulated");
    let names: Vec<&str> = spec.materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["Steel", "Sleeve", "Steel-2"]);
    assert_eq!(spec.materials[1].poisson, Some(0.33));
    assert_eq!(spec.materials[1].g, None);
    assert_eq!(spec.shaft[2].material, "Steel-2");
    assert_eq!(
        spec.shaft[0].shear_coefficient,
        ShearCoefficientSpec::Formula(ShearFormula::Hutchinson)
    );
    assert_eq!((spec.shaft[0].od, spec.shaft[0].id), (0.06, 0.01));
    assert!(!spec.shaft[1].rotary_inertia && spec.shaft[1].shear);
    assert!(!spec.shaft[2].shear && !spec.shaft[2].gyroscopic);
    assert_eq!(spec.disks[0].name.as_deref(), Some("impeller"));
    let [b0, b1, seal] = &spec.bearings[..] else {
        panic!("{:?}", spec.bearings)
    };
    assert_eq!(b0.speeds_rad_s.as_deref(), Some(&[0.0, 100.0, 300.0][..]));
    assert_eq!(b0.interpolation, Interpolation::Linear);
    assert!(b0.extrapolate);
    // ROSS's defaults: cyy = cxx, cross terms 0.
    assert_eq!(b0.cyy, Coefficient::Table(vec![500.0, 400.0, 300.0]));
    assert_eq!(b0.cyx, Coefficient::Constant(0.0));
    // Two speeds without `interpolation`: linear, as ROSS before 3.0.
    assert_eq!(b1.interpolation, Interpolation::Linear);
    assert_eq!(b1.kyy, Coefficient::Table(vec![5.0e7, 6.0e7]));
    // One value and no speeds: constants; a seal's name says so.
    assert_eq!(seal.name.as_deref(), Some("seal eye"));
    assert_eq!(seal.kyy, Coefficient::Constant(1.0e5));
    assert_eq!(seal.kyx, Coefficient::Constant(-2.0e4));
    assert_eq!(seal.speeds_rad_s, None);
}

#[test]
fn ross_speed_tables_interpolate_and_extrapolate_as_ross() {
    let rotor = load_ross_file("tabulated.toml", TABULATED).unwrap();
    // Linear between 100 and 300 rad/s at 200: the midpoint; beyond 300 the last piece
    // continues (ROSS's interpolants extrapolate).
    let b = rotor.bearing_at(0, 200.0).unwrap().unwrap();
    assert!((b.kxx - 3.0e7).abs() < 1e-6 && (b.kxy - 2.0e6).abs() < 1e-6);
    assert!((b.cyy - 350.0).abs() < 1e-9);
    let b = rotor.bearing_at(0, 400.0).unwrap().unwrap();
    assert!((b.kxx - 5.0e7).abs() < 1e-6, "{}", b.kxx);
    let b = rotor.bearing_at(1, 50.0).unwrap().unwrap();
    assert!((b.kyy - 5.25e7).abs() < 1e-6);
    let seal = rotor.bearing_at(2, 1234.0).unwrap().unwrap();
    assert_eq!((seal.kxy, seal.kyx, seal.cyy), (2.0e4, -2.0e4, 50.0));
    // The layer adds to the core element: node pair 0–1 has two elements.
    assert_eq!(rotor.elements().len(), 3);
    assert_eq!(rotor.node_positions(), &[0.0, 0.3, 0.7]);
}

/// ROSS's Hutchinson coefficient, typed from ross/shaft_element.py: κ = 6 r12 (1+ν) /
/// (r12 (7 + 12ν + 4ν²) + 4 r² (5 + 6ν + 2ν²)), r = id/od, r12 = (1 + r²)².
fn ross_hutchinson(nu: f64, r: f64) -> f64 {
    let r2 = r * r;
    let r12 = (1.0 + r2).powi(2);
    6.0 * r12 * (1.0 + nu)
        / (r12 * (7.0 + 12.0 * nu + 4.0 * nu * nu) + 4.0 * r2 * (5.0 + 6.0 * nu + 2.0 * nu * nu))
}

/// The imported Hutchinson element has ROSS's κ (ν = E/(2G) − 1).
#[test]
fn hutchinson_element_has_ross_shear_coefficient() {
    let rotor = load_ross_file("tabulated.toml", TABULATED).unwrap();
    let e = &rotor.elements()[0];
    let kappa = ross_hutchinson(211e9 / (2.0 * 81.2e9) - 1.0, 0.01 / 0.06);
    assert!(
        (e.kappa() - kappa).abs() < 1e-15,
        "{} vs {kappa}",
        e.kappa()
    );
    // The sleeve's G from E and ν.
    let sleeve = &rotor.elements()[1];
    assert!((sleeve.g - 70e9 / (2.0 * 1.33)).abs() < 1e-3);
}

const BASE: &str = r#"ross_version = "3.1.0"

[parameters]
alpha = 0.0

["ShaftElement_0"]
L = 0.5
idl = 0.0
odl = 0.02
n = 0

["ShaftElement_0".material]
name = "Steel"
rho = 7810.0
E = 211000000000.0
G_s = 81200000000.0

["BearingElement_b"]
n = 0
kxx = [1.0e7]
cxx = [0.0]
"#;

/// The error of `BASE` with `from` replaced by `to` (or `to` appended when `from` is empty).
fn error(from: &str, to: &str) -> String {
    let text = if from.is_empty() {
        format!("{BASE}{to}")
    } else {
        assert!(BASE.contains(from), "{from}");
        BASE.replacen(from, to, 1)
    };
    match load_ross_file("r.toml", &text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => {
            // Reading the spec alone reports the same unless the error is found building.
            e.to_string()
        }
    }
}

#[test]
fn base_file_is_accepted() {
    let rotor = load_ross_file("r.toml", BASE).unwrap();
    assert_eq!(rotor.node_count(), 2);
}

#[test]
fn point_mass_is_refused() {
    let e = error("", "\n[\"PointMass_pm\"]\nn = 1\nm = 2.0\n");
    assert_eq!(
        e,
        "r.toml:23:1: PointMass_pm: not supported: point masses (ROSS's supports linked through `n_link`): a station rotor has no DOFs off the shaft line"
    );
}

#[test]
fn magnetic_bearing_is_refused() {
    let e = error(
        "",
        "\n[\"MagneticBearingElement_amb\"]\nn = 0\ng0 = 0.001\n",
    );
    assert!(
        e.starts_with("r.toml:23:1: MagneticBearingElement_amb: not supported: magnetic bearings"),
        "{e}"
    );
}

#[test]
fn unknown_section_kind_is_refused() {
    let e = error("", "\n[\"Shaftelement_x\"]\nn = 0\n");
    assert_eq!(
        e,
        "r.toml:23:1: Shaftelement_x: not supported: unknown element kind `Shaftelement`: rotorgen reads ShaftElement, DiskElement, BearingElement, SealElement sections"
    );
    let e = error(
        "ross_version = \"3.1.0\"\n",
        "ross_version = \"3.1.0\"\nrpm = 3\n",
    );
    assert!(e.starts_with("r.toml:2:1: rpm: unknown key `rpm`"), "{e}");
}

#[test]
fn missing_keys_are_located() {
    let e = error("L = 0.5\n", "");
    assert_eq!(
        e,
        "r.toml:6:1: ShaftElement_0: missing required key `ShaftElement_0.L`"
    );
    let e = error("kxx = [1.0e7]\n", "");
    assert_eq!(
        e,
        "r.toml:18:1: BearingElement_b: missing required key `BearingElement_b.kxx`"
    );
    let e = error("rho = 7810.0\n", "");
    assert!(
        e.starts_with("r.toml:12:1: ShaftElement_0.material: missing required key"),
        "{e}"
    );
    let e = error("G_s = 81200000000.0\n", "");
    assert!(e.contains("exactly two of `E`, `G_s` and `Poisson`"), "{e}");
    let e = error("ross_version = \"3.1.0\"\n", "");
    assert!(
        e.starts_with("r.toml:1:1: missing required key `ross_version`"),
        "{e}"
    );
}

#[test]
fn unsupported_shaft_features_are_refused() {
    let cases = [
        (
            "odl = 0.02\n",
            "odl = 0.02\nodr = 0.03\n",
            "r.toml:10:7: ShaftElement_0: not supported: a tapered element (`odr` = 0.03, left 0.02)",
        ),
        (
            "n = 0\n",
            "n = 0\nalpha = 0.5\n",
            "r.toml:11:9: ShaftElement_0: not supported: mass-proportional (Rayleigh) shaft damping (`alpha` = 0.5",
        ),
        (
            "n = 0\n",
            "n = 0\naxial_force = 1000\n",
            "r.toml:11:15: ShaftElement_0: not supported: an axial force",
        ),
        (
            "n = 0\n",
            "n = 0\nshear_method_calc = \"timoshenko\"\n",
            "r.toml:11:21: ShaftElement_0.shear_method_calc: unknown shear_method_calc `timoshenko`",
        ),
        (
            "n = 0\n",
            "n = 0\nlength = 0.5\n",
            "r.toml:11:1: ShaftElement_0.length: unknown key `length`",
        ),
        (
            "alpha = 0.0\n",
            "alpha = 1e-3\n",
            "r.toml:4:9: parameters: not supported: mass-proportional (Rayleigh) rotor damping",
        ),
    ];
    for (from, to, want) in cases {
        let e = error(from, to);
        assert!(e.starts_with(want), "{to}: {e}");
    }
}

#[test]
fn unsupported_bearing_features_are_refused() {
    let cases = [
        (
            "n = 0\nkxx",
            "n = 0\nn_link = 3\nkxx",
            "r.toml:20:10: BearingElement_b: not supported: a bearing linked to another node (`n_link`)",
        ),
        (
            "cxx = [0.0]\n",
            "cxx = [0.0]\nmxx = [0.0, 2.5]\n",
            "r.toml:22:7: BearingElement_b: not supported: bearing mass coefficients (`mxx` = 2.5",
        ),
        (
            "cxx = [0.0]\n",
            "cxx = [0.0]\nkzz = [1e6]\n",
            "r.toml:22:7: BearingElement_b: not supported: axial bearing coefficients",
        ),
        (
            "cxx = [0.0]\n",
            "cxx = [0.0]\nkxy = [0.0, 1.0, 2.0]\nfrequency = [0.0, 1.0, 2.0]\ninterpolation = \"cubic\"\n",
            "r.toml:24:18: BearingElement_b: not supported: interpolation `cubic`",
        ),
        (
            "cxx = [0.0]\n",
            "cxx = [0.0]\nkxy = [0.0, 1.0, 2.0]\nfrequency = [0.0, 1.0, 2.0]\n",
            "r.toml:18:1: BearingElement_b: not supported: coefficient tables of 3 speeds without `interpolation`",
        ),
        (
            "cxx = [0.0]\n",
            "cxx = [0.0]\nfrequency = [0.0, 1.0]\nspeed = [0.0, 1.0]\n",
            "r.toml:22:13: BearingElement_b: give `speed` or `frequency`, not both",
        ),
    ];
    for (from, to, want) in cases {
        let e = error(from, to);
        assert!(e.starts_with(want), "{to}: {e}");
    }
}

/// Errors found when the rotor is built point at the ROSS value.
#[test]
fn build_errors_name_the_ross_key() {
    let e = error("L = 0.5\n", "L = -0.5\n");
    assert_eq!(
        e,
        "r.toml:7:5: ShaftElement_0.L: the length must be positive, got -0.5"
    );
    let e = error("n = 0\nkxx", "n = 4\nkxx");
    assert_eq!(
        e,
        "r.toml:19:5: BearingElement_b.n: node 4 is out of range: the shaft line has nodes 0 to 1"
    );
    // A list of one value with three speeds: ROSS refuses it too (it broadcasts numbers only).
    let e = error(
        "cxx = [0.0]\n",
        "cxx = 0.0\nkxy = [0.0, 1.0, 2.0]\nfrequency = [0.0, 1.0, 2.0]\ninterpolation = \"pchip\"\n",
    );
    assert_eq!(
        e,
        "r.toml:20:7: BearingElement_b.kxx: `kxx` has 1 values for 3 speeds"
    );
}

mod fuzz {
    use proptest::prelude::*;

    use super::{BASE, TABULATED, load_ross_file, load_station_file, station_toml};

    const EXAMPLE: &str = include_str!("data/ross_rotor_example.toml");
    const TOKENS: [&str; 16] = [
        "\"",
        "[",
        "]",
        "=",
        ",",
        "\n",
        "-",
        "0",
        "1e400",
        "nan",
        "true",
        "_",
        ".",
        "[\"",
        "\"]",
        "n_link = 1\n",
    ];

    /// Replaces the characters `start..start + len` (fractions of the text) with a token.
    fn mutate(text: &str, start: f64, len: usize, token: usize) -> String {
        let chars: Vec<char> = text.chars().collect();
        let at = ((chars.len() as f64) * start) as usize;
        let end = (at + len).min(chars.len());
        let mut out: String = chars[..at].iter().collect();
        out.push_str(TOKENS[token % TOKENS.len()]);
        out.extend(&chars[end..]);
        out
    }

    /// Loads or fails with located one-line errors; a rotor that loads is written as a
    /// station file that reads back to the same rotor.
    fn check(text: &str) {
        match load_ross_file("fuzz.toml", text) {
            Ok(rotor) => {
                let written = station_toml(rotor.spec(), "").unwrap();
                let again = load_station_file("again.toml", &written)
                    .unwrap_or_else(|e| panic!("{e}\n{written}"));
                assert_eq!(again.spec(), rotor.spec());
                let spin = rotorgen::DynMatrices::speed_limits(&rotor).map_or(100.0, |(lo, _)| lo);
                let _ = rotorgen::analysis::modal_analysis(&rotor, spin);
            }
            Err(errors) => {
                let lines = text.split('\n').count();
                for e in &errors.0 {
                    let msg = e.to_string();
                    assert!(msg.starts_with("fuzz.toml"), "{msg}");
                    assert!(!msg.contains('\n'), "{msg}");
                    assert!(e.line <= lines, "{msg}");
                }
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 150, failure_persistence: None, ..ProptestConfig::default() })]

        #[test]
        fn mutated_ross_files_never_panic(
            file in 0..3usize,
            edits in proptest::collection::vec((0.0..1.0f64, 0..12usize, 0..64usize), 1..4),
        ) {
            let text = [EXAMPLE, BASE, TABULATED][file];
            let text = edits
                .iter()
                .fold(text.to_string(), |t, (s, l, k)| mutate(&t, *s, *l, *k));
            check(&text);
        }

        #[test]
        fn random_ross_key_values_never_panic(
            header in prop_oneof![
                Just("[\"ShaftElement_0\"]\n"),
                Just("[\"ShaftElement_0\".material]\n"),
                Just("[\"BearingElement_b\"]\n"),
                Just("[parameters]\n"),
            ],
            key in "[a-zA-Z_]{1,8}",
            value in prop_oneof![Just("1.0".to_string()), Just("-1".to_string()), Just("[1, 2]".to_string()), Just("\"x\"".to_string()), "[ -~]{0,20}"],
        ) {
            prop_assert!(BASE.contains(header));
            check(&BASE.replacen(header, &format!("{header}{key} = {value}\n"), 1));
        }
    }
}

/// ROSS's mass matrix of a uniform `ShaftElement` (ross/shaft_element.py `M()` with the taper
/// coefficients a1 … δ = 0), typed from its source: lateral rows x0 y0 α0 β0 x1 y1 α1 β1.
fn ross_uniform_mass(rho: f64, a: f64, ie: f64, l: f64, phi: f64, rotary: bool) -> [[f64; 8]; 8] {
    let p = phi;
    let m1 = 468.0 + 882.0 * p + 420.0 * p * p;
    let m2 = (66.0 + 115.5 * p + 52.5 * p * p) * l;
    let m3 = 162.0 + 378.0 * p + 210.0 * p * p;
    let m4 = (39.0 + 94.5 * p + 52.5 * p * p) * l;
    let m5 = (12.0 + 21.0 * p + 10.5 * p * p) * l * l;
    let (m6, m7, m8, m9, m10) = (m4, (9.0 + 21.0 * p + 10.5 * p * p) * l * l, m1, m2, m5);
    let t = rho * a * l / (1260.0 * (1.0 + p).powi(2));
    let mut m = [
        [m1, 0.0, 0.0, m2, m3, 0.0, 0.0, -m4],
        [0.0, m1, -m2, 0.0, 0.0, m3, m4, 0.0],
        [0.0, -m2, m5, 0.0, 0.0, -m6, -m7, 0.0],
        [m2, 0.0, 0.0, m5, m6, 0.0, 0.0, -m7],
        [m3, 0.0, 0.0, m6, m8, 0.0, 0.0, -m9],
        [0.0, m3, -m6, 0.0, 0.0, m8, m9, 0.0],
        [0.0, m4, -m7, 0.0, 0.0, m9, m10, 0.0],
        [-m4, 0.0, 0.0, -m7, -m9, 0.0, 0.0, m10],
    ]
    .map(|row| row.map(|x| x * t));
    if rotary {
        let m11 = 252.0;
        let m12 = (21.0 - 105.0 * p) * l;
        let m13 = m12;
        let m14 = (28.0 + 35.0 * p + 70.0 * p * p) * l * l;
        let m15 = (7.0 + 35.0 * p - 35.0 * p * p) * l * l;
        let m16 = m14;
        let r = [
            [m11, 0.0, 0.0, m12, -m11, 0.0, 0.0, m13],
            [0.0, m11, -m12, 0.0, 0.0, -m11, -m13, 0.0],
            [0.0, -m12, m14, 0.0, 0.0, m12, -m15, 0.0],
            [m12, 0.0, 0.0, m14, -m12, 0.0, 0.0, -m15],
            [-m11, 0.0, 0.0, -m12, m11, 0.0, 0.0, -m13],
            [0.0, -m11, m12, 0.0, 0.0, m11, m13, 0.0],
            [0.0, -m13, -m15, 0.0, 0.0, m13, m16, 0.0],
            [m13, 0.0, 0.0, -m15, -m13, 0.0, 0.0, m16],
        ];
        let s = rho * ie / (210.0 * l * (1.0 + p).powi(2));
        for i in 0..8 {
            for j in 0..8 {
                m[i][j] += r[i][j] * s;
            }
        }
    }
    m
}

/// The switches `shear_effects` and `rotary_inertia` mean what they mean in ROSS: the imported
/// element's M equals ROSS's, typed from its source, for each combination (κ Hutchinson).
#[test]
fn element_switches_match_ross_mass_matrix() {
    for (shear, rotary) in [(true, true), (true, false), (false, true), (false, false)] {
        let text = BASE
            .replace("odl = 0.02\n", "odl = 0.06\nidl = 0.01\n")
            .replace("idl = 0.0\n", "")
            .replace(
                "n = 0\n\n[\"ShaftElement_0\".material]",
                &format!(
                    "n = 0\nshear_effects = {shear}\nrotary_inertia = {rotary}\nshear_method_calc = \"hutchinson\"\n\n[\"ShaftElement_0\".material]"
                ),
            );
        let rotor = load_ross_file("r.toml", &text).unwrap();
        let e = &rotor.elements()[0];
        assert_eq!(
            (e.od, e.id, e.shear, e.rotary_inertia),
            (0.06, 0.01, shear, rotary)
        );
        // ROSS: A, Ie, κ (Hutchinson) and φ = 12 E Ie / (G κ A L²), typed from its source.
        let (od, id, l, e_mod, g) = (0.06f64, 0.01f64, 0.5, 211e9, 81.2e9);
        let area = std::f64::consts::PI * (od * od - id * id) / 4.0;
        let ie = std::f64::consts::PI * (od.powi(4) - id.powi(4)) / 64.0;
        let phi = if shear {
            12.0 * e_mod * ie
                / (g * ross_hutchinson(e_mod / (2.0 * g) - 1.0, id / od) * area * l * l)
        } else {
            0.0
        };
        let want = ross_uniform_mass(7810.0, area, ie, l, phi, rotary);
        let m = rotor.shaft_matrices().mass;
        let scale = m.amax();
        for i in 0..8 {
            for j in 0..8 {
                assert!(
                    (m[(i, j)] - want[i][j]).abs() <= 1e-14 * scale,
                    "shear {shear}, rotary {rotary}: M[{i}][{j}] = {} vs ROSS {}",
                    m[(i, j)],
                    want[i][j]
                );
            }
        }
    }
}
