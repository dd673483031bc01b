//! `rotorgen level1`: the threshold of the shipped Jeffcott rotor against its closed form
//! Q0 = c √(k/m) (derived in `rotorgen::analysis::level1`'s tests), the q_A verdict, the plot,
//! "no threshold" and one-line errors for stations that do not exist.

mod common;
use common::{fails, ok};

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

/// The shipped Jeffcott rotor: m = 10 kg, k = 1e6 N/m, c = 100 N s/m, so
/// Q0 = 100 √(1e5) = 31622.78 N/m at any speed (no gyroscopic coupling).
#[test]
fn the_jeffcott_threshold_is_c_times_its_natural_frequency() {
    let q0 = 100.0 * (1.0e6_f64 / 10.0).sqrt();
    let out = json(&ok(&[
        "--json",
        "level1",
        "jeffcott",
        "--speed-rpm",
        "3000",
        "--at",
        "x",
        "--qa",
        "15000",
    ]));
    assert_eq!(out["model"], "jeffcott");
    let t = out["threshold_n_per_m"].as_f64().expect("a threshold");
    assert!((t - q0).abs() <= 2e-6 * q0, "{t} vs {q0}");
    let ratio = out["ratio"].as_f64().expect("Q0/q_A");
    assert!((ratio - q0 / 15000.0).abs() <= 1e-5, "{ratio}");
    assert!(out["log_dec_at_q_a"].as_f64().expect("δ at q_A") > 0.0);
    let curve = out["curve"].as_array().expect("the curve");
    assert_eq!(curve[0]["q"], 0.0);
    assert!(curve.len() > 10);
}

#[test]
fn the_text_and_plot_give_the_threshold_and_the_verdict() {
    let dir = std::env::temp_dir().join(format!("rotorgen-level1-{}", std::process::id()));
    let path = dir.join("level1.svg");
    let p = path.to_str().expect("utf-8");
    let text = ok(&[
        "level1",
        "eight-dof",
        "--speed-rpm",
        "10000",
        "--at",
        "2",
        "--qa",
        "1e5",
        "--plot",
        p,
    ]);
    assert!(
        text.contains("threshold Q0 = ") && text.contains("Q0/q_A = "),
        "{text}"
    );
    let svg = std::fs::read_to_string(&path).expect("the plot is written");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(svg.contains("Level I stability") && svg.contains("q_A = "));
}

#[test]
fn a_mode_that_never_reaches_zero_below_the_bound_reports_no_threshold() {
    let text = ok(&[
        "level1",
        "jeffcott",
        "--speed-rpm",
        "3000",
        "--at",
        "x",
        "--q-max",
        "1e4",
    ]);
    assert!(text.contains("no threshold below Q = 10000 N/m"), "{text}");
    let out = json(&ok(&[
        "--json",
        "level1",
        "jeffcott",
        "--speed-rpm",
        "3000",
        "--at",
        "x",
        "--q-max",
        "1e4",
    ]));
    assert!(out["threshold_n_per_m"].is_null());
}

#[test]
fn a_station_that_does_not_exist_is_a_one_line_error() {
    let e = fails(&["level1", "eight-dof", "--speed-rpm", "1000", "--at", "2,9"]);
    assert!(
        e.contains("--at 2,9") && e.contains("no station `9`") && e.contains("1, 2, 3"),
        "{e}"
    );
    let e = fails(&["level1", "eight-dof", "--speed-rpm", "1000", "--at", ","]);
    assert!(e.contains("no station named"), "{e}");
    let e = fails(&[
        "level1",
        "eight-dof",
        "--speed-rpm",
        "1000",
        "--at",
        "2",
        "--qa",
        "-5",
    ]);
    assert!(e.contains("q_A"), "{e}");
}
