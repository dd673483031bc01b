//! Critical speeds: where a tracked mode's damped natural frequency meets an excitation line
//! n × (running speed).

use serde::Serialize;

use super::campbell::CampbellDiagram;
use super::error::{AnalysisError, finite};
use super::modal::ModalEvaluator;
use super::roots::brent;
use super::speeds::rad_s_to_rpm;
use super::tracking::best_match;
use super::whirl::WhirlDirection;
use crate::state_space::DynMatrices;

/// Relative accuracy of the refined critical speeds (the issue asks for 1e-6).
pub const CRITICAL_SPEED_TOLERANCE: f64 = 1e-9;

/// A critical speed.
///
/// JSON fields: `track` (id of the [`ModeTrack`](super::ModeTrack)), `harmonic` (n of the
/// excitation line n×), `speed_rad_s`, `speed_rpm`, `frequency_hz` (damped natural frequency
/// there, = n × speed/60 Hz), `whirl`, `whirl_ratio`, `log_dec`, `damping_ratio`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalSpeed {
    /// Id of the tracked mode.
    pub track: usize,
    /// The excitation order n (1 for synchronous unbalance).
    pub harmonic: f64,
    /// Critical speed (rad/s).
    pub speed_rad_s: f64,
    /// Critical speed (rpm).
    pub speed_rpm: f64,
    /// The mode's damped natural frequency at the critical speed (Hz).
    pub frequency_hz: f64,
    /// Whirl direction of the mode there.
    pub whirl: WhirlDirection,
    /// Its whirl ratio.
    pub whirl_ratio: f64,
    /// Its logarithmic decrement.
    pub log_dec: f64,
    /// Its damping ratio.
    pub damping_ratio: f64,
}

/// Critical speeds of the tracked modes of `diagram` for the excitation orders `harmonics`
/// (e.g. `&[1.0]` for 1X, `&[1.0, 2.0]`), sorted by speed.
///
/// Each sign change of `ω_d(Ω) − nΩ` between neighbouring points of a track is refined by
/// Brent's method on the mode continued by MAC from the bracket's lower end, to the relative
/// tolerance [`CRITICAL_SPEED_TOLERANCE`]. `model` must be the model of `diagram`.
pub fn critical_speeds<M: DynMatrices + ?Sized>(
    model: &M,
    diagram: &CampbellDiagram,
    harmonics: &[f64],
) -> Result<Vec<CriticalSpeed>, AnalysisError> {
    if harmonics.is_empty() {
        return Err(AnalysisError::InvalidInput(
            "no excitation harmonics given".into(),
        ));
    }
    for &h in harmonics {
        finite("harmonic", h)?;
        if h <= 0.0 {
            return Err(AnalysisError::InvalidInput(format!(
                "harmonic {h} must be positive"
            )));
        }
    }
    let eval = ModalEvaluator::like(model, diagram.modal.first())?;
    let mut out = Vec::new();
    for track in &diagram.tracks {
        for &h in harmonics {
            for w in track.points.windows(2) {
                let (p, q) = (&w[0], &w[1]);
                let ga = p.frequency_rad_s - h * p.speed_rad_s;
                let gb = q.frequency_rad_s - h * q.speed_rad_s;
                // A crossing in (a, b]; a zero exactly at a belongs to the previous interval,
                // except at the first point of the track.
                let first = std::ptr::eq(p, &track.points[0]);
                let crosses =
                    (ga > 0.0 && gb <= 0.0) || (ga < 0.0 && gb >= 0.0) || (first && ga == 0.0);
                if !crosses {
                    continue;
                }
                let from = &diagram.modal[p.speed_index];
                let reference = &from.modes[p.mode_index].shape;
                let g = |s: f64| -> Result<f64, AnalysisError> {
                    let m = eval.at_from(s, from)?;
                    let (j, _) = best_match(reference, &m.modes)
                        .ok_or_else(|| AnalysisError::InvalidInput("mode vanished".into()))?;
                    Ok(m.modes[j].damped_natural_frequency_rad_s - h * s)
                };
                let tol = CRITICAL_SPEED_TOLERANCE * p.speed_rad_s.abs().max(q.speed_rad_s.abs());
                let speed = brent(g, p.speed_rad_s, q.speed_rad_s, ga, gb, tol)?;
                let m = eval.at_from(speed, from)?;
                let (j, _) = best_match(reference, &m.modes)
                    .ok_or_else(|| AnalysisError::InvalidInput("mode vanished".into()))?;
                let mode = &m.modes[j];
                out.push(CriticalSpeed {
                    track: track.id,
                    harmonic: h,
                    speed_rad_s: speed,
                    speed_rpm: rad_s_to_rpm(speed),
                    frequency_hz: mode.damped_natural_frequency_hz,
                    whirl: mode.whirl.direction,
                    whirl_ratio: mode.whirl.ratio,
                    log_dec: mode.log_dec,
                    damping_ratio: mode.damping_ratio,
                });
            }
        }
    }
    out.sort_by(|a, b| a.speed_rad_s.total_cmp(&b.speed_rad_s));
    Ok(out)
}
