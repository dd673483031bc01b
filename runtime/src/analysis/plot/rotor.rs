//! The rotor drawn to scale: the shaft outline from the element diameters (each layer), the
//! disks, bearings and seals at their nodes, labelled.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::common::*;
use super::geometry::{RotorGeometry, SupportKind};
use crate::analysis::error::AnalysisError;

/// Canvas of the drawing (px).
const DRAWING: (u32, u32) = (960, 560);
/// Pixels kept free above and below the rotor for labels.
const LABEL_BAND: (f64, f64) = (118.0, 64.0);
/// Core shaft fill.
pub(crate) const SHAFT: RGBColor = RGBColor(150, 150, 150);
/// Fill of the layers on the core (sleeves, hubs).
pub(crate) const SLEEVE: RGBColor = RGBColor(205, 205, 205);
/// Disk fill.
pub(crate) const DISK: RGBColor = RGBColor(70, 120, 190);
/// Bearing fill.
pub(crate) const BEARING: RGBColor = RGBColor(200, 50, 40);
/// Seal fill.
pub(crate) const SEAL: RGBColor = RGBColor(40, 150, 70);

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// Maps rotor coordinates (z, r in m) to pixels with one scale on both axes.
struct Scale {
    px_per_m: f64,
    z0: f64,
    x0: f64,
    axis_y: f64,
}

impl Scale {
    fn fit(g: &RotorGeometry, area: (u32, u32), top: u32) -> Scale {
        let (w, h) = (f64::from(area.0), f64::from(area.1 - top));
        let (za, zb) = (g.z(0), g.z(g.nodes.len() - 1));
        let span = (zb - za).max(1e-9);
        let radius = (g.max_radius() * 1.15).max(1e-9);
        let usable = (h - LABEL_BAND.0 - LABEL_BAND.1).max(40.0);
        let px_per_m = ((w - 120.0) / span).min(usable / (2.0 * radius));
        Scale {
            px_per_m,
            z0: 0.5 * (za + zb),
            x0: 0.5 * w,
            axis_y: f64::from(top) + LABEL_BAND.0 + 0.5 * usable,
        }
    }
    fn x(&self, z: f64) -> i32 {
        (self.x0 + (z - self.z0) * self.px_per_m).round() as i32
    }
    /// Pixel row of radius `r` above (r > 0) or below the axis.
    fn y(&self, r: f64) -> i32 {
        (self.axis_y - r * self.px_per_m).round() as i32
    }
}

/// The rotor drawn to scale (one scale on both axes): every shaft layer as its wall above and
/// below the axis (the core dark grey, the layers on it light grey), each disk as the uniform
/// disk with its mass and inertias (blue, with its mass), bearings as red blocks under and over
/// the shaft with their labels below, seals as green teeth on the shaft surface with their
/// labels above, node numbers and an axial scale in metres.
pub fn rotor_svg(geometry: &RotorGeometry, title: &str) -> Result<String, AnalysisError> {
    geometry.validate()?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, DRAWING).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let caption_height = 44;
        root.draw(&Text::new(
            title.to_string(),
            (i32::try_from(DRAWING.0 / 2).unwrap_or(480), 12),
            text_style(24, HPos::Center, VPos::Top),
        ))
        .map_err(plot_err)?;
        let s = Scale::fit(geometry, DRAWING, caption_height);
        draw_disks(&root, geometry, &s)?;
        draw_shaft(&root, geometry, &s)?;
        draw_supports(&root, geometry, &s)?;
        draw_axis(&root, geometry, &s)?;
        draw_key(&root)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

fn text_style(size: u32, h: HPos, v: VPos) -> TextStyle<'static> {
    TextStyle::from((FONT, size).into_font()).pos(Pos::new(h, v))
}

