//! SVG plots of the analyses (plotters' SVG backend; text is emitted as SVG `<text>`, so no
//! font files are needed). Each function returns the SVG document as a string; see
//! [`write_svg`] to save it.
//!
//! Available with the `plots` feature.
//!
//! Forward whirl is drawn in solid blue, backward whirl in dashed red, planar or mixed whirl in
//! solid grey; excitation lines in black.

mod bode;
mod campbell;
mod common;
mod geometry;
mod level1;
mod mode_shape;
mod orbit;
mod rotor;
mod shaft_mode;
mod shapes;
mod stability;
mod static_load;
mod ucs;

pub use bode::{BodeOptions, bode_svg, bode_svg_with, polar_svg, unwrapped_phase};
pub use campbell::{CampbellPlot, campbell_frequency_limit, campbell_svg, campbell_svg_with};
pub use common::number;
pub use geometry::{DiskMark, GeometryNode, RotorGeometry, ShaftSection, SupportKind, SupportMark};
pub use level1::level1_svg;
pub use mode_shape::mode_shapes_svg;
pub use orbit::orbit_svg;
pub use rotor::rotor_svg;
pub use shaft_mode::{
    ElementInterpolation, ShaftModeCurves, shaft_mode_curves, shaft_mode_shapes_svg,
};
pub use stability::{LOG_DEC_ACCEPTANCE, LogDecScale, log_dec_svg};
pub use static_load::static_svg;
pub use ucs::ucs_svg;

use super::error::AnalysisError;

/// Writes an SVG document to `path`.
pub fn write_svg(path: impl AsRef<std::path::Path>, svg: &str) -> Result<(), AnalysisError> {
    let path = path.as_ref();
    std::fs::write(path, svg).map_err(|e| AnalysisError::Plot(format!("{}: {e}", path.display())))
}
