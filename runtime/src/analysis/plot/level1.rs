//! Level I stability: the log dec of the least-damped forward mode against the applied
//! cross-coupling Q.

use plotters::prelude::*;

use super::common::*;
use crate::analysis::error::AnalysisError;
use crate::analysis::level1::Level1;

/// The colour of the q_A line.
const ANTICIPATED: RGBColor = RGBColor(30, 130, 60);

/// Log dec against Q (N/m), with the stability limit δ = 0, the threshold Q0 (dashed black)
/// and the anticipated cross-coupling q_A (dashed green) when given.
pub fn level1_svg(r: &Level1) -> Result<String, AnalysisError> {
    let qs = || r.curve.iter().map(|p| p.q);
    let ds = || r.curve.iter().map(|p| p.log_dec);
    let (x0, x1) = padded(qs(), 0.0, true);
    let (y0, y1) = padded(ds().chain([0.0]), 0.08, true);
    let mut entries = vec![
        (
            Mark::Line(Stroke::solid(FORWARD, 2.0)),
            "least-damped forward mode".to_string(),
        ),
        (
            Mark::Line(Stroke::solid(BLACK, 1.5)),
            "stability limit δ = 0".into(),
        ),
    ];
    if let Some(t) = r.threshold {
        entries.push((
            Mark::Line(Stroke::dashed(BLACK, 1.5)),
            format!("Q0 = {} N/m", number(t)),
        ));
    }
    if let Some(a) = r.q_a {
        entries.push((
            Mark::Line(Stroke::dashed(ANTICIPATED, 1.5)),
            format!("q_A = {} N/m", number(a)),
        ));
    }
    let legend = Legend { entries };
    let mut svg = String::new();
    let curves = {
        let full = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        full.fill(&WHITE).map_err(plot_err)?;
        let title = format!("Level I stability at {} rpm", number(r.speed_rpm));
        let root = full.titled(&title, (FONT, 26)).map_err(plot_err)?;
        let (strip, body) = root.split_vertically(legend.height(SIZE.0 - 90));
        let mut chart = ChartBuilder::on(&body)
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(72)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_desc("Cross-coupled stiffness Q (N/m)")
            .y_desc("Logarithmic decrement δ (–)")
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(plot_err)?;
        legend.draw(&strip, 88)?;
        let mut curves = Curves::new(&chart);
        curves.line([(x0, 0.0), (x1, 0.0)], Stroke::solid(BLACK, 1.5));
        if let Some(t) = r.threshold {
            curves.line([(t, y0), (t, y1)], Stroke::dashed(BLACK, 1.5));
        }
        if let Some(a) = r.q_a {
            curves.line([(a, y0), (a, y1)], Stroke::dashed(ANTICIPATED, 1.5));
        }
        curves.line(qs().zip(ds()), Stroke::solid(FORWARD, 2.0));
        full.present().map_err(plot_err)?;
        curves
    };
    let id = plot_id("level1", qs().chain(ds()));
    curves.append_to(&mut svg, &id);
    Ok(svg)
}
