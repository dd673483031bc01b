//! `rotorgen level1` on a station file that declares its cross-coupling
//! (`tests/fixtures/level1_rotor.toml`: `[[cross_coupling]]` at nodes 1 and 2 without weights,
//! so shared by the impellers' 12 and 4 kg; `[level1] qa = 3e4`; operating range up to
//! 9000 rpm), and its section of the report.

mod common;
use common::{fails, ok};

const FIXTURE: &str = "tests/fixtures/level1_rotor.toml";

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn tmp_dir(what: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-{what}-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("a temporary directory");
    d
}

/// Without `--at`, `--speed-rpm` and `--qa` the file's declaration is used, and it gives what
/// the same choices on the command line give.
#[test]
fn the_declaration_stands_in_for_the_flags() {
    let declared = json(&ok(&["--json", "level1", FIXTURE]));
    assert_eq!(f(&declared["speed_rpm"]), 9000.0);
    assert_eq!(f(&declared["q_a_n_per_m"]), 3.0e4);
    let sites: Vec<(String, f64)> = declared["sites"]
        .as_array()
        .expect("sites")
        .iter()
        .map(|s| (s["station"].as_str().unwrap().to_string(), f(&s["weight"])))
        .collect();
    assert_eq!(sites, [("1".into(), 12.0), ("2".into(), 4.0)]);
    let flags = json(&ok(&[
        "--json",
        "level1",
        FIXTURE,
        "--at",
        "1,2",
        "--speed-rpm",
        "9000",
        "--qa",
        "3e4",
    ]));
    assert_eq!(declared["threshold_n_per_m"], flags["threshold_n_per_m"]);
    assert_eq!(declared["curve"], flags["curve"]);
    let q0 = f(&declared["threshold_n_per_m"]);
    assert!((f(&declared["ratio"]) - q0 / 3.0e4).abs() <= 1e-12 * q0);
    // The log dec changes sign at Q0 along the curve, and is positive at q_A < Q0.
    let curve = declared["curve"].as_array().expect("curve");
    let below = curve.iter().filter(|p| f(&p["q"]) < q0);
    assert!(below.clone().count() > 0 && below.clone().all(|p| f(&p["log_dec"]) > 0.0));
    assert!(
        curve
            .iter()
            .filter(|p| f(&p["q"]) > q0)
            .all(|p| f(&p["log_dec"]) < 0.0)
    );
    assert!(q0 > 3.0e4 && f(&declared["log_dec_at_q_a"]) > 0.0);
    // A flag overrides its part of the declaration only.
    let other = json(&ok(&["--json", "level1", FIXTURE, "--qa", "1e5"]));
    assert_eq!(other["threshold_n_per_m"], declared["threshold_n_per_m"]);
    assert_eq!(f(&other["q_a_n_per_m"]), 1.0e5);
}

/// Declared weights share Q as written: 3 : 1 is the 12 : 4 kg of the disks (the same
/// threshold), 1 : 1 moves Q toward the lighter impeller (another threshold).
#[test]
fn declared_weights_share_the_cross_coupling() {
    let text = std::fs::read_to_string(FIXTURE).expect("the fixture");
    let dir = tmp_dir("level1-weights");
    let with = |w1: &str, w2: &str| {
        let t = text
            .replace(
                "[[cross_coupling]]\nn = 1\n",
                &format!("[[cross_coupling]]\nn = 1\nweight = {w1}\n"),
            )
            .replace(
                "[[cross_coupling]]\nn = 2\n",
                &format!("[[cross_coupling]]\nn = 2\nweight = {w2}\n"),
            );
        assert_ne!(t, text);
        let p = dir.join(format!("w{w1}-{w2}.toml"));
        std::fs::write(&p, t).expect("write");
        json(&ok(&["--json", "level1", p.to_str().expect("utf-8")]))
    };
    let base = f(&json(&ok(&["--json", "level1", FIXTURE]))["threshold_n_per_m"]);
    let same = f(&with("3.0", "1.0")["threshold_n_per_m"]);
    let equal = f(&with("1.0", "1.0")["threshold_n_per_m"]);
    let _ = std::fs::remove_dir_all(&dir);
    assert!((same - base).abs() <= 1e-6 * base, "{same} vs {base}");
    assert!((equal - base).abs() > 1e-3 * base, "{equal} vs {base}");
}

