//! Walking a parsed TOML document with spans: typed access to keys, unknown-key detection with
//! suggestions, and errors that name the file, line, column and dotted key.

use std::cell::RefCell;
use std::ops::Range;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::error::{FileError, FileErrorKind, closest, unknown_key_hint};

/// A file's name and text.
#[derive(Debug, Clone, Copy)]
pub struct Source<'s> {
    /// The name errors report.
    pub file: &'s str,
    /// The whole text.
    pub text: &'s str,
}

impl<'s> Source<'s> {
    /// An error at byte `offset` of the file.
    pub fn error(&self, offset: usize, key: Option<&str>, kind: FileErrorKind) -> FileError {
        let (line, column) = rotorgen_lagrange::parse::line_col(self.text, offset);
        FileError {
            file: self.file.to_string(),
            line,
            column,
            key: key.map(str::to_string),
            kind,
        }
    }

    /// An error not tied to a position.
    pub fn error_nowhere(&self, key: Option<&str>, kind: FileErrorKind) -> FileError {
        FileError {
            file: self.file.to_string(),
            line: 0,
            column: 0,
            key: key.map(str::to_string),
            kind,
        }
    }

    /// Parses the document.
    pub fn parse(&self) -> Result<Spanned<DeTable<'s>>, FileError> {
        DeTable::parse(self.text).map_err(|e| {
            let offset = e.span().map_or(0, |s| s.start);
            let msg = e.message().trim().replace('\n', " ");
            self.error(offset, None, FileErrorKind::Syntax(msg))
        })
    }

    /// The byte offset at which the content of the string value spanning `span` starts, when
    /// that content is the raw text (no escapes), so expression locations map to the file.
    /// Otherwise the start of the value (locations then point at the string as a whole).
    pub fn string_content_offset(&self, span: &Range<usize>, decoded: &str) -> usize {
        let raw = self.text.get(span.clone()).unwrap_or("");
        for delim in ["\"\"\"", "'''", "\"", "'"] {
            if let Some(inner) = raw.strip_prefix(delim).and_then(|r| r.strip_suffix(delim)) {
                let mut start = span.start + delim.len();
                let mut inner = inner;
                if delim.len() == 3 {
                    for nl in ["\r\n", "\n"] {
                        if let Some(rest) = inner.strip_prefix(nl) {
                            inner = rest;
                            start += nl.len();
                            break;
                        }
                    }
                }
                return if inner == decoded { start } else { span.start };
            }
        }
        span.start
    }
}

