//! ROSS rotor files on the command line: any command takes one as MODEL (read as a station
//! rotor), and `rotorgen import FILE --out station.toml` writes its station file.
//!
//! The file is `runtime/tests/data/ross_rotor_example.toml` (ROSS 3.1's `rotor_example()`
//! saved by `Rotor.save`), with ROSS's own eigenvalues beside it.

use std::path::PathBuf;

mod common;
use common::{fails, ok};

const ROSS: &str = "../runtime/tests/data/ross_rotor_example.toml";
const ROSS_EIGEN: &str = include_str!("../../runtime/tests/data/ross_rotor_example_eigen.json");

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-ross-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The eigenvalues (re, im) of a `modal --json`.
fn eigenvalues(j: &serde_json::Value) -> Vec<(f64, f64)> {
    j["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| (f(&m["eigenvalue"]["re"]), f(&m["eigenvalue"]["im"])))
        .collect()
}

#[test]
fn modal_on_a_ross_file_gives_ross_eigenvalues() {
    let fixture = json(ROSS_EIGEN);
    for speed in fixture["speeds"].as_array().unwrap() {
        let rpm = f(&speed["speed_rpm"]).to_string();
        let j = json(&ok(&["modal", ROSS, "--speed-rpm", &rpm, "--json"]));
        let ours = eigenvalues(&j);
        let ross = speed["eigenvalues"].as_array().unwrap();
        assert_eq!(ours.len(), ross.len(), "{rpm} rpm");
        for ((re, im), l) in ours.iter().zip(ross) {
            let (want_re, want_im) = (f(&l[0]), f(&l[1]));
            let scale = want_re.hypot(want_im);
            let err = (re - want_re).hypot(im - want_im) / scale;
            assert!(err < 1e-9, "{rpm} rpm: {re} + {im}i vs {want_im}i ({err})");
        }
    }
    let text = ok(&["modal", ROSS, "--speed-rpm", "3000"]);
    assert!(text.contains("28 modes"), "{text}");
}

#[test]
fn import_writes_a_station_file_with_the_same_modes() {
    let dir = tmp_dir("import");
    let out = dir.join("station.toml");
    let out_s = out.to_str().unwrap();
    let said = ok(&["import", ROSS, "--out", out_s]);
    assert_eq!(
        said,
        format!(
            "wrote {out_s}: station rotor `ross_rotor_example` from the ROSS file {ROSS} (nodes 7, shaft elements 6, materials 1, disks 2, bearings 2)\n"
        )
    );
    let written = std::fs::read_to_string(&out).unwrap();
    assert!(written.starts_with("# Station rotor imported by `rotorgen import`"));
    assert!(written.contains("[[shaft]]") && !written.contains("ross_version"));
    for rpm in ["0", "10000"] {
        let a = json(&ok(&["modal", ROSS, "--speed-rpm", rpm, "--json"]));
        let b = json(&ok(&["modal", out_s, "--speed-rpm", rpm, "--json"]));
        assert_eq!(eigenvalues(&a), eigenvalues(&b), "{rpm} rpm");
    }
    // Run again: the file is replaced, and --json reports what was written.
    let j = json(&ok(&["--json", "import", ROSS, "--out", out_s]));
    assert_eq!(j["written"], out_s);
    assert_eq!(j["shaft_elements"], 6);
    assert_eq!(j["bearings"], 2);
    assert_eq!(std::fs::read_to_string(&out).unwrap(), written);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn import_refuses_what_it_cannot_map() {
    let dir = tmp_dir("refuse");
    let out = dir.join("station.toml");
    let out_s = out.to_str().unwrap();
    // Not a ROSS file.
    let e = fails(&["import", "../examples/rotors/fan.toml", "--out", out_s]);
    assert!(
        e.contains("fan.toml: not a ROSS rotor file (it has no top-level `ross_version`)"),
        "{e}"
    );
    // A point mass: the file, line and section, for `import` and for any command.
    let text = std::fs::read_to_string(ROSS).unwrap();
    let bad = dir.join("point_mass.toml");
    std::fs::write(
        &bad,
        format!("{text}\n\n[\"PointMass_pm\"]\nn = 3\nm = 1.0\n"),
    )
    .unwrap();
    let bad_s = bad.to_str().unwrap();
    let line = text.lines().count() + 3;
    let want = format!("error: {bad_s}:{line}:1: PointMass_pm: not supported: point masses");
    let e = fails(&["import", bad_s, "--out", out_s]);
    assert!(e.starts_with(&want), "{e}");
    let e = fails(&["modal", bad_s]);
    assert!(e.starts_with(&want), "{e}");
    assert!(!out.exists(), "nothing is written on an error");
    let _ = std::fs::remove_dir_all(&dir);
}
