//! The `rotorgen` binary: every command on a built-in, a model file; and every kind of bad
//! input gives a one-line located error with a non-zero exit status, never a panic.

use std::path::PathBuf;

mod common;
use common::{fails, ok, rotorgen};

fn tmp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorgen-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

const OSC: &str = "coordinates = [\"x\"]\nkinetic = \"0.5 * m * dot(x).powi(2)\"\npotential = \"0.5 * k * x * x\"\n[parameters]\nm = 1.0\nk = 4.0\n";

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s}"))
}

#[test]
fn models_lists_every_builtin() {
    let text = ok(&["models"]);
    for name in [
        "eight-dof",
        "eight-dof-euler",
        "eight-dof-newton",
        "jeffcott",
        "double-pendulum",
        "chain",
    ] {
        assert!(text.contains(name), "{name}");
    }
    let j = json(&ok(&["models", "--json"]));
    assert_eq!(j["models"].as_array().unwrap().len(), 6);
    assert_eq!(j["models"][0]["coordinates"][4], "theta_x");
}

#[test]
fn matrices_json_contract() {
    let j = json(&ok(&[
        "matrices",
        "eight-dof",
        "--speed-rpm",
        "3000",
        "--json",
    ]));
    assert_eq!(j["dofs"].as_array().unwrap().len(), 8);
    for key in ["M", "C_b", "G", "K", "C"] {
        assert_eq!(j[key].as_array().unwrap().len(), 8, "{key}");
        assert_eq!(j[key][0].as_array().unwrap().len(), 8, "{key}");
    }
    let omega = 3000.0 * std::f64::consts::PI / 30.0;
    let c45 = j["C"][4][5].as_f64().unwrap();
    assert!((c45 - 0.3375 * omega).abs() < 1e-9, "{c45}");
    assert_eq!(j["M"][2][2], 30.0);
    // The same for a model file, and the built-in equals its file.
    let f = json(&ok(&[
        "matrices",
        "../examples/models/eight_dof.toml",
        "--speed-rpm",
        "3000",
        "--json",
    ]));
    assert_eq!(f["K"], j["K"]);
    assert_eq!(f["C"], j["C"]);
}