/// The TOML type of a value, for messages.
pub fn type_name(v: &DeValue<'_>) -> &'static str {
    match v {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a float",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a date-time",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

/// One value with its dotted key path.
#[derive(Clone, Copy)]
pub struct Value<'a, 's> {
    /// The file.
    pub src: Source<'s>,
    /// The dotted key path (`parameters.m1`, `bearings[0].x`).
    pub path: &'a str,
    /// The value.
    pub v: &'a Spanned<DeValue<'s>>,
}

impl<'a, 's> Value<'a, 's> {
    /// Its span.
    pub fn span(&self) -> Range<usize> {
        self.v.span()
    }

    /// An error at this value.
    pub fn error(&self, kind: FileErrorKind) -> FileError {
        self.src.error(self.span().start, Some(self.path), kind)
    }

    fn type_error(&self, expected: &'static str) -> FileError {
        self.error(FileErrorKind::Type {
            expected,
            found: type_name(self.v.get_ref()),
        })
    }

    /// The value as a string, with the file offset where its content starts.
    pub fn as_str(&self) -> Result<(&'a str, usize), FileError> {
        string_of(self.src, self.v).ok_or_else(|| self.type_error("a string"))
    }

    /// The value as a finite number (integer or float).
    pub fn as_number(&self) -> Result<f64, FileError> {
        number(self.v.get_ref()).map_err(|e| match e {
            None => self.type_error("a number"),
            Some(text) => self.error(FileErrorKind::NonFinite(text)),
        })
    }

    /// A speed range in rpm, `[lo, hi]`: two numbers, `0 ≤ lo < hi`.
    pub fn as_range_rpm(&self) -> Result<(f64, f64), FileError> {
        let items = self.as_array()?;
        let [lo, hi] = items else {
            return Err(self.error(FileErrorKind::Invalid(format!(
                "expected two speeds in rpm, `[lo, hi]`, got {} values",
                items.len()
            ))));
        };
        let num = |v: &'a Spanned<DeValue<'s>>| {
            Value {
                src: self.src,
                path: self.path,
                v,
            }
            .as_number()
        };
        let (lo, hi) = (num(lo)?, num(hi)?);
        match rotorgen_lagrange::codegen::range_problem(lo, hi) {
            Some(problem) => {
                Err(self.error(FileErrorKind::Invalid(format!("`[{lo}, {hi}]`: {problem}"))))
            }
            None => Ok((lo, hi)),
        }
    }

    /// True when the value is a number.
    pub fn is_number(&self) -> bool {
        matches!(self.v.get_ref(), DeValue::Integer(_) | DeValue::Float(_))
    }

    /// The value as a table.
    pub fn as_table(&self) -> Result<Table<'a, 's>, FileError> {
        match self.v.get_ref() {
            DeValue::Table(t) => Ok(Table::new(self.src, t, self.path.to_string(), self.span())),
            _ => Err(self.type_error("a table")),
        }
    }

    /// True when the value is a table.
    pub fn is_table(&self) -> bool {
        matches!(self.v.get_ref(), DeValue::Table(_))
    }

    /// The value as an array of values.
    pub fn as_array(&self) -> Result<&'a [Spanned<DeValue<'s>>], FileError> {
        match self.v.get_ref() {
            DeValue::Array(a) => Ok(a),
            _ => Err(self.type_error("an array")),
        }
    }

    /// A string, or an array of strings (each with its content offset).
    pub fn as_strings(&self) -> Result<Vec<(&'a str, usize)>, FileError> {
        if let DeValue::Array(items) = self.v.get_ref() {
            let mut out = Vec::with_capacity(items.len());
            for (i, item) in items.iter().enumerate() {
                match string_of(self.src, item) {
                    Some(s) => out.push(s),
                    None => {
                        let path = format!("{}[{i}]", self.path);
                        let v = Value {
                            src: self.src,
                            path: &path,
                            v: item,
                        };
                        return Err(v.type_error("a string"));
                    }
                }
            }
            return Ok(out);
        }
        Ok(vec![self.as_str()?])
    }
}

/// A string value and the file offset of its content.
fn string_of<'a>(src: Source<'_>, v: &'a Spanned<DeValue<'_>>) -> Option<(&'a str, usize)> {
    match v.get_ref() {
        DeValue::String(s) => {
            let s: &'a str = s.as_ref();
            Some((s, src.string_content_offset(&v.span(), s)))
        }
        _ => None,
    }
}

/// A finite number from a TOML integer or float; `Err(None)` when not a number,
/// `Err(Some(text))` when not finite.
pub fn number(v: &DeValue<'_>) -> Result<f64, Option<String>> {
    let x = match v {
        DeValue::Integer(i) => match i128::from_str_radix(i.as_str(), i.radix()) {
            Ok(n) => n as f64,
            Err(_) => return Err(Some(i.as_str().to_string())),
        },
        DeValue::Float(f) => match f.as_str().parse::<f64>() {
            Ok(x) => x,
            Err(_) => return Err(Some(f.as_str().to_string())),
        },
        _ => return Err(None),
    };
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Some(match v {
            DeValue::Float(f) => f.as_str().to_string(),
            _ => x.to_string(),
        }))
    }
}

/// A table being read: every key read is remembered, and [`Table::finish`] rejects the rest.
pub struct Table<'a, 's> {
    src: Source<'s>,
    table: &'a DeTable<'s>,
    path: String,
    span: Range<usize>,
    used: RefCell<Vec<String>>,
    known: RefCell<Vec<String>>,
}

impl<'a, 's> Table<'a, 's> {
    /// Wraps a table found at `path`.
    pub fn new(src: Source<'s>, table: &'a DeTable<'s>, path: String, span: Range<usize>) -> Self {
        Table {
            src,
            table,
            path,
            span,
            used: RefCell::new(Vec::new()),
            known: RefCell::new(Vec::new()),
        }
    }