fn draw_shaft(root: &Area<'_>, g: &RotorGeometry, s: &Scale) -> Result<(), AnalysisError> {
    let mut sections: Vec<_> = g.sections.iter().collect();
    // Layers over the core: outer layers first, so that inner ones stay visible.
    sections.sort_by_key(|s| std::cmp::Reverse(s.layer));
    for sec in sections {
        let (xa, xb) = (s.x(g.z(sec.n)), s.x(g.z(sec.n + 1)));
        let fill = if sec.layer == 0 { SHAFT } else { SLEEVE };
        for sign in [1.0, -1.0] {
            let (ya, yb) = (s.y(sign * 0.5 * sec.od), s.y(sign * 0.5 * sec.id));
            let (top, bottom) = (ya.min(yb), ya.max(yb).max(ya.min(yb) + 1));
            root.draw(&Rectangle::new([(xa, top), (xb, bottom)], fill.filled()))
                .map_err(plot_err)?;
            root.draw(&Rectangle::new(
                [(xa, top), (xb, bottom)],
                BLACK.mix(0.6).stroke_width(1),
            ))
            .map_err(plot_err)?;
        }
    }
    // The centre line, dash-dot.
    let (xa, xb) = (s.x(g.z(0)) - 12, s.x(g.z(g.nodes.len() - 1)) + 12);
    let y = s.y(0.0);
    let mut x = xa;
    while x < xb {
        let dash = [(x, y), ((x + 14).min(xb), y)];
        root.draw(&PathElement::new(dash, BLACK.stroke_width(1)))
            .map_err(plot_err)?;
        root.draw(&PathElement::new(
            [((x + 18).min(xb), y), ((x + 20).min(xb), y)],
            BLACK.stroke_width(1),
        ))
        .map_err(plot_err)?;
        x += 24;
    }
    Ok(())
}

fn draw_disks(root: &Area<'_>, g: &RotorGeometry, s: &Scale) -> Result<(), AnalysisError> {
    for d in &g.disks {
        let shaft_r = g.shaft_radius_at(d.n);
        // A disk without polar inertia (a lumped mass) is drawn as a small collar.
        let r = (0.5 * d.equivalent_diameter()).max(shaft_r * 1.35 + 6.0 / s.px_per_m);
        let half_t = (0.5 * d.equivalent_thickness() * s.px_per_m).max(3.0);
        let x = s.x(g.z(d.n));
        let (xa, xb) = (x - half_t.round() as i32, x + half_t.round() as i32);
        let (top, bottom) = (s.y(r), s.y(-r));
        root.draw(&Rectangle::new([(xa, top), (xb, bottom)], DISK.filled()))
            .map_err(plot_err)?;
        // Clear of a bearing or seal at the same node.
        let lift = if g.supports.iter().any(|sup| sup.n == d.n) {
            26
        } else {
            0
        };
        root.draw(&Text::new(
            format!("{} kg", tick(&d.m)),
            (x, (top - 4).min(s.y(shaft_r) - 4 - lift)),
            text_style(13, HPos::Center, VPos::Bottom).color(&DISK),
        ))
        .map_err(plot_err)?;
    }
    Ok(())
}

fn draw_supports(root: &Area<'_>, g: &RotorGeometry, s: &Scale) -> Result<(), AnalysisError> {
    let mut bearing_row = 0;
    for sup in &g.supports {
        let x = s.x(g.z(sup.n));
        let r = g.shaft_radius_at(sup.n);
        match sup.kind {
            SupportKind::Bearing => {
                let (y_top, y_bottom) = (s.y(r), s.y(-r));
                for (edge, dir) in [(y_bottom, 1), (y_top, -1)] {
                    let tip = (x, edge);
                    let base = edge + dir * 16;
                    root.draw(&Polygon::new(
                        vec![tip, (x - 11, base), (x + 11, base)],
                        BEARING.filled(),
                    ))
                    .map_err(plot_err)?;
                    let block = [(x - 15, base), (x + 15, base + dir * 8)];
                    root.draw(&Rectangle::new(block, BEARING.filled()))
                        .map_err(plot_err)?;
                }
                // Bearing labels below, alternating two rows so that neighbours do not collide.
                let y = s.y(-g.max_radius() * 1.15) + 30 + 16 * (bearing_row % 2);
                bearing_row += 1;
                root.draw(&Text::new(
                    sup.label.clone(),
                    (x, y),
                    text_style(14, HPos::Center, VPos::Top).color(&BEARING),
                ))
                .map_err(plot_err)?;
            }
            SupportKind::Seal => {
                let (y_top, y_bottom) = (s.y(r), s.y(-r));
                for (edge, dir) in [(y_top, -1), (y_bottom, 1)] {
                    let strip = [(x - 9, edge + dir * 4), (x + 9, edge + dir * 9)];
                    root.draw(&Rectangle::new(strip, SEAL.filled()))
                        .map_err(plot_err)?;
                    for k in [-6, 0, 6] {
                        let tooth = [(x + k, edge + dir * 4), (x + k, edge + dir)];
                        root.draw(&PathElement::new(tooth, SEAL.stroke_width(2)))
                            .map_err(plot_err)?;
                    }
                }
                let y = s.y(g.max_radius() * 1.15) - 22;
                root.draw(&Text::new(
                    sup.label.clone(),
                    (x, y),
                    text_style(13, HPos::Left, VPos::Center)
                        .transform(FontTransform::Rotate270)
                        .color(&SEAL),
                ))
                .map_err(plot_err)?;
            }
        }
    }
    Ok(())
}

