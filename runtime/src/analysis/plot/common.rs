//! Shared plot styling.

use plotters::prelude::*;

use plotters::coord::types::RangedCoordf64;

use crate::analysis::campbell::{ModeTrack, TrackPoint};
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::Mode;
use crate::analysis::whirl::WhirlDirection;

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

/// Tick labels: at most 4 significant digits, no trailing zeros, never `-0`.
pub(crate) fn tick(v: &f64) -> String {
    number(*v)
}

/// A number for a label: at most 4 significant digits, trailing zeros trimmed, never `-0`
/// (scientific below 1e-4 and from 1e7).
pub fn number(v: f64) -> String {
    let a = v.abs();
    if !v.is_finite() {
        return v.to_string();
    }
    if a < 1e-12 {
        return "0".to_string();
    }
    let trim = |s: String| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    if !(1e-4..1e7).contains(&a) {
        let s = format!("{v:.3e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{e}", trim(m.to_string()));
    }
    let digits = (3 - a.log10().floor() as i32).max(0) as usize;
    let s = trim(format!("{v:.digits$}"));
    if s == "-0" { "0".into() } else { s }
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
        "mode {}: {} Hz, {}, δ = {}",
        index + 1,
        number(mode.damped_natural_frequency_hz),
        whirl_word(mode.whirl.direction),
        number(mode.log_dec)
    )
}

/// The chart of a square plot (orbit, polar): both axes over `-r..r`, the common mesh.
pub(crate) fn square_chart<'a, 'b: 'a>(
    area: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    r: f64,
    x_desc: String,
    y_desc: String,
) -> Result<SpeedChart<'a, 'b>, AnalysisError> {
    let mut chart = ChartBuilder::on(area)
        .margin(16)
        .margin_right(40)
        .x_label_area_size(52)
        .y_label_area_size(80)
        .build_cartesian_2d(-r..r, -r..r)
        .map_err(plot_err)?;
    draw_mesh(&mut chart, x_desc, y_desc)?;
    Ok(chart)
}

/// The canvas of a square plot (px).
pub(crate) const SQUARE: (u32, u32) = (SIZE.1 + 120, SIZE.1 + 60);

/// Curves drawn at sub-pixel precision. plotters' SVG backend rounds every coordinate to a
/// whole pixel, which makes smooth curves look stair-stepped; a `Curves` layer maps data to
/// pixels in `f64` (the same affine map as the chart's) and appends the polylines, clipped to
/// the plotting area, to the finished SVG document.
pub(crate) struct Curves {
    /// Plotting area in pixels: left, top, right, bottom (inclusive edges).
    rect: (f64, f64, f64, f64),
    x: (f64, f64),
    y: (f64, f64),
    items: Vec<String>,
}

/// The style of one sub-pixel curve.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stroke {
    pub color: RGBColor,
    pub width: f64,
    /// Dash and gap lengths (px), or solid.
    pub dash: Option<(f64, f64)>,
}

impl Stroke {
    /// A solid line.
    pub fn solid(color: RGBColor, width: f64) -> Self {
        Stroke {
            color,
            width,
            dash: None,
        }
    }

    /// A dashed line (8 px dashes, 5 px gaps).
    pub fn dashed(color: RGBColor, width: f64) -> Self {
        Stroke {
            color,
            width,
            dash: Some((8.0, 5.0)),
        }
    }
}

impl Curves {
    /// A layer over the plotting area of `chart`.
    pub fn new<DB: DrawingBackend>(
        chart: &ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    ) -> Self {
        let (px, py) = chart.plotting_area().get_pixel_range();
        let (xr, yr) = (chart.x_range(), chart.y_range());
        Curves {
            rect: (
                f64::from(px.start),
                f64::from(py.start),
                f64::from(px.end - 1),
                f64::from(py.end - 1),
            ),
            x: (xr.start, xr.end),
            y: (yr.start, yr.end),
            items: Vec::new(),
        }
    }

    /// The pixel position of data point `(x, y)` (sub-pixel).
    pub fn pixel(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let (l, t, r, b) = self.rect;
        (
            l + (x - self.x.0) / (self.x.1 - self.x.0) * (r - l),
            b - (y - self.y.0) / (self.y.1 - self.y.0) * (b - t),
        )
    }

    /// The data `x` at pixel column `px`.
    pub fn data_x(&self, px: f64) -> f64 {
        let (l, _, r, _) = self.rect;
        self.x.0 + (px - l) / (r - l) * (self.x.1 - self.x.0)
    }