    /// The dotted path of a key of this table.
    pub fn key_path(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path)
        }
    }

    /// The table's own path.
    pub fn path(&self) -> &str {
        &self.path
    }

    /// The table's span.
    pub fn span(&self) -> Range<usize> {
        self.span.clone()
    }

    /// The file.
    pub fn src(&self) -> Source<'s> {
        self.src
    }

    /// The raw entry of `key`, marked as used. The returned path must outlive the value, so
    /// it is handed to `f`.
    pub fn with<T>(
        &self,
        key: &str,
        f: impl FnOnce(Value<'_, 's>) -> Result<T, FileError>,
    ) -> Result<Option<T>, FileError> {
        self.used.borrow_mut().push(key.to_string());
        match self.table.get(key) {
            Some(v) => {
                let path = self.key_path(key);
                f(Value {
                    src: self.src,
                    path: &path,
                    v,
                })
                .map(Some)
            }
            None => Ok(None),
        }
    }

    /// Like [`Table::with`], but a missing key is an error.
    pub fn required<T>(
        &self,
        key: &str,
        f: impl FnOnce(Value<'_, 's>) -> Result<T, FileError>,
    ) -> Result<T, FileError> {
        self.with(key, f)?.ok_or_else(|| {
            // A key written in its place with a typo (`thetax` for `theta_x`): name it.
            if let Some(e) = self.misspelt(key) {
                return e;
            }
            let key_path = self.key_path(key);
            let at = if self.path.is_empty() {
                None
            } else {
                Some(self.path.as_str())
            };
            // At the start of the table that lacks it (1:1 for the document itself).
            self.src
                .error(self.span.start, at, FileErrorKind::Missing(key_path))
        })
    }

    /// The keys as written, in no particular order (none marked as read).
    pub fn keys(&self) -> impl Iterator<Item = &str> {
        self.table.iter().map(|(k, _)| k.get_ref().as_ref())
    }

    /// Declares the keys this table accepts, so that a missing required key written with a
    /// typo (`thetax` for `theta_x`) is reported as that unknown key with a suggestion.
    pub fn expect(&self, known: &[&str]) {
        *self.known.borrow_mut() = known.iter().map(|k| k.to_string()).collect();
    }

    /// The error for an unknown key of this table that looks like a typo of `key` (only
    /// once [`Table::expect`] has declared the accepted keys).
    fn misspelt(&self, key: &str) -> Option<FileError> {
        let known = self.known.borrow();
        if known.is_empty() {
            return None;
        }
        let used = self.used.borrow();
        let (k, _) = self
            .table
            .iter()
            .filter(|(k, _)| {
                let k: &str = k.get_ref().as_ref();
                !used.iter().chain(known.iter()).any(|u| u == k)
            })
            .find(|(k, _)| closest(k.get_ref().as_ref(), [key]).is_some())?;
        let name: &str = k.get_ref().as_ref();
        Some(self.src.error(
            k.span().start,
            Some(&self.key_path(name)),
            FileErrorKind::UnknownKey {
                key: name.to_string(),
                hint: format!("; did you mean `{key}`?"),
            },
        ))
    }

    /// An optional string, owned, with its content offset.
    pub fn string(&self, key: &str) -> Result<Option<(String, usize)>, FileError> {
        self.with(key, |v| v.as_str().map(|(s, o)| (s.to_string(), o)))
    }

    /// Every entry in file order: (key, key's offset, value).
    pub fn entries(&self) -> Vec<(&'a str, usize, &'a Spanned<DeValue<'s>>)> {
        let mut out: Vec<_> = self
            .table
            .iter()
            .map(|(k, v)| (k.get_ref().as_ref(), k.span().start, v))
            .collect();
        out.sort_by_key(|e| e.1);
        self.used
            .borrow_mut()
            .extend(out.iter().map(|e| e.0.to_string()));
        out
    }

    /// Rejects every key that was not read, suggesting the closest of `known`.
    pub fn finish(&self, known: &[&str]) -> Result<(), FileError> {
        let used = self.used.borrow();
        let mut unknown: Vec<_> = self
            .table
            .iter()
            .filter(|(k, _)| !used.iter().any(|u| u == k.get_ref().as_ref()))
            .collect();
        unknown.sort_by_key(|(k, _)| k.span().start);
        if let Some((k, _)) = unknown.first() {
            let key: &str = k.get_ref().as_ref();
            let path = if self.path.is_empty() {
                key.to_string()
            } else {
                format!("{}.{key}", self.path)
            };
            return Err(self.src.error(
                k.span().start,
                Some(&path),
                FileErrorKind::UnknownKey {
                    key: key.to_string(),
                    hint: unknown_key_hint(key, known),
                },
            ));
        }
        Ok(())
    }
}
