//! Station files: bad input gives one-line `file:line:col` errors with suggestions (never a
//! panic), bearing tables interpolate and guard their ranges, and model files are told apart.

use rotorgen::DynMatrices;
use rotorgen::analysis::{AnalysisError, modal_analysis, rpm_to_rad_s, unbalance_response};
use rotorgen::rotor::{FileKind, file_kind, load_station_file};
use rotorgen::{ModelError, file_model::load_model};

const BASE: &str = r#"name = "Test"
[[materials]]
name = "steel"
rho = 7833.4
e = 2.0684e11
g = 8.2737e10

[[shaft]]
n = 0
length = 0.2
od = 0.1
id = 0.02
material = "steel"

[[shaft]]
n = 1
length = 0.3
od = 0.1
material = "steel"

[[shaft]]
n = 1
length = 0.3
od = 0.14
id = 0.1
material = "steel"

[[disks]]
n = 1
m = 6.91
it = 0.025
ip = 0.047

[[bearings]]
n = 0
name = "drive end"
kxx = 1.0e8
kyy = 1.0e8
speeds_rpm = [4000, 5000, 6000]
kxy = [1.0e6, 1.2e6, 1.4e6]
cxx = 2.0e5

[[bearings]]
n = 2
kxx = 1.0e8
kyy = 1.0e8

[[unbalance]]
n = 1
magnitude = 0.001
phase_deg = 30.0
"#;

/// The 1-based line and column of byte `at`.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let line = text[..at].matches('\n').count() + 1;
    let col = text[..at].rfind('\n').map_or(at, |nl| at - nl - 1) + 1;
    (line, col)
}

/// The 1-based line and column of the first `needle` in `text` after `after`.
fn position(text: &str, after: &str, needle: &str) -> (usize, usize) {
    let start = text.find(after).expect("anchor");
    line_col(text, start + text[start..].find(needle).expect("needle"))
}

/// The errors of `text`, each checked to be one line starting with the file name.
fn errors(text: &str) -> Vec<String> {
    let errs = load_station_file("s.toml", text).expect_err("the file is invalid");
    let lines: Vec<String> = errs.0.iter().map(|e| e.to_string()).collect();
    for l in &lines {
        assert!(l.starts_with("s.toml"), "{l}");
        assert!(!l.contains('\n'), "{l}");
    }
    lines
}

/// Replaces `old` (once, after `after`) by `new` and expects the first error at `point` (a
/// part of `new`) with `key` and a message containing `msg`.
fn expect_at(after: &str, old: &str, new: &str, point: &str, key: &str, msg: &str) {
    let start = BASE.find(after).expect("anchor");
    let at = start + BASE[start..].find(old).expect("old");
    let text = format!("{}{}{}", &BASE[..at], new, &BASE[at + old.len()..]);
    let (line, col) = line_col(&text, at + new.find(point).expect("point"));
    let errs = errors(&text);
    let want = format!("s.toml:{line}:{col}: {key}: ");
    let Some(e) = errs.iter().find(|e| e.starts_with(&want)) else {
        panic!("no error starts with {want}: {errs:?}");
    };
    assert!(e.contains(msg), "{e} lacks `{msg}`");
}

/// [`expect_at`] pointing at the value of `new` (`key = value`).
fn expect(after: &str, old: &str, new: &str, key: &str, msg: &str) {
    let value = new.split_once("= ").map_or(new, |(_, v)| v);
    expect_at(after, old, new, value, key, msg);
}

#[test]
fn the_base_file_loads() {
    let rotor = load_station_file("s.toml", BASE).unwrap();
    assert_eq!(rotor.node_count(), 3);
    assert_eq!(rotor.node_positions(), &[0.0, 0.2, 0.5]);
    assert_eq!(rotor.elements().len(), 3);
    let lo = rpm_to_rad_s(4000.0);
    let hi = rpm_to_rad_s(6000.0);
    assert_eq!(rotor.speed_limits(), Some((lo, hi)));
    assert!(rotor.speed_dependent());
    assert_eq!(file_kind(BASE), FileKind::Station);
    // Every analysis runs on it.
    let modal = modal_analysis(&rotor, rpm_to_rad_s(5000.0)).unwrap();
    assert!(!modal.modes.is_empty());
    let speeds = [rpm_to_rad_s(4500.0), rpm_to_rad_s(5500.0)];
    let resp = unbalance_response(&rotor, &rotor.unbalance(), &speeds).unwrap();
    assert_eq!(resp.speeds_rad_s.len(), 2);
}

