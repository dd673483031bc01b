//! Every command on models with coefficient tables (defined on a limited range of speeds):
//! the station rotor `examples/rotors/sleeved.toml` (a bearing tabulated over 1000–10 000
//! rpm) and the matrix file `matrices --export` writes of it (a `speed_table`). The default
//! speeds are inside the tables; a speed outside names the table and its range.

use std::path::PathBuf;

mod common;
use common::{fails, ok};

const SLEEVED: &str = "../examples/rotors/sleeved.toml";

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-tables-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The two table models: the station file and its matrix-file export.
fn models(dir: &std::path::Path) -> Vec<String> {
    let export = dir.join("sleeved.json");
    let e = export.display().to_string();
    ok(&["matrices", SLEEVED, "--speed-rpm", "4000", "--export", &e]);
    let text = std::fs::read_to_string(&export).unwrap();
    assert!(text.contains("speed_table"), "the export keeps the table");
    vec![SLEEVED.to_string(), e]
}

#[test]
fn one_speed_commands_default_to_the_tables_lowest_speed() {
    let dir = tmp_dir("one-speed");
    for m in models(&dir) {
        let j = json(&ok(&["modal", &m, "--json"]));
        assert!(
            (f(&j["speed_rpm"]) - 1000.0).abs() < 1e-6,
            "{m}: {}",
            j["speed_rpm"]
        );
        assert!(!j["modes"].as_array().unwrap().is_empty());
        assert_eq!(j["rigid_body_modes"], 0);
        let t = ok(&["modal", &m]);
        assert!(t.contains("rpm"), "{t}");
        let j = json(&ok(&["matrices", &m, "--json"]));
        assert!((f(&j["speed_rpm"]) - 1000.0).abs() < 1e-6, "{m}");
        assert_eq!(j["K"].as_array().unwrap().len(), 20);
        ok(&["matrices", &m]);
        let t = json(&ok(&[
            "time",
            &m,
            "--speed-rpm",
            "5000",
            "--duration",
            "0.01",
            "--json",
        ]));
        assert!(t.is_object());
    }
}

/// The first and last speeds (rpm) of a sweep command's JSON.
fn sweep_ends(cmd: &str, j: &serde_json::Value) -> (f64, f64) {
    if cmd == "critical" {
        return (f(&j["speeds"]["start_rpm"]), f(&j["speeds"]["stop_rpm"]));
    }
    let s = j["speeds_rpm"]
        .as_array()
        .unwrap_or_else(|| panic!("{cmd}: {j:.300}"));
    (f(&s[0]), f(&s[s.len() - 1]))
}

#[test]
fn sweep_commands_default_to_the_tables_range() {
    let dir = tmp_dir("sweeps");
    let ms = models(&dir);
    // Each command on both models inside the tables; the default range (301 speeds, slow in
    // a debug build) on one model per command.
    for (k, cmd) in ["campbell", "critical", "stability", "unbalance"]
        .into_iter()
        .enumerate()
    {
        for m in &ms {
            let j = json(&ok(&[cmd, m, "--speeds", "2000:8000:5", "--json"]));
            let (lo, hi) = sweep_ends(cmd, &j);
            assert!(
                (lo - 2000.0).abs() < 1e-6 && (hi - 8000.0).abs() < 1e-6,
                "{cmd} {m}"
            );
        }
        let m = &ms[k % 2];
        let (lo, hi) = sweep_ends(cmd, &json(&ok(&[cmd, m, "--json"])));
        assert!(
            (lo - 1000.0).abs() < 1e-6 && (hi - 10_000.0).abs() < 1e-6,
            "{cmd} {m}: {lo} to {hi}"
        );
    }
}

#[test]
fn the_report_of_a_table_model_shows_matrices_inside_the_table() {
    let dir = tmp_dir("report");
    let ms = models(&dir);
    let out = dir.join("r0").display().to_string();
    let j = json(&ok(&[
        "report",
        &ms[0],
        "--out",
        &out,
        "--speeds",
        "2000:8000:7",
        "--json",
    ]));
    assert!((f(&j["matrices"]["speed_rpm"]) - 2000.0).abs() < 1e-6);
    // Without --speeds: the tables' range, the matrices at its start.
    let out = dir.join("r1");
    let o = out.display().to_string();
    let j = json(&ok(&["report", &ms[1], "--out", &o, "--json"]));
    assert!((f(&j["matrices"]["speed_rpm"]) - 1000.0).abs() < 1e-6);
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(!html.contains("at 0 rpm"));
}

#[test]
fn a_speed_outside_the_tables_names_the_table_and_its_range() {
    let dir = tmp_dir("outside");
    let ms = models(&dir);
    for args in [
        vec!["modal", ms[0].as_str(), "--speed-rpm", "0"],
        vec!["matrices", ms[0].as_str(), "--speed-rpm", "20000"],
        vec!["time", ms[0].as_str(), "--speed-rpm", "0"],
        vec!["unbalance", ms[0].as_str(), "--speeds", "0:5000:6"],
    ] {
        let e = fails(&args);
        assert!(
            e.contains("drive end") && e.contains("1000 to 10000 rpm"),
            "{args:?}: {e}"
        );
    }
    let out = dir.join("r").display().to_string();
    for args in [
        vec!["modal", ms[1].as_str(), "--speed-rpm", "0"],
        vec!["matrices", ms[1].as_str(), "--speed-rpm", "20000"],
        vec![
            "report",
            ms[1].as_str(),
            "--speeds",
            "0:5000:6",
            "--out",
            &out,
        ],
    ] {
        let e = fails(&args);
        assert!(
            e.contains("coefficient table") && e.contains("1000 to 10000 rpm"),
            "{args:?}: {e}"
        );
    }
}
