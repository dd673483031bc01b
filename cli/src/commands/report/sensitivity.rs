//! The report's section "What moves the least-damped mode": the exact sensitivities
//! (`rotorgen sensitivity`) of the mode with the lowest log dec at the top of the operating
//! range, the parameters ranked by their normalised effect `p·dδ/dp` on its log dec.

use maud::{Markup, html};
use serde::{Deserialize, Serialize};

use super::table::{Cell, Format, Table};
use crate::commands::sensitivity::{self, ParamJson};
use crate::model::Loaded;
use crate::output;

/// How many parameters the section lists.
pub const TOP: usize = 8;

/// The least-damped mode and the parameters that move it most.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct LeastDampedJson {
    /// The speed (rpm): the top of the operating range.
    pub speed_rpm: f64,
    /// The mode's index (0-based, as `modal --json`).
    pub mode_index: usize,
    /// Its frequency (Hz).
    pub frequency_hz: f64,
    /// Its log dec.
    pub log_dec: f64,
    /// Why it has no derivatives (a repeated eigenvalue), if so.
    pub not_differentiable: Option<String>,
    /// The [`TOP`] parameters with the largest |p·dδ/dp|, ranked.
    pub parameters: Vec<ParamJson>,
}

/// The section's data at `speed_rpm`; `None` for a matrix file (no parameters) or when the analysis fails (the rest of the report says why).
pub fn compute(model: &Loaded, speed_rpm: f64) -> Option<LeastDampedJson> {
    if model.is_matrix() {
        return None;
    }
    let s = sensitivity::compute(model, speed_rpm).ok()?;
    let m = s
        .modes
        .into_iter()
        .min_by(|a, b| a.log_dec.total_cmp(&b.log_dec))?;
    let mut parameters = m.parameters;
    parameters.truncate(TOP);
    Some(LeastDampedJson {
        speed_rpm,
        mode_index: m.index,
        frequency_hz: m.frequency_hz,
        log_dec: m.log_dec,
        not_differentiable: m.not_differentiable,
        parameters,
    })
}

/// The parameters as a table.
fn table(params: &[ParamJson]) -> Table {
    let columns = [
        ("rank", Format::Fixed(0)),
        ("parameter", Format::Auto),
        ("value", Format::Auto),
        ("p·dδ/dp", Format::Auto),
        ("p·df/dp (Hz)", Format::Auto),
        ("dδ/dp (per unit)", Format::Auto),
    ];
    let mut t = Table::new("sensitivity", &columns);
    for p in params {
        t.rows.push(vec![
            Cell::num(p.rank as f64),
            Cell::text(p.parameter.clone()),
            Cell::num(p.value),
            Cell::num(p.normalised_d_log_dec),
            Cell::num(p.normalised_d_frequency_hz),
            Cell::num(p.d_log_dec),
        ]);
    }
    t
}

/// The section (nothing when there is no data).
pub fn section(s: Option<&LeastDampedJson>, render: impl Fn(&Table) -> Markup) -> Markup {
    let Some(s) = s else {
        return html! {};
    };
    html! {
        h2 #sensitivity { "What moves the least-damped mode" }
        p {
            "Mode " (s.mode_index + 1) " at " (output::num(s.speed_rpm)) " rpm ("
            (output::num(s.frequency_hz)) " Hz, log dec " (output::num(s.log_dec))
            "): the exact derivatives of its eigenvalue with respect to each parameter, from the "
            "symbolic matrices. p·dδ/dp is the change of log dec for a 100 % increase of p, to "
            "first order; " code { "rotorgen sensitivity" } " lists every mode and parameter."
        }
        @if let Some(why) = &s.not_differentiable {
            p.note { (why) }
        } @else {
            (render(&table(&s.parameters)))
        }
    }
}