    /// The plotting area in pixels: left, top, right, bottom.
    pub fn rect(&self) -> (f64, f64, f64, f64) {
        self.rect
    }

    /// Adds a polyline through `points` (data coordinates; non-finite points break it).
    pub fn line(&mut self, points: impl IntoIterator<Item = (f64, f64)>, stroke: Stroke) {
        let mut run: Vec<(f64, f64)> = Vec::new();
        let mut runs = Vec::new();
        for p in points {
            if p.0.is_finite() && p.1.is_finite() {
                run.push(self.pixel(p));
            } else if !run.is_empty() {
                runs.push(std::mem::take(&mut run));
            }
        }
        runs.push(run);
        for run in runs.into_iter().filter(|r| r.len() > 1) {
            let pts: Vec<String> = run
                .iter()
                .map(|(x, y)| format!("{},{}", px(*x), px(*y)))
                .collect();
            let RGBColor(r, g, b) = stroke.color;
            let dash = stroke
                .dash
                .map(|(d, g)| format!(" stroke-dasharray=\"{d} {g}\""))
                .unwrap_or_default();
            self.items.push(format!(
                "<polyline fill=\"none\" stroke=\"#{r:02X}{g:02X}{b:02X}\" stroke-width=\"{}\" stroke-linejoin=\"round\" stroke-linecap=\"round\"{dash} points=\"{}\"/>",
                stroke.width,
                pts.join(" ")
            ));
        }
    }

    /// Adds a filled dot of radius `r` px at data point `p` (skipped when not finite).
    pub fn dot(&mut self, p: (f64, f64), r: f64, color: RGBColor) {
        if !(p.0.is_finite() && p.1.is_finite()) {
            return;
        }
        let (x, y) = self.pixel(p);
        let RGBColor(cr, cg, cb) = color;
        self.items.push(format!(
            "<circle cx=\"{}\" cy=\"{}\" r=\"{r}\" fill=\"#{cr:02X}{cg:02X}{cb:02X}\"/>",
            px(x),
            px(y)
        ));
    }

    /// Adds a filled polygon through `points` (pixel offsets from data point `at`).
    pub fn polygon(&mut self, at: (f64, f64), points: &[(f64, f64)], color: RGBColor) {
        let (x, y) = self.pixel(at);
        if !(x.is_finite() && y.is_finite()) {
            return;
        }
        let pts: Vec<String> = points
            .iter()
            .map(|(dx, dy)| format!("{},{}", px(x + dx), px(y + dy)))
            .collect();
        let RGBColor(r, g, b) = color;
        self.items.push(format!(
            "<polygon fill=\"#{r:02X}{g:02X}{b:02X}\" points=\"{}\"/>",
            pts.join(" ")
        ));
    }

    /// Appends the layer's curves to the SVG document `svg`, clipped to the plotting area;
    /// `id` names the clip path (unique within the document, and within a page that inlines
    /// several plots: derive it from the plot's kind and its data).
    pub fn append_to(self, svg: &mut String, id: &str) {
        if self.items.is_empty() {
            return;
        }
        let (l, t, r, b) = self.rect;
        let mut layer = format!(
            "<defs><clipPath id=\"{id}\"><rect x=\"{l}\" y=\"{t}\" width=\"{}\" height=\"{}\"/></clipPath></defs>\n<g clip-path=\"url(#{id})\">\n",
            r - l + 1.0,
            b - t + 1.0
        );
        for item in self.items {
            layer.push_str(&item);
            layer.push('\n');
        }
        layer.push_str("</g>\n");
        match svg.rfind("</svg>") {
            Some(i) => svg.insert_str(i, &layer),
            None => svg.push_str(&layer),
        }
    }
}

/// A pixel coordinate to 0.01 px, without trailing zeros.
fn px(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// A clip-path id unique to a plot: `kind` and a hash of the numbers it draws.
pub(crate) fn plot_id(kind: &str, numbers: impl Iterator<Item = f64>) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in numbers {
        for b in v.to_bits().to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    format!("{kind}-{h:016x}")
}

/// The mark of a legend entry.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Mark {
    /// A line sample.
    Line(Stroke),
    /// An open circle.
    Circle(RGBColor),
    /// A shaded band.
    Band(RGBColor, f64),
    /// A filled dot.
    Dot(RGBColor),
    /// A filled triangle pointing up.
    Triangle(RGBColor),
}

/// The legend drawn in rows above the plot (never over the data): each entry a mark and a
/// label. Returns nothing drawn for no entries.
pub(crate) struct Legend {
    pub entries: Vec<(Mark, String)>,
}

