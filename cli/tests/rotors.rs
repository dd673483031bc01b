//! Every command on the station rotors of `examples/rotors/` (a `.toml` with `[[shaft]]`):
//! the numbers equal `rotorgen::analysis` run on `rotorgen::rotor::load_station_path` directly,
//! the default speed range of a rotor with tables is the tables' common range, the unbalance
//! is the file's, `--export` writes a matrix file with the same modes, and the report draws
//! the rotor to scale with its mode shapes along the shaft.
//!
//! The compressor (200 DOFs, about 10 s per modal analysis in a debug build on a busy
//! machine) runs on one or a few speeds; its full sweeps are `#[ignore]`d
//! (`cargo test --release -p rotorgen-cli --test rotors -- --ignored`).

use std::path::{Path, PathBuf};

use rotorgen::analysis::{modal_analysis, rpm_to_rad_s};
use rotorgen::rotor::{Rotor, load_station_path};

mod common;
use common::{fails, ok};

const COMPRESSOR: &str = "../examples/rotors/compressor.toml";
const FAN: &str = "../examples/rotors/fan.toml";
const SEED: &str = "../examples/rotors/eight_dof.toml";

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s:.300}"))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn rotor(path: &str) -> Rotor {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    load_station_path(&p).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-rotors-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The (frequency Hz, log dec) of each mode of a `modal --json`.
fn modes(j: &serde_json::Value) -> Vec<(f64, f64)> {
    j["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| (f(&m["frequency_hz"]), f(&m["log_dec"])))
        .collect()
}

#[test]
fn modal_on_station_files_matches_the_library() {
    for (file, rpm) in [(FAN, 3000.0), (SEED, 10_000.0)] {
        let rpm_text = rpm.to_string();
        let j = json(&ok(&["modal", file, "--speed-rpm", &rpm_text, "--json"]));
        let r = rotor(file);
        let direct = modal_analysis(&r, rpm_to_rad_s(rpm)).unwrap();
        assert_eq!(j["modes"].as_array().unwrap().len(), direct.modes.len());
        assert!(
            direct.modes.len() >= 8,
            "{file}: {} modes",
            direct.modes.len()
        );
        for (k, ((fr, ld), d)) in modes(&j).iter().zip(&direct.modes).enumerate() {
            let want = d.damped_natural_frequency_hz;
            assert!(
                (fr - want).abs() <= 1e-9 * want.max(1.0),
                "{file} mode {k}: {fr} Hz, the library {want} Hz"
            );
            assert!((ld - d.log_dec).abs() <= 1e-9 * d.log_dec.abs().max(1.0));
        }
    }
}

#[test]
fn matrices_are_the_rotors_with_the_bearing_tables_at_speed() {
    let j = json(&ok(&[
        "matrices",
        COMPRESSOR,
        "--speed-rpm",
        "6000",
        "--json",
    ]));
    let dofs: Vec<&str> = j["dofs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_str().unwrap())
        .collect();
    assert_eq!(dofs.len(), 200, "4 DOFs at each of 50 nodes");
    assert_eq!(&dofs[16..20], ["x4", "y4", "theta_x4", "theta_y4"]);
    // The drive-end bearing at node 4 is the only x–y coupling there: K[x4, y4] = kxy(6000 rpm),
    // a table point (3.0e7 N/m), and K[y4, x4] = kyx = -4.9e7 N/m.
    let k = &j["K"];
    assert_eq!(f(&k[16][17]), 3.0e7);
    assert_eq!(f(&k[17][16]), -4.9e7);
    assert_eq!(f(&j["C_b"][16][16]), 2.0e5);
    // Outside the tables' common range: one error line naming the range.
    let e = fails(&["matrices", COMPRESSOR, "--speed-rpm", "2000"]);
    assert!(e.contains("outside"), "{e}");
}

#[test]
fn export_writes_a_matrix_file_with_the_same_modes() {
    let dir = tmp_dir("export");
    let out = dir.join("fan.json");
    let out_text = out.display().to_string();
    ok(&[
        "matrices",
        FAN,
        "--speed-rpm",
        "2500",
        "--export",
        &out_text,
    ]);
    let a = json(&ok(&["modal", FAN, "--speed-rpm", "2500", "--json"]));
    let b = json(&ok(&["modal", &out_text, "--speed-rpm", "2500", "--json"]));
    assert_eq!(modes(&a).len(), modes(&b).len());
    for ((fa, la), (fb, lb)) in modes(&a).iter().zip(&modes(&b)) {
        assert!((fa - fb).abs() <= 1e-9 * fa.max(1.0), "{fa} vs {fb}");
        assert!((la - lb).abs() <= 1e-7 * la.abs().max(1.0), "{la} vs {lb}");
    }
    // The stations (nodes) keep their axial positions.
    let m = json(&std::fs::read_to_string(&out).unwrap());
    let z = m["station_positions"].as_array().unwrap();
    let r = rotor(FAN);
    assert_eq!(z.len(), r.node_count());
    assert_eq!(f(&z[10]), r.node_positions()[10]);
}

#[test]
fn export_of_a_rotor_with_tables_holds_them_at_their_speeds() {
    let dir = tmp_dir("export-tables");
    let out = dir.join("compressor.json");
    let out_text = out.display().to_string();
    ok(&[
        "matrices",
        COMPRESSOR,
        "--speed-rpm",
        "8000",
        "--export",
        &out_text,
    ]);
    let m = json(&std::fs::read_to_string(&out).unwrap());
    // The bearings' 4000, 6000, …, 12 000 rpm and the seals' 5500, 8000, 10 500 rpm (their
    // 3000 and 13 000 rpm lie outside the common range).
    let speeds: Vec<f64> = m["speed_table"]["speeds_rad_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| f(v) * 30.0 / std::f64::consts::PI)
        .collect();
    let want = [4000.0, 5500.0, 6000.0, 8000.0, 10_000.0, 10_500.0, 12_000.0];
    assert_eq!(speeds.len(), want.len(), "{speeds:?}");
    for (s, w) in speeds.iter().zip(want) {
        assert!((s - w).abs() < 1e-9 * w, "{speeds:?}");
    }
    // At a table speed the matrix file's K and C_b are the station file's.
    for rpm in ["6000", "10500"] {
        let a = json(&ok(&["matrices", COMPRESSOR, "--speed-rpm", rpm, "--json"]));
        let b = json(&ok(&["matrices", &out_text, "--speed-rpm", rpm, "--json"]));
        for key in ["M", "C_b", "G", "K"] {
            let (x, y) = (a[key].as_array().unwrap(), b[key].as_array().unwrap());
            assert_eq!(x.len(), 200);
            for (ra, rb) in x.iter().zip(y) {
                for (va, vb) in ra.as_array().unwrap().iter().zip(rb.as_array().unwrap()) {
                    let (va, vb) = (f(va), f(vb));
                    assert!(
                        (va - vb).abs() <= 1e-12 * va.abs().max(1.0),
                        "{key} at {rpm} rpm"
                    );
                }
            }
        }
    }
}

#[test]
fn the_default_speed_range_is_the_tables_common_range() {
    // Two bearings with tables over 1000–5000 and 2000–6000 rpm: common 2000–5000 rpm.
    let text = r#"
name = "Tables"
[[materials]]
name = "steel"
rho = 7850.0
e = 2.1e11
poisson = 0.3
[[shaft]]
n = 0
length = 0.3
od = 0.04
material = "steel"
[[shaft]]
n = 1
length = 0.3
od = 0.04
material = "steel"
[[disks]]
n = 1
m = 8.0
it = 0.02
ip = 0.04
[[bearings]]
n = 0
speeds_rpm = [1000, 3000, 5000]
kxx = [1.0e7, 1.1e7, 1.3e7]
kyy = 1.0e7
cxx = 500.0
cyy = 500.0
[[bearings]]
n = 2
speeds_rpm = [2000, 6000]
kxx = 1.0e7
kyy = [1.0e7, 1.2e7]
cxx = 500.0
cyy = 500.0
interpolation = "linear"
"#;
    let dir = tmp_dir("range");
    let file = dir.join("tables.toml");
    std::fs::write(&file, text).unwrap();
    let file = file.display().to_string();
    let j = json(&ok(&["stability", &file, "--json"]));
    let speeds = j["speeds_rpm"].as_array().unwrap();
    assert!((f(&speeds[0]) - 2000.0).abs() < 1e-6, "{}", speeds[0]);
    assert!((f(&speeds[speeds.len() - 1]) - 5000.0).abs() < 1e-6);
    assert_eq!(speeds.len(), 301);
    // A sweep beyond the range is an error naming it.
    let e = fails(&["campbell", &file, "--speeds", "0:5000:11"]);
    assert!(e.contains("outside"), "{e}");
}

#[test]
fn campbell_critical_and_stability_on_the_fan() {
    let sweep = "0:5000:11";
    let c = json(&ok(&["critical", FAN, "--speeds", sweep, "--json"]));
    let crit = c["critical_speeds"].as_array().unwrap();
    // The overhung wheel's gyroscopic effect splits its mode: the backward branch falls to
    // the 1X line, the forward branch rises to it. An independent Euler–Bernoulli finite-element
    // model of the same rotor (numpy, consistent mass, no shear or shaft gyroscopics; written
    // for this check) puts the crossings at 2243 and 4334 rpm.
    let rpm: Vec<f64> = crit.iter().map(|x| f(&x["rpm"])).collect();
    assert_eq!(rpm.len(), 2, "{rpm:?}");
    for (got, eb) in rpm.iter().zip([2243.0, 4334.0]) {
        assert!((got - eb).abs() < 0.025 * eb, "{got} rpm against {eb} rpm");
    }
    for x in crit {
        let (rpm, hz) = (f(&x["rpm"]), f(&x["frequency_hz"]));
        assert!((hz - rpm / 60.0).abs() < 1e-4 * hz, "{rpm} rpm at {hz} Hz");
    }
    let j = json(&ok(&["campbell", FAN, "--speeds", sweep, "--json"]));
    assert_eq!(j["speeds_rpm"].as_array().unwrap().len(), 11);
    let s = json(&ok(&["stability", FAN, "--speeds", sweep, "--json"]));
    assert_eq!(s["stable"], true);
}

/// Heavy in a debug build (a modal analysis of 200 DOFs per speed).
#[test]
#[ignore]
fn campbell_critical_and_stability_on_the_compressor() {
    let sweep = "4000:12000:17";
    let c = json(&ok(&["critical", COMPRESSOR, "--speeds", sweep, "--json"]));
    let crit = c["critical_speeds"].as_array().unwrap();
    assert!(!crit.is_empty(), "a 1X critical speed in 4000–12000 rpm");
    for x in crit {
        // On the 1X line: the natural frequency equals the running speed.
        let (rpm, hz) = (f(&x["rpm"]), f(&x["frequency_hz"]));
        assert!((4000.0..=12_000.0).contains(&rpm));
        assert!((hz - rpm / 60.0).abs() < 1e-4 * hz, "{rpm} rpm at {hz} Hz");
    }
    let j = json(&ok(&["campbell", COMPRESSOR, "--speeds", sweep, "--json"]));
    assert_eq!(j["speeds_rpm"].as_array().unwrap().len(), 17);
    let s = json(&ok(&["stability", COMPRESSOR, "--speeds", sweep, "--json"]));
    assert!(s["stable"].is_boolean());
}

#[test]
fn unbalance_and_time_use_the_files_unbalance() {
    let j = json(&ok(&[
        "unbalance",
        COMPRESSOR,
        "--speeds",
        "4000:12000:5",
        "--dofs",
        "x19,y19",
        "--json",
    ]));
    let loads = j["forcing"]["loads"].as_array().unwrap();
    assert_eq!(loads.len(), 2);
    assert_eq!(loads[0]["dof_a"], "x19");
    assert_eq!(loads[0]["dof_b"], "y19");
    assert_eq!(f(&loads[0]["magnitude"]), 2.0e-4);
    assert_eq!(loads[1]["dof_a"], "x31");
    assert_eq!(f(&loads[1]["phase_deg"]), 180.0);
    let t = json(&ok(&[
        "time",
        FAN,
        "--speed-rpm",
        "3000",
        "--duration",
        "0.05",
        "--json",
    ]));
    assert_eq!(t["forced"], true);
    let x10 = t["dofs"]
        .as_array()
        .unwrap()
        .iter()
        .position(|d| d == "x10")
        .unwrap();
    assert!(f(&t["max_abs"][x10]) > 0.0, "the fan wheel moves");
}

#[test]
fn symbolic_commands_do_not_apply_to_station_files() {
    for cmd in ["equations", "generated", "params"] {
        let e = fails(&[cmd, FAN]);
        assert!(e.contains("station file"), "{cmd}: {e}");
    }
    let dir = tmp_dir("params");
    let p = dir.join("p.toml");
    std::fs::write(&p, "m = 1.0\n").unwrap();
    let e = fails(&["modal", FAN, "--params", &p.display().to_string()]);
    assert!(e.contains("station file has no parameters"), "{e}");
}

#[test]
fn a_bad_station_file_names_file_line_column_and_key() {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(FAN))
        .unwrap()
        .replacen("material = \"steel\"", "material = \"stel\"", 1);
    let dir = tmp_dir("bad");
    let file = dir.join("fan.toml");
    std::fs::write(&file, text).unwrap();
    let e = fails(&["modal", &file.display().to_string()]);
    assert!(
        e.ends_with(
            "fan.toml:19:12: shaft[0].material: unknown material `stel`; did you mean `steel`?"
        ),
        "{e}"
    );
}

/// The `<rect>` fills of an SVG fragment, counted.
fn count_fill(svg: &str, fill: &str) -> usize {
    svg.matches(&format!("fill=\"{fill}\"")).count()
}

#[test]
fn report_on_the_compressor_draws_the_rotor_and_its_mode_shapes_along_the_shaft() {
    let dir = tmp_dir("report");
    let out = dir.join("compressor");
    // One speed keeps the 200-DOF report quick in a debug build.
    let text = ok(&[
        "report",
        COMPRESSOR,
        "--speeds",
        "8000:8000:1",
        "--out",
        &out.display().to_string(),
    ]);
    assert!(text.contains("(Compressor, 200 DOFs)"), "{text}");
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let start = html
        .find("<figure id=\"rotor\"")
        .expect("the rotor drawing");
    let end = start + html[start..].find("</figure>").unwrap();
    let drawing = &html[start..end];
    // 49 elements with two walls each (core), and the 14 hub and piston layers.
    assert_eq!(
        count_fill(drawing, "#969696"),
        2 * 49 + 1,
        "core walls + key swatch"
    );
    assert_eq!(
        count_fill(drawing, "#CDCDCD"),
        2 * 14 + 1,
        "layer walls + key swatch"
    );
    for label in [
        "Compressor: 50 nodes",
        "drive-end bearing",
        "non-drive-end bearing",
        "interstage seal 1-2",
        "balance piston seal",
        "21.5 kg",
    ] {
        assert!(drawing.contains(label), "the drawing lacks `{label}`");
    }
    assert!(html.contains("Mode shapes along the shaft at 8000 rpm"));
    assert!(html.contains("along the shaft: between the nodes the elements' shape functions"));
    // 200 DOFs: the page points to results.json instead of four 200 × 200 tables.
    assert!(html.contains("M, C_b, G and K are 200 × 200"));
    let r = json(&std::fs::read_to_string(out.join("results.json")).unwrap());
    assert_eq!(f(&r["speeds"]["start_rpm"]), 8000.0);
    assert!(
        r["plots"]
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p == "rotor.svg")
    );
    assert!(out.join("rotor.svg").exists() && out.join("mode_shapes.svg").exists());
}

#[test]
fn report_on_the_fan_and_the_seed_rotor() {
    let dir = tmp_dir("report-small");
    for (file, name, speeds) in [
        (FAN, "OverhungFan", "0:5000:21"),
        (SEED, "EightDofStations", "0:30000:61"),
    ] {
        let out = dir.join(name);
        let out_text = out.display().to_string();
        let text = ok(&["report", file, "--speeds", speeds, "--out", &out_text]);
        assert!(text.contains(name), "{text}");
        let html = std::fs::read_to_string(out.join("index.html")).unwrap();
        assert!(html.contains("<figure id=\"rotor\""), "{file}: drawing");
        assert!(html.contains("Mode shapes along the shaft"), "{file}");
        assert!(html.contains("peak unbalance response"), "{file}");
    }
}
