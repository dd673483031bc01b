//! Command-line values of the analyses: speed ranges `START:STOP:COUNT` (rpm), operating
//! ranges `MIN:MAX` (rpm), coordinate lists `x2,y2`, excitation orders `1,2`, initial
//! displacements `x1=1e-4`; the default speed range of a model; its unbalance.
//!
//! Every parser returns a one-line [`CliError::Argument`] naming the flag and the value.

use rotorgen::analysis::{Forcing, rad_s_to_rpm, rpm_to_rad_s};

use crate::error::{CliError, Result};
use crate::model::Loaded;

/// The largest number of speeds a sweep may have.
pub const MAX_SPEEDS: usize = 100_000;

/// A speed sweep given in rpm: `count` evenly spaced speeds from `start` to `stop`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SpeedSpec {
    /// First speed (rpm).
    pub start_rpm: f64,
    /// Last speed (rpm).
    pub stop_rpm: f64,
    /// Number of speeds.
    pub count: usize,
}

impl SpeedSpec {
    /// The speeds (rpm).
    pub fn rpm(&self) -> Vec<f64> {
        if self.count == 1 {
            return vec![self.start_rpm];
        }
        let step = (self.stop_rpm - self.start_rpm) / (self.count - 1) as f64;
        (0..self.count)
            .map(|k| {
                if k + 1 == self.count {
                    self.stop_rpm
                } else {
                    self.start_rpm + step * k as f64
                }
            })
            .collect()
    }

    /// The speeds (rad/s).
    pub fn rad_s(&self) -> Vec<f64> {
        self.rpm().into_iter().map(rpm_to_rad_s).collect()
    }

    /// `START:STOP:COUNT` as given.
    pub fn text(&self) -> String {
        format!("{}:{}:{}", self.start_rpm, self.stop_rpm, self.count)
    }
}

fn number(flag: &str, value: &str, what: &str, part: &str, hint: &str) -> Result<f64> {
    let x: f64 = part.trim().parse().map_err(|_| {
        CliError::Argument(format!(
            "--{flag} `{value}`: {what} `{part}` is not a number; {hint}"
        ))
    })?;
    if !x.is_finite() {
        return Err(CliError::Argument(format!(
            "--{flag} `{value}`: {what} must be a finite number, got `{part}`"
        )));
    }
    Ok(x)
}

/// Parses `--speeds START:STOP:COUNT` (rpm): 0 ≤ START < STOP and 2 ≤ COUNT ≤
/// [`MAX_SPEEDS`], or START = STOP with COUNT = 1.
pub fn parse_speeds(flag: &str, value: &str) -> Result<SpeedSpec> {
    let hint = "expected START:STOP:COUNT in rpm, e.g. 0:30000:301";
    let parts: Vec<&str> = value.split(':').collect();
    if parts.len() != 3 {
        return Err(CliError::Argument(format!("--{flag} `{value}`: {hint}")));
    }
    let start = number(flag, value, "START", parts[0], hint)?;
    let stop = number(flag, value, "STOP", parts[1], hint)?;
    let count: usize = parts[2].trim().parse().map_err(|_| {
        CliError::Argument(format!(
            "--{flag} `{value}`: COUNT `{}` is not a whole number of speeds; {hint}",
            parts[2]
        ))
    })?;
    let err = |m: String| Err(CliError::Argument(format!("--{flag} `{value}`: {m}")));
    if start < 0.0 {
        return err(format!("START must not be negative, got {start} rpm"));
    }
    if count == 0 {
        return err("COUNT must be at least 1 (2 or more for a range)".into());
    }
    if count > MAX_SPEEDS {
        return err(format!("COUNT must be at most {MAX_SPEEDS}, got {count}"));
    }
    if stop < start {
        return err(format!(
            "STOP ({stop} rpm) must not be below START ({start} rpm)"
        ));
    }
    if stop == start && count != 1 {
        return err(format!(
            "START and STOP are both {start} rpm: give STOP > START, or COUNT 1"
        ));
    }
    if stop > start && count < 2 {
        return err("a range needs COUNT of at least 2".into());
    }
    Ok(SpeedSpec {
        start_rpm: start,
        stop_rpm: stop,
        count,
    })
}

/// Parses `--operating-rpm MIN:MAX`: 0 < MIN ≤ MAX.
pub fn parse_operating(value: &str) -> Result<(f64, f64)> {
    let flag = "operating-rpm";
    let hint = "expected MIN:MAX in rpm, e.g. 9000:12000";
    let parts: Vec<&str> = value.split(':').collect();
    if parts.len() != 2 {
        return Err(CliError::Argument(format!("--{flag} `{value}`: {hint}")));
    }
    let lo = number(flag, value, "MIN", parts[0], hint)?;
    let hi = number(flag, value, "MAX", parts[1], hint)?;
    if lo <= 0.0 || hi < lo {
        return Err(CliError::Argument(format!(
            "--{flag} `{value}`: need 0 < MIN ≤ MAX"
        )));
    }
    Ok((lo, hi))
}

