//! Parameter files: a TOML file that overrides any subset of a model's parameters, and the
//! commented default file that `rotorgen params MODEL` prints.
//!
//! Keys are the parameter keys of the model: `m1 = 5.0` at the top level, and a nested key
//! `bearing1.kxx` either as a table `[bearing1]` with `kxx = ...` or as a dotted key
//! `bearing1.kxx = ...`. Values are numbers (SI units). Unknown keys are errors that name the
//! key, the file and the line, and suggest the closest known key.
//!
//! ```
//! use rotorgen::file_model::params::{read_param_file, render_param_file, ParamRow};
//! let rows = [
//!     ParamRow { key: "m", value: 2.0, unit: "kg", description: "mass" },
//!     ParamRow { key: "bearing1.kxx", value: 1.0e7, unit: "N/m", description: "" },
//! ];
//! let text = render_param_file("# header", &rows);
//! assert!(text.contains("m = 2.0"));
//! assert!(text.contains("[bearing1]\nkxx = 10000000.0"));
//! let known = ["m".to_string(), "bearing1.kxx".to_string()];
//! let values = read_param_file("p.toml", "m = 3\n[bearing1]\nkxx = 5e6\n", &known).unwrap();
//! assert_eq!(values[1].key, "bearing1.kxx");
//! let err = read_param_file("p.toml", "m = 3\n[bearing1]\nkyy = 5e6\n", &known).unwrap_err();
//! assert_eq!(err.to_string(), "p.toml:3:1: bearing1.kyy: unknown parameter `bearing1.kyy`; did you mean `bearing1.kxx`?");
//! ```

use std::fmt::Write;

use toml::de::DeValue;

use super::error::{FileError, FileErrorKind, FileErrors, closest};
use super::walk::{Source, Table, Value};
use crate::error::ModelError;

/// One parameter to print.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamRow<'a> {
    /// The key (`m1`, `bearing1.kxx`).
    pub key: &'a str,
    /// Its value.
    pub value: f64,
    /// Its unit (may be empty).
    pub unit: &'a str,
    /// A description (may be empty).
    pub description: &'a str,
}

/// One value read from a parameter file.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamValue {
    /// The full key.
    pub key: String,
    /// The value.
    pub value: f64,
    /// 1-based line of the value.
    pub line: usize,
    /// 1-based column of the value.
    pub column: usize,
}

/// A number as TOML writes it, read back to the same `f64`.
pub fn toml_number(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'n', 'i']) {
        s
    } else {
        format!("{s}.0")
    }
}

