//! The one function that builds the [`Report`] from a model and the options: each analysis
//! run once, then the plots, the summary lines and the page text.

use std::time::Instant;

use rotorgen::analysis::{
    CampbellDiagram, CriticalSpeed, EigenMethod, ModalAnalysis, ModalOptions, ModeWindow,
    modal_analysis,
};

use super::data::{Figure, Page, Report};
use super::plots;
use super::progress::Progress;
use super::sensitivity::LeastDampedJson;
use super::summary;
use crate::commands::campbell::{
    CampbellJson, StabilityJson, campbell_json, critical_json, criticals, diagram_with, stability,
};
use crate::commands::level1::Level1Json;
use crate::commands::modal::{self, ModalJson};
use crate::commands::static_load::StaticJson;
use crate::commands::time::{self, Initial, TimeJson, TimeSpec};
use crate::commands::ucs::UcsJson;
use crate::commands::unbalance::{self, Operating, PeakJson, Unbalance, UnbalanceJson};
use crate::commands::{equations, matrices, params, rpm_to_rad_s};
use crate::error::Result;
use crate::model::Loaded;
use crate::sweep::{SpeedSpec, range_from_modes_at_rest, speeds_or_default_with};

/// Options of the report.
#[derive(Debug, Clone, Default)]
pub struct Options<'a> {
    /// `--speeds`, if given.
    pub speeds: Option<&'a str>,
    /// `--operating-rpm`, if given.
    pub operating_rpm: Option<&'a str>,
    /// Show a progress bar (on a terminal, without `--json`).
    pub progress: bool,
    /// `--all-modes`: every mode in the Campbell diagram, by the dense solver, whatever the
    /// model's size (see [`campbell_options`]).
    pub all_modes: bool,
}

/// Number of speeds of the report's sweeps.
pub const SPEEDS: usize = 301;

/// The results of the analyses, before the plots and the page.
pub(super) struct Analyses {
    /// The sweep.
    pub spec: SpeedSpec,
    /// The operating range of the separation margins.
    pub operating: Operating,
    /// The modal analyses at `modal_json`'s speeds.
    pub modal: Vec<ModalAnalysis>,
    /// Their JSON form.
    pub modal_json: Vec<ModalJson>,
    /// The Campbell diagram (its modal analyses kept for the stability onset).
    pub diagram: CampbellDiagram,
    /// The 1X critical speeds.
    pub criticals: Vec<CriticalSpeed>,
    /// The diagram's JSON form.
    pub campbell: CampbellJson,
    /// The stability onset.
    pub stability: StabilityJson,
    /// The unbalance sweep, when the model declares an unbalance.
    pub unbalance: Option<Unbalance>,
    /// The speed of the time response (rpm).
    pub time_speed_rpm: f64,
    /// The time response.
    pub time: TimeJson,
}

/// Builds the report of `model`: runs every analysis once, draws the plots, writes the
/// summary lines. `progress` shows the stages.
pub fn build(model: &Loaded, opts: &Options<'_>, progress: &Progress) -> Result<Report> {
    let started = Instant::now();
    // The modes at rest, when the default range needs them: computed once, for the range
    // and for the first mode table.
    let at_rest = match opts.speeds.is_none() && range_from_modes_at_rest(model) {
        true => Some(modal_analysis(model.as_dyn(), 0.0).map_err(|e| model.analysis_error(e))?),
        false => None,
    };
    let spec = speeds_or_default_with(model, opts.speeds, SPEEDS, at_rest.as_ref())?;
    let matrix_rpm = matrices_speed(model, spec.start_rpm);
    let m0 = model.matrices_at(rpm_to_rad_s(matrix_rpm))?;
    let declared = model.as_dyn().operating_range_rpm();
    let operating = Operating::resolve(opts.operating_rpm, declared, &spec)?;
    // The sweeps (one after the other: each needs the one before) beside the analyses that
    // need none of them, on the other core while the sweeps' sequential parts run.
    let (a, (side, own)) = rayon::join(
        || analyses(model, (spec, at_rest), operating, opts, progress),
        || {
            (
                side_sections(model, matrix_rpm, operating.rpm.1),
                model_sections(model, matrix_rpm, &m0),
            )
        },
    );
    let (a, mut side, own) = (a?, side?, own?);
    progress.stage("plots");
    let mut drawn = plots::draw(model, &a)?;
    drawn.figures.append(&mut side.figures);
    drawn.notes.append(&mut side.notes);
    drawn.notes.extend(window_note(model, &a.campbell));
    let unb = a.unbalance.as_ref().map(|u| &u.json);
    let mut lines = summary::lines(&a, unb.and_then(largest_peak));
    lines.extend(super::level1::summary_line(side.level1.as_ref()));
    let page = Page {
        dofs_text: dofs_text(model, &model.dofs()),
        no_equations_note: own
            .equations_text
            .is_none()
            .then(|| no_equations_note(model).to_string()),
        equations_text: own.equations_text,
        unbalance_outside_equations: own.unforced_equations && unb.is_some(),
        parameter_file: own.parameter_file,
        plot_dofs: drawn.plot_dofs,
        figures: drawn.figures,
        notes: drawn.notes,
    };
    Ok(Report {
        model: model.label.clone(),
        type_name: model.name(),
        description: model.description(),
        dofs: model.dofs(),
        parameters: model.params(),
        equations: own.equations,
        matrices: own.matrices,
        speeds: a.spec,
        operating_range_rpm: a.operating.rpm,
        operating_range_is_default: a.operating.is_default,
        operating_range_source: a.operating.source,
        declared_operating_range_rpm: a.operating.declared,
        critical_speeds: critical_json(&a.criticals),
        unbalance: a.unbalance.map(|u| u.json),
        plots: page.figures.iter().map(|f| f.file.clone()).collect(),
        modal: a.modal_json,
        campbell: a.campbell,
        stability: a.stability,
        time: a.time,
        ucs: side.ucs,
        static_load: side.static_load,
        level1: side.level1,
        sensitivity: side.sensitivity,
        summary: lines,
        version: env!("CARGO_PKG_VERSION").to_string(),
        date: utc_date(),
        elapsed_ms: started.elapsed().as_secs_f64() * 1e3,
        page,
    })
}

