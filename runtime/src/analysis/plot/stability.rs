//! Logarithmic decrement versus speed.

use plotters::prelude::*;

use super::common::*;
use crate::analysis::campbell::CampbellDiagram;
use crate::analysis::error::AnalysisError;

/// The usual acceptance line of the logarithmic decrement (API 684: δ ≥ 0.1).
pub const LOG_DEC_ACCEPTANCE: f64 = 0.1;

/// The scale of the log-dec axis: linear, or symmetric-logarithmic (linear within ±`c`,
/// logarithmic beyond) when the decrements span decades, so that a mode with δ ≈ 5e-4 stays
/// apart from δ = 0 next to one with δ ≈ 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LogDecScale {
    /// Linear.
    Linear,
    /// `y = sign(δ) log10(1 + |δ|/c)`.
    SymLog(f64),
}

impl LogDecScale {
    /// The scale for these decrements: symmetric-log when the smallest non-zero |δ| is below
    /// 2 % of the largest, with `c` the decade of the smallest (at least 1e-6).
    pub fn for_values(values: impl Iterator<Item = f64>) -> Self {
        let (lo, hi) = values
            .filter(|v| v.is_finite() && *v != 0.0)
            .map(f64::abs)
            .fold((f64::INFINITY, 0.0_f64), |(a, b), v| (a.min(v), b.max(v)));
        if hi > 0.0 && lo < 0.02 * hi {
            LogDecScale::SymLog(10f64.powf(lo.log10().floor()).max(1e-6))
        } else {
            LogDecScale::Linear
        }
    }

    /// The axis coordinate of δ.
    pub fn to_axis(self, d: f64) -> f64 {
        match self {
            LogDecScale::Linear => d,
            LogDecScale::SymLog(c) => d.signum() * (d.abs() / c).ln_1p() / std::f64::consts::LN_10,
        }
    }

    /// The δ at axis coordinate `y`.
    pub fn from_axis(self, y: f64) -> f64 {
        match self {
            LogDecScale::Linear => y,
            LogDecScale::SymLog(c) => y.signum() * c * (10f64.powf(y.abs()) - 1.0),
        }
    }
}

/// Logarithmic decrement of every tracked mode versus speed (rpm), coloured by whirl, each
/// curve named by its mode number at its right end; the stability limit δ = 0 in black and
/// the usual acceptance line δ = 0.1 dashed. The axis is symmetric-logarithmic when the
/// decrements span decades ([`LogDecScale::for_values`]).
pub fn log_dec_svg(diagram: &CampbellDiagram) -> Result<String, AnalysisError> {
    let values = || {
        diagram
            .tracks
            .iter()
            .flat_map(|t| t.points.iter().map(|p| p.log_dec))
    };
    let scale = LogDecScale::for_values(values().chain([LOG_DEC_ACCEPTANCE]));
    let (x0, x1) = padded(diagram.speeds_rpm.iter().copied(), 0.0, false);
    let (y0, y1) = padded(
        values()
            .chain([LOG_DEC_ACCEPTANCE * 1.2])
            .map(|d| scale.to_axis(d)),
        0.05,
        true,
    );
    let mut entries = whirl_legend();
    entries.push((
        Mark::Line(Stroke::solid(BLACK, 1.5)),
        "stability limit δ = 0".into(),
    ));
    entries.push((
        Mark::Line(Stroke::dashed(ACCEPTANCE, 1.5)),
        "usual acceptance δ = 0.1".into(),
    ));
    let legend = Legend { entries };
    let mut svg = String::new();
    let curves = {
        let full = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        full.fill(&WHITE).map_err(plot_err)?;
        let title = match scale {
            LogDecScale::Linear => "Stability: logarithmic decrement".to_string(),
            LogDecScale::SymLog(c) => format!(
                "Stability: logarithmic decrement (logarithmic beyond ±{})",
                number(c)
            ),
        };
        let root = full.titled(&title, (FONT, 26)).map_err(plot_err)?;
        let (strip, body) = root.split_vertically(legend.height(SIZE.0 - 90));
        let mut chart = ChartBuilder::on(&body)
            .margin(16)
            .margin_right(76)
            .x_label_area_size(52)
            .y_label_area_size(72)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(plot_err)?;
        let y_ticks = symlog_ticks(scale, (y0, y1));
        let mut mesh = chart.configure_mesh();
        mesh.x_label_formatter(&tick)
            .x_desc("Rotor speed (rpm)")
            .y_desc("Logarithmic decrement δ (–)")
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 18))
            .light_line_style(RGBColor(235, 235, 235));
        let fmt = |y: &f64| number(scale.from_axis(*y));
        if y_ticks.is_empty() {
            mesh.y_label_formatter(&tick);
        } else {
            mesh.y_labels(0).disable_y_mesh().y_label_formatter(&fmt);
        }
        mesh.draw().map_err(plot_err)?;
        legend.draw(&strip, 88)?;
        let mut curves = Curves::new(&chart);
        draw_symlog_ticks(&full, &mut curves, &y_ticks, scale)?;
        curves.line([(x0, 0.0), (x1, 0.0)], Stroke::solid(BLACK, 1.5));
        let a = scale.to_axis(LOG_DEC_ACCEPTANCE);
        curves.line([(x0, a), (x1, a)], Stroke::dashed(ACCEPTANCE, 1.5));
        whirl_curves(&mut curves, &diagram.tracks, |p| scale.to_axis(p.log_dec));
        label_tracks(&full, &curves, diagram, scale)?;
        full.present().map_err(plot_err)?;
        curves
    };
    let id = plot_id("logdec", values());
    curves.append_to(&mut svg, &id);
    Ok(svg)
}

