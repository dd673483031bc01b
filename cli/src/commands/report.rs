//! `rotorgen report MODEL --out DIR`: the main job. Runs every analysis at sensible defaults
//! (modes at a few speeds, the Campbell diagram with 1X critical speeds, the stability onset,
//! the unbalance sweep with its peaks, a short time response), prints a short summary, and
//! writes `DIR/index.html` (one self-contained page: equations, tables, every plot inline as
//! SVG; no scripts, no links), each plot as `DIR/*.svg`, and `DIR/results.json`.

use std::fmt::Write;
use std::path::Path;
use std::time::Instant;

use rotorgen::analysis::{CampbellDiagram, ModalAnalysis, modal_analysis, plot};

use crate::commands::campbell::{
    CampbellJson, CriticalJson, StabilityJson, campbell_json, critical_json, criticals, diagram,
    stability, stability_line,
};
use crate::commands::modal::ModalJson;
use crate::commands::time::{Initial, TimeJson, TimeSpec};
use crate::commands::unbalance::{
    Operating, PEAK_HEADERS, PeakJson, UnbalanceJson, amplitude_text, default_plot_dofs, peak_rows,
    peak_table,
};
use crate::commands::{equations, matrices, modal, params, station, time, unbalance};
use crate::error::{CliError, Result};
use crate::model::Loaded;
use crate::output;
use crate::output::whirl_name;
use crate::svg::{Series, esc, line_plot};
use crate::sweep::speeds_or_default;

/// Options of the report.
#[derive(Debug, Clone, Default)]
pub struct Options<'a> {
    /// `--speeds`, if given.
    pub speeds: Option<&'a str>,
    /// `--operating-rpm`, if given.
    pub operating_rpm: Option<&'a str>,
    /// Show a progress bar (on a terminal, without `--json`).
    pub progress: bool,
}

/// Number of speeds of the report's sweeps.
pub const SPEEDS: usize = 301;

/// An SVG sketch of the rotor: the shaft along z, each station a disk, bearings as
/// triangles under the stations they act on. `None` without station positions.
pub fn rotor_svg(model: &Loaded) -> Option<String> {
    let stations = model.stations();
    let zs: Vec<f64> = stations.iter().filter_map(|s| s.position).collect();
    if zs.is_empty() || zs.len() != stations.len() {
        return None;
    }
    let (lo, hi) = zs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
            (a.min(*z), b.max(*z))
        });
    let span = if hi > lo { hi - lo } else { 1.0 };
    let (w, h, pad) = (640.0, 220.0, 60.0);
    let x = |z: f64| {
        if hi > lo {
            pad + (z - lo) / span * (w - 2.0 * pad)
        } else {
            w / 2.0
        }
    };
    let bearing_dofs: Vec<usize> = match model.derivation() {
        Some(d) => d
            .damping
            .entries
            .iter()
            .chain(&d.stiffness.entries)
            .filter(|(i, j, e)| i == j && d.names.text(e).contains("bearing"))
            .map(|(i, _, _)| *i)
            .collect(),
        // A matrix model: stations with damping to ground.
        None => model
            .matrices_at(crate::commands::rpm_to_rad_s(
                crate::sweep::default_speed_rpm(model),
            ))
            .map(|m| {
                (0..m.ndof())
                    .filter(|&i| m.damping[(i, i)] != 0.0)
                    .collect()
            })
            .unwrap_or_default(),
    };
    let mut s = String::new();
    let _ = write!(
        s,
        r##"<svg xmlns="http://www.w3.org/2000/svg" class="plot" id="rotor-sketch" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"##
    );
    let _ = write!(s, r##"<rect width="{w}" height="{h}" fill="#ffffff"/>"##);
    let _ = write!(
        s,
        r##"<line x1="{}" y1="100" x2="{}" y2="100" stroke="#555" stroke-width="6"/>"##,
        x(lo) - 20.0,
        x(hi) + 20.0
    );
    for st in &stations {
        let z = st.position.unwrap_or(lo);
        let cx = x(z);
        let _ = write!(
            s,
            r##"<rect x="{}" y="70" width="12" height="60" rx="3" fill="#2a6fb0"/><text x="{cx}" y="55" text-anchor="middle">station {}</text><text x="{cx}" y="190" text-anchor="middle">z = {} m</text>"##,
            cx - 6.0,
            esc(&st.name),
            output::num(z)
        );
        if bearing_dofs.contains(&st.x) {
            let _ = write!(
                s,
                r##"<polygon points="{},160 {},135 {},160" fill="#c0392b"/>"##,
                cx - 14.0,
                cx,
                cx + 14.0
            );
        }
    }
    s.push_str("</svg>");
    Some(s)
}