/// Parses `--order N[,N...]`: positive excitation orders.
pub fn parse_orders(value: &str) -> Result<Vec<f64>> {
    let mut out = Vec::new();
    for part in value.split(',') {
        let n = number(
            "order",
            value,
            "order",
            part,
            "expected positive numbers, e.g. 1 or 1,2",
        )?;
        if n <= 0.0 {
            return Err(CliError::Argument(format!(
                "--order `{value}`: an excitation order must be positive, got {n}"
            )));
        }
        out.push(n);
    }
    Ok(out)
}

/// Parses `--dofs x2,y2` against the model's coordinates.
pub fn parse_dofs(value: &str, model: &Loaded) -> Result<Vec<String>> {
    let names = model.dofs();
    let mut out: Vec<String> = Vec::new();
    for part in value.split(',') {
        let d = part.trim();
        if !names.iter().any(|n| n == d) {
            let suggestion = rotorgen::file_model::closest(d, names.iter().map(String::as_str))
                .map(|c| format!("did you mean `{c}`? "))
                .unwrap_or_default();
            return Err(CliError::Argument(format!(
                "--dofs `{value}`: `{d}` is not a coordinate of {}; {suggestion}the coordinates are: {}",
                model.label,
                names.join(", ")
            )));
        }
        if !out.iter().any(|o| o == d) {
            out.push(d.to_string());
        }
    }
    Ok(out)
}

/// Parses `--q0 x1=1e-4,theta1=0.1` into a displacement vector.
pub fn parse_initial(value: &str, model: &Loaded) -> Result<Vec<f64>> {
    let names = model.dofs();
    let mut q = vec![0.0; names.len()];
    for part in value.split(',') {
        let Some((d, v)) = part.split_once('=') else {
            return Err(CliError::Argument(format!(
                "--q0 `{value}`: expected DOF=VALUE pairs, e.g. x2=1e-4,y2=0"
            )));
        };
        let d = d.trim();
        let i = names.iter().position(|n| n == d).ok_or_else(|| {
            CliError::Argument(format!(
                "--q0 `{value}`: `{d}` is not a coordinate of {}; the coordinates are: {}",
                model.label,
                names.join(", ")
            ))
        })?;
        q[i] = number("q0", value, d, v, "expected DOF=VALUE pairs")?;
    }
    Ok(q)
}

/// Rounds up to 1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × a power of ten.
pub fn nice_ceil(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    for m in [1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0] {
        if m * p >= x * (1.0 - 1e-12) {
            return m * p;
        }
    }
    10.0 * p
}

/// The default speed range (rpm) of a model: for a model defined on a limited range of
/// speeds (coefficient tables), that range (a station rotor's: the range common to its
/// tables); the range the model declares (`speed_range_rpm`: 0 to 30 000 rpm for the 8-DOF
/// rotor, the model doc's speeds of interest); otherwise 0 to 1.5 × the second-lowest damped natural frequency at rest (or 2 × the
/// lowest when there is one mode), in rpm, rounded up.
pub fn default_range(model: &Loaded) -> Result<(f64, f64)> {
    default_range_with(model, None)
}

/// Whether [`default_range`] of `model` comes from its modes at rest.
pub fn range_from_modes_at_rest(model: &Loaded) -> bool {
    model.as_dyn().speed_limits().is_none() && model.as_dyn().speed_range_rpm().is_none()
}

/// [`default_range`] with the modal analysis at rest when the caller has it (`at_rest`:
/// [`modal_analysis`](rotorgen::analysis::modal_analysis) at 0 rad/s).
pub fn default_range_with(
    model: &Loaded,
    at_rest: Option<&rotorgen::analysis::ModalAnalysis>,
) -> Result<(f64, f64)> {
    if let Some((lo, hi)) = model.as_dyn().speed_limits() {
        return Ok(limits_rpm(lo, hi));
    }
    if let Some(range) = model.as_dyn().speed_range_rpm() {
        return Ok(range);
    }
    let computed;
    let modal = match at_rest {
        Some(m) => m,
        None => {
            computed = rotorgen::analysis::modal_analysis(model.as_dyn(), 0.0)
                .map_err(|e| model.analysis_error(e))?;
            &computed
        }
    };
    let f: Vec<f64> = modal
        .modes
        .iter()
        .map(|m| m.damped_natural_frequency_hz * 60.0)
        .collect();
    let top = match f.len() {
        0 => 3000.0,
        1 => 2.0 * f[0],
        _ => 1.5 * f[1].max(f[0]),
    };
    Ok((0.0, nice_ceil(top)))
}

/// The default speed (rpm) of the one-speed commands (`matrices`, `modal`): 0, or for a
/// model defined on a limited range of speeds (coefficient tables) the lowest speed of the
/// range common to its tables.
pub fn default_speed_rpm(model: &Loaded) -> f64 {
    model
        .as_dyn()
        .speed_limits()
        .map_or(0.0, |(lo, hi)| limits_rpm(lo, hi).0)
}