/// The colour of the acceptance line.
const ACCEPTANCE: RGBColor = RGBColor(30, 130, 60);

/// The δ values of the ticks of a symmetric-log axis over axis range `y` (none for linear).
fn symlog_ticks(scale: LogDecScale, (y0, y1): (f64, f64)) -> Vec<f64> {
    let LogDecScale::SymLog(c) = scale else {
        return Vec::new();
    };
    let mut out = vec![0.0];
    let mut v = c;
    while v < 1e6 {
        for d in [v, -v] {
            let y = scale.to_axis(d);
            if y >= y0 && y <= y1 {
                out.push(d);
            }
        }
        v *= 10.0;
    }
    out
}

/// Grid lines and labels of the symmetric-log ticks (the mesh draws none on that axis).
fn draw_symlog_ticks<DB: DrawingBackend>(
    full: &DrawingArea<DB, plotters::coord::Shift>,
    curves: &mut Curves,
    ticks: &[f64],
    scale: LogDecScale,
) -> Result<(), AnalysisError> {
    let (l, _, r, _) = curves.rect();
    let (x0, x1) = (curves.data_x(l), curves.data_x(r));
    for &d in ticks {
        let y = scale.to_axis(d);
        curves.line(
            [(x0, y), (x1, y)],
            Stroke::solid(RGBColor(225, 225, 225), 1.0),
        );
        let (_, py) = curves.pixel((x0, y));
        let label = number(d);
        let w = text_width(&label, 16) as f64;
        full.draw(&Text::new(
            label,
            ((l - 10.0 - w) as i32, (py - 8.0) as i32),
            (FONT, 16).into_font().color(&BLACK),
        ))
        .map_err(plot_err)?;
        full.draw(&PathElement::new(
            vec![
                ((l - 5.0) as i32, py.round() as i32),
                (l as i32, py.round() as i32),
            ],
            BLACK.stroke_width(1),
        ))
        .map_err(plot_err)?;
    }
    Ok(())
}

/// "mode k" at the right end of each track, in the right margin, spread apart vertically.
fn label_tracks<DB: DrawingBackend>(
    full: &DrawingArea<DB, plotters::coord::Shift>,
    curves: &Curves,
    diagram: &CampbellDiagram,
    scale: LogDecScale,
) -> Result<(), AnalysisError> {
    let (_, top, right, bottom) = curves.rect();
    let mut labels: Vec<(f64, usize, RGBColor)> = diagram
        .tracks
        .iter()
        .filter_map(|t| {
            let p = t.points.last()?;
            let (_, y) = curves.pixel((p.speed_rpm, scale.to_axis(p.log_dec)));
            Some((y.clamp(top, bottom), t.id + 1, whirl_style(p.whirl).0))
        })
        .collect();
    labels.sort_by(|a, b| a.0.total_cmp(&b.0));
    spread(&mut labels, 15.0);
    for (y, k, color) in labels {
        full.draw(&Text::new(
            format!("mode {k}"),
            ((right + 6.0) as i32, (y - 7.0) as i32),
            (FONT, 14).into_font().color(&color),
        ))
        .map_err(plot_err)?;
    }
    Ok(())
}

/// Moves sorted label positions apart to at least `gap` px, keeping their mean.
fn spread<T>(labels: &mut [(f64, T, RGBColor)], gap: f64) {
    for i in 1..labels.len() {
        if labels[i].0 < labels[i - 1].0 + gap {
            labels[i].0 = labels[i - 1].0 + gap;
        }
    }
}