/// The model's own sections, which need no analysis.
struct ModelSections {
    /// The printed equations of motion (a derived model's).
    equations_text: Option<String>,
    /// Their symbolic JSON form.
    equations: Option<serde_json::Value>,
    /// The equations have no forcing terms.
    unforced_equations: bool,
    /// The parameter file (a model with parameters).
    parameter_file: Option<String>,
    /// The matrices at the report's matrix speed.
    matrices: matrices::MatricesJson,
}

/// The [`ModelSections`] of `model`, its matrices `m0` at `matrix_rpm`.
fn model_sections(
    model: &Loaded,
    matrix_rpm: f64,
    m0: &rotorgen::SystemMatrices,
) -> Result<ModelSections> {
    let eq = model.equations();
    Ok(ModelSections {
        equations_text: eq
            .as_ref()
            .map(|e| e.to_text(model.spin_symbol().unwrap_or(""))),
        unforced_equations: eq.as_ref().is_some_and(|e| e.forcing.entries.is_empty()),
        equations: match eq {
            Some(_) => Some(equations::symbolic(model)?),
            None => None,
        },
        parameter_file: match model.params().is_empty() {
            true => None,
            false => Some(params::run(model, false)?),
        },
        matrices: matrices::to_json(model, matrix_rpm, m0),
    })
}

/// The sections that need no sweep: the undamped critical speed map, the static load, the
/// sensitivities at the top of the operating range.
struct Side {
    /// The map.
    ucs: Option<UcsJson>,
    /// The static analysis.
    static_load: Option<StaticJson>,
    /// The sensitivities.
    sensitivity: Option<LeastDampedJson>,
    /// The Level I analysis, when the station file declares cross-coupling.
    level1: Option<Level1Json>,
    /// The map's, the static load's and Level I's figures, in this order, after the
    /// analyses' plots.
    figures: Vec<Figure>,
    /// What they could not do.
    notes: Vec<String>,
}

/// The [`Side`] sections of `model`: the static load at `matrix_rpm`, the sensitivities and
/// Level I at `top_rpm` (the top of the operating range; Level I at the file's own speed when
/// it declares one).
fn side_sections(model: &Loaded, matrix_rpm: f64, top_rpm: f64) -> Result<Side> {
    let (mut figures, mut notes) = (Vec::new(), Vec::new());
    let ucs = super::ucs::section(model, &mut figures, &mut notes)?;
    let static_load = super::static_load::section(model, matrix_rpm, &mut figures, &mut notes);
    let level1 = super::level1::section(model, top_rpm, &mut figures, &mut notes);
    Ok(Side {
        ucs,
        static_load,
        level1,
        sensitivity: super::sensitivity::compute(model, top_rpm),
        figures,
        notes,
    })
}