/// The rotor's picture: a station rotor drawn to scale, or the sketch of the stations of a
/// model with station positions (none without).
fn rotor_plot(
    model: &Loaded,
) -> std::result::Result<Option<Plot>, rotorgen::analysis::AnalysisError> {
    if let Some(r) = model.rotor() {
        return Ok(Some(Plot {
            file: "rotor.svg",
            caption: "The rotor to scale: the shaft from its element diameters (core dark grey, layers light grey), disks (blue) as uniform disks of their mass and inertias, bearings (red) and seals (green) at their nodes".into(),
            svg: station::drawing(r, &format!("{}: {} nodes", r.name(), r.node_count()))?,
        }));
    }
    Ok(rotor_svg(model).map(|svg| Plot {
        file: "rotor.svg",
        caption: "The rotor: stations (blue) at their axial positions, bearings (red)".into(),
        svg,
    }))
}

/// The mode shapes `shown` of `modal`: along the shaft for a station rotor, else at the
/// stations.
fn mode_shapes_plot(
    model: &Loaded,
    modal: &ModalAnalysis,
    shown: &[usize],
) -> std::result::Result<String, rotorgen::analysis::AnalysisError> {
    match model.rotor() {
        Some(r) => station::mode_shapes(r, modal, shown),
        None => plot::mode_shapes_svg(modal, &model.stations(), shown),
    }
}

/// The most tracks the Campbell and log-dec plots show in full.
const PLOTTED_TRACKS: usize = 12;

