//! `rotorgen static`: the bearings carry the weight (the 8-DOF model: 40 kg; a station rotor
//! with seals: the bearings and seals together), the shaft sections are reported for a
//! station rotor, and bad input is one line. The closed-form beam check is in
//! `rotorgen::analysis::static_load`'s tests.

mod common;
use common::{fails, ok};

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

fn sum_fy(out: &serde_json::Value) -> f64 {
    out["reactions"]
        .as_array()
        .expect("reactions")
        .iter()
        .map(|r| r["fy"].as_f64().expect("fy"))
        .sum()
}

#[test]
fn the_bearings_of_the_eight_dof_rotor_carry_its_weight() {
    let out = json(&ok(&["--json", "static", "eight-dof"]));
    let w = 40.0 * 9.80665;
    assert!((out["weight"].as_f64().unwrap() - w).abs() <= 1e-9 * w);
    assert!((sum_fy(&out) - w).abs() <= 1e-6 * w, "{}", sum_fy(&out));
    assert_eq!(out["gravity"], 9.80665);
    // half the gravity, half the deflection
    let half = json(&ok(&[
        "--json",
        "static",
        "eight-dof",
        "--gravity",
        "4.903325",
    ]));
    let (a, b) = (
        out["deflection"][1]["y"].as_f64().unwrap(),
        half["deflection"][1]["y"].as_f64().unwrap(),
    );
    assert!(a < 0.0 && (a - 2.0 * b).abs() <= 1e-12 * a.abs(), "{a} {b}");
}

#[test]
fn a_station_rotor_reports_shear_and_moment_along_the_shaft() {
    let out = json(&ok(&[
        "--json",
        "static",
        "../examples/rotors/compressor.toml",
        "--speed-rpm",
        "8000",
    ]));
    let w = out["weight"].as_f64().unwrap();
    assert!(
        (sum_fy(&out) - w).abs() <= 1e-6 * w,
        "{} vs {w}",
        sum_fy(&out)
    );
    assert!(out["sections"].as_array().expect("sections").len() > 10);
    let dir = std::env::temp_dir().join(format!("rotorgen-static-{}", std::process::id()));
    let path = dir.join("static.svg");
    let text = ok(&[
        "static",
        "../examples/rotors/compressor.toml",
        "--speed-rpm",
        "8000",
        "--plot",
        path.to_str().expect("utf-8"),
    ]);
    assert!(text.contains("bending moment"), "{text:.300}");
    let svg = std::fs::read_to_string(&path).expect("the plot is written");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(svg.contains("bending moment (N m)") && svg.contains("y deflection"));
}

#[test]
fn bad_gravity_is_a_one_line_error() {
    let e = fails(&["static", "eight-dof", "--gravity", "nan"]);
    assert!(e.contains("--gravity"), "{e}");
}