/// A model file's `[[cross_coupling]]` (a station named by its x coordinate) and `[level1]`
/// stand in for `--at`, `--speed-rpm` and `--qa` as a station file's do: the same analysis.
#[test]
fn a_model_files_declaration_stands_in_for_the_flags() {
    let base = "../examples/models/eight_dof.toml";
    let text = std::fs::read_to_string(base).expect("the example");
    let dir = tmp_dir("level1-model-file");
    let p = dir.join("eight_dof.toml");
    let declared_text = format!(
        "{text}\n[[cross_coupling]]\nstation = \"x2\"\n\n[level1]\nqa = 2.0e5\nspeed_rpm = 15000\n"
    );
    std::fs::write(&p, &declared_text).expect("write");
    let declared = json(&ok(&["--json", "level1", p.to_str().expect("utf-8")]));
    let flags = json(&ok(&[
        "--json",
        "level1",
        base,
        "--at",
        "x2",
        "--speed-rpm",
        "15000",
        "--qa",
        "2e5",
    ]));
    // The report runs the same analysis, at the declared speed.
    let out = dir.join("report");
    let o = out.to_str().expect("utf-8");
    ok(&[
        "report",
        p.to_str().expect("utf-8"),
        "--speeds",
        "0:30000:7",
        "--out",
        o,
    ]);
    let results = json(&std::fs::read_to_string(out.join("results.json")).expect("results"));
    let html = std::fs::read_to_string(out.join("index.html")).expect("page");
    assert_eq!(
        results["level1"]["threshold_n_per_m"],
        flags["threshold_n_per_m"]
    );
    assert_eq!(results["level1"]["speed_rpm"], flags["speed_rpm"]);
    assert!(html.contains("station x2 (share 1.000)"), "no sites");
    // A bad entry is a located error of the file.
    let bad = p.with_file_name("bad.toml");
    std::fs::write(
        &bad,
        declared_text.replace("station = \"x2\"", "station = \"x9\""),
    )
    .expect("write");
    let e = fails(&["level1", bad.to_str().expect("utf-8")]);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(f(&declared["speed_rpm"]), 15000.0);
    assert_eq!(f(&declared["q_a_n_per_m"]), 2.0e5);
    assert_eq!(declared["sites"], flags["sites"]);
    assert!(declared["threshold_n_per_m"].is_number(), "{declared}");
    assert_eq!(declared["threshold_n_per_m"], flags["threshold_n_per_m"]);
    assert_eq!(declared["curve"], flags["curve"]);
    assert_eq!(declared["log_dec_at_q_a"], flags["log_dec_at_q_a"]);
    assert!(
        e.contains("bad.toml:") && e.contains("cross_coupling[0].station: no station `x9`"),
        "{e}"
    );
}

#[test]
fn without_a_declaration_the_flags_are_needed() {
    let e = fails(&["level1", "eight-dof", "--at", "2"]);
    assert!(e.contains("give --speed-rpm"), "{e}");
    let e = fails(&["level1", "eight-dof", "--speed-rpm", "1000"]);
    assert!(
        e.contains("give --at") && e.contains("[[cross_coupling]]"),
        "{e}"
    );
    let e = fails(&[
        "level1",
        "../examples/rotors/fan.toml",
        "--speed-rpm",
        "1000",
    ]);
    assert!(e.contains("give --at"), "{e}");
}

/// The report of the fixture has the Level I section: the plot, Q0, Q0/q_A and the log dec
/// at q_A, the same numbers as `level1 --json`, in `results.json` too; and the map leaves
/// the seal out.
#[test]
fn the_report_has_the_level1_section_when_declared() {
    let dir = tmp_dir("level1-report");
    let out = dir.join("two-stage");
    let o = out.to_str().expect("utf-8");
    let text = ok(&["report", FIXTURE, "--speeds", "0:12000:13", "--out", o]);
    let results = json(&std::fs::read_to_string(out.join("results.json")).expect("results"));
    let html = std::fs::read_to_string(out.join("index.html")).expect("page");
    let svg = std::fs::read_to_string(out.join("level1.svg")).expect("the Level I plot");
    let _ = std::fs::remove_dir_all(&dir);
    let cli = json(&ok(&["--json", "level1", FIXTURE]));
    let l = &results["level1"];
    assert_eq!(l["model"], FIXTURE);
    for key in [
        "threshold_n_per_m",
        "ratio",
        "log_dec_at_q_a",
        "speed_rpm",
        "curve",
    ] {
        assert_eq!(l[key], cli[key], "{key}");
    }
    let q0 = f(&l["threshold_n_per_m"]);
    assert!(
        html.contains("<h2 id=\"level1-stability\">Level I stability</h2>"),
        "no section"
    );
    assert!(html.contains("<figure id=\"level1\""));
    assert!(html.contains(&format!("Q0 = {}", rotorgen_cli::output::num(q0))));
    assert!(html.contains("Q0/q_A = ") && html.contains("q_A = 30000 N/m"));
    assert!(svg.contains("Level I stability") && svg.contains("q_A = "));
    assert!(
        text.contains("Level I at 9000 rpm: threshold Q0 = "),
        "{text}"
    );
    assert!(
        results["plots"]
            .as_array()
            .expect("plots")
            .iter()
            .any(|p| p == "level1.svg")
    );
    // The seal: left out of the map (two bearing curves) and said so.
    assert_eq!(
        results["ucs"]["bearings"].as_array().expect("curves").len(),
        2
    );
    assert!(html.contains("(the seal left out)"));
}
