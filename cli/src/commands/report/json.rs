//! `results.json`: the [`Report`] as [`output::json`](crate::output::json) writes it (serde's
//! pretty form, two-space indents, a trailing newline), byte for byte, with its sections
//! serialized in parallel (the time and unbalance responses and the modes are megabytes of
//! numbers). The test `results_json_is_serde_json_s_pretty_form` pins the equality, so a
//! field added to [`Report`] but not here fails it.

use rayon::prelude::*;
use serde::Serialize;
use serde_json::ser::Formatter;

use super::data::Report;

/// `report` as pretty JSON with a trailing newline.
pub fn results_json(report: &Report) -> String {
    let r = report;
    type Section<'a> = (&'static str, Box<dyn Fn() -> String + Sync + 'a>);
    fn at<'a, T: Serialize + Sync>(key: &'static str, v: &'a T) -> Section<'a> {
        (key, Box::new(move || nested(v)))
    }
    let sections: Vec<Section<'_>> = vec![
        at("model", &r.model),
        at("type_name", &r.type_name),
        at("description", &r.description),
        at("dofs", &r.dofs),
        at("parameters", &r.parameters),
        at("equations", &r.equations),
        at("matrices", &r.matrices),
        at("speeds", &r.speeds),
        at("operating_range_rpm", &r.operating_range_rpm),
        at("operating_range_is_default", &r.operating_range_is_default),
        at("operating_range_source", &r.operating_range_source),
        at(
            "declared_operating_range_rpm",
            &r.declared_operating_range_rpm,
        ),
        at("modal", &r.modal),
        at("campbell", &r.campbell),
        at("critical_speeds", &r.critical_speeds),
        at("stability", &r.stability),
        at("unbalance", &r.unbalance),
        at("time", &r.time),
        at("ucs", &r.ucs),
        at("static_load", &r.static_load),
        at("level1", &r.level1),
        at("sensitivity", &r.sensitivity),
        at("summary", &r.summary),
        at("plots", &r.plots),
        at("version", &r.version),
        at("date", &r.date),
        at("elapsed_ms", &r.elapsed_ms),
        at("page", &r.page),
    ];
    let values: Vec<String> = sections.par_iter().map(|(_, f)| f()).collect();
    let size = values.iter().map(|v| v.len() + 40).sum::<usize>();
    let mut out = String::with_capacity(size + 4);
    out.push('{');
    for (i, ((key, _), value)) in sections.iter().zip(&values).enumerate() {
        out.push_str(if i == 0 { "\n  " } else { ",\n  " });
        // Keys are plain identifiers: no escaping needed.
        out.push('"');
        out.push_str(key);
        out.push_str("\": ");
        out.push_str(value);
    }
    out.push_str("\n}\n");
    out
}

/// `v` in serde_json's pretty form as the value of a top-level key (one indent deep).
fn nested(v: &impl Serialize) -> String {
    let mut buf = Vec::new();
    let mut ser = serde_json::Serializer::with_formatter(&mut buf, Nested::at(1));
    match v.serialize(&mut ser) {
        Ok(()) => String::from_utf8(buf).unwrap_or_default(),
        Err(e) => format!("{{\"error\": \"{e}\"}}"),
    }
}

/// serde_json's `PrettyFormatter` (two-space indents) starting `depth` levels deep.
struct Nested {
    depth: usize,
    has_value: bool,
}

impl Nested {
    fn at(depth: usize) -> Nested {
        Nested {
            depth,
            has_value: false,
        }
    }

    fn indent<W: ?Sized + std::io::Write>(&self, w: &mut W) -> std::io::Result<()> {
        for _ in 0..self.depth {
            w.write_all(b"  ")?;
        }
        Ok(())
    }

    fn open<W: ?Sized + std::io::Write>(&mut self, w: &mut W, c: &[u8]) -> std::io::Result<()> {
        self.depth += 1;
        self.has_value = false;
        w.write_all(c)
    }

    fn close<W: ?Sized + std::io::Write>(&mut self, w: &mut W, c: &[u8]) -> std::io::Result<()> {
        self.depth -= 1;
        if self.has_value {
            w.write_all(b"\n")?;
            self.indent(w)?;
        }
        w.write_all(c)
    }

    fn item<W: ?Sized + std::io::Write>(&self, w: &mut W, first: bool) -> std::io::Result<()> {
        w.write_all(if first { b"\n" } else { b",\n" })?;
        self.indent(w)
    }
}

impl Formatter for Nested {
    fn begin_array<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.open(w, b"[")
    }
    fn end_array<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.close(w, b"]")
    }
    fn begin_array_value<W: ?Sized + std::io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> std::io::Result<()> {
        self.item(w, first)
    }
    fn end_array_value<W: ?Sized + std::io::Write>(&mut self, _: &mut W) -> std::io::Result<()> {
        self.has_value = true;
        Ok(())
    }
    fn begin_object<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.open(w, b"{")
    }
    fn end_object<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.close(w, b"}")
    }
    fn begin_object_key<W: ?Sized + std::io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> std::io::Result<()> {
        self.item(w, first)
    }
    fn begin_object_value<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        w.write_all(b": ")
    }
    fn end_object_value<W: ?Sized + std::io::Write>(&mut self, _: &mut W) -> std::io::Result<()> {
        self.has_value = true;
        Ok(())
    }
}
