//! The report's Level I stability (API 617 style), for a station or model file that declares
//! its cross-coupling (`[[cross_coupling]]`, optionally `[level1]`): log dec of the least-damped
//! forward mode against Q, the threshold Q0 and, given q_A, Q0/q_A and the log dec at q_A.

use maud::{Markup, html};

use super::data::{Figure, Report};
use crate::commands::level1::{self, DEFAULT_Q_MAX, Level1Json, Request};
use crate::model::Loaded;
use crate::output;

/// The analysis for `results.json` with its figure pushed onto `figures` (a note when it
/// fails), or `None` when the model declares no cross-coupling. The speed is the file's
/// (`[level1].speed_rpm`, else the top of its operating range), else `operating_top_rpm`
/// (the top of the report's operating range).
pub(super) fn section(
    model: &Loaded,
    operating_top_rpm: f64,
    figures: &mut Vec<Figure>,
    notes: &mut Vec<String>,
) -> Option<Level1Json> {
    let declared = level1::Declared::of(model);
    if declared.sites.is_empty() {
        return None;
    }
    let req = Request {
        speed_rpm: Some(declared.speed_rpm.unwrap_or(operating_top_rpm)),
        at: None,
        q_a: None,
        q_max: DEFAULT_Q_MAX,
    };
    let result = match level1::analyse(model, &req) {
        Ok(r) => r,
        Err(e) => {
            notes.push(format!("No Level I stability analysis: {e}."));
            return None;
        }
    };
    match rotorgen::analysis::plot::level1_svg(&result) {
        Ok(svg) => figures.push(Figure {
            file: "level1.svg".into(),
            caption: format!(
                "Level I stability at {} rpm: the log dec of the least-damped forward mode against the total cross-coupled stiffness Q (kxy = Q, kyx = −Q shared between the declared stations)",
                output::num(result.speed_rpm)
            ),
            svg,
        }),
        Err(e) => notes.push(format!("No Level I plot: {e}.")),
    }
    Some(Level1Json {
        model: model.label.clone(),
        result,
    })
}

/// The summary line: Q0, and Q0/q_A with the log dec at q_A when q_A is declared.
pub(super) fn summary_line(j: Option<&Level1Json>) -> Option<String> {
    let r = &j?.result;
    let w = crate::commands::level1::wording(r);
    let mut line = format!(
        "Level I at {} rpm: {}",
        output::num(r.speed_rpm),
        w.threshold
    );
    if let Some((q_a, log_dec)) = &w.q_a {
        line.push_str(&format!("; at {q_a} {log_dec}{}", w.ratio));
    }
    Some(line)
}

/// The section of the page (nothing without the analysis).
pub(super) fn html(r: &Report, figure: impl Fn(&Figure) -> Markup) -> Markup {
    let Some(j) = &r.level1 else {
        return html! {};
    };
    let l = &j.result;
    let total: f64 = l.sites.iter().map(|s| s.weight).sum();
    html! {
        h2 #level1-stability { "Level I stability" }
        p {
            "Cross-coupled stiffness Q (kxy = Q, kyx = −Q) at "
            @for (i, s) in l.sites.iter().enumerate() {
                @if i > 0 { ", " }
                "station " (s.station) " (share " (output::fixed(s.weight / total, 3)) ")"
            }
            ", at " (output::num(l.speed_rpm)) " rpm: "
            @match l.threshold {
                Some(t) => { "the least-damped forward mode reaches log dec 0 at Q0 = " (output::num(t)) " N/m." }
                None => { "no threshold below Q = " (output::num(l.q_max)) " N/m." }
            }
        }
        @if let (Some(a), Some(d)) = (l.q_a, l.log_dec_at_q_a) {
            p #level1-qa {
                "Anticipated cross-coupling q_A = " (output::num(a)) " N/m: log dec "
                (output::fixed(d, 4))
                @if let Some(ratio) = l.ratio { ", Q0/q_A = " (output::fixed(ratio, 3)) }
                "."
            }
        }
        @if let Some(f) = r.figure("level1.svg") { (figure(f)) }
    }
}
