//! Bode and polar plots of an unbalance response.

use plotters::prelude::*;

use super::common::*;
use crate::analysis::error::AnalysisError;
use crate::analysis::unbalance::UnbalanceResponse;

fn find(response: &UnbalanceResponse, dof: &str) -> Result<usize, AnalysisError> {
    response
        .dofs
        .iter()
        .position(|d| d.dof == dof)
        .ok_or_else(|| AnalysisError::UnknownDof {
            name: dof.to_string(),
            known: response
                .dofs
                .iter()
                .map(|d| d.dof.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        })
}

/// The amplitude axis unit of the coordinates `idx`, from their declared units
/// ([`DofResponse::unit`](crate::analysis::DofResponse::unit)).
fn unit_label(response: &UnbalanceResponse, idx: &[usize]) -> &'static str {
    let is_angle = |i: &usize| response.dofs[*i].unit == "rad";
    match (idx.iter().any(|i| !is_angle(i)), idx.iter().any(is_angle)) {
        (true, true) => "µm, µrad",
        (false, true) => "µrad",
        _ => "µm",
    }
}

/// The title of a plot of `response`, with the unstable range when there is one.
fn titled(name: &str, response: &UnbalanceResponse) -> String {
    match unstable_from_rpm(response) {
        Some(n) => format!("{name}: unstable above {n:.0} rpm, no steady response there"),
        None => name.to_string(),
    }
}

/// The stability onset (rpm) if it lies inside the sweep.
fn unstable_from_rpm(response: &UnbalanceResponse) -> Option<f64> {
    let onset = crate::analysis::rad_s_to_rpm(response.stability_onset_rad_s?);
    let last = *response.speeds_rpm.last()?;
    (onset <= last).then_some(onset)
}

/// Shades the speeds above the stability onset (if any) from `y0` to `y1`.
fn shade_unstable(
    chart: &mut SpeedChart<'_, '_>,
    response: &UnbalanceResponse,
    (x1, y0, y1): (f64, f64, f64),
) -> Result<(), AnalysisError> {
    if let Some(n) = unstable_from_rpm(response) {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(n, y0), (x1, y1)],
                RGBColor(205, 40, 40).mix(0.12).filled(),
            )))
            .map_err(plot_err)?;
    }
    Ok(())
}

