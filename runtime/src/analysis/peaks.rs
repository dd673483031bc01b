//! Response peaks with the API 684 half-power amplification factor and separation margin.
//!
//! # Conventions (API 684 / API 617)
//! - **Amplification factor** `AF = N_c / (N_2 − N_1)`, where `N_c` is the peak speed and
//!   `N_1 < N_c < N_2` the speeds at which the amplitude has fallen to `peak/√2` (half power)
//!   on either side. Undefined (`null`) when the sweep ends before the response falls that far.
//! - **Separation margin**, given an operating range `[N_min, N_mcs]` (minimum operating and
//!   maximum continuous speed): for a peak below the range, `SM = 100 (N_min − N_c)/N_min` %;
//!   above it, `SM = 100 (N_c − N_mcs)/N_mcs` %; inside it, the negative of the smaller of
//!   `100 (N_c − N_min)/N_min` and `100 (N_mcs − N_c)/N_mcs`.
//! - **Required margin** (API 617): none when `AF < 2.5`; 5 % below / 15 % above for
//!   `2.5 ≤ AF ≤ 3.55`; for `AF > 3.55`, `100 − (84 + 6/(AF − 3))` % below and
//!   `(126 − 6/(AF − 3)) − 100` % above. With an undefined AF the 3.55+ rule is applied with
//!   AF = ∞ (16 % below, 26 % above), the conservative limit.

use num_complex::Complex64;
use serde::Serialize;

use super::error::AnalysisError;
use super::linsolve::ComplexSolver;
use super::roots::brent;
use super::speeds::rad_s_to_rpm;
use super::unbalance::{Forcing, ResponseEvaluator, UnbalanceResponse};
use crate::state_space::DynMatrices;

/// Options of [`find_peaks`].
///
/// JSON fields: `dofs` (coordinate names to scan; null for all), `operating_range_rad_s`
/// (`[min, max]` or null), `min_relative_height`.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct PeakOptions {
    /// Coordinates whose amplitude is scanned; `None` for all.
    pub dofs: Option<Vec<String>>,
    /// Operating speed range `(N_min, N_mcs)` (rad/s) for the separation margin.
    pub operating_range_rad_s: Option<(f64, f64)>,
    /// Peaks lower than this fraction of the channel's largest amplitude are ignored.
    pub min_relative_height: f64,
}

impl Default for PeakOptions {
    fn default() -> Self {
        PeakOptions {
            dofs: None,
            operating_range_rad_s: None,
            min_relative_height: 1e-3,
        }
    }
}

/// Which side of the operating range a peak lies on. JSON: `"below"`, `"inside"`, `"above"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RangeSide {
    /// Below the minimum operating speed.
    Below,
    /// Inside the operating range.
    Inside,
    /// Above the maximum continuous speed.
    Above,
}

/// Separation margin of a peak from the operating range (percent).
/// JSON fields: `side`, `actual_percent`, `required_percent`, `meets`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeparationMargin {
    /// Where the peak lies.
    pub side: RangeSide,
    /// Actual margin (%), negative inside the range.
    pub actual_percent: f64,
    /// Margin API 617 requires for this AF (%).
    pub required_percent: f64,
    /// `actual ≥ required`.
    pub meets: bool,
}

/// One response peak.
///
/// JSON fields: `dof`, `speed_rad_s`, `speed_rpm`, `amplitude`, `phase_deg`,
/// `half_power_rpm` (`[N1, N2]` or null), `amplification_factor` (or null),
/// `separation_margin` (or null).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponsePeak {
    /// Coordinate.
    pub dof: String,
    /// Peak speed N_c (rad/s).
    pub speed_rad_s: f64,
    /// Peak speed (rpm).
    pub speed_rpm: f64,
    /// Peak amplitude.
    pub amplitude: f64,
    /// Phase at the peak (degrees).
    pub phase_deg: f64,
    /// Half-power speeds (rpm).
    pub half_power_rpm: Option<(f64, f64)>,
    /// AF = N_c/(N_2 − N_1).
    pub amplification_factor: Option<f64>,
    /// Against the operating range, if one was given.
    pub separation_margin: Option<SeparationMargin>,
}

/// API 617's required separation margin (%) for a peak on `side` with amplification factor
/// `af` (`None` = undefined, treated as infinite).
pub fn required_separation_margin(af: Option<f64>, side: RangeSide) -> f64 {
    let af = af.unwrap_or(f64::INFINITY);
    if af < 2.5 {
        return 0.0;
    }
    match side {
        RangeSide::Below if af <= 3.55 => 5.0,
        RangeSide::Below => 100.0 - (84.0 + 6.0 / (af - 3.0)),
        RangeSide::Above | RangeSide::Inside if af <= 3.55 => 15.0,
        RangeSide::Above | RangeSide::Inside => 126.0 - 6.0 / (af - 3.0) - 100.0,
    }
}