/// Runs the analyses (`at_rest`: the modes at 0 rpm, when already computed): modes at three
/// speeds beside the Campbell diagram, its 1X critical
/// speeds beside the stability onset, the unbalance sweep, the time response.
fn analyses(
    model: &Loaded,
    (spec, at_rest): (SpeedSpec, Option<ModalAnalysis>),
    operating: Operating,
    opts: &Options<'_>,
    progress: &Progress,
) -> Result<Analyses> {
    progress.stage("modes and Campbell diagram");
    let (modes, d) = rayon::join(
        || modes(model, &spec, at_rest),
        || diagram_with(model, &spec, &campbell_options(model, opts.all_modes)),
    );
    let ((modal, modal_json), d) = (modes?, d?);
    progress.stage("critical speeds and stability");
    // Both continue the diagram's modes and neither needs the other.
    let (crit, stab) = rayon::join(|| criticals(model, &d, &[1.0]), || stability(model, &d));
    let (crit, stab) = (crit?, stab?);
    let campbell = campbell_json(model, &d, &crit);
    progress.stage("unbalance response");
    let unb = match model.forcing() {
        Some(_) => {
            let centers: Vec<f64> = crit.iter().map(|c| c.speed_rpm).collect();
            let speeds = crate::sweep::refine_around(&spec, &centers, 0.04, 121);
            Some(unbalance::compute(
                model,
                &speeds,
                &[],
                operating,
                stab.onset_rpm,
            )?)
        }
        None => None,
    };
    progress.stage("time response");
    let time_speed_rpm = unb
        .as_ref()
        .and_then(|u| largest_peak(&u.json))
        .map(|p| p.rpm)
        .or_else(|| crit.first().map(|c| c.speed_rpm))
        .unwrap_or(0.5 * (spec.start_rpm + spec.stop_rpm));
    let time = time_response(model, time_speed_rpm, &modal_json)?;
    Ok(Analyses {
        spec,
        operating,
        modal,
        modal_json,
        diagram: d,
        criticals: crit,
        campbell,
        stability: stab,
        unbalance: unb,
        time_speed_rpm,
        time,
    })
}

/// The smallest model (DOFs) whose Campbell diagram, critical speeds and stability onset the
/// report computes with the partial solver. From here a dense analysis of every mode at each
/// of the report's 301 speeds costs seconds (80 DOFs: 3.7 s of the report's 3.8 s). `campbell`
/// switches at 100 DOFs ([`rotorgen::analysis::KRYLOV_MIN_STATE`]); the report, which also
/// continues the modes for the critical speeds and the stability onset, earlier.
pub const PARTIAL_MIN_DOFS: usize = 40;

/// The window of the report's partial Campbell diagram: at least the lowest
/// 12 modes (the plots' `PLOTTED_TRACKS`) and every mode up to 3.5 × the top speed, so that the plot
/// (the tracks that start below 3 × the top speed's 1X frequency, at least that many) loses
/// no track: the margin covers |λ| ≥ ω_d and forward modes that stiffen with speed.
pub const WINDOW: ModeWindow = ModeWindow {
    min_modes: plots::PLOTTED_TRACKS,
    max_frequency_rad_s: None,
    speed_factor: 3.5,
};

/// The solver of the report's Campbell diagram (and so of its critical speeds and stability
/// onset, which continue its modes): for a model of [`PARTIAL_MIN_DOFS`] or more, the
/// partial one with [`WINDOW`] (automatic, as `campbell`, for a matrix file, whose band may be
/// the whole matrix, and from `campbell`'s own threshold on); every mode, dense, below or with
/// `all_modes`.
pub fn campbell_options(model: &Loaded, all_modes: bool) -> ModalOptions {
    if all_modes {
        return ModalOptions::all_modes();
    }
    let n = model.dofs().len();
    let auto = ModalOptions::default();
    let method = if auto.partial_for(n) || model.is_matrix() {
        EigenMethod::Auto
    } else {
        EigenMethod::Krylov
    };
    if n < PARTIAL_MIN_DOFS {
        return auto;
    }
    ModalOptions {
        method,
        window: WINDOW,
        ..auto
    }
}

/// The page's note on a partial Campbell diagram: which modes it, the critical speeds and the
/// stability onset cover, and how to get every mode (none for a dense diagram).
fn window_note(model: &Loaded, c: &CampbellJson) -> Option<String> {
    let counts = c.window.iter().map(|w| w.eigenvalues_counted);
    let (fewest, most) = (counts.clone().min()?, counts.max()?);
    let fmax = c
        .window
        .iter()
        .map(|w| w.max_frequency_hz)
        .fold(0.0, f64::max);
    Some(format!(
        "The Campbell diagram, the log-dec plot, the critical speeds and the stability onset cover the modes with undamped natural frequency below {} Hz (partial solver; at each speed the argument principle counts the {} to {} eigenvalues inside, none missed); the mode tables list every mode; `rotorgen campbell {} --all-modes` tracks every mode.",
        crate::output::num(fmax),
        fewest,
        most,
        model.label
    ))
}

