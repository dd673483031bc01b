//! Campbell diagram: modal analyses over a speed sweep (in parallel), with mode tracking.

use rayon::prelude::*;
use serde::Serialize;

use super::error::AnalysisError;
use super::modal::{ModalAnalysis, ModalEvaluator};
use super::speeds::{check_speeds, rad_s_to_rpm};
use super::stations::Station;
use super::tracking::match_modes;
use super::whirl::WhirlDirection;
use super::window::ModalOptions;
use crate::state_space::DynMatrices;

/// One point of a tracked mode.
///
/// JSON fields: `speed_index`, `speed_rad_s`, `speed_rpm`, `mode_index` (index into that
/// speed's [`ModalAnalysis::modes`]), `frequency_hz`, `frequency_rad_s` (damped natural
/// frequency), `real_part` (σ, 1/s), `damping_ratio`, `log_dec`, `whirl`, `whirl_ratio`, `mac`
/// (MAC with the track's previous point; 1 at the first point).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrackPoint {
    /// Index into the sweep's speeds.
    pub speed_index: usize,
    /// Speed (rad/s).
    pub speed_rad_s: f64,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Index of the mode in that speed's modal analysis.
    pub mode_index: usize,
    /// Damped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Damped natural frequency (rad/s).
    pub frequency_rad_s: f64,
    /// Real part σ of the eigenvalue (1/s).
    pub real_part: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
    /// Logarithmic decrement.
    pub log_dec: f64,
    /// Whirl direction of the mode.
    pub whirl: WhirlDirection,
    /// Amplitude-weighted whirl ratio (+1 forward circular, −1 backward circular).
    pub whirl_ratio: f64,
    /// MAC with the previous point of the track.
    pub mac: f64,
}

/// A mode followed across speeds. JSON fields: `id`, `points`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeTrack {
    /// Track number (0-based, in order of the lowest frequency at the track's first speed).
    pub id: usize,
    /// Consecutive speeds at which the mode exists (it may appear or vanish, e.g. become
    /// overdamped, inside the sweep).
    pub points: Vec<TrackPoint>,
}

impl ModeTrack {
    /// The track's dominant whirl: the direction held at most of its points.
    pub fn dominant_whirl(&self) -> WhirlDirection {
        let count = |d| self.points.iter().filter(|p| p.whirl == d).count();
        let mut best = (WhirlDirection::None, 0);
        for d in [
            WhirlDirection::Forward,
            WhirlDirection::Backward,
            WhirlDirection::Planar,
            WhirlDirection::Mixed,
        ] {
            let c = count(d);
            if c > best.1 {
                best = (d, c);
            }
        }
        best.0
    }
}

/// A Campbell diagram: modes at every speed and their tracks.
///
/// JSON fields: `dof_names`, `stations`, `speeds_rad_s`, `speeds_rpm`, `max_real_part` (per
/// speed, 1/s), `tracks` (see [`ModeTrack`]). The per-speed modal analyses (`modal`) are not
/// serialized (they hold every mode shape); serialize them separately if needed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CampbellDiagram {
    /// Coordinate names.
    pub dof_names: Vec<String>,
    /// The model's stations.
    pub stations: Vec<Station>,
    /// Speeds (rad/s).
    pub speeds_rad_s: Vec<f64>,
    /// Speeds (rpm).
    pub speeds_rpm: Vec<f64>,
    /// Largest real part of any eigenvalue at each speed (1/s).
    pub max_real_part: Vec<f64>,
    /// Tracked modes.
    pub tracks: Vec<ModeTrack>,
    /// The modal analysis at each speed.
    #[serde(skip)]
    pub modal: Vec<ModalAnalysis>,
}

/// Speeds per warm-started run of the partial solver (each run starts cold once).
const WARM_RUN: usize = 32;

/// Campbell diagram of `model` over `speeds` (rad/s, strictly increasing): a modal analysis at
/// each speed (in parallel with rayon), then modes tracked from each speed to the next by MAC.
///
/// ```
/// # use nalgebra::DMatrix;
/// use rotorgen::analysis::{campbell, rigid_disk_example, SpeedRange};
/// let disk = rigid_disk_example();
/// let speeds = SpeedRange::rpm(0.0, 10_000.0, 21).speeds()?;
/// let diagram = campbell(&disk, &speeds)?;
/// assert_eq!(diagram.tracks.len(), 2);
/// // The forward tilt mode stiffens with speed, the backward one softens.
/// let (a, b) = (&diagram.tracks[0].points, &diagram.tracks[1].points);
/// assert!(a[20].frequency_hz < a[0].frequency_hz && b[20].frequency_hz > b[0].frequency_hz);
/// # Ok::<(), rotorgen::analysis::AnalysisError>(())
/// ```
///
/// Large models get the modes of the default window ([`ModalOptions`], the top speed being
/// the sweep's last): see [`campbell_with`].
pub fn campbell<M: DynMatrices + ?Sized>(
    model: &M,
    speeds: &[f64],
) -> Result<CampbellDiagram, AnalysisError> {
    campbell_with(model, speeds, &ModalOptions::default())
}

