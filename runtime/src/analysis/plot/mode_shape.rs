//! Mode shapes along the shaft.

use num_complex::Complex64;
use plotters::prelude::*;

use super::common::*;
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::ModalAnalysis;
use crate::analysis::stations::Station;

/// Mode shapes along the shaft: for each mode in `modes` (indices into `modal.modes`), the x
/// (solid) and y (dashed) displacement of each station against its axial position (m), at the
/// instant of the largest station displacement, normalized to 1. Needs station positions.
pub fn mode_shapes_svg(
    modal: &ModalAnalysis,
    stations: &[Station],
    modes: &[usize],
) -> Result<String, AnalysisError> {
    let mut placed: Vec<(&Station, f64)> = stations
        .iter()
        .filter_map(|s| s.position.map(|p| (s, p)))
        .collect();
    if placed.len() < 2 {
        return Err(AnalysisError::InvalidInput(
            "mode-shape plots need axial positions of at least two stations".into(),
        ));
    }
    placed.sort_by(|a, b| a.1.total_cmp(&b.1));
    if let Some(&bad) = modes.iter().find(|&&m| m >= modal.modes.len()) {
        return Err(AnalysisError::InvalidInput(format!(
            "mode {bad} does not exist ({} modes)",
            modal.modes.len()
        )));
    }
    let (z0, z1) = (placed[0].1, placed[placed.len() - 1].1);
    let pad = (z1 - z0) * 0.04;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = shape_chart(
            &root,
            format!("Mode shapes at {:.0} rpm", modal.speed_rpm),
            (z0 - pad, z1 + pad),
            (-1.15, 1.6),
        )?;
        for (k, &m) in modes.iter().enumerate() {
            let mode = &modal.modes[m];
            // Rotate the phase so that the largest station displacement is real and positive.
            let big = placed
                .iter()
                .flat_map(|(s, _)| [mode.shape[s.x], mode.shape[s.y]])
                .fold(Complex64::default(), |a, v| {
                    if v.norm() > a.norm() { v } else { a }
                });
            let scale = if big.norm() > 0.0 {
                big.inv()
            } else {
                Complex64::new(1.0, 0.0)
            };
            let color = palette(k);
            let xs: Vec<(f64, f64)> = placed
                .iter()
                .map(|(s, z)| (*z, (mode.shape[s.x] * scale).re))
                .collect();
            let ys: Vec<(f64, f64)> = placed
                .iter()
                .map(|(s, z)| (*z, (mode.shape[s.y] * scale).re))
                .collect();
            chart
                .draw_series(LineSeries::new(xs.clone(), color.stroke_width(2)))
                .map_err(plot_err)?
                .label(mode_label(m, mode))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            chart
                .draw_series(DashedLineSeries::new(
                    ys.clone(),
                    6,
                    4,
                    color.stroke_width(2),
                ))
                .map_err(plot_err)?;
            chart
                .draw_series(
                    xs.iter()
                        .chain(&ys)
                        .map(|&p| Circle::new(p, 3, color.filled())),
                )
                .map_err(plot_err)?;
        }
        chart
            .draw_series(DashedLineSeries::new(
                std::iter::empty::<(f64, f64)>(),
                6,
                4,
                BLACK.stroke_width(1),
            ))
            .map_err(plot_err)?
            .label("solid: x, dashed: y")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 8, y)], BLACK.stroke_width(1)));
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 15)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}