#[test]
fn params_prints_a_file_that_reads_back() {
    let text = ok(&["params", "eight-dof"]);
    for key in [
        "m1 = 5.0",
        "ei = 61359.23151542566",
        "[bearing1]",
        "[bearing2]",
        "[unbalance]",
        "static = 0.0001",
        "couple_spacing = 0.05",
        "phase_deg = 90.0",
        "kxy = 2000000.0",
    ] {
        assert!(text.contains(key), "{key} missing in\n{text}");
    }
    assert!(text.contains("# kg"), "units are commented");
    let p = tmp("defaults.toml", &text);
    let again = ok(&["params", "eight-dof", "--params", p.to_str().unwrap()]);
    assert_eq!(again, text);
    // An override changes the matrices.
    let p = tmp("override.toml", "m2 = 40.0\n[bearing1]\nkxx = 2e7\n");
    let j = json(&ok(&[
        "matrices",
        "eight-dof",
        "--params",
        p.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(j["M"][2][2], 40.0);
    let k = 3.0 * 61359.23151542566 / 0.4f64.powi(3);
    assert!((j["K"][0][0].as_f64().unwrap() - (k + 2e7)).abs() < 1e-6);
    let j = json(&ok(&["params", "eight-dof", "--json"]));
    assert_eq!(j["parameters"][0]["key"], "m1");
    assert_eq!(j["parameters"][0]["unit"], "kg");
}

#[test]
fn equations_text_latex_json() {
    let text = ok(&["equations", "eight-dof"]);
    assert!(text.contains("3*ei/l^3 *"), "{text}");
    let latex = ok(&["equations", "eight-dof", "--format", "latex"]);
    assert!(latex.contains("\\begin{pmatrix}"));
    let j = json(&ok(&[
        "equations",
        "../examples/models/jeffcott.toml",
        "--json",
    ]));
    assert_eq!(j["M"]["entries"][0]["text"], "m");
    assert_eq!(j["K"]["entries"][1]["row"], "y");
}

#[test]
fn element_prints_the_derived_timoshenko_matrices() {
    let text = ok(&["element"]);
    assert!(text.contains("theta_x = -dy/dz"), "{text}");
    assert!(text.contains("K = 6*ei/(l^2*(1 + phi)^2) *"), "{text}");
    assert!(text.contains("G = rho_ip/(10*(1 + phi)^2) *"), "{text}");
    assert!(text.contains("13*l*rho_a/(35*(1 + phi)^2)"), "{text}");
    let latex = ok(&["element", "--latex"]);
    assert!(latex.starts_with("M = \\begin{pmatrix}"), "{latex}");
    assert!(latex.contains("\\left(1 + \\phi\\right)^{2}"), "{latex}");
    let j = json(&ok(&["element", "--json"]));
    assert_eq!(j["dofs"][2], "theta_x0");
    assert_eq!(j["parameters"][5], "phi");
    for m in ["M", "G", "K"] {
        assert_eq!(j[m]["entries"].as_array().unwrap().len(), 32, "{m}");
    }
    // K[x0, x0] = 12 EI (1 + Φ)/(L³ (1 + Φ)²), in canonical form.
    let k00 = &j["K"]["entries"][0];
    assert_eq!(
        (k00["row"].as_str(), k00["col"].as_str()),
        (Some("x0"), Some("x0"))
    );
    assert_eq!(
        k00["text"],
        "12*l^-3*ei*phi*1/(1 + phi)^2 + 12*l^-3*ei*1/(1 + phi)^2"
    );
}

#[test]
fn generated_for_builtin_and_file() {
    assert!(
        ok(&["generated", "eight-dof"]).contains("impl ::rotorgen::LinearModel<8> for EightDof")
    );
    let src = ok(&["generated", "../examples/models/jeffcott.toml"]);
    assert!(src.contains("pub struct Jeffcott"));
    assert!(src.contains("impl ::rotorgen::LinearModel<2> for Jeffcott"));
    let j = json(&ok(&["generated", "chain:3", "--json"]));
    assert!(j["source"].as_str().unwrap().contains("LinearModel<12>"));
}

#[test]
fn chain_takes_its_station_count() {
    let j = json(&ok(&["matrices", "chain", "--stations", "3", "--json"]));
    assert_eq!(j["dofs"].as_array().unwrap().len(), 12);
    let j = json(&ok(&["matrices", "chain:4", "--json"]));
    assert_eq!(j["dofs"].as_array().unwrap().len(), 16);
    let e = fails(&["matrices", "chain:1"]);
    assert!(e.contains("between 2 and"), "{e}");
    let e = fails(&["matrices", "chain:x"]);
    assert!(e.contains("must be an integer"), "{e}");
}

#[test]
fn unknown_model_lists_the_known_ones() {
    let e = fails(&["matrices", "eigth-dof"]);
    assert!(e.contains("unknown model `eigth-dof`"), "{e}");
    assert!(e.contains("eight-dof, eight-dof-euler"), "{e}");
    let e = fails(&["matrices", "missing.toml"]);
    assert!(
        e.starts_with("error: missing.toml: cannot read the file"),
        "{e}"
    );
}

#[test]
fn bad_model_files_name_file_line_column_and_key() {
    let cases: &[(&str, &str, &str)] = &[
        // (replace, with, expected fragment after `file:`)
        (
            "0.5 * k",
            "0.5 * kk",
            ":3:20: potential: unknown symbol `kk`",
        ),
        (
            "x * x",
            "x ^ 2",
            ":3:26: potential: cannot parse the expression: unsupported operator `^`",
        ),
        (
            "dot(x).powi(2)",
            "dot(x).powi(3)",
            ":2:12: kinetic: the kinetic energy is not quadratic",
        ),
        (
            "kinetic =",
            "kinetik =",
            ":2:1: kinetik: unknown key `kinetik`; did you mean `kinetic`?",
        ),
        (
            "m = 1.0",
            "m = \"one\"",
            ":5:5: parameters.m: expected a number",
        ),
        (
            "m = 1.0",
            "m = inf",
            ":5:5: parameters.m: the value `inf` is not a finite number",
        ),
        (
            "m = 1.0",
            "m = 0.0",
            ":5:5: parameters.m: parameter `m` is a mass or inertia and must be positive",
        ),
        ("[parameters]", "[parameters", ":4:"),
    ];
    for (from, to, want) in cases {
        let p = tmp("bad.toml", &OSC.replace(from, to));
        let e = fails(&["matrices", p.to_str().unwrap()]);
        assert!(e.contains(&format!("bad.toml{want}")), "{from} → {to}: {e}");
    }
}

#[test]
fn bad_parameter_files_name_file_line_and_key() {
    let cases: &[(&str, &str)] = &[
        (
            "m1 = 5.0\nm4 = 1.0\n",
            "p.toml:2:1: m4: unknown parameter `m4`; did you mean `m1`?",
        ),
        (
            "[bearing1]\nkxz = 1.0\n",
            "p.toml:2:1: bearing1.kxz: unknown parameter `bearing1.kxz`; did you mean `bearing1.kxx`?",
        ),
        (
            "[unbalance]\nstatik = 1.0\n",
            "did you mean `unbalance.static`?",
        ),
        (
            "m1 = \"heavy\"\n",
            "p.toml:1:6: m1: expected a number, found a string",
        ),
        (
            "l = nan\n",
            "p.toml:1:5: l: the value `nan` is not a finite number",
        ),
        (
            "m2 = -3.0\n",
            "p.toml:1:6: m2: parameter `m2` is a mass or inertia and must be positive",
        ),
        (
            "l = 0\n",
            "p.toml:1:5: l: parameter `l` appears in a denominator and must be nonzero",
        ),
        ("m1 = = 3\n", "p.toml:1:"),
    ];
    for (text, want) in cases {
        let p = tmp("p.toml", text);
        let e = fails(&["matrices", "eight-dof", "--params", p.to_str().unwrap()]);
        assert!(e.contains(want), "{text:?}: {e}");
    }
}

#[test]
fn bad_numbers_on_the_command_line() {
    let e = fails(&["matrices", "eight-dof", "--speed-rpm", "inf"]);
    assert!(e.contains("finite"), "{e}");
    // clap's own usage errors exit with 2.
    let o = rotorgen(&["matrices", "eight-dof", "--speed-rpm", "fast"]);
    assert_eq!(o.code, 2);
    assert!(!o.stderr.contains("panicked"));
}

#[test]
fn report_writes_the_page_and_results() {
    let dir = std::env::temp_dir().join(format!("rotorgen-report-{}", std::process::id()));
    let summary = ok(&[
        "report",
        "../examples/models/jeffcott.toml",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(summary.contains("index.html"), "{summary}");
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.contains("<svg") && html.contains("Equations of motion"));
    assert!(
        !html.contains("<script") && !html.contains("<link"),
        "self-contained"
    );
    let j = json(&std::fs::read_to_string(dir.join("results.json")).unwrap());
    assert_eq!(j["dofs"][0], "x");
    assert_eq!(j["matrices"]["K"][0][0], 1.0e6);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn version_and_shell_completions() {
    let v = ok(&["--version"]);
    assert_eq!(v.trim(), format!("rotorgen {}", env!("CARGO_PKG_VERSION")));
    let bash = ok(&["completions", "bash"]);
    assert!(bash.contains("_rotorgen()"), "{bash}");
    assert!(bash.contains("complete -F _rotorgen"), "{bash}");
    for sub in ["report", "campbell", "generated", "completions"] {
        assert!(bash.contains(sub), "{sub}");
    }
    assert!(ok(&["completions", "zsh"]).contains("#compdef rotorgen"));
    let o = rotorgen(&["completions", "tcsh"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(o.stderr.contains("invalid value 'tcsh'"), "{}", o.stderr);
}

#[test]
fn default_speeds_come_from_the_declared_range() {
    // the 8-DOF rotor declares 0 to 30 000 rpm in every form: macro built-in, model file,
    // station file, matrix file
    for model in [
        "eight-dof",
        "../examples/models/eight_dof.toml",
        "../examples/rotors/eight_dof.toml",
        "../examples/models/eight_dof_matrices.json",
    ] {
        let text = ok(&["campbell", model]);
        assert!(text.contains("from 0 to 30000 rpm"), "{model}: {text}");
    }
    // a model file without a declared range: from its modes
    let p = tmp("osc_range.toml", OSC);
    let text = ok(&["campbell", p.to_str().unwrap()]);
    assert!(!text.contains("to 30000 rpm"), "{text}");
    let declared = tmp(
        "osc_declared.toml",
        &format!("speed_range_rpm = [100, 700]\n{OSC}"),
    );
    let text = ok(&["campbell", declared.to_str().unwrap()]);
    assert!(text.contains("from 100 to 700 rpm"), "{text}");
}