/// [`campbell`] with a choice of solver and window (one window radius for the whole sweep,
/// from its top speed; `min_modes` at every speed). Bandwidth detected once for a model
/// whose matrices do not depend on the speed.
pub fn campbell_with<M: DynMatrices + ?Sized>(
    model: &M,
    speeds: &[f64],
    options: &ModalOptions,
) -> Result<CampbellDiagram, AnalysisError> {
    check_speeds(speeds)?;
    let top = speeds.iter().fold(0.0f64, |a, s| a.max(s.abs()));
    let eval = ModalEvaluator::with_options(model, options, top)?;
    let modal: Vec<ModalAnalysis> = if eval.is_partial() {
        // Runs of neighbouring speeds: each Krylov iteration starts from the previous
        // speed's eigenvectors (each speed still refined and proved complete). The runs have
        // a fixed length, not one per thread, so that the result does not depend on the
        // machine's thread count.
        speeds
            .par_chunks(WARM_RUN)
            .flat_map_iter(|part| {
                let mut warm = None;
                part.iter()
                    .map(|&s| eval.at_warm(s, &mut warm))
                    .collect::<Vec<_>>()
            })
            .collect::<Result<Vec<_>, AnalysisError>>()?
    } else {
        speeds
            .par_iter()
            .map(|&s| eval.at(s))
            .collect::<Result<Vec<_>, AnalysisError>>()?
    };
    let tracks = track(&modal);
    Ok(CampbellDiagram {
        dof_names: model.dof_names(),
        stations: eval.stations().to_vec(),
        speeds_rad_s: speeds.to_vec(),
        speeds_rpm: speeds.iter().map(|&s| rad_s_to_rpm(s)).collect(),
        max_real_part: modal.iter().map(|m| m.max_real_part).collect(),
        tracks,
        modal,
    })
}

fn point(modal: &ModalAnalysis, speed_index: usize, mode_index: usize, mac: f64) -> TrackPoint {
    let m = &modal.modes[mode_index];
    TrackPoint {
        speed_index,
        speed_rad_s: modal.speed_rad_s,
        speed_rpm: modal.speed_rpm,
        mode_index,
        frequency_hz: m.damped_natural_frequency_hz,
        frequency_rad_s: m.damped_natural_frequency_rad_s,
        real_part: m.eigenvalue.re,
        damping_ratio: m.damping_ratio,
        log_dec: m.log_dec,
        whirl: m.whirl.direction,
        whirl_ratio: m.whirl.ratio,
        mac,
    }
}

/// Follows the modes through the sweep.
pub(crate) fn track(modal: &[ModalAnalysis]) -> Vec<ModeTrack> {
    let mut tracks: Vec<ModeTrack> = Vec::new();
    // For each mode of the current speed, the track it belongs to.
    let mut owner: Vec<usize> = Vec::new();
    // The pairings of neighbouring speeds are independent of each other: in parallel.
    let pairings: Vec<Vec<Option<(usize, f64)>>> = modal
        .par_windows(2)
        .map(|w| match_modes(&w[0].modes, &w[1].modes))
        .collect();
    for (k, analysis) in modal.iter().enumerate() {
        let mut next_owner = vec![usize::MAX; analysis.modes.len()];
        if k > 0 {
            for (i, m) in pairings[k - 1].iter().copied().enumerate() {
                if let Some((j, mac)) = m {
                    let t = owner[i];
                    tracks[t].points.push(point(analysis, k, j, mac));
                    next_owner[j] = t;
                }
            }
        }
        for (j, o) in next_owner.iter_mut().enumerate() {
            if *o == usize::MAX {
                *o = tracks.len();
                tracks.push(ModeTrack {
                    id: tracks.len(),
                    points: vec![point(analysis, k, j, 1.0)],
                });
            }
        }
        owner = next_owner;
    }
    tracks
}
