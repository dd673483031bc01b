//! Plain-text tables and number formatting for the human output.

use std::fmt::Write;

use rotorgen::analysis::WhirlDirection;

/// A table with a header row, columns aligned (numbers right, text left).
pub fn table(headers: &[&str], rows: &[Vec<String>]) -> String {
    let n = headers.len();
    let mut width: Vec<usize> = headers.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (i, c) in r.iter().enumerate().take(n) {
            width[i] = width[i].max(c.chars().count());
        }
    }
    let numeric: Vec<bool> = (0..n)
        .map(|i| {
            !rows.is_empty()
                && rows.iter().all(|r| {
                    r.get(i)
                        .is_some_and(|c| c.parse::<f64>().is_ok() || c == "-" || c.is_empty())
                })
        })
        .collect();
    let mut out = String::new();
    let line = |out: &mut String, cells: &mut dyn Iterator<Item = &str>| {
        let mut s = String::new();
        for (i, c) in cells.enumerate().take(n) {
            if i > 0 {
                s.push_str("  ");
            }
            let pad = width[i].saturating_sub(c.chars().count());
            if numeric[i] {
                s.push_str(&" ".repeat(pad));
                s.push_str(c);
            } else {
                s.push_str(c);
                s.push_str(&" ".repeat(pad));
            }
        }
        let _ = writeln!(out, "{}", s.trim_end());
    };
    line(&mut out, &mut headers.iter().copied());
    let rule: Vec<String> = width.iter().map(|w| "-".repeat(*w)).collect();
    line(&mut out, &mut rule.iter().map(String::as_str));
    for r in rows {
        line(&mut out, &mut r.iter().map(String::as_str));
    }
    out
}

/// A number in 4 significant digits, scientific when very large or small.
pub fn num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if !(1e-3..1e6).contains(&x.abs()) {
        format!("{x:.4e}")
    } else {
        let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    }
}

