//! A model file's `[[cross_coupling]]` and `[level1]`: read with the station file's reader,
//! resolved on the model's stations, and located errors for bad entries.

use rotorgen::analysis::level1::{Level1Options, level1, sites_at};
use rotorgen::analysis::rpm_to_rad_s;
use rotorgen::file_model::load_model;

/// Two masses on a shaft spring between two bearings, stations `drive` and `disk`.
const BASE: &str = r#"
coordinates = ["x1", "y1", "x2", "y2"]
spin = "omega"
operating_range_rpm = [0, 6000]
kinetic = "0.5 * m1 * (dot(x1).powi(2) + dot(y1).powi(2)) + 0.5 * m2 * (dot(x2).powi(2) + dot(y2).powi(2))"
potential = "0.5 * ks * ((x2 - x1).powi(2) + (y2 - y1).powi(2))"

[parameters]
m1 = 20.0
m2 = 40.0
ks = 4.0e6

[[bearings]]
name = "b1"
x = "x1"
y = "y1"
kxx = 2.0e7
kxy = -2.0e5
kyx = 2.0e5
kyy = 2.0e7
cxx = 4.0e3
cyy = 4.0e3

[[bearings]]
name = "b2"
x = "x2"
y = "y2"
kxx = 1.0e6
kyy = 1.0e6
cxx = 1.0e2
cyy = 1.0e2

[[stations]]
name = "drive"
x = "x1"
y = "y1"

[[stations]]
name = "disk"
x = "x2"
y = "y2"
"#;

const COUPLING: &str = r#"
[[cross_coupling]]
station = "disk"
weight = 3.0

[[cross_coupling]]
station = "x1"
weight = 1.0

[level1]
qa = 2.0e4
speed_rpm = 5000
"#;

fn text(coupling: &str) -> String {
    format!("{BASE}{coupling}")
}

fn error(coupling: &str) -> String {
    match load_model("m.toml", &text(coupling)) {
        Ok(_) => panic!("loads:\n{coupling}"),
        Err(e) => e.to_string(),
    }
}

/// Line and column (1-based) of the first occurrence of `what` in the file of `coupling`.
fn at(coupling: &str, what: &str) -> String {
    let t = text(coupling);
    let offset = t.find(what).unwrap_or_else(|| panic!("no `{what}`"));
    let line = t[..offset].matches('\n').count() + 1;
    let col = offset - t[..offset].rfind('\n').map_or(0, |i| i + 1) + 1;
    format!("m.toml:{line}:{col}:")
}

#[test]
fn the_entries_name_stations_and_the_level1_table_gives_speed_and_qa() {
    let m = load_model("m.toml", &text(COUPLING)).unwrap();
    let sites: Vec<(&str, usize, usize, f64)> = m
        .cross_coupling_sites()
        .iter()
        .map(|s| (s.station.as_str(), s.x, s.y, s.weight))
        .collect();
    assert_eq!(sites, [("disk", 2, 3, 3.0), ("x1", 0, 1, 1.0)]);
    assert_eq!(m.level1_speed_rpm(), Some(5000.0));
    assert_eq!(m.level1_qa(), Some(2.0e4));
    // Without `speed_rpm`: the top of the operating range; without weights: equal shares.
    let plain = COUPLING
        .replace("weight = 3.0\n", "")
        .replace("weight = 1.0\n", "")
        .replace("speed_rpm = 5000\n", "");
    let m = load_model("m.toml", &text(&plain)).unwrap();
    assert_eq!(m.level1_speed_rpm(), Some(6000.0));
    let weights: Vec<f64> = m.cross_coupling_sites().iter().map(|s| s.weight).collect();
    assert_eq!(weights, [1.0, 1.0]);
    // A file without the tables declares nothing, not even the speed of its operating range.
    let none = load_model("m.toml", BASE).unwrap();
    assert!(none.cross_coupling_sites().is_empty());
    assert_eq!((none.level1_qa(), none.level1_speed_rpm()), (None, None));
}

/// The declared sites give the analysis that the same stations and weights named directly
/// give (`sites_at`, the route of `--at`).
#[test]
fn the_declared_sites_give_the_analysis_of_the_named_stations() {
    let m = load_model("m.toml", &text(COUPLING)).unwrap();
    let spin = rpm_to_rad_s(5000.0);
    let opts = |sites| Level1Options {
        spin,
        sites,
        q_a: Some(2.0e4),
        q_max: 1.0e10,
    };
    let declared = level1(&m, &opts(m.cross_coupling_sites().to_vec())).unwrap();
    let mut named = sites_at(&m, &["disk", "x1"], |_| 1.0).unwrap();
    named[0].weight = 3.0;
    let direct = level1(&m, &opts(named)).unwrap();
    assert_eq!(declared.threshold, direct.threshold);
    assert!(declared.threshold.is_some());
    // Another share of Q: another threshold (the weights are not ignored).
    let equal = level1(&m, &opts(sites_at(&m, &["disk", "x1"], |_| 1.0).unwrap())).unwrap();
    let (a, b) = (declared.threshold.unwrap(), equal.threshold.unwrap());
    assert!((a - b).abs() > 1e-3 * a, "{a} vs {b}");
}

#[test]
fn bad_entries_are_located_errors() {
    let unknown = COUPLING.replace("station = \"disk\"", "station = \"disc\"");
    let e = error(&unknown);
    assert!(
        e.starts_with(&format!(
            "{} cross_coupling[0].station: no station `disc`",
            at(&unknown, "\"disc\"")
        )),
        "{e}"
    );
    assert!(e.contains("drive, disk"), "{e}");
    let negative = COUPLING.replace("weight = 3.0", "weight = -3.0");
    let e = error(&negative);
    assert!(
        e.starts_with(&format!(
            "{} cross_coupling[0].weight: ",
            at(&negative, "-3.0")
        )),
        "{e}"
    );
    assert!(e.contains("positive"), "{e}");
    let some = COUPLING.replace("weight = 1.0\n", "");
    let e = error(&some);
    assert!(
        e.contains(
            "cross_coupling[1]: give `weight` on every `[[cross_coupling]]` entry or on none"
        ),
        "{e}"
    );
    let twice = COUPLING.replace("station = \"x1\"", "station = \"x2\"");
    let e = error(&twice);
    assert!(
        e.starts_with(&format!(
            "{} cross_coupling[1].station: ",
            at(&twice, "\"x2\"\nweight")
        )),
        "{e}"
    );
    assert!(e.contains("already carries cross-coupling"), "{e}");
    let alone = "\n[level1]\nqa = 1.0e4\n";
    let e = error(alone);
    assert!(e.contains("`[level1]` needs `[[cross_coupling]]`"), "{e}");
    let qa = COUPLING.replace("qa = 2.0e4", "qa = 0.0");
    let e = error(&qa);
    assert!(
        e.starts_with(&format!("{} level1.qa: ", at(&qa, "0.0\nspeed_rpm"))),
        "{e}"
    );
    let key = COUPLING.replace("weight = 3.0", "wieght = 3.0");
    let e = error(&key);
    assert!(e.contains("wieght"), "{e}");
}
