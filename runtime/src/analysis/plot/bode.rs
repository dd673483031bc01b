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

/// Options of [`bode_svg_with`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BodeOptions {
    /// A logarithmic amplitude axis (peaks of 3.5 µm stay visible next to 351 µm).
    pub log_amplitude: bool,
    /// Critical speeds (rpm) marked by vertical dotted lines.
    pub critical_speeds_rpm: Vec<f64>,
    /// The operating speed range (rpm), shaded.
    pub operating_range_rpm: Option<(f64, f64)>,
}

/// The phase (degrees) of `phase_deg`, unwrapped along the sweep (no jump of more than 180°
/// between neighbours), shifted by whole turns so that its first defined value lies in
/// (−180°, 180°]; undefined (NaN) where the amplitude vanishes (at 0 rpm the unbalance force
/// is zero and the phase has no meaning) or the speed is zero.
pub fn unwrapped_phase(speeds_rpm: &[f64], amplitude: &[f64], phase_deg: &[f64]) -> Vec<f64> {
    let peak = amplitude.iter().copied().fold(0.0, f64::max);
    let mut out = Vec::with_capacity(phase_deg.len());
    let mut prev: Option<f64> = None;
    for ((&n, &a), &p) in speeds_rpm.iter().zip(amplitude).zip(phase_deg) {
        if n == 0.0 || a.is_nan() || a <= peak * 1e-12 || !p.is_finite() {
            out.push(f64::NAN);
            continue;
        }
        let v = match prev {
            Some(q) => p + 360.0 * ((q - p) / 360.0).round(),
            None => p,
        };
        prev = Some(v);
        out.push(v);
    }
    out
}

/// Bode plot: amplitude (µm or µrad) and phase (degrees) versus speed (rpm) of the coordinates
/// `dofs`, in two panels, linear amplitude; see [`bode_svg_with`].
pub fn bode_svg(response: &UnbalanceResponse, dofs: &[&str]) -> Result<String, AnalysisError> {
    bode_svg_with(response, dofs, &BodeOptions::default())
}

/// Bode plot with options: amplitude (linear or logarithmic) and the unwrapped phase
/// ([`unwrapped_phase`]) versus speed, the critical speeds and the operating range marked.
/// Speeds above the response's stability onset, if set, are shaded and the title says that
/// there is no steady response there.
pub fn bode_svg_with(
    response: &UnbalanceResponse,
    dofs: &[&str],
    options: &BodeOptions,
) -> Result<String, AnalysisError> {
    if dofs.is_empty() {
        return Err(AnalysisError::InvalidInput(
            "a Bode plot needs at least one coordinate".into(),
        ));
    }
    let idx: Vec<usize> = dofs
        .iter()
        .map(|d| find(response, d))
        .collect::<Result<_, _>>()?;
    let rpm = &response.speeds_rpm;
    let phases: Vec<Vec<f64>> = idx
        .iter()
        .map(|&i| {
            let d = &response.dofs[i];
            unwrapped_phase(rpm, &d.amplitude, &d.phase_deg)
        })
        .collect();
    let legend = bode_legend(response, &idx, options);
    let height = SIZE.1 + 200;
    let mut svg = String::new();
    let layers = {
        let full = SVGBackend::with_string(&mut svg, (SIZE.0, height)).into_drawing_area();
        full.fill(&WHITE).map_err(plot_err)?;
        let root = full
            .titled(&titled("Unbalance response (Bode)", response), (FONT, 24))
            .map_err(plot_err)?;
        let (strip, body) = root.split_vertically(legend.height(SIZE.0 - 100));
        legend.draw(&strip, 96)?;
        let (_, body_h) = body.dim_in_pixel();
        let (top, bottom) = body.split_vertically(body_h * 55 / 100);
        let amp = amplitude_panel(&top, response, &idx, options)?;
        let phase = phase_panel(&bottom, response, &phases, options)?;
        full.present().map_err(plot_err)?;
        [amp, phase]
    };
    let id = plot_id(
        "bode",
        idx.iter()
            .flat_map(|&i| response.dofs[i].amplitude.iter().copied()),
    );
    for (k, layer) in layers.into_iter().enumerate() {
        layer.append_to(&mut svg, &format!("{id}-{k}"));
    }
    Ok(svg)
}