/// The parameter file of `rows`: `header` (comment lines), the top-level keys, then one
/// table per group (`[bearing1]`), each value commented with its unit and description.
pub fn render_param_file(header: &str, rows: &[ParamRow<'_>]) -> String {
    let mut groups: Vec<(&str, Vec<(&str, &ParamRow<'_>)>)> = vec![("", Vec::new())];
    for row in rows {
        let (group, leaf) = match row.key.rsplit_once('.') {
            Some((g, l)) => (g, l),
            None => ("", row.key),
        };
        match groups.iter_mut().find(|(g, _)| *g == group) {
            Some((_, list)) => list.push((leaf, row)),
            None => groups.push((group, vec![(leaf, row)])),
        }
    }
    let mut out = String::new();
    for line in header.lines() {
        let _ = writeln!(out, "{line}");
    }
    for (group, list) in &groups {
        if list.is_empty() {
            continue;
        }
        if !group.is_empty() {
            let _ = writeln!(out, "\n[{group}]");
        } else if !out.is_empty() {
            out.push('\n');
        }
        let lines: Vec<String> = list
            .iter()
            .map(|(leaf, row)| format!("{leaf} = {}", toml_number(row.value)))
            .collect();
        let width = lines.iter().map(String::len).max().unwrap_or(0);
        for (line, (_, row)) in lines.iter().zip(list) {
            let comment = match (row.unit.is_empty(), row.description.is_empty()) {
                (true, true) => String::new(),
                (false, true) => row.unit.to_string(),
                (true, false) => row.description.to_string(),
                (false, false) => format!("{}, {}", row.unit, row.description),
            };
            if comment.is_empty() {
                let _ = writeln!(out, "{line}");
            } else {
                let _ = writeln!(out, "{line:width$}  # {comment}");
            }
        }
    }
    out
}

/// Reads a parameter file against the model's keys `known`. Every unknown key, non-numeric
/// or non-finite value is an error with its position.
pub fn read_param_file(
    file: &str,
    text: &str,
    known: &[String],
) -> Result<Vec<ParamValue>, FileErrors> {
    let src = Source { file, text };
    let doc = src.parse()?;
    let root = Table::new(src, doc.get_ref(), String::new(), doc.span());
    let mut out = Vec::new();
    let mut errors = Vec::new();
    walk(&root, known, &mut out, &mut errors);
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(FileErrors(errors))
    }
}

fn walk(
    t: &Table<'_, '_>,
    known: &[String],
    out: &mut Vec<ParamValue>,
    errors: &mut Vec<FileError>,
) {
    let src = t.src();
    for (key, key_offset, value) in t.entries() {
        let path = t.key_path(key);
        let v = Value {
            src,
            path: &path,
            v: value,
        };
        let is_group = matches!(value.get_ref(), DeValue::Table(_));
        if is_group && known.iter().any(|k| k.starts_with(&format!("{path}."))) {
            match v.as_table() {
                Ok(sub) => walk(&sub, known, out, errors),
                Err(e) => errors.push(e),
            }
            continue;
        }
        if !known.contains(&path) {
            let hint = match closest(&path, known.iter().map(String::as_str)) {
                Some(k) => format!("; did you mean `{k}`?"),
                None => format!("; the model's parameters are: {}", known.join(", ")),
            };
            let e = src.error(
                key_offset,
                Some(&path),
                FileErrorKind::UnknownParam {
                    key: path.clone(),
                    hint,
                },
            );
            errors.push(e);
            continue;
        }
        match v.as_number() {
            Ok(x) => {
                let (line, column) =
                    rotorgen_lagrange::parse::line_col(src.text, value.span().start);
                out.push(ParamValue {
                    key: path.clone(),
                    value: x,
                    line,
                    column,
                });
            }
            Err(mut e) => {
                if let FileErrorKind::Type { found, .. } = e.kind {
                    e.kind = FileErrorKind::Type {
                        expected: "a number",
                        found,
                    };
                }
                errors.push(e);
            }
        }
    }
}

/// Reads a parameter file and applies each value with `set` (which validates it); errors
/// name the file, line and key.
pub fn apply_param_file(
    file: &str,
    text: &str,
    known: &[String],
    mut set: impl FnMut(&str, f64) -> Result<(), ModelError>,
) -> Result<Vec<ParamValue>, FileErrors> {
    let values = read_param_file(file, text, known)?;
    let mut errors = Vec::new();
    for v in &values {
        if let Err(e) = set(&v.key, v.value) {
            errors.push(FileError {
                file: file.to_string(),
                line: v.line,
                column: v.column,
                key: Some(v.key.clone()),
                kind: FileErrorKind::Param(Box::new(e)),
            });
        }
    }
    if errors.is_empty() {
        Ok(values)
    } else {
        Err(FileErrors(errors))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn known() -> Vec<String> {
        ["m1", "l", "bearing1.kxx", "unbalance.static"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    #[test]
    fn numbers_round_trip() {
        for x in [
            5.0,
            0.16875,
            61359.23151542566,
            1.0e7,
            -2.0e6,
            1e-4,
            5e-5,
            1e300,
        ] {
            let s = toml_number(x);
            let back: f64 = s.parse().unwrap();
            assert_eq!(back, x, "{s}");
        }
    }

    #[test]
    fn rendered_file_reads_back() {
        let rows = [
            ParamRow {
                key: "m1",
                value: 5.0,
                unit: "kg",
                description: "mass",
            },
            ParamRow {
                key: "l",
                value: 0.4,
                unit: "m",
                description: "",
            },
            ParamRow {
                key: "bearing1.kxx",
                value: 1e7,
                unit: "N/m",
                description: "",
            },
            ParamRow {
                key: "unbalance.static",
                value: 1e-4,
                unit: "kg m",
                description: "U",
            },
        ];
        let text = render_param_file("# test", &rows);
        let values = read_param_file("p.toml", &text, &known()).unwrap();
        let got: Vec<_> = values.iter().map(|v| (v.key.as_str(), v.value)).collect();
        assert_eq!(
            got,
            vec![
                ("m1", 5.0),
                ("l", 0.4),
                ("bearing1.kxx", 1e7),
                ("unbalance.static", 1e-4)
            ]
        );
    }

    #[test]
    fn errors_name_file_line_and_key() {
        let e = read_param_file("p.toml", "m1 = 1\nm2 = 3\n", &known()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "p.toml:2:1: m2: unknown parameter `m2`; did you mean `m1`?"
        );
        let e = read_param_file("p.toml", "m1 = \"heavy\"\n", &known()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "p.toml:1:6: m1: expected a number, found a string"
        );
        let e = read_param_file("p.toml", "l = nan\n", &known()).unwrap_err();
        assert!(e.to_string().contains("not a finite number"), "{e}");
        let e = read_param_file("p.toml", "bearing1.kxx = inf\n", &known()).unwrap_err();
        assert!(
            e.to_string().starts_with("p.toml:1:16: bearing1.kxx:"),
            "{e}"
        );
        let e = read_param_file("p.toml", "[bearing1\n", &known()).unwrap_err();
        assert!(e.to_string().starts_with("p.toml:1:"), "{e}");
    }
}