/// The modes at the first, middle and last speed of `spec` (the first only for one speed).
fn modes(
    model: &Loaded,
    spec: &SpeedSpec,
    at_rest: Option<ModalAnalysis>,
) -> Result<(Vec<ModalAnalysis>, Vec<ModalJson>)> {
    let mut speeds = vec![spec.start_rpm];
    if spec.stop_rpm > spec.start_rpm {
        speeds.push(0.5 * (spec.start_rpm + spec.stop_rpm));
        speeds.push(spec.stop_rpm);
    }
    let mut at_rest = at_rest.filter(|_| spec.start_rpm == 0.0);
    let results: Vec<ModalAnalysis> = speeds
        .iter()
        .map(|&s| match (s == 0.0).then(|| at_rest.take()).flatten() {
            Some(m) => Ok(m),
            None => modal_analysis(model.as_dyn(), rpm_to_rad_s(s)),
        })
        .collect::<std::result::Result<_, _>>()
        .map_err(|e| model.analysis_error(e))?;
    let json = speeds
        .iter()
        .zip(&results)
        .map(|(&s, m)| modal::to_json(model, s, m))
        .collect();
    Ok((results, json))
}

/// The time response at `speed_rpm`: 30 revolutions from rest under the unbalance, or
/// without one a free vibration from 1e-3 on the first DOF over 10 periods of the lowest
/// mode at the first speed.
fn time_response(model: &Loaded, speed_rpm: f64, modal: &[ModalJson]) -> Result<TimeJson> {
    let forced = model.forcing().is_some();
    let (duration, q0) = if forced && speed_rpm > 0.0 {
        (30.0 * 60.0 / speed_rpm, None)
    } else {
        let mut q = vec![0.0; model.dofs().len()];
        if let Some(x) = q.first_mut() {
            *x = 1e-3;
        }
        let lowest_hz = modal
            .first()
            .and_then(|m| m.modes.first())
            .map(|m| m.frequency_hz);
        (lowest_hz.map_or(1.0, |f| 10.0 / f.max(1e-6)), Some(q))
    };
    let spec = TimeSpec {
        speed_rpm,
        duration,
        dt: duration / 1500.0,
        initial: Initial::Rest,
    };
    Ok(time::compute(model, &spec, q0)?.1)
}

/// The largest peak of the translational DOFs (all DOFs if none is translational).
pub(super) fn largest_peak(u: &UnbalanceJson) -> Option<&PeakJson> {
    let cmp = |a: &&PeakJson, b: &&PeakJson| a.amplitude.total_cmp(&b.amplitude);
    u.peaks
        .iter()
        .filter(|p| p.unit != "rad")
        .max_by(cmp)
        .or_else(|| u.peaks.iter().max_by(cmp))
}

/// The speed (rpm) of the report's matrices: 0, or the sweep's start for a model defined on
/// a limited range of speeds (coefficient tables).
fn matrices_speed(model: &Loaded, start_rpm: f64) -> f64 {
    if model.as_dyn().speed_limits().is_some() {
        start_rpm
    } else {
        0.0
    }
}

/// The coordinate names for the page's header: all of them, or for a station rotor the
/// pattern and the first and last.
fn dofs_text(model: &Loaded, dofs: &[String]) -> String {
    match (model.rotor(), dofs.first(), dofs.last()) {
        (Some(r), Some(first), Some(last)) => format!(
            "x, y, theta_x, theta_y at each of its {} nodes ({first} … {last})",
            r.node_count()
        ),
        _ => dofs.join(", "),
    }
}

/// The paragraph for a model without symbolic equations.
fn no_equations_note(model: &Loaded) -> &'static str {
    if model.is_station() {
        "M q'' + (C_b + Ω G) q' + K q = F(t). A station rotor is assembled numerically from its Timoshenko shaft elements, disks and bearings: no symbolic equations."
    } else {
        "M q'' + (C_b + Ω G) q' + K q = F(t). A matrix model holds numbers only: no symbolic equations."
    }
}

/// Today's date in UTC, `YYYY-MM-DD`.
fn utc_date() -> String {
    ::time::OffsetDateTime::now_utc().date().to_string()
}