/// The legend: one entry per coordinate, then the marks.
fn bode_legend(response: &UnbalanceResponse, idx: &[usize], options: &BodeOptions) -> Legend {
    let mut entries: Vec<(Mark, String)> = idx
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            (
                Mark::Line(Stroke::solid(palette(k), 2.0)),
                response.dofs[i].dof.clone(),
            )
        })
        .collect();
    if !options.critical_speeds_rpm.is_empty() {
        entries.push((
            Mark::Line(Stroke::dashed(CRITICAL, 1.0)),
            "critical speed".into(),
        ));
    }
    if options.operating_range_rpm.is_some() {
        entries.push((Mark::Band(OPERATING, 0.18), "operating range".into()));
    }
    Legend { entries }
}

const CRITICAL: RGBColor = RGBColor(60, 60, 60);
const OPERATING: RGBColor = RGBColor(40, 150, 60);

/// Shades the operating range and draws the critical speeds over axis range `y`.
fn speed_marks(
    chart: &mut SpeedChart<'_, '_>,
    curves: &mut Curves,
    options: &BodeOptions,
    (y0, y1): (f64, f64),
) -> Result<(), AnalysisError> {
    if let Some((a, b)) = options.operating_range_rpm {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(a, y0), (b, y1)],
                OPERATING.mix(0.18).filled(),
            )))
            .map_err(plot_err)?;
    }
    for &n in &options.critical_speeds_rpm {
        curves.line(
            [(n, y0), (n, y1)],
            Stroke {
                color: CRITICAL,
                width: 1.0,
                dash: Some((3.0, 3.0)),
            },
        );
    }
    Ok(())
}

/// The amplitude panel (µm or µrad), linear or logarithmic.
fn amplitude_panel(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    response: &UnbalanceResponse,
    idx: &[usize],
    options: &BodeOptions,
) -> Result<Curves, AnalysisError> {
    let rpm = &response.speeds_rpm;
    let (x0, x1) = padded(rpm.iter().copied(), 0.0, false);
    let amps = || {
        idx.iter()
            .flat_map(|&i| response.dofs[i].amplitude.iter().map(|a| a * 1e6))
    };
    let to_axis = |a: f64| if options.log_amplitude { a.log10() } else { a };
    let (y0, y1) = if options.log_amplitude {
        let hi = amps().fold(0.0, f64::max);
        // At most three decades below the peak: the response near rest (∝ Ω²) would
        // otherwise stretch the axis over six decades and squeeze the peaks together.
        let lo = amps()
            .filter(|a| *a > 0.0)
            .fold(f64::INFINITY, f64::min)
            .max(hi * 1e-3);
        if hi > 0.0 && lo.is_finite() {
            ((lo.log10() - 0.1).floor(), (hi.log10() + 0.1).ceil())
        } else {
            (0.0, 1.0)
        }
    } else {
        let (_, y1) = padded([0.0, amps().fold(0.0, f64::max)].into_iter(), 0.05, true);
        (0.0, y1)
    };
    let mut chart = ChartBuilder::on(area)
        .margin(16)
        .margin_right(40)
        .x_label_area_size(44)
        .y_label_area_size(88)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    let unit = unit_label(response, idx);
    let desc = format!(
        "Amplitude ({unit}, 0-peak{})",
        if options.log_amplitude { ", log" } else { "" }
    );
    let decade = |y: &f64| number(10f64.powf(*y));
    let mut mesh = chart.configure_mesh();
    mesh.x_label_formatter(&tick)
        .x_desc("Rotor speed (rpm)")
        .y_desc(desc)
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 18))
        .light_line_style(RGBColor(235, 235, 235));
    if options.log_amplitude {
        let decades = (y1 - y0).round().max(1.0) as usize;
        mesh.y_labels(decades + 1)
            .y_label_formatter(&decade)
            .disable_y_mesh();
    } else {
        mesh.y_label_formatter(&tick);
    }
    mesh.draw().map_err(plot_err)?;
    shade_unstable(&mut chart, response, (x1, y0, y1))?;
    let mut curves = Curves::new(&chart);
    if options.log_amplitude {
        log_grid(&mut curves, (x0, x1), (y0, y1));
    }
    speed_marks(&mut chart, &mut curves, options, (y0, y1))?;
    for (k, &i) in idx.iter().enumerate() {
        let d = &response.dofs[i];
        curves.line(
            rpm.iter().zip(&d.amplitude).map(|(&s, &a)| {
                let a = a * 1e6;
                (
                    s,
                    if options.log_amplitude && a <= 0.0 {
                        f64::NAN
                    } else {
                        to_axis(a)
                    },
                )
            }),
            Stroke::solid(palette(k), 2.0),
        );
    }
    Ok(curves)
}

