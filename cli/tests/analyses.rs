//! The analysis commands (`modal`, `campbell`, `critical`, `stability`, `unbalance`, `time`),
//! the matrix-file models, and the full `report`, run as the binary: JSON fields present and
//! equal to `rotorgen::analysis` called directly; bad input gives one located line.

use std::path::PathBuf;

use rotorgen::analysis::{
    Forcing, campbell, critical_speeds, eight_dof_example, forcing_vector, modal_analysis,
    rpm_to_rad_s, unbalance_response,
};

mod common;
use common::{fails, ok};

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-analyses-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const MATRIX_FILE: &str = "../examples/models/eight_dof_matrices.json";

#[test]
fn modal_matches_the_analysis() {
    let j = json(&ok(&[
        "modal",
        "eight-dof",
        "--speed-rpm",
        "3000",
        "--json",
    ]));
    let direct = modal_analysis(&eight_dof_example(), rpm_to_rad_s(3000.0)).unwrap();
    let modes = j["modes"].as_array().unwrap();
    assert_eq!(modes.len(), direct.modes.len());
    assert_eq!(j["speed_rpm"], 3000.0);
    assert_eq!(j["stable"], true);
    let mut last = 0.0;
    for (m, d) in modes.iter().zip(&direct.modes) {
        let (re, im) = (f(&m["eigenvalue"]["re"]), f(&m["eigenvalue"]["im"]));
        assert!(im > 0.0);
        let fr = f(&m["frequency_hz"]);
        assert!(fr >= last, "sorted by damped natural frequency");
        last = fr;
        assert!((fr - d.damped_natural_frequency_hz).abs() < 1e-9 * fr);
        assert!((fr - im / std::f64::consts::TAU).abs() < 1e-9 * fr);
        assert!((f(&m["log_dec"]) + std::f64::consts::TAU * re / im).abs() < 1e-9);
        assert!((f(&m["damping_ratio"]) - d.damping_ratio).abs() < 1e-9);
        let w = m["whirl"].as_str().unwrap();
        assert!(
            ["forward", "backward", "planar", "mixed"].contains(&w),
            "{w}"
        );
        assert!(f(&m["whirl_ratio"]).abs() <= 1.0);
        assert_eq!(m["shape"].as_array().unwrap().len(), 8);
    }
    // The first two modes of the 8-DOF rotor: the disk bouncing at about 62 and 64 Hz.
    assert!((f(&modes[0]["frequency_hz"]) - 61.98).abs() < 0.01);
    let text = ok(&["modal", "eight-dof", "--speed-rpm", "3000"]);
    assert!(
        text.contains("f_d (Hz)") && text.contains("forward"),
        "{text}"
    );
}

