//! The report's plots (SVG from plotters, and the sketch of a model's stations): built from
//! the analyses, each with its caption.

use rotorgen::analysis::{AnalysisError, CampbellDiagram, ModalAnalysis, ModeTrack, plot};

use super::build::Analyses;
use super::data::Figure;
use super::sketch::rotor_svg;
use crate::commands::station;
use crate::commands::unbalance::{Unbalance, default_plot_dofs};
use crate::error::Result;
use crate::model::Loaded;
use crate::output;
use crate::svg::{Series, line_plot};

/// The plots, what could not be drawn, and the coordinates of the response plots.
pub(super) struct Drawn {
    /// The figures, in the order of the page.
    pub figures: Vec<Figure>,
    /// What could not be drawn.
    pub notes: Vec<String>,
    /// The coordinates of the Bode and polar plots (empty without an unbalance).
    pub plot_dofs: Vec<String>,
}

fn figure(file: &str, caption: String, svg: String) -> Figure {
    Figure {
        file: file.to_string(),
        caption,
        svg,
    }
}

/// Draws every plot of the report.
pub(super) fn draw(model: &Loaded, a: &Analyses) -> Result<Drawn> {
    // The rotor and the modes beside the forced response (two halves of the same work).
    let (first, second) = rayon::join(|| draw_modes(model, a), || draw_forced(model, a));
    let ((mut figures, mut notes), forced) = (first?, second?);
    figures.extend(forced.figures);
    notes.extend(forced.notes);
    Ok(Drawn {
        figures,
        notes,
        plot_dofs: forced.plot_dofs,
    })
}

/// The rotor's picture, the Campbell diagram's plots and the mode shapes, and what could not
/// be drawn.
fn draw_modes(model: &Loaded, a: &Analyses) -> Result<(Vec<Figure>, Vec<String>)> {
    let err = |e| model.analysis_error(e);
    let (mut figures, mut notes) = (Vec::new(), Vec::new());
    match rotor_plot(model) {
        Ok(p) => figures.extend(p),
        Err(e) => notes.push(format!("No rotor drawing: {e}.")),
    }
    figures.extend(campbell_plots(a).map_err(err)?);
    let shown: Vec<usize> = (0..a.modal[0].modes.len().min(4)).collect();
    match mode_shapes_plot(model, &a.modal[0], &shown) {
        Ok(svg) if !shown.is_empty() => figures.push(figure(
            "mode_shapes.svg",
            format!(
                "The first {} mode shapes at {} rpm{}",
                shown.len(),
                output::num(a.modal_json[0].speed_rpm),
                if model.is_station() {
                    ", along the shaft: between the nodes the elements' shape functions"
                } else {
                    ""
                }
            ),
            svg,
        )),
        Ok(_) => notes.push("No modes to draw.".into()),
        Err(e) => notes.push(format!("No mode-shape plot: {e}.")),
    }
    Ok((figures, notes))
}

/// The unbalance response's plots and the time response's.
fn draw_forced(model: &Loaded, a: &Analyses) -> Result<Drawn> {
    let err = |e| model.analysis_error(e);
    let (mut figures, mut notes) = (Vec::new(), Vec::new());
    let mut plot_dofs = Vec::new();
    match &a.unbalance {
        Some(u) => {
            plot_dofs = default_plot_dofs(model, &u.response);
            figures.extend(unbalance_plots(model, a, u, &plot_dofs).map_err(err)?);
        }
        None => notes
            .push("The model declares no unbalance: no unbalance response, no peaks.".to_string()),
    }
    figures.push(time_plot(model, a, &plot_dofs));
    Ok(Drawn {
        figures,
        notes,
        plot_dofs,
    })
}

/// The rotor's picture: a station rotor drawn to scale, or the sketch of the stations of a
/// model with station positions (none without).
fn rotor_plot(model: &Loaded) -> std::result::Result<Option<Figure>, AnalysisError> {
    if let Some(r) = model.rotor() {
        return Ok(Some(figure(
            "rotor.svg",
            "The rotor to scale: the shaft from its element diameters (core dark grey, layers light grey), disks (blue) as uniform disks of their mass and inertias, bearings (red) and seals (green) at their nodes".into(),
            station::drawing(r, &format!("{}: {} nodes", r.name(), r.node_count()))?,
        )));
    }
    Ok(rotor_svg(model).map(|sketch| {
        figure(
            "rotor.svg",
            sketch_caption(model, &sketch.undrawn),
            sketch.svg,
        )
    }))
}

/// The sketch's caption: what it shows, and the declared bearings it could not draw.
fn sketch_caption(model: &Loaded, undrawn: &[String]) -> String {
    let mut c = "The rotor: stations (blue) at their axial positions".to_string();
    if model.as_dyn().declared_bearings().is_empty() {
        c.push_str("; the model declares no bearings");
    } else {
        c.push_str(", the bearings it declares (red)");
    }
    if !undrawn.is_empty() {
        c.push_str(&format!("; not drawn: {}", undrawn.join(", ")));
    }
    c
}

/// The Campbell diagram and the log-dec plot.
fn campbell_plots(a: &Analyses) -> std::result::Result<[Figure; 2], AnalysisError> {
    let (view, band) = campbell_view(&a.diagram, a.spec.stop_rpm);
    Ok([
        figure(
            "campbell.svg",
            format!(
                "Campbell diagram, {} speeds; circles mark the 1X critical speeds{band}",
                a.spec.count
            ),
            plot::campbell_svg(&view, &a.criticals, &[1.0])?,
        ),
        figure(
            "log_dec.svg",
            format!("Logarithmic decrement of each tracked mode; below 0 is unstable{band}"),
            plot::log_dec_svg(&view)?,
        ),
    ])
}