/// Legend font size (px).
pub(crate) const LEGEND_FONT: u32 = 15;
const LEGEND_ROW: u32 = 22;

impl Legend {
    /// The entries laid out in rows across `width` px: (x, row) of each.
    fn layout(&self, width: u32) -> Vec<(u32, u32)> {
        let (mut x, mut row) = (0u32, 0u32);
        let mut out = Vec::new();
        for (_, label) in &self.entries {
            let w = 34 + text_width(label, LEGEND_FONT) + 22;
            if x > 0 && x + w > width {
                x = 0;
                row += 1;
            }
            out.push((x, row));
            x += w;
        }
        out
    }

    /// The height the legend takes on a canvas `width` px wide.
    pub fn height(&self, width: u32) -> u32 {
        match self.layout(width).last() {
            Some((_, row)) => (row + 1) * LEGEND_ROW + 8,
            None => 0,
        }
    }

    /// Draws the legend on `area` (a strip of [`Legend::height`]), from `left` px.
    pub fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, plotters::coord::Shift>,
        left: i32,
    ) -> Result<(), AnalysisError> {
        let (w, _) = area.dim_in_pixel();
        let width = w.saturating_sub(left.max(0) as u32 + 20);
        let font = (FONT, LEGEND_FONT).into_font().color(&BLACK);
        for ((mark, label), (x, row)) in self.entries.iter().zip(self.layout(width)) {
            let x = left + x as i32;
            let y = 4 + (row * LEGEND_ROW) as i32 + LEGEND_ROW as i32 / 2;
            match *mark {
                Mark::Line(s) => {
                    let style = s.color.stroke_width(s.width.round().max(1.0) as u32);
                    if s.dash.is_some() {
                        for (a, b) in [(0, 8), (12, 20), (24, 28)] {
                            area.draw(&PathElement::new(vec![(x + a, y), (x + b, y)], style))
                                .map_err(plot_err)?;
                        }
                    } else {
                        area.draw(&PathElement::new(vec![(x, y), (x + 28, y)], style))
                            .map_err(plot_err)?;
                    }
                }
                Mark::Circle(c) => area
                    .draw(&Circle::new((x + 14, y), 6, c.stroke_width(2)))
                    .map_err(plot_err)?,
                Mark::Dot(c) => area
                    .draw(&Circle::new((x + 14, y), 5, c.filled()))
                    .map_err(plot_err)?,
                Mark::Triangle(c) => area
                    .draw(&TriangleMarker::new((x + 14, y), 8, c.filled()))
                    .map_err(plot_err)?,
                Mark::Band(c, a) => area
                    .draw(&Rectangle::new(
                        [(x, y - 7), (x + 28, y + 7)],
                        c.mix(a).filled(),
                    ))
                    .map_err(plot_err)?,
            }
            area.draw(&Text::new(label.clone(), (x + 34, y - 8), font.clone()))
                .map_err(plot_err)?;
        }
        Ok(())
    }
}

/// An estimate of the width (px) of `text` in the sans-serif font at `size` px.
pub(crate) fn text_width(text: &str, size: u32) -> u32 {
    (text.chars().count() as f64 * f64::from(size) * 0.56).ceil() as u32
}

/// The legend entries of the whirl styles.
pub(crate) fn whirl_legend() -> Vec<(Mark, String)> {
    vec![
        (
            Mark::Line(Stroke::solid(FORWARD, 2.0)),
            "forward whirl".into(),
        ),
        (
            Mark::Line(Stroke::dashed(BACKWARD, 2.0)),
            "backward whirl".into(),
        ),
        (
            Mark::Line(Stroke::solid(OTHER, 2.0)),
            "planar / mixed whirl".into(),
        ),
    ]
}

/// Adds each track to `curves` against speed (rpm), `y` of each point, in runs of equal
/// whirl (solid forward, dashed backward, solid planar/mixed).
pub(crate) fn whirl_curves(
    curves: &mut Curves,
    tracks: &[ModeTrack],
    y: impl Fn(&TrackPoint) -> f64,
) {
    for t in tracks {
        let pts: Vec<(f64, f64, _)> = t
            .points
            .iter()
            .map(|p| (p.speed_rpm, y(p), p.whirl))
            .collect();
        for (whirl, run) in whirl_runs(&pts) {
            let (color, dashed) = whirl_style(whirl);
            let stroke = if dashed {
                Stroke::dashed(color, 2.0)
            } else {
                Stroke::solid(color, 2.0)
            };
            curves.line(run, stroke);
        }
    }
}