#[test]
fn campbell_tracks_and_svg() {
    let dir = tmp_dir("campbell");
    let svg = dir.join("c.svg");
    let j = json(&ok(&[
        "campbell",
        "eight-dof",
        "--speeds",
        "0:30000:61",
        "--svg",
        svg.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(j["speeds_rpm"].as_array().unwrap().len(), 61);
    assert_eq!(j["speeds_rpm"][60], 30000.0);
    let modes = j["modes"].as_array().unwrap();
    assert!(modes.len() >= 8);
    for m in modes {
        for key in ["frequency_hz", "log_dec", "whirl"] {
            assert_eq!(m[key].as_array().unwrap().len(), 61, "{key}");
        }
    }
    // Track 0 starts as the 62 Hz mode, nearly planar on the anisotropic bearings (whirl
    // ratio 0.02, inside the ±0.1 planar band).
    assert!((f(&modes[0]["frequency_hz"][0]) - 61.98).abs() < 0.01);
    assert_eq!(modes[0]["whirl"][0], "planar");
    assert!(f(&modes[0]["whirl_ratio"][0]).abs() < 0.1);
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.starts_with("<svg") && s.contains("Campbell diagram"));
    let text = ok(&["campbell", "eight-dof", "--speeds", "0:30000:31"]);
    assert!(
        text.contains("mode 0 (Hz)") && text.contains("critical"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn critical_speeds_match_the_analysis() {
    let j = json(&ok(&[
        "critical",
        "eight-dof",
        "--speeds",
        "0:30000:121",
        "--json",
    ]));
    let c = j["critical_speeds"].as_array().unwrap();
    let model = eight_dof_example();
    let speeds: Vec<f64> = (0..121).map(|k| rpm_to_rad_s(250.0 * k as f64)).collect();
    let d = campbell(&model, &speeds).unwrap();
    let direct = critical_speeds(&model, &d, &[1.0]).unwrap();
    assert_eq!(c.len(), direct.len());
    for (a, b) in c.iter().zip(&direct) {
        assert!((f(&a["rpm"]) - b.speed_rpm).abs() < 1e-6 * b.speed_rpm);
        assert_eq!(a["order"], 1.0);
    }
    // The first critical speed: the 62 Hz mode (nearly planar: whirl ratio 0.02) meets 1X
    // at 3719 rpm; the first forward one is the 257 Hz mode at 15 435 rpm.
    assert!((f(&c[0]["rpm"]) - 3719.0).abs() < 1.0, "{}", c[0]);
    assert_eq!(c[0]["whirl"], "planar");
    let first_forward = c.iter().find(|x| x["whirl"] == "forward").unwrap();
    assert!(
        (f(&first_forward["rpm"]) - 15_435.0).abs() < 5.0,
        "{first_forward}"
    );
    let j = json(&ok(&[
        "critical",
        "eight-dof",
        "--speeds",
        "0:30000:121",
        "--order",
        "2",
        "--json",
    ]));
    let first = &j["critical_speeds"][0];
    assert_eq!(first["order"], 2.0);
    assert!((f(&first["rpm"]) - 3719.0 / 2.0).abs() < 2.0, "{first}");
}

#[test]
fn stability_stable_and_onset() {
    let j = json(&ok(&[
        "stability",
        "eight-dof",
        "--speeds",
        "0:30000:61",
        "--json",
    ]));
    assert!(j["onset_rpm"].is_null());
    assert_eq!(j["stable"], true);
    let mr = j["max_real_part"].as_array().unwrap();
    assert_eq!(mr.len(), 61);
    assert!(mr.iter().all(|v| f(v) < 0.0));
    assert!(ok(&["stability", "eight-dof", "--speeds", "0:30000:31"]).contains("stable over"));
    // The 3-station chain loses stability to its cross-coupled bearings.
    let j = json(&ok(&[
        "stability",
        "chain:3",
        "--speeds",
        "0:5000:51",
        "--json",
    ]));
    let onset = f(&j["onset_rpm"]);
    assert!(onset > 1000.0 && onset < 2000.0, "{onset}");
    let mr: Vec<f64> = j["max_real_part"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let k = (onset / 100.0).floor() as usize;
    assert!(
        mr[k] <= 0.0 && mr[k + 1] > 0.0,
        "the sweep changes sign at the onset"
    );
    // An undamped model is marginally stable, not unstable by rounding.
    let j = json(&ok(&["stability", "double-pendulum", "--json"]));
    assert!(j["onset_rpm"].is_null(), "{}", j["onset"]);
}

#[test]
fn unbalance_response_and_peaks() {
    let dir = tmp_dir("unbalance");
    let svg = dir.join("bode.svg");
    let j = json(&ok(&[
        "unbalance",
        "eight-dof",
        "--speeds",
        "100:30000:300",
        "--dofs",
        "x2,y2",
        "--svg",
        svg.to_str().unwrap(),
        "--json",
    ]));
    let dofs = j["dofs"].as_array().unwrap();
    assert_eq!(dofs.len(), 2);
    assert_eq!(dofs[0]["dof"], "x2");
    let amp: Vec<f64> = dofs[0]["amplitude"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    assert_eq!(amp.len(), 300);
    assert_eq!(dofs[0]["phase_deg"].as_array().unwrap().len(), 300);
    // Equal to the analysis with the model doc's unbalance.
    let speeds: Vec<f64> = j["speeds_rpm"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| rpm_to_rad_s(f(v)))
        .collect();
    let direct = unbalance_response(
        &eight_dof_example(),
        &Forcing::model_doc(1e-4, 5e-5, 0.05, 90.0),
        &speeds,
    )
    .unwrap();
    for (a, b) in amp.iter().zip(&direct.dofs[2].amplitude) {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-12), "{a} vs {b}");
    }
    let peaks = j["peaks"].as_array().unwrap();
    assert!(!peaks.is_empty());
    let p = &peaks[0];
    assert_eq!(p["dof"], "x2");
    assert!((f(&p["rpm"]) - 3720.0).abs() < 10.0, "{p}");
    assert!(f(&p["amplification_factor"]) > 2.5);
    let sm = &p["separation_margin"];
    for key in ["side", "actual_percent", "required_percent", "meets"] {
        assert!(!sm[key].is_null(), "{key}: {sm}");
    }
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    let text = ok(&["unbalance", "eight-dof", "--dofs", "x2,y2"]);
    assert!(text.contains("AF") && text.contains("SM (%)"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn time_response_csv_and_steady_start() {
    let dir = tmp_dir("time");
    let csv = dir.join("t.csv");
    let j = json(&ok(&[
        "time",
        "eight-dof",
        "--speed-rpm",
        "3000",
        "--duration",
        "0.01",
        "--dt",
        "1e-4",
        "--csv",
        csv.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(j["times"].as_array().unwrap().len(), 101);
    assert_eq!(j["displacements"].as_array().unwrap().len(), 8);
    assert_eq!(j["displacements"][2][0], 0.0, "from rest");
    assert!(f(&j["max_abs"][2]) > 0.0, "forced by the unbalance");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("t,x1,y1,x2,y2,theta_x,theta_y,x3,y3\n"));
    assert_eq!(text.lines().count(), 102);
    // From the steady state the motion repeats every revolution (0.02 s at 3000 rpm).
    let j = json(&ok(&[
        "time",
        "eight-dof",
        "--speed-rpm",
        "3000",
        "--duration",
        "0.02",
        "--dt",
        "2e-4",
        "--initial",
        "steady",
        "--json",
    ]));
    let x2: Vec<f64> = j["displacements"][2]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let top = x2.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(
        (x2[0] - x2[100]).abs() < 1e-6 * top,
        "{} vs {}",
        x2[0],
        x2[100]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_analysis_flags() {
    let e = fails(&["campbell", "eight-dof", "--speeds", "10:5:3"]);
    assert!(e.contains("--speeds `10:5:3`") && e.contains("STOP"), "{e}");
    let e = fails(&["critical", "eight-dof", "--speeds", "a:b:c"]);
    assert!(e.contains("START `a` is not a number"), "{e}");
    let e = fails(&["stability", "eight-dof", "--speeds", "0:1000:0"]);
    assert!(e.contains("COUNT"), "{e}");
    let e = fails(&["unbalance", "eight-dof", "--speeds", "0:1000"]);
    assert!(e.contains("START:STOP:COUNT"), "{e}");
    let e = fails(&["campbell", "eight-dof", "--speeds", "-5:100:3"]);
    assert!(e.contains("negative"), "{e}");
    let e = fails(&["time", "eight-dof", "--speed-rpm", "3000", "--dt", "-0.1"]);
    assert!(e.contains("--dt") && e.contains("positive"), "{e}");
    let e = fails(&[
        "time",
        "eight-dof",
        "--speed-rpm",
        "3000",
        "--duration",
        "0",
    ]);
    assert!(e.contains("--duration"), "{e}");
    let e = fails(&["unbalance", "eight-dof", "--dofs", "x2,y9"]);
    assert!(
        e.contains("`y9` is not a coordinate") && e.contains("did you mean"),
        "{e}"
    );
    assert!(e.contains("x1, y1, x2"), "{e}");
    let e = fails(&["critical", "eight-dof", "--order", "0"]);
    assert!(e.contains("--order"), "{e}");
    let e = fails(&["unbalance", "eight-dof", "--operating-rpm", "5000:1000"]);
    assert!(e.contains("--operating-rpm"), "{e}");
    let e = fails(&["time", "eight-dof", "--speed-rpm", "100", "--q0", "zz=1"]);
    assert!(e.contains("`zz` is not a coordinate"), "{e}");
    let e = fails(&["modal", "eigth-dof"]);
    assert!(e.contains("unknown model `eigth-dof`") && e.contains("eight-dof, eight-dof-euler"));
    let e = fails(&["unbalance", "double-pendulum"]);
    assert!(e.contains("declares no unbalance"), "{e}");
}

#[test]
fn matrix_file_models() {
    // The shipped file is the built-in at its defaults: regenerating it gives the same file.
    let dir = tmp_dir("matrix");
    let regenerated = dir.join("m.json");
    ok(&[
        "matrices",
        "eight-dof",
        "--export",
        regenerated.to_str().unwrap(),
    ]);
    assert_eq!(
        std::fs::read_to_string(&regenerated).unwrap(),
        std::fs::read_to_string(MATRIX_FILE).unwrap(),
        "examples/models/eight_dof_matrices.json is stale: regenerate it with `rotorgen matrices eight-dof --export ...`"
    );
    // Every analysis gives the built-in's numbers.
    for args in [
        vec!["modal", "--speed-rpm", "3000", "--json"],
        vec!["critical", "--speeds", "0:30000:61", "--json"],
        vec!["stability", "--speeds", "0:30000:31", "--json"],
        vec!["unbalance", "--speeds", "100:30000:50", "--json"],
        vec![
            "time",
            "--speed-rpm",
            "3000",
            "--duration",
            "0.01",
            "--json",
        ],
    ] {
        let run = |m: &str| {
            let mut a = vec![args[0], m];
            a.extend(&args[1..]);
            let mut j = json(&ok(&a));
            j["model"] = serde_json::Value::Null;
            j.to_string()
        };
        assert_eq!(run("eight-dof"), run(MATRIX_FILE), "{}", args[0]);
    }
    let m = json(&ok(&["matrices", MATRIX_FILE, "--json"]));
    assert_eq!(m["M"][2][2], 30.0);
    // What does not apply says so.
    for cmd in ["equations", "generated", "params"] {
        let e = fails(&[cmd, MATRIX_FILE]);
        assert!(e.contains("matrix file"), "{e}");
    }
    let p = dir.join("p.toml");
    std::fs::write(&p, "m1 = 3.0\n").unwrap();
    let e = fails(&["modal", MATRIX_FILE, "--params", p.to_str().unwrap()]);
    assert!(e.contains("no parameters"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_matrix_files_name_file_and_line() {
    let dir = tmp_dir("badmatrix");
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let p = write(
        "syntax.json",
        "{\n  \"dof_names\": [\"x\", \"y\"],\n  \"mass\": [[1, 0], [0, 1]\n}\n",
    );
    let e = fails(&["modal", &p]);
    assert!(e.starts_with(&format!("error: {p}:4:1: ")), "{e}");
    let p = write(
        "size.json",
        "{\n  \"dof_names\": [\"x\", \"y\"],\n  \"mass\": [[1, 0], [0, 1]],\n  \"stiffness\": [[1, 0, 0], [0, 1, 0]]\n}\n",
    );
    let e = fails(&["modal", &p]);
    assert!(
        e.starts_with(&format!("error: {p}:4:3: stiffness: ")),
        "{e}"
    );
    assert!(e.contains("row 0 has 3 entries, expected 2"), "{e}");
    let p = write(
        "rows.json",
        "{\"dof_names\": [\"x\"],\n\"mass\": [[1]],\n\"damping\": [[1], [2]],\n\"stiffness\": [[1]]}",
    );
    let e = fails(&["campbell", &p]);
    assert!(e.starts_with(&format!("error: {p}:3:1: damping: ")), "{e}");
    let p = write(
        "mass.json",
        "{\"dof_names\": [\"x\"],\n\"mass\": [[-1]],\n\"stiffness\": [[1]]}",
    );
    let e = fails(&["modal", &p]);
    assert!(e.starts_with(&format!("error: {p}:2:1: mass: ")), "{e}");
    let p = write(
        "key.json",
        "{\"dof_names\": [\"x\"],\n\"mass\": [[1]],\n\"stifness\": [[1]]}",
    );
    let e = fails(&["modal", &p]);
    assert!(
        e.contains(&format!("{p}:3:")) && e.contains("stifness"),
        "{e}"
    );
    let p = write(
        "type.json",
        "{\"dof_names\": [\"x\"],\n\"mass\": [[\"heavy\"]],\n\"stiffness\": [[1]]}",
    );
    let e = fails(&["modal", &p]);
    assert!(e.contains(&format!("{p}:2:")), "{e}");
    let e = fails(&["modal", "missing.json"]);
    assert!(e.contains("missing.json"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_eight_dof_unbalance_is_the_model_docs() {
    let loaded = rotorgen_cli::model::resolve("eight-dof", None, None).unwrap();
    let from_file = loaded.forcing().unwrap();
    let doc = Forcing::model_doc(1e-4, 5e-5, 0.05, 90.0);
    let spin = rpm_to_rad_s(3000.0);
    let a = forcing_vector(loaded.as_dyn(), &from_file, spin).unwrap();
    let b = forcing_vector(loaded.as_dyn(), &doc, spin).unwrap();
    let c = loaded.unbalance_forcing(spin).unwrap();
    for i in 0..8 {
        assert!((a[i] - b[i]).norm() <= 1e-12 * b[i].norm().max(1.0), "{i}");
        assert!((a[i] - c[i]).norm() <= 1e-12 * c[i].norm().max(1.0), "{i}");
    }
    // Stations with positions, for mode shapes.
    let st = rotorgen::DynMatrices::stations(loaded.as_dyn());
    let z: Vec<Option<f64>> = st.iter().map(|s| s.position).collect();
    assert_eq!(z, vec![Some(0.0), Some(0.4), Some(0.8)]);
}

#[test]
fn report_runs_every_analysis() {
    let dir = tmp_dir("report");
    let out = dir.join("r");
    let summary = ok(&["report", "eight-dof", "--out", out.to_str().unwrap()]);
    for s in [
        "modes at 0 rpm",
        "1X critical speeds: 3719 rpm (planar)",
        "stable over 0 to 30000 rpm",
        "peak unbalance response",
        "AF",
        "SM",
    ] {
        assert!(summary.contains(s), "{s}: {summary}");
    }
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let plots = [
        "rotor",
        "campbell",
        "log_dec",
        "mode_shapes",
        "bode",
        "polar",
        "orbit",
        "time",
    ];
    for p in plots {
        assert!(html.contains(&format!("<figure id=\"{p}\"")), "{p}");
        let svg = std::fs::read_to_string(out.join(format!("{p}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"), "{p}");
    }
    assert!(!html.contains("<script") && !html.contains("<link") && !html.contains("src="));
    let j = json(&std::fs::read_to_string(out.join("results.json")).unwrap());
    for key in [
        "modal",
        "campbell",
        "critical_speeds",
        "stability",
        "unbalance",
        "time",
        "equations",
        "matrices",
        "parameters",
    ] {
        assert!(!j[key].is_null(), "{key}");
    }
    assert_eq!(j["campbell"]["speeds_rpm"].as_array().unwrap().len(), 301);
    assert!(j["stability"]["onset_rpm"].is_null());
    assert!(!j["unbalance"]["peaks"].as_array().unwrap().is_empty());
    // On a matrix file (no equations) and on a model without unbalance.
    let out2 = dir.join("m");
    ok(&["report", MATRIX_FILE, "--out", out2.to_str().unwrap()]);
    let j = json(&std::fs::read_to_string(out2.join("results.json")).unwrap());
    assert!(j["equations"].is_null() && !j["unbalance"].is_null());
    assert!(out2.join("mode_shapes.svg").exists());
    let out3 = dir.join("p");
    let s = ok(&[
        "report",
        "double-pendulum",
        "--json",
        "--out",
        out3.to_str().unwrap(),
    ]);
    let j = json(&s);
    assert!(j["unbalance"].is_null() && !j["time"].is_null());
    let _ = std::fs::remove_dir_all(&dir);
}

/// The 8-DOF model file with its tilts renamed `tx3`, `ty3` (keys kept), plus `extra` lines
/// after `coordinates`.
fn renamed_tilts(extra: &str, keep_gyroscopic: bool) -> String {
    let text = include_str!("../../examples/models/eight_dof.toml");
    let mut out = String::new();
    let mut skip = false;
    for line in text.lines() {
        if line.starts_with("[[") {
            skip = !keep_gyroscopic && line == "[[gyroscopic]]";
        }
        if skip {
            continue;
        }
        let (key, rest) = line.split_at(line.find(" = ").unwrap_or(0));
        out.push_str(key);
        out.push_str(&rest.replace("theta_x", "tx3").replace("theta_y", "ty3"));
        out.push('\n');
        if line.starts_with("coordinates = ") {
            out.push_str(extra);
        }
    }
    out
}

#[test]
fn angle_units_come_from_the_declaration_not_the_names() {
    let dir = tmp_dir("angles");
    let cases = [
        ("gyroscopic", renamed_tilts("", true), "rad"),
        (
            "declared",
            renamed_tilts("angles = [\"tx3\", \"ty3\"]\n", false),
            "rad",
        ),
        ("undeclared", renamed_tilts("", false), "m"),
    ];
    for (name, text, tilt_unit) in cases {
        assert!(text.contains("\"tx3\", \"ty3\"") && !text.contains("dot(theta_x)"));
        let path = dir.join(format!("{name}.toml"));
        std::fs::write(&path, &text).unwrap();
        let path = path.to_str().unwrap();
        let v = json(&ok(&["unbalance", path, "--json"]));
        for d in v["dofs"].as_array().unwrap() {
            let dof = d["dof"].as_str().unwrap();
            let want = if dof.starts_with('t') { tilt_unit } else { "m" };
            assert_eq!(d["unit"], want, "{name}: {dof}");
        }
        let peaks = v["peaks"].as_array().unwrap();
        assert!(
            peaks
                .iter()
                .any(|p| p["dof"] == "tx3" && p["unit"] == tilt_unit)
        );
        let text = ok(&["unbalance", path]);
        let micro = format!("µ{tilt_unit}");
        let tilt_rows: Vec<&str> = text.lines().filter(|l| l.starts_with("tx3 ")).collect();
        assert!(!tilt_rows.is_empty(), "{text}");
        for row in tilt_rows {
            assert!(row.contains(&format!("{micro} ")), "{name}: {row}");
        }
    }
    let bad = dir.join("bad.toml");
    let text = renamed_tilts("angles = [\"tx3\", \"tz3\"]\n", true);
    std::fs::write(&bad, &text).unwrap();
    // The error points at the `angles` line, wherever the file puts it.
    let line = 1 + text
        .lines()
        .position(|l| l.starts_with("angles = "))
        .unwrap();
    let e = fails(&["unbalance", bad.to_str().unwrap()]);
    assert!(
        e.contains(&format!("bad.toml:{line}:"))
            && e.contains("`tz3` is not a declared coordinate"),
        "{e}"
    );
}