/// Node numbers under the rotor (every node, or every 5th when crowded) and a scale bar.
fn draw_axis(root: &Area<'_>, g: &RotorGeometry, s: &Scale) -> Result<(), AnalysisError> {
    let y = s.y(-g.max_radius() * 1.15) + 4;
    let n = g.nodes.len();
    let span_px = s.x(g.z(n - 1)) - s.x(g.z(0));
    let every = if n > 1 && span_px / (n as i32 - 1).max(1) < 22 {
        5
    } else {
        1
    };
    for (k, node) in g.nodes.iter().enumerate() {
        let x = s.x(node.z);
        let labelled = k % every == 0 || k + 1 == n;
        let len = if labelled { 8 } else { 4 };
        root.draw(&PathElement::new(
            [(x, y), (x, y + len)],
            BLACK.stroke_width(1),
        ))
        .map_err(plot_err)?;
        if labelled {
            root.draw(&Text::new(
                k.to_string(),
                (x, y + 10),
                text_style(12, HPos::Center, VPos::Top),
            ))
            .map_err(plot_err)?;
        }
    }
    // Scale bar: the largest of 1, 2, 5 × 10^k m that fits in a fifth of the shaft.
    let span = g.z(n - 1) - g.z(0);
    let target = (span / 5.0).max(1e-6);
    let p = 10f64.powf(target.log10().floor());
    let bar = [5.0, 2.0, 1.0]
        .iter()
        .map(|m| m * p)
        .find(|b| *b <= target)
        .unwrap_or(p);
    // In the key's row, right of it.
    let (bx, by) = (600, 58);
    let len = (bar * s.px_per_m).round() as i32;
    root.draw(&PathElement::new(
        [(bx, by - 5), (bx, by), (bx + len, by), (bx + len, by - 5)],
        BLACK.stroke_width(2),
    ))
    .map_err(plot_err)?;
    root.draw(&Text::new(
        format!("{} m, drawn to scale", tick(&bar)),
        (bx + len + 8, by),
        text_style(13, HPos::Left, VPos::Center),
    ))
    .map_err(plot_err)?;
    Ok(())
}

/// The key in the top-left corner.
fn draw_key(root: &Area<'_>) -> Result<(), AnalysisError> {
    let items = [
        ("shaft", SHAFT),
        ("layer on the shaft", SLEEVE),
        ("disk", DISK),
        ("bearing", BEARING),
        ("seal", SEAL),
    ];
    let mut x = 20;
    for (label, color) in items {
        // Round swatches, so that the drawing's rectangles are the rotor's parts only.
        root.draw(&Circle::new((x + 7, 54), 7, color.filled()))
            .map_err(plot_err)?;
        root.draw(&Text::new(
            label,
            (x + 19, 54),
            text_style(13, HPos::Left, VPos::Center),
        ))
        .map_err(plot_err)?;
        x += 34 + 7 * i32::try_from(label.len()).unwrap_or(8);
    }
    Ok(())
}
