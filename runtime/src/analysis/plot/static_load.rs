//! The static load: the deflection under gravity along the rotor and, for a station rotor,
//! the bending moment along the shaft.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::common::*;
use crate::analysis::error::AnalysisError;
use crate::analysis::static_load::StaticLoad;

/// The colour of the moment curve.
const MOMENT: RGBColor = RGBColor(205, 40, 40);

/// The y deflection (µm) at the stations against their axial position (station index when
/// no positions are known), and below it the bending moment along a station rotor's shaft.
pub fn static_svg(r: &StaticLoad) -> Result<String, AnalysisError> {
    let z: Vec<f64> = r
        .deflection
        .iter()
        .enumerate()
        .map(|(i, d)| d.z.unwrap_or(i as f64))
        .collect();
    let sag: Vec<(f64, f64)> = z
        .iter()
        .zip(&r.deflection)
        .map(|(z, d)| (*z, d.y * 1e6))
        .collect();
    let moment: Vec<(f64, f64)> = r.sections.iter().map(|s| (s.z, s.moment)).collect();
    let mut svg = String::new();
    let layers = {
        let full = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        full.fill(&WHITE).map_err(plot_err)?;
        let title = format!("Static load: gravity {} m/s² along −y", number(r.gravity));
        let root = full.titled(&title, (FONT, 26)).map_err(plot_err)?;
        let mut layers = Vec::new();
        if moment.is_empty() {
            layers.push(panel(&root, &sag, "y deflection (µm)", FORWARD)?);
        } else {
            let (top, bottom) = root.split_vertically(SIZE.1 / 2 - 20);
            layers.push(panel(&top, &sag, "y deflection (µm)", FORWARD)?);
            layers.push(panel(&bottom, &moment, "bending moment (N m)", MOMENT)?);
        }
        full.present().map_err(plot_err)?;
        layers
    };
    for (i, l) in layers.into_iter().enumerate() {
        let id = plot_id(&format!("static{i}"), sag.iter().map(|p| p.1));
        l.append_to(&mut svg, &id);
    }
    Ok(svg)
}

/// One panel: `points` against the axial position, a zero line.
fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    points: &[(f64, f64)],
    y_desc: &str,
    color: RGBColor,
) -> Result<Curves, AnalysisError> {
    let (x0, x1) = padded(points.iter().map(|p| p.0), 0.02, false);
    let (y0, y1) = padded(points.iter().map(|p| p.1), 0.08, true);
    let mut chart = ChartBuilder::on(area)
        .margin(16)
        .margin_right(40)
        .x_label_area_size(46)
        .y_label_area_size(82)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc("Axial position z (m)")
        .y_desc(y_desc)
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_err)?;
    let mut curves = Curves::new(&chart);
    curves.line([(x0, 0.0), (x1, 0.0)], Stroke::solid(BLACK, 1.0));
    curves.line(points.iter().copied(), Stroke::solid(color, 2.0));
    Ok(curves)
}