#[test]
fn bearing_tables_interpolate_at_the_node() {
    let rotor = load_station_file("s.toml", BASE).unwrap();
    let at = |rpm: f64| rotor.bearing_at(0, rpm_to_rad_s(rpm)).unwrap().unwrap();
    assert_eq!(at(5000.0).kxy, 1.2e6);
    // Equally spaced, monotone data: PCHIP's slopes are the harmonic means 2e2 N/m/rpm
    // everywhere, so it is linear here too.
    assert!((at(4500.0).kxy - 1.1e6).abs() < 1e-6);
    assert_eq!(at(4500.0).cxx, 2.0e5);
    let m = rotor.matrices_at(rpm_to_rad_s(4500.0)).unwrap();
    let k = rotor.shaft_matrices().stiffness;
    assert!((m.stiffness[(0, 1)] - k[(0, 1)] - 1.1e6).abs() < 1e-6);
    assert_eq!(m.damping[(0, 0)], 2.0e5);
    assert!((m.stiffness[(8, 8)] - k[(8, 8)] - 1.0e8).abs() < 1e-6);
    assert!((m.stiffness[(9, 9)] - k[(9, 9)] - 1.0e8).abs() < 1e-6);
    assert_eq!(m.damping[(8, 8)], 0.0);
}

#[test]
fn a_speed_outside_a_table_names_it_unless_it_extrapolates() {
    let rotor = load_station_file("s.toml", BASE).unwrap();
    let err = rotor.matrices_at(rpm_to_rad_s(7000.0)).unwrap_err();
    match &err {
        ModelError::SpeedOutsideNamedTable {
            table, min, max, ..
        } => {
            assert_eq!(table, "drive end");
            assert!((min - rpm_to_rad_s(4000.0)).abs() < 1e-9);
            assert!((max - rpm_to_rad_s(6000.0)).abs() < 1e-9);
        }
        e => panic!("{e}"),
    }
    assert!(err.to_string().contains("`drive end`"), "{err}");
    // Through the analyses too, in rpm and rad/s.
    let err = modal_analysis(&rotor, rpm_to_rad_s(3000.0)).unwrap_err();
    assert!(
        matches!(
            &err,
            AnalysisError::Model(ModelError::SpeedOutsideNamedTable { table, .. }) if table == "drive end"
        ),
        "{err}"
    );
    assert_eq!(
        err.to_string(),
        "speed 3000 rpm (314.159 rad/s) is outside the coefficient table of `drive end`: \
         4000 to 6000 rpm (418.879 to 628.319 rad/s)"
    );
    let text = BASE.replace(
        "cxx = 2.0e5\n",
        "cxx = 2.0e5\nextrapolate = true\ninterpolation = \"linear\"\n",
    );
    let rotor = load_station_file("s.toml", &text).unwrap();
    assert_eq!(rotor.speed_limits(), None);
    let b = rotor.bearing_at(0, rpm_to_rad_s(7000.0)).unwrap().unwrap();
    assert!((b.kxy - 1.6e6).abs() < 1e-6);
}

#[test]
fn unknown_keys_get_suggestions() {
    expect_at(
        "[[shaft]]",
        "od = 0.1",
        "odd = 0.1",
        "odd",
        "shaft[0].odd",
        "did you mean `od`?",
    );
    let errs = errors(&BASE.replace("name = \"Test\"", "nmae = \"Test\""));
    assert!(
        errs[0].starts_with("s.toml:1:1: nmae: unknown key `nmae`; did you mean `name`?"),
        "{}",
        errs[0]
    );
    let errs = errors(&BASE.replace(
        "kxx = 1.0e8\nkyy = 1.0e8\nspeeds",
        "kxz = 1.0e8\nkyy = 1.0e8\nspeeds",
    ));
    assert!(
        errs[0].contains("bearings[0].kxz: unknown key `kxz`; did you mean `kxx`?"),
        "{}",
        errs[0]
    );
}

#[test]
fn unknown_material() {
    expect(
        "n = 1\nlength = 0.3\nod = 0.14",
        "material = \"steel\"",
        "material = \"steal\"",
        "shaft[2].material",
        "unknown material `steal`; did you mean `steel`?",
    );
}

#[test]
fn a_gap_in_the_shaft_line() {
    expect(
        "[[shaft]]\nn = 1\nlength = 0.3\nod = 0.14",
        "n = 1",
        "n = 3",
        "shaft[2].n",
        "gap in the shaft line: no element runs from node 2 to node 3",
    );
}

#[test]
fn a_gap_before_the_first_element() {
    let text = BASE.replace("n = 0\nlength = 0.2", "n = 3\nlength = 0.2");
    let e = &errors(&text)[0];
    assert!(
        e.contains("gap in the shaft line: no element runs from node 0 to node 1"),
        "{e}"
    );
}

#[test]
fn layers_must_agree_on_their_length() {
    let text = BASE.replace("length = 0.3\nod = 0.14", "length = 0.35\nod = 0.14");
    let (line, col) = position(&text, "length = 0.35", "0.35");
    let e = &errors(&text)[0];
    assert_eq!(
        e,
        &format!(
            "s.toml:{line}:{col}: shaft[2].length: the layers of element 1 must have the same length: 0.35 m here, 0.3 m in the first"
        )
    );
}

