//! Errors of model files and parameter files: each names the file, the line and column, and
//! the key (or expression) at fault.

use std::fmt;

use crate::error::ModelError;

/// One problem in a model file or parameter file, with its position.
///
/// Displays on one line as `FILE:LINE:COLUMN: KEY: MESSAGE` (the position and the key are
/// left out when unknown).
#[derive(Debug, Clone, PartialEq)]
pub struct FileError {
    /// The file's name, as given.
    pub file: String,
    /// 1-based line, or 0 when the problem is not tied to a position.
    pub line: usize,
    /// 1-based column (in characters), or 0 when unknown.
    pub column: usize,
    /// The dotted key at fault (`parameters.m1`, `kinetic`, `bearing1.kxx`), if known.
    pub key: Option<String>,
    /// What is wrong.
    pub kind: FileErrorKind,
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if self.line > 0 {
            write!(f, ":{}:{}", self.line, self.column)?;
        }
        if let Some(key) = &self.key {
            write!(f, ": {key}")?;
        }
        // Messages are kept on one line.
        let msg = self.kind.to_string().replace('\n', " ");
        write!(f, ": {msg}")
    }
}

impl std::error::Error for FileError {}

/// What is wrong, without the position.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FileErrorKind {
    /// The file cannot be read.
    #[error("cannot read the file: {0}")]
    Io(String),
    /// The file is not valid TOML.
    #[error("malformed TOML: {0}")]
    Syntax(String),
    /// A key the schema does not know.
    #[error("unknown key `{key}`{hint}")]
    UnknownKey {
        /// The key as written.
        key: String,
        /// A suggestion, e.g. "; did you mean `kinetic`?", or the accepted keys.
        hint: String,
    },
    /// A key of a parameter file that is not a parameter of the model.
    #[error("unknown parameter `{key}`{hint}")]
    UnknownParam {
        /// The full key.
        key: String,
        /// A suggestion or the list of the model's keys.
        hint: String,
    },
    /// A required key is absent.
    #[error("missing required key `{0}`")]
    Missing(String),
    /// A value of the wrong TOML type.
    #[error("expected {expected}, found {found}")]
    Type {
        /// What the schema wants.
        expected: &'static str,
        /// What the file has.
        found: &'static str,
    },
    /// A number that is not finite (`inf`, `nan`) or cannot be represented.
    #[error("the value `{0}` is not a finite number")]
    NonFinite(String),
    /// A value the schema rejects for another reason.
    #[error("{0}")]
    Invalid(String),
    /// An expression that does not parse.
    #[error("cannot parse the expression: {0}")]
    Expression(String),
    /// The engine rejected the model (unknown symbol, non-quadratic T, ...).
    #[error("{0}")]
    Engine(Box<rotorgen_lagrange::ErrorKind>),
    /// A parameter value violates its constraint (mass not positive, divisor zero).
    #[error("{0}")]
    Param(Box<ModelError>),
}

/// Every problem found in one file (at least one).
#[derive(Debug, Clone, PartialEq)]
pub struct FileErrors(pub Vec<FileError>);

impl FileErrors {
    /// The first error.
    pub fn first(&self) -> Option<&FileError> {
        self.0.first()
    }
}

impl fmt::Display for FileErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for FileErrors {}

impl From<FileError> for FileErrors {
    fn from(e: FileError) -> Self {
        FileErrors(vec![e])
    }
}

/// The closest of `known` to `key` by edit distance, if it is close enough to be a typo.
pub fn closest<'a>(key: &str, known: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    known
        .into_iter()
        .map(|k| (edit_distance(k, key), k))
        .filter(|(d, k)| *d <= 2.max(k.chars().count() / 3))
        .min()
        .map(|(_, k)| k)
}

/// The hint of an unknown key: "; did you mean `x`?" or the list of accepted keys.
pub fn unknown_key_hint(key: &str, known: &[&str]) -> String {
    match closest(key, known.iter().copied()) {
        Some(k) => format!("; did you mean `{k}`?"),
        None if known.len() <= 16 => format!("; expected one of: {}", known.join(", ")),
        None => String::new(),
    }
}

/// Levenshtein distance over characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.chars().enumerate() {
        cur[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_and_suggestion() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "ab"), 2);
        assert_eq!(closest("kinetc", ["kinetic", "potential"]), Some("kinetic"));
        assert_eq!(closest("zzzzzz", ["kinetic", "potential"]), None);
    }

    #[test]
    fn one_line_display() {
        let e = FileError {
            file: "m.toml".into(),
            line: 3,
            column: 7,
            key: Some("kinetic".into()),
            kind: FileErrorKind::Expression("bad\nthing".into()),
        };
        assert_eq!(
            e.to_string(),
            "m.toml:3:7: kinetic: cannot parse the expression: bad thing"
        );
    }
}