/// The mode shapes `shown` of `modal`: along the shaft for a station rotor, else at the
/// stations.
fn mode_shapes_plot(
    model: &Loaded,
    modal: &ModalAnalysis,
    shown: &[usize],
) -> std::result::Result<String, AnalysisError> {
    match model.rotor() {
        Some(r) => station::mode_shapes(r, modal, shown),
        None => plot::mode_shapes_svg(modal, &model.stations(), shown),
    }
}

/// The most tracks the Campbell and log-dec plots show in full.
pub(super) const PLOTTED_TRACKS: usize = 12;

/// The diagram as plotted: a model with more than [`PLOTTED_TRACKS`] tracks (a station rotor
/// of many nodes) keeps those that start below 3 × the top speed's 1X frequency (at least the
/// lowest [`PLOTTED_TRACKS`]), so the plot shows the modes the running speed can excite; with
/// a caption note. The per-speed modal analyses are not copied.
fn campbell_view(d: &CampbellDiagram, stop_rpm: f64) -> (CampbellDiagram, String) {
    let start = |t: &ModeTrack| t.points.first().map_or(f64::INFINITY, |p| p.frequency_hz);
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

/// The Bode and polar plots of `plot_dofs`, and the orbit of their station at the sweep
/// point nearest the time response's speed (the largest peak).
fn unbalance_plots(
    model: &Loaded,
    a: &Analyses,
    u: &Unbalance,
    plot_dofs: &[String],
) -> std::result::Result<Vec<Figure>, AnalysisError> {
    let unstable = a
        .stability
        .onset_rpm
        .map(|n| {
            format!(
                "; shaded: above the stability onset at {} rpm, where an unstable rotor has no steady response",
                output::num(n)
            )
        })
        .unwrap_or_default();
    let refs: Vec<&str> = plot_dofs.iter().map(String::as_str).collect();
    let mut figures = vec![figure(
        "bode.svg",
        format!(
            "Unbalance response (Bode) of {}, logarithmic amplitude; dotted: the 1X critical speeds; band: {}{unstable}",
            plot_dofs.join(", "),
            a.operating.text()
        ),
        plot::bode_svg_with(&u.response, &refs, &bode_options(a))?,
    )];
    if let Some(first) = refs.first() {
        figures.push(figure(
            "polar.svg",
            format!("Unbalance response of {first} (polar){unstable}"),
            plot::polar_svg(&u.response, first)?,
        ));
    }
    figures.extend(orbit_plot(model, a, u, plot_dofs)?);
    Ok(figures)
}

/// The report's Bode plot: logarithmic amplitude, the 1X critical speeds and the operating
/// range of the separation margins marked.
fn bode_options(a: &Analyses) -> plot::BodeOptions {
    plot::BodeOptions {
        log_amplitude: true,
        critical_speeds_rpm: a.criticals.iter().map(|c| c.speed_rpm).collect(),
        operating_range_rpm: Some(a.operating.rpm),
    }
}

/// The orbit of the station of `plot_dofs` (when they are one station's x and y) at the
/// sweep point nearest the time response's speed.
fn orbit_plot(
    model: &Loaded,
    a: &Analyses,
    u: &Unbalance,
    plot_dofs: &[String],
) -> std::result::Result<Option<Figure>, AnalysisError> {
    let names = model.dofs();
    let stations = model.stations();
    let Some(st) = stations
        .iter()
        .find(|s| plot_dofs.first() == names.get(s.x) && plot_dofs.get(1) == names.get(s.y))
    else {
        return Ok(None);
    };
    let rpm = &u.response.speeds_rpm;
    let t_speed = a.time_speed_rpm;
    let k = rpm
        .iter()
        .enumerate()
        .min_by(|x, y| (x.1 - t_speed).abs().total_cmp(&(y.1 - t_speed).abs()))
        .map_or(0, |(k, _)| k);
    let unstable = a.stability.onset_rpm.is_some_and(|n| rpm[k] >= n);
    Ok(Some(figure(
        "orbit.svg",
        format!(
            "Orbit of station {} at {} rpm{}",
            st.name,
            output::num(rpm[k]),
            if unstable {
                ": above the stability onset, not a steady orbit"
            } else {
                ""
            }
        ),
        plot::orbit_svg(&u.response, &stations, &st.name, k)?,
    )))
}

/// The time response of `plot_dofs` (the first two DOFs without them): a forced response in
/// µm and µrad, a free vibration in m and rad.
fn time_plot(model: &Loaded, a: &Analyses, plot_dofs: &[String]) -> Figure {
    let (tj, dofs) = (&a.time, model.dofs());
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
    let forced = model.forcing().is_some();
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
    let any_angle = idx.iter().any(|i| angles.contains(i));
    let any_length = idx.iter().any(|i| !angles.contains(i));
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
        output::num(a.time_speed_rpm),
        if forced {
            ", from rest, unbalance forcing"
        } else {
            ", free vibration"
        }
    );
    figure(
        "time.svg",
        format!(
            "{title}: {} s in {} exact steps",
            plot::number(tj.duration),
            tj.steps
        ),
        line_plot(&title, "Time (s)", unit, &tj.times, &series),
    )
}
