//! Stability versus speed: the onset speed of instability.

use serde::{Deserialize, Serialize};

use super::campbell::CampbellDiagram;
use super::error::AnalysisError;
use super::modal::ModalEvaluator;
use super::roots::bisect;
use super::speeds::{rad_s_to_rpm, rpm_to_rad_s};
use super::tracking::best_match;
use super::whirl::WhirlDirection;
use crate::state_space::DynMatrices;

/// Width (rpm) of the final bracket of the onset speed.
pub const ONSET_TOLERANCE_RPM: f64 = 0.01;

/// The result of a stability scan over a speed range.
///
/// JSON: an object with `"kind"` one of `"stable"`, `"unstable_at_start"`, `"onset"` and the
/// variant's fields.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum StabilityOnset {
    /// No eigenvalue has a positive real part (beyond the marginal tolerance of
    /// [`ModalAnalysis`](super::ModalAnalysis)) at any speed of the sweep.
    Stable {
        /// The largest real part over the sweep (1/s; ≤ 0 up to the marginal tolerance).
        max_real_part: f64,
        /// Where it occurs (rpm).
        at_speed_rpm: f64,
    },
    /// Already unstable at the first speed of the range.
    UnstableAtStart {
        /// The first speed (rpm).
        speed_rpm: f64,
        /// Largest real part there (1/s).
        max_real_part: f64,
    },
    /// The lowest speed at which the largest real part turns positive.
    Onset {
        /// Onset speed (rad/s), the midpoint of the final bracket.
        speed_rad_s: f64,
        /// Onset speed (rpm).
        speed_rpm: f64,
        /// Width of the final bracket (rpm), ≤ [`ONSET_TOLERANCE_RPM`].
        bracket_rpm: f64,
        /// The track id of the mode that goes unstable, if it is oscillatory.
        track: Option<usize>,
        /// That mode's damped natural frequency at onset (Hz).
        frequency_hz: f64,
        /// Its whirl direction.
        whirl: WhirlDirection,
    },
}

/// Finds the lowest speed of the sweep where some eigenvalue's real part turns positive
/// (exceeds that eigenvalue's own tolerance, `stability_margin > 0`, see
/// [`ModalAnalysis`](super::ModalAnalysis)), brackets it between two sweep speeds and refines it by bisection to
/// [`ONSET_TOLERANCE_RPM`]. `model` must be the model of `diagram`.
pub fn stability_onset<M: DynMatrices + ?Sized>(
    model: &M,
    diagram: &CampbellDiagram,
) -> Result<StabilityOnset, AnalysisError> {
    let mr = &diagram.max_real_part;
    if mr.is_empty() || diagram.modal.len() != mr.len() {
        return Err(AnalysisError::EmptySpeedRange);
    }
    // Some eigenvalue's real part resolved above zero (see `ModalAnalysis::stability_margin`).
    let positive: Vec<bool> = diagram.modal.iter().map(|m| !m.stable).collect();
    if positive[0] {
        return Ok(StabilityOnset::UnstableAtStart {
            speed_rpm: diagram.speeds_rpm[0],
            max_real_part: mr[0],
        });
    }
    let Some(k) = positive.iter().position(|&p| p) else {
        let (i, &m) = mr
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .ok_or(AnalysisError::EmptySpeedRange)?;
        return Ok(StabilityOnset::Stable {
            max_real_part: m,
            at_speed_rpm: diagram.speeds_rpm[i],
        });
    };
    let eval = ModalEvaluator::like(model, diagram.modal.first())?;
    let (lo, hi) = bisect(
        |s| {
            let m = eval.at_from(s, &diagram.modal[k - 1])?;
            Ok(m.stability_margin)
        },
        diagram.speeds_rad_s[k - 1],
        diagram.speeds_rad_s[k],
        rpm_to_rad_s(ONSET_TOLERANCE_RPM),
    )?;
    // The mode that goes unstable: the one whose real part exceeds its tolerance the most at
    // the upper end, unless a real eigenvalue decides the margin.
    let at = eval.at_from(hi, &diagram.modal[k - 1])?;
    let margin = |m: &super::Mode| m.eigenvalue.re - m.error_bound.unwrap_or(0.0);
    let unstable = at
        .modes
        .iter()
        .max_by(|a, b| margin(a).total_cmp(&margin(b)));
    let oscillatory = unstable.filter(|m| margin(m) >= at.stability_margin);
    let track = oscillatory.and_then(|m| {
        // Identify the track by MAC at the sweep speed just above the onset.
        let modal_k = &diagram.modal[k];
        let (j, _) = best_match(&m.shape, &modal_k.modes)?;
        diagram
            .tracks
            .iter()
            .find(|t| {
                t.points
                    .iter()
                    .any(|p| p.speed_index == k && p.mode_index == j)
            })
            .map(|t| t.id)
    });
    let mid = 0.5 * (lo + hi);
    Ok(StabilityOnset::Onset {
        speed_rad_s: mid,
        speed_rpm: rad_s_to_rpm(mid),
        bracket_rpm: rad_s_to_rpm(hi - lo),
        track,
        frequency_hz: oscillatory.map_or(0.0, |m| m.damped_natural_frequency_hz),
        whirl: oscillatory.map_or(WhirlDirection::None, |m| m.whirl.direction),
    })
}
