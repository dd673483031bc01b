//! The undamped critical speed map on log–log axes (API 684).

use plotters::prelude::*;

use super::common::*;
use crate::analysis::error::AnalysisError;
use crate::analysis::ucs::{SHOWN, UcsMap};

/// The colour of the bearings' stiffness curves.
const BEARING: RGBColor = RGBColor(40, 40, 40);

/// The critical speed map: the lowest [`SHOWN`] critical speeds (rpm) against the bearing
/// stiffness (N/m) on log–log axes, one colour each, with every real bearing's kxx (solid)
/// and kyy (dashed) over speed drawn on it: where they cross a critical speed curve is that
/// critical speed on the real bearings.
pub fn ucs_svg(map: &UcsMap) -> Result<String, AnalysisError> {
    let k = &map.stiffness_n_per_m;
    let (kmin, kmax) = padded(k.iter().map(|v| v.log10()), 0.0, false);
    let (s0, s1) = map.speed_range_rpm;
    let (y0, y1) = (s0.log10(), s1.log10());
    let mut entries: Vec<(Mark, String)> = (0..SHOWN)
        .map(|j| {
            (
                Mark::Line(Stroke::solid(palette(j), 2.0)),
                format!("critical speed {}", j + 1),
            )
        })
        .collect();
    entries.push((
        Mark::Line(Stroke::solid(BEARING, 1.5)),
        "bearing kxx".into(),
    ));
    entries.push((
        Mark::Line(Stroke::dashed(BEARING, 1.5)),
        "bearing kyy".into(),
    ));
    let legend = Legend { entries };
    let mut svg = String::new();
    let curves = {
        let full = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        full.fill(&WHITE).map_err(plot_err)?;
        let root = full
            .titled("Undamped critical speed map", (FONT, 26))
            .map_err(plot_err)?;
        let (strip, body) = root.split_vertically(legend.height(SIZE.0 - 90));
        let mut chart = ChartBuilder::on(&body)
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(82)
            .build_cartesian_2d(kmin..kmax, y0..y1)
            .map_err(plot_err)?;
        // Labels at whole decades only (the grid keeps plotters' steps).
        let power = |v: &f64| {
            if (v - v.round()).abs() < 1e-9 {
                number(10f64.powf(v.round()))
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .x_label_formatter(&power)
            .y_label_formatter(&power)
            .x_desc("Bearing stiffness (N/m), logarithmic")
            .y_desc("Critical speed (rpm), logarithmic")
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(plot_err)?;
        legend.draw(&strip, 88)?;
        let mut curves = Curves::new(&chart);
        for j in 0..SHOWN {
            let points = k.iter().zip(&map.critical_speeds_rpm).map(|(k, s)| {
                let y = s.get(j).map_or(f64::NAN, |v| v.log10());
                (k.log10(), y)
            });
            curves.line(points, Stroke::solid(palette(j), 2.0));
        }
        for b in &map.bearings {
            for (values, stroke) in [
                (&b.kxx, Stroke::solid(BEARING, 1.5)),
                (&b.kyy, Stroke::dashed(BEARING, 1.5)),
            ] {
                let points = values
                    .iter()
                    .zip(&b.speeds_rpm)
                    .map(|(k, s)| (if *k > 0.0 { k.log10() } else { f64::NAN }, s.log10()));
                curves.line(points, stroke);
            }
        }
        full.present().map_err(plot_err)?;
        curves
    };
    let id = plot_id("ucs", k.iter().copied());
    curves.append_to(&mut svg, &id);
    Ok(svg)
}
