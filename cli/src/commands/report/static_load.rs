//! The report's static analysis: deflection under gravity and the bearings' reactions at the
//! speed of the page's matrices.

use maud::{Markup, html};

use super::data::{Figure, Report};
use crate::commands::static_load::{self, StaticJson};
use crate::model::Loaded;
use crate::output;

/// The static analysis for `results.json` with its figure pushed onto `figures`, or a note
/// when it cannot be done (K singular).
pub(super) fn section(
    model: &Loaded,
    speed_rpm: f64,
    figures: &mut Vec<Figure>,
    notes: &mut Vec<String>,
) -> Option<StaticJson> {
    let g = rotorgen::analysis::static_load::STANDARD_GRAVITY;
    match static_load::analyse(model, speed_rpm, g) {
        Ok(result) => {
            match rotorgen::analysis::plot::static_svg(&result) {
                Ok(svg) => figures.push(Figure {
                    file: "static.svg".into(),
                    caption: "Deflection under gravity at the stations (and, for a station rotor, the bending moment along the shaft from the element end forces, sagging positive)".into(),
                    svg,
                }),
                Err(e) => notes.push(format!("No static load plot: {e}.")),
            }
            Some(StaticJson {
                model: model.label.clone(),
                result,
            })
        }
        Err(e) => {
            notes.push(format!("No static analysis: {e}."));
            None
        }
    }
}

/// The section of the page.
pub(super) fn html(r: &Report, figure: impl Fn(&Figure) -> Markup) -> Markup {
    let Some(s) = &r.static_load else {
        return html! {};
    };
    let s = &s.result;
    let lowest = s.deflection.iter().min_by(|a, b| a.y.total_cmp(&b.y));
    html! {
        h2 #static-load { "Static load" }
        p {
            "Gravity " (output::num(s.gravity)) " m/s² along −y, bearings at "
            (output::num(s.speed_rpm)) " rpm: weight " (output::num(s.weight)) " N"
            @if let Some(d) = lowest {
                ", largest sag " (output::num(-d.y * 1e6)) " µm at station " (d.station)
            }
            "."
        }
        @if !s.reactions.is_empty() {
            table {
                thead { tr { th { "bearing" } th { "fx (N)" } th { "fy (N)" } } }
                tbody {
                    @for b in &s.reactions {
                        tr { td { (b.name) } td { (output::num(b.fx)) } td { (output::num(b.fy)) } }
                    }
                }
            }
        }
        @if let Some(f) = r.figure("static.svg") { (figure(f)) }
    }
}