/// `x` with `decimals` decimals, never `-0.000` (a value that rounds to zero is `0.000`).
pub fn fixed(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// The cells of one column in one number format: scientific (4 decimals) for every cell when
/// any non-zero value needs it (|x| ≥ 1e6 or < 1e-3), else [`num`].
pub fn column(values: &[f64]) -> Vec<String> {
    let sci = values
        .iter()
        .any(|x| *x != 0.0 && !(1e-3..1e6).contains(&x.abs()));
    values
        .iter()
        .map(|&x| {
            if sci && x != 0.0 {
                format!("{x:.4e}")
            } else {
                num(x)
            }
        })
        .collect()
}

/// A dense matrix as aligned rows, each column in one number format ([`column`]).
pub fn matrix(m: &nalgebra::DMatrix<f64>, labels: &[String]) -> String {
    let headers: Vec<&str> = std::iter::once("")
        .chain(labels.iter().map(String::as_str))
        .collect();
    let columns: Vec<Vec<String>> = (0..m.ncols())
        .map(|j| column(&m.column(j).iter().copied().collect::<Vec<_>>()))
        .collect();
    let rows: Vec<Vec<String>> = (0..m.nrows())
        .map(|i| {
            std::iter::once(labels.get(i).cloned().unwrap_or_default())
                .chain(columns.iter().map(|c| c[i].clone()))
                .collect()
        })
        .collect();
    table(&headers, &rows)
}

/// Rows of a matrix as nested vectors (the JSON form: a list of rows).
pub fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// Reads a number that serde_json wrote as `null` (it writes NaN and infinities so) back as
/// NaN: for fields that may hold no finite value (`#[serde(deserialize_with)]`).
pub fn f64_or_nan<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(<Option<f64> as serde::Deserialize>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Pretty JSON with a trailing newline.
pub fn json(v: &impl serde::Serialize) -> String {
    let mut s =
        serde_json::to_string_pretty(v).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
    s.push('\n');
    s
}

/// The key order of a matrix file (other keys follow, alphabetically).
const KEY_ORDER: [&str; 13] = [
    "dof_names",
    "station_positions",
    "mass",
    "damping",
    "gyroscopic",
    "stiffness",
    "speed_table",
    "unbalance",
    "dof_a",
    "dof_b",
    "magnitude",
    "phase_deg",
    "scaling",
];

/// Pretty JSON with every array of numbers or strings (a matrix row, the DOF names) on one
/// line, the keys of a matrix file in their documented order, and a trailing newline: a
/// matrix reads as a matrix.
pub fn json_rows(v: &serde_json::Value) -> String {
    fn go(v: &serde_json::Value, indent: usize, out: &mut String) {
        use serde_json::Value;
        let pad = |n: usize| "  ".repeat(n);
        match v {
            Value::Array(a) if a.iter().all(|x| x.is_number() || x.is_string()) => {
                let items: Vec<String> = a.iter().map(|x| x.to_string()).collect();
                out.push('[');
                out.push_str(&items.join(", "));
                out.push(']');
            }
            Value::Array(a) => {
                out.push_str("[\n");
                for (i, x) in a.iter().enumerate() {
                    out.push_str(&pad(indent + 1));
                    go(x, indent + 1, out);
                    out.push_str(if i + 1 < a.len() { ",\n" } else { "\n" });
                }
                out.push_str(&pad(indent));
                out.push(']');
            }
            Value::Object(m) => {
                out.push_str("{\n");
                let mut keys: Vec<(&String, &Value)> = m.iter().collect();
                keys.sort_by_key(|(k, _)| {
                    (
                        KEY_ORDER
                            .iter()
                            .position(|o| o == k)
                            .unwrap_or(KEY_ORDER.len()),
                        k.as_str(),
                    )
                });
                for (i, (k, x)) in keys.into_iter().enumerate() {
                    out.push_str(&pad(indent + 1));
                    out.push_str(&Value::String(k.clone()).to_string());
                    out.push_str(": ");
                    go(x, indent + 1, out);
                    out.push_str(if i + 1 < m.len() { ",\n" } else { "\n" });
                }
                out.push_str(&pad(indent));
                out.push('}');
            }
            other => out.push_str(&other.to_string()),
        }
    }
    let mut s = String::new();
    go(v, 0, &mut s);
    s.push('\n');
    s
}

/// The name of a whirl direction, in tables and JSON (one home for `modal`, `campbell` and
/// `report`).
pub fn whirl_name(w: WhirlDirection) -> &'static str {
    match w {
        WhirlDirection::Forward => "forward",
        WhirlDirection::Backward => "backward",
        WhirlDirection::Planar => "planar",
        WhirlDirection::Mixed => "mixed",
        WhirlDirection::None => "none",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        assert_eq!(num(0.0), "0");
        assert_eq!(num(12.3456), "12.35");
        assert_eq!(num(1.0e7), "1.0000e7");
        assert_eq!(num(0.3375), "0.3375");
    }

    #[test]
    fn one_format_per_column() {
        // The K column of issue 15: "920388" beside "1.2876e7".
        assert_eq!(
            column(&[920_388.0, 1.2876e7, 0.0]),
            ["9.2039e5", "1.2876e7", "0"]
        );
        assert_eq!(column(&[920_388.0, 5.0]), ["920388", "5.000"]);
        let m = nalgebra::DMatrix::from_row_slice(2, 2, &[920_388.0, 1.0, 1.2876e7, 2.0]);
        let t = matrix(&m, &["a".into(), "b".into()]);
        assert!(t.contains("9.2039e5") && !t.contains("920388"), "{t}");
        assert_eq!(fixed(-0.0001, 3), "0.000");
        assert_eq!(fixed(-0.5, 3), "-0.500");
    }

    #[test]
    fn aligned() {
        let t = table(
            &["a", "value"],
            &[
                vec!["x".into(), "1.5".into()],
                vec!["long".into(), "10".into()],
            ],
        );
        assert_eq!(t, "a     value\n----  -----\nx       1.5\nlong     10\n");
    }
}
