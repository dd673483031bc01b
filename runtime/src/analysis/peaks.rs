//! Response peaks with the API 684 half-power amplification factor and separation margin.
//!
//! # Conventions (API 684 / API 617)
//! - **Amplification factor** `AF = N_c / (N_2 − N_1)`, where `N_c` is the peak speed and
//!   `N_1 < N_c < N_2` the speeds at which the amplitude has fallen to `peak/√2` (half power)
//!   on either side. Where the sweep ends first, the exact response is evaluated beyond it
//!   (down to the lowest admissible speed, up to 3 × the last speed). When one side rises
//!   into a higher peak before it falls that far (two close modes), the other side's
//!   half-width is used twice: `AF = N_c / (2 |N − N_c|)` (one-sided, noted). Undefined
//!   (`null`) otherwise, when the response does not fall that far on a side: the peak is then
//!   critically damped (a broad hump).
//! - **Separation margin**: see [`margin`](super::margin) (API 617: none required for
//!   AF < 2.5 or without half-power points; otherwise `min(16, 17(1 − 1/(AF − 1.5)))` %
//!   below and `min(26, 10 + 17(1 − 1/(AF − 1.5)))` % above the operating range).
//! - A peak at or above the stability onset (if given) is flagged: an unstable rotor has no
//!   steady unbalance response, so no margin verdict is given (`meets` is false).

use num_complex::Complex64;
use rayon::prelude::*;
use serde::Serialize;

use super::error::AnalysisError;
use super::margin::margin_reason;
pub use super::margin::{
    CRITICALLY_DAMPED_AF, RangeSide, SeparationMargin, required_separation_margin,
    separation_margin,
};
use super::roots::brent;
use super::speeds::rad_s_to_rpm;
use super::sweep_solver::SweepSolver;
use super::unbalance::{Forcing, ResponseEvaluator, UnbalanceResponse};
use crate::state_space::DynMatrices;

/// Options of [`find_peaks`].
///
/// JSON fields: `dofs` (coordinate names to scan; null for all), `operating_range_rad_s`
/// (`[min, max]` or null), `min_relative_height`, `stability_onset_rad_s` (or null).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct PeakOptions {
    /// Coordinates whose amplitude is scanned; `None` for all.
    pub dofs: Option<Vec<String>>,
    /// Operating speed range `(N_min, N_mcs)` (rad/s) for the separation margin.
    pub operating_range_rad_s: Option<(f64, f64)>,
    /// Peaks lower than this fraction of the channel's largest amplitude are ignored.
    pub min_relative_height: f64,
    /// The speed (rad/s) from which the rotor is unstable, if it is in the sweep: peaks at
    /// or above it get no margin verdict.
    #[serde(default)]
    pub stability_onset_rad_s: Option<f64>,
}

impl Default for PeakOptions {
    fn default() -> Self {
        PeakOptions {
            dofs: None,
            operating_range_rad_s: None,
            min_relative_height: 1e-3,
            stability_onset_rad_s: None,
        }
    }
}

/// One response peak.
///
/// JSON fields: `dof`, `speed_rad_s`, `speed_rpm`, `amplitude` (null when unbounded),
/// `phase_deg`, `half_power_rpm` (`[N1, N2]` or null), `amplification_factor` (or null),
/// `amplification_factor_note` (why it is null, or null), `critically_damped`, `resonance`,
/// `above_stability_onset`, `separation_margin` (or null), `separation_margin_required`
/// (% or null when none is required or no verdict applies), `separation_margin_reason`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponsePeak {
    /// Coordinate.
    pub dof: String,
    /// Peak speed N_c (rad/s).
    pub speed_rad_s: f64,
    /// Peak speed (rpm).
    pub speed_rpm: f64,
    /// Peak amplitude (infinite at an undamped resonance met exactly).
    pub amplitude: f64,
    /// Phase at the peak (degrees; NaN at an undamped resonance).
    pub phase_deg: f64,
    /// Half-power speeds (rpm).
    pub half_power_rpm: Option<(f64, f64)>,
    /// AF = N_c/(N_2 − N_1).
    pub amplification_factor: Option<f64>,
    /// Why the AF is undefined.
    pub amplification_factor_note: Option<String>,
    /// AF < 2.5 or no half-power points (API 684: critically damped).
    pub critically_damped: bool,
    /// The peak is a speed of the sweep where the dynamic stiffness is singular (unbounded
    /// response of an undamped rotor).
    pub resonance: bool,
    /// At or above the stability onset given in [`PeakOptions`].
    pub above_stability_onset: bool,
    /// Against the operating range, if one was given.
    pub separation_margin: Option<SeparationMargin>,
    /// The required margin (%), or `None` when none is required or none applies.
    pub separation_margin_required: Option<f64>,
    /// Why a margin is (or is not) required; `None` without an operating range.
    pub separation_margin_reason: Option<String>,
}