/// Bode plot: amplitude (µm or µrad) and phase (degrees) versus speed (rpm) of the coordinates
/// `dofs`, in two panels. Speeds above the response's stability onset, if set, are shaded
/// and the title says that there is no steady response there.
pub fn bode_svg(response: &UnbalanceResponse, dofs: &[&str]) -> Result<String, AnalysisError> {
    if dofs.is_empty() {
        return Err(AnalysisError::InvalidInput(
            "a Bode plot needs at least one coordinate".into(),
        ));
    }
    let idx: Vec<usize> = dofs
        .iter()
        .map(|d| find(response, d))
        .collect::<Result<_, _>>()?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (SIZE.0, SIZE.1 + 160)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let root = root
            .titled(&titled("Unbalance response (Bode)", response), (FONT, 24))
            .map_err(plot_err)?;
        let (top, bottom) = root.split_vertically((SIZE.1 + 160 - 40) * 55 / 100);
        let rpm = &response.speeds_rpm;
        let (x0, x1) = padded(rpm.iter().copied(), 0.0, false);
        let amp_max = idx
            .iter()
            .flat_map(|&i| response.dofs[i].amplitude.iter().map(|a| a * 1e6))
            .fold(0.0, f64::max);
        let (_, y1) = padded([0.0, amp_max].into_iter(), 0.05, true);
        let mut chart = ChartBuilder::on(&top)
            .margin(16)
            .margin_right(40)
            .x_label_area_size(44)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, 0.0..y1)
            .map_err(plot_err)?;
        let unit = unit_label(response, &idx);
        draw_mesh(
            &mut chart,
            "Rotor speed (rpm)",
            format!("Amplitude ({unit}, 0-peak)"),
        )?;
        shade_unstable(&mut chart, response, (x1, 0.0, y1))?;
        for (k, &i) in idx.iter().enumerate() {
            let color = palette(k);
            let d = &response.dofs[i];
            chart
                .draw_series(LineSeries::new(
                    rpm.iter().zip(&d.amplitude).map(|(&s, &a)| (s, a * 1e6)),
                    color.stroke_width(2),
                ))
                .map_err(plot_err)?
                .label(d.dof.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 16)?;
        let mut chart = ChartBuilder::on(&bottom)
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, -180.0..180.0)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_desc("Rotor speed (rpm)")
            .y_desc("Phase (deg)")
            .y_labels(9)
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(plot_err)?;
        shade_unstable(&mut chart, response, (x1, -180.0, 180.0))?;
        for (k, &i) in idx.iter().enumerate() {
            let color = palette(k);
            let d = &response.dofs[i];
            // Break the line where the phase wraps around ±180°.
            let mut run: Vec<(f64, f64)> = Vec::new();
            for (j, (&s, &p)) in rpm.iter().zip(&d.phase_deg).enumerate() {
                if j > 0 && (p - d.phase_deg[j - 1]).abs() > 180.0 {
                    chart
                        .draw_series(LineSeries::new(
                            std::mem::take(&mut run),
                            color.stroke_width(2),
                        ))
                        .map_err(plot_err)?;
                }
                run.push((s, p));
            }
            chart
                .draw_series(LineSeries::new(run, color.stroke_width(2)))
                .map_err(plot_err)?;
        }
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// Polar plot of the response of `dof`: Re Q against Im Q (µm or µrad), the speed (rpm)
/// marked at a few points.
pub fn polar_svg(response: &UnbalanceResponse, dof: &str) -> Result<String, AnalysisError> {
    let i = find(response, dof)?;
    let unit = unit_label(response, &[i]);
    let pts: Vec<(f64, f64)> = response
        .complex
        .iter()
        .map(|q| (q[i].re * 1e6, q[i].im * 1e6))
        .collect();
    let r = pts
        .iter()
        .map(|(x, y)| x.abs().max(y.abs()))
        .fold(0.0, f64::max);
    let r = if r > 0.0 { r * 1.1 } else { 1.0 };
    let mut svg = String::new();
    {
        let side = SIZE.1 + 60;
        let root = SVGBackend::with_string(&mut svg, (side + 60, side)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                titled(&format!("Polar plot of {dof}"), response),
                (FONT, 22),
            )
            .margin(16)
            .margin_right(40)
            .x_label_area_size(52)
            .y_label_area_size(80)
            .build_cartesian_2d(-r..r, -r..r)
            .map_err(plot_err)?;
        draw_mesh(
            &mut chart,
            format!("Re Q ({unit})"),
            format!("Im Q ({unit})"),
        )?;
        chart
            .draw_series(LineSeries::new(pts.clone(), palette(0).stroke_width(2)))
            .map_err(plot_err)?;
        // Label the first and last speeds, the peak, and where the amplitude passes half the
        // peak on either side: points that lie apart on the curve.
        let amps: Vec<f64> = pts.iter().map(|(x, y)| x.hypot(*y)).collect();
        let n = pts.len();
        let mut marks = vec![0, n.saturating_sub(1)];
        if let Some((kp, &peak)) = amps.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)) {
            marks.push(kp);
            if let Some(k) = (0..kp).rev().find(|&k| amps[k] < 0.5 * peak) {
                marks.push(k);
            }
            if let Some(k) = (kp..n).find(|&k| amps[k] < 0.5 * peak) {
                marks.push(k);
            }
        }
        marks.sort_unstable();
        marks.dedup();
        let mut placed: Vec<(f64, f64)> = Vec::new();
        for &k in &marks {
            if let Some(&(x, y)) = pts.get(k) {
                // Skip a label that would overlap one already placed.
                if placed.iter().any(|&(u, v)| (u - x).hypot(v - y) < 0.12 * r) {
                    continue;
                }
                placed.push((x, y));
                // The label is offset in pixels: SVG collapses a leading space, which left
                // the dot over the label's first digit.
                chart
                    .draw_series([EmptyElement::at((x, y))
                        + Circle::new((0, 0), 4, BLACK.filled())
                        + Text::new(
                            format!("{:.0} rpm", response.speeds_rpm[k]),
                            (7, 2),
                            (FONT, 15).into_font().color(&BLACK),
                        )])
                    .map_err(plot_err)?;
            }
        }
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}
