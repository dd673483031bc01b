//! Shared plot styling.

use plotters::coord::CoordTranslate;
use plotters::prelude::*;

use plotters::coord::types::RangedCoordf64;

use crate::analysis::campbell::{ModeTrack, TrackPoint};
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::Mode;
use crate::analysis::whirl::WhirlDirection;

/// A legend sample line, solid or dashed, 20 px long.
macro_rules! legend_line {
    ($at:expr, $style:expr, $dashed:expr) => {{
        let (x, y) = $at;
        let (dashed, style) = ($dashed, $style);
        EmptyElement::at((x, y))
            + PathElement::new(vec![(0, 0), (if dashed { 7 } else { 20 }, 0)], style)
            + PathElement::new(
                vec![
                    (if dashed { 12 } else { 0 }, 0),
                    (if dashed { 20 } else { 0 }, 0),
                ],
                style,
            )
    }};
}

/// Canvas size (px).
pub(crate) const SIZE: (u32, u32) = (960, 640);
/// Font family for all text.
pub(crate) const FONT: &str = "sans-serif";

pub(crate) fn plot_err(e: impl std::fmt::Display) -> AnalysisError {
    AnalysisError::Plot(e.to_string())
}

pub(crate) const FORWARD: RGBColor = RGBColor(31, 90, 200);
pub(crate) const BACKWARD: RGBColor = RGBColor(205, 40, 40);
pub(crate) const OTHER: RGBColor = RGBColor(150, 80, 190);

/// Line color of a whirl direction, and whether it is dashed.
pub(crate) fn whirl_style(d: WhirlDirection) -> (RGBColor, bool) {
    match d {
        WhirlDirection::Forward => (FORWARD, false),
        WhirlDirection::Backward => (BACKWARD, true),
        _ => (OTHER, false),
    }
}

/// A qualitative palette for several curves.
pub(crate) fn palette(i: usize) -> RGBColor {
    const P: [RGBColor; 8] = [
        RGBColor(31, 90, 200),
        RGBColor(205, 40, 40),
        RGBColor(40, 150, 60),
        RGBColor(230, 130, 0),
        RGBColor(130, 60, 170),
        RGBColor(0, 150, 160),
        RGBColor(150, 100, 50),
        RGBColor(80, 80, 80),
    ];
    P[i % P.len()]
}

/// A padded range `[lo, hi]` of the finite values, never empty.
pub(crate) fn padded(
    values: impl Iterator<Item = f64>,
    pad: f64,
    include_zero: bool,
) -> (f64, f64) {
    let (mut lo, mut hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if include_zero {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi - lo <= 1e-300 {
        let d = if hi.abs() > 0.0 { hi.abs() * 0.1 } else { 1.0 };
        return (lo - d, hi + d);
    }
    let d = (hi - lo) * pad;
    (
        if include_zero && lo == 0.0 {
            0.0
        } else {
            lo - d
        },
        hi + d,
    )
}

/// Splits a track into runs of equal whirl (each run shares its end point with the next) so
/// that a dashed run is drawn as one dashed line.
pub(crate) fn whirl_runs(
    points: &[(f64, f64, WhirlDirection)],
) -> Vec<(WhirlDirection, Vec<(f64, f64)>)> {
    let mut runs: Vec<(WhirlDirection, Vec<(f64, f64)>)> = Vec::new();
    for (k, &(x, y, w)) in points.iter().enumerate() {
        match runs.last_mut() {
            Some((d, run)) if *d == w => run.push((x, y)),
            _ => {
                let mut run = Vec::new();
                if k > 0 {
                    run.push((points[k - 1].0, points[k - 1].1));
                }
                run.push((x, y));
                runs.push((w, run));
            }
        }
    }
    runs
}

/// The chart of every speed plot: f64 axes.
pub(crate) type SpeedChart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Draws the grid, tick labels and axis descriptions of `chart` in the common style.
pub(crate) fn draw_mesh<'a, 'b: 'a>(
    chart: &mut SpeedChart<'a, 'b>,
    x_desc: impl Into<String>,
    y_desc: impl Into<String>,
) -> Result<(), AnalysisError> {
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_err)
}