/// `--speed-rpm` if given, else [`default_speed_rpm`].
pub fn speed_or_default(model: &Loaded, speed_rpm: Option<f64>) -> f64 {
    speed_rpm.unwrap_or_else(|| default_speed_rpm(model))
}

/// The speed limits `lo`–`hi` (rad/s) in rpm, rounded inwards so that the ends converted
/// back to rad/s stay inside the limits.
fn limits_rpm(lo: f64, hi: f64) -> (f64, f64) {
    let (mut a, mut b) = (rad_s_to_rpm(lo), rad_s_to_rpm(hi));
    for _ in 0..4 {
        if rpm_to_rad_s(a) < lo {
            a = a.next_up();
        }
        if rpm_to_rad_s(b) > hi {
            b = b.next_down();
        }
    }
    (a, b)
}

/// The sweep of `--speeds`, or the model's default range with `count` speeds.
pub fn speeds_or_default(model: &Loaded, speeds: Option<&str>, count: usize) -> Result<SpeedSpec> {
    speeds_or_default_with(model, speeds, count, None)
}

/// [`speeds_or_default`] with the modal analysis at rest when the caller has it (see
/// [`default_range_with`]).
pub fn speeds_or_default_with(
    model: &Loaded,
    speeds: Option<&str>,
    count: usize,
    at_rest: Option<&rotorgen::analysis::ModalAnalysis>,
) -> Result<SpeedSpec> {
    match speeds {
        Some(s) => parse_speeds("speeds", s),
        None => {
            let (a, b) = default_range_with(model, at_rest)?;
            Ok(SpeedSpec {
                start_rpm: a,
                stop_rpm: b,
                count,
            })
        }
    }
}

/// The speeds of `spec` (rpm) with `points` more in ±`half_width` (a fraction) around each
/// of `centers` (rpm), inside the range; sorted, without duplicates. Sharp resonances
/// (amplification factors of 50 and more) need the extra points to show in a plot.
pub fn refine_around(
    spec: &SpeedSpec,
    centers: &[f64],
    half_width: f64,
    points: usize,
) -> Vec<f64> {
    let mut v = spec.rpm();
    for &c in centers {
        let (a, b) = (
            (c * (1.0 - half_width)).max(spec.start_rpm),
            (c * (1.0 + half_width)).min(spec.stop_rpm),
        );
        if b > a && points > 1 {
            v.extend((0..points).map(|k| a + (b - a) * k as f64 / (points - 1) as f64));
        }
    }
    v.retain(|x| x.is_finite());
    v.sort_by(f64::total_cmp);
    let span = (spec.stop_rpm - spec.start_rpm).abs().max(1.0);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * span);
    v
}

/// The default operating range for separation margins: the top quarter of the sweep,
/// [0.75, 1] × its last speed.
pub fn default_operating(spec: &SpeedSpec) -> (f64, f64) {
    (0.75 * spec.stop_rpm, spec.stop_rpm)
}

/// The model's unbalance, or an error saying the model declares none.
pub fn require_forcing(model: &Loaded) -> Result<Forcing> {
    model.forcing().ok_or_else(|| {
        CliError::Unsupported(format!(
            "{}: the model declares no unbalance (a model file's `[[unbalance]]`, a matrix file's `unbalance`)",
            model.label
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds() {
        let s = parse_speeds("speeds", "0:3000:4").unwrap();
        assert_eq!(s.rpm(), vec![0.0, 1000.0, 2000.0, 3000.0]);
        assert!(parse_speeds("speeds", "10:5:3").is_err());
        assert!(parse_speeds("speeds", "a:b:c").is_err());
        assert!(parse_speeds("speeds", "0:10:0").is_err());
        assert!(parse_speeds("speeds", "0:10").is_err());
        assert!(parse_speeds("speeds", "5:5:1").is_ok());
        assert!(parse_speeds("speeds", "0:inf:3").is_err());
    }

    #[test]
    fn limits_stay_inside_when_converted_back() {
        for rpm in [4000.0, 3000.0, 12_000.0, 13_000.0, 1234.5678] {
            let (lo, hi) = (rpm_to_rad_s(rpm), rpm_to_rad_s(rpm * 2.7));
            let (a, b) = limits_rpm(lo, hi);
            assert!(rpm_to_rad_s(a) >= lo && rpm_to_rad_s(b) <= hi, "{rpm}");
            assert!((a - rpm).abs() < 1e-9 * rpm);
        }
    }

    #[test]
    fn nice() {
        assert_eq!(nice_ceil(2900.0), 3000.0);
        assert_eq!(nice_ceil(3100.0), 4000.0);
        assert_eq!(nice_ceil(14_000.0), 15_000.0);
    }
}
