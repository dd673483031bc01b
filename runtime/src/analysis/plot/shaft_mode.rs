//! Mode shapes along a station rotor's shaft, between the nodes interpolated by the element
//! shape functions.

use num_complex::Complex64;
use plotters::prelude::*;

use super::common::*;
use super::geometry::{RotorGeometry, SupportKind};
use super::rotor::{BEARING, SEAL};
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::{ModalAnalysis, Mode};

/// The displacements `(x, y)` at `xi` ∈ [0, 1] along the element from node `n` to `n + 1`,
/// from its nodal values `q = [x0, y0, θx0, θy0, x1, y1, θx1, θy1]` (the element's shape
/// functions; for a station rotor `ShaftElement::interpolate`).
pub type ElementInterpolation<'a> = dyn Fn(usize, &[f64; 8], f64) -> (f64, f64) + 'a;

/// Points per element at which the shape is evaluated.
const SAMPLES: usize = 12;

/// One mode along the shaft, normalized (largest nodal translation 1, at the instant of the
/// largest excursion): x and y at the axial positions `z` (every element sampled at 12
/// intervals, shared nodes once), and the nodal values.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftModeCurves {
    /// Axial positions (m), ascending.
    pub z: Vec<f64>,
    /// x at `z`.
    pub x: Vec<f64>,
    /// y at `z`.
    pub y: Vec<f64>,
    /// x at the nodes.
    pub node_x: Vec<f64>,
    /// y at the nodes.
    pub node_y: Vec<f64>,
}

/// The mode's nodal DOF vector rotated so that its largest nodal translation is real and
/// positive and scaled to 1, real part (the shape at the instant of the largest excursion).
fn normalized(mode: &Mode, g: &RotorGeometry) -> Vec<f64> {
    let big = g
        .nodes
        .iter()
        .filter_map(|n| n.dofs)
        .flat_map(|d| [mode.shape[d[0]], mode.shape[d[1]]])
        .fold(Complex64::default(), |a, v| {
            if v.norm() > a.norm() { v } else { a }
        });
    let scale = if big.norm() > 0.0 {
        big.inv()
    } else {
        Complex64::new(1.0, 0.0)
    };
    mode.shape.iter().map(|v| (v * scale).re).collect()
}

/// Samples `mode` along the shaft of `g`, between the nodes by `interpolate`. Every node needs
/// its four DOFs.
pub fn shaft_mode_curves(
    mode: &Mode,
    g: &RotorGeometry,
    interpolate: &ElementInterpolation<'_>,
) -> Result<ShaftModeCurves, AnalysisError> {
    g.validate()?;
    let needed = g.nodes.iter().filter_map(|n| n.dofs).flatten().max();
    if let Some(top) = needed.filter(|&top| top >= mode.shape.len()) {
        return Err(AnalysisError::InvalidInput(format!(
            "the geometry names DOF {top}, the mode shape has {} entries",
            mode.shape.len()
        )));
    }
    let q = normalized(mode, g);
    let dofs = |n: usize| {
        g.nodes[n].dofs.ok_or_else(|| {
            AnalysisError::InvalidInput(format!(
                "node {n} has no x, y, θx, θy DOFs: mode shapes along the shaft need all four at every node"
            ))
        })
    };
    let mut c = ShaftModeCurves {
        z: Vec::new(),
        x: Vec::new(),
        y: Vec::new(),
        node_x: Vec::new(),
        node_y: Vec::new(),
    };
    for n in 0..g.nodes.len() {
        let d = dofs(n)?;
        c.node_x.push(q[d[0]]);
        c.node_y.push(q[d[1]]);
    }
    for n in 0..g.nodes.len() - 1 {
        let (a, b) = (dofs(n)?, dofs(n + 1)?);
        let local: [f64; 8] = std::array::from_fn(|k| q[if k < 4 { a[k] } else { b[k - 4] }]);
        let (za, zb) = (g.z(n), g.z(n + 1));
        let first = if n == 0 { 0 } else { 1 };
        for k in first..=SAMPLES {
            let xi = k as f64 / SAMPLES as f64;
            let (x, y) = interpolate(n, &local, xi);
            c.z.push(za + xi * (zb - za));
            c.x.push(x);
            c.y.push(y);
        }
    }
    Ok(c)
}

