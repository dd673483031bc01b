//! `rotorgen time MODEL --speed-rpm S --duration T --dt DT [--csv FILE]`: the time response
//! at constant speed to the model's unbalance (exact discretization: no step-size error),
//! from rest, from the steady state, or from given initial displacements.

use std::fmt::Write;
use std::path::Path;

use clap::ValueEnum;
use serde::{Deserialize, Serialize};

use rotorgen::analysis::{
    TimeResponse, TimeResponseOptions, steady_state_initial_conditions, time_response,
};

use crate::commands::campbell::write_file;
use crate::commands::{check_speed, rpm_to_rad_s};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;
use crate::sweep::parse_initial;

/// The largest number of time steps.
pub const MAX_STEPS: usize = 2_000_000;

/// Where the motion starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Initial {
    /// q(0) = q̇(0) = 0 (or `--q0`): the unbalance response builds up.
    Rest,
    /// On the steady-state unbalance response (a periodic orbit from t = 0).
    Steady,
}

/// The result of `time`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TimeJson {
    /// The model's label.
    pub model: String,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Speed (rad/s).
    pub speed_rad_s: f64,
    /// Duration (s).
    pub duration: f64,
    /// Time step (s).
    pub dt: f64,
    /// Number of steps (`times` has one more entry).
    pub steps: usize,
    /// Start: `rest` or `steady`.
    pub initial: Initial,
    /// Forced by the model's unbalance.
    pub forced: bool,
    /// Coordinate names.
    pub dofs: Vec<String>,
    /// Sample times (s).
    pub times: Vec<f64>,
    /// q per DOF, per sample (m or rad).
    pub displacements: Vec<Vec<f64>>,
    /// Largest |q| per DOF over the run.
    pub max_abs: Vec<f64>,
}

/// The inputs of a run.
#[derive(Debug, Clone, Copy)]
pub struct TimeSpec {
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Duration (s).
    pub duration: f64,
    /// Step (s).
    pub dt: f64,
    /// Start.
    pub initial: Initial,
}

/// Checks the flags and chooses defaults: duration 20 revolutions (1 s at rest), step
/// duration/2000.
pub fn spec(
    speed_rpm: f64,
    duration: Option<f64>,
    dt: Option<f64>,
    initial: Initial,
) -> Result<TimeSpec> {
    let speed_rpm = check_speed("speed-rpm", speed_rpm)?;
    let positive = |flag: &str, v: f64| -> Result<f64> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(CliError::Argument(format!(
                "--{flag}: must be a positive number of seconds, got {v}"
            )))
        }
    };
    let duration = match duration {
        Some(d) => positive("duration", d)?,
        None if speed_rpm.abs() > 0.0 => 20.0 * 60.0 / speed_rpm.abs(),
        None => 1.0,
    };
    let dt = match dt {
        Some(h) => positive("dt", h)?,
        None => duration / 2000.0,
    };
    if dt > duration * (1.0 + 1e-9) {
        return Err(CliError::Argument(format!(
            "--dt {dt} is longer than --duration {duration}: no sample would fall inside the run"
        )));
    }
    let steps = steps_within(duration, dt) as f64;
    if steps > MAX_STEPS as f64 {
        return Err(CliError::Argument(format!(
            "--duration {duration} with --dt {dt} is {steps} steps; at most {MAX_STEPS}"
        )));
    }
    if steps < 1.0 {
        return Err(CliError::Argument(format!(
            "--dt {dt} is longer than --duration {duration}"
        )));
    }
    Ok(TimeSpec {
        speed_rpm,
        duration,
        dt,
        initial,
    })
}

/// The number of whole steps `dt` in `duration`: the last sample never lies past the
/// duration (a step count within 1e-9 of an integer is that integer).
fn steps_within(duration: f64, dt: f64) -> usize {
    (duration / dt + 1e-9).floor().max(0.0) as usize
}

/// The fewest samples per period of the fastest motion before the history (and `max |q|`)
/// is too coarse to follow it.
pub const SAMPLES_PER_PERIOD: f64 = 20.0;

/// A warning when fewer than [`SAMPLES_PER_PERIOD`] samples fall in a period of the forcing
/// (the running speed, with an unbalance) or, from rest or `--q0` with a step the user chose
/// (`user_dt`), of a lightly damped mode (ζ < 1 %) at the speed: the samples miss the peaks
/// of that motion. (The default step follows the forcing; a stiff model's highest modes,
/// barely excited, would warn on every default run.)
pub fn sampling_warning(
    model: &Loaded,
    s: &TimeSpec,
    forced: bool,
    user_dt: bool,
) -> Option<String> {
    let mut fastest: Option<(f64, String)> = None;
    let mut consider = |hz: f64, what: String| {
        if hz > 0.0 && fastest.as_ref().is_none_or(|(f, _)| hz > *f) {
            fastest = Some((hz, what));
        }
    };
    if forced {
        consider(
            s.speed_rpm.abs() / 60.0,
            "the unbalance forcing (1X)".into(),
        );
    }
    if user_dt
        && s.initial == Initial::Rest
        && let Ok(m) = rotorgen::analysis::modal_analysis(model.as_dyn(), rpm_to_rad_s(s.speed_rpm))
    {
        for (i, mode) in m.modes.iter().enumerate() {
            if mode.damping_ratio < 0.01 {
                consider(
                    mode.damped_natural_frequency_hz,
                    format!(
                        "mode {} (lightly damped, ζ = {:.2} %)",
                        i + 1,
                        100.0 * mode.damping_ratio
                    ),
                );
            }
        }
    }
    let (hz, what) = fastest?;
    let per_period = 1.0 / (hz * s.dt);
    (per_period < SAMPLES_PER_PERIOD).then(|| {
        format!(
            "--dt {} gives {:.1} samples per period of {what} at {} Hz: the history and max |q| \
             miss its peaks; use --dt {} or less ({} samples per period)",
            s.dt,
            per_period,
            output::num(hz),
            round_down(1.0 / (hz * SAMPLES_PER_PERIOD), 2),
            SAMPLES_PER_PERIOD
        )
    })
}