/// Decade and 2…9 grid lines of a log10 axis over `y`.
fn log_grid(curves: &mut Curves, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) {
    let mut e = y0.floor();
    while e <= y1 {
        for m in 1..10 {
            let y = e + f64::from(m).log10();
            if y >= y0 && y <= y1 {
                let shade = if m == 1 { 215 } else { 238 };
                curves.line(
                    [(x0, y), (x1, y)],
                    Stroke::solid(RGBColor(shade, shade, shade), 1.0),
                );
            }
        }
        e += 1.0;
    }
}

/// The phase panel (degrees, unwrapped; ticks every 90°).
fn phase_panel(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    response: &UnbalanceResponse,
    phases: &[Vec<f64>],
    options: &BodeOptions,
) -> Result<Curves, AnalysisError> {
    let rpm = &response.speeds_rpm;
    let (x0, x1) = padded(rpm.iter().copied(), 0.0, false);
    let (lo, hi) = phases
        .iter()
        .flatten()
        .filter(|p| p.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &p| {
            (a.min(p), b.max(p))
        });
    let (y0, y1) = if lo.is_finite() {
        (
            (lo / 90.0).floor() * 90.0 - 10.0,
            (hi / 90.0).ceil() * 90.0 + 10.0,
        )
    } else {
        (-180.0, 180.0)
    };
    let mut chart = ChartBuilder::on(area)
        .margin(16)
        .margin_right(40)
        .x_label_area_size(52)
        .y_label_area_size(88)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    let labels = (((y1 - y0) / 90.0).round() as usize + 1).max(3);
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc("Rotor speed (rpm)")
        .y_desc("Phase (deg)")
        .y_labels(labels)
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_err)?;
    shade_unstable(&mut chart, response, (x1, y0, y1))?;
    let mut curves = Curves::new(&chart);
    speed_marks(&mut chart, &mut curves, options, (y0, y1))?;
    for (k, p) in phases.iter().enumerate() {
        curves.line(
            rpm.iter().zip(p).map(|(&s, &p)| (s, p)),
            Stroke::solid(palette(k), 2.0),
        );
    }
    Ok(curves)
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
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let r = if r > 0.0 { r * 1.1 } else { 1.0 };
    let mut svg = String::new();
    let curves = {
        let root = SVGBackend::with_string(&mut svg, SQUARE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let title = titled(&format!("Polar plot of {dof}"), response);
        let root = root.titled(&title, (FONT, 22)).map_err(plot_err)?;
        let mut chart = square_chart(&root, r, format!("Re Q ({unit})"), format!("Im Q ({unit})"))?;
        let mut curves = Curves::new(&chart);
        curves.line(pts.iter().copied(), Stroke::solid(palette(0), 2.0));
        for k in polar_marks(&pts, r) {
            curves.dot(pts[k], 4.0, BLACK);
            // The label is offset in pixels: SVG collapses a leading space, which left the
            // dot over the label's first digit.
            chart
                .draw_series([EmptyElement::at(pts[k])
                    + Text::new(
                        format!("{} rpm", number(response.speeds_rpm[k])),
                        (7, 2),
                        (FONT, 15).into_font().color(&BLACK),
                    )])
                .map_err(plot_err)?;
        }
        root.present().map_err(plot_err)?;
        curves
    };
    let id = plot_id("polar", pts.iter().flat_map(|p| [p.0, p.1]));
    curves.append_to(&mut svg, &id);
    Ok(svg)
}

/// The points of `pts` to label with their speed: the first and last, the peak, and where
/// the amplitude passes half the peak on either side; a label closer than 12 % of `r` to one
/// already placed is left out.
fn polar_marks(pts: &[(f64, f64)], r: f64) -> Vec<usize> {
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
    let mut placed: Vec<usize> = Vec::new();
    for k in marks.into_iter().filter(|&k| k < n) {
        let (x, y) = pts[k];
        let near = placed
            .iter()
            .any(|&j| (pts[j].0 - x).hypot(pts[j].1 - y) < 0.12 * r);
        if !near && x.is_finite() && y.is_finite() {
            placed.push(k);
        }
    }
    placed
}