/// Mode shapes along the shaft of a station rotor: for each mode in `modes` (indices into
/// `modal.modes`), x (solid) and y (dashed) against the axial position, between the nodes
/// interpolated by `interpolate` (the element shape functions), the nodal values as dots, at
/// the instant of the largest nodal displacement, normalized to 1. Bearings are marked by red
/// and seals by green triangles on the axis. Every node needs its four DOFs.
pub fn shaft_mode_shapes_svg(
    modal: &ModalAnalysis,
    geometry: &RotorGeometry,
    modes: &[usize],
    interpolate: &ElementInterpolation<'_>,
) -> Result<String, AnalysisError> {
    geometry.validate()?;
    if let Some(&bad) = modes.iter().find(|&&m| m >= modal.modes.len()) {
        return Err(AnalysisError::InvalidInput(format!(
            "mode {bad} does not exist ({} modes)",
            modal.modes.len()
        )));
    }
    let curves: Vec<ShaftModeCurves> = modes
        .iter()
        .map(|&m| shaft_mode_curves(&modal.modes[m], geometry, interpolate))
        .collect::<Result<_, _>>()?;
    let (z0, z1) = (geometry.z(0), geometry.z(geometry.nodes.len() - 1));
    let pad = (z1 - z0).max(1e-9) * 0.03;
    let (lo, hi) = padded(
        curves.iter().flat_map(|c| c.x.iter().chain(&c.y).copied()),
        0.05,
        true,
    );
    let (lo, hi) = (
        lo.min(-1.15),
        hi.max(1.0) + 0.55 * (hi.max(1.0) - lo.min(-1.15)),
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = shape_chart(
            &root,
            format!("Mode shapes along the shaft at {:.0} rpm", modal.speed_rpm),
            (z0 - pad, z1 + pad),
            (lo, hi),
        )?;
        for sup in &geometry.supports {
            let color = match sup.kind {
                SupportKind::Bearing => BEARING,
                SupportKind::Seal => SEAL,
            };
            let z = geometry.z(sup.n);
            chart
                .draw_series(std::iter::once(TriangleMarker::new(
                    (z, lo),
                    9,
                    color.filled(),
                )))
                .map_err(plot_err)?;
        }
        let nodes_z: Vec<f64> = geometry.nodes.iter().map(|n| n.z).collect();
        for (k, (&m, c)) in modes.iter().zip(&curves).enumerate() {
            let mode = &modal.modes[m];
            let color = palette(k);
            let pairs = |v: &[f64], z: &[f64]| -> Vec<(f64, f64)> {
                z.iter().copied().zip(v.iter().copied()).collect()
            };
            chart
                .draw_series(LineSeries::new(pairs(&c.x, &c.z), color.stroke_width(2)))
                .map_err(plot_err)?
                .label(mode_label(m, mode))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            chart
                .draw_series(DashedLineSeries::new(
                    pairs(&c.y, &c.z),
                    6,
                    4,
                    color.stroke_width(2),
                ))
                .map_err(plot_err)?;
            chart
                .draw_series(
                    pairs(&c.node_x, &nodes_z)
                        .into_iter()
                        .chain(pairs(&c.node_y, &nodes_z))
                        .map(|p| Circle::new(p, 2, color.filled())),
                )
                .map_err(plot_err)?;
        }
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(plot_err)?
            .label("solid: x, dashed: y; dots: nodes; ▲ bearings (red), seals (green)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 8, y)], BLACK.stroke_width(1)));
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 15)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}
