//! The one home of the mode-shape plots (at stations, and along a station rotor's shaft):
//! the checks, the normalization, the chart, the legend above the plot and the curves at
//! sub-pixel precision.

use num_complex::Complex64;
use plotters::prelude::*;

use super::common::*;
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::ModalAnalysis;

/// One mode of a mode-shape plot, in data coordinates (axial position z in m, normalized
/// displacement).
pub(crate) struct ShapeSeries {
    /// The legend entry ([`mode_label`]).
    pub label: String,
    /// x along the shaft (solid).
    pub x: Vec<(f64, f64)>,
    /// y along the shaft (dashed).
    pub y: Vec<(f64, f64)>,
    /// Dots: the values at the stations or nodes.
    pub dots: Vec<(f64, f64)>,
}

/// A mode-shape plot: the title, the axial range, the modes, and marks on the axis (a
/// bearing or seal: position, colour) with their legend entries.
pub(crate) struct ShapePlot<'a> {
    /// The title (without empty fields).
    pub title: String,
    /// The axial range of the data (m); padded here.
    pub z: (f64, f64),
    /// The modes, in palette order.
    pub series: &'a [ShapeSeries],
    /// Marks on the bottom of the plot: axial position (m) and colour.
    pub marks: Vec<(f64, RGBColor)>,
    /// Legend entries after the modes and the x/y styles.
    pub extra_legend: Vec<(Mark, String)>,
}

/// An error unless every index of `modes` is a mode of `modal`.
pub(crate) fn check_modes(modal: &ModalAnalysis, modes: &[usize]) -> Result<(), AnalysisError> {
    match modes.iter().find(|&&m| m >= modal.modes.len()) {
        Some(&bad) => Err(AnalysisError::InvalidInput(format!(
            "mode {bad} does not exist ({} modes)",
            modal.modes.len()
        ))),
        None => Ok(()),
    }
}

/// The factor that turns the largest of `values` real, positive and 1 (the shape at the
/// instant of the largest excursion); 1 when all vanish.
pub(crate) fn normalizer(values: impl Iterator<Item = Complex64>) -> Complex64 {
    let big = values.fold(Complex64::default(), |a, v| {
        if v.norm() > a.norm() { v } else { a }
    });
    if big.norm() > 0.0 {
        big.inv()
    } else {
        Complex64::new(1.0, 0.0)
    }
}

/// The title of a mode-shape plot at `speed_rpm`: "{what} at N rpm".
pub(crate) fn shape_title(what: &str, speed_rpm: f64) -> String {
    format!("{what} at {} rpm", number(speed_rpm))
}

/// Draws the plot: the legend in rows above it (never over a curve), x solid and y dashed
/// per mode with dots, the zero line, the marks on the bottom edge.
pub(crate) fn shapes_svg(plot: &ShapePlot<'_>) -> Result<String, AnalysisError> {
    let (z0, z1) = plot.z;
    let pad = (z1 - z0).max(1e-9) * 0.03;
    let all = plot
        .series
        .iter()
        .flat_map(|s| s.x.iter().chain(&s.y).chain(&s.dots).map(|p| p.1));
    // The data and zero (the largest value is 1 by the normalization): no empty half.
    let (lo, hi) = padded(all.chain([1.0]), 0.06, true);
    let legend = shape_legend(plot);
    let mut svg = String::new();
    let curves = {
        let full = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        full.fill(&WHITE).map_err(plot_err)?;
        let root = full.titled(&plot.title, (FONT, 24)).map_err(plot_err)?;
        let (strip, body) = root.split_vertically(legend.height(SIZE.0 - 100));
        legend.draw(&strip, 88)?;
        let mut chart = ChartBuilder::on(&body)
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(72)
            .build_cartesian_2d(z0 - pad..z1 + pad, lo..hi)
            .map_err(plot_err)?;
        draw_mesh(
            &mut chart,
            "Axial position z (m)",
            "Normalized displacement (–)",
        )?;
        chart
            .draw_series(
                plot.marks
                    .iter()
                    .map(|&(z, c)| TriangleMarker::new((z, lo), 9, c.filled())),
            )
            .map_err(plot_err)?;
        let mut curves = Curves::new(&chart);
        curves.line(
            [(z0 - pad, 0.0), (z1 + pad, 0.0)],
            Stroke::solid(BLACK, 1.0),
        );
        for (k, s) in plot.series.iter().enumerate() {
            let color = palette(k);
            curves.line(s.x.iter().copied(), Stroke::solid(color, 2.0));
            curves.line(s.y.iter().copied(), Stroke::dashed(color, 2.0));
            for &p in &s.dots {
                curves.dot(p, 3.0, color);
            }
        }
        full.present().map_err(plot_err)?;
        curves
    };
    let id = plot_id(
        "shapes",
        plot.series
            .iter()
            .flat_map(|s| s.x.iter().chain(&s.y).map(|p| p.1)),
    );
    curves.append_to(&mut svg, &id);
    Ok(svg)
}

/// The legend: one entry per mode, the x/y line styles, then the plot's own entries.
fn shape_legend(plot: &ShapePlot<'_>) -> Legend {
    let mut entries: Vec<(Mark, String)> = plot
        .series
        .iter()
        .enumerate()
        .map(|(k, s)| (Mark::Line(Stroke::solid(palette(k), 2.0)), s.label.clone()))
        .collect();
    entries.push((Mark::Line(Stroke::solid(BLACK, 2.0)), "x (solid)".into()));
    entries.push((Mark::Line(Stroke::dashed(BLACK, 2.0)), "y (dashed)".into()));
    entries.extend(plot.extra_legend.iter().cloned());
    Legend { entries }
}
