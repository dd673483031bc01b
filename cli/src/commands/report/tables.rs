//! The report's tables, from its data: parameters, modes, critical speeds, unbalance loads,
//! peaks and the matrices.

use rotorgen::analysis::Forcing;

use super::table::{Cell, Format, Table};
use crate::commands::campbell::CriticalJson;
use crate::commands::modal::{HEADERS, ModalJson};
use crate::commands::unbalance::{PEAK_HEADERS, PeakJson, peak_rows};
use crate::model::ParamEntry;
use crate::output::whirl_name;

/// The parameters: key, value, unit, description.
pub fn parameters(params: &[ParamEntry]) -> Table {
    let mut t = Table::new(
        "params",
        &[
            ("key", Format::Auto),
            ("value", Format::Auto),
            ("unit", Format::Auto),
            ("description", Format::Auto),
        ],
    );
    for p in params {
        t.rows.push(vec![
            Cell::text(&p.key),
            Cell::num(p.value),
            Cell::text(&p.unit),
            Cell::text(&p.description),
        ]);
    }
    t
}

/// The modes at one speed, in the columns of `rotorgen modal`.
pub fn modes(m: &ModalJson) -> Table {
    let formats = [
        Format::Auto,
        Format::Auto,
        Format::Auto,
        Format::Auto,
        Format::Auto,
        Format::Auto,
        Format::Fixed(3),
    ];
    let columns: Vec<(&str, Format)> = HEADERS.iter().copied().zip(formats).collect();
    let mut t = Table::new("modes", &columns);
    for mode in &m.modes {
        t.rows.push(vec![
            Cell::text((mode.index + 1).to_string()),
            Cell::num(mode.frequency_hz),
            Cell::num(mode.eigenvalue.re),
            Cell::num(mode.damping_ratio),
            Cell::num(mode.log_dec),
            Cell::text(whirl_name(mode.whirl)),
            Cell::num(mode.whirl_ratio),
        ]);
    }
    t
}

/// The 1X critical speeds.
pub fn critical_speeds(c: &[CriticalJson]) -> Table {
    let mut t = Table::new(
        "critical",
        &[
            ("1X critical speed (rpm)", Format::Auto),
            ("f (Hz)", Format::Auto),
            ("whirl", Format::Auto),
            ("log dec", Format::Auto),
            ("ζ", Format::Auto),
        ],
    );
    for c in c {
        t.rows.push(vec![
            Cell::num(c.rpm),
            Cell::num(c.frequency_hz),
            Cell::text(whirl_name(c.whirl)),
            Cell::num(c.log_dec),
            Cell::num(c.damping_ratio),
        ]);
    }
    t
}

/// The rotating loads of the unbalance.
pub fn forcing(f: &Forcing) -> Table {
    let mut t = Table::new(
        "forcing",
        &[
            ("along", Format::Auto),
            ("then", Format::Auto),
            ("magnitude (kg m or kg m²) × Ω²", Format::Auto),
            ("phase (°)", Format::Fixed(1)),
        ],
    );
    for l in &f.loads {
        t.rows.push(vec![
            Cell::text(&l.dof_a),
            Cell::text(&l.dof_b),
            Cell::num(l.magnitude),
            Cell::num(l.phase_deg),
        ]);
    }
    t
}

/// The peaks in the columns of `rotorgen unbalance` (an unmet margin `no`): the speed and
/// the amplitude (µm or µrad) in one format each; the phase, AF and margins have fixed
/// decimals (or a word).
pub fn peaks(peaks: &[PeakJson]) -> Table {
    let columns: Vec<(&str, Format)> = PEAK_HEADERS.iter().map(|h| (*h, Format::Auto)).collect();
    let mut t = Table::new("peaks", &columns);
    for (p, words) in peaks.iter().zip(peak_rows(peaks, "no")) {
        let mut row: Vec<Cell> = words.into_iter().map(Cell::Text).collect();
        row[1] = Cell::num(p.rpm);
        if !p.resonance {
            row[2] = Cell::Number {
                value: p.amplitude * 1e6,
                suffix: format!(" µ{}", p.unit),
            };
        }
        t.rows.push(row);
    }
    t
}

/// A matrix (a list of rows) with the coordinate names along both sides.
pub fn matrix(rows: &[Vec<f64>], dofs: &[String]) -> Table {
    let columns: Vec<(&str, Format)> = std::iter::once("")
        .chain(dofs.iter().map(String::as_str))
        .map(|h| (h, Format::Auto))
        .collect();
    let mut t = Table::new("matrix", &columns);
    for (i, r) in rows.iter().enumerate() {
        let name = dofs.get(i).cloned().unwrap_or_default();
        t.rows.push(
            std::iter::once(Cell::Text(name))
                .chain(r.iter().map(|&x| Cell::num(x)))
                .collect(),
        );
    }
    t
}
