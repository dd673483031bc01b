//! The Campbell diagram.

use plotters::prelude::*;

use super::common::*;
use crate::analysis::campbell::CampbellDiagram;
use crate::analysis::critical::CriticalSpeed;
use crate::analysis::error::AnalysisError;

/// Options of [`campbell_svg_with`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CampbellPlot {
    /// The top of the frequency axis (Hz); default [`campbell_frequency_limit`].
    pub max_frequency_hz: Option<f64>,
}

/// The margin above the highest excitation frequency at the top speed.
const EXCITATION_MARGIN: f64 = 1.25;

/// The default top of the Campbell frequency axis (Hz): the highest excitation order at the
/// top speed with a 25 % margin, as API 684 plots do (the modes far above any excitation
/// cannot be crossed and would squeeze the critical speeds into the bottom of the plot);
/// raised to show the lowest mode when every mode lies above that.
pub fn campbell_frequency_limit(diagram: &CampbellDiagram, harmonics: &[f64]) -> f64 {
    let top_rpm = diagram.speeds_rpm.iter().copied().fold(0.0, f64::max);
    let order = harmonics.iter().copied().fold(0.0, f64::max);
    let excitation = order * top_rpm / 60.0 * EXCITATION_MARGIN;
    let lowest_mode = diagram
        .tracks
        .iter()
        .filter_map(|t| {
            t.points
                .iter()
                .map(|p| p.frequency_hz)
                .filter(|f| f.is_finite())
                .reduce(f64::max)
        })
        .fold(f64::INFINITY, f64::min);
    let y = if lowest_mode.is_finite() {
        excitation.max(lowest_mode * 1.15)
    } else {
        excitation
    };
    if y > 0.0 && y.is_finite() { y } else { 1.0 }
}

/// Campbell diagram: damped natural frequency (Hz) of every tracked mode versus speed (rpm),
/// coloured by whirl at each point, the excitation lines `harmonics` × running speed, and the
/// `critical` speeds marked; the frequency axis as [`campbell_frequency_limit`].
pub fn campbell_svg(
    diagram: &CampbellDiagram,
    critical: &[CriticalSpeed],
    harmonics: &[f64],
) -> Result<String, AnalysisError> {
    campbell_svg_with(diagram, critical, harmonics, &CampbellPlot::default())
}

/// [`campbell_svg`] with options. The legend sits above the plot and the excitation labels
/// outside its right or top edge, so neither covers a curve or a critical speed.
pub fn campbell_svg_with(
    diagram: &CampbellDiagram,
    critical: &[CriticalSpeed],
    harmonics: &[f64],
    options: &CampbellPlot,
) -> Result<String, AnalysisError> {
    let y1 = match options.max_frequency_hz {
        Some(f) if f.is_finite() && f > 0.0 => f,
        Some(f) => {
            return Err(AnalysisError::InvalidInput(format!(
                "the maximum frequency of a Campbell diagram must be positive, got {f}"
            )));
        }
        None => campbell_frequency_limit(diagram, harmonics),
    };
    let (x0, x1) = padded(diagram.speeds_rpm.iter().copied(), 0.0, false);
    let mut entries = whirl_legend();
    entries.push((
        Mark::Line(Stroke::solid(BLACK, 1.0)),
        "excitation n × speed".into(),
    ));
    if !critical.is_empty() {
        entries.push((Mark::Circle(BLACK), "critical speed".into()));
    }
    let legend = Legend { entries };
    let mut svg = String::new();
    let curves = {
        let full = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        full.fill(&WHITE).map_err(plot_err)?;
        let root = full
            .titled("Campbell diagram", (FONT, 26))
            .map_err(plot_err)?;
        let (strip, body) = root.split_vertically(legend.height(SIZE.0 - 90));
        let mut chart = ChartBuilder::on(&body)
            .margin(16)
            .margin_top(24)
            .margin_right(56)
            .x_label_area_size(52)
            .y_label_area_size(72)
            .build_cartesian_2d(x0..x1, 0.0..y1)
            .map_err(plot_err)?;
        draw_mesh(
            &mut chart,
            "Rotor speed (rpm)",
            "Damped natural frequency (Hz)",
        )?;
        legend.draw(&strip, 88)?;
        let mut curves = Curves::new(&chart);
        // Excitation lines, labelled outside the plot where they leave it.
        for &h in harmonics.iter().filter(|h| **h > 0.0) {
            let end = x1.min(y1 * 60.0 / h);
            curves.line(
                [(x0, h * x0 / 60.0), (end, h * end / 60.0)],
                Stroke::solid(BLACK, 1.0),
            );
            let label = format!("{}X", number(h));
            let (px, py) = curves.pixel((end, h * end / 60.0));
            let (_, top, right, _) = curves.rect();
            let font = (FONT, 16).into_font().color(&BLACK);
            let (at, font) = if end < x1 {
                let w = text_width(&label, 16) as f64;
                ((px - w / 2.0, top - 20.0), font)
            } else {
                ((right + 6.0, py - 8.0), font)
            };
            full.draw(&Text::new(label, (at.0 as i32, at.1 as i32), font))
                .map_err(plot_err)?;
        }
        whirl_curves(&mut curves, &diagram.tracks, |p| p.frequency_hz);
        chart
            .draw_series(critical.iter().filter(|c| c.frequency_hz <= y1).map(|c| {
                let color = whirl_style(c.whirl).0;
                Circle::new((c.speed_rpm, c.frequency_hz), 6, color.stroke_width(2))
            }))
            .map_err(plot_err)?;
        full.present().map_err(plot_err)?;
        curves
    };
    let id = plot_id(
        "campbell",
        diagram
            .tracks
            .iter()
            .flat_map(|t| t.points.iter().map(|p| p.frequency_hz)),
    );
    curves.append_to(&mut svg, &id);
    Ok(svg)
}