/// The diagram as plotted: a model with more than [`PLOTTED_TRACKS`] tracks (a station rotor
/// of many nodes) keeps those that start below 3 × the top speed's 1X frequency (at least the
/// lowest [`PLOTTED_TRACKS`]), so the plot shows the modes the running speed can excite; with
/// a caption note. The per-speed modal analyses are not copied.
fn campbell_view(d: &CampbellDiagram, stop_rpm: f64) -> (CampbellDiagram, String) {
    let start = |t: &rotorgen::analysis::ModeTrack| {
        t.points.first().map_or(f64::INFINITY, |p| p.frequency_hz)
    };
    let mut starts: Vec<f64> = d.tracks.iter().map(start).collect();
    starts.sort_by(f64::total_cmp);
    let cap = (3.0 * stop_rpm / 60.0).max(starts.get(PLOTTED_TRACKS - 1).copied().unwrap_or(0.0));
    let tracks: Vec<_> = if d.tracks.len() > PLOTTED_TRACKS {
        d.tracks
            .iter()
            .filter(|t| start(t) <= cap)
            .cloned()
            .collect()
    } else {
        d.tracks.clone()
    };
    let note = if tracks.len() < d.tracks.len() {
        format!(
            " ({} of {} modes: those starting below {} Hz)",
            tracks.len(),
            d.tracks.len(),
            output::num(cap)
        )
    } else {
        String::new()
    };
    let view = CampbellDiagram {
        dof_names: d.dof_names.clone(),
        stations: d.stations.clone(),
        speeds_rad_s: d.speeds_rad_s.clone(),
        speeds_rpm: d.speeds_rpm.clone(),
        max_real_part: d.max_real_part.clone(),
        tracks,
        modal: Vec::new(),
    };
    (view, note)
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

/// The most DOFs whose matrices the page prints as tables.
const MATRIX_TABLE_DOFS: usize = 60;

/// The matrices at `rpm` as tables (for up to [`MATRIX_TABLE_DOFS`] DOFs; beyond, a pointer
/// to `results.json`).
fn matrices_html(m: &rotorgen::SystemMatrices, dofs: &[String], rpm: f64) -> String {
    let mut html = format!("<h2>Matrices at {} rpm (SI units)</h2>\n", output::num(rpm));
    if dofs.len() > MATRIX_TABLE_DOFS {
        let _ = writeln!(
            html,
            "<p class=\"note\">M, C_b, G and K are {n} × {n}: they are in <code>results.json</code> (<code>matrices</code>), and <code>rotorgen matrices</code> prints them.</p>",
            n = dofs.len()
        );
        return html;
    }
    for (label, mat) in [
        ("M", &m.mass),
        ("C_b", &m.damping),
        ("G", &m.gyroscopic),
        ("K", &m.stiffness),
    ] {
        let _ = write!(html, "<h3>{label}</h3>{}", matrix_html(mat, dofs));
    }
    html
}

fn table_html(class: &str, headers: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = format!("<table class=\"{class}\"><thead><tr>");
    for h in headers {
        let _ = write!(s, "<th>{}</th>", esc(h));
    }
    s.push_str("</tr></thead><tbody>");
    for r in rows {
        s.push_str("<tr>");
        for c in r {
            let _ = write!(s, "<td>{}</td>", esc(c));
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table>\n");
    s
}

fn matrix_html(m: &nalgebra::DMatrix<f64>, dofs: &[String]) -> String {
    let headers: Vec<&str> = std::iter::once("")
        .chain(dofs.iter().map(String::as_str))
        .collect();
    let rows: Vec<Vec<String>> = (0..m.nrows())
        .map(|i| {
            std::iter::once(dofs.get(i).cloned().unwrap_or_default())
                .chain((0..m.ncols()).map(|j| output::num(m[(i, j)])))
                .collect()
        })
        .collect();
    table_html("matrix", &headers, &rows)
}

const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}\
table{border-collapse:collapse;margin:1em 0;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}\
th{background:#eef}.params td{text-align:left}.params td:nth-child(2){text-align:right}\
pre{background:#f6f6f6;padding:1em;overflow-x:auto;font-size:12px}h1{color:#2a6fb0}h2{border-bottom:1px solid #ddd;padding-bottom:.2em;margin-top:2em}\
figure{margin:1em 0}figure svg{max-width:100%;height:auto;border:1px solid #eee}figcaption{font-size:13px;color:#555}\
.summary{background:#f3f7fc;border-left:4px solid #2a6fb0;padding:.5em 1em}.summary li{margin:.2em 0}.note{color:#777;font-size:13px}.warning{color:#b00000}";

/// One plot of the report.
struct Plot {
    /// File name (and element id without `.svg`).
    file: &'static str,
    /// Caption.
    caption: String,
    /// The SVG document.
    svg: String,
}

/// Removes an XML declaration (plotters writes none, but be safe) for inline use.
fn inline(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}

fn figure(p: &Plot) -> String {
    format!(
        "<figure id=\"{}\" class=\"plot-figure\">{}<figcaption>{}</figcaption></figure>\n",
        p.file.trim_end_matches(".svg"),
        inline(&p.svg),
        esc(&p.caption)
    )
}

/// A stage-by-stage progress bar on stderr (a no-op when hidden).
struct Progress(Option<indicatif::ProgressBar>);

impl Progress {
    fn new(show: bool, stages: u64) -> Self {
        if !show {
            return Progress(None);
        }
        let bar = indicatif::ProgressBar::new(stages);
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("{spinner} [{bar:30}] {pos}/{len} {msg}")
        {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.enable_steady_tick(std::time::Duration::from_millis(120));
        Progress(Some(bar))
    }
    /// Starts stage `msg` (the previous one, if any, is done).
    fn stage(&self, msg: &'static str) {
        if let Some(b) = &self.0 {
            if !b.message().is_empty() {
                b.inc(1);
            }
            b.set_message(msg);
        }
    }
    fn done(&self) {
        if let Some(b) = &self.0 {
            b.finish_and_clear();
        }
    }
}

fn modes_line(m: &ModalJson) -> String {
    let list: Vec<String> = m
        .modes
        .iter()
        .take(6)
        .map(|x| {
            format!(
                "{} {}",
                output::num(x.frequency_hz),
                &whirl_name(x.whirl)[..1].to_uppercase()
            )
        })
        .collect();
    let more = if m.modes.len() > 6 {
        format!(" … ({} modes)", m.modes.len())
    } else {
        String::new()
    };
    format!("{}{more}", list.join(", "))
}

fn critical_line(c: &[CriticalJson]) -> String {
    if c.is_empty() {
        return "none in the range".into();
    }
    c.iter()
        .map(|c| format!("{} rpm ({})", output::num(c.rpm), whirl_name(c.whirl)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn peak_line(p: &PeakJson) -> String {
    let sm = p
        .separation_margin
        .as_ref()
        .map(|s| match p.separation_margin_required {
            _ if p.above_stability_onset => format!(
                ", SM {:.1} %: no verdict, above the stability onset (no steady response)",
                s.actual_percent
            ),
            None => format!(
                ", SM {:.1} % (none required: critically damped)",
                s.actual_percent
            ),
            Some(r) => format!(
                ", SM {:.1} % (required {r:.1} %, {})",
                s.actual_percent,
                if s.meets { "meets" } else { "does NOT meet" }
            ),
        })
        .unwrap_or_default();
    format!(
        "{} {} at {} rpm, AF {}{sm}",
        p.dof,
        amplitude_text(p.unit, p.amplitude),
        output::num(p.rpm),
        p.amplification_factor
            .map_or("undefined".to_string(), |a| format!("{a:.2}"))
    )
}

/// The largest peak of the translational DOFs (all DOFs if none is translational).
fn largest_peak(u: &UnbalanceJson) -> Option<&PeakJson> {
    let cmp = |a: &&PeakJson, b: &&PeakJson| a.amplitude.total_cmp(&b.amplitude);
    u.peaks
        .iter()
        .filter(|p| p.unit != "rad")
        .max_by(cmp)
        .or_else(|| u.peaks.iter().max_by(cmp))
}

/// Runs the command.
pub fn run(model: &Loaded, out: &Path, opts: &Options<'_>, json: bool) -> Result<String> {
    let started = Instant::now();
    std::fs::create_dir_all(out).map_err(|e| CliError::io(out.display(), e))?;
    let progress = Progress::new(opts.progress, 8);
    let dofs = model.dofs();
    let eq = model.equations();
    let params = model.params();
    let spec = speeds_or_default(model, opts.speeds, SPEEDS)?;
    let matrix_rpm = matrices_speed(model, spec.start_rpm);
    let m0 = model.matrices_at(crate::commands::rpm_to_rad_s(matrix_rpm))?;
    let operating = Operating::from_flag(opts.operating_rpm, &spec)?;
    let err = |e| model.analysis_error(e);

    // Modes at a few speeds.
    progress.stage("modes");
    let mut modal_speeds = vec![spec.start_rpm];
    if spec.stop_rpm > spec.start_rpm {
        modal_speeds.push(0.5 * (spec.start_rpm + spec.stop_rpm));
        modal_speeds.push(spec.stop_rpm);
    }
    let modal_results: Vec<ModalAnalysis> = modal_speeds
        .iter()
        .map(|&s| modal_analysis(model.as_dyn(), crate::commands::rpm_to_rad_s(s)))
        .collect::<std::result::Result<_, _>>()
        .map_err(err)?;
    let modal_json: Vec<ModalJson> = modal_speeds
        .iter()
        .zip(&modal_results)
        .map(|(&s, m)| modal::to_json(model, s, m))
        .collect();

    // Campbell diagram, critical speeds, stability.
    progress.stage("Campbell diagram");
    let mut d = diagram(model, &spec)?;
    progress.stage("critical speeds");
    let crit = criticals(model, &d, &[1.0])?;
    let camp: CampbellJson = campbell_json(model, &d, &crit);
    progress.stage("stability");
    let stab: StabilityJson = stability(model, &mut d)?;

    // Unbalance response.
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

    // Time response: at the speed of the largest peak (or of the first critical speed, or the
    // middle of the range), 30 revolutions from rest.
    progress.stage("time response");
    let peak = unb.as_ref().and_then(|u| largest_peak(&u.json));
    let t_speed = peak
        .map(|p| p.rpm)
        .or_else(|| crit.first().map(|c| c.speed_rpm))
        .unwrap_or(0.5 * (spec.start_rpm + spec.stop_rpm));
    let forced = model.forcing().is_some();
    let lowest_hz = modal_json
        .first()
        .and_then(|m| m.modes.first())
        .map(|m| m.frequency_hz);
    let (duration, q0) = if forced && t_speed > 0.0 {
        (30.0 * 60.0 / t_speed, None)
    } else {
        // Unforced: free vibration from a small displacement of the first DOF.
        let mut q = vec![0.0; dofs.len()];
        if let Some(x) = q.first_mut() {
            *x = 1e-3;
        }
        (lowest_hz.map_or(1.0, |f| 10.0 / f.max(1e-6)), Some(q))
    };
    let tspec = TimeSpec {
        speed_rpm: t_speed,
        duration,
        dt: duration / 1500.0,
        initial: Initial::Rest,
    };
    let (_, tj): (_, TimeJson) = time::compute(model, &tspec, q0)?;

    // Plots.
    progress.stage("plots");
    let mut plots: Vec<Plot> = Vec::new();
    let mut notes: Vec<String> = Vec::new();
    match rotor_plot(model) {
        Ok(p) => plots.extend(p),
        Err(e) => notes.push(format!("No rotor drawing: {e}.")),
    }
    let (view, band) = campbell_view(&d, spec.stop_rpm);
    plots.push(Plot {
        file: "campbell.svg",
        caption: format!(
            "Campbell diagram, {} speeds; circles mark the 1X critical speeds{band}",
            spec.count
        ),
        svg: plot::campbell_svg(&view, &crit, &[1.0]).map_err(err)?,
    });
    plots.push(Plot {
        file: "log_dec.svg",
        caption: format!("Logarithmic decrement of each tracked mode; below 0 is unstable{band}"),
        svg: plot::log_dec_svg(&view).map_err(err)?,
    });
    let shown: Vec<usize> = (0..modal_results[0].modes.len().min(4)).collect();
    match mode_shapes_plot(model, &modal_results[0], &shown) {
        Ok(svg) if !shown.is_empty() => plots.push(Plot {
            file: "mode_shapes.svg",
            caption: format!(
                "The first {} mode shapes at {} rpm{}",
                shown.len(),
                output::num(modal_speeds[0]),
                if model.is_station() {
                    ", along the shaft: between the nodes the elements' shape functions"
                } else {
                    ""
                }
            ),
            svg,
        }),
        Ok(_) => notes.push("No modes to draw.".into()),
        Err(e) => notes.push(format!("No mode-shape plot: {e}.")),
    }
    let mut plot_dofs: Vec<String> = Vec::new();
    let unstable = stab
        .onset_rpm
        .map(|n| {
            format!(
                "; shaded: above the stability onset at {} rpm, where an unstable rotor has no steady response",
                output::num(n)
            )
        })
        .unwrap_or_default();
    if let Some(u) = &unb {
        plot_dofs = default_plot_dofs(model, &u.response);
        let refs: Vec<&str> = plot_dofs.iter().map(String::as_str).collect();
        plots.push(Plot {
            file: "bode.svg",
            caption: format!(
                "Unbalance response (Bode) of {}{unstable}",
                plot_dofs.join(", ")
            ),
            svg: plot::bode_svg(&u.response, &refs).map_err(err)?,
        });
        if let Some(first) = refs.first() {
            plots.push(Plot {
                file: "polar.svg",
                caption: format!("Unbalance response of {first} (polar){unstable}"),
                svg: plot::polar_svg(&u.response, first).map_err(err)?,
            });
        }
        // The orbit of that station at the sweep point nearest the largest peak.
        let names = &dofs;
        let station = model
            .stations()
            .into_iter()
            .find(|s| plot_dofs.first() == names.get(s.x) && plot_dofs.get(1) == names.get(s.y));
        if let Some(st) = station {
            let k = u
                .response
                .speeds_rpm
                .iter()
                .enumerate()
                .min_by(|a, b| (a.1 - t_speed).abs().total_cmp(&(b.1 - t_speed).abs()))
                .map_or(0, |(k, _)| k);
            plots.push(Plot {
                file: "orbit.svg",
                caption: format!(
                    "Orbit of station {} at {} rpm{}",
                    st.name,
                    output::num(u.response.speeds_rpm[k]),
                    if stab
                        .onset_rpm
                        .is_some_and(|n| u.response.speeds_rpm[k] >= n)
                    {
                        ": above the stability onset, not a steady orbit"
                    } else {
                        ""
                    }
                ),
                svg: plot::orbit_svg(&u.response, &model.stations(), &st.name, k).map_err(err)?,
            });
        }
    } else {
        notes.push("The model declares no unbalance: no unbalance response, no peaks.".to_string());
    }
    {
        let idx: Vec<usize> = if plot_dofs.is_empty() {
            (0..dofs.len().min(2)).collect()
        } else {
            plot_dofs
                .iter()
                .filter_map(|p| dofs.iter().position(|d| d == p))
                .collect()
        };
        let colors = ["#1f5ac8", "#cd2828", "#2e8b57", "#9650be"];
        let angles = model.as_dyn().angular_dofs();
        // Forced responses in µm and µrad (declared angles), free vibration in m and rad.
        let f = if forced { 1e6 } else { 1.0 };
        let scaled: Vec<Vec<f64>> = idx
            .iter()
            .map(|&i| tj.displacements[i].iter().map(|v| v * f).collect())
            .collect();
        let series: Vec<Series<'_>> = idx
            .iter()
            .zip(&scaled)
            .enumerate()
            .map(|(k, (&i, y))| Series {
                name: &dofs[i],
                color: colors[k % colors.len()],
                y,
            })
            .collect();
        let (any_angle, any_length) = (
            idx.iter().any(|i| angles.contains(i)),
            idx.iter().any(|i| !angles.contains(i)),
        );
        let unit = match (forced, any_length, any_angle) {
            (true, true, true) => "Displacement (µm, µrad)",
            (true, false, true) => "Rotation (µrad)",
            (true, _, false) => "Displacement (µm)",
            (false, true, true) => "Displacement (m, rad)",
            (false, false, true) => "Rotation (rad)",
            (false, _, false) => "Displacement (m)",
        };
        let title = format!(
            "Time response at {} rpm{}",
            output::num(t_speed),
            if forced {
                ", from rest, unbalance forcing"
            } else {
                ", free vibration"
            }
        );
        plots.push(Plot {
            file: "time.svg",
            caption: format!(
                "{title}: {} s in {} exact steps",
                output::num(tj.duration),
                tj.steps
            ),
            svg: line_plot(&title, "Time (s)", unit, &tj.times, &series),
        });
    }

    // The page.
    progress.stage("writing");
    let find = |f: &str| plots.iter().find(|p| p.file == f);
    let mut summary: Vec<String> = Vec::new();
    summary.push(format!(
        "speeds {} to {} rpm ({} points)",
        output::num(spec.start_rpm),
        output::num(spec.stop_rpm),
        spec.count
    ));
    for m in &modal_json {
        summary.push(format!(
            "modes at {} rpm (Hz): {}",
            output::num(m.speed_rpm),
            modes_line(m)
        ));
    }
    summary.push(format!(
        "1X critical speeds: {}",
        critical_line(&camp.critical_speeds)
    ));
    summary.push(stability_line(&stab));
    if unb.is_some() {
        summary.push(format!("separation margins against {}", operating.text()));
    }
    match (&unb, peak) {
        (Some(_), Some(p)) => summary.push(format!("peak unbalance response: {}", peak_line(p))),
        (Some(_), None) => summary.push("unbalance response: no peak inside the range".into()),
        (None, _) => summary.push("unbalance response: the model declares no unbalance".into()),
    }
    if let Some(u) = &unb {
        summary.extend(
            unbalance::peak_notes(&u.json)
                .into_iter()
                .skip(1)
                .map(|n| format!("unbalance response: {n}")),
        );
    }

    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rotorgen report: {}</title><style>{STYLE}</style></head><body>\n<h1>{}</h1>\n<p>{} &mdash; <code>{}</code>, {} DOFs: {}</p>\n",
        esc(&model.label),
        esc(&model.name()),
        esc(&model.description()),
        esc(&model.label),
        dofs.len(),
        esc(&dofs_text(model, &dofs))
    );
    html.push_str("<h2 id=\"summary\">Summary</h2>\n<ul class=\"summary\">");
    for s in &summary {
        let _ = write!(html, "<li>{}</li>", esc(s));
    }
    html.push_str("</ul>\n");
    if let Some(p) = find("rotor.svg") {
        html.push_str("<h2>The rotor</h2>\n");
        html.push_str(&figure(p));
    }
    if !params.is_empty() {
        html.push_str("<h2>Parameters</h2>\n");
        let rows: Vec<Vec<String>> = params
            .iter()
            .map(|p| {
                vec![
                    p.key.clone(),
                    output::num(p.value),
                    p.unit.clone(),
                    p.description.clone(),
                ]
            })
            .collect();
        html.push_str(&table_html(
            "params",
            &["key", "value", "unit", "description"],
            &rows,
        ));
    }
    html.push_str("<h2>Equations of motion</h2>\n");
    match &eq {
        Some(eq) => {
            let _ = writeln!(
                html,
                "<pre id=\"equations\">{}</pre>",
                esc(&eq.to_text(model.spin_symbol().unwrap_or("")))
            );
            if eq.forcing.entries.is_empty() && unb.is_some() {
                html.push_str("<p class=\"note\">R(t) above holds the declared generalized forces only; the unbalance forcing R(t) = Re(F e<sup>iΩt</sup>) is the set of rotating loads under <a href=\"#unbalance\">Unbalance response</a>.</p>\n");
            }
        }
        None => {
            let _ = writeln!(html, "<p id=\"equations\">{}</p>", no_equations_note(model));
        }
    }
    html.push_str(&matrices_html(&m0, &dofs, matrix_rpm));
    html.push_str("<h2 id=\"modes\">Modes</h2>\n");
    for m in &modal_json {
        let _ = writeln!(
            html,
            "<h3>At {} rpm: {}</h3>",
            output::num(m.speed_rpm),
            if m.stable { "stable" } else { "unstable" }
        );
        html.push_str(&table_html(
            "modes",
            &super::modal::HEADERS,
            &super::modal::rows(m),
        ));
    }
    if let Some(p) = find("mode_shapes.svg") {
        html.push_str(&figure(p));
    }
    html.push_str("<h2 id=\"campbell-diagram\">Campbell diagram and critical speeds</h2>\n");
    if let Some(p) = find("campbell.svg") {
        html.push_str(&figure(p));
    }
    if camp.critical_speeds.is_empty() {
        html.push_str("<p>No 1X critical speed in the range.</p>\n");
    } else {
        let rows: Vec<Vec<String>> = camp
            .critical_speeds
            .iter()
            .map(|c| {
                vec![
                    output::num(c.rpm),
                    output::num(c.frequency_hz),
                    whirl_name(c.whirl).to_string(),
                    output::num(c.log_dec),
                    output::num(c.damping_ratio),
                ]
            })
            .collect();
        html.push_str(&table_html(
            "critical",
            &["1X critical speed (rpm)", "f (Hz)", "whirl", "log dec", "ζ"],
            &rows,
        ));
    }
    html.push_str("<h2 id=\"stability\">Stability</h2>\n");
    let _ = writeln!(html, "<p>{}</p>", esc(&stability_line(&stab)));
    if let Some(p) = find("log_dec.svg") {
        html.push_str(&figure(p));
    }
    html.push_str("<h2 id=\"unbalance\">Unbalance response</h2>\n");
    if let Some(u) = &unb {
        let rows: Vec<Vec<String>> = u
            .forcing
            .loads
            .iter()
            .map(|l| {
                vec![
                    l.dof_a.clone(),
                    l.dof_b.clone(),
                    output::num(l.magnitude),
                    format!("{:.1}", l.phase_deg),
                ]
            })
            .collect();
        html.push_str(&table_html(
            "forcing",
            &[
                "along",
                "then",
                "magnitude (kg m or kg m²) × Ω²",
                "phase (°)",
            ],
            &rows,
        ));
        if let Some(n) = &u.json.stability_note {
            let _ = writeln!(html, "<p class=\"warning\"><strong>{}</strong></p>", esc(n));
        }
        let _ = writeln!(
            html,
            "<p>Peaks with the API 684 amplification factor and the separation margin from {} (API 617 requirement):</p>",
            esc(&operating.text())
        );
        let mut s = String::new();
        let rows = peak_rows(&u.json.peaks, "no");
        s.push_str(&table_html("peaks", &PEAK_HEADERS, &rows));
        for n in unbalance::peak_notes(&u.json).iter().skip(1) {
            let _ = writeln!(s, "<p class=\"note\">{}</p>", esc(n));
        }
        html.push_str(&s);
        for f in ["bode.svg", "polar.svg", "orbit.svg"] {
            if let Some(p) = find(f) {
                html.push_str(&figure(p));
            }
        }
    } else {
        html.push_str("<p>The model declares no unbalance.</p>\n");
    }
    html.push_str("<h2 id=\"time-response\">Time response</h2>\n");
    if let Some(p) = find("time.svg") {
        html.push_str(&figure(p));
    }
    for n in &notes {
        let _ = writeln!(html, "<p class=\"note\">{}</p>", esc(n));
    }
    if !params.is_empty() {
        let _ = writeln!(
            html,
            "<h2>Parameter file</h2>\n<pre>{}</pre>",
            esc(&params::run(model, false)?)
        );
    }

    let results = serde_json::json!({
        "model": model.label,
        "type_name": model.name(),
        "description": model.description(),
        "dofs": dofs,
        "parameters": params,
        "equations": if eq.is_some() { equations::symbolic(model)? } else { serde_json::Value::Null },
        "matrices": serde_json::from_str::<serde_json::Value>(&matrices::run(model, matrix_rpm, true)?)
            .unwrap_or_default(),
        "speeds": spec,
        "operating_range_rpm": operating.rpm,
        "operating_range_is_default": operating.is_default,
        "modal": modal_json,
        "campbell": camp,
        "critical_speeds": critical_json(&crit),
        "stability": stab,
        "unbalance": unb.as_ref().map(|u| &u.json),
        "time": tj,
        "summary": summary,
        "plots": plots.iter().map(|p| p.file).collect::<Vec<_>>(),
    });
    let write = |name: &str, text: &str| {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| CliError::io(p.display(), e))
    };
    for p in &plots {
        write(p.file, &p.svg)?;
    }
    let results_text = output::json(&results);
    write("results.json", &results_text)?;
    let _ = writeln!(
        html,
        "<p class=\"note\">Written by <code>rotorgen report {}</code> in {:.0} ms; the numbers are in <code>results.json</code>, each plot also as an SVG file.</p>\n</body></html>",
        esc(&model.label),
        started.elapsed().as_secs_f64() * 1e3
    );
    write("index.html", &html)?;
    progress.done();
    if json {
        return Ok(results_text);
    }
    let mut text = format!(
        "{} ({}, {} DOFs): {}\n",
        model.label,
        model.name(),
        dofs.len(),
        model.description()
    );
    for s in &summary {
        let _ = writeln!(text, "  {s}");
    }
    if let Some(u) = &unb
        && !u.json.peaks.is_empty()
    {
        let lateral: Vec<PeakJson> = u
            .json
            .peaks
            .iter()
            .filter(|p| plot_dofs.contains(&p.dof))
            .cloned()
            .collect();
        if !lateral.is_empty() {
            let _ = write!(
                text,
                "\npeaks of {}\n{}",
                plot_dofs.join(", "),
                peak_table(&lateral)
            );
        }
    }
    let _ = writeln!(
        text,
        "\nwrote {}, {} and {} SVG plots in {}",
        out.join("index.html").display(),
        out.join("results.json").display(),
        plots.len(),
        out.display()
    );
    Ok(text)
}