/// Where the walk from a peak outward ends.
enum Side {
    /// The first speed at which the amplitude is below the half-power level.
    Below(f64),
    /// The response rises above the peak first.
    Higher,
    /// No speed searched is below the level.
    NotReached,
}

/// Finds the peaks of the amplitude of each coordinate in `response` (computed by
/// [`unbalance_response`](super::unbalance_response) for `model` and `forcing`).
///
/// Each interior local maximum of the sweep is refined by Brent's search (parabolic steps,
/// golden sections as the safeguard) on the exact response between its neighbours; the half-power speeds are found by walking outward (the
/// sweep, then exact evaluations beyond it) to the first amplitude below `peak/√2` and
/// refining the crossing with Brent's method, to 1e-9 relative. A local maximum next to a
/// resonance speed of the response (singular dynamic stiffness) is that resonance: an
/// unbounded peak with AF = ∞. Peaks are sorted by coordinate order, then speed.
pub fn find_peaks<M: DynMatrices + ?Sized>(
    model: &M,
    forcing: &Forcing,
    response: &UnbalanceResponse,
    options: &PeakOptions,
) -> Result<Vec<ResponsePeak>, AnalysisError> {
    if let Some((lo, hi)) = options.operating_range_rad_s
        && !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi >= lo)
    {
        return Err(AnalysisError::InvalidInput(format!(
            "operating range [{lo}, {hi}] rad/s is not a positive, ordered range"
        )));
    }
    let eval = ResponseEvaluator::new(model, forcing)?;
    let names = model.dof_names();
    let selected = selected_dofs(&names, options.dofs.as_deref())?;
    let speeds = &response.speeds_rad_s;
    let limits = model.speed_limits();
    // The sampled maxima (dof, index), in order; each refined on its own (in parallel, one
    // solver workspace per worker).
    let maxima: Vec<(usize, usize)> = selected
        .iter()
        .flat_map(|&dof| {
            sampled_maxima(&response.dofs[dof].amplitude, options).map(move |i| (dof, i))
        })
        .collect();
    maxima
        .par_iter()
        .map_init(
            || eval.solver(),
            |solver, &(dof, i)| {
                let amp = &response.dofs[dof].amplitude;
                let resonance = response
                    .resonance_speeds_rad_s
                    .iter()
                    .copied()
                    .find(|&r| r > speeds[i - 1] && r < speeds[i + 1]);
                let mut probe = Probe {
                    eval: &eval,
                    solver,
                    dof,
                };
                let refined = match resonance {
                    Some(r) => Refined::unbounded(r),
                    None => probe.refine(speeds, amp, i, limits)?,
                };
                Ok(verdict(&names[dof], refined, options))
            },
        )
        .collect()
}

/// The indices of the sampled local maxima of `amp` at least `min_relative_height` of its
/// largest value (none when it is not positive).
fn sampled_maxima<'a>(amp: &'a [f64], options: &PeakOptions) -> impl Iterator<Item = usize> + 'a {
    let top = amp.iter().copied().fold(0.0, f64::max);
    let floor = options.min_relative_height * top;
    let positive = super::error::above(top, 0.0);
    (1..amp.len().saturating_sub(1)).filter(move |&i| {
        positive && amp[i] > amp[i - 1] && amp[i] >= amp[i + 1] && amp[i] >= floor
    })
}

fn selected_dofs(names: &[String], dofs: Option<&[String]>) -> Result<Vec<usize>, AnalysisError> {
    match dofs {
        None => Ok((0..names.len()).collect()),
        Some(list) => list
            .iter()
            .map(|d| {
                names
                    .iter()
                    .position(|n| n == d)
                    .ok_or_else(|| AnalysisError::UnknownDof {
                        name: d.clone(),
                        known: names.join(", "),
                    })
            })
            .collect(),
    }
}

/// A refined peak before its verdict.
struct Refined {
    nc: f64,
    amplitude: f64,
    phase_deg: f64,
    half_power: Option<(f64, f64)>,
    af: Option<f64>,
    note: Option<String>,
    resonance: bool,
}

impl Refined {
    fn unbounded(nc: f64) -> Self {
        Refined {
            nc,
            amplitude: f64::INFINITY,
            phase_deg: f64::NAN,
            half_power: None,
            af: Some(f64::INFINITY),
            note: Some("unbounded response: the dynamic stiffness is singular here (an undamped resonance)".into()),
            resonance: true,
        }
    }
}

/// The exact response of one coordinate.
struct Probe<'a, 'b, M: ?Sized> {
    eval: &'a ResponseEvaluator<'a, M>,
    solver: &'b mut SweepSolver,
    dof: usize,
}

