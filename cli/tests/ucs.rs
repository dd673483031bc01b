//! `rotorgen ucs`: the undamped critical speed map of the 8-DOF rotor against an independent
//! computation (scipy's QZ on the model's own bearing-free matrices, `scripts/ucs_fixture.py`),
//! its JSON contract, its plot, and one-line errors for bad input.

mod common;
use common::{fails, ok};

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

#[test]
fn the_eight_dof_map_matches_the_independent_fixture() {
    let fixture = json(include_str!("fixtures/ucs_eight_dof.json"));
    let out = json(&ok(&[
        "--json",
        "ucs",
        "eight-dof",
        "--stiffness",
        "1e5:1e10:11",
    ]));
    assert_eq!(out["model"], "eight-dof");
    let (ks, want_k) = (
        numbers(&out["stiffness_n_per_m"]),
        numbers(&fixture["stiffness_n_per_m"]),
    );
    assert_eq!(ks.len(), 11);
    for (a, b) in ks.iter().zip(&want_k) {
        assert!((a - b).abs() <= 1e-12 * b, "{a} vs {b}");
    }
    let got = out["critical_speeds_rpm"].as_array().expect("lists");
    let want = fixture["critical_speeds_rpm"].as_array().expect("lists");
    let whirl = out["whirl"].as_array().expect("labels");
    for ((g, w), labels) in got.iter().zip(want).zip(whirl) {
        let (g, w) = (numbers(g), numbers(w));
        assert_eq!(g.len(), w.len(), "{g:?} vs {w:?}");
        assert!(g.windows(2).all(|p| p[0] <= p[1]), "ascending: {g:?}");
        for (a, b) in g.iter().zip(&w) {
            assert!((a - b).abs() <= 1e-9 * b, "{a} vs {b}");
        }
        let labels = labels.as_array().expect("labels");
        assert_eq!(labels.len(), g.len());
        assert!(
            labels
                .iter()
                .all(|l| l == "forward" || l == "backward" || l == "planar")
        );
    }
    // The real bearings' curves, by name, at their (constant) coefficients.
    let b = &out["bearings"][0];
    assert_eq!(b["name"], "bearing1");
    assert!(numbers(&b["kxx"]).iter().all(|&k| k == 1.0e7));
    assert!(numbers(&b["kyy"]).iter().all(|&k| k == 1.5e7));
}

#[test]
fn the_map_is_plotted_on_log_log_axes_with_the_bearings() {
    let dir = std::env::temp_dir().join(format!("rotorgen-ucs-{}", std::process::id()));
    let path = dir.join("ucs.svg");
    let p = path.to_str().expect("utf-8");
    let text = ok(&[
        "ucs",
        "eight-dof",
        "--stiffness",
        "1e5:1e10:21",
        "--plot",
        p,
    ]);
    assert!(
        text.contains("critical 1 (rpm)") && text.contains("forward"),
        "{text}"
    );
    let svg = std::fs::read_to_string(&path).expect("the plot is written");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(svg.contains("Undamped critical speed map"));
    assert!(svg.contains("logarithmic"));
    // the sub-pixel layer: four critical speed curves, kxx and kyy of two bearings
    let layer = &svg[svg.find("<g clip-path").expect("a curve layer")..];
    assert_eq!(layer.matches("<polyline").count(), 4 + 2 * 2);
}

#[test]
fn bad_stiffness_ranges_and_models_without_bearings_are_one_line_errors() {
    for (range, why) in [
        ("1e6:1e5:11", "must increase"),
        ("0:1e5:11", "positive"),
        ("-1e5:1e6:11", "positive"),
        ("1e5:1e6", "LO:HI:COUNT"),
        ("1e5:x:3", "not a number"),
        ("1e5:1e6:0", "at least 1"),
    ] {
        let e = fails(&["ucs", "eight-dof", "--stiffness", range]);
        assert!(e.contains("--stiffness") && e.contains(why), "{range}: {e}");
    }
    let e = fails(&["ucs", "jeffcott"]);
    assert!(e.contains("declares no bearings"), "{e}");
}

/// The report has the map and the static load for a model with bearings, and says why not
/// for a model without.
#[test]
fn the_report_shows_the_map_and_the_static_load() {
    let dir = std::env::temp_dir().join(format!("rotorgen-ucs-report-{}", std::process::id()));
    let out = dir.join("eight");
    let o = out.to_str().expect("utf-8");
    ok(&["report", "eight-dof", "--speeds", "0:20000:21", "--out", o]);
    let results = json(&std::fs::read_to_string(out.join("results.json")).expect("results"));
    let lowest = results["ucs"]["critical_speeds_rpm"][0][0]
        .as_f64()
        .expect("a map");
    assert!((lowest - 668.688).abs() < 0.01, "{lowest}");
    let fy: f64 = results["static_load"]["reactions"]
        .as_array()
        .expect("reactions")
        .iter()
        .map(|r| r["fy"].as_f64().expect("fy"))
        .sum();
    assert!((fy - 40.0 * 9.80665).abs() < 1e-6, "{fy}");
    let html = std::fs::read_to_string(out.join("index.html")).expect("page");
    assert!(html.contains("id=\"ucs-map\"") && html.contains("<figure id=\"ucs\""));
    assert!(html.contains("id=\"static-load\"") && html.contains("bearing1"));
    assert!(out.join("ucs.svg").exists() && out.join("static.svg").exists());
    let out = dir.join("jeffcott");
    let o = out.to_str().expect("utf-8");
    ok(&["report", "jeffcott", "--speeds", "0:6000:11", "--out", o]);
    let html = std::fs::read_to_string(out.join("index.html")).expect("page");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(html.contains("declares no bearings: no undamped critical speed map"));
}