/// Draws each track against speed (rpm), `y` of each point, in runs of equal whirl (solid
/// forward, dashed backward, solid planar/mixed), and the three legend entries.
pub(crate) fn draw_whirl_tracks<'a, 'b: 'a>(
    chart: &mut SpeedChart<'a, 'b>,
    tracks: &[ModeTrack],
    y: impl Fn(&TrackPoint) -> f64,
) -> Result<(), AnalysisError> {
    for t in tracks {
        let pts: Vec<(f64, f64, _)> = t
            .points
            .iter()
            .map(|p| (p.speed_rpm, y(p), p.whirl))
            .collect();
        for (whirl, run) in whirl_runs(&pts) {
            let (color, dashed) = whirl_style(whirl);
            if dashed {
                chart
                    .draw_series(DashedLineSeries::new(run, 8, 5, color.stroke_width(2)))
                    .map_err(plot_err)?;
            } else {
                chart
                    .draw_series(LineSeries::new(run, color.stroke_width(2)))
                    .map_err(plot_err)?;
            }
        }
    }
    for (label, color, dashed) in [
        ("forward whirl", FORWARD, false),
        ("backward whirl", BACKWARD, true),
        ("planar / mixed whirl", OTHER, false),
    ] {
        let style = color.stroke_width(2);
        chart
            .draw_series(LineSeries::new(std::iter::empty::<(f64, f64)>(), style))
            .map_err(plot_err)?
            .label(label)
            .legend(move |(x, y)| legend_line!((x, y), style, dashed));
    }
    Ok(())
}

/// Tick labels without trailing decimals when the range allows.
pub(crate) fn tick(v: &f64) -> String {
    if v.abs() < 1e-12 {
        "0".to_string()
    } else if v.abs() >= 100.0 || (v.fract() == 0.0 && v.abs() < 1e15) {
        format!("{v:.0}")
    } else if v.abs() >= 1.0 {
        format!("{v:.1}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// Draws the legend of `chart` in the common style (white box, black border) at `position`.
pub(crate) fn draw_legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
    font_size: u32,
) -> Result<(), AnalysisError>
where
    DB: DrawingBackend + 'a,
    CT: CoordTranslate,
{
    chart
        .configure_series_labels()
        .position(position)
        .label_font((FONT, font_size))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(plot_err)
}

/// The word for a whirl direction in legends.
pub(crate) fn whirl_word(d: WhirlDirection) -> &'static str {
    match d {
        WhirlDirection::Forward => "forward",
        WhirlDirection::Backward => "backward",
        WhirlDirection::Planar => "planar",
        WhirlDirection::Mixed => "mixed",
        WhirlDirection::None => "no whirl",
    }
}

/// The legend entry of mode `index` (0-based): number, frequency, whirl, log dec.
pub(crate) fn mode_label(index: usize, mode: &Mode) -> String {
    format!(
        "mode {}: {:.1} Hz, {}, δ = {:.3}",
        index + 1,
        mode.damped_natural_frequency_hz,
        whirl_word(mode.whirl.direction),
        mode.log_dec
    )
}

/// The chart of a mode-shape plot: axial position `z` (m) against normalized displacement
/// `y`, the common mesh, and the zero line.
pub(crate) fn shape_chart<'a, 'b: 'a>(
    root: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    caption: String,
    z: (f64, f64),
    y: (f64, f64),
) -> Result<SpeedChart<'a, 'b>, AnalysisError> {
    let mut chart = ChartBuilder::on(root)
        .caption(caption, (FONT, 26))
        .margin(16)
        .margin_right(40)
        .x_label_area_size(52)
        .y_label_area_size(72)
        .build_cartesian_2d(z.0..z.1, y.0..y.1)
        .map_err(plot_err)?;
    draw_mesh(
        &mut chart,
        "Axial position z (m)",
        "Normalized displacement (–)",
    )?;
    chart
        .draw_series(LineSeries::new(
            [(z.0, 0.0), (z.1, 0.0)],
            BLACK.stroke_width(1),
        ))
        .map_err(plot_err)?;
    Ok(chart)
}