impl<M: DynMatrices + ?Sized> Probe<'_, '_, M> {
    /// The complex amplitude at `s`; infinite where the dynamic stiffness is singular.
    fn at(&mut self, s: f64) -> Result<Complex64, AnalysisError> {
        match self.eval.at(s, self.solver) {
            Ok(q) => Ok(q[self.dof]),
            Err(AnalysisError::SingularDynamicStiffness { .. }) => {
                Ok(Complex64::new(f64::INFINITY, 0.0))
            }
            Err(e) => Err(e),
        }
    }

    /// Refines the local maximum at sweep index `i` and its half-power speeds.
    fn refine(
        &mut self,
        speeds: &[f64],
        amp: &[f64],
        i: usize,
        limits: Option<(f64, f64)>,
    ) -> Result<Refined, AnalysisError> {
        let (nc, q) = brent_max(
            &mut |s| self.at(s),
            (speeds[i - 1], speeds[i + 1]),
            speeds[i],
        )?;
        if !q.norm().is_finite() {
            return Ok(Refined::unbounded(nc));
        }
        let peak = q.norm().max(amp[i]);
        let level = peak / std::f64::consts::SQRT_2;
        let last = speeds[speeds.len() - 1];
        let low = limits.map_or(0.0, |l| l.0.max(0.0));
        let high = limits.map_or(3.0 * last, |l| l.1.min(3.0 * last));
        let down: Vec<(f64, f64)> = (0..i).rev().map(|k| (speeds[k], amp[k])).collect();
        let up: Vec<(f64, f64)> = (i + 1..speeds.len()).map(|k| (speeds[k], amp[k])).collect();
        let lower = self.walk(&down, (speeds[0], low), level, peak)?;
        let upper = self.walk(&up, (last, high), level, peak)?;
        let mut cross = |s: f64| -> Result<f64, AnalysisError> {
            let (a, b) = if s < nc { (s, nc) } else { (nc, s) };
            let mut g = |x: f64| -> Result<f64, AnalysisError> { Ok(self.at(x)?.norm() - level) };
            let (ga, gb) = (g(a)?, g(b)?);
            if ga.signum() == gb.signum() {
                return Ok(s);
            }
            brent(g, a, b, ga, gb, 1e-9 * b.abs().max(a.abs()))
        };
        let (half_power, af, note) = match (lower, upper) {
            (Side::Below(a), Side::Below(b)) => {
                let (n1, n2) = (cross(a)?, cross(b)?);
                if n2 > n1 {
                    let hp = (rad_s_to_rpm(n1), rad_s_to_rpm(n2));
                    (Some(hp), Some(nc / (n2 - n1)), None)
                } else {
                    (
                        None,
                        None,
                        Some("the half-power speeds coincide".to_string()),
                    )
                }
            }
            // One side rises into a higher peak (two close modes): the half-power width
            // of the side that falls, doubled.
            (Side::Below(a), Side::Higher) | (Side::Higher, Side::Below(a)) => {
                let half = (cross(a)? - nc).abs();
                let side = if a < nc { "below" } else { "above" };
                let note = format!(
                    "one-sided: on the other side the response rises into a higher peak, so AF = N_c/(2 |N − N_c|) from the half-power speed {side} the peak"
                );
                (None, (half > 0.0).then(|| nc / (2.0 * half)), Some(note))
            }
            (l, u) => (None, None, Some(no_half_power_note(&l, &u))),
        };
        Ok(Refined {
            nc,
            amplitude: peak,
            phase_deg: q.arg().to_degrees(),
            half_power,
            af,
            note,
            resonance: false,
        })
    }

    /// Walks the sweep samples `(speed, amplitude)`, ordered away from the peak, and then,
    /// if needed, 16 exact evaluations from the sweep's end `bounds.0` to `bounds.1`.
    fn walk(
        &mut self,
        samples: &[(f64, f64)],
        bounds: (f64, f64),
        level: f64,
        peak: f64,
    ) -> Result<Side, AnalysisError> {
        for &(s, a) in samples {
            if a > peak {
                return Ok(Side::Higher);
            }
            if a < level {
                return Ok(Side::Below(s));
            }
        }
        let (end, limit) = bounds;
        if (limit - end).abs() > 0.0 && limit.is_finite() {
            for j in 1..=16 {
                let s = end + (limit - end) * j as f64 / 16.0;
                let a = self.at(s)?.norm();
                if a > peak {
                    return Ok(Side::Higher);
                }
                if a < level {
                    return Ok(Side::Below(s));
                }
            }
        }
        Ok(Side::NotReached)
    }
}

fn no_half_power_note(lower: &Side, upper: &Side) -> String {
    let side = |s: &Side, name: &str| match s {
        Side::Below(_) => None,
        Side::Higher => Some(format!(
            "{name} the peak the response rises above it before falling to peak/√2"
        )),
        Side::NotReached => Some(format!(
            "{name} the peak the response does not fall to peak/√2 in the speeds searched"
        )),
    };
    let parts: Vec<String> = [side(lower, "below"), side(upper, "above")]
        .into_iter()
        .flatten()
        .collect();
    format!("no half-power point: {}", parts.join("; "))
}

