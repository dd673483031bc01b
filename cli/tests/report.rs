//! `rotorgen report` on a model file whose description and parameters hold `<` and `&`, and
//! whose K has a column of 920388 and 1.2876e7: the page escapes the text, every table
//! column prints its numbers in one format, `results.json` reads back into the typed
//! report, and both state the version and the date.

use std::path::PathBuf;

use rotorgen_cli::commands::report::Report;

mod common;
use common::ok;

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-report-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A Jeffcott rotor with a stiffness coupling (K = [[k, kc], [kc, k2]]) and text that
/// needs escaping.
const MODEL: &str = r#"
name = "Escaped"
description = "a <b>bold</b> & <script>alert(1)</script> rotor"
coordinates = ["x", "y"]
spin = "omega"
kinetic = "0.5 * m * (dot(x).powi(2) + dot(y).powi(2))"
potential = "0.5 * k * x.powi(2) + 0.5 * k2 * y.powi(2) + kc * x * y"

[parameters]
m = { value = 10.0, unit = "kg", description = "mass <m> & more" }
k = { value = 1.2876e7, unit = "N/m", description = "stiffness x" }
k2 = { value = 2.0e7, unit = "N/m", description = "stiffness y" }
kc = { value = 920388.0, unit = "N/m", description = "coupling" }
c = { value = 100.0, unit = "N s/m", description = "damping" }

[parameters.unbalance]
static = { value = 1.0e-4, unit = "kg m", description = "U" }

[forces]
x = "-c * dot(x)"
y = "-c * dot(y)"

[[unbalance]]
x = "x"
y = "y"
amount = "unbalance.static"

[[stations]]
x = "x"
y = "y"
"#;

/// The cells of every `<table class="...">` of the page: (class, rows of cells).
fn tables(html: &str) -> Vec<(String, Vec<Vec<String>>)> {
    let mut out = Vec::new();
    for t in html.split("<table class=\"").skip(1) {
        let class = t[..t.find('"').unwrap()].to_string();
        let body = &t[t.find("<tbody>").unwrap()..t.find("</table>").unwrap()];
        let rows = body
            .split("<tr>")
            .skip(1)
            .map(|r| {
                r.split("<td>")
                    .skip(1)
                    .map(|c| c[..c.find("</td>").unwrap()].to_string())
                    .collect()
            })
            .collect();
        out.push((class, rows));
    }
    out
}

/// The format of a printed number: `e` for scientific, else its number of decimals; None
/// for a word, an exact `0` or a non-number.
fn format_of(cell: &str) -> Option<String> {
    let n = cell.split(' ').next().unwrap_or("");
    if n == "0" || n.parse::<f64>().is_err() {
        return None;
    }
    Some(match n.split_once('.') {
        _ if n.contains('e') => "e".to_string(),
        Some((_, d)) => d.len().to_string(),
        None => "0".to_string(),
    })
}

#[test]
fn the_report_escapes_text_prints_one_format_per_column_and_reads_back() {
    let dir = tmp_dir("escaped");
    let file = dir.join("escaped.toml");
    std::fs::write(&file, MODEL).unwrap();
    let out = dir.join("out");
    let text = ok(&[
        "report",
        file.to_str().unwrap(),
        "--speeds",
        "0:15000:31",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(text.contains("peak unbalance response"), "{text}");
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(
        html.contains(
            "a &lt;b&gt;bold&lt;/b&gt; &amp; &lt;script&gt;alert(1)&lt;/script&gt; rotor"
        )
    );
    assert!(html.contains("mass &lt;m&gt; &amp; more"));
    assert!(!html.contains("<b>") && !html.contains("<script"));

    // One number format per column, in every table; K's first column is 1.2876e7 and
    // 920388, both scientific.
    let tables = tables(&html);
    for class in ["params", "matrix", "modes", "critical", "forcing", "peaks"] {
        assert!(tables.iter().any(|(c, _)| c == class), "no `{class}` table");
    }
    for (class, rows) in &tables {
        for j in 0..rows.first().map_or(0, Vec::len) {
            let mut formats: Vec<String> = rows.iter().filter_map(|r| format_of(&r[j])).collect();
            formats.dedup();
            assert!(
                formats.len() <= 1,
                "`{class}` column {j}: {formats:?} in {rows:?}"
            );
        }
    }
    let k = tables.iter().filter(|(c, _)| c == "matrix").nth(3).unwrap();
    assert_eq!(k.1[0][1], "1.2876e7");
    assert_eq!(k.1[1][1], "9.2039e5");

    // results.json is the typed report, field for field.
    let results = std::fs::read_to_string(out.join("results.json")).unwrap();
    let r: Report = serde_json::from_str(&results).expect("results.json reads as a Report");
    let again: serde_json::Value = serde_json::to_value(&r).unwrap();
    let first: serde_json::Value = serde_json::from_str(&results).unwrap();
    assert_eq!(again, first);
    assert_eq!(
        r.description,
        "a <b>bold</b> & <script>alert(1)</script> rotor"
    );
    assert_eq!(r.matrices.stiffness[0], vec![1.2876e7, 920388.0]);
    assert_eq!(r.plots.len(), r.page.figures.len());
    // The version and the date (UTC), on the page and in results.json.
    assert_eq!(r.version, env!("CARGO_PKG_VERSION"));
    assert_eq!(r.date.len(), 10, "{}", r.date);
    assert!(html.contains(&format!("rotorgen {}, {} (UTC)", r.version, r.date)));
    let _ = std::fs::remove_dir_all(&dir);
}
