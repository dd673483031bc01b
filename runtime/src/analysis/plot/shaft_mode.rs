//! Mode shapes along a station rotor's shaft, between the nodes interpolated by the element
//! shape functions.

use plotters::style::RGBColor;

use super::common::*;
use super::geometry::{RotorGeometry, SupportKind};
use super::rotor::{BEARING, SEAL};
use super::shapes::{ShapePlot, ShapeSeries, check_modes, normalizer, shape_title, shapes_svg};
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
    let scale = normalizer(
        g.nodes
            .iter()
            .filter_map(|n| n.dofs)
            .flat_map(|d| [mode.shape[d[0]], mode.shape[d[1]]]),
    );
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
    check_modes(modal, modes)?;
    let nodes_z: Vec<f64> = geometry.nodes.iter().map(|n| n.z).collect();
    let pairs = |z: &[f64], v: &[f64]| -> Vec<(f64, f64)> {
        z.iter().copied().zip(v.iter().copied()).collect()
    };
    let series: Vec<ShapeSeries> = modes
        .iter()
        .map(|&m| {
            let c = shaft_mode_curves(&modal.modes[m], geometry, interpolate)?;
            Ok(ShapeSeries {
                label: mode_label(m, &modal.modes[m]),
                x: pairs(&c.z, &c.x),
                y: pairs(&c.z, &c.y),
                dots: pairs(&nodes_z, &c.node_x)
                    .into_iter()
                    .chain(pairs(&nodes_z, &c.node_y))
                    .collect(),
            })
        })
        .collect::<Result<_, AnalysisError>>()?;
    let color = |k: SupportKind| match k {
        SupportKind::Bearing => BEARING,
        SupportKind::Seal => SEAL,
    };
    let marks: Vec<(f64, RGBColor)> = geometry
        .supports
        .iter()
        .map(|s| (geometry.z(s.n), color(s.kind)))
        .collect();
    let mut extra_legend = vec![(Mark::Dot(RGBColor(0, 0, 0)), "nodes".into())];
    for kind in [SupportKind::Bearing, SupportKind::Seal] {
        if geometry.supports.iter().any(|s| s.kind == kind) {
            let word = if kind == SupportKind::Bearing {
                "bearing"
            } else {
                "seal"
            };
            extra_legend.push((Mark::Triangle(color(kind)), word.into()));
        }
    }
    shapes_svg(&ShapePlot {
        title: shape_title("Mode shapes along the shaft", modal.speed_rpm),
        z: (geometry.z(0), geometry.z(geometry.nodes.len() - 1)),
        series: &series,
        marks,
        extra_legend,
    })
}
