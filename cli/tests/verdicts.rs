//! Verdicts an engineer can sign: the API 684/617 margin rules, the operating-range
//! statement, no steady response above the stability onset, undamped resonances, whirl
//! labels of repeated eigenvalues, and the unbalance forcing in `equations`.

use std::path::PathBuf;

mod common;
use common::ok;

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-verdicts-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The 3.5 µm hump of y2 near 19 283 rpm has no half-power points: critically damped, no
/// margin required (it was marked "NO", AF "-", required 16 %).
#[test]
fn a_hump_without_half_power_points_needs_no_margin() {
    let j = json(&ok(&["unbalance", "eight-dof", "--json"]));
    let peaks = j["peaks"].as_array().unwrap();
    let hump = peaks
        .iter()
        .find(|p| p["dof"] == "y2" && (f(&p["rpm"]) - 19_283.0).abs() < 200.0)
        .unwrap_or_else(|| panic!("no y2 hump near 19283 rpm: {peaks:?}"));
    assert!(hump["amplification_factor"].is_null(), "{hump}");
    assert_eq!(hump["critically_damped"], true, "{hump}");
    assert!(hump["separation_margin_required"].is_null(), "{hump}");
    assert_eq!(hump["separation_margin"]["meets"], true, "{hump}");
    assert_eq!(hump["separation_margin"]["required"], false, "{hump}");
    for p in peaks {
        if p["critically_damped"] == true {
            assert_eq!(p["separation_margin"]["meets"], true, "{p}");
        } else {
            let af = f(&p["amplification_factor"]);
            assert!(af >= 2.5, "{p}");
            let below = (17.0 * (1.0 - 1.0 / (af - 1.5))).min(16.0);
            let above = (10.0 + 17.0 * (1.0 - 1.0 / (af - 1.5))).min(26.0);
            let req = f(&p["separation_margin_required"]);
            let side = p["separation_margin"]["side"].as_str().unwrap();
            let want = if side == "below" { below } else { above };
            assert!((req - want).abs() < 1e-9, "{p}");
        }
    }
    let text = ok(&["unbalance", "eight-dof", "--dofs", "y2"]);
    let row = text
        .lines()
        .find(|l| l.starts_with("y2") && l.contains("1928"))
        .unwrap_or_else(|| panic!("{text}"));
    assert!(!row.contains("NO"), "{row}");
    assert!(row.contains("none"), "{row}");
}

#[test]
fn the_operating_range_is_stated_with_where_it_came_from() {
    // The 8-DOF rotor declares `operating_range_rpm = (22500, 30000)`.
    let j = json(&ok(&["unbalance", "eight-dof", "--json"]));
    assert_eq!(j["operating_range_is_default"], false);
    assert_eq!(j["operating_range_source"], "model");
    assert_eq!(f(&j["operating_range_rpm"][0]), 22_500.0);
    let text = ok(&["unbalance", "eight-dof", "--dofs", "x2"]);
    assert!(
        text.contains("22500 to 30000 rpm (declared by the model)"),
        "{text}"
    );
    // The Jeffcott rotor declares none: the default, flagged as an assumption.
    let j = json(&ok(&["unbalance", "jeffcott", "--json"]));
    assert_eq!(j["operating_range_is_default"], true);
    assert_eq!(j["operating_range_source"], "default");
    let text = ok(&["unbalance", "jeffcott"]);
    assert!(text.contains("rpm (an assumption: the default"), "{text}");
    let j = json(&ok(&[
        "unbalance",
        "eight-dof",
        "--operating-rpm",
        "9000:12000",
        "--json",
    ]));
    assert_eq!(j["operating_range_is_default"], false);
    assert_eq!(j["operating_range_source"], "flag");
    let text = ok(&[
        "unbalance",
        "eight-dof",
        "--dofs",
        "x2",
        "--operating-rpm",
        "9000:12000",
    ]);
    assert!(
        text.contains("9000 to 12000 rpm (--operating-rpm)"),
        "{text}"
    );
    assert!(!text.contains("an assumption"), "{text}");
}

