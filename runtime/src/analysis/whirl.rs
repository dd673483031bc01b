//! Whirl direction of a mode or an orbit at the x–y stations.

use num_complex::Complex64;
use serde::Serialize;
use std::sync::Arc;

use super::stations::Station;

/// Below this |whirl ratio| a station's orbit counts as planar (a line).
pub const PLANAR_TOLERANCE: f64 = 1e-3;
/// Stations whose orbit is smaller than this fraction of the shape's largest component do not
/// vote on the mode's whirl direction (a mode of other coordinates only has direction `none`).
pub const STILL_TOLERANCE: f64 = 1e-6;

/// The sense in which a mode (or a station's orbit) whirls, relative to the spin (+z, from +x
/// toward +y). JSON: `"forward"`, `"backward"`, `"planar"`, `"mixed"`, `"none"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum WhirlDirection {
    /// With the spin: the orbit turns from +x toward +y.
    Forward,
    /// Against the spin.
    Backward,
    /// A straight-line orbit (|ratio| < [`PLANAR_TOLERANCE`]).
    Planar,
    /// Different stations of the mode whirl in different senses.
    Mixed,
    /// No station moves (or the model has no x–y stations).
    None,
}

/// The whirl at one station.
///
/// With `X`, `Y` the complex amplitudes of the station's x and y coordinates
/// (`x = Re(X e^{iωt})`), the orbit is the sum of a forward circle of radius
/// `forward = |X + iY|/2` and a backward circle of radius `backward = |X − iY|/2`.
/// JSON fields: `station`, `forward`, `backward`, `ratio`, `direction`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StationWhirl {
    /// Station name (see [`Station::name`]).
    pub station: Arc<str>,
    /// Radius of the forward circular component.
    pub forward: f64,
    /// Radius of the backward circular component.
    pub backward: f64,
    /// Whirl ratio `(forward − backward)/(forward + backward)`: +1 forward circular, −1 backward
    /// circular, 0 planar; 0 when the station does not move.
    pub ratio: f64,
    /// The direction at this station.
    pub direction: WhirlDirection,
}

/// The whirl of a mode across its stations.
///
/// JSON fields: `direction`, `ratio`, `stations`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Whirl {
    /// Forward/backward/planar when every moving station agrees, mixed otherwise.
    pub direction: WhirlDirection,
    /// Amplitude-weighted ratio over the stations: `(Σ forward − Σ backward)/(Σ forward + Σ backward)`.
    pub ratio: f64,
    /// Per station, in the model's station order.
    pub stations: Vec<StationWhirl>,
}

/// Forward and backward circular radii of the orbit with complex amplitudes `x`, `y`.
#[inline]
pub fn circular_components(x: Complex64, y: Complex64) -> (f64, f64) {
    let iy = Complex64::new(-y.im, y.re);
    // √|z|² rather than hypot: these are mode shapes and amplitudes, far from overflow.
    (
        (x + iy).norm_sqr().sqrt() / 2.0,
        (x - iy).norm_sqr().sqrt() / 2.0,
    )
}

/// The direction of a ratio, as classified for one station.
#[inline]
pub fn direction_of_ratio(ratio: f64) -> WhirlDirection {
    if ratio > PLANAR_TOLERANCE {
        WhirlDirection::Forward
    } else if ratio < -PLANAR_TOLERANCE {
        WhirlDirection::Backward
    } else {
        WhirlDirection::Planar
    }
}

/// Classifies the whirl of a shape vector (complex amplitudes per coordinate) at `stations`.
pub fn classify(shape: &[Complex64], stations: &[Station]) -> Whirl {
    let biggest = shape
        .iter()
        .map(|v| v.norm_sqr())
        .fold(0.0, f64::max)
        .sqrt();
    let mut overall: Option<WhirlDirection> = None;
    let (mut sf, mut sb) = (0.0, 0.0);
    let per_station = stations
        .iter()
        .map(|s| {
            let (f, b) = circular_components(shape[s.x], shape[s.y]);
            let size = f + b;
            let moving = biggest > 0.0 && size > STILL_TOLERANCE * biggest;
            let (ratio, direction) = if moving {
                let r = (f - b) / size;
                (r, direction_of_ratio(r))
            } else {
                (0.0, WhirlDirection::None)
            };
            if moving {
                sf += f;
                sb += b;
                overall = Some(match overall {
                    None => direction,
                    Some(d) if d == direction => d,
                    Some(_) => WhirlDirection::Mixed,
                });
            }
            StationWhirl {
                station: s.name.clone(),
                forward: f,
                backward: b,
                ratio,
                direction,
            }
        })
        .collect();
    let ratio = if sf + sb > 0.0 {
        (sf - sb) / (sf + sb)
    } else {
        0.0
    };
    Whirl {
        direction: overall.unwrap_or(WhirlDirection::None),
        ratio,
        stations: per_station,
    }
}
