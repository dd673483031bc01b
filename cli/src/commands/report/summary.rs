//! The summary lines (part of the report's data) and the terminal view of the report.

use std::fmt::Write;
use std::path::Path;

use super::build::Analyses;
use super::data::Report;
use crate::commands::campbell::{CriticalJson, stability_line};
use crate::commands::modal::ModalJson;
use crate::commands::unbalance::{self, PeakJson, amplitude_text, peak_table};
use crate::output;
use crate::output::whirl_name;

/// The summary lines: the sweep, the modes at each speed, the 1X critical speeds, the
/// stability, the operating range, the largest peak `peak` and the unbalance notes.
pub(super) fn lines(a: &Analyses, peak: Option<&PeakJson>) -> Vec<String> {
    let spec = &a.spec;
    let mut summary = vec![format!(
        "speeds {} to {} rpm ({} points)",
        output::num(spec.start_rpm),
        output::num(spec.stop_rpm),
        spec.count
    )];
    for m in &a.modal_json {
        summary.push(format!(
            "modes at {} rpm (Hz): {}",
            output::num(m.speed_rpm),
            modes_line(m)
        ));
    }
    summary.push(format!(
        "1X critical speeds: {}",
        critical_line(&a.campbell.critical_speeds)
    ));
    summary.push(stability_line(&a.stability));
    let unb = a.unbalance.as_ref().map(|u| &u.json);
    if unb.is_some() {
        summary.push(format!("separation margins against {}", a.operating.text()));
    }
    match (unb, peak) {
        (Some(_), Some(p)) => summary.push(format!("peak unbalance response: {}", peak_line(p))),
        (Some(_), None) => summary.push("unbalance response: no peak inside the range".into()),
        (None, _) => summary.push("unbalance response: the model declares no unbalance".into()),
    }
    if let Some(u) = unb {
        summary.extend(
            unbalance::peak_notes(u)
                .into_iter()
                .skip(1)
                .map(|n| format!("unbalance response: {n}")),
        );
    }
    summary
}

/// The first six modes of `m` as `61.98 F, 63.82 B, …`.
fn modes_line(m: &ModalJson) -> String {
    let list: Vec<String> = m
        .modes
        .iter()
        .take(6)
        .map(|x| {
            format!(
                "{} {}",
                output::num(x.frequency_hz),
                &whirl_name(x.whirl)[..1].to_uppercase()
            )
        })
        .collect();
    let more = if m.modes.len() > 6 {
        format!(" … ({} modes)", m.modes.len())
    } else {
        String::new()
    };
    format!("{}{more}", list.join(", "))
}

/// The critical speeds as `3719 rpm (forward), …`.
fn critical_line(c: &[CriticalJson]) -> String {
    if c.is_empty() {
        return "none in the range".into();
    }
    c.iter()
        .map(|c| format!("{} rpm ({})", output::num(c.rpm), whirl_name(c.whirl)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A peak with its AF and the separation-margin verdict.
fn peak_line(p: &PeakJson) -> String {
    let sm = p
        .separation_margin
        .as_ref()
        .map(|s| match p.separation_margin_required {
            _ if p.above_stability_onset => format!(
                ", SM {:.1} %: no verdict, above the stability onset (no steady response)",
                s.actual_percent
            ),
            None => format!(
                ", SM {:.1} % (none required: critically damped)",
                s.actual_percent
            ),
            Some(r) => format!(
                ", SM {:.1} % (required {r:.1} %, {})",
                s.actual_percent,
                if s.meets { "meets" } else { "does NOT meet" }
            ),
        })
        .unwrap_or_default();
    format!(
        "{} {} at {} rpm, AF {}{sm}",
        p.dof,
        amplitude_text(&p.unit, p.amplitude),
        output::num(p.rpm),
        p.amplification_factor
            .map_or("undefined".to_string(), |a| format!("{a:.2}"))
    )
}

/// The terminal view: the model, the summary lines, the peaks of the plotted coordinates and
/// what was written to `out`.
pub fn text(r: &Report, out: &Path) -> String {
    let mut text = format!(
        "{} ({}, {} DOFs): {}\n",
        r.model,
        r.type_name,
        r.dofs.len(),
        r.description
    );
    for s in &r.summary {
        let _ = writeln!(text, "  {s}");
    }
    let plot_dofs = &r.page.plot_dofs;
    if let Some(u) = &r.unbalance {
        let lateral: Vec<PeakJson> = u
            .peaks
            .iter()
            .filter(|p| plot_dofs.contains(&p.dof))
            .cloned()
            .collect();
        if !lateral.is_empty() {
            let _ = write!(
                text,
                "\npeaks of {}\n{}",
                plot_dofs.join(", "),
                peak_table(&lateral)
            );
        }
    }
    let _ = writeln!(
        text,
        "\nwrote {}, {} and {} SVG plots in {}",
        out.join("index.html").display(),
        out.join("results.json").display(),
        r.plots.len(),
        out.display()
    );
    text
}