/// chain:3 goes unstable at about 1345 rpm (the chain:10, at 1638 rpm, is the same
/// case but slow in a debug build): no peak above that gets a "meets".
#[test]
fn an_unstable_rotor_has_no_margin_verdict_above_the_onset() {
    let j = json(&ok(&["unbalance", "chain:3", "--json"]));
    let onset = f(&j["stability_onset_rpm"]);
    assert!((onset - 1345.0).abs() < 2.0, "onset {onset}");
    assert!(j["stability_note"].as_str().unwrap().contains("no steady"));
    let peaks = j["peaks"].as_array().unwrap();
    assert!(peaks.iter().any(|p| f(&p["rpm"]) > onset), "{peaks:?}");
    for p in peaks {
        let above = f(&p["rpm"]) >= onset;
        assert_eq!(p["above_stability_onset"], above, "{p}");
        if above {
            assert_eq!(p["separation_margin"]["meets"], false, "{p}");
            assert!(p["separation_margin_required"].is_null(), "{p}");
        }
    }
    let text = ok(&["unbalance", "chain:3", "--dofs", "x_2,y_2"]);
    assert!(text.contains("UNSTABLE from"), "{text}");
    assert!(text.contains("unstable"), "{text}");
}

#[test]
fn the_report_says_where_the_rotor_is_unstable() {
    let dir = tmp_dir("report-chain");
    let text = ok(&["report", "chain:3", "--out", dir.to_str().unwrap()]);
    assert!(text.contains("no steady unbalance response"), "{text}");
    assert!(!text.contains("meets)"), "{text}");
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(
        html.contains("class=\"warning\""),
        "no warning in the report"
    );
    let bode = std::fs::read_to_string(dir.join("bode.svg")).unwrap();
    assert!(bode.contains("unstable above"), "bode title");
    let results = json(&std::fs::read_to_string(dir.join("results.json")).unwrap());
    assert_eq!(results["operating_range_is_default"], true);
    let _ = std::fs::remove_dir_all(&dir);
}

/// An undamped Jeffcott rotor whose natural frequency (3000 rpm) is a sweep speed of the
/// default sweep: that speed is a resonance, the sweep goes on.
#[test]
fn an_undamped_rotor_sweeps_through_an_exact_resonance() {
    let dir = tmp_dir("undamped");
    let w = 3000.0 * std::f64::consts::TAU / 60.0;
    let params = dir.join("undamped.toml");
    std::fs::write(&params, format!("c = 0.0\nk = {:?}\n", 10.0 * w * w)).unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec![
            "unbalance",
            "jeffcott",
            "--params",
            params.to_str().unwrap(),
            "--speeds",
            "0:6000:61",
        ];
        args.extend_from_slice(extra);
        ok(&args)
    };
    let j = json(&run(&["--json"]));
    let res: Vec<f64> = j["resonance_speeds_rpm"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    assert_eq!(res.len(), 1, "{res:?}");
    assert!((res[0] - 3000.0).abs() < 1e-6, "{res:?}");
    assert_eq!(j["speeds_rpm"].as_array().unwrap().len(), 60);
    let peak = &j["peaks"][0];
    assert_eq!(peak["resonance"], true, "{peak}");
    assert!((f(&peak["rpm"]) - 3000.0).abs() < 1e-6, "{peak}");
    let text = run(&[]);
    assert!(text.contains("resonance at 3000 rpm"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The isotropic Jeffcott rotor's double critical speed: one backward, one forward.
#[test]
fn a_double_critical_speed_is_labelled_backward_and_forward() {
    let text = ok(&["critical", "jeffcott"]);
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with("3019")).collect();
    assert_eq!(rows.len(), 2, "{text}");
    assert!(rows.iter().any(|r| r.contains("backward")), "{text}");
    assert!(rows.iter().any(|r| r.contains("forward")), "{text}");
    assert!(!text.contains("planar"), "{text}");
}

#[test]
fn equations_print_the_unbalance_forcing() {
    let text = ok(&["equations", "jeffcott"]);
    assert!(
        text.contains("R[x] += Ω^2*(unbalance.static)*cos(Ω*t)"),
        "{text}"
    );
    assert!(
        text.contains("R[y] += Ω^2*(unbalance.static)*sin(Ω*t)"),
        "{text}"
    );
    let j = json(&ok(&["equations", "jeffcott", "--json"]));
    assert_eq!(j["unbalance"].as_array().unwrap().len(), 2);
    let latex = ok(&["equations", "jeffcott", "--format", "latex"]);
    assert!(latex.contains("R_{\\mathrm{unbalance}}(t)"), "{latex}");
    // No unbalance: nothing added.
    let j = json(&ok(&["equations", "double-pendulum", "--json"]));
    assert!(j["unbalance"].as_array().unwrap().is_empty());
}