/// The separation margin of a peak at `nc` from `[nmin, nmcs]` with amplification factor `af`.
pub fn separation_margin(nc: f64, (nmin, nmcs): (f64, f64), af: Option<f64>) -> SeparationMargin {
    let (side, actual) = if nc < nmin {
        (RangeSide::Below, 100.0 * (nmin - nc) / nmin)
    } else if nc > nmcs {
        (RangeSide::Above, 100.0 * (nc - nmcs) / nmcs)
    } else {
        (
            RangeSide::Inside,
            -(100.0 * (nc - nmin) / nmin).min(100.0 * (nmcs - nc) / nmcs),
        )
    };
    let required = match side {
        RangeSide::Inside => {
            // Compare against the nearer bound's rule.
            let below = (nc - nmin) / nmin <= (nmcs - nc) / nmcs;
            required_separation_margin(
                af,
                if below {
                    RangeSide::Below
                } else {
                    RangeSide::Above
                },
            )
        }
        s => required_separation_margin(af, s),
    };
    SeparationMargin {
        side,
        actual_percent: actual,
        required_percent: required,
        meets: actual >= required,
    }
}

/// Finds the peaks of the amplitude of each coordinate in `response` (computed by
/// [`unbalance_response`](super::unbalance_response) for `model` and `forcing`).
///
/// Each interior local maximum of the sweep is refined by golden-section search on the exact
/// response between its neighbours; the half-power speeds are found by walking the sweep
/// outward to the first amplitude below `peak/√2` and refining the crossing with Brent's
/// method, to 1e-9 relative. Peaks are sorted by coordinate order, then speed.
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
    let mut solver = ComplexSolver::new(eval.n());
    let names = model.dof_names();
    let selected: Vec<usize> = match &options.dofs {
        None => (0..names.len()).collect(),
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
            .collect::<Result<_, _>>()?,
    };
    let speeds = &response.speeds_rad_s;
    let mut out = Vec::new();
    for &dof in &selected {
        let amp = &response.dofs[dof].amplitude;
        let top = amp.iter().copied().fold(0.0, f64::max);
        if !super::error::above(top, 0.0) {
            continue;
        }
        for i in 1..amp.len().saturating_sub(1) {
            if !(amp[i] > amp[i - 1]
                && amp[i] >= amp[i + 1]
                && amp[i] >= options.min_relative_height * top)
            {
                continue;
            }
            let mut at =
                |s: f64| -> Result<Complex64, AnalysisError> { Ok(eval.at(s, &mut solver)?[dof]) };
            let (nc, q) = golden_max(&mut at, speeds[i - 1], speeds[i + 1])?;
            let peak = q.norm().max(amp[i]);
            let level = peak / std::f64::consts::SQRT_2;
            let lower = (0..i).rev().find(|&k| amp[k] < level);
            let upper = (i + 1..amp.len()).find(|&k| amp[k] < level);
            let mut crossing = |k: usize, inner: f64| -> Result<f64, AnalysisError> {
                let (a, b) = (speeds[k], inner);
                let mut g = |s: f64| -> Result<f64, AnalysisError> {
                    Ok(eval.at(s, &mut solver)?[dof].norm() - level)
                };
                let (ga, gb) = (g(a)?, g(b)?);
                if ga.signum() == gb.signum() {
                    return Ok(a);
                }
                brent(g, a, b, ga, gb, 1e-9 * b.abs().max(a.abs()))
            };
            let n1 = lower.map(|k| crossing(k, nc)).transpose()?;
            let n2 = upper.map(|k| crossing(k, nc)).transpose()?;
            let (half_power, af) = match (n1, n2) {
                (Some(a), Some(b)) if b > a => {
                    (Some((rad_s_to_rpm(a), rad_s_to_rpm(b))), Some(nc / (b - a)))
                }
                _ => (None, None),
            };
            out.push(ResponsePeak {
                dof: names[dof].clone(),
                speed_rad_s: nc,
                speed_rpm: rad_s_to_rpm(nc),
                amplitude: peak,
                phase_deg: q.arg().to_degrees(),
                half_power_rpm: half_power,
                amplification_factor: af,
                separation_margin: options
                    .operating_range_rad_s
                    .map(|r| separation_margin(nc, r, af)),
            });
        }
    }
    Ok(out)
}

/// Golden-section search for the maximum of |f| on [a, b]; returns (argmax, f there).
fn golden_max(
    f: &mut impl FnMut(f64) -> Result<Complex64, AnalysisError>,
    mut a: f64,
    mut b: f64,
) -> Result<(f64, Complex64), AnalysisError> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (f(c)?, f(d)?);
    while (b - a) > 1e-10 * b.abs().max(1.0) {
        if fc.norm() > fd.norm() {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d)?;
        }
    }
    Ok(if fc.norm() > fd.norm() {
        (c, fc)
    } else {
        (d, fd)
    })
}