#[test]
fn node_out_of_range() {
    expect(
        "[[disks]]",
        "n = 1",
        "n = 3",
        "disks[0].n",
        "node 3 is out of range: the shaft line has nodes 0 to 2",
    );
    expect(
        "[[bearings]]\nn = 2",
        "n = 2",
        "n = 9",
        "bearings[1].n",
        "node 9 is out of range",
    );
    expect(
        "[[unbalance]]",
        "n = 1",
        "n = 5",
        "unbalance[0].n",
        "node 5 is out of range",
    );
    expect(
        "[[disks]]",
        "n = 1",
        "n = -1",
        "disks[0].n",
        "a node index is an integer from 0",
    );
    expect(
        "[[disks]]",
        "n = 1",
        "n = 1.5",
        "disks[0].n",
        "expected an integer node index, found a float",
    );
}

#[test]
fn bad_sections() {
    expect(
        "[[shaft]]",
        "id = 0.02",
        "id = 0.1",
        "shaft[0].id",
        "the inner diameter 0.1 m must be smaller than the outer diameter 0.1 m",
    );
    expect(
        "[[shaft]]",
        "id = 0.02",
        "id = 0.2",
        "shaft[0].id",
        "must be smaller",
    );
    expect(
        "[[shaft]]",
        "length = 0.2",
        "length = 0.0",
        "shaft[0].length",
        "the length must be positive, got 0",
    );
    expect(
        "[[shaft]]",
        "length = 0.2",
        "length = -0.2",
        "shaft[0].length",
        "the length must be positive, got -0.2",
    );
    expect(
        "[[shaft]]",
        "od = 0.1",
        "od = 0",
        "shaft[0].od",
        "the outer diameter must be positive, got 0",
    );
    expect(
        "[[shaft]]",
        "id = 0.02",
        "id = -0.02",
        "shaft[0].id",
        "the inner diameter must not be negative",
    );
    expect(
        "[[disks]]",
        "m = 6.91",
        "m = -1.0",
        "disks[0].m",
        "the mass must not be negative",
    );
    expect(
        "[[materials]]",
        "e = 2.0684e11",
        "e = -1.0",
        "materials[0].e",
        "Young's modulus must not be negative",
    );
}

#[test]
fn bad_speed_tables() {
    expect(
        "[[bearings]]",
        "speeds_rpm = [4000, 5000, 6000]",
        "speeds_rpm = [4000, 6000, 5000]",
        "bearings[0].speeds_rpm",
        "the speeds must be strictly increasing: 5000 follows 6000",
    );
    expect(
        "[[bearings]]",
        "kxy = [1.0e6, 1.2e6, 1.4e6]",
        "kxy = [1.0e6, 1.2e6]",
        "bearings[0].kxy",
        "`kxy` has 2 values for 3 speeds",
    );
    expect(
        "[[bearings]]",
        "speeds_rpm = [4000, 5000, 6000]",
        "speeds_rpm = [4000]",
        "bearings[0].speeds_rpm",
        "a coefficient table needs at least two speeds, got 1",
    );
    let text = BASE.replace("speeds_rpm = [4000, 5000, 6000]\n", "");
    let e = &errors(&text)[0];
    assert!(e.contains("bearings[0].kxy: `kxy` is a list, but the bearing has no `speeds_rpm` or `speeds_rad_s`"), "{e}");
    let text = BASE.replace(
        "speeds_rpm = [4000, 5000, 6000]\n",
        "speeds_rpm = [4000, 5000, 6000]\nspeeds_rad_s = [1, 2, 3]\n",
    );
    assert!(errors(&text)[0].contains("give `speeds_rpm` or `speeds_rad_s`, not both"));
    expect(
        "[[bearings]]",
        "cxx = 2.0e5",
        "interpolation = \"cubic\"",
        "bearings[0].interpolation",
        "unknown value `cubic`; expected one of: pchip, linear",
    );
    expect(
        "[[bearings]]",
        "cxx = 2.0e5",
        "interpolation = \"pchp\"",
        "bearings[0].interpolation",
        "did you mean `pchip`?",
    );
}

#[test]
fn bearing_tables_without_a_common_speed() {
    let text = BASE.replace(
        "n = 2\nkxx = 1.0e8",
        "n = 2\nspeeds_rpm = [7000, 8000]\nkxx = [1.0e8, 1.1e8]",
    );
    let e = &errors(&text)[0];
    assert!(
        e.starts_with("s.toml: the bearing tables have no speed in common"),
        "{e}"
    );
}

