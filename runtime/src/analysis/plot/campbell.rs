//! The Campbell diagram.

use plotters::prelude::*;

use super::common::*;
use crate::analysis::campbell::CampbellDiagram;
use crate::analysis::critical::CriticalSpeed;
use crate::analysis::error::AnalysisError;

/// Campbell diagram: damped natural frequency (Hz) of every tracked mode versus speed (rpm),
/// coloured by whirl at each point, the excitation lines `harmonics` × running speed, and the
/// `critical` speeds marked.
pub fn campbell_svg(
    diagram: &CampbellDiagram,
    critical: &[CriticalSpeed],
    harmonics: &[f64],
) -> Result<String, AnalysisError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let (x0, x1) = padded(diagram.speeds_rpm.iter().copied(), 0.0, false);
        let fmax = diagram
            .tracks
            .iter()
            .flat_map(|t| t.points.iter().map(|p| p.frequency_hz))
            .fold(0.0, f64::max);
        let (_, y1) = padded([0.0, fmax].into_iter(), 0.05, true);
        let mut chart = ChartBuilder::on(&root)
            .caption("Campbell diagram", (FONT, 26))
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(72)
            .build_cartesian_2d(x0..x1, 0.0..y1)
            .map_err(plot_err)?;
        draw_mesh(
            &mut chart,
            "Rotor speed (rpm)",
            "Damped natural frequency (Hz)",
        )?;
        // Excitation lines.
        for &h in harmonics {
            let end = (x1).min(y1 * 60.0 / h);
            chart
                .draw_series(LineSeries::new(
                    [(x0, h * x0 / 60.0), (end, h * end / 60.0)],
                    BLACK.stroke_width(1),
                ))
                .map_err(plot_err)?;
            let label = if h.fract() == 0.0 {
                format!("{h:.0}X")
            } else {
                format!("{h}X")
            };
            let (lx, ly) = (end * 0.97, h * end * 0.97 / 60.0);
            chart
                .draw_series([Text::new(
                    label,
                    (lx, ly),
                    (FONT, 16).into_font().color(&BLACK),
                )])
                .map_err(plot_err)?;
        }
        // Tracks, in runs of equal whirl, with their legend entries.
        draw_whirl_tracks(&mut chart, &diagram.tracks, |p| p.frequency_hz)?;
        // Critical speeds.
        chart
            .draw_series(critical.iter().map(|c| {
                let color = whirl_style(c.whirl).0;
                Circle::new((c.speed_rpm, c.frequency_hz), 6, color.stroke_width(2))
            }))
            .map_err(plot_err)?;
        chart
            .draw_series(LineSeries::new(
                std::iter::empty::<(f64, f64)>(),
                BLACK.stroke_width(1),
            ))
            .map_err(plot_err)?
            .label("excitation n × speed")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(1)));
        if !critical.is_empty() {
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                .map_err(plot_err)?
                .label("critical speed")
                .legend(|(x, y)| Circle::new((x + 10, y), 6, BLACK.stroke_width(2)));
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 16)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}