/// The peak with its API 617 verdict.
fn verdict(dof: &str, r: Refined, options: &PeakOptions) -> ResponsePeak {
    let above_onset = options
        .stability_onset_rad_s
        .is_some_and(|onset| r.nc >= onset);
    let critically_damped = !r.resonance && r.af.is_none_or(|a| a < CRITICALLY_DAMPED_AF);
    let mut sm = options
        .operating_range_rad_s
        .map(|range| separation_margin(r.nc, range, r.af));
    let mut reason = sm.as_ref().map(|m| margin_reason(r.af, m));
    let mut required = sm
        .as_ref()
        .and_then(|m| m.required.then_some(m.required_percent));
    if above_onset && let Some(m) = sm.as_mut() {
        m.meets = false;
        required = None;
        reason = Some(
            "above the stability onset: an unstable rotor has no steady unbalance response, no margin verdict"
                .into(),
        );
    }
    ResponsePeak {
        dof: dof.to_string(),
        speed_rad_s: r.nc,
        speed_rpm: rad_s_to_rpm(r.nc),
        amplitude: r.amplitude,
        phase_deg: r.phase_deg,
        half_power_rpm: r.half_power,
        amplification_factor: r.af.filter(|a| a.is_finite()),
        amplification_factor_note: r.note,
        critically_damped,
        resonance: r.resonance,
        above_stability_onset: above_onset,
        separation_margin: sm,
        separation_margin_required: required,
        separation_margin_reason: reason,
    }
}

/// Relative accuracy of a peak's speed (the square root of the rounding unit: a smooth
/// maximum is flat to second order, so its place is not resolved more finely than this).
const PEAK_SPEED_TOLERANCE: f64 = 1e-8;

/// The maximum of |f| on [a, b] from `x` inside (where |f| is at least its value at both
/// ends) by Brent's minimization of −|f|: parabolic steps through the three best points,
/// golden sections where a parabola would not shrink the bracket fast enough; returns
/// (argmax, f there), the argmax to [`PEAK_SPEED_TOLERANCE`]. A non-finite |f| (a resonance)
/// ends the search there.
fn brent_max(
    f: &mut impl FnMut(f64) -> Result<Complex64, AnalysisError>,
    (mut a, mut b): (f64, f64),
    x: f64,
) -> Result<(f64, Complex64), AnalysisError> {
    const GOLDEN: f64 = 0.381_966_011_250_105_1; // (3 − √5) / 2
    let at = |v: Complex64| -v.norm();
    let mut best = (x, f(x)?);
    let (mut x, mut fx) = (x, at(best.1));
    if !fx.is_finite() {
        return Ok(best);
    }
    let (mut w, mut fw, mut v, mut fv) = (x, fx, x, fx);
    // The last step and the one before it.
    let (mut step, mut before) = (0.0f64, 0.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        let tol = PEAK_SPEED_TOLERANCE * x.abs() + f64::MIN_POSITIVE;
        if (x - mid).abs() <= 2.0 * tol - 0.5 * (b - a) {
            break;
        }
        let parabolic = (before.abs() > tol)
            .then(|| parabola_step((x, fx), (w, fw), (v, fv)))
            .flatten()
            .filter(|&d| d.abs() < 0.5 * before.abs() && x + d > a && x + d < b);
        before = step;
        step = match parabolic {
            Some(d) if x + d - a < 2.0 * tol || b - (x + d) < 2.0 * tol => tol.copysign(mid - x),
            Some(d) => d,
            None => {
                before = if x >= mid { a - x } else { b - x };
                GOLDEN * before
            }
        };
        let u = if step.abs() >= tol {
            x + step
        } else {
            x + tol.copysign(step)
        };
        let q = f(u)?;
        let fu = at(q);
        if !fu.is_finite() {
            return Ok((u, q));
        }
        if fu <= fx {
            if u >= x {
                a = x
            } else {
                b = x
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
            best = (u, q);
        } else {
            if u < x {
                a = u
            } else {
                b = u
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok(best)
}

/// The step from x to the vertex of the parabola through three points, `None` when they are
/// collinear.
fn parabola_step((x, fx): (f64, f64), (w, fw): (f64, f64), (v, fv): (f64, f64)) -> Option<f64> {
    let r = (x - w) * (fx - fv);
    let q = (x - v) * (fx - fw);
    let p = (x - v) * q - (x - w) * r;
    let q = 2.0 * (q - r);
    let (p, q) = if q > 0.0 { (-p, q) } else { (p, -q) };
    (q != 0.0).then(|| p / q).filter(|d| d.is_finite())
}
