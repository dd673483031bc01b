//! The orbit of a station at one speed.

use num_complex::Complex64;
use plotters::prelude::*;

use super::common::*;
use crate::analysis::UnbalanceResponse;
use crate::analysis::error::AnalysisError;
use crate::analysis::unbalance::OrbitEllipse;
use crate::analysis::whirl::WhirlDirection;

/// Orbit of station `station` at the sweep point `speed_index`: the ellipse traced by
/// `(x, y)` (µm) over one revolution, the position at t = 0 (key phaser) marked, and the
/// sense of whirl shown by arrows.
pub fn orbit_svg(
    response: &UnbalanceResponse,
    stations: &[crate::analysis::Station],
    station: &str,
    speed_index: usize,
) -> Result<String, AnalysisError> {
    let st = stations
        .iter()
        .find(|s| &*s.name == station)
        .ok_or_else(|| {
            AnalysisError::InvalidInput(format!(
                "no station `{station}`; stations: {}",
                stations
                    .iter()
                    .map(|s| &*s.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })?;
    let q = response.complex.get(speed_index).ok_or_else(|| {
        AnalysisError::InvalidInput(format!(
            "speed index {speed_index} outside the sweep of {}",
            response.complex.len()
        ))
    })?;
    let (x, y) = (q[st.x] * 1e6, q[st.y] * 1e6);
    // Axis names and units from the coordinates themselves: an angle in µrad, never µm.
    let unit = |i: usize| match response.dofs.get(i).map(|d| d.unit) {
        Some("rad") => "µrad",
        _ => "µm",
    };
    let name = |i: usize| {
        response
            .dofs
            .get(i)
            .map_or_else(|| format!("q{i}"), |d| d.dof.clone())
    };
    let (ux, uy) = (unit(st.x), unit(st.y));
    let (nx, ny) = (name(st.x), name(st.y));
    let place = if station.trim().is_empty() {
        format!("{nx}, {ny}")
    } else {
        format!("station {station}")
    };
    let semi_unit = if ux == uy { ux } else { "µm, µrad" };
    let e = OrbitEllipse::from_amplitudes(x, y);
    let at = |t: f64| {
        let r = Complex64::from_polar(1.0, t);
        ((x * r).re, (y * r).re)
    };
    let pts: Vec<(f64, f64)> = (0..=360).map(|k| at((k as f64).to_radians())).collect();
    let r = e.semi_major.max(f64::MIN_POSITIVE) * 1.2;
    let sense = match e.direction {
        WhirlDirection::Forward => "forward",
        WhirlDirection::Backward => "backward",
        WhirlDirection::Planar => "planar",
        _ => "no motion",
    };
    let mut svg = String::new();
    {
        let side = SIZE.1 + 60;
        let root = SVGBackend::with_string(&mut svg, (side + 60, side)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                {
                    let rpm = response.speeds_rpm[speed_index];
                    let unstable = response
                        .stability_onset_rad_s
                        .is_some_and(|o| response.speeds_rad_s[speed_index] >= o);
                    if unstable {
                        format!(
                            "Orbit at {place}, {} rpm: above the stability onset, no steady orbit",
                            number(rpm.round())
                        )
                    } else {
                        format!(
                            "Orbit at {place}, {} rpm ({sense} whirl)",
                            number(rpm.round())
                        )
                    }
                },
                (FONT, 22),
            )
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(80)
            .build_cartesian_2d(-r..r, -r..r)
            .map_err(plot_err)?;
        draw_mesh(&mut chart, format!("{nx} ({ux})"), format!("{ny} ({uy})"))?;
        let color = whirl_style(e.direction).0;
        chart
            .draw_series(LineSeries::new(pts, color.stroke_width(2)))
            .map_err(plot_err)?;
        // Arrow heads along the orbit, pointing in the direction of motion.
        for k in 0..4 {
            let t = (45.0 + 90.0 * k as f64).to_radians();
            let (p, p2) = (at(t), at(t + 0.08));
            let (dx, dy) = (p2.0 - p.0, p2.1 - p.1);
            let len = (dx * dx + dy * dy).sqrt().max(f64::MIN_POSITIVE);
            let (ux, uy) = (dx / len * r * 0.05, dy / len * r * 0.05);
            let tip = (p.0 + ux, p.1 + uy);
            let left = (p.0 - uy * 0.6, p.1 + ux * 0.6);
            let right = (p.0 + uy * 0.6, p.1 - ux * 0.6);
            chart
                .draw_series([Polygon::new(vec![tip, left, right], color.filled())])
                .map_err(plot_err)?;
        }
        let p0 = at(0.0);
        chart
            .draw_series([Circle::new(p0, 6, BLACK.filled())])
            .map_err(plot_err)?
            .label("position at t = 0 (key phaser)")
            .legend(|(x, y)| Circle::new((x + 10, y), 5, BLACK.filled()));
        chart
            .draw_series(LineSeries::new(
                std::iter::empty::<(f64, f64)>(),
                color.stroke_width(2),
            ))
            .map_err(plot_err)?
            .label(format!(
                "semi-axes {} / {} {semi_unit}, inclination {}°",
                number(e.semi_major),
                number(e.semi_minor),
                number((e.inclination_deg * 10.0).round() / 10.0)
            ))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 15)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}
