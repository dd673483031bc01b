//! Logarithmic decrement versus speed.

use plotters::prelude::*;

use super::common::*;
use crate::analysis::campbell::CampbellDiagram;
use crate::analysis::error::AnalysisError;

/// Logarithmic decrement of every tracked mode versus speed (rpm), coloured by whirl; the
/// stability limit δ = 0 drawn in black.
pub fn log_dec_svg(diagram: &CampbellDiagram) -> Result<String, AnalysisError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let (x0, x1) = padded(diagram.speeds_rpm.iter().copied(), 0.0, false);
        let (y0, y1) = padded(
            diagram
                .tracks
                .iter()
                .flat_map(|t| t.points.iter().map(|p| p.log_dec)),
            0.05,
            true,
        );
        // Head room for the legend.
        let y1 = y1 + 0.3 * (y1 - y0);
        let mut chart = ChartBuilder::on(&root)
            .caption("Stability: logarithmic decrement", (FONT, 26))
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(72)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(plot_err)?;
        draw_mesh(&mut chart, "Rotor speed (rpm)", "Logarithmic decrement (–)")?;
        chart
            .draw_series(LineSeries::new(
                [(x0, 0.0), (x1, 0.0)],
                BLACK.stroke_width(2),
            ))
            .map_err(plot_err)?;
        // Tracks, in runs of equal whirl, with their legend entries.
        draw_whirl_tracks(&mut chart, &diagram.tracks, |p| p.log_dec)?;
        chart
            .draw_series(LineSeries::new(
                std::iter::empty::<(f64, f64)>(),
                BLACK.stroke_width(2),
            ))
            .map_err(plot_err)?
            .label("stability limit (δ = 0)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 16)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}
