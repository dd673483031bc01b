//! Speed ranges and unit conversions. Speeds are rad/s in every API; results also carry rpm.

use serde::Serialize;

use super::error::{AnalysisError, finite};

/// rpm → rad/s.
#[inline]
pub fn rpm_to_rad_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::TAU / 60.0
}

/// rad/s → rpm. A speed that came from [`rpm_to_rad_s`] of a short decimal (`500`,
/// `1234.5`) returns that decimal exactly, not `499.99999999999994`: of the values within
/// rounding of the quotient, the one with the fewest decimals (up to 6) that converts back
/// to the same `rad_s` is returned.
pub fn rad_s_to_rpm(rad_s: f64) -> f64 {
    let rpm = rad_s * 60.0 / std::f64::consts::TAU;
    if !rpm.is_finite() {
        return rpm;
    }
    let mut scale = 1.0;
    for _ in 0..=6 {
        let c = (rpm * scale).round() / scale;
        if rpm_to_rad_s(c) == rad_s {
            return c;
        }
        scale *= 10.0;
    }
    rpm
}

/// Evenly spaced speeds from `start` to `end` (rad/s), both included.
///
/// JSON fields: `start`, `end` (rad/s), `points`.
///
/// ```
/// use rotorgen::analysis::SpeedRange;
/// let r = SpeedRange::rpm(0.0, 30_000.0, 301);
/// let s = r.speeds()?;
/// assert_eq!(s.len(), 301);
/// assert!((s[300] - 30_000.0 * std::f64::consts::TAU / 60.0).abs() < 1e-9);
/// assert!(SpeedRange::new(10.0, 5.0, 3).speeds().is_err());
/// // Round rpm stay round: 500 rpm, not 499.99999999999994.
/// let rpm: Vec<f64> = s.iter().map(|w| rotorgen::analysis::rad_s_to_rpm(*w)).collect();
/// assert_eq!(rpm[5], 500.0);
/// assert!(rpm.iter().enumerate().all(|(i, n)| *n == 100.0 * i as f64));
/// # Ok::<(), rotorgen::analysis::AnalysisError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedRange {
    /// First speed (rad/s).
    pub start: f64,
    /// Last speed (rad/s).
    pub end: f64,
    /// Number of speeds (≥ 1; 1 only when `start == end`).
    pub points: usize,
    /// Given in rpm ([`SpeedRange::rpm`]): the speeds are evenly spaced in rpm and converted
    /// one by one, so that round rpm values stay round ([`rad_s_to_rpm`]).
    #[serde(skip)]
    pub given_in_rpm: bool,
}

impl SpeedRange {
    /// A range in rad/s.
    pub fn new(start: f64, end: f64, points: usize) -> Self {
        SpeedRange {
            start,
            end,
            points,
            given_in_rpm: false,
        }
    }

    /// A range given in rpm (stored in rad/s).
    pub fn rpm(start_rpm: f64, end_rpm: f64, points: usize) -> Self {
        SpeedRange {
            start: rpm_to_rad_s(start_rpm),
            end: rpm_to_rad_s(end_rpm),
            points,
            given_in_rpm: true,
        }
    }

    /// The speeds (rad/s). Errors: no points, non-finite ends, `end < start`, or
    /// `end == start` with more than one point.
    pub fn speeds(&self) -> Result<Vec<f64>, AnalysisError> {
        finite("speed range start", self.start)?;
        finite("speed range end", self.end)?;
        if self.points == 0 {
            return Err(AnalysisError::EmptySpeedRange);
        }
        if self.end < self.start || (self.end == self.start && self.points > 1) {
            return Err(AnalysisError::ReversedSpeedRange {
                start: self.start,
                end: self.end,
            });
        }
        if self.points == 1 {
            return Ok(vec![self.start]);
        }
        let (a, b, to_rad_s): (f64, f64, fn(f64) -> f64) = if self.given_in_rpm {
            (
                rad_s_to_rpm(self.start),
                rad_s_to_rpm(self.end),
                rpm_to_rad_s,
            )
        } else {
            (self.start, self.end, |w| w)
        };
        let step = (b - a) / (self.points - 1) as f64;
        let mut v: Vec<f64> = (0..self.points)
            .map(|i| to_rad_s(a + step * i as f64))
            .collect();
        if let Some(last) = v.last_mut() {
            *last = self.end;
        }
        Ok(v)
    }
}

/// Checks a list of speeds (rad/s): non-empty, finite, strictly increasing.
pub fn check_speeds(speeds: &[f64]) -> Result<(), AnalysisError> {
    if speeds.is_empty() {
        return Err(AnalysisError::EmptySpeedRange);
    }
    for &s in speeds {
        finite("speed", s)?;
    }
    for w in speeds.windows(2) {
        if w[1] <= w[0] {
            return Err(AnalysisError::ReversedSpeedRange {
                start: w[0],
                end: w[1],
            });
        }
    }
    Ok(())
}
