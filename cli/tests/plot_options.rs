//! The plot options of the commands, and speeds in JSON without rounding noise.

mod common;
use common::{fails, ok};

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotorgen-plotopt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn campbell_max_frequency() {
    let p = tmp("c.svg");
    let path = p.to_str().unwrap();
    ok(&[
        "campbell",
        "jeffcott",
        "--speeds",
        "0:3000:31",
        "--svg",
        path,
        "--max-frequency",
        "200",
    ]);
    let svg = std::fs::read_to_string(&p).unwrap();
    assert!(svg.contains("\n200\n</text>"), "the axis reaches 200 Hz");
    let e = fails(&[
        "campbell",
        "jeffcott",
        "--svg",
        path,
        "--max-frequency",
        "0",
    ]);
    assert!(
        e.contains("--max-frequency 0: must be a positive number of Hz"),
        "{e}"
    );
}

#[test]
fn unbalance_log_amplitude_marks_criticals_and_operating_range() {
    let p = tmp("u.svg");
    let path = p.to_str().unwrap();
    ok(&[
        "unbalance",
        "eight-dof",
        "--speeds",
        "0:30000:121",
        "--svg",
        path,
        "--log-amplitude",
    ]);
    let svg = std::fs::read_to_string(&p).unwrap();
    assert!(svg.contains("0-peak, log)"));
    assert!(svg.contains("critical speed") && svg.contains("operating range"));
    ok(&[
        "unbalance",
        "eight-dof",
        "--speeds",
        "0:30000:121",
        "--svg",
        path,
    ]);
    let svg = std::fs::read_to_string(&p).unwrap();
    assert!(svg.contains("(µm, 0-peak)"));
}

#[test]
fn json_speeds_keep_the_round_numbers_given() {
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "unbalance",
        "jeffcott",
        "--speeds",
        "0:3000:31",
        "--json",
    ]))
    .unwrap();
    let s = j["speeds_rpm"].as_array().unwrap();
    assert_eq!(s.len(), 31);
    for (i, v) in s.iter().enumerate() {
        assert_eq!(v.as_f64().unwrap(), 100.0 * i as f64, "{v}");
    }
    let j: serde_json::Value = serde_json::from_str(&ok(&[
        "campbell",
        "eight-dof",
        "--speeds",
        "0:30000:301",
        "--json",
    ]))
    .unwrap();
    let s = j["speeds_rpm"].as_array().unwrap();
    for (i, v) in s.iter().enumerate() {
        assert_eq!(v.as_f64().unwrap(), 100.0 * i as f64, "{v}");
    }
}

#[test]
fn the_time_header_writes_the_step_without_trailing_zeros_and_the_table_units() {
    let text = ok(&[
        "time",
        "eight-dof",
        "--speed-rpm",
        "3000",
        "--duration",
        "0.1",
    ]);
    assert!(
        text.contains("time response at 3000 rpm, 0.1 s in 2000 steps of 5e-5 s"),
        "{text}"
    );
    // The table's unit column: metres for a displacement, radians for a declared angle.
    let unit = |dof: &str| {
        let row = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(dof))
            .unwrap_or_else(|| panic!("no row {dof}: {text}"));
        row.split_whitespace().nth(1).unwrap().to_string()
    };
    assert!(text.contains("dof      unit    max |q|"), "{text}");
    assert_eq!(unit("x2"), "m");
    assert_eq!(unit("theta_x"), "rad");
}