#[test]
fn nan_and_inf() {
    expect(
        "[[shaft]]",
        "od = 0.1",
        "od = nan",
        "shaft[0].od",
        "the value `nan` is not a finite number",
    );
    expect(
        "[[disks]]",
        "it = 0.025",
        "it = inf",
        "disks[0].it",
        "the value `inf` is not a finite number",
    );
    expect_at(
        "[[bearings]]",
        "kxy = [1.0e6, 1.2e6, 1.4e6]",
        "kxy = [1.0e6, -inf, 1.4e6]",
        "-inf",
        "bearings[0].kxy[1]",
        "not a finite number",
    );
    expect_at(
        "[[bearings]]",
        "speeds_rpm = [4000, 5000, 6000]",
        "speeds_rpm = [4000, nan, 6000]",
        "nan",
        "bearings[0].speeds_rpm[1]",
        "not a finite number",
    );
}

#[test]
fn several_errors_are_reported_together() {
    let text = BASE
        .replace("od = 0.1\nid = 0.02", "odd = 0.1\nid = 0.02")
        .replace("m = 6.91", "m = \"heavy\"");
    let errs = errors(&text);
    assert!(errs.len() >= 2, "{errs:?}");
    assert!(
        errs.iter()
            .any(|e| e.contains("disks[0].m: expected a number, found a string")),
        "{errs:?}"
    );
    // The keys after a bad value are not reported as unknown.
    assert!(!errs.iter().any(|e| e.contains("disks[0].it")), "{errs:?}");
}

#[test]
fn station_and_model_files_are_told_apart() {
    let mixed = format!("coordinates = [\"x\"]\n{BASE}");
    let e = &errors(&mixed)[0];
    assert!(e.starts_with("s.toml:1:15: coordinates: `coordinates` belongs to a model file, `[[shaft]]` to a station file"), "{e}");
    let model =
        "coordinates = [\"x\"]\nkinetic = \"0.5 * m * dot(x).powi(2)\"\n[parameters]\nm = 1.0\n";
    assert_eq!(file_kind(model), FileKind::Model);
    let e = &errors(model)[0];
    assert!(
        e.contains("this is a model file (it has `coordinates`), not a station file"),
        "{e}"
    );
    let e = load_model("s.toml", BASE).unwrap_err().to_string();
    assert!(
        e.starts_with(
            "s.toml:8:1: shaft: `[[shaft]]` entries make a station file, `coordinates` a model file"
        ),
        "{e}"
    );
    let e = &errors("name = \"empty\"\n")[0];
    assert_eq!(e, "s.toml:1:1: missing required key `shaft`");
}

#[test]
fn the_spec_is_the_serde_form_of_the_file() {
    let spec = rotorgen::rotor::read_station_spec("s.toml", BASE).unwrap();
    assert_eq!(spec.shaft[2].od, 0.14);
    assert_eq!(
        spec.bearings[0].speeds_rpm,
        Some(vec![4000.0, 5000.0, 6000.0])
    );
    let json = serde_json::to_value(&spec).unwrap();
    // The serde form uses the file's keys.
    assert_eq!(
        json["bearings"][0]["kxy"],
        serde_json::json!([1.0e6, 1.2e6, 1.4e6])
    );
    assert_eq!(json["shaft"][0]["shear_coefficient"], "cowper");
    assert_eq!(json["bearings"][0]["interpolation"], "pchip");
    let back: rotorgen::rotor::RotorSpec = serde_json::from_value(json).unwrap();
    assert_eq!(back, spec);
    let rotor = load_station_file("s.toml", BASE).unwrap();
    assert_eq!(back.build().unwrap(), rotor);
}

#[test]
fn speed_ranges_are_read_and_checked() {
    assert_eq!(
        load_station_file("s.toml", BASE).unwrap().speed_range_rpm(),
        None
    );
    let with = BASE.replacen(
        "name = \"Test\"\n",
        "name = \"Test\"\nspeed_range_rpm = [0, 9000]\noperating_range_rpm = [4000, 6000]\n",
        1,
    );
    let rotor = load_station_file("s.toml", &with).unwrap();
    assert_eq!(rotor.speed_range_rpm(), Some((0.0, 9000.0)));
    assert_eq!(rotor.operating_range_rpm(), Some((4000.0, 6000.0)));
    let bad = BASE.replacen(
        "name = \"Test\"\n",
        "name = \"Test\"\noperating_range_rpm = [6000, 4000]\n",
        1,
    );
    let e = errors(&bad).join("\n");
    assert!(
        e.contains("s.toml:2:23: operating_range_rpm: ")
            && e.contains("the first speed must be below the second"),
        "{e}"
    );
    let shipped = rotorgen::rotor::load_station_path(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/rotors/eight_dof.toml"
    )))
    .unwrap();
    assert_eq!(shipped.speed_range_rpm(), Some((0.0, 30000.0)));
}
