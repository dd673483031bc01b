//! Mode shapes at the stations.

use plotters::style::BLACK;

use super::common::*;
use super::shapes::{ShapePlot, ShapeSeries, check_modes, normalizer, shape_title, shapes_svg};
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::ModalAnalysis;
use crate::analysis::stations::Station;

/// Mode shapes along the shaft: for each mode in `modes` (indices into `modal.modes`), the x
/// (solid) and y (dashed) displacement of each station against its axial position (m), at the
/// instant of the largest station displacement, normalized to 1. Needs station positions.
pub fn mode_shapes_svg(
    modal: &ModalAnalysis,
    stations: &[Station],
    modes: &[usize],
) -> Result<String, AnalysisError> {
    let mut placed: Vec<(&Station, f64)> = stations
        .iter()
        .filter_map(|s| s.position.map(|p| (s, p)))
        .collect();
    if placed.len() < 2 {
        return Err(AnalysisError::InvalidInput(
            "mode-shape plots need axial positions of at least two stations".into(),
        ));
    }
    placed.sort_by(|a, b| a.1.total_cmp(&b.1));
    check_modes(modal, modes)?;
    let series: Vec<ShapeSeries> = modes
        .iter()
        .map(|&m| {
            let mode = &modal.modes[m];
            let scale = normalizer(
                placed
                    .iter()
                    .flat_map(|(s, _)| [mode.shape[s.x], mode.shape[s.y]]),
            );
            let along = |i: fn(&Station) -> usize| -> Vec<(f64, f64)> {
                placed
                    .iter()
                    .map(|(s, z)| (*z, (mode.shape[i(s)] * scale).re))
                    .collect()
            };
            let (x, y) = (along(|s| s.x), along(|s| s.y));
            ShapeSeries {
                label: mode_label(m, mode),
                dots: x.iter().chain(&y).copied().collect(),
                x,
                y,
            }
        })
        .collect();
    shapes_svg(&ShapePlot {
        title: shape_title("Mode shapes", modal.speed_rpm),
        z: (placed[0].1, placed[placed.len() - 1].1),
        series: &series,
        marks: Vec::new(),
        extra_legend: vec![(Mark::Dot(BLACK), "stations".into())],
    })
}