/// `x > 0` rounded down to `digits` significant digits, so that a suggested step is a number
/// a user types (`0.00083`, not `0.0008333`) and still satisfies the bound it is offered for.
fn round_down(x: f64, digits: i32) -> f64 {
    let scale = 10f64.powi(digits - 1 - x.log10().floor() as i32);
    let rounded = (x * scale).floor() / scale;
    // Decimal rounding of `floor / scale` can land a hair above `x`.
    if rounded > x { x } else { rounded }
}

/// Integrates.
pub fn compute(
    model: &Loaded,
    s: &TimeSpec,
    q0: Option<Vec<f64>>,
) -> Result<(TimeResponse, TimeJson)> {
    let spin = rpm_to_rad_s(s.speed_rpm);
    let forcing = model.forcing();
    let err = |e| model.analysis_error(e);
    let (q, v) = match s.initial {
        Initial::Rest => (q0, None),
        Initial::Steady => {
            let f = forcing.as_ref().ok_or_else(|| {
                CliError::Unsupported(format!(
                    "{}: --initial steady needs an unbalance, and the model declares none",
                    model.label
                ))
            })?;
            let (q, v) = steady_state_initial_conditions(model.as_dyn(), f, spin).map_err(err)?;
            (Some(q), Some(v))
        }
    };
    let steps = steps_within(s.duration, s.dt);
    let opts = TimeResponseOptions {
        speed_rad_s: spin,
        time_step: s.dt,
        steps,
        initial_displacement: q,
        initial_velocity: v,
    };
    let r = time_response(model.as_dyn(), forcing.as_ref(), &opts).map_err(err)?;
    let json = TimeJson {
        model: model.label.clone(),
        speed_rpm: s.speed_rpm,
        speed_rad_s: spin,
        duration: s.duration,
        dt: s.dt,
        steps,
        initial: s.initial,
        forced: forcing.is_some(),
        dofs: r.dof_names.clone(),
        times: r.times.clone(),
        max_abs: r
            .displacements
            .iter()
            .map(|d| d.iter().fold(0.0, |m: f64, x| m.max(x.abs())))
            .collect(),
        displacements: r.displacements.clone(),
    };
    Ok((r, json))
}

/// The history as CSV: `t,dof1,dof2,...`.
pub fn csv(r: &TimeResponse) -> String {
    let mut s = String::from("t");
    for d in &r.dof_names {
        s.push(',');
        s.push_str(d);
    }
    s.push('\n');
    for (k, t) in r.times.iter().enumerate() {
        let _ = write!(s, "{t}");
        for d in &r.displacements {
            let _ = write!(s, ",{:e}", d[k]);
        }
        s.push('\n');
    }
    s
}

/// Runs the command.
#[allow(clippy::too_many_arguments)]
pub fn run(
    model: &Loaded,
    speed_rpm: f64,
    duration: Option<f64>,
    dt: Option<f64>,
    initial: Initial,
    q0: Option<&str>,
    csv_path: Option<&Path>,
    json: bool,
) -> Result<String> {
    let s = spec(speed_rpm, duration, dt, initial)?;
    let q0 = q0.map(|q| parse_initial(q, model)).transpose()?;
    if q0.is_some() && initial == Initial::Steady {
        return Err(CliError::Argument(
            "--q0 and --initial steady exclude each other".into(),
        ));
    }
    if let Some(w) = sampling_warning(model, &s, model.forcing().is_some(), dt.is_some()) {
        crate::commands::warn(&w);
    }
    let (r, j) = compute(model, &s, q0)?;
    if let Some(p) = csv_path {
        write_file(p, &csv(&r))?;
    }
    if json {
        return Ok(output::json(&j));
    }
    let mut out = format!(
        "{}: time response at {} rpm, {} s in {} steps of {} s, from {}{}\n\n",
        model.label,
        s.speed_rpm,
        rotorgen::analysis::plot::number(s.duration),
        j.steps,
        rotorgen::analysis::plot::number(s.dt),
        match s.initial {
            Initial::Rest => "rest",
            Initial::Steady => "the steady state",
        },
        if j.forced {
            ", forced by the unbalance"
        } else {
            ", unforced"
        }
    );
    let last = j.times.len().saturating_sub(1);
    let unit = |i: usize| {
        if rotorgen::DynMatrices::is_angle(model.as_dyn(), i) {
            "rad"
        } else {
            "m"
        }
    };
    let rows: Vec<Vec<String>> = j
        .dofs
        .iter()
        .enumerate()
        .map(|(i, d)| {
            vec![
                d.clone(),
                unit(i).to_string(),
                output::num(j.max_abs[i]),
                output::num(j.displacements[i][last]),
            ]
        })
        .collect();
    out.push_str(&output::table(
        &["dof", "unit", "max |q|", "q at the end"],
        &rows,
    ));
    if let Some(p) = csv_path {
        out.push_str(&format!("\nwrote {}\n", p.display()));
    }
    Ok(out)
}

/// Runs `rotorgen time` on its parsed arguments.
pub fn run_args(a: &crate::args::TimeArgs, json: bool) -> Result<String> {
    let m = crate::load(&a.model)?;
    run(
        &m,
        a.speed_rpm,
        a.duration,
        a.dt,
        a.initial,
        a.q0.as_deref(),
        a.csv.as_deref(),
        json,
    )
}
